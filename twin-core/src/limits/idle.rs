//! The idle timeout of one connection: [`Guarded`] fails a read or write that waits while no
//! byte has moved either way for the idle time.

use std::future::Future;
use std::io;
use std::pin::Pin;
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::Arc;
use std::task::{Context, Poll};
use std::time::Duration;

use tokio::io::{AsyncRead, AsyncWrite, ReadBuf};
use tokio::time::{Instant, Sleep};

/// Turns a connection's idle timeout on (the web HMI's connections start with it off: their
/// HTTP requests have timeouts of their own, and a long request moves no byte while the twin
/// works; a WebSocket turns it on).
#[derive(Debug, Clone)]
pub struct IdleSwitch(Arc<AtomicBool>);

impl IdleSwitch {
    /// A switch, on or off.
    #[must_use]
    pub fn new(on: bool) -> Self {
        Self(Arc::new(AtomicBool::new(on)))
    }

    /// Turns the idle timeout on.
    pub fn arm(&self) {
        self.0.store(true, Ordering::Relaxed);
    }

    fn armed(&self) -> bool {
        self.0.load(Ordering::Relaxed)
    }
}

/// A stream with an idle timeout: a read or write still waiting when no byte has moved either
/// way for `idle` fails with [`io::ErrorKind::TimedOut`] (the connection's owner then drops
/// it).
#[derive(Debug)]
pub struct Guarded<S> {
    inner: S,
    idle: Duration,
    switch: IdleSwitch,
    last: Instant,
    armed_since: Option<Instant>,
    read_timer: Pin<Box<Sleep>>,
    write_timer: Pin<Box<Sleep>>,
}

impl<S> Guarded<S> {
    /// `inner` with the idle timeout `idle`, on when `switch` is.
    #[must_use]
    pub fn new(inner: S, idle: Duration, switch: IdleSwitch) -> Self {
        let now = Instant::now();
        Self {
            inner,
            idle,
            switch,
            last: now,
            armed_since: None,
            read_timer: Box::pin(tokio::time::sleep_until(now + idle)),
            write_timer: Box::pin(tokio::time::sleep_until(now + idle)),
        }
    }

    /// The wrapped stream.
    pub fn get_ref(&self) -> &S {
        &self.inner
    }

    /// Polls `timer` for the idle deadline: `Ready` when the connection has been idle for the
    /// idle time (the timer re-armed to the deadline after the last byte otherwise).
    fn expired(&mut self, read: bool, cx: &mut Context<'_>) -> bool {
        if !self.switch.armed() {
            return false;
        }
        // The time before the switch was turned on does not count.
        let since = *self.armed_since.get_or_insert_with(Instant::now);
        let deadline = self.last.max(since) + self.idle;
        let timer = if read {
            &mut self.read_timer
        } else {
            &mut self.write_timer
        };
        if timer.deadline() != deadline {
            timer.as_mut().reset(deadline);
        }
        timer.as_mut().poll(cx).is_ready()
    }

    /// `Pending`, or the idle timeout's error once the connection has been idle too long.
    fn pending<T>(&mut self, read: bool, cx: &mut Context<'_>) -> Poll<io::Result<T>> {
        if self.expired(read, cx) {
            Poll::Ready(Err(timed_out()))
        } else {
            Poll::Pending
        }
    }

    /// A write's outcome: bytes written move the idle deadline; a pending write may time out.
    fn written(
        &mut self,
        cx: &mut Context<'_>,
        r: Poll<io::Result<usize>>,
    ) -> Poll<io::Result<usize>> {
        match r {
            Poll::Ready(Ok(n)) => {
                if n > 0 {
                    self.last = Instant::now();
                }
                Poll::Ready(Ok(n))
            }
            Poll::Ready(Err(e)) => Poll::Ready(Err(e)),
            Poll::Pending => self.pending(false, cx),
        }
    }
}

fn timed_out() -> io::Error {
    io::Error::new(io::ErrorKind::TimedOut, "idle connection")
}

impl<S: AsyncRead + Unpin> AsyncRead for Guarded<S> {
    fn poll_read(
        mut self: Pin<&mut Self>,
        cx: &mut Context<'_>,
        buf: &mut ReadBuf<'_>,
    ) -> Poll<io::Result<()>> {
        let before = buf.filled().len();
        match Pin::new(&mut self.inner).poll_read(cx, buf) {
            Poll::Ready(Ok(())) => {
                if buf.filled().len() > before {
                    self.last = Instant::now();
                }
                Poll::Ready(Ok(()))
            }
            Poll::Ready(Err(e)) => Poll::Ready(Err(e)),
            Poll::Pending => self.pending(true, cx),
        }
    }
}

impl<S: AsyncWrite + Unpin> AsyncWrite for Guarded<S> {
    fn poll_write(
        mut self: Pin<&mut Self>,
        cx: &mut Context<'_>,
        buf: &[u8],
    ) -> Poll<io::Result<usize>> {
        let r = Pin::new(&mut self.inner).poll_write(cx, buf);
        self.written(cx, r)
    }

    fn poll_flush(mut self: Pin<&mut Self>, cx: &mut Context<'_>) -> Poll<io::Result<()>> {
        match Pin::new(&mut self.inner).poll_flush(cx) {
            Poll::Pending => self.pending(false, cx),
            Poll::Ready(r) => Poll::Ready(r),
        }
    }

    fn poll_shutdown(mut self: Pin<&mut Self>, cx: &mut Context<'_>) -> Poll<io::Result<()>> {
        Pin::new(&mut self.inner).poll_shutdown(cx)
    }

    fn poll_write_vectored(
        mut self: Pin<&mut Self>,
        cx: &mut Context<'_>,
        bufs: &[io::IoSlice<'_>],
    ) -> Poll<io::Result<usize>> {
        let r = Pin::new(&mut self.inner).poll_write_vectored(cx, bufs);
        self.written(cx, r)
    }

    fn is_write_vectored(&self) -> bool {
        self.inner.is_write_vectored()
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use tokio::io::{AsyncReadExt, AsyncWriteExt};

    #[tokio::test]
    async fn a_silent_connection_times_out_and_traffic_keeps_it_open() {
        let (a, mut b) = tokio::io::duplex(64);
        let mut g = Guarded::new(a, Duration::from_millis(400), IdleSwitch::new(true));
        let mut buf = [0u8; 8];
        // Bytes every 150 ms keep it open past the idle time.
        let feeder = tokio::spawn(async move {
            for _ in 0..3 {
                tokio::time::sleep(Duration::from_millis(150)).await;
                b.write_all(b"x").await.unwrap_or_else(|e| panic!("{e}"));
            }
            b
        });
        for _ in 0..3 {
            assert_eq!(g.read(&mut buf).await.unwrap_or_else(|e| panic!("{e}")), 1);
        }
        let _b = feeder.await.unwrap_or_else(|e| panic!("{e}"));
        let e = g.read(&mut buf).await.err().map(|e| e.kind());
        assert_eq!(e, Some(io::ErrorKind::TimedOut));
    }

    #[tokio::test]
    async fn off_until_armed() {
        let (a, _b) = tokio::io::duplex(64);
        let switch = IdleSwitch::new(false);
        let mut g = Guarded::new(a, Duration::from_millis(100), switch.clone());
        let mut buf = [0u8; 8];
        let r = tokio::time::timeout(Duration::from_millis(500), g.read(&mut buf)).await;
        assert!(r.is_err(), "no timeout while off");
        switch.arm();
        let e = g.read(&mut buf).await.err().map(|e| e.kind());
        assert_eq!(e, Some(io::ErrorKind::TimedOut));
    }
}
