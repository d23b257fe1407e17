//! History over Zenoh: `twin/<robot>/history/<stream>?_time=[..]` (Zenoh's time-range syntax,
//! e.g. `_time=[now(-10m)..]`) answered with every recorded telemetry sample of that robot and
//! stream whose receive time (`log_time`) is in the range, oldest first, one reply each, on the
//! history key. Zenoh's own storages ignore `_time`, so the recorder serves it: closed MCAP
//! files through their chunk indexes (only chunks that overlap the range and hold the topic are
//! decompressed), the file still being written through an in-memory window of the recent
//! samples per key.

use std::collections::{HashMap, VecDeque};
use std::path::PathBuf;
use std::sync::Arc;
use std::time::{Duration, SystemTime, UNIX_EPOCH};

use parking_lot::Mutex;

/// A closed recording file and the time span of its messages.
#[derive(Debug, Clone)]
pub struct ClosedFile {
    /// Path.
    pub path: PathBuf,
    /// First and last `log_time`, ns.
    pub span_ns: (u64, u64),
}

/// One recorded sample: log time (ns) and payload.
pub type Recorded = (u64, Arc<[u8]>);

/// The recent samples and the closed files of a recording.
#[derive(Debug, Default)]
pub struct History {
    recent: HashMap<String, VecDeque<Recorded>>,
    closed: Vec<ClosedFile>,
    /// `log_time` of the last message in a closed file.
    closed_until_ns: u64,
    window_ns: u64,
}

/// One history answer: samples (log time ns, payload).
pub type Samples = Vec<Recorded>;

impl History {
    /// A history keeping `window` of recent samples in memory (at least the age of a file).
    #[must_use]
    pub fn new(window: Duration) -> Self {
        Self {
            window_ns: window.as_nanos() as u64,
            ..Self::default()
        }
    }

    /// Remembers a written sample.
    pub fn push(&mut self, key: &str, log_ns: u64, payload: &[u8]) {
        let q = self.recent.entry(key.to_owned()).or_default();
        q.push_back((log_ns, Arc::from(payload)));
        let cutoff = log_ns.saturating_sub(self.window_ns);
        while q.front().is_some_and(|(t, _)| *t < cutoff) {
            q.pop_front();
        }
    }

    /// Registers a closed file.
    pub fn closed(&mut self, file: ClosedFile) {
        self.closed_until_ns = self.closed_until_ns.max(file.span_ns.1);
        self.closed.push(file);
    }

    /// What answers `[from, to]` for `key`: when the in-memory window reaches back to `from`,
    /// the window alone; otherwise the closed files overlapping the range and the recent
    /// samples after the last closed message (so nothing is answered twice).
    #[must_use]
    pub fn plan(&self, key: &str, from_ns: u64, to_ns: u64) -> (Vec<ClosedFile>, Samples, u64) {
        let queue = self.recent.get(key);
        // The window reaches back to the range's start: it alone answers.
        let covered = queue
            .and_then(|q| q.front())
            .is_some_and(|(t, _)| *t <= from_ns);
        let after = if covered { 0 } else { self.closed_until_ns };
        let files = if covered {
            Vec::new()
        } else {
            self.closed
                .iter()
                .filter(|f| f.span_ns.0 <= to_ns && f.span_ns.1 >= from_ns)
                .cloned()
                .collect()
        };
        let recent = queue
            .map(|q| {
                q.iter()
                    .filter(|(t, _)| (after == 0 || *t > after) && *t >= from_ns && *t <= to_ns)
                    .cloned()
                    .collect()
            })
            .unwrap_or_default();
        (files, recent, self.closed_until_ns)
    }
}

/// Samples of `topic` with `log_time` in `[from, to]` (and at most `until`) from a closed file.
pub fn from_file(
    file: &ClosedFile,
    topic: &str,
    from_ns: u64,
    to_ns: u64,
    until_ns: u64,
) -> Result<Samples, String> {
    let bytes = std::fs::read(&file.path).map_err(|e| format!("{}: {e}", file.path.display()))?;
    let summary = mcap::Summary::read(&bytes)
        .map_err(|e| format!("{}: {e}", file.path.display()))?
        .ok_or_else(|| format!("{}: no summary", file.path.display()))?;
    let Some(channel) = summary
        .channels
        .values()
        .find(|c| c.topic == topic)
        .map(|c| c.id)
    else {
        return Ok(Vec::new());
    };
    let mut out = Vec::new();
    for idx in &summary.chunk_indexes {
        if idx.message_end_time < from_ns
            || idx.message_start_time > to_ns
            || !idx.message_index_offsets.contains_key(&channel)
        {
            continue;
        }
        let messages = summary
            .stream_chunk(&bytes, idx)
            .map_err(|e| format!("{}: {e}", file.path.display()))?;
        for m in messages {
            let m = m.map_err(|e| format!("{}: {e}", file.path.display()))?;
            if m.channel.id == channel
                && m.log_time >= from_ns
                && m.log_time <= to_ns
                && m.log_time <= until_ns
            {
                out.push((m.log_time, Arc::from(m.data.as_ref())));
            }
        }
    }
    out.sort_by_key(|s| s.0);
    Ok(out)
}

fn ns_of(t: SystemTime) -> u64 {
    t.duration_since(UNIX_EPOCH)
        .map_or(0, |d| d.as_nanos() as u64)
}

/// The `[from, to]` ns range of a selector's `_time` parameter (absent: everything).
pub fn range_of(parameters: &zenoh::query::Parameters<'_>) -> Result<(u64, u64), String> {
    use zenoh::query::{TimeBound, ZenohParameters};
    match parameters.time_range() {
        None => Ok((0, u64::MAX)),
        Some(Err(e)) => Err(format!(
            "bad _time `{}`: {e} (e.g. _time=[now(-10m)..])",
            parameters.get("_time").unwrap_or_default()
        )),
        Some(Ok(r)) => {
            let r = r.resolve();
            let from = match r.start {
                TimeBound::Inclusive(t) => ns_of(t),
                TimeBound::Exclusive(t) => ns_of(t).saturating_add(1),
                TimeBound::Unbounded => 0,
            };
            let to = match r.end {
                TimeBound::Inclusive(t) => ns_of(t),
                TimeBound::Exclusive(t) => ns_of(t).saturating_sub(1),
                TimeBound::Unbounded => u64::MAX,
            };
            Ok((from, to))
        }
    }
}

/// The shared history of a running recorder.
pub type Shared = Arc<Mutex<History>>;

#[cfg(test)]
mod tests {
    use super::*;

    const S: u64 = 1_000_000_000;

    fn filled(window_s: u64) -> History {
        // 100 s of one sample per second; files closed at 30 s and 60 s.
        let mut h = History::new(Duration::from_secs(window_s));
        for t in 0..100u64 {
            h.push("k", t * S, &t.to_le_bytes());
            if t == 29 || t == 59 {
                h.closed(ClosedFile {
                    path: PathBuf::from(format!("f{t}.mcap")),
                    span_ns: (t.saturating_sub(29) * S, t * S),
                });
            }
        }
        h
    }

    #[test]
    fn a_range_the_window_covers_is_answered_from_memory_alone() {
        let h = filled(120);
        let (files, recent, _) = h.plan("k", 10 * S, 70 * S);
        assert!(files.is_empty());
        let times: Vec<u64> = recent.iter().map(|r| r.0 / S).collect();
        assert_eq!(times, (10..=70).collect::<Vec<_>>());
    }

    #[test]
    fn an_older_range_reads_the_files_and_the_window_after_them() {
        let h = filled(50);
        // The window holds 50..99; the range starts at 10.
        let (files, recent, until) = h.plan("k", 10 * S, 70 * S);
        assert_eq!(files.len(), 2);
        assert_eq!(until, 59 * S);
        let times: Vec<u64> = recent.iter().map(|r| r.0 / S).collect();
        assert_eq!(times, (60..=70).collect::<Vec<_>>());
    }

    #[test]
    fn an_unknown_key_has_no_recent_samples() {
        let h = filled(120);
        let (_, recent, _) = h.plan("other", 0, u64::MAX);
        assert!(recent.is_empty());
    }
}
