//! The twin's command services: `twin/<robot>/estop`, `twist`, `gripper`, `mode` and `fault`
//! take the command document itself as the query payload (`twinmesh.estop`, `twinmesh.twist`,
//! ...); the twin checks it against the robot it mirrors, forwards it on
//! `fleet/<robot>/cmd/<command>` and answers with a [`CommandReply`]. On a secured mesh only
//! twin-core (and the `maintenance` identity) may put on `fleet/*/cmd/**`, so operators command
//! through these services and the twin's interlocks watch every command.

use serde::{Deserialize, Serialize};

use crate::codec::Document;
use crate::messages::command::CommandKind;

/// What became of a command the twin forwarded.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, schemars::JsonSchema)]
#[serde(rename_all = "snake_case")]
pub enum CommandOutcome {
    /// The controller reported the state the command asked for (an e-stop engaged or
    /// released).
    Confirmed,
    /// Sent to the robot's controller; what it did is on the robot's events
    /// (`fleet/<robot>/telemetry/events`: `command.rejected` and the like).
    Sent,
}

/// The twin's answer to a forwarded command.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, schemars::JsonSchema)]
pub struct CommandReply {
    /// The robot commanded.
    pub robot: String,
    /// The command forwarded.
    pub command: CommandKind,
    /// Confirmed by the controller, or sent.
    pub outcome: CommandOutcome,
    /// The controller tick of the confirming status (e-stops).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub confirmed_tick: Option<u64>,
    /// From the twin sending the command to the confirmation (or to the send), ms.
    pub after_ms: f64,
    /// The issuer the twin wrote in the forwarded command's header (`<twin> for <asker>`).
    pub issuer: String,
    /// What happened, for a person.
    pub message: String,
}

impl Document for CommandReply {
    const SCHEMA: &'static str = "twinmesh.command_reply";
    const VERSION: u32 = 1;
}
