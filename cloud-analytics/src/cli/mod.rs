//! The subcommands' front ends: progress bars and printing around the library's functions.

pub mod bench;
pub mod dataset;
pub mod deploy;
pub mod experiment;
