//! The message catalogue: every telemetry stream and every command kind tied to its document
//! type and its traffic class, in one place.
//!
//! A receiver never writes its own "stream -> type" table: it calls [`Telemetry::decode`] or
//! [`Command::decode`] with the kind its key names ([`crate::keys::parse`]) and gets a typed
//! document or the [`DecodeError`] to count. A sender asks the document for its key and its
//! [`TrafficClass`], so the e-stop's priority does not depend on each caller.
//!
//! Adding a stream or a command is one variant in [`Stream`] or [`CommandKind`] and one here;
//! every `match` below (and every [`PerStream`] array) stops compiling until it is handled.

use crate::codec::{decode, encode, DecodeError, EncodeError};
use crate::keys;
use crate::messages::command::{
    CommandHeader, CommandKind, EStop, FaultCommand, GripperCommand, JointTrajectory, ModeCommand,
    TwistCommand,
};
use crate::messages::telemetry::{
    ControllerStatus, DriveState, Event, GripperState, Header, JointState, Stream,
};

/// How a kind of traffic is carried: Zenoh priority, congestion control and batching are
/// chosen from it (`meshlink::Traffic` maps it to Zenoh's `QoS`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum TrafficClass {
    /// Telemetry: data priority, dropped under congestion (a newer sample supersedes it).
    Telemetry,
    /// Events and alarms: data priority, never dropped.
    Event,
    /// Commands: above all monitoring data, never dropped, not batched.
    Command,
    /// Safety commands (e-stop): ahead of everything, never dropped, not batched.
    Safety,
}

impl Stream {
    /// How many streams there are (the length of [`Stream::ALL`] and of a [`PerStream`]).
    pub const COUNT: usize = 5;

    /// The position of this stream in [`Stream::ALL`] (and in a [`PerStream`]).
    #[must_use]
    pub const fn index(self) -> usize {
        match self {
            Stream::Joints => 0,
            Stream::Gripper => 1,
            Stream::Drive => 2,
            Stream::Status => 3,
            Stream::Events => 4,
        }
    }

    /// The schema name of the documents on this stream.
    #[must_use]
    pub fn schema(self) -> &'static str {
        use crate::codec::Document;
        match self {
            Stream::Joints => JointState::SCHEMA,
            Stream::Gripper => GripperState::SCHEMA,
            Stream::Drive => DriveState::SCHEMA,
            Stream::Status => ControllerStatus::SCHEMA,
            Stream::Events => Event::SCHEMA,
        }
    }

    /// The traffic class of the stream: events and status changes (an e-stop engaged, a
    /// trajectory's end) are never dropped; a newer measurement supersedes a dropped one.
    #[must_use]
    pub fn traffic(self) -> TrafficClass {
        match self {
            Stream::Events | Stream::Status => TrafficClass::Event,
            Stream::Joints | Stream::Gripper | Stream::Drive => TrafficClass::Telemetry,
        }
    }
}

// `Stream::ALL` and `Stream::index` agree (checked at compile time).
const _: () = {
    let mut i = 0;
    while i < Stream::COUNT {
        assert!(Stream::ALL[i].index() == i);
        i += 1;
    }
};

/// One value per telemetry stream, indexed by [`Stream`]: sized by the enum, so a new stream
/// cannot index past its end.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct PerStream<T>(pub [T; Stream::COUNT]);

impl<T> std::ops::Index<Stream> for PerStream<T> {
    type Output = T;

    fn index(&self, s: Stream) -> &T {
        &self.0[s.index()]
    }
}

impl<T> std::ops::IndexMut<Stream> for PerStream<T> {
    fn index_mut(&mut self, s: Stream) -> &mut T {
        &mut self.0[s.index()]
    }
}

/// A telemetry document of any stream.
#[derive(Debug, Clone, PartialEq)]
pub enum Telemetry {
    /// [`Stream::Joints`].
    Joints(JointState),
    /// [`Stream::Gripper`].
    Gripper(GripperState),
    /// [`Stream::Drive`].
    Drive(DriveState),
    /// [`Stream::Status`].
    Status(ControllerStatus),
    /// [`Stream::Events`].
    Events(Event),
}

impl Telemetry {
    /// Decodes and checks the document of `stream` (the schema the stream carries, its
    /// version and invariants).
    ///
    /// # Errors
    /// The [`DecodeError`] of the first failed check.
    pub fn decode(stream: Stream, bytes: &[u8]) -> Result<Self, DecodeError> {
        Ok(match stream {
            Stream::Joints => Telemetry::Joints(decode(bytes)?),
            Stream::Gripper => Telemetry::Gripper(decode(bytes)?),
            Stream::Drive => Telemetry::Drive(decode(bytes)?),
            Stream::Status => Telemetry::Status(decode(bytes)?),
            Stream::Events => Telemetry::Events(decode(bytes)?),
        })
    }

    /// The stream this document travels on.
    #[must_use]
    pub fn stream(&self) -> Stream {
        match self {
            Telemetry::Joints(_) => Stream::Joints,
            Telemetry::Gripper(_) => Stream::Gripper,
            Telemetry::Drive(_) => Stream::Drive,
            Telemetry::Status(_) => Stream::Status,
            Telemetry::Events(_) => Stream::Events,
        }
    }

    /// The sender and emission time.
    #[must_use]
    pub fn header(&self) -> &Header {
        match self {
            Telemetry::Joints(d) => &d.header,
            Telemetry::Gripper(d) => &d.header,
            Telemetry::Drive(d) => &d.header,
            Telemetry::Status(d) => &d.header,
            Telemetry::Events(d) => &d.header,
        }
    }

    /// The key it is published on: `fleet/<header.robot>/telemetry/<stream>`.
    #[must_use]
    pub fn key(&self) -> String {
        keys::telemetry(&self.header().robot, self.stream())
    }

    /// The document's bytes.
    ///
    /// # Errors
    /// [`EncodeError`] (no Twinmesh document produces one).
    pub fn encode(&self) -> Result<Vec<u8>, EncodeError> {
        match self {
            Telemetry::Joints(d) => encode(d),
            Telemetry::Gripper(d) => encode(d),
            Telemetry::Drive(d) => encode(d),
            Telemetry::Status(d) => encode(d),
            Telemetry::Events(d) => encode(d),
        }
    }
}

impl CommandKind {
    /// The traffic class of the command: the e-stop is a safety command, the rest commands.
    #[must_use]
    pub fn traffic(self) -> TrafficClass {
        match self {
            CommandKind::Estop => TrafficClass::Safety,
            CommandKind::Trajectory
            | CommandKind::Twist
            | CommandKind::Gripper
            | CommandKind::Mode
            | CommandKind::Fault => TrafficClass::Command,
        }
    }

    /// The schema name of the documents of this command.
    #[must_use]
    pub fn schema(self) -> &'static str {
        use crate::codec::Document;
        match self {
            CommandKind::Trajectory => JointTrajectory::SCHEMA,
            CommandKind::Twist => TwistCommand::SCHEMA,
            CommandKind::Gripper => GripperCommand::SCHEMA,
            CommandKind::Estop => EStop::SCHEMA,
            CommandKind::Mode => ModeCommand::SCHEMA,
            CommandKind::Fault => FaultCommand::SCHEMA,
        }
    }

    /// The names of every command kind, for error messages (`trajectory, twist, ...`).
    #[must_use]
    pub fn known() -> String {
        CommandKind::ALL.map(CommandKind::as_str).join(", ")
    }
}

impl Stream {
    /// The names of every stream, for error messages (`joints, gripper, ...`).
    #[must_use]
    pub fn known() -> String {
        Stream::ALL.map(Stream::as_str).join(", ")
    }
}

/// A stream name this build does not know.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
#[error("unknown stream `{0}`; known: {known}", known = Stream::known())]
pub struct UnknownStream(pub String);

impl std::str::FromStr for Stream {
    type Err = UnknownStream;

    fn from_str(s: &str) -> Result<Self, UnknownStream> {
        Stream::parse(s).ok_or_else(|| UnknownStream(s.to_owned()))
    }
}

/// A command of any kind.
#[derive(Debug, Clone, PartialEq)]
pub enum Command {
    /// [`CommandKind::Trajectory`].
    Trajectory(JointTrajectory),
    /// [`CommandKind::Twist`].
    Twist(TwistCommand),
    /// [`CommandKind::Gripper`].
    Gripper(GripperCommand),
    /// [`CommandKind::Estop`].
    Estop(EStop),
    /// [`CommandKind::Mode`].
    Mode(ModeCommand),
    /// [`CommandKind::Fault`].
    Fault(FaultCommand),
}

/// Why a command sample could not be taken: the same report from the emulator and from every
/// bridge.
#[derive(Debug, thiserror::Error)]
pub enum CommandError {
    /// The key's last chunk is not a command kind.
    #[error("unknown command `{0}`; known: {known}", known = CommandKind::known())]
    UnknownKind(String),
    /// The key is not `fleet/<robot>/cmd/<command>` or names another robot.
    #[error("key `{0}` is not a command key of this robot")]
    BadKey(String),
    /// The document did not decode.
    #[error("{kind} command: {source}")]
    Decode {
        /// The command kind of the key.
        kind: CommandKind,
        /// Why.
        #[source]
        source: DecodeError,
    },
}

impl CommandError {
    /// A short stable label for counting (the [`DecodeError::reason`] for decode failures).
    #[must_use]
    pub fn reason(&self) -> &'static str {
        match self {
            CommandError::UnknownKind(_) => "unknown_command",
            CommandError::BadKey(_) => "bad_key",
            CommandError::Decode { source, .. } => source.reason(),
        }
    }

    /// The command's name as the key gave it.
    #[must_use]
    pub fn command(&self) -> String {
        match self {
            CommandError::UnknownKind(c) | CommandError::BadKey(c) => c.clone(),
            CommandError::Decode { kind, .. } => kind.to_string(),
        }
    }

    /// The text of the `command.rejected` event a controller (emulated or bridged) raises for
    /// it: `` `estop` command rejected: payload is not a JSON object: ... ``.
    #[must_use]
    pub fn rejection(&self) -> String {
        let why = match self {
            CommandError::Decode { source, .. } => source.to_string(),
            other => other.to_string(),
        };
        format!("`{}` command rejected: {why}", self.command())
    }
}

impl Command {
    /// Decodes and checks the document of a `kind` command.
    ///
    /// # Errors
    /// [`CommandError::Decode`] with the failed check.
    pub fn decode(kind: CommandKind, bytes: &[u8]) -> Result<Self, CommandError> {
        let wrap = |source| CommandError::Decode { kind, source };
        Ok(match kind {
            CommandKind::Trajectory => Command::Trajectory(decode(bytes).map_err(wrap)?),
            CommandKind::Twist => Command::Twist(decode(bytes).map_err(wrap)?),
            CommandKind::Gripper => Command::Gripper(decode(bytes).map_err(wrap)?),
            CommandKind::Estop => Command::Estop(decode(bytes).map_err(wrap)?),
            CommandKind::Mode => Command::Mode(decode(bytes).map_err(wrap)?),
            CommandKind::Fault => Command::Fault(decode(bytes).map_err(wrap)?),
        })
    }

    /// Decodes a command received on `key` (`fleet/<robot>/cmd/<command>`): the kind from the
    /// key's last chunk.
    ///
    /// # Errors
    /// [`CommandError::BadKey`], [`CommandError::UnknownKind`] or [`CommandError::Decode`].
    pub fn decode_sample(key: &str, bytes: &[u8]) -> Result<Self, CommandError> {
        match keys::parse(key) {
            Some(keys::ParsedKey::Command {
                command: Ok(kind), ..
            }) => Command::decode(kind, bytes),
            Some(keys::ParsedKey::Command {
                command: Err(chunk),
                ..
            }) => Err(CommandError::UnknownKind(chunk.to_owned())),
            _ => Err(CommandError::BadKey(key.to_owned())),
        }
    }

    /// The command's kind (the last chunk of its key).
    #[must_use]
    pub fn kind(&self) -> CommandKind {
        match self {
            Command::Trajectory(_) => CommandKind::Trajectory,
            Command::Twist(_) => CommandKind::Twist,
            Command::Gripper(_) => CommandKind::Gripper,
            Command::Estop(_) => CommandKind::Estop,
            Command::Mode(_) => CommandKind::Mode,
            Command::Fault(_) => CommandKind::Fault,
        }
    }

    /// Issuer and emission time.
    #[must_use]
    pub fn header(&self) -> &CommandHeader {
        match self {
            Command::Trajectory(d) => &d.header,
            Command::Twist(d) => &d.header,
            Command::Gripper(d) => &d.header,
            Command::Estop(d) => &d.header,
            Command::Mode(d) => &d.header,
            Command::Fault(d) => &d.header,
        }
    }

    /// The traffic class it is sent with ([`CommandKind::traffic`]).
    #[must_use]
    pub fn traffic(&self) -> TrafficClass {
        self.kind().traffic()
    }

    /// True for an e-stop that engages (it wins over every other command).
    #[must_use]
    pub fn is_estop_engage(&self) -> bool {
        matches!(self, Command::Estop(e) if e.engage)
    }

    /// The key it is sent on to `robot`.
    #[must_use]
    pub fn key(&self, robot: &str) -> String {
        keys::command(robot, self.kind())
    }

    /// The document's bytes.
    ///
    /// # Errors
    /// [`EncodeError`] (no Twinmesh document produces one).
    pub fn encode(&self) -> Result<Vec<u8>, EncodeError> {
        match self {
            Command::Trajectory(d) => encode(d),
            Command::Twist(d) => encode(d),
            Command::Gripper(d) => encode(d),
            Command::Estop(d) => encode(d),
            Command::Mode(d) => encode(d),
            Command::Fault(d) => encode(d),
        }
    }
}

/// A command document type, tied to its kind (its key chunk and traffic class).
pub trait CommandDocument: crate::codec::Document + Into<Command> {
    /// The kind of command this document is.
    const KIND: CommandKind;
}

/// A telemetry document type, tied to its stream.
pub trait TelemetryDocument: crate::codec::Document + Into<Telemetry> {
    /// The stream this document travels on.
    const STREAM: Stream;
}

macro_rules! into_variant {
    ($enum:ident :: $variant:ident ($ty:ty)) => {
        impl From<$ty> for $enum {
            fn from(d: $ty) -> Self {
                $enum::$variant(d)
            }
        }
    };
}

macro_rules! command_document {
    ($($ty:ty => $kind:ident),+ $(,)?) => {
        $(impl CommandDocument for $ty {
            const KIND: CommandKind = CommandKind::$kind;
        })+
    };
}

macro_rules! telemetry_document {
    ($($ty:ty => $stream:ident),+ $(,)?) => {
        $(impl TelemetryDocument for $ty {
            const STREAM: Stream = Stream::$stream;
        })+
    };
}

command_document! {
    JointTrajectory => Trajectory,
    TwistCommand => Twist,
    GripperCommand => Gripper,
    EStop => Estop,
    ModeCommand => Mode,
    FaultCommand => Fault,
}

telemetry_document! {
    JointState => Joints,
    GripperState => Gripper,
    DriveState => Drive,
    ControllerStatus => Status,
    Event => Events,
}

into_variant!(Telemetry::Joints(JointState));
into_variant!(Telemetry::Gripper(GripperState));
into_variant!(Telemetry::Drive(DriveState));
into_variant!(Telemetry::Status(ControllerStatus));
into_variant!(Telemetry::Events(Event));
into_variant!(Command::Trajectory(JointTrajectory));
into_variant!(Command::Twist(TwistCommand));
into_variant!(Command::Gripper(GripperCommand));
into_variant!(Command::Estop(EStop));
into_variant!(Command::Mode(ModeCommand));
into_variant!(Command::Fault(FaultCommand));

#[cfg(test)]
mod tests {
    use super::*;
    use crate::messages::command::CommandHeader;

    #[test]
    fn every_stream_decodes_its_own_schema_only() {
        for s in Stream::ALL {
            let doc = format!(r#"{{"schema":"{}","version":1}}"#, s.schema());
            // The right schema gets past the schema check (and fails on the missing fields).
            let err = Telemetry::decode(s, doc.as_bytes())
                .err()
                .map(|e| e.reason());
            assert_eq!(err, Some("malformed"), "{s}");
            for other in Stream::ALL.into_iter().filter(|o| *o != s) {
                let err = Telemetry::decode(other, doc.as_bytes())
                    .err()
                    .map(|e| e.reason());
                assert_eq!(err, Some("wrong_schema"), "{s} as {other}");
            }
        }
    }

    #[test]
    fn commands_round_trip_with_their_class() {
        let estop = Command::from(EStop {
            header: CommandHeader::now("test"),
            engage: true,
            reason: "r".into(),
        });
        assert_eq!(estop.traffic(), TrafficClass::Safety);
        assert!(estop.is_estop_engage());
        let key = estop.key("jackal-1");
        assert_eq!(key, "fleet/jackal-1/cmd/estop");
        let bytes = estop.encode().unwrap_or_default();
        let back = Command::decode_sample(&key, &bytes).ok();
        assert_eq!(back, Some(estop));
        for k in CommandKind::ALL {
            assert_eq!(k.traffic() == TrafficClass::Safety, k == CommandKind::Estop);
        }
    }

    #[test]
    fn bad_command_samples_are_reported() {
        let e = Command::decode_sample("fleet/r/cmd/jump", b"{}").err();
        assert_eq!(
            e.as_ref().map(CommandError::reason),
            Some("unknown_command")
        );
        assert!(e.is_some_and(|e| e.to_string().contains("known: trajectory, twist")));
        let e = Command::decode_sample("fleet/r/cmd/estop", b"nope").err();
        assert_eq!(e.as_ref().map(CommandError::reason), Some("not_json"));
        assert_eq!(e.map(|e| e.command()), Some("estop".to_owned()));
        let e = Command::decode_sample("fleet/r/telemetry/joints", b"{}").err();
        assert_eq!(e.map(|e| e.reason()), Some("bad_key"));
    }

    #[test]
    fn per_stream_is_indexed_by_stream() {
        let mut p = PerStream::<u32>::default();
        p[Stream::Drive] += 3;
        assert_eq!(p.0, [0, 0, 3, 0, 0]);
    }
}
