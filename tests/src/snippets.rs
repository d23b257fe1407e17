//! The code blocks of the README and the user guide, as `tests/tests/guide.rs` runs them
//! against a demo mesh.
//!
//! * A block whose info string starts with `sh` or `python` is run, unless the info string
//!   says `norun` (long-running services, commands for another machine: the test counts them
//!   and requires a reason after `norun`, e.g. ```` ```sh norun: builds for 25 minutes ````).
//! * A ```` ```text output ```` block right after a run block shows that block's output:
//!   `TWINMESH_REFRESH_DOCS=1` rewrites it from the run.
//! * Before a block runs, the demo's endpoint `tcp/127.0.0.1:7447` becomes the test mesh's,
//!   its web HMI `http://127.0.0.1:8080` the test twin's, and `target/release/` the tests'
//!   binaries; `twinctl` without flags reaches the mesh through
//!   `ZENOH_CONFIG`.

use std::path::{Path, PathBuf};

/// A fenced code block of a Markdown file.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Block {
    /// The file, from the workspace root.
    pub file: PathBuf,
    /// The line of its opening fence (1-based).
    pub line: usize,
    /// The info string after the fence.
    pub info: String,
    /// The code.
    pub code: String,
    /// The lines (0-based, of the file) of the ```` ```text output ```` block that follows
    /// it: opening and closing fence.
    pub output: Option<(usize, usize)>,
}

impl Block {
    /// The language (the info string's first word).
    #[must_use]
    pub fn language(&self) -> &str {
        self.info.split([' ', ',']).next().unwrap_or("")
    }

    /// Whether the test runs it.
    #[must_use]
    pub fn runs(&self) -> bool {
        matches!(self.language(), "sh" | "python") && !self.info.contains("norun")
    }

    /// Why it is not run, for a `norun` block.
    #[must_use]
    pub fn norun_reason(&self) -> Option<&str> {
        let i = self.info.find("norun")?;
        Some(
            self.info[i + "norun".len()..]
                .trim_start_matches(':')
                .trim(),
        )
    }
}

/// Every fenced block of `text` (the file `file`).
#[must_use]
pub fn blocks(file: &Path, text: &str) -> Vec<Block> {
    let lines: Vec<&str> = text.lines().collect();
    let mut out: Vec<Block> = Vec::new();
    let mut i = 0;
    while i < lines.len() {
        let Some(info) = lines[i].trim_start().strip_prefix("```") else {
            i += 1;
            continue;
        };
        let start = i;
        let mut end = i + 1;
        while end < lines.len() && !lines[end].trim_start().starts_with("```") {
            end += 1;
        }
        let code = lines[start + 1..end.min(lines.len())].join("\n");
        let info = info.trim().to_owned();
        // An output block belongs to the run block just before it (blank lines between).
        if info == "text output" {
            if let Some(prev) = out.last_mut().filter(|b| b.runs() && b.output.is_none()) {
                prev.output = Some((start, end));
            }
        }
        out.push(Block {
            file: file.to_owned(),
            line: start + 1,
            info,
            code,
            output: None,
        });
        i = end + 1;
    }
    out
}

/// The Markdown files whose blocks the test runs: the README and the guide's pages (not the
/// generated reference).
#[must_use]
pub fn files(root: &Path) -> Vec<PathBuf> {
    let mut files = vec![PathBuf::from("README.md")];
    let mut stack = vec![root.join("docs/src")];
    while let Some(dir) = stack.pop() {
        let Ok(entries) = std::fs::read_dir(&dir) else {
            continue;
        };
        for e in entries.flatten() {
            let p = e.path();
            if p.is_dir() {
                if !p.ends_with("reference") {
                    stack.push(p);
                }
            } else if p.extension().is_some_and(|x| x == "md") {
                if let Ok(rel) = p.strip_prefix(root) {
                    files.push(rel.to_owned());
                }
            }
        }
    }
    files.sort();
    files
}

/// `code` as it runs against the test mesh at `endpoint` (its web HMI at `http`) with the
/// binaries in `bin_dir`.
#[must_use]
pub fn localise(code: &str, endpoint: &str, http: &str, bin_dir: &Path) -> String {
    code.replace("tcp/127.0.0.1:7447", endpoint)
        .replace("http://127.0.0.1:8080", http)
        .replace("target/release/", &format!("{}/", bin_dir.display()))
}

/// Rewrites the output blocks of `text` with `outputs` (by the output block's opening line).
#[must_use]
pub fn with_outputs(text: &str, outputs: &[((usize, usize), String)]) -> String {
    let lines: Vec<&str> = text.lines().collect();
    let mut out = Vec::new();
    let mut i = 0;
    while i < lines.len() {
        if let Some(((start, end), new)) = outputs.iter().find(|((s, _), _)| *s == i) {
            out.push(lines[*start].to_owned());
            out.extend(new.trim_end().lines().map(str::to_owned));
            out.push(lines.get(*end).copied().unwrap_or("```").to_owned());
            i = end + 1;
            continue;
        }
        out.push(lines[i].to_owned());
        i += 1;
    }
    let mut s = out.join("\n");
    if text.ends_with('\n') {
        s.push('\n');
    }
    s
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn blocks_their_outputs_and_norun_reasons_are_found() {
        let text = "# x\n\n```sh\ntwinctl robots\n```\n\n```text output\nold\n```\n\n```sh norun: a service\n./demo.sh\n```\n\n```json\n{}\n```\n";
        let b = blocks(Path::new("a.md"), text);
        assert_eq!(b.len(), 4);
        assert!(b[0].runs() && b[0].output == Some((6, 8)) && b[0].code == "twinctl robots");
        assert!(!b[2].runs() && b[2].norun_reason() == Some("a service"));
        assert!(!b[3].runs());
        let new = with_outputs(text, &[((6, 8), "robot-1\nrobot-2\n".into())]);
        assert!(
            new.contains("```text output\nrobot-1\nrobot-2\n```"),
            "{new}"
        );
        assert!(new.ends_with("{}\n```\n"));
    }
}
