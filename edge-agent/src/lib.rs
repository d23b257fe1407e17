//! The Twinmesh edge agent: emulated robot controllers and their PLC.
pub mod controller;
pub mod emulator;
