//! Recordings a killed recorder left behind. A recorder stopped by SIGKILL (or a power cut)
//! leaves its last file without a summary or footer, often ending in a chunk whose length is
//! still the placeholder the writer fills in when it closes the chunk: seeking readers (the
//! Python `mcap` library's `make_reader(...).iter_messages()`, and this recorder's history)
//! refuse it. [`check`] tells a finished file from such a one; [`repair`] rewrites one: every
//! message of every complete record up to the cut is kept, in a new file with chunk indexes,
//! a summary and a footer, which replaces the old one atomically (written beside it, synced,
//! renamed over it). [`finish_dir`] does this for every file of a recording directory, as the
//! recorder does at start (and `twinctl recording repair` by hand).

use std::io::BufWriter;
#[cfg(test)]
use std::io::Write;
use std::path::{Path, PathBuf};

use crate::{file_err, RecordError};

/// A recording file as found.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum Checked {
    /// Finished: summary and footer present. The span of its messages' `log_time`, ns (`None`
    /// for a file without messages).
    Complete(Option<(u64, u64)>),
    /// No valid summary or footer (the recorder was killed while writing it).
    Unfinished,
}

/// What [`repair`] did to one file.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Repaired {
    /// The file (repaired in place).
    pub path: PathBuf,
    /// Messages kept.
    pub messages: u64,
    /// Channels kept.
    pub channels: usize,
    /// The span of the kept messages' `log_time`, ns.
    pub span_ns: Option<(u64, u64)>,
    /// Why the reading stopped before the end (the cut), if it did.
    pub cut: Option<String>,
    /// Size before and after, bytes.
    pub bytes: (u64, u64),
}

/// Whether the MCAP file at `path` is finished.
///
/// # Errors
/// The file cannot be read, or is not an MCAP file at all (no magic).
pub fn check(path: &Path) -> Result<Checked, RecordError> {
    let bytes = std::fs::read(path).map_err(|e| file_err(path, e))?;
    if !bytes.starts_with(mcap::MAGIC) {
        return Err(file_err(path, "not an MCAP file (no magic at the start)"));
    }
    Ok(match mcap::Summary::read(&bytes) {
        Ok(Some(summary)) => Checked::Complete(
            summary
                .stats
                .filter(|s| s.message_count > 0)
                .map(|s| (s.message_start_time, s.message_end_time)),
        ),
        Ok(None) | Err(_) => Checked::Unfinished,
    })
}

/// Rewrites the unfinished MCAP file at `path` with every message up to the cut, finished
/// (chunked, zstd, indexed, summary and footer), in place.
///
/// # Errors
/// The file cannot be read or is not MCAP; the repaired copy cannot be written or renamed
/// (the original is then left as it was).
pub fn repair(path: &Path) -> Result<Repaired, RecordError> {
    let bytes = std::fs::read(path).map_err(|e| file_err(path, e))?;
    if !bytes.starts_with(mcap::MAGIC) {
        return Err(file_err(path, "not an MCAP file (no magic at the start)"));
    }
    let tmp = path.with_extension("mcap.repairing");
    let result = rewrite(&bytes, &tmp);
    let (messages, channels, span_ns, cut) = match result {
        Ok(r) => r,
        Err(e) => {
            let _ = std::fs::remove_file(&tmp);
            return Err(e);
        }
    };
    let after = std::fs::metadata(&tmp).map_or(0, |m| m.len());
    std::fs::rename(&tmp, path).map_err(|e| file_err(path, format!("replacing it: {e}")))?;
    if let Some(dir) = path.parent() {
        // The rename itself is durable once the directory is synced.
        if let Ok(d) = std::fs::File::open(dir) {
            let _ = d.sync_all();
        }
    }
    Ok(Repaired {
        path: path.to_owned(),
        messages,
        channels,
        span_ns,
        cut,
        bytes: (bytes.len() as u64, after),
    })
}

/// Messages, channels, span and the cut of a rewrite of `bytes` into `tmp`.
type Rewritten = (u64, usize, Option<(u64, u64)>, Option<String>);

fn rewrite(bytes: &[u8], tmp: &Path) -> Result<Rewritten, RecordError> {
    let file = std::fs::File::create(tmp).map_err(|e| file_err(tmp, e))?;
    let mut writer = mcap::WriteOptions::new()
        .profile("")
        .library(format!(
            "twinmesh recorder {} (repaired)",
            env!("CARGO_PKG_VERSION")
        ))
        .compression(Some(mcap::Compression::Zstd))
        .create(BufWriter::with_capacity(1 << 20, file))
        .map_err(|e| file_err(tmp, e))?;
    // The stream reads record by record to the end without the summary; at the cut it reports
    // the truncated record (or the missing end magic) after the last message before it.
    let stream = mcap::MessageStream::new(bytes).map_err(|e| file_err(tmp, e))?;
    let (mut messages, mut span, mut cut) = (0u64, None::<(u64, u64)>, None);
    let mut channels = std::collections::HashSet::new();
    for m in stream {
        match m {
            Ok(m) => {
                writer.write(&m).map_err(|e| file_err(tmp, e))?;
                channels.insert(m.channel.id);
                messages += 1;
                span = Some(span.map_or((m.log_time, m.log_time), |(a, b)| {
                    (a.min(m.log_time), b.max(m.log_time))
                }));
            }
            Err(e) => {
                cut = Some(e.to_string());
                break;
            }
        }
    }
    writer.finish().map_err(|e| file_err(tmp, e))?;
    let file = writer
        .into_inner()
        .into_inner()
        .map_err(|e| file_err(tmp, e.error()))?;
    file.sync_all().map_err(|e| file_err(tmp, e))?;
    Ok((messages, channels.len(), span, cut))
}

/// One recording file found in a directory, finished or repaired.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Found {
    /// The file.
    pub path: PathBuf,
    /// The span of its messages' `log_time`, ns (`None`: no messages).
    pub span_ns: Option<(u64, u64)>,
    /// What the repair did, when it needed one.
    pub repaired: Option<Repaired>,
}

/// Every `*.mcap` file in `dir`, oldest name first, each finished if it was not; a file that
/// cannot be read or repaired is reported in the errors and skipped.
#[must_use]
pub fn finish_dir(dir: &Path) -> (Vec<Found>, Vec<RecordError>) {
    let mut paths: Vec<PathBuf> = std::fs::read_dir(dir)
        .map(|rd| {
            rd.filter_map(Result::ok)
                .map(|e| e.path())
                .filter(|p| p.extension().is_some_and(|x| x == "mcap"))
                .collect()
        })
        .unwrap_or_default();
    paths.sort();
    let (mut found, mut errors) = (Vec::new(), Vec::new());
    for path in paths {
        let outcome = check(&path).and_then(|c| match c {
            Checked::Complete(span_ns) => Ok(Found {
                path: path.clone(),
                span_ns,
                repaired: None,
            }),
            Checked::Unfinished => repair(&path).map(|r| Found {
                path: path.clone(),
                span_ns: r.span_ns,
                repaired: Some(r),
            }),
        });
        match outcome {
            Ok(f) => found.push(f),
            Err(e) => errors.push(e),
        }
    }
    (found, errors)
}

/// Flushes `w` (a helper for the writer's inner buffer in tests).
#[cfg(test)]
fn flush(w: &mut impl Write) {
    w.flush().unwrap_or_else(|e| panic!("{e}"));
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A file as a killed recorder leaves it: `complete` messages in finished chunks, then a
    /// chunk cut in the middle.
    fn killed_file(path: &Path, complete: u64) -> Vec<u8> {
        let mut buf = Vec::new();
        {
            let mut w = mcap::WriteOptions::new()
                .compression(Some(mcap::Compression::Zstd))
                .chunk_size(Some(64 * 1024))
                .create(std::io::Cursor::new(&mut buf))
                .unwrap_or_else(|e| panic!("{e}"));
            let ch = w
                .add_channel(
                    0,
                    "fleet/r-1/telemetry/joints",
                    "json",
                    &std::collections::BTreeMap::default(),
                )
                .unwrap_or_else(|e| panic!("{e}"));
            for i in 0..complete + 50 {
                let data = format!("{{\"seq\":{i}}}");
                w.write_to_known_channel(
                    &mcap::records::MessageHeader {
                        channel_id: ch,
                        sequence: i as u32,
                        log_time: 1_000 + i,
                        publish_time: 1_000 + i,
                    },
                    data.as_bytes(),
                )
                .unwrap_or_else(|e| panic!("{e}"));
                if i + 1 == complete {
                    w.flush().unwrap_or_else(|e| panic!("{e}"));
                }
            }
            w.finish().unwrap_or_else(|e| panic!("{e}"));
        }
        // Cut inside the chunk after the flush (the summary and the last chunk's end lost).
        let finished = buf.clone();
        let reader = mcap::Summary::read(&finished)
            .unwrap_or_else(|e| panic!("{e}"))
            .unwrap_or_else(|| panic!("no summary"));
        let last = reader
            .chunk_indexes
            .last()
            .unwrap_or_else(|| panic!("no chunk"));
        buf.truncate(last.chunk_start_offset as usize + 40);
        let mut f = std::fs::File::create(path).unwrap_or_else(|e| panic!("{e}"));
        f.write_all(&buf).unwrap_or_else(|e| panic!("{e}"));
        flush(&mut f);
        finished
    }

    #[test]
    fn a_cut_file_is_finished_with_every_complete_message() {
        let dir = std::env::temp_dir().join(format!("twinmesh-repair-{}", std::process::id()));
        let _ = std::fs::remove_dir_all(&dir);
        std::fs::create_dir_all(&dir).unwrap_or_else(|e| panic!("{e}"));
        let path = dir.join("twinmesh-1-0001.mcap");
        killed_file(&path, 300);
        assert_eq!(check(&path).ok(), Some(Checked::Unfinished));
        let (found, errors) = finish_dir(&dir);
        assert!(errors.is_empty(), "{errors:?}");
        let r = found[0]
            .repaired
            .clone()
            .unwrap_or_else(|| panic!("not repaired"));
        assert_eq!((r.messages, r.channels), (300, 1), "{r:?}");
        assert_eq!(r.span_ns, Some((1_000, 1_299)));
        assert!(r.cut.is_some(), "{r:?}");
        // Now a seeking reader takes it, and a second pass leaves it alone.
        assert_eq!(
            check(&path).ok(),
            Some(Checked::Complete(Some((1_000, 1_299))))
        );
        let bytes = std::fs::read(&path).unwrap_or_else(|e| panic!("{e}"));
        let summary = mcap::Summary::read(&bytes)
            .unwrap_or_else(|e| panic!("{e}"))
            .unwrap_or_else(|| panic!("no summary"));
        assert_eq!(summary.stats.map(|s| s.message_count), Some(300));
        let (found, _) = finish_dir(&dir);
        assert!(found[0].repaired.is_none());
        // Not MCAP at all: an error naming the file, nothing written.
        std::fs::write(dir.join("junk.mcap"), b"hello").unwrap_or_else(|e| panic!("{e}"));
        let (_, errors) = finish_dir(&dir);
        assert_eq!(errors.len(), 1);
        assert!(errors[0].to_string().contains("junk.mcap"), "{}", errors[0]);
        let _ = std::fs::remove_dir_all(&dir);
    }
}
