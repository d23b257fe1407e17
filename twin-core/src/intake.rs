//! The one telemetry intake of twin-core.
//!
//! One Zenoh subscriber on `fleet/*/telemetry/*` calls [`Intake::receive`] for every sample.
//! The intake drops another shard member's robots by key (before any decoding), checks and
//! decodes the sample once ([`Mirror::check`]), applies it to the mirror (a short critical
//! section, in the callback), and hands the typed sample ([`Arrived`]) to every consumer that
//! wants it: the taps of running executions, the interlocks, the analytics, the web HMI, the
//! recorder. A consumer takes a sample without blocking (a bounded queue, a coalescing mark);
//! what it cannot take is counted per consumer and shown in `twin/@core/<instance>/stats`
//! (`intake`). Nothing here waits on the network: [`Intake::receive`] is a plain function,
//! tested without Zenoh.

use std::sync::atomic::{AtomicU64, Ordering};
use std::sync::Arc;

use protocol::messages::telemetry::Stream;
use protocol::messages::twin::ConsumerStats;
use protocol::{PerStream, Telemetry};
use tokio::sync::mpsc;

use crate::mirror::Mirror;
use crate::shard::Shard;
use crate::taps::Taps;

/// One telemetry sample the intake checked and decoded, shared by every consumer.
#[derive(Debug)]
pub struct Arrived {
    /// The key it arrived on, `fleet/<robot>/telemetry/<stream>`.
    pub key: String,
    /// The robot (the key's, equal to the header's).
    pub robot: String,
    /// The typed document.
    pub doc: Telemetry,
    /// The payload as it arrived (the recorder writes it unchanged).
    pub bytes: Vec<u8>,
    /// The Zenoh timestamp of the publication (the edge's clock), ns since the Unix epoch.
    pub source_ns: Option<u64>,
    /// When twin-core received it, ns since the Unix epoch.
    pub received_ns: u64,
    /// It carried the replay attachment (`twinctl replay`).
    pub replayed: bool,
    /// Recovered from a publisher's cache after its gap was already counted lost: the
    /// mirror's state is newer, so only consumers that keep history (the recorder) take it.
    pub late: bool,
}

impl Arrived {
    /// The stream of the sample.
    #[must_use]
    pub fn stream(&self) -> Stream {
        self.doc.stream()
    }
}

/// A checked sample before it is shared: what a consumer decides on, borrowed (nothing is
/// allocated for a sample no consumer takes whole).
#[derive(Debug, Clone, Copy)]
pub struct Probe<'a> {
    /// The robot (the key's, equal to the header's).
    pub robot: &'a str,
    /// The typed document.
    pub doc: &'a Telemetry,
    /// Recovered late (see [`Arrived::late`]).
    pub late: bool,
}

impl Probe<'_> {
    /// The stream of the sample.
    #[must_use]
    pub fn stream(&self) -> Stream {
        self.doc.stream()
    }
}

/// Something that takes the intake's samples.
pub trait Consumer: Send + Sync + std::fmt::Debug {
    /// The consumer's name in the stats (`taps`, `interlocks`, `analytics`, `hmi`, `recorder`).
    fn name(&self) -> &'static str;

    /// Whether it takes this sample at all (a cheap filter: stream, a model loaded, ...).
    /// By default every live sample (not the late ones).
    fn wants(&self, sample: &Probe<'_>) -> bool {
        !sample.late
    }

    /// Takes the sample from its probe alone, for a consumer that needs nothing more (a
    /// mark): `Some(taken)`; `None` (the default) when it needs the shared sample.
    fn offer_probe(&self, _: &Probe<'_>) -> Option<bool> {
        None
    }

    /// Takes the shared sample without blocking; false when it could not (its queue is
    /// full): the sample is lost for this consumer and counted.
    fn offer(&self, sample: &Arc<Arrived>) -> bool;

    /// The robot left the mirror (evicted after being gone too long): forget what is kept
    /// for it. Never blocks. By default nothing is kept.
    fn forget(&self, _robot: &str) {}
}

/// A cheap filter of a [`Queue`]'s samples.
type Gate = Box<dyn Fn(&Probe<'_>) -> bool + Send + Sync>;

/// A consumer that is a bounded queue of the samples of some streams, optionally gated.
pub struct Queue {
    name: &'static str,
    streams: PerStream<bool>,
    gate: Option<Gate>,
    tx: mpsc::Sender<Arc<Arrived>>,
}

impl std::fmt::Debug for Queue {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Queue")
            .field("name", &self.name)
            .field("streams", &self.streams)
            .finish_non_exhaustive()
    }
}

impl Queue {
    /// A queue of up to `capacity` samples of `streams`, and its receiving end.
    #[must_use]
    pub fn new(
        name: &'static str,
        streams: &[Stream],
        capacity: usize,
    ) -> (Self, mpsc::Receiver<Arc<Arrived>>) {
        let (tx, rx) = mpsc::channel(capacity.max(1));
        let mut wanted = PerStream::default();
        for s in streams {
            wanted[*s] = true;
        }
        (
            Self {
                name,
                streams: wanted,
                gate: None,
                tx,
            },
            rx,
        )
    }

    /// Only samples for which `gate` holds (checked in the callback: keep it cheap).
    #[must_use]
    pub fn gated(mut self, gate: impl Fn(&Probe<'_>) -> bool + Send + Sync + 'static) -> Self {
        self.gate = Some(Box::new(gate));
        self
    }
}

impl Consumer for Queue {
    fn name(&self) -> &'static str {
        self.name
    }

    fn wants(&self, s: &Probe<'_>) -> bool {
        !s.late && self.streams[s.stream()] && self.gate.as_ref().is_none_or(|g| g(s))
    }

    fn offer(&self, s: &Arc<Arrived>) -> bool {
        self.tx.try_send(Arc::clone(s)).is_ok()
    }
}

#[derive(Debug)]
struct Slot {
    consumer: Box<dyn Consumer>,
    delivered: AtomicU64,
    dropped: AtomicU64,
}

impl Slot {
    /// Counts one sample handed over (`taken`) or lost for this consumer.
    fn count(&self, taken: bool, key: &str) {
        if taken {
            self.delivered.fetch_add(1, Ordering::Relaxed);
            return;
        }
        let n = self.dropped.fetch_add(1, Ordering::Relaxed) + 1;
        if n <= 10 || n.is_multiple_of(1000) {
            tracing::warn!(
                consumer = self.consumer.name(),
                dropped = n,
                key,
                "intake: the consumer's queue is full, sample dropped for it"
            );
        }
    }
}

/// What became of one sample.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Outcome {
    /// Another shard member owns the robot: dropped by key, not decoded.
    NotOwned,
    /// Refused (counted by reason in the mirror's rejections).
    Rejected,
    /// Checked, mirrored (unless late) and handed to the consumers.
    Accepted,
}

/// The intake: the mirror and the consumers behind the one telemetry subscriber.
#[derive(Debug)]
pub struct Intake {
    mirror: Arc<Mirror>,
    shard: Arc<Shard>,
    taps: Arc<Taps>,
    consumers: Vec<Slot>,
    new_keys: mpsc::Sender<String>,
    keys_dropped: AtomicU64,
}

/// Keys waiting to be declared before the intake counts drops: each telemetry key is sent once,
/// so a fleet of up to this many keys (13,000 robots x 5 streams) fits even if the declaring
/// task has not run yet.
pub const NEW_KEYS_QUEUE: usize = 65_536;

impl Intake {
    /// An intake feeding `mirror`; the keys it sees for the first time (mirrored, or dropped
    /// for another member) go to `new_keys` to be declared (see the invariant on declared
    /// keys in ARCHITECTURE.md).
    #[must_use]
    pub fn new(
        mirror: Arc<Mirror>,
        shard: Arc<Shard>,
        taps: Arc<Taps>,
        new_keys: mpsc::Sender<String>,
    ) -> Self {
        Self {
            mirror,
            shard,
            taps,
            consumers: Vec::new(),
            new_keys,
            keys_dropped: AtomicU64::new(0),
        }
    }

    /// Queues a key seen for the first time to be declared; counts it when the queue is full.
    fn declare(&self, key: &str) {
        if self.new_keys.try_send(key.to_owned()).is_err() {
            let n = self.keys_dropped.fetch_add(1, Ordering::Relaxed) + 1;
            if n <= 10 || n.is_multiple_of(1000) {
                tracing::warn!(
                    key,
                    dropped = n,
                    "intake: key declaration queue full, `{key}` stays undeclared"
                );
            }
        }
    }

    /// Which robots this instance owns.
    #[must_use]
    pub fn shard(&self) -> &Arc<Shard> {
        &self.shard
    }

    /// Adds a consumer (before the subscriber is declared; at most 64).
    pub fn add(&mut self, consumer: impl Consumer + 'static) {
        assert!(
            self.consumers.len() < 64,
            "the intake takes at most 64 consumers"
        );
        self.consumers.push(Slot {
            consumer: Box::new(consumer),
            delivered: AtomicU64::new(0),
            dropped: AtomicU64::new(0),
        });
    }

    /// Takes one sample that arrived on `key`, stamped `source_ns` by `source` (the
    /// publishing session, see [`crate::mirror::Source`]). Never blocks.
    pub fn receive(
        &self,
        key: &str,
        bytes: &[u8],
        source_ns: Option<u64>,
        source: crate::mirror::Source,
        replayed: bool,
        late: bool,
    ) -> Outcome {
        if self.shard.enabled() {
            // Other members' robots are dropped by key, before any decoding (unless an
            // execution of this instance still follows the robot).
            let robot = protocol::keys::parse(key).and_then(|k| k.robot());
            if robot.is_some_and(|r| !self.shard.owns(r) && !self.taps.watching(r)) {
                // Dropped keys need a declared resource too, or Zenoh matches every one of
                // their samples against every resource.
                if self.shard.note_dropped(key) {
                    self.declare(key);
                }
                return Outcome::NotOwned;
            }
        }
        let received_ns = protocol::time::now_ns();
        let Ok((robot, doc)) = self.mirror.check(key, bytes) else {
            return Outcome::Rejected;
        };
        if late {
            if self.mirror.note_late(robot, &doc, source).is_err() {
                return Outcome::Rejected;
            }
        } else {
            match self
                .mirror
                .apply(robot, &doc, received_ns, replayed, source)
            {
                Ok(true) => self.declare(key),
                Ok(false) => {}
                Err(_) => return Outcome::Rejected,
            }
        }
        let probe = Probe {
            robot,
            doc: &doc,
            late,
        };
        // The consumers that want it (at most 64: a bit each); those that take it from the
        // probe alone are served at once, the others share one sample, built only for them.
        let mut whole: u64 = 0;
        for (i, slot) in self.consumers.iter().enumerate() {
            if !slot.consumer.wants(&probe) {
                continue;
            }
            match slot.consumer.offer_probe(&probe) {
                Some(taken) => slot.count(taken, key),
                None => whole |= 1 << i,
            }
        }
        if whole == 0 {
            return Outcome::Accepted;
        }
        let sample = Arc::new(Arrived {
            key: key.to_owned(),
            robot: robot.to_owned(),
            doc,
            bytes: bytes.to_vec(),
            source_ns,
            received_ns,
            replayed,
            late,
        });
        for (i, slot) in self.consumers.iter().enumerate() {
            if whole & (1 << i) != 0 {
                slot.count(slot.consumer.offer(&sample), key);
            }
        }
        Outcome::Accepted
    }

    /// Tells every consumer that `robot` left the mirror.
    pub fn forget(&self, robot: &str) {
        for slot in &self.consumers {
            slot.consumer.forget(robot);
        }
    }

    /// Delivered and dropped samples per consumer; `keys_undeclared` counts the keys the
    /// declaration queue could not take.
    #[must_use]
    pub fn stats(&self) -> Vec<ConsumerStats> {
        self.consumers
            .iter()
            .map(|s| ConsumerStats {
                name: s.consumer.name().to_owned(),
                delivered: s.delivered.load(Ordering::Relaxed),
                dropped: s.dropped.load(Ordering::Relaxed),
            })
            .collect()
    }

    /// New keys the declaration queue could not take (they stay undeclared).
    #[must_use]
    pub fn keys_undeclared(&self) -> u64 {
        self.keys_dropped.load(Ordering::Relaxed)
    }

    /// Resets the per-consumer counters (benchmarks, with `reset=true` on the stats).
    pub fn reset_counters(&self) {
        for s in &self.consumers {
            s.delivered.store(0, Ordering::Relaxed);
            s.dropped.store(0, Ordering::Relaxed);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::testing::header;
    use protocol::messages::telemetry::{Event, Severity};
    use protocol::RobotKind;

    fn joints(robot: &str, seq: u64) -> (String, Vec<u8>) {
        crate::testing::joints(robot, seq, 0.1)
    }

    fn event(robot: &str, seq: u64, severity: Severity) -> (String, Vec<u8>) {
        let doc = Event {
            header: header(robot, RobotKind::Jetcobot, seq),
            severity,
            code: protocol::EventCode::CommandRejected,
            message: "m".into(),
            tick: seq,
            subject: None,
        };
        (
            protocol::keys::telemetry(robot, Stream::Events),
            protocol::encode(&doc).unwrap_or_default(),
        )
    }

    struct Fixture {
        mirror: Arc<Mirror>,
        shard: Arc<Shard>,
        keys: mpsc::Receiver<String>,
        intake: Intake,
    }

    fn fixture(shard: Shard) -> Fixture {
        let mirror = Arc::new(Mirror::new());
        let shard = Arc::new(shard);
        let (tx, keys) = mpsc::channel(16);
        let intake = Intake::new(
            Arc::clone(&mirror),
            Arc::clone(&shard),
            Arc::new(Taps::default()),
            tx,
        );
        Fixture {
            mirror,
            shard,
            keys,
            intake,
        }
    }

    /// A consumer that keeps every sample, late ones too.
    #[derive(Debug, Default)]
    struct Keep(parking_lot::Mutex<Vec<Arc<Arrived>>>);

    impl Consumer for Arc<Keep> {
        fn name(&self) -> &'static str {
            "keep"
        }
        fn wants(&self, _: &Probe<'_>) -> bool {
            true
        }
        fn offer(&self, s: &Arc<Arrived>) -> bool {
            self.0.lock().push(Arc::clone(s));
            true
        }
    }

    #[test]
    fn a_sample_is_checked_once_mirrored_and_shared_with_each_consumer() {
        let mut f = fixture(Shard::whole("a"));
        let keep = Arc::new(Keep::default());
        f.intake.add(Arc::clone(&keep));
        let (q, mut rx) = Queue::new("events", &[Stream::Events], 8);
        f.intake.add(q);
        let (key, bytes) = joints("j-1", 0);
        assert_eq!(
            f.intake.receive(&key, &bytes, Some(7), None, false, false),
            Outcome::Accepted
        );
        // The mirror holds it, its new key is announced once, the consumers share one sample.
        let state = f.mirror.state("j-1").expect("mirrored");
        assert!((state.joints.position[0] - 0.1).abs() < 1e-12);
        assert_eq!(f.keys.try_recv().ok(), Some(key.clone()));
        let (key2, bytes2) = joints("j-1", 1);
        f.intake.receive(&key2, &bytes2, None, None, false, false);
        assert!(
            f.keys.try_recv().is_err(),
            "a known key is not announced again"
        );
        let kept = keep.0.lock().clone();
        assert_eq!(kept.len(), 2);
        assert_eq!(kept[0].source_ns, Some(7));
        assert_eq!(kept[0].bytes, bytes);
        assert!(matches!(kept[0].doc, Telemetry::Joints(_)));
        // The events queue wanted none of them.
        assert!(rx.try_recv().is_err());
        let (ekey, ebytes) = event("j-1", 0, Severity::Warning);
        f.intake.receive(&ekey, &ebytes, None, None, false, false);
        assert_eq!(rx.try_recv().map(|s| s.stream()).ok(), Some(Stream::Events));
        let stats = f.intake.stats();
        assert_eq!(stats[0].delivered, 3);
        assert_eq!(stats[1].delivered, 1);
    }

    #[test]
    fn bad_input_is_rejected_counted_and_reaches_no_consumer() {
        let mut f = fixture(Shard::whole("a"));
        let keep = Arc::new(Keep::default());
        f.intake.add(Arc::clone(&keep));
        let (key, _) = joints("j-1", 0);
        for (k, bytes) in [
            (key.as_str(), &b"{ not json"[..]),
            ("fleet/j-1/telemetry/bogus", b"{}"),
            ("fleet/j-1/other", b"{}"),
        ] {
            assert_eq!(
                f.intake.receive(k, bytes, None, None, false, false),
                Outcome::Rejected
            );
        }
        // Another robot's document on this robot's key.
        let (_, other) = joints("j-2", 0);
        assert_eq!(
            f.intake.receive(&key, &other, None, None, false, false),
            Outcome::Rejected
        );
        let rejected = f.mirror.summary().rejected;
        assert_eq!(rejected.get("not_json"), Some(&1));
        assert_eq!(rejected.get("unknown_stream"), Some(&1));
        assert_eq!(rejected.get("bad_key"), Some(&1));
        assert_eq!(rejected.get("robot_mismatch"), Some(&1));
        assert!(keep.0.lock().is_empty());
        assert!(f.mirror.state("j-1").is_none());
    }

    #[test]
    fn a_full_queue_drops_for_that_consumer_only_and_counts() {
        let mut f = fixture(Shard::whole("a"));
        let (q, _rx) = Queue::new("slow", &[Stream::Joints], 2);
        f.intake.add(q);
        let keep = Arc::new(Keep::default());
        f.intake.add(Arc::clone(&keep));
        for seq in 0..5 {
            let (key, bytes) = joints("j-1", seq);
            f.intake.receive(&key, &bytes, None, None, false, false);
        }
        let stats = f.intake.stats();
        assert_eq!((stats[0].delivered, stats[0].dropped), (2, 3));
        assert_eq!((stats[1].delivered, stats[1].dropped), (5, 0));
        assert_eq!(f.mirror.summary().received, 5, "the mirror lost nothing");
        f.intake.reset_counters();
        assert_eq!(f.intake.stats()[0].dropped, 0);
    }

    #[test]
    fn late_samples_skip_the_mirror_and_the_live_consumers() {
        let mut f = fixture(Shard::whole("a"));
        let (q, mut rx) = Queue::new("live", &[Stream::Joints], 8);
        f.intake.add(q);
        let keep = Arc::new(Keep::default());
        f.intake.add(Arc::clone(&keep));
        let (key, bytes) = joints("j-1", 3);
        assert_eq!(
            f.intake.receive(&key, &bytes, None, None, false, true),
            Outcome::Accepted
        );
        assert!(f.mirror.state("j-1").is_none());
        assert!(rx.try_recv().is_err());
        assert_eq!(keep.0.lock().len(), 1);
        assert!(keep.0.lock()[0].late);
    }

    #[test]
    fn another_members_robot_is_dropped_by_key_before_decoding() {
        let mut f = fixture(Shard::member("a"));
        f.shard.set_member("b", true);
        let robot = (0..100)
            .map(|i| format!("r-{i}"))
            .find(|r| !f.shard.owns(r))
            .expect("some robot is b's");
        let keep = Arc::new(Keep::default());
        f.intake.add(Arc::clone(&keep));
        let key = protocol::keys::telemetry(&robot, Stream::Joints);
        // Not even decoded: garbage is not rejected, it is not ours.
        assert_eq!(
            f.intake.receive(&key, b"garbage", None, None, false, false),
            Outcome::NotOwned
        );
        assert!(f.mirror.summary().rejected.is_empty());
        assert_eq!(f.shard.dropped(), 1);
        // Its key is declared once.
        assert_eq!(f.keys.try_recv().ok(), Some(key.clone()));
        f.intake.receive(&key, b"garbage", None, None, false, false);
        assert!(f.keys.try_recv().is_err());
        assert!(keep.0.lock().is_empty());
    }

    #[test]
    fn a_replayed_sample_marks_the_state_replayed() {
        let f = fixture(Shard::whole("a"));
        let (key, bytes) = joints("j-1", 0);
        f.intake.receive(&key, &bytes, None, None, true, false);
        assert!(f.mirror.state("j-1").is_some_and(|s| s.replayed));
        let (key, bytes) = joints("j-1", 1);
        f.intake.receive(&key, &bytes, None, None, false, false);
        assert!(f.mirror.state("j-1").is_some_and(|s| !s.replayed));
    }
}
