//! Admitted connections relayed to a library's server on a loopback port: [`pipe`] for OPC
//! UA (bytes both ways, the idle timeout on the client's side), [`websocket`] for Foxglove
//! (the upgrade request within the header timeout, then WebSocket frames watched both ways:
//! a client message over [`ListenerLimits::max_client_message`] is answered with a close frame,
//! 1009 and its reason, at the next frame boundary of the server's stream; a silent client
//! gets a ping after half the idle time, so a well-behaved one answers and stays).

use std::net::SocketAddr;
use std::time::Duration;

use tokio::io::{AsyncRead, AsyncReadExt, AsyncWrite, AsyncWriteExt};
use tokio::net::TcpStream;

use super::{Admitted, Front, Guarded, IdleSwitch, ListenerLimits, RateLog, LOG_INTERVAL};

/// The longest HTTP upgrade request or response head, bytes.
pub const MAX_HEAD: usize = 16 * 1024;

/// WebSocket close code 1009: the message is too big to process.
pub const CLOSE_TOO_BIG: u16 = 1009;

static TOO_BIG: RateLog = RateLog::new(LOG_INTERVAL);

const BUF: usize = 16 * 1024;

/// What a relay carries.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Carried {
    /// Bytes ([`pipe`]).
    Bytes,
    /// A WebSocket ([`websocket`]).
    WebSocket,
}

/// Relays every connection `front` admits to `backend` until the task is dropped (the
/// connections with it).
pub async fn serve(front: Front, backend: SocketAddr, carried: Carried, name: &'static str) {
    let limits = front.settings();
    let mut conns = tokio::task::JoinSet::new();
    loop {
        tokio::select! {
            c = front.accept() => {
                match carried {
                    Carried::Bytes => conns.spawn(pipe(c, backend, limits, name)),
                    Carried::WebSocket => conns.spawn(websocket(c, backend, limits, name)),
                };
            }
            Some(_) = conns.join_next(), if !conns.is_empty() => {}
        }
    }
}

/// Opens the relay's connection to the library's server.
async fn connect(backend: SocketAddr, limits: &ListenerLimits) -> Option<TcpStream> {
    match tokio::time::timeout(limits.header_timeout, TcpStream::connect(backend)).await {
        Ok(Ok(s)) => {
            let _ = s.set_nodelay(true);
            Some(s)
        }
        Ok(Err(e)) => {
            tracing::debug!("relay to {backend}: {e}");
            None
        }
        Err(_) => None,
    }
}

/// Logs a relayed client: the library's server sees it as the relay's local address.
fn relayed(name: &str, peer: SocketAddr, server: &TcpStream) {
    if let Ok(local) = server.local_addr() {
        tracing::info!("{name}: client {peer} connected (relayed as {local})");
    }
}

/// Relays `client` to `backend` until either side closes, fails, or the client's side is
/// idle for the idle time.
pub async fn pipe(
    client: Admitted,
    backend: SocketAddr,
    limits: ListenerLimits,
    name: &'static str,
) {
    let Admitted {
        stream,
        peer,
        permit,
    } = client;
    let Some(mut server) = connect(backend, &limits).await else {
        return;
    };
    let mut client = Guarded::new(stream, limits.idle_timeout, IdleSwitch::new(true));
    relayed(name, peer, &server);
    let (mut up, mut down) = (vec![0u8; BUF], vec![0u8; BUF]);
    loop {
        tokio::select! {
            r = client.read(&mut up) => match r {
                Ok(n) if n > 0 => if server.write_all(&up[..n]).await.is_err() { break },
                _ => break,
            },
            r = server.read(&mut down) => match r {
                Ok(n) if n > 0 => if client.write_all(&down[..n]).await.is_err() { break },
                _ => break,
            },
        }
    }
    drop(permit);
}

/// Reads an HTTP head (up to the blank line) of at most [`MAX_HEAD`] bytes: the head and the
/// bytes read after it.
async fn read_head<S: AsyncRead + Unpin>(s: &mut S) -> Option<(Vec<u8>, Vec<u8>)> {
    let mut buf = Vec::with_capacity(1024);
    let mut chunk = [0u8; 2048];
    loop {
        let n = s.read(&mut chunk).await.ok()?;
        if n == 0 {
            return None;
        }
        let from = buf.len().saturating_sub(3);
        buf.extend_from_slice(&chunk[..n]);
        if let Some(at) = buf[from..].windows(4).position(|w| w == b"\r\n\r\n") {
            let end = from + at + 4;
            let rest = buf.split_off(end);
            return Some((buf, rest));
        }
        if buf.len() > MAX_HEAD {
            return None;
        }
    }
}

/// The frames of one direction of a WebSocket: where they start and end, and the size of the
/// messages when there is a limit.
#[derive(Debug, Default)]
pub struct Frames {
    head: [u8; 14],
    have: usize,
    payload_left: u64,
    message: u64,
    max: Option<u64>,
}

impl Frames {
    /// Frames whose messages may be at most `max` bytes (`None`: any).
    #[must_use]
    pub fn new(max: Option<u64>) -> Self {
        Self {
            max,
            ..Self::default()
        }
    }

    /// True between two frames.
    #[must_use]
    pub fn at_boundary(&self) -> bool {
        self.have == 0 && self.payload_left == 0
    }

    fn head_len(&self) -> Option<usize> {
        if self.have < 2 {
            return None;
        }
        let mask = if self.head[1] & 0x80 == 0 { 0 } else { 4 };
        let ext = match self.head[1] & 0x7f {
            126 => 2,
            127 => 8,
            _ => 0,
        };
        Some(2 + ext + mask)
    }

    fn payload_len(&self) -> u64 {
        match self.head[1] & 0x7f {
            126 => u64::from(u16::from_be_bytes([self.head[2], self.head[3]])),
            127 => {
                let mut b = [0u8; 8];
                b.copy_from_slice(&self.head[2..10]);
                u64::from_be_bytes(b)
            }
            n => u64::from(n),
        }
    }

    /// Takes bytes of `data` up to the end of the current frame: how many.
    ///
    /// # Errors
    /// The size of a message (or of one frame, known from its header) over the limit.
    pub fn advance(&mut self, data: &[u8]) -> Result<usize, u64> {
        let mut i = 0;
        while i < data.len() {
            if self.payload_left > 0 {
                let k = self.payload_left.min((data.len() - i) as u64);
                i += k as usize;
                self.payload_left -= k;
                if self.payload_left == 0 {
                    return Ok(i);
                }
                continue;
            }
            self.head[self.have] = data[i];
            self.have += 1;
            i += 1;
            if self.head_len() == Some(self.have) {
                let (fin, opcode, len) = (
                    self.head[0] & 0x80 != 0,
                    self.head[0] & 0x0f,
                    self.payload_len(),
                );
                self.have = 0;
                if let Some(max) = self.max {
                    if len > max {
                        return Err(len);
                    }
                    if opcode < 8 {
                        self.message = self.message.saturating_add(len);
                        if self.message > max {
                            return Err(self.message);
                        }
                        if fin {
                            self.message = 0;
                        }
                    }
                }
                self.payload_left = len;
                if len == 0 {
                    return Ok(i);
                }
            }
        }
        Ok(i)
    }

    /// Takes all of `data`.
    ///
    /// # Errors
    /// As [`Frames::advance`].
    pub fn feed(&mut self, data: &[u8]) -> Result<(), u64> {
        let mut i = 0;
        while i < data.len() {
            i += self.advance(&data[i..])?;
        }
        Ok(())
    }
}

/// A server's close frame with `code` and `reason` (cut to the 123 bytes a control frame
/// holds).
#[must_use]
pub fn close_frame(code: u16, reason: &str) -> Vec<u8> {
    let mut end = reason.len().min(123);
    while !reason.is_char_boundary(end) {
        end -= 1;
    }
    let reason = &reason.as_bytes()[..end];
    let mut f = vec![0x88, (2 + reason.len()) as u8];
    f.extend_from_slice(&code.to_be_bytes());
    f.extend_from_slice(reason);
    f
}

/// Sends the rest of the server's current frame, then the close frame: the client is told
/// why, and the server's stream is not cut inside a frame.
async fn close_at_boundary<C: AsyncWrite + Unpin>(
    client: &mut C,
    server: &mut TcpStream,
    down: &mut Frames,
    frame: &[u8],
) {
    let mut buf = vec![0u8; BUF];
    while !down.at_boundary() {
        let n = match tokio::time::timeout(Duration::from_secs(1), server.read(&mut buf)).await {
            Ok(Ok(n)) if n > 0 => n,
            _ => return,
        };
        let k = down.advance(&buf[..n]).unwrap_or(n);
        if client.write_all(&buf[..k]).await.is_err() {
            return;
        }
    }
    let _ = client.write_all(frame).await;
    let _ = client.flush().await;
    let _ = client.shutdown().await;
}

/// A relayed WebSocket after its upgrade exchange.
struct Upgrade {
    server: TcpStream,
    /// The server answered 101 (frames follow).
    upgraded: bool,
    /// Bytes the client sent after its request head.
    early: Vec<u8>,
    /// Bytes the server sent after its response head.
    early_down: Vec<u8>,
}

/// The upgrade exchange: the client's request head within the header timeout, passed to the
/// server, its response head passed back.
async fn upgrade<C: AsyncRead + AsyncWrite + Unpin>(
    client: &mut C,
    (peer, backend): (SocketAddr, SocketAddr),
    limits: &ListenerLimits,
    name: &'static str,
) -> Option<Upgrade> {
    let (request, early) = tokio::time::timeout(limits.header_timeout, read_head(client))
        .await
        .ok()??;
    let mut server = connect(backend, limits).await?;
    relayed(name, peer, &server);
    server.write_all(&request).await.ok()?;
    let (response, early_down) =
        tokio::time::timeout(limits.header_timeout, read_head(&mut server))
            .await
            .ok()??;
    client.write_all(&response).await.ok()?;
    Some(Upgrade {
        server,
        upgraded: response.starts_with(b"HTTP/1.1 101"),
        early,
        early_down,
    })
}

/// Relays a WebSocket client to `backend`: its upgrade request within the header timeout,
/// then frames both ways, messages over the limit refused with a close frame, pings to a
/// silent client, the idle timeout on the client's side. `name` names the listener in logs.
pub async fn websocket(
    client: Admitted,
    backend: SocketAddr,
    limits: ListenerLimits,
    name: &'static str,
) {
    let Admitted {
        stream,
        peer,
        permit,
    } = client;
    let mut client = Guarded::new(stream, limits.idle_timeout, IdleSwitch::new(true));
    let Some(Upgrade {
        mut server,
        upgraded,
        early,
        early_down,
    }) = upgrade(&mut client, (peer, backend), &limits, name).await
    else {
        tracing::debug!(%peer, "{name}: no upgrade request within the header timeout");
        return;
    };
    let max = limits.max_client_message as u64;
    let mut up = Frames::new(Some(max));
    let mut down = Frames::new(None);
    let mut too_big = None;
    if upgraded {
        if let Err(size) = up.feed(&early) {
            too_big = Some(size);
        }
        down.feed(&early_down).ok();
    }
    // The server's bytes go on whole (a close frame comes only between its frames); the
    // client's only when within the limit.
    if client.write_all(&early_down).await.is_err()
        || (too_big.is_none() && server.write_all(&early).await.is_err())
    {
        return;
    }
    let mut ping = tokio::time::interval(limits.idle_timeout / 2);
    ping.tick().await;
    let mut heard = tokio::time::Instant::now();
    let (mut ubuf, mut dbuf) = (vec![0u8; BUF], vec![0u8; BUF]);
    while too_big.is_none() {
        tokio::select! {
            r = client.read(&mut ubuf) => match r {
                Ok(n) if n > 0 => {
                    heard = tokio::time::Instant::now();
                    if upgraded {
                        if let Err(size) = up.feed(&ubuf[..n]) {
                            too_big = Some(size);
                            break;
                        }
                    }
                    if server.write_all(&ubuf[..n]).await.is_err() {
                        break;
                    }
                }
                _ => break,
            },
            r = server.read(&mut dbuf) => match r {
                Ok(n) if n > 0 => {
                    if upgraded {
                        down.feed(&dbuf[..n]).ok();
                    }
                    if client.write_all(&dbuf[..n]).await.is_err() {
                        break;
                    }
                }
                _ => break,
            },
            _ = ping.tick() => {
                if upgraded && down.at_boundary() && heard.elapsed() >= limits.idle_timeout / 2
                    && client.write_all(&[0x89, 0]).await.is_err()
                {
                    break;
                }
            }
        }
    }
    if let Some(size) = too_big {
        let reason = format!("message of {size} bytes over the limit of {max} bytes");
        TOO_BIG.log(|more| {
            tracing::warn!(
                %peer,
                "{name}: closed a client connection (1009): {reason} ({more} more since the \
                 last such line)"
            );
        });
        close_at_boundary(
            &mut client,
            &mut server,
            &mut down,
            &close_frame(CLOSE_TOO_BIG, &reason),
        )
        .await;
    }
    drop(permit);
}

#[cfg(test)]
mod tests {
    use super::*;

    fn frame(fin: bool, opcode: u8, len: usize, masked: bool) -> Vec<u8> {
        let mut f = vec![if fin { 0x80 | opcode } else { opcode }];
        let m: u8 = if masked { 0x80 } else { 0x00 };
        match len {
            0..=125 => f.push(m | len as u8),
            126..=65535 => {
                f.push(m | 0x7e);
                f.extend_from_slice(&(len as u16).to_be_bytes());
            }
            _ => {
                f.push(m | 0x7f);
                f.extend_from_slice(&(len as u64).to_be_bytes());
            }
        }
        if masked {
            f.extend_from_slice(&[1, 2, 3, 4]);
        }
        f.extend(std::iter::repeat_n(7u8, len));
        f
    }

    #[test]
    fn frames_are_delimited_whatever_the_chunks() {
        let mut stream = frame(true, 1, 5, true);
        stream.extend(frame(true, 2, 300, true));
        stream.extend(frame(true, 9, 0, true));
        stream.extend(frame(true, 2, 70_000, true));
        for chunk in [1, 3, 7, 1000, stream.len()] {
            let mut f = Frames::new(Some(1 << 20));
            let mut boundaries = 0;
            let mut rest: &[u8] = &stream;
            while !rest.is_empty() {
                let take = chunk.min(rest.len());
                let mut part = &rest[..take];
                while !part.is_empty() {
                    let k = f.advance(part).unwrap_or_else(|e| panic!("{e}"));
                    part = &part[k..];
                    if f.at_boundary() {
                        boundaries += 1;
                    }
                }
                rest = &rest[take..];
            }
            assert_eq!(boundaries, 4, "chunks of {chunk}");
        }
    }

    #[test]
    fn a_message_over_the_limit_is_found_from_a_header_or_from_its_fragments() {
        let mut f = Frames::new(Some(1000));
        // A 20 MB frame: refused from its header alone.
        let big = &frame(true, 2, 20_000_000, true)[..14];
        assert_eq!(f.feed(big), Err(20_000_000));
        let mut f = Frames::new(Some(1000));
        let mut s = frame(false, 1, 600, true);
        s.extend(frame(true, 9, 4, true));
        s.extend(frame(true, 0, 600, true));
        assert_eq!(f.feed(&s), Err(1200));
        let mut f = Frames::new(Some(1000));
        let mut s = frame(true, 1, 600, true);
        s.extend(frame(true, 1, 600, true));
        assert_eq!(f.feed(&s), Ok(()));
    }

    #[test]
    fn a_close_frame_carries_its_code_and_a_cut_reason() {
        let f = close_frame(CLOSE_TOO_BIG, "too big");
        assert_eq!(f[..4], [0x88, 9, 0x03, 0xf1]);
        assert_eq!(&f[4..], b"too big");
        let long = "é".repeat(100);
        let f = close_frame(CLOSE_TOO_BIG, &long);
        assert!(f.len() <= 127 && std::str::from_utf8(&f[4..]).is_ok());
    }
}
