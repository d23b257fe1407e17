//! Taps: a running execution (or any other twin task) watches one robot's telemetry as it
//! arrives, next to the mirror. The telemetry callback offers each sample to the taps of its
//! robot without blocking: a tap whose queue is full loses the sample and counts it.

use std::collections::HashMap;
use std::sync::atomic::{AtomicU64, AtomicUsize, Ordering};
use std::sync::Arc;

use parking_lot::Mutex;

use tokio::sync::mpsc;

use crate::intake::{Arrived, Consumer, Probe};

/// One telemetry sample as a tap sees it: the intake's checked, decoded sample (shared, not
/// decoded again).
pub type TapSample = Arc<Arrived>;

type Senders = Vec<(u64, mpsc::Sender<TapSample>)>;

/// The taps of every robot.
#[derive(Debug, Default)]
pub struct Taps {
    inner: Mutex<HashMap<String, Senders>>,
    active: AtomicUsize,
    next_id: AtomicU64,
    dropped: AtomicU64,
}

/// A tap on one robot; dropping it removes the tap.
#[derive(Debug)]
pub struct Tap {
    taps: Arc<Taps>,
    robot: String,
    id: u64,
    /// The samples.
    pub rx: mpsc::Receiver<TapSample>,
}

impl Drop for Tap {
    fn drop(&mut self) {
        let mut inner = self.taps.inner.lock();
        if let Some(v) = inner.get_mut(&self.robot) {
            v.retain(|(id, _)| *id != self.id);
            if v.is_empty() {
                inner.remove(&self.robot);
            }
        }
        self.taps.active.fetch_sub(1, Ordering::Relaxed);
    }
}

impl Taps {
    /// Taps `robot`'s telemetry, queueing up to `capacity` samples.
    #[must_use]
    pub fn watch(self: &Arc<Self>, robot: &str, capacity: usize) -> Tap {
        let (tx, rx) = mpsc::channel(capacity.max(1));
        let id = self.next_id.fetch_add(1, Ordering::Relaxed);
        self.inner
            .lock()
            .entry(robot.to_owned())
            .or_default()
            .push((id, tx));
        self.active.fetch_add(1, Ordering::Relaxed);
        Tap {
            taps: Arc::clone(self),
            robot: robot.to_owned(),
            id,
            rx,
        }
    }

    /// True when any tap is open (the callback's fast path).
    #[must_use]
    pub fn any(&self) -> bool {
        self.active.load(Ordering::Relaxed) > 0
    }

    /// True when `robot` has an open tap.
    #[must_use]
    pub fn watching(&self, robot: &str) -> bool {
        self.any() && self.inner.lock().contains_key(robot)
    }

    /// Offers a sample to `robot`'s taps; never blocks. False when a tap's queue was full.
    pub fn offer(&self, robot: &str, sample: &TapSample) -> bool {
        let inner = self.inner.lock();
        let mut all = true;
        if let Some(v) = inner.get(robot) {
            for (_, tx) in v {
                if tx.try_send(Arc::clone(sample)).is_err() {
                    self.dropped.fetch_add(1, Ordering::Relaxed);
                    all = false;
                }
            }
        }
        all
    }

    /// Samples lost because a tap's queue was full.
    #[must_use]
    pub fn dropped(&self) -> u64 {
        self.dropped.load(Ordering::Relaxed)
    }
}

/// The taps as a consumer of the twin's intake: the live samples of tapped robots.
#[derive(Debug)]
pub struct TapFeed(pub Arc<Taps>);

impl Consumer for TapFeed {
    fn name(&self) -> &'static str {
        "taps"
    }

    fn wants(&self, s: &Probe<'_>) -> bool {
        !s.late && self.0.any() && self.0.watching(s.robot)
    }

    fn offer(&self, s: &Arc<Arrived>) -> bool {
        self.0.offer(&s.robot, s)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use protocol::messages::telemetry::Stream;

    #[test]
    fn offers_reach_only_open_taps_of_the_robot() {
        let taps = Arc::new(Taps::default());
        assert!(!taps.any());
        let mut a = taps.watch("r1", 2);
        let (key, bytes) = crate::testing::joints("r1", 0, 0.0);
        let s: TapSample = Arc::new(Arrived {
            key,
            robot: "r1".into(),
            doc: protocol::Telemetry::decode(Stream::Joints, &bytes).unwrap(),
            bytes,
            source_ns: None,
            received_ns: 0,
            replayed: false,
            late: false,
        });
        taps.offer("r2", &s);
        taps.offer("r1", &s);
        assert!(a.rx.try_recv().is_ok());
        assert!(a.rx.try_recv().is_err());
        for _ in 0..3 {
            taps.offer("r1", &s);
        }
        assert_eq!(taps.dropped(), 1);
        drop(a);
        assert!(!taps.any());
        taps.offer("r1", &s);
    }
}
