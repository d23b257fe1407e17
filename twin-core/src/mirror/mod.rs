//! The mirror: the latest state of every robot, fed by telemetry and liveliness.
//!
//! [`Mirror::check`] checks one telemetry sample (key and bytes) and gives the typed document;
//! [`Mirror::apply`] applies a checked one ([`Mirror::ingest`] does both). A sample that fails
//! any check is counted by reason in [`Rejections`] and logged (rate limited), never applied.
//! The mirror does no I/O itself: the twin's intake feeds it.

pub mod admission;
mod apply;
mod rejections;
#[cfg(test)]
mod tests;

use std::collections::{BTreeMap, HashMap, HashSet};

use hdrhistogram::Histogram;
use parking_lot::Mutex;
use protocol::messages::twin::{LatencySummary, TwinState};
use protocol::RobotKind;

pub use admission::{Admission, Source};
pub use rejections::{Rejection, Rejections};

/// Per-robot bookkeeping next to its published state.
#[derive(Debug, Clone)]
pub(crate) struct Entry {
    pub(crate) state: TwinState,
    /// Last `seq` seen per stream.
    pub(crate) last_seq: protocol::PerStream<Option<u64>>,
    /// Tick and stamp of the last joints sample (the twin's dead reckoning of mobile robots).
    pub(crate) last_joints: Option<(u64, u64)>,
    /// The twist command stamp the robot last reported in effect.
    pub(crate) last_command_stamp: Option<u64>,
    /// Stamp and velocity of the rail in the last joints sample.
    pub(crate) last_rail: Option<(u64, f64)>,
    /// The twin's pose estimate of a mobile robot (odometry and the robot's fixes).
    pub(crate) pose_filter: Option<kinematics::localisation::PoseFilter>,
    /// The drive `seq` of the last fix fused.
    pub(crate) last_fix_seq: Option<u64>,
    /// When each stream's last `seq` arrived (twin's clock, ns): the `seq` window grows with
    /// the time since.
    pub(crate) last_seq_ns: protocol::PerStream<u64>,
    /// The source the robot's samples come from (its agent's session), and when the last
    /// one came (twin's clock, ns).
    pub(crate) source: Option<(Source, u64)>,
    /// When the robot's token last appeared (twin's clock, ns).
    pub(crate) announced_ns: u64,
    /// When the robot's token went away (twin's clock, ns); `None` while online.
    pub(crate) offline_since_ns: Option<u64>,
    /// Consecutive impossible readings.
    pub(crate) implausible_run: u64,
}

/// A change of a robot's sensor-fault state, for the alarms.
#[derive(Debug, Clone, PartialEq)]
pub struct SensorFaultEvent {
    /// Robot id.
    pub robot: String,
    /// Robot kind.
    pub kind: RobotKind,
    /// The fault, or `None`: cleared.
    pub fault: Option<protocol::messages::twin::SensorFault>,
}

#[derive(Debug)]
pub(crate) struct Inner {
    pub(crate) robots: HashMap<String, Entry>,
    pub(crate) online: HashSet<String>,
    pub(crate) received: u64,
    pub(crate) lost: u64,
    /// Wiring task progresses taken back from the storage for robots not mirrored yet: a
    /// robot's entry starts with its own.
    pub(crate) restored_tasks: HashMap<String, protocol::messages::wiring::TaskProgress>,
    /// The oldest joints `seq` recovered late for robots with no live joints sample yet (a
    /// take-over's history can come before the first live sample): the robot's mirrored range
    /// starts there.
    pub(crate) late_joints_first: HashMap<String, u64>,
    /// When each robot's token appeared, for robots not mirrored yet (twin's clock, ns).
    pub(crate) announced: HashMap<String, u64>,
    pub(crate) evicted: u64,
    pub(crate) seq_resets: u64,
    pub(crate) stale_stamps: u64,
    /// Sensor-fault changes not yet raised as alarms (bounded: the oldest go first).
    pub(crate) sensor_events: std::collections::VecDeque<SensorFaultEvent>,
}

/// Sensor-fault changes kept for the alarms task.
const SENSOR_EVENTS_QUEUE: usize = 1024;

/// The mirror of every robot.
#[derive(Debug)]
pub struct Mirror {
    inner: Mutex<Inner>,
    rejections: Rejections,
    latency_us: Mutex<Histogram<u64>>,
    admission: Admission,
    /// Woken when a sensor-fault change is queued.
    sensor_wake: tokio::sync::Notify,
    /// Robot models named by telemetry that this process does not know (to fetch).
    wanted_models: Mutex<std::collections::BTreeSet<String>>,
    /// Woken when a model is wanted.
    models_wake: tokio::sync::Notify,
}

/// The most unknown model names waiting to be fetched (a peer inventing names cannot make
/// the twin queue more).
const MAX_WANTED_MODELS: usize = 64;

impl Default for Mirror {
    fn default() -> Self {
        Self::new()
    }
}

/// A summary of the mirror for statistics.
#[derive(Debug, Clone, PartialEq)]
pub struct MirrorSummary {
    /// Robots with telemetry.
    pub robots: u64,
    /// Robots online.
    pub online: u64,
    /// Documents accepted.
    pub received: u64,
    /// Documents missing (seq gaps).
    pub lost: u64,
    /// Rejections by reason.
    pub rejected: BTreeMap<String, u64>,
    /// Emission-to-mirror latency.
    pub latency: LatencySummary,
    /// Admission counters.
    pub admission: protocol::messages::twin::AdmissionStats,
}

impl Mirror {
    /// An empty mirror that takes any robot from any source ([`Admission::open`]: unit tests
    /// and tools that feed it directly).
    #[must_use]
    pub fn new() -> Self {
        Self::with_admission(Admission::open())
    }

    /// An empty mirror with these admission rules.
    #[must_use]
    pub fn with_admission(admission: Admission) -> Self {
        Self {
            admission,
            sensor_wake: tokio::sync::Notify::new(),
            wanted_models: Mutex::new(std::collections::BTreeSet::new()),
            models_wake: tokio::sync::Notify::new(),
            inner: Mutex::new(Inner {
                robots: HashMap::new(),
                online: HashSet::new(),
                received: 0,
                lost: 0,
                restored_tasks: HashMap::new(),
                late_joints_first: HashMap::new(),
                announced: HashMap::new(),
                evicted: 0,
                seq_resets: 0,
                stale_stamps: 0,
                sensor_events: std::collections::VecDeque::new(),
            }),
            rejections: Rejections::default(),
            latency_us: Mutex::new(
                Histogram::new_with_bounds(1, 3_600_000_000, 3).unwrap_or_else(|_| {
                    Histogram::new(3)
                        .unwrap_or_else(|_| unreachable!("3 significant figures is valid"))
                }),
            ),
        }
    }

    /// Checks and applies one telemetry sample received on `key` at `now_ns`; returns true
    /// when this is the first document mirrored on `key`.
    ///
    /// # Errors
    /// The rejection, already counted and logged.
    pub fn ingest(&self, key: &str, bytes: &[u8], now_ns: u64) -> Result<bool, Rejection> {
        self.ingest_marked(key, bytes, now_ns, false)
    }

    /// [`Mirror::ingest`] of a sample that may be a replay (`replayed`: it carried the replay
    /// attachment); the robot's state says whether its latest telemetry was replayed.
    ///
    /// # Errors
    /// The rejection, already counted and logged.
    pub fn ingest_marked(
        &self,
        key: &str,
        bytes: &[u8],
        now_ns: u64,
        replayed: bool,
    ) -> Result<bool, Rejection> {
        let (robot, doc) = self.check(key, bytes)?;
        self.apply(robot, &doc, now_ns, replayed, None)
    }

    /// The admission rules.
    #[must_use]
    pub fn admission(&self) -> &Admission {
        &self.admission
    }

    /// The checks of a telemetry sample that need no mirror state (key layout, stream, codec,
    /// the header's robot, the joint names of its kind): the robot and the typed document.
    ///
    /// # Errors
    /// The rejection, already counted (by reason, and on the robot when it is mirrored) and
    /// logged.
    pub fn check<'k>(
        &self,
        key: &'k str,
        bytes: &[u8],
    ) -> Result<(&'k str, protocol::Telemetry), Rejection> {
        apply::check(key, bytes).inspect_err(|r| {
            self.rejections.record(key, r);
            if let Rejection::Decode(e) = r {
                if let Some(name) = protocol::robots::UnknownKind::name_in(&e.to_string()) {
                    self.want_model(name);
                }
            }
            if let Some(robot) = protocol::keys::parse(key).and_then(|k| k.robot()) {
                if let Some(e) = self.inner.lock().robots.get_mut(robot) {
                    e.state.counters.rejected += 1;
                }
            }
        })
    }

    /// Applies a checked document of `robot` received at `now_ns` from `source` (`replayed`:
    /// it carried the replay attachment); true when it is the first document on its stream.
    ///
    /// # Errors
    /// The admission's refusals (an unannounced, unnamed or one-too-many robot, another
    /// source than the robot's agent, an impossible reading, a stamp from the future) and
    /// [`Rejection::KindMismatch`] when the robot is mirrored as another kind (counted and
    /// logged).
    pub fn apply(
        &self,
        robot: &str,
        doc: &protocol::Telemetry,
        now_ns: u64,
        replayed: bool,
        source: Source,
    ) -> Result<bool, Rejection> {
        apply::apply(self, robot, doc, now_ns, replayed, source).inspect_err(|r| {
            self.rejections.record(&doc.key(), r);
        })
    }

    /// Notes a robot model that telemetry names and this process lacks.
    fn want_model(&self, name: &str) {
        let mut wanted = self.wanted_models.lock();
        if wanted.len() < MAX_WANTED_MODELS && wanted.insert(name.to_owned()) {
            self.models_wake.notify_one();
        }
    }

    /// Waits until a robot model is wanted, then takes every wanted name.
    pub async fn wanted_models(&self) -> Vec<String> {
        loop {
            let taken: Vec<String> = std::mem::take(&mut *self.wanted_models.lock())
                .into_iter()
                .collect();
            if !taken.is_empty() {
                return taken;
            }
            self.models_wake.notified().await;
        }
    }

    /// The sensor-fault changes since the last call (the alarms task raises them).
    pub fn take_sensor_events(&self) -> Vec<SensorFaultEvent> {
        self.inner.lock().sensor_events.drain(..).collect()
    }

    /// Waits until a sensor-fault change is queued.
    pub async fn sensor_events_queued(&self) {
        self.sensor_wake.notified().await;
    }

    /// Forgets the robots gone (offline) longer than the admission's `evict_after` at
    /// `now_ns`; returns their ids (every view forgets them too).
    pub fn evict_gone(&self, now_ns: u64) -> Vec<String> {
        let Some(after) = self.admission.evict_after else {
            return Vec::new();
        };
        let after_ns = u64::try_from(after.as_nanos()).unwrap_or(u64::MAX);
        let mut inner = self.inner.lock();
        let gone: Vec<String> = inner
            .robots
            .iter()
            .filter(|(_, e)| {
                e.offline_since_ns
                    .is_some_and(|t| now_ns.saturating_sub(t) >= after_ns)
            })
            .map(|(r, _)| r.clone())
            .collect();
        for r in &gone {
            inner.robots.remove(r);
            inner.late_joints_first.remove(r);
            inner.restored_tasks.remove(r);
        }
        inner.evicted = inner.evicted.saturating_add(gone.len() as u64);
        gone
    }

    /// Takes note of a checked sample recovered late (older than the mirrored state, which
    /// it does not change): a joints sample older than the first one mirrored extends the
    /// robot's `joints_seq` back (a hand-over's history from the agents' caches).
    ///
    /// # Errors
    /// A robot the mirror would not take (not mirrored and not announced, unnamed, a source
    /// other than its agent's): the sample goes to no consumer.
    pub fn note_late(
        &self,
        robot: &str,
        doc: &protocol::Telemetry,
        source: Source,
    ) -> Result<(), Rejection> {
        apply::admit_late(self, robot, source).inspect_err(|r| {
            self.rejections.record(&doc.key(), r);
        })?;
        if doc.stream() != protocol::messages::telemetry::Stream::Joints {
            return Ok(());
        }
        let seq = doc.header().seq;
        let mut inner = self.inner.lock();
        if let Some(r) = inner
            .robots
            .get_mut(robot)
            .and_then(|e| e.state.counters.joints_seq.as_mut())
        {
            r.first = r.first.min(seq);
            return Ok(());
        }
        inner
            .late_joints_first
            .entry(robot.to_owned())
            .and_modify(|f| *f = (*f).min(seq))
            .or_insert(seq);
        Ok(())
    }

    /// Marks a robot online or offline (its liveliness token appeared or vanished).
    pub fn set_online(&self, robot: &str, online: bool) {
        let now = protocol::time::now_ns();
        let mut inner = self.inner.lock();
        if online {
            inner.online.insert(robot.to_owned());
        } else {
            inner.online.remove(robot);
        }
        if let Some(e) = inner.robots.get_mut(robot) {
            e.state.online = online;
            if online {
                e.announced_ns = now;
                e.offline_since_ns = None;
            } else {
                e.offline_since_ns = Some(now);
            }
        } else if online {
            inner.announced.insert(robot.to_owned(), now);
        } else {
            inner.announced.remove(robot);
            inner.late_joints_first.remove(robot);
        }
    }

    /// Sets (or clears) the robot's wiring task progress in its mirrored state.
    pub fn set_task(&self, robot: &str, task: Option<protocol::messages::wiring::TaskProgress>) {
        if let Some(e) = self.inner.lock().robots.get_mut(robot) {
            e.state.task = task;
        }
    }

    /// Takes back the last wiring task progress of `robot` from the storage, unless the
    /// mirror shows a task of the robot already; true when taken. A robot not mirrored yet
    /// starts with it.
    pub fn restore_task(
        &self,
        robot: &str,
        task: protocol::messages::wiring::TaskProgress,
    ) -> bool {
        let mut inner = self.inner.lock();
        match inner.robots.get_mut(robot) {
            Some(e) if e.state.task.is_some() => false,
            Some(e) => {
                e.state.task = Some(task);
                true
            }
            None => {
                inner.restored_tasks.insert(robot.to_owned(), task);
                true
            }
        }
    }

    /// Forgets every robot for which `keep` is false (a sharded instance lost it); returns how
    /// many were dropped.
    pub fn retain_robots(&self, keep: impl Fn(&str) -> bool) -> usize {
        let mut inner = self.inner.lock();
        let before = inner.robots.len();
        inner.robots.retain(|robot, _| keep(robot));
        inner.restored_tasks.retain(|robot, _| keep(robot));
        inner.late_joints_first.retain(|robot, _| keep(robot));
        before - inner.robots.len()
    }

    /// The state of one robot.
    #[must_use]
    pub fn state(&self, robot: &str) -> Option<TwinState> {
        self.inner.lock().robots.get(robot).map(|e| e.state.clone())
    }

    /// The states of every robot matching `filter`, sorted by robot id.
    #[must_use]
    pub fn states(&self, filter: impl Fn(&TwinState) -> bool) -> Vec<TwinState> {
        let inner = self.inner.lock();
        let mut v: Vec<TwinState> = inner
            .robots
            .values()
            .map(|e| &e.state)
            .filter(|s| filter(s))
            .cloned()
            .collect();
        v.sort_by(|a, b| a.robot.cmp(&b.robot));
        v
    }

    /// Robot ids with telemetry, sorted.
    #[must_use]
    pub fn robot_ids(&self) -> Vec<String> {
        let mut ids: Vec<String> = self.inner.lock().robots.keys().cloned().collect();
        ids.sort();
        ids
    }

    /// Kind of a robot, if mirrored.
    #[must_use]
    pub fn kind(&self, robot: &str) -> Option<RobotKind> {
        self.inner.lock().robots.get(robot).map(|e| e.state.kind)
    }

    /// Counters and latency.
    #[must_use]
    pub fn summary(&self) -> MirrorSummary {
        let (robots, online, received, lost, admission) = {
            let inner = self.inner.lock();
            (
                inner.robots.len() as u64,
                inner.robots.values().filter(|e| e.state.online).count() as u64,
                inner.received,
                inner.lost,
                protocol::messages::twin::AdmissionStats {
                    max_robots: self.admission.max_robots as u64,
                    evict_after_s: self.admission.evict_after.map_or(0, |d| d.as_secs()),
                    evicted: inner.evicted,
                    seq_resets: inner.seq_resets,
                    stale_stamps: inner.stale_stamps,
                    sensor_faults: inner
                        .robots
                        .values()
                        .filter(|e| e.state.sensor_fault.is_some())
                        .count() as u64,
                },
            )
        };
        let h = self.latency_us.lock();
        let ms = |us: u64| us as f64 / 1000.0;
        MirrorSummary {
            robots,
            online,
            received,
            lost,
            rejected: self.rejections.counts(),
            admission,
            latency: LatencySummary {
                count: h.len(),
                p50_ms: ms(h.value_at_quantile(0.5)),
                p99_ms: ms(h.value_at_quantile(0.99)),
                max_ms: ms(h.max()),
            },
        }
    }

    /// Resets the latency histogram and the received/lost/rejected counters (benchmarks).
    pub fn reset_counters(&self) {
        let mut inner = self.inner.lock();
        inner.received = 0;
        inner.lost = 0;
        inner.seq_resets = 0;
        inner.stale_stamps = 0;
        for e in inner.robots.values_mut() {
            e.state.counters = protocol::messages::twin::StreamCounters::default();
        }
        drop(inner);
        self.rejections.reset();
        self.latency_us.lock().reset();
    }

    pub(crate) fn record_latency(&self, latency_ns: u64) {
        self.latency_us
            .lock()
            .saturating_record((latency_ns / 1000).max(1));
    }

    pub(crate) fn lock(&self) -> parking_lot::MutexGuard<'_, Inner> {
        self.inner.lock()
    }
}
