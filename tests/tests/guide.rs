//! (Integration tests unwrap freely: a panic is the failure report.)
#![allow(clippy::unwrap_used)]
//! Every command and code snippet of the README and the user guide runs against a demo mesh
//! (what demo.sh runs: a recording twin with the web HMI, the four robots and the model
//! registry, on free ports), so the docs cannot drift from the code
//! (`twinmesh_tests::snippets` says which blocks run and how). `TWINMESH_REFRESH_DOCS=1`
//! rewrites the output blocks from the runs.

use std::path::Path;
use std::time::{Duration, Instant};

use twinmesh_tests::snippets::{blocks, files, localise, with_outputs, Block};
use twinmesh_tests::{bin_dir, session, wait_mirrored, workspace_root, Mesh};

/// How long one block may run.
const BLOCK_TIMEOUT: Duration = Duration::from_secs(180);

/// A scratch directory that looks like the repository (its top-level entries linked), so that
/// a snippet's `deploy/...` runs and the files it writes stay out of the checkout.
fn workdir() -> std::path::PathBuf {
    let dir = twinmesh_tests::scratch_dir("guide");
    for e in std::fs::read_dir(workspace_root()).unwrap().flatten() {
        let name = e.file_name();
        // The demo's logs are the test twin's own (below), not the checkout's.
        if name == "target" || name == "demo-logs" || name.to_string_lossy().starts_with('.') {
            continue;
        }
        std::os::unix::fs::symlink(e.path(), dir.join(&name)).unwrap();
    }
    dir
}

/// Runs `block` in `dir`; its combined output, or why it failed.
fn run(block: &Block, dir: &Path, mesh: &Local, config: &Path) -> Result<String, String> {
    let code = localise(&block.code, &mesh.endpoint, &mesh.http, &bin_dir());
    let (program, file) = match block.language() {
        "python" => ("python3", dir.join("snippet.py")),
        _ => ("bash", dir.join("snippet.sh")),
    };
    let code = if program == "bash" {
        format!("set -euo pipefail\n{code}\n")
    } else {
        code
    };
    std::fs::write(&file, code).unwrap();
    let path = format!(
        "{}:{}",
        bin_dir().display(),
        std::env::var("PATH").unwrap_or_default()
    );
    let mut child = std::process::Command::new(program)
        .arg(&file)
        .current_dir(dir)
        .env("PATH", path)
        .env("ZENOH_CONFIG", config)
        // The outputs shown are what a user sees: errors without Rust backtraces.
        .env("RUST_BACKTRACE", "0")
        .env("RUST_LIB_BACKTRACE", "0")
        .stdout(std::process::Stdio::piped())
        .stderr(std::process::Stdio::piped())
        .spawn()
        .map_err(|e| format!("{program}: {e}"))?;
    let t0 = Instant::now();
    let status = loop {
        if let Some(s) = child.try_wait().unwrap() {
            break s;
        }
        if t0.elapsed() > BLOCK_TIMEOUT {
            let _ = child.kill();
            let _ = child.wait();
            return Err(format!("did not finish within {BLOCK_TIMEOUT:?}"));
        }
        std::thread::sleep(Duration::from_millis(50));
    };
    let out = child.wait_with_output().unwrap();
    let text = format!(
        "{}{}",
        String::from_utf8_lossy(&out.stdout),
        String::from_utf8_lossy(&out.stderr)
    );
    if status.success() {
        Ok(String::from_utf8_lossy(&out.stdout).into_owned())
    } else {
        Err(format!("{status}:\n{text}"))
    }
}

/// Where the test mesh is.
struct Local {
    /// Its Zenoh endpoint.
    endpoint: String,
    /// Its web HMI, `http://127.0.0.1:<port>`.
    http: String,
}

#[tokio::test(flavor = "multi_thread")]
async fn every_snippet_of_the_readme_and_the_guide_runs_against_a_demo_mesh() {
    let _g = twinmesh_tests::serial().await;
    // What demo.sh runs: a twin recording to demo-logs/recording (of the scratch directory)
    // with the web HMI, its four robots and the model registry on a copy of data/models.
    let dir = workdir();
    let recording = dir.join("demo-logs/recording");
    std::fs::create_dir_all(&recording).unwrap();
    let mut mesh = Mesh::twin_with(&[
        "--record",
        recording.to_str().unwrap(),
        "--http",
        "127.0.0.1:0",
    ]);
    let http_port =
        mesh.procs[0].logged_port("web HMI at http://127.0.0.1:", Duration::from_secs(30));
    for kind in ["wiring7", "jackal", "jetcobot", "ur5"] {
        mesh.agent(kind, &format!("{kind}-1"), &[]);
    }
    let _registry = mesh.registry(&twinmesh_tests::registry_copy("guide"));
    let local = Local {
        endpoint: mesh.endpoint(),
        http: format!("http://127.0.0.1:{http_port}"),
    };
    let s = session(&mesh.endpoint()).await;
    wait_mirrored(
        &s,
        &["wiring7-1", "jackal-1", "jetcobot-1", "ur5-1"],
        Duration::from_secs(30),
    )
    .await;
    let config = dir.join("zenoh.json5");
    std::fs::write(
        &config,
        format!(
            r#"{{ mode: "client", connect: {{ endpoints: ["{}"] }}, scouting: {{ multicast: {{ enabled: false }} }} }}"#,
            mesh.endpoint()
        ),
    )
    .unwrap();
    let refresh = std::env::var_os("TWINMESH_REFRESH_DOCS").is_some();
    let root = workspace_root();
    let (mut ran, mut skipped, mut failures) = (0, 0, Vec::new());
    for file in files(&root) {
        let text = std::fs::read_to_string(root.join(&file)).unwrap();
        let mut outputs = Vec::new();
        for b in blocks(&file, &text) {
            if !matches!(b.language(), "sh" | "python") {
                continue;
            }
            let here = format!("{}:{}", b.file.display(), b.line);
            if !b.runs() {
                skipped += 1;
                if b.norun_reason().is_none_or(str::is_empty) {
                    failures.push(format!("{here}: `norun` without a reason"));
                }
                continue;
            }
            ran += 1;
            let result = tokio::task::block_in_place(|| run(&b, &dir, &local, &config));
            match result {
                Ok(out) => {
                    if let Some(at) = b.output {
                        outputs.push((at, out));
                    }
                }
                Err(e) => failures.push(format!("{here}:\n{}\n-> {e}", b.code)),
            }
        }
        if refresh && !outputs.is_empty() {
            std::fs::write(root.join(&file), with_outputs(&text, &outputs)).unwrap();
        }
    }
    println!("{ran} blocks ran, {skipped} marked norun");
    assert!(ran > 0, "no block ran");
    assert!(failures.is_empty(), "{}", failures.join("\n\n"));
    let _ = std::fs::remove_dir_all(&dir);
}
