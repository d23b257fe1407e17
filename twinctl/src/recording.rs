//! `twinctl recording`: recording files on this machine (no mesh needed).

use std::path::PathBuf;

use anyhow::bail;
use recorder::repair::{check, repair, Checked};

/// `twinctl recording`
#[derive(Debug, clap::Subcommand)]
pub enum RecordingCommand {
    /// Finish MCAP files a killed recorder left without a summary (every complete message up
    /// to the cut kept, chunk indexes, summary and footer written; the file replaced in
    /// place). Finished files are left alone. twin-core does this itself at start for the
    /// files in its `--record` directory.
    Repair {
        /// The files.
        #[arg(required = true)]
        files: Vec<PathBuf>,
    },
}

/// Runs a recording command; fails when a file could not be read or repaired.
pub fn run(command: &RecordingCommand, json: bool) -> anyhow::Result<()> {
    let RecordingCommand::Repair { files } = command;
    let mut table = crate::render::table(&["file", "was", "messages kept", "cut", "bytes"]);
    let mut failed = 0;
    for path in files {
        let row = check(path).and_then(|c| match c {
            Checked::Complete(span) => Ok(serde_json::json!({
                "file": path, "was": "complete", "span_ns": span,
            })),
            Checked::Unfinished => repair(path).map(|r| {
                serde_json::json!({
                    "file": path, "was": "unfinished", "messages": r.messages,
                    "channels": r.channels, "span_ns": r.span_ns, "cut": r.cut,
                    "bytes_before": r.bytes.0, "bytes_after": r.bytes.1,
                })
            }),
        });
        match row {
            Ok(v) if json => println!("{v}"),
            Ok(v) => {
                let s = |k: &str| v.get(k).map_or_else(String::new, ToString::to_string);
                table.add_row(vec![
                    path.display().to_string(),
                    v["was"].as_str().unwrap_or_default().to_owned(),
                    s("messages"),
                    v["cut"].as_str().unwrap_or("-").to_owned(),
                    format!("{} -> {}", s("bytes_before"), s("bytes_after")),
                ]);
            }
            Err(e) => {
                eprintln!("error: {e}");
                failed += 1;
            }
        }
    }
    if !json {
        println!("{table}");
    }
    if failed > 0 {
        bail!("{failed} of {} files could not be repaired", files.len());
    }
    Ok(())
}
