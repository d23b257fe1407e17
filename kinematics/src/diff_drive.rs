//! Differential drive.
