//! Time stamps. Every document is stamped at emission with nanoseconds since the Unix epoch.

use std::time::{SystemTime, UNIX_EPOCH};

/// Nanoseconds since the Unix epoch, from the system clock.
///
/// This reads the clock but performs no I/O; callers that need a test clock pass stamps in.
#[must_use]
pub fn now_ns() -> u64 {
    SystemTime::now()
        .duration_since(UNIX_EPOCH)
        .map_or(0, |d| d.as_nanos() as u64)
}

/// Milliseconds between two stamps (`later - earlier`), negative if `later` is earlier.
#[must_use]
pub fn delta_ms(earlier_ns: u64, later_ns: u64) -> f64 {
    (later_ns as f64 - earlier_ns as f64) / 1.0e6
}
