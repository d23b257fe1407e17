//! A description of the machine a benchmark ran on (benchmarks commit it with their results).

use std::process::Command;

fn first_line_of(cmd: &str, args: &[&str]) -> Option<String> {
    let out = Command::new(cmd).args(args).output().ok()?;
    String::from_utf8(out.stdout)
        .ok()?
        .lines()
        .next()
        .map(str::to_owned)
}

/// Markdown lines describing this machine and build.
pub fn describe() -> Vec<String> {
    let cpu = std::fs::read_to_string("/proc/cpuinfo")
        .ok()
        .and_then(|s| {
            s.lines()
                .find(|l| l.starts_with("model name"))
                .and_then(|l| l.split(':').nth(1))
                .map(|s| s.trim().to_owned())
        })
        .unwrap_or_else(|| "unknown".into());
    let mem = std::fs::read_to_string("/proc/meminfo")
        .ok()
        .and_then(|s| {
            s.lines()
                .find(|l| l.starts_with("MemTotal"))
                .and_then(|l| l.split_whitespace().nth(1))
                .and_then(|kb| kb.parse::<f64>().ok())
        })
        .map_or("unknown".into(), |kb| {
            format!("{:.1} GiB", kb / 1024.0 / 1024.0)
        });
    let cores = std::thread::available_parallelism().map_or(0, std::num::NonZero::get);
    let kernel = std::fs::read_to_string("/proc/sys/kernel/osrelease")
        .map_or_else(|_| "unknown".into(), |s| s.trim().to_owned());
    let load = std::fs::read_to_string("/proc/loadavg").map_or_else(
        |_| "unknown".into(),
        |s| s.split_whitespace().take(3).collect::<Vec<_>>().join(" "),
    );
    vec![
        format!(
            "- date: {}",
            first_line_of("date", &["-u", "+%Y-%m-%dT%H:%M:%SZ"]).unwrap_or_default()
        ),
        format!("- cpu: {cpu}, {cores} cores available"),
        format!("- memory: {mem}"),
        format!("- kernel: Linux {kernel}"),
        format!("- load average at start: {load}"),
        format!(
            "- rustc: {}",
            first_line_of("rustc", &["--version"]).unwrap_or_else(|| "unknown".into())
        ),
        format!(
            "- build: {}",
            if cfg!(debug_assertions) {
                "debug (numbers not representative)"
            } else {
                "release"
            }
        ),
        format!(
            "- commit: {}",
            first_line_of("git", &["rev-parse", "--short", "HEAD"])
                .unwrap_or_else(|| "unknown".into())
        ),
    ]
}
