//! twinlab: the experiments and benchmarks that `twinctl experiment` and `twinctl bench` run.
//!
//! * [`experiment`]: the seeds' trials through the mesh (seed 002's `jetcobot-12`, planned
//!   or executed; seed 001's `jackal-infinity` and `jackal-a-b`);
//! * [`mod@bench`]: the benchmarks that start the real binaries (telemetry and commands next to
//!   raw Zenoh, the sharded twin, the device bridges, the wiring task), print a table and write
//!   a results file with the machine they ran on.
//!
//! They talk to the twin only over Zenoh, through the context the CLI hands them
//! ([`Ctx`]), and print with the CLI's table style ([`table`]).

pub mod bench;
pub mod experiment;

use std::time::Duration;

use comfy_table::presets::UTF8_BORDERS_ONLY;
use comfy_table::{Cell, Table};

/// What a command gets from the CLI: the process's Zenoh session, the output form, the reply
/// timeout.
#[derive(Debug)]
pub struct Ctx {
    /// The process's Zenoh session.
    pub session: zenoh::Session,
    /// JSON output.
    pub json: bool,
    /// Reply timeout.
    pub timeout: Duration,
}

/// A table with the house style.
#[must_use]
pub fn table(header: &[&str]) -> Table {
    let mut t = Table::new();
    t.load_preset(UTF8_BORDERS_ONLY);
    t.set_header(header.iter().map(Cell::new));
    t
}

/// An optional figure with `digits` decimals, `-` when absent.
#[must_use]
pub fn opt(v: Option<f64>, digits: usize) -> String {
    v.map_or_else(|| "-".to_owned(), |x| format!("{x:.digits$}"))
}
