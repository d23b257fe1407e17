//! Recordings that ROS 2 tools read (`twin-core --record <dir> --record-profile ros2`): the
//! directory is a rosbag2 bag, MCAP storage: `metadata.yaml` (rewritten at every sync, so a
//! bag cut by a kill still lists its files) and MCAP files in the `ros2` profile, each topic
//! of the gateway (`/<ns>/joint_states`, `/<ns>/robot_description`, `/<ns>/odom`, `/tf`,
//! `/tf_static`, `/diagnostics`) a channel of `cdr` messages with its `ros2msg` schema. The
//! messages are the gateway's own ([`crate::convert`]), written as the twin mirrors them.

use std::collections::{BTreeMap, HashMap};
use std::fs::File;
use std::io::BufWriter;
use std::path::{Path, PathBuf};
use std::sync::atomic::Ordering;
use std::sync::mpsc::{Receiver, RecvTimeoutError, SyncSender};
use std::sync::Arc;
use std::time::{Duration, Instant};

use protocol::keys;
use protocol::messages::telemetry::Event;
use serde::Serialize;
use zenoh::Session;

use crate::convert::{self, Source};
use crate::gateway::{GatewayStats, MirrorView, Update, UpdateSink, QUEUE};
use crate::msgs::{
    DiagnosticStatus, JointState, Odometry, RosType, StdString, TfMessage, TransformStamped,
};
use crate::names::Namespaces;

/// A bag could not be written.
#[derive(Debug, thiserror::Error)]
pub enum BagError {
    /// A file of the bag.
    #[error("rosbag2 {path}: {error}")]
    File {
        /// The file.
        path: PathBuf,
        /// Why.
        error: String,
    },
}

fn file_err(path: &Path, e: impl std::fmt::Display) -> BagError {
    BagError::File {
        path: path.to_owned(),
        error: e.to_string(),
    }
}

/// How the bag is cut into files and synced.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct BagConfig {
    /// The bag's directory (created if missing).
    pub dir: PathBuf,
    /// A new MCAP file after this long.
    pub max_file_age: Duration,
    /// A new MCAP file at this size, bytes.
    pub max_file_bytes: u64,
    /// Chunks written and `metadata.yaml` rewritten this often.
    pub sync_interval: Duration,
}

/// One MCAP file of the bag, as `metadata.yaml` lists it.
#[derive(Debug, Clone, Serialize)]
struct FileInfo {
    path: String,
    starting_time: Nanos,
    duration: Span,
    message_count: u64,
}

#[derive(Debug, Clone, Copy, Serialize)]
struct Nanos {
    nanoseconds_since_epoch: u64,
}

/// rosbag2's duration field.
#[derive(Debug, Clone, Copy, Serialize)]
struct Span {
    nanoseconds: u64,
}

#[derive(Debug, Clone, Serialize)]
struct TopicMetadata {
    name: String,
    #[serde(rename = "type")]
    type_name: String,
    serialization_format: &'static str,
    offered_qos_profiles: String,
}

#[derive(Debug, Clone, Serialize)]
struct TopicCount {
    topic_metadata: TopicMetadata,
    message_count: u64,
}

/// Writes a rosbag2 bag: MCAP files in the `ros2` profile and their `metadata.yaml`.
pub struct BagWriter {
    config: BagConfig,
    writer: Option<mcap::Writer<BufWriter<File>>>,
    path: PathBuf,
    opened: Instant,
    /// This file's channel ids and schema ids.
    channels: HashMap<String, u16>,
    schemas: HashMap<String, u16>,
    /// Every topic of the bag: type and message count.
    topics: BTreeMap<String, (String, u64)>,
    files: Vec<FileInfo>,
    seq: u32,
}

impl std::fmt::Debug for BagWriter {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("BagWriter")
            .field("dir", &self.config.dir)
            .field("files", &self.files.len())
            .finish_non_exhaustive()
    }
}

impl BagWriter {
    /// A bag in `config.dir`; the first file opens with the first message.
    ///
    /// # Errors
    /// The directory cannot be made, or already holds a bag.
    pub fn new(config: BagConfig) -> Result<Self, BagError> {
        std::fs::create_dir_all(&config.dir).map_err(|e| file_err(&config.dir, e))?;
        let meta = config.dir.join("metadata.yaml");
        if meta.exists() {
            return Err(file_err(
                &meta,
                "the directory already holds a rosbag2 bag: record into a new one",
            ));
        }
        Ok(Self {
            config,
            writer: None,
            path: PathBuf::new(),
            opened: Instant::now(),
            channels: HashMap::new(),
            schemas: HashMap::new(),
            topics: BTreeMap::new(),
            files: Vec::new(),
            seq: 0,
        })
    }

    fn open(&mut self) -> Result<(), BagError> {
        let name = format!("twinmesh_{}.mcap", self.seq);
        self.seq += 1;
        let path = self.config.dir.join(&name);
        let file = File::options()
            .write(true)
            .create_new(true)
            .open(&path)
            .map_err(|e| file_err(&path, e))?;
        let writer = mcap::WriteOptions::new()
            .profile("ros2")
            .library(format!(
                "twinmesh ros2-gateway {}",
                env!("CARGO_PKG_VERSION")
            ))
            .compression(Some(mcap::Compression::Zstd))
            .chunk_size(Some(1 << 20))
            .create(BufWriter::with_capacity(1 << 20, file))
            .map_err(|e| file_err(&path, e))?;
        tracing::info!(file = %path.display(), "recording (rosbag2)");
        self.files.push(FileInfo {
            path: name,
            starting_time: Nanos {
                nanoseconds_since_epoch: 0,
            },
            duration: Span { nanoseconds: 0 },
            message_count: 0,
        });
        self.writer = Some(writer);
        self.path = path;
        self.opened = Instant::now();
        self.channels.clear();
        self.schemas.clear();
        Ok(())
    }

    fn rotate_if_due(&mut self) -> Result<(), BagError> {
        let big =
            std::fs::metadata(&self.path).is_ok_and(|m| m.len() >= self.config.max_file_bytes);
        if self.writer.is_some() && (self.opened.elapsed() >= self.config.max_file_age || big) {
            self.close_file()?;
        }
        if self.writer.is_none() {
            self.open()?;
        }
        Ok(())
    }

    /// Writes `msg` on `topic` at `log_ns` (ns since the Unix epoch).
    ///
    /// # Errors
    /// The file could not be written.
    pub fn write<T: RosType + Serialize>(
        &mut self,
        topic: &str,
        msg: &T,
        log_ns: u64,
    ) -> Result<(), BagError> {
        self.rotate_if_due()?;
        let path = self.path.clone();
        let data = crate::msgs::to_cdr(msg).map_err(|e| file_err(&path, e))?;
        let Some(w) = self.writer.as_mut() else {
            return Ok(());
        };
        let type_name = T::type_name();
        let channel = if let Some(id) = self.channels.get(topic) {
            *id
        } else {
            let schema = if let Some(id) = self.schemas.get(&type_name) {
                *id
            } else {
                let id = w
                    .add_schema(
                        &type_name,
                        "ros2msg",
                        crate::msgs::schema_text::<T>().as_bytes(),
                    )
                    .map_err(|e| file_err(&path, e))?;
                self.schemas.insert(type_name.clone(), id);
                id
            };
            let id = w
                .add_channel(schema, topic, "cdr", &BTreeMap::new())
                .map_err(|e| file_err(&path, e))?;
            self.channels.insert(topic.to_owned(), id);
            id
        };
        let count = &mut self
            .topics
            .entry(topic.to_owned())
            .or_insert_with(|| (type_name, 0))
            .1;
        *count += 1;
        w.write_to_known_channel(
            &mcap::records::MessageHeader {
                channel_id: channel,
                sequence: u32::try_from(*count).unwrap_or(u32::MAX),
                log_time: log_ns,
                publish_time: log_ns,
            },
            &data,
        )
        .map_err(|e| file_err(&path, e))?;
        if let Some(f) = self.files.last_mut() {
            if f.message_count == 0 {
                f.starting_time.nanoseconds_since_epoch = log_ns;
            }
            f.message_count += 1;
            f.duration.nanoseconds = log_ns.saturating_sub(f.starting_time.nanoseconds_since_epoch);
        }
        Ok(())
    }

    /// Writes the open chunk and rewrites `metadata.yaml`.
    ///
    /// # Errors
    /// A file could not be written.
    pub fn sync(&mut self) -> Result<(), BagError> {
        if let Some(w) = self.writer.as_mut() {
            w.flush().map_err(|e| file_err(&self.path, e))?;
        }
        self.write_metadata()
    }

    fn close_file(&mut self) -> Result<(), BagError> {
        if let Some(mut w) = self.writer.take() {
            w.finish().map_err(|e| file_err(&self.path, e))?;
            tracing::info!(file = %self.path.display(), "recording closed (rosbag2)");
        }
        self.write_metadata()
    }

    /// Closes the bag: the last file's summary, and `metadata.yaml`.
    ///
    /// # Errors
    /// A file could not be written.
    pub fn close(&mut self) -> Result<(), BagError> {
        self.close_file()
    }

    /// `metadata.yaml` (rosbag2's version 5 fields; JSON, which YAML reads), written to a
    /// temporary file and renamed over the old one.
    fn write_metadata(&self) -> Result<(), BagError> {
        let start = self
            .files
            .iter()
            .filter(|f| f.message_count > 0)
            .map(|f| f.starting_time.nanoseconds_since_epoch)
            .min()
            .unwrap_or(0);
        let end = self
            .files
            .iter()
            .map(|f| f.starting_time.nanoseconds_since_epoch + f.duration.nanoseconds)
            .max()
            .unwrap_or(0);
        let topics: Vec<TopicCount> = self
            .topics
            .iter()
            .map(|(name, (type_name, n))| TopicCount {
                topic_metadata: TopicMetadata {
                    name: name.clone(),
                    type_name: type_name.clone(),
                    serialization_format: "cdr",
                    offered_qos_profiles: String::new(),
                },
                message_count: *n,
            })
            .collect();
        let doc = serde_json::json!({
            "rosbag2_bagfile_information": {
                "version": 5,
                "storage_identifier": "mcap",
                "relative_file_paths": self.files.iter().map(|f| f.path.clone()).collect::<Vec<_>>(),
                "duration": {"nanoseconds": end.saturating_sub(start)},
                "starting_time": {"nanoseconds_since_epoch": start},
                "message_count": self.topics.values().map(|(_, n)| n).sum::<u64>(),
                "topics_with_message_count": topics,
                "compression_format": "",
                "compression_mode": "",
                "files": self.files,
            }
        });
        let meta = self.config.dir.join("metadata.yaml");
        let tmp = self.config.dir.join(".metadata.yaml.tmp");
        let text = serde_json::to_string_pretty(&doc).map_err(|e| file_err(&meta, e))?;
        std::fs::write(&tmp, text).map_err(|e| file_err(&tmp, e))?;
        std::fs::rename(&tmp, &meta).map_err(|e| file_err(&meta, e))
    }
}

/// What the recorder thread gets.
enum Input {
    Update(Update),
    Alarm(Event),
    /// Close the bag (the alarm subscriber still holds a sender).
    Stop,
}

/// A running rosbag2 recording of the twin; dropping it closes the bag.
pub struct BagRecorder {
    tx: std::sync::Mutex<Option<SyncSender<Input>>>,
    stats: Arc<GatewayStats>,
    thread: std::sync::Mutex<Option<std::thread::JoinHandle<()>>>,
    _alarms: zenoh::pubsub::Subscriber<()>,
}

impl std::fmt::Debug for BagRecorder {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("BagRecorder").finish_non_exhaustive()
    }
}

impl Drop for BagRecorder {
    fn drop(&mut self) {
        UpdateSink::close(self);
    }
}

impl BagRecorder {
    /// Starts recording into `config.dir`, reading the mirror through `view` and the twin's
    /// alarms on `session`.
    ///
    /// # Errors
    /// The bag cannot be made, or Zenoh failed.
    pub async fn start(
        session: &Session,
        config: BagConfig,
        view: MirrorView,
    ) -> Result<Self, crate::gateway::GatewayError> {
        let sync = config.sync_interval;
        let writer =
            BagWriter::new(config).map_err(|e| crate::gateway::GatewayError::Bag(e.to_string()))?;
        let (tx, rx) = std::sync::mpsc::sync_channel(QUEUE);
        let stats = Arc::new(GatewayStats::default());
        let alarm_tx = tx.clone();
        let alarm_stats = Arc::clone(&stats);
        let alarms = session
            .declare_subscriber(keys::TWIN_ALARMS_ALL)
            .callback(move |sample| {
                if let Ok(e) = protocol::decode::<Event>(&sample.payload().to_bytes()) {
                    if alarm_tx.try_send(Input::Alarm(e)).is_err() {
                        alarm_stats.dropped.fetch_add(1, Ordering::Relaxed);
                    }
                }
            })
            .await
            .map_err(|e| {
                meshlink::LinkError::zenoh(
                    format!("declare subscriber {}", keys::TWIN_ALARMS_ALL),
                    &e,
                )
            })?;
        let thread_stats = Arc::clone(&stats);
        let thread = std::thread::Builder::new()
            .name("rosbag2".into())
            .spawn(move || {
                Recording {
                    writer,
                    view,
                    stats: thread_stats,
                    names: Namespaces::default(),
                    robots: HashMap::new(),
                    statics: Vec::new(),
                }
                .run(&rx, sync);
            })
            .map_err(|e| crate::gateway::GatewayError::Bag(e.to_string()))?;
        Ok(Self {
            tx: std::sync::Mutex::new(Some(tx)),
            stats,
            thread: std::sync::Mutex::new(Some(thread)),
            _alarms: alarms,
        })
    }
}

impl UpdateSink for BagRecorder {
    fn offer(&self, update: Update) -> bool {
        let ok = self.tx.lock().ok().is_some_and(|tx| {
            tx.as_ref()
                .is_some_and(|tx| tx.try_send(Input::Update(update)).is_ok())
        });
        if !ok {
            self.stats.dropped.fetch_add(1, Ordering::Relaxed);
        }
        ok
    }

    fn stats(&self) -> &Arc<GatewayStats> {
        &self.stats
    }

    /// Stops taking updates and closes the bag (the last file's summary, `metadata.yaml`).
    fn close(&self) {
        if let Some(tx) = self.tx.lock().ok().and_then(|mut tx| tx.take()) {
            let _ = tx.send(Input::Stop);
        }
        let thread = self.thread.lock().ok().and_then(|mut t| t.take());
        if let Some(t) = thread {
            let _ = t.join();
        }
    }
}

struct Recording {
    writer: BagWriter,
    view: MirrorView,
    stats: Arc<GatewayStats>,
    names: Namespaces,
    /// Each robot's namespace (`None`: refused).
    robots: HashMap<String, Option<String>>,
    statics: Vec<TransformStamped>,
}

impl Recording {
    fn run(mut self, rx: &Receiver<Input>, sync: Duration) {
        let mut last_sync = Instant::now();
        loop {
            match rx.recv_timeout(sync.saturating_sub(last_sync.elapsed())) {
                Ok(Input::Stop) | Err(RecvTimeoutError::Disconnected) => break,
                Ok(i) => {
                    let r = self.input(i);
                    self.report(r);
                }
                Err(RecvTimeoutError::Timeout) => {}
            }
            if last_sync.elapsed() >= sync {
                let r = self.writer.sync();
                self.report(r);
                last_sync = Instant::now();
            }
        }
        let r = self.writer.close();
        self.report(r);
    }

    fn report(&self, r: Result<(), BagError>) {
        match r {
            Ok(()) => {}
            Err(e) => {
                self.stats.sent(false);
                tracing::error!("{e}");
            }
        }
    }

    fn put<T: RosType + Serialize>(
        &mut self,
        topic: &str,
        msg: &T,
        ns: u64,
    ) -> Result<(), BagError> {
        self.writer.write(topic, msg, ns)?;
        self.stats.sent(true);
        Ok(())
    }

    fn input(&mut self, i: Input) -> Result<(), BagError> {
        let now = protocol::time::now_ns();
        match i {
            Input::Update(Update::Mirrored(robot)) => self.mirrored(&robot, now),
            Input::Update(Update::Event(e)) => {
                self.diagnostic(convert::event_status(&e, Source::Controller), now)
            }
            Input::Alarm(e) => self.diagnostic(convert::event_status(&e, Source::Twin), now),
            Input::Stop => Ok(()),
        }
    }

    fn diagnostic(&mut self, status: DiagnosticStatus, now: u64) -> Result<(), BagError> {
        self.put("/diagnostics", &convert::diagnostics(status, now), now)
    }

    fn mirrored(&mut self, robot: &str, now: u64) -> Result<(), BagError> {
        let Some(state) = (self.view)(robot) else {
            return Ok(());
        };
        let ns = match self.robots.get(robot) {
            Some(Some(ns)) => ns.clone(),
            Some(None) => return Ok(()),
            None => match self.names.claim(robot) {
                Ok(token) => {
                    let ns = format!("/{token}");
                    self.robots.insert(robot.to_owned(), Some(ns.clone()));
                    self.put(
                        &format!("{ns}/robot_description"),
                        &StdString {
                            data: state.kind.urdf().to_owned(),
                        },
                        now,
                    )?;
                    self.statics.push(convert::static_transform(
                        &ns,
                        state.kind,
                        state.last_stamp_ns,
                    ));
                    let statics = TfMessage {
                        transforms: self.statics.clone(),
                    };
                    self.put("/tf_static", &statics, now)?;
                    ns
                }
                Err(e) => {
                    tracing::error!(robot, "not recorded in the rosbag2 bag: {e}");
                    self.robots.insert(robot.to_owned(), None);
                    return Ok(());
                }
            },
        };
        let snap = convert::snapshot(&ns, &state);
        self.put::<JointState>(&format!("{ns}/joint_states"), &snap.joint_state, now)?;
        if let Some((odom, tf)) = snap.odom {
            self.put::<Odometry>(&format!("{ns}/odom"), &odom, now)?;
            self.put(
                "/tf",
                &TfMessage {
                    transforms: vec![tf],
                },
                now,
            )?;
        }
        Ok(())
    }
}
