//! The Twinmesh recorder: every message of the mesh (`fleet/**`: telemetry, commands, events;
//! `twin/**`: alarms, diagnoses; `analytics/**`: model announcements) written to MCAP files.
//!
//! * One MCAP channel per key (the topic is the Zenoh key), message encoding `json`; its
//!   schema is the document's JSON Schema (`protocol::schemas`, schema encoding
//!   `jsonschema`), found from the `schema` field of the first document on the key (a
//!   payload that is not a Twinmesh document gets a channel without a schema).
//! * `log_time` is when the recorder received the sample, `publish_time` the sample's Zenoh
//!   timestamp (the sender's clock; the receive time when the sample has none); `sequence`
//!   counts per channel.
//! * Chunked (1 MiB before compression by default), compressed (zstd by default), with the
//!   message indexes and summary a seeking reader uses.
//! * Rotation: a new file when the current one reaches [`RecordConfig::max_file_bytes`] or
//!   [`RecordConfig::max_file_age`]; files are `twinmesh-<unix seconds>-<nnnn>.mcap`.
//! * Fsync policy: every [`RecordConfig::sync_interval`] (1 s by default) the open chunk is
//!   closed, written and `fdatasync`ed. A recorder killed with SIGKILL leaves a file without a
//!   summary whose every chunk up to the last sync is complete: a streaming reader (the Python
//!   `mcap` reader) reads every message up to there, at most one interval is lost. At start
//!   the recorder finishes such files in its directory ([`repair`]: every complete record
//!   kept, summary and footer added) and indexes every file there for history.
//! * History: [`history`] answers `twin/<robot>/history/<stream>?_time=[..]` from the closed
//!   files' chunk indexes and an in-memory window of the recent telemetry (twice the file age,
//!   so it always covers the file being written).
//! * The Zenoh callbacks only `try_send` into a bounded queue ([`QUEUE`] samples); a full
//!   queue drops the sample and counts it ([`RecorderStats::dropped`]); one thread writes.

use std::collections::{BTreeMap, HashMap};
use std::fs::File;
use std::io::{BufWriter, Seek, SeekFrom, Write};
use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicU64, Ordering};
use std::sync::mpsc::{Receiver, RecvTimeoutError, SyncSender, TrySendError};
use std::sync::Arc;
use std::time::{Duration, Instant};

use meshlink::LinkError;
use protocol::ErrorCode;
use zenoh::bytes::Encoding;
use zenoh::Session;

pub mod derived;
pub mod history;
pub mod repair;

/// Samples queued between the Zenoh callbacks and the writer thread.
pub const QUEUE: usize = 200_000;

/// The key expressions recorded.
pub const RECORDED: [&str; 3] = ["fleet/**", "twin/**", "analytics/**"];

/// The key expressions recorded from the recorder's own subscribers when the telemetry comes
/// through the [`Feed`] ([`RecordConfig::telemetry_feed`]).
pub const RECORDED_BESIDE_FEED: [&str; 3] = ["fleet/*/cmd/*", "twin/**", "analytics/**"];

/// A handle that hands samples to a running recorder without blocking (twin-core's intake
/// feeds it the checked telemetry).
#[derive(Debug, Clone)]
pub struct Feed {
    tx: SyncSender<Sample>,
    stats: Arc<RecorderStats>,
}

impl Feed {
    /// Queues one sample received on `key` now (published at `publish_ns`, the Zenoh
    /// timestamp, when known); false when the writer's queue is full (dropped and counted).
    #[must_use]
    pub fn offer(&self, key: &str, payload: Vec<u8>, publish_ns: Option<u64>) -> bool {
        self.stats.received.fetch_add(1, Ordering::Relaxed);
        let log_ns = protocol::time::now_ns();
        let sample = Sample {
            key: key.to_owned(),
            payload,
            log_ns,
            publish_ns: publish_ns.unwrap_or(log_ns),
        };
        if self.tx.try_send(sample).is_ok() {
            true
        } else {
            self.stats.dropped.fetch_add(1, Ordering::Relaxed);
            false
        }
    }
}

/// Chunk compression.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Compression {
    /// None.
    None,
    /// zstd.
    Zstd,
    /// LZ4.
    Lz4,
}

/// Recorder settings.
#[derive(Debug, Clone, PartialEq)]
pub struct RecordConfig {
    /// Directory of the MCAP files.
    pub dir: PathBuf,
    /// Rotate when a file reaches this size, bytes.
    pub max_file_bytes: u64,
    /// Rotate when a file is this old.
    pub max_file_age: Duration,
    /// Close the chunk, write and fsync this often.
    pub sync_interval: Duration,
    /// Uncompressed chunk size, bytes.
    pub chunk_bytes: u64,
    /// Chunk compression.
    pub compression: Compression,
    /// Recent telemetry kept in memory per key for history queries (at least twice the file
    /// age, so it covers the file being written); a range it covers is answered from memory.
    pub history_window: Duration,
    /// Subscribe to the robots' keys with recovery from the edge agents' caches
    /// (`twin-core --recover`).
    pub recover: bool,
    /// The robots' telemetry comes through [`Recorder::feed`] (twin-core's intake, which has
    /// checked it) instead of the recorder's own subscriber; the recorder still subscribes to
    /// the commands, `twin/**` and `analytics/**`.
    pub telemetry_feed: bool,
}

impl RecordConfig {
    /// Defaults: 512 MiB or 1 minute per file (history older than the in-memory window is
    /// read from closed files), sync every second, 1 MiB zstd chunks.
    #[must_use]
    pub fn new(dir: impl Into<PathBuf>) -> Self {
        Self {
            dir: dir.into(),
            max_file_bytes: 512 << 20,
            max_file_age: Duration::from_secs(60),
            sync_interval: Duration::from_secs(1),
            chunk_bytes: 1 << 20,
            compression: Compression::Zstd,
            history_window: Duration::from_secs(120),
            recover: false,
            telemetry_feed: false,
        }
    }
}

/// Recorder errors.
#[derive(Debug, thiserror::Error)]
pub enum RecordError {
    /// Zenoh failed.
    #[error(transparent)]
    Link(#[from] LinkError),
    /// A file could not be created or written.
    #[error("{path}: {message}")]
    File {
        /// The file.
        path: PathBuf,
        /// What failed.
        message: String,
    },
}

fn file_err(path: &Path, e: impl std::fmt::Display) -> RecordError {
    RecordError::File {
        path: path.to_owned(),
        message: e.to_string(),
    }
}

/// Counters of a recorder.
#[derive(Debug, Default)]
pub struct RecorderStats {
    /// Samples received from Zenoh.
    pub received: AtomicU64,
    /// Samples dropped because the queue was full.
    pub dropped: AtomicU64,
    /// Messages written.
    pub written: AtomicU64,
    /// Files started.
    pub files: AtomicU64,
    /// Write errors (the recorder keeps going with a new file).
    pub errors: AtomicU64,
    /// Files an earlier run left unfinished, finished at start ([`repair`]).
    pub repaired: AtomicU64,
}

/// One recorded sample.
#[derive(Debug)]
pub struct Sample {
    /// Key.
    pub key: String,
    /// Payload.
    pub payload: Vec<u8>,
    /// Receive time, ns since the Unix epoch.
    pub log_ns: u64,
    /// Publish time (Zenoh timestamp), ns since the Unix epoch.
    pub publish_ns: u64,
}

/// A file shared between the MCAP writer and the fsync of the policy.
#[derive(Debug, Clone)]
struct SharedFile(Arc<File>);

impl Write for SharedFile {
    fn write(&mut self, buf: &[u8]) -> std::io::Result<usize> {
        (&*self.0).write(buf)
    }
    fn flush(&mut self) -> std::io::Result<()> {
        (&*self.0).flush()
    }
}

impl Seek for SharedFile {
    fn seek(&mut self, pos: SeekFrom) -> std::io::Result<u64> {
        (&*self.0).seek(pos)
    }
}

/// The MCAP files of one recording: the current file and its channels.
pub struct McapSink {
    config: RecordConfig,
    writer: Option<mcap::Writer<BufWriter<SharedFile>>>,
    file: Option<Arc<File>>,
    path: PathBuf,
    opened: Instant,
    channels: HashMap<String, (u16, u32)>,
    schemas: HashMap<String, u16>,
    seq: u64,
    stats: Arc<RecorderStats>,
    history: Option<history::Shared>,
    deriver: derived::Deriver,
}

impl std::fmt::Debug for McapSink {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("McapSink")
            .field("path", &self.path)
            .field("channels", &self.channels.len())
            .finish_non_exhaustive()
    }
}

impl McapSink {
    /// A sink writing into `config.dir` (created if missing); the first file opens with the
    /// first message.
    pub fn new(config: RecordConfig, stats: Arc<RecorderStats>) -> Result<Self, RecordError> {
        std::fs::create_dir_all(&config.dir).map_err(|e| file_err(&config.dir, e))?;
        Ok(Self {
            config,
            writer: None,
            file: None,
            path: PathBuf::new(),
            opened: Instant::now(),
            channels: HashMap::new(),
            schemas: HashMap::new(),
            seq: 0,
            stats,
            history: None,
            deriver: derived::Deriver::default(),
        })
    }

    /// Keeps `history` up to date (recent telemetry, closed files).
    #[must_use]
    pub fn with_history(mut self, history: history::Shared) -> Self {
        self.history = Some(history);
        self
    }

    /// The file being written, if one is open.
    #[must_use]
    pub fn current(&self) -> Option<&Path> {
        self.writer.as_ref().map(|_| self.path.as_path())
    }

    fn open(&mut self) -> Result<(), RecordError> {
        let start = std::time::SystemTime::now()
            .duration_since(std::time::UNIX_EPOCH)
            .map_or(0, |d| d.as_secs());
        // A new name: a restart within the same second must not overwrite an earlier run's.
        let (path, file) = loop {
            self.seq += 1;
            let path = self
                .config
                .dir
                .join(format!("twinmesh-{start}-{:04}.mcap", self.seq));
            match File::options().write(true).create_new(true).open(&path) {
                Ok(f) => break (path, Arc::new(f)),
                Err(e) if e.kind() == std::io::ErrorKind::AlreadyExists => {}
                Err(e) => return Err(file_err(&path, e)),
            }
        };
        let compression = match self.config.compression {
            Compression::None => None,
            Compression::Zstd => Some(mcap::Compression::Zstd),
            Compression::Lz4 => Some(mcap::Compression::Lz4),
        };
        let writer = mcap::WriteOptions::new()
            .profile("")
            .library(format!("twinmesh recorder {}", env!("CARGO_PKG_VERSION")))
            .compression(compression)
            .chunk_size(Some(self.config.chunk_bytes))
            .create(BufWriter::with_capacity(
                1 << 20,
                SharedFile(Arc::clone(&file)),
            ))
            .map_err(|e| file_err(&path, e))?;
        tracing::info!(file = %path.display(), "recording");
        self.writer = Some(writer);
        self.file = Some(file);
        self.path = path;
        self.opened = Instant::now();
        self.channels.clear();
        self.schemas.clear();
        self.deriver.new_file();
        self.stats.files.fetch_add(1, Ordering::Relaxed);
        Ok(())
    }

    /// Closes the current file (summary and footer written, synced).
    pub fn close(&mut self) -> Result<(), RecordError> {
        if let Some(mut w) = self.writer.take() {
            let summary = w.finish().map_err(|e| file_err(&self.path, e))?;
            drop(w);
            if let Some(f) = self.file.take() {
                f.sync_all().map_err(|e| file_err(&self.path, e))?;
            }
            if let (Some(h), Some(stats)) = (&self.history, summary.stats) {
                h.lock().closed(history::ClosedFile {
                    path: self.path.clone(),
                    span_ns: (stats.message_start_time, stats.message_end_time),
                });
            }
            tracing::info!(file = %self.path.display(), "recording closed");
        }
        Ok(())
    }

    /// Ends the open chunk, writes it and `fdatasync`s the file (the fsync policy).
    pub fn sync(&mut self) -> Result<(), RecordError> {
        if let Some(w) = self.writer.as_mut() {
            w.flush().map_err(|e| file_err(&self.path, e))?;
            if let Some(f) = &self.file {
                f.sync_data().map_err(|e| file_err(&self.path, e))?;
            }
        }
        Ok(())
    }

    fn rotate_if_due(&mut self) -> Result<(), RecordError> {
        let due = self.file.as_ref().is_some_and(|f| {
            self.opened.elapsed() >= self.config.max_file_age
                || f.metadata()
                    .is_ok_and(|m| m.len() >= self.config.max_file_bytes)
        });
        if due {
            self.close()?;
        }
        if self.writer.is_none() {
            self.open()?;
        }
        Ok(())
    }

    /// The schema of a payload's document in this file (added on first use; 0: none).
    fn schema_id(
        w: &mut mcap::Writer<BufWriter<SharedFile>>,
        schemas: &mut HashMap<String, u16>,
        payload: &[u8],
        path: &Path,
    ) -> Result<u16, RecordError> {
        let Some((name, _)) = protocol::codec::probe(payload) else {
            return Ok(0);
        };
        if let Some(id) = schemas.get(&name) {
            return Ok(*id);
        }
        let id = if let Some(js) = protocol::schemas::by_name(&name) {
            w.add_schema(&name, "jsonschema", js.to_string().as_bytes())
                .map_err(|e| file_err(path, e))?
        } else {
            0
        };
        schemas.insert(name, id);
        Ok(id)
    }

    /// The id of a derived message's Foxglove schema in this file (added on first use).
    fn foxglove_schema_id(
        w: &mut mcap::Writer<BufWriter<SharedFile>>,
        schemas: &mut HashMap<String, u16>,
        schema: &::foxglove::Schema,
        path: &Path,
    ) -> Result<u16, RecordError> {
        if let Some(id) = schemas.get(&schema.name) {
            return Ok(*id);
        }
        let id = w
            .add_schema(&schema.name, &schema.encoding, &schema.data)
            .map_err(|e| file_err(path, e))?;
        schemas.insert(schema.name.clone(), id);
        Ok(id)
    }

    /// Writes one sample, and the visual channels derived from it ([`derived`]).
    pub fn write(&mut self, s: &Sample) -> Result<(), RecordError> {
        self.rotate_if_due()?;
        self.put(&s.key, &s.payload, s.log_ns, s.publish_ns, None)?;
        self.stats.written.fetch_add(1, Ordering::Relaxed);
        if let Some(h) = &self.history {
            if s.key.contains("/telemetry/") {
                h.lock().push(&s.key, s.log_ns, &s.payload);
            }
        }
        for d in self.deriver.derive(&s.key, &s.payload, s.log_ns) {
            self.put(
                &d.topic,
                &d.payload,
                s.log_ns,
                s.log_ns,
                Some((&d.schema, &d.message_encoding)),
            )?;
        }
        Ok(())
    }

    /// Writes one message on `key`'s channel (created on first use with the document's
    /// schema, or the named Foxglove schema).
    fn put(
        &mut self,
        key: &str,
        payload: &[u8],
        log_ns: u64,
        publish_ns: u64,
        foxglove: Option<(&::foxglove::Schema, &str)>,
    ) -> Result<(), RecordError> {
        let path = self.path.clone();
        let Some(w) = self.writer.as_mut() else {
            return Ok(());
        };
        if !self.channels.contains_key(key) {
            let (schema_id, encoding) = if let Some((schema, encoding)) = foxglove {
                (
                    Self::foxglove_schema_id(w, &mut self.schemas, schema, &path)?,
                    encoding,
                )
            } else {
                (
                    Self::schema_id(w, &mut self.schemas, payload, &path)?,
                    "json",
                )
            };
            let id = w
                .add_channel(schema_id, key, encoding, &BTreeMap::new())
                .map_err(|e| file_err(&path, e))?;
            self.channels.insert(key.to_owned(), (id, 0));
        }
        let Some(channel) = self.channels.get_mut(key) else {
            return Ok(());
        };
        channel.1 = channel.1.wrapping_add(1);
        w.write_to_known_channel(
            &mcap::records::MessageHeader {
                channel_id: channel.0,
                sequence: channel.1,
                log_time: log_ns,
                publish_time: publish_ns,
            },
            payload,
        )
        .map_err(|e| file_err(&path, e))
    }
}

/// The writer thread: samples from `rx` into the sink, syncing on the policy's interval;
/// returns when every sender is gone, after closing the file.
fn write_loop(rx: &Receiver<Sample>, mut sink: McapSink) {
    let interval = sink.config.sync_interval;
    let mut last_sync = Instant::now();
    let report = |r: Result<(), RecordError>, sink: &mut McapSink| {
        if let Err(e) = r {
            sink.stats.errors.fetch_add(1, Ordering::Relaxed);
            tracing::error!("recording: {e}; starting a new file");
            sink.writer = None;
            sink.file = None;
        }
    };
    loop {
        match rx.recv_timeout(interval.saturating_sub(last_sync.elapsed())) {
            Ok(s) => {
                let r = sink.write(&s);
                report(r, &mut sink);
            }
            Err(RecvTimeoutError::Timeout) => {}
            Err(RecvTimeoutError::Disconnected) => break,
        }
        if last_sync.elapsed() >= interval {
            let r = sink.sync();
            report(r, &mut sink);
            last_sync = Instant::now();
        }
    }
    let r = sink.close();
    report(r, &mut sink);
}

/// A running recorder: its subscribers and writer thread. Dropping it stops the recording
/// and closes the file.
pub struct Recorder {
    subscribers: Vec<meshlink::recovery::TelemetrySubscriber>,
    _history: zenoh::query::Queryable<()>,
    history_task: tokio::task::JoinHandle<()>,
    sender: Option<SyncSender<Sample>>,
    thread: Option<std::thread::JoinHandle<()>>,
    /// Counters.
    pub stats: Arc<RecorderStats>,
}

impl std::fmt::Debug for Recorder {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Recorder").finish_non_exhaustive()
    }
}

fn ntp64_to_ns(t: &zenoh::time::Timestamp) -> u64 {
    let d = t.get_time().to_duration();
    d.as_nanos() as u64
}

impl Recorder {
    /// The handle that feeds this recorder samples from elsewhere ([`RecordConfig::telemetry_feed`]).
    #[must_use]
    pub fn feed(&self) -> Option<Feed> {
        self.sender.as_ref().map(|tx| Feed {
            tx: tx.clone(),
            stats: Arc::clone(&self.stats),
        })
    }

    /// Subscribes to [`RECORDED`] on `session` (or [`RECORDED_BESIDE_FEED`]) and starts
    /// writing into `config.dir`.
    pub async fn start(session: &Session, config: RecordConfig) -> Result<Self, RecordError> {
        let stats = Arc::new(RecorderStats::default());
        let history: history::Shared = Arc::new(parking_lot::Mutex::new(history::History::new(
            config.history_window.max(config.max_file_age * 2),
        )));
        let recover = config.recover;
        let recorded = if config.telemetry_feed {
            RECORDED_BESIDE_FEED
        } else {
            RECORDED
        };
        // Files a killed recorder left here: finished (repaired in place) and indexed, so the
        // history answers for the time before the crash too.
        if config.dir.is_dir() {
            let (found, errors) = repair::finish_dir(&config.dir);
            for e in errors {
                tracing::warn!("recording left by an earlier run not usable: {e}");
            }
            let mut h = history.lock();
            for f in found {
                if let Some(r) = &f.repaired {
                    stats.repaired.fetch_add(1, Ordering::Relaxed);
                    tracing::info!(
                        file = %f.path.display(),
                        messages = r.messages,
                        cut = r.cut.as_deref().unwrap_or("none"),
                        "finished a recording an earlier run left unfinished"
                    );
                }
                if let Some(span_ns) = f.span_ns {
                    h.closed(history::ClosedFile {
                        path: f.path,
                        span_ns,
                    });
                }
            }
        }
        let sink = McapSink::new(config, Arc::clone(&stats))?.with_history(Arc::clone(&history));
        let (tx, rx) = std::sync::mpsc::sync_channel::<Sample>(QUEUE);
        let thread = std::thread::Builder::new()
            .name("recorder".into())
            .spawn(move || write_loop(&rx, sink))
            .map_err(|e| file_err(Path::new("recorder thread"), e))?;
        let mut subscribers = Vec::new();
        for key in recorded {
            let tx = tx.clone();
            let st = Arc::clone(&stats);
            let callback = move |s: zenoh::sample::Sample, _: meshlink::recovery::Arrival| {
                st.received.fetch_add(1, Ordering::Relaxed);
                let log_ns = protocol::time::now_ns();
                let sample = Sample {
                    key: s.key_expr().as_str().to_owned(),
                    payload: s.payload().to_bytes().into_owned(),
                    log_ns,
                    publish_ns: s.timestamp().map_or(log_ns, ntp64_to_ns),
                };
                match tx.try_send(sample) {
                    Ok(()) => {}
                    Err(TrySendError::Full(_) | TrySendError::Disconnected(_)) => {
                        st.dropped.fetch_add(1, Ordering::Relaxed);
                    }
                }
            };
            // The robots' keys through a recovering subscriber when asked: what a partition
            // held back is recorded when the link returns.
            let recover = recover && key.starts_with("fleet/");
            subscribers.push(
                meshlink::recovery::subscribe_telemetry(session, key, recover, callback).await?,
            );
        }
        let (qtx, mut qrx) = tokio::sync::mpsc::unbounded_channel::<zenoh::query::Query>();
        let queryable = session
            .declare_queryable(protocol::keys::TWIN_HISTORY_ALL)
            .callback(move |q| {
                let _ = qtx.send(q);
            })
            .await
            .map_err(|e| LinkError::zenoh("declare history queryable", &e))?;
        let id = *session.new_timestamp().get_id();
        let history_task = tokio::spawn(async move {
            while let Some(q) = qrx.recv().await {
                let h = Arc::clone(&history);
                tokio::spawn(async move { answer(&h, q, id).await });
            }
        });
        Ok(Self {
            subscribers,
            _history: queryable,
            history_task,
            sender: Some(tx),
            thread: Some(thread),
            stats,
        })
    }
}

async fn reply_error(q: &zenoh::query::Query, code: ErrorCode, message: String) {
    let doc = protocol::messages::twin::ErrorReply { code, message };
    if let Ok(bytes) = protocol::encode(&doc) {
        let _ = q
            .reply_err(bytes)
            .encoding(Encoding::APPLICATION_JSON)
            .await;
    }
}

/// Answers one history query: one reply per sample, timestamped with its recorded
/// `log_time` (the time the range selects on).
async fn answer(history: &history::Shared, q: zenoh::query::Query, id: zenoh::time::TimestampId) {
    let key = q.key_expr().as_str().to_owned();
    let (robot, stream) = match protocol::keys::parse(&key) {
        Some(protocol::keys::ParsedKey::History { robot, stream })
            if !robot.contains('*') && stream.map_or_else(|c| !c.contains('*'), |_| true) =>
        {
            (robot, stream)
        }
        _ => {
            return reply_error(
                &q,
                ErrorCode::BadRequest,
                format!(
                    "ask `twin/<robot>/history/<stream>` for one robot and stream, not `{key}`"
                ),
            )
            .await
        }
    };
    let stream = match stream {
        Ok(s) => s,
        Err(chunk) => {
            return reply_error(
                &q,
                ErrorCode::BadRequest,
                protocol::catalogue::UnknownStream(chunk.to_owned()).to_string(),
            )
            .await
        }
    };
    let (from, to) = match history::range_of(q.parameters()) {
        Ok(r) => r,
        Err(e) => return reply_error(&q, ErrorCode::BadParameters, e).await,
    };
    let topic = protocol::keys::telemetry(robot, stream);
    let (files, recent, until) = history.lock().plan(&topic, from, to);
    let found = tokio::task::spawn_blocking(move || {
        let mut all = Vec::new();
        for f in &files {
            all.extend(history::from_file(f, &topic, from, to, until)?);
        }
        all.extend(recent);
        Ok::<_, String>(all)
    })
    .await;
    match found {
        Ok(Ok(samples)) => {
            for (log_ns, payload) in samples {
                let stamp = zenoh::time::Timestamp::new(
                    zenoh::time::NTP64::from(Duration::from_nanos(log_ns)),
                    id,
                );
                if let Err(e) = q
                    .reply(key.as_str(), payload.as_ref())
                    .encoding(Encoding::APPLICATION_JSON)
                    .timestamp(stamp)
                    .await
                {
                    tracing::warn!("history reply: {e}");
                    return;
                }
            }
        }
        Ok(Err(e)) => reply_error(&q, ErrorCode::Storage, e).await,
        Err(e) => reply_error(&q, ErrorCode::Internal, e.to_string()).await,
    }
}

impl Drop for Recorder {
    fn drop(&mut self) {
        self.history_task.abort();
        // Undeclare first (the callbacks hold senders), then let the thread drain and close.
        self.subscribers.clear();
        self.sender = None;
        if let Some(t) = self.thread.take() {
            let _ = t.join();
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_sink_writes_channels_with_schemas_and_rotates() {
        let dir = std::env::temp_dir().join(format!("twinmesh-rec-{}", std::process::id()));
        let _ = std::fs::remove_dir_all(&dir);
        let mut config = RecordConfig::new(&dir);
        config.max_file_bytes = 4096;
        config.chunk_bytes = 1024;
        let stats = Arc::new(RecorderStats::default());
        let mut sink = McapSink::new(config, Arc::clone(&stats)).unwrap();
        let doc = protocol::messages::command::EStop {
            header: protocol::messages::command::CommandHeader::now("test"),
            engage: true,
            reason: "x".repeat(200),
        };
        let payload = protocol::encode(&doc).unwrap();
        for i in 0..100u64 {
            sink.write(&Sample {
                key: format!("fleet/r{}/cmd/estop", i % 3),
                payload: payload.clone(),
                log_ns: i,
                publish_ns: i,
            })
            .unwrap();
        }
        sink.write(&Sample {
            key: "fleet/x/raw".into(),
            payload: b"not json".to_vec(),
            log_ns: 100,
            publish_ns: 100,
        })
        .unwrap();
        sink.close().unwrap();
        assert_eq!(stats.written.load(Ordering::Relaxed), 101);
        let mut files: Vec<PathBuf> = std::fs::read_dir(&dir)
            .unwrap()
            .map(|e| e.unwrap().path())
            .collect();
        files.sort();
        assert!(files.len() > 1, "rotated by size: {files:?}");
        let mut total = 0;
        for f in &files {
            let bytes = std::fs::read(f).unwrap();
            for m in mcap::MessageStream::new(&bytes).unwrap() {
                let m = m.unwrap();
                if m.channel.topic.ends_with("estop") {
                    let s = m.channel.schema.as_ref().unwrap();
                    assert_eq!(s.name, "twinmesh.estop");
                    assert_eq!(s.encoding, "jsonschema");
                    assert_eq!(m.channel.message_encoding, "json");
                } else {
                    assert!(m.channel.schema.is_none());
                }
                total += 1;
            }
        }
        assert_eq!(total, 101);
        let _ = std::fs::remove_dir_all(&dir);
    }
}
