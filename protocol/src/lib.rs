//! The shared vocabulary of Twinmesh.
//!
//! Everything two nodes must agree on lives here and nowhere else:
//!
//! * [`keys`]: every Zenoh key expression, built by one function each;
//! * [`messages`]: the typed documents that travel on those keys;
//! * [`catalogue`]: each telemetry stream and command kind tied to its document type and
//!   traffic class ([`Telemetry`], [`Command`]): the one receiving table;
//! * [`codes`]: the event codes, error codes and model names, serialised as their strings;
//! * [`codec`]: the one entry point that turns documents into bytes and back, checking the
//!   schema name and version of every document it decodes;
//! * [`robot_model`]: robot models as data, a folder holding a vendor's URDF, its meshes and an
//!   optional `model.toml`, loaded and checked from its files in memory;
//! * [`robots`]: the built-in robot kinds (joints, limits, D-H tables, base dimensions), the
//!   model folders under `robots/` embedded at compile time and loaded by [`robot_model`];
//! * [`shard`]: which twin-core instance of a sharded twin owns a robot;
//! * [`toml_text`]: the line and field of a place in a TOML file, for the configuration
//!   parsers' errors.
//!
//! **This crate does no I/O.** It has no Zenoh, no sockets, no files at run time (the built-in
//! models are embedded at compile time; other model folders come in as bytes).

// Every public item is documented (the API reference is read by users of the crate).
#![warn(missing_docs)]

pub mod catalogue;
pub mod codec;
pub mod codes;
pub mod keys;
pub mod messages;
pub mod robot_model;
pub mod robots;
pub mod schemas;
pub mod shard;
pub mod space;
pub mod time;
pub mod toml_text;

pub use catalogue::{Command, CommandError, PerStream, Telemetry, TrafficClass};
pub use codec::{decode, encode, DecodeError, Document, JSON_ENCODING};
pub use codes::{ErrorCode, EventCode, ModelName};
pub use robots::{RobotDescription, RobotKind};
