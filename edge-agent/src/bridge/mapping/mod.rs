//! The mapping file of a device bridge (TOML): which register (Modbus TCP) or node (OPC UA)
//! holds each telemetry field, and which one each command writes.
//!
//! ```toml
//! robot = "wiring7-1"
//! kind = "wiring7"
//! source = "modbus"              # modbus | opcua
//! address = "127.0.0.1:5020"     # host:port, or opc.tcp://host:port/path for opcua
//! unit_id = 1                    # modbus only (default 1)
//! poll_hz = 50                   # default 50: the poll rate, or a subscription's publishing
//!                                # rate
//! mode = "poll"                  # poll | subscribe (opcua: monitored items on a subscription,
//!                                # the device sends changes; default poll)
//!
//! [[read]]
//! field = "joints.position.rail" # joints.position.<joint>, joints.velocity.<joint>,
//!                                # gripper.opening_pct, gripper.current_ma, status.estop,
//!                                # status.manual, status.moving (a move in progress)
//! register = 0                   # address in the table (0-based), or node = "ns=2;s=Rail"
//! table = "holding"              # modbus: holding | input | coil | discrete (default holding;
//!                                # input and discrete are read only, coils and discrete bool)
//! type = "f32"                   # u16 | i16 | u32 | i32 | f32 | f64 | bool (default u16;
//!                                # bool in coils and discrete inputs)
//! order = "abcd"                 # bytes A B C D (A most significant) from the first register:
//!                                # abcd (= big, default) | cdab (= little: words swapped) |
//!                                # badc (bytes swapped) | dcba (little-endian)
//! scale = 1.0                    # value = raw * scale + offset, in `unit` (defaults 1, 0)
//! unit = "mm"                    # m | mm | rad | deg | ma | pct | none: converted to SI
//!
//! [[write]]
//! field = "cmd.estop"            # cmd.estop, cmd.manual, cmd.goal.<joint>, cmd.gripper.opening_pct,
//!                                # cmd.move (written last: the device starts the move)
//! register = 100
//! type = "bool"
//! ```
//!
//! Every error names the line and the field ([`MappingError`]); nothing is looked up on the
//! device here.

use protocol::RobotKind;
use serde::Deserialize;

/// A mapping file that cannot be used: where and why.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
#[error("line {line}: `{field}`: {message}")]
pub struct MappingError {
    /// 1-based line of the offending value.
    pub line: usize,
    /// The field (`read[2].register`, `kind`, ...).
    pub field: String,
    /// What is wrong and what is accepted.
    pub message: String,
}

/// How the bridge learns the device's values.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Mode {
    /// It reads every point at `poll_hz`.
    Poll,
    /// OPC UA: the points are monitored items of a subscription published at `poll_hz`; the
    /// device sends what changed, the bridge publishes at each notification.
    Subscribe,
}

/// The device protocol.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Source {
    /// Modbus TCP (holding and input registers, coils, discrete inputs).
    Modbus,
    /// OPC UA (node ids).
    Opcua,
}

/// Where a value lives on the device.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum Location {
    /// A Modbus register or bit of a table (0-based address); 32-bit types take it and the
    /// next one.
    Register(Table, u16),
    /// An OPC UA node id (`ns=2;s=Robot.Rail`).
    Node(String),
}

/// The raw type of a value on the device.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Deserialize, schemars::JsonSchema)]
#[serde(rename_all = "lowercase")]
pub enum ValueType {
    /// Unsigned 16-bit.
    U16,
    /// Signed 16-bit.
    I16,
    /// Unsigned 32-bit (two registers).
    U32,
    /// Signed 32-bit (two registers).
    I32,
    /// IEEE 754 single (two registers).
    F32,
    /// IEEE 754 double (four registers; OPC UA `Double`).
    F64,
    /// A boolean (a register, non-zero is true).
    Bool,
}

impl ValueType {
    /// Registers a value of this type takes.
    #[must_use]
    pub fn registers(self) -> u16 {
        match self {
            Self::U32 | Self::I32 | Self::F32 => 2,
            Self::F64 => 4,
            _ => 1,
        }
    }
}

/// Byte order of a value over its registers, named by the bytes of a 32-bit value `A B C D`
/// (`A` the most significant) as they appear from the first register on. 16-bit values
/// only swap bytes (`badc`, `dcba`); 64-bit values extend the pattern to four registers.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Deserialize, Default, schemars::JsonSchema)]
pub enum ByteOrder {
    /// Big-endian: high word first, high byte first (Modbus's own order).
    #[default]
    #[serde(rename = "abcd", alias = "big")]
    Abcd,
    /// Words swapped: low word first, each word big-endian.
    #[serde(rename = "cdab", alias = "little")]
    Cdab,
    /// Bytes swapped in each word, high word first.
    #[serde(rename = "badc")]
    Badc,
    /// Little-endian: low word first, low byte first.
    #[serde(rename = "dcba")]
    Dcba,
}

impl ByteOrder {
    /// Whether the bytes of each register are swapped.
    #[must_use]
    pub fn swaps_bytes(self) -> bool {
        matches!(self, Self::Badc | Self::Dcba)
    }

    /// Whether the low word comes first.
    #[must_use]
    pub fn swaps_words(self) -> bool {
        matches!(self, Self::Cdab | Self::Dcba)
    }
}

/// A Modbus data table.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Deserialize, Default, schemars::JsonSchema)]
#[serde(rename_all = "lowercase")]
pub enum Table {
    /// Holding registers (read and write, function codes 3, 6, 16).
    #[default]
    Holding,
    /// Input registers (read only, function code 4).
    Input,
    /// Coils (one bit, read and write, function codes 1, 5).
    Coil,
    /// Discrete inputs (one bit, read only, function code 2).
    Discrete,
}

impl Table {
    /// Whether a client may write it.
    #[must_use]
    pub fn writable(self) -> bool {
        matches!(self, Self::Holding | Self::Coil)
    }

    /// Whether it holds bits rather than 16-bit registers.
    #[must_use]
    pub fn bits(self) -> bool {
        matches!(self, Self::Coil | Self::Discrete)
    }
}

impl std::fmt::Display for Table {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(match self {
            Self::Holding => "holding register",
            Self::Input => "input register",
            Self::Coil => "coil",
            Self::Discrete => "discrete input",
        })
    }
}

/// The unit a scaled value is in; converted to the protocol's unit.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Deserialize, Default, schemars::JsonSchema)]
#[serde(rename_all = "lowercase")]
pub enum Unit {
    /// Metres.
    M,
    /// Millimetres.
    Mm,
    /// Radians.
    Rad,
    /// Degrees.
    Deg,
    /// Milliamperes (the gripper current's protocol unit).
    Ma,
    /// Percent (the gripper opening's protocol unit).
    Pct,
    /// No unit (flags).
    #[default]
    None,
}

impl Unit {
    /// Factor from this unit to the protocol's unit of a field measured in it.
    #[must_use]
    pub fn to_protocol(self) -> f64 {
        match self {
            Self::Mm => 1e-3,
            Self::Deg => std::f64::consts::PI / 180.0,
            _ => 1.0,
        }
    }
}

/// A telemetry field a device provides.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum ReadField {
    /// Position of the joint at this index of the kind's joints.
    JointPosition(usize),
    /// Velocity of that joint.
    JointVelocity(usize),
    /// Gripper opening, percent.
    GripperOpening,
    /// Gripper motor current, mA.
    GripperCurrent,
    /// E-stop engaged.
    Estop,
    /// Manual mode.
    Manual,
    /// The device is executing a move (the bridge reports a trajectory complete when it ends).
    Moving,
}

/// A command field written to the device.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum WriteField {
    /// Engage (true) or release the e-stop.
    Estop,
    /// Manual mode on or off.
    Manual,
    /// Goal position of the joint at this index.
    Goal(usize),
    /// Gripper opening goal, percent.
    GripperOpening,
    /// Start the move to the goals (written after them).
    Move,
}

/// One mapped value.
#[derive(Debug, Clone, PartialEq)]
pub struct Point<F> {
    /// Which field.
    pub field: F,
    /// Where on the device.
    pub location: Location,
    /// Raw type.
    pub value_type: ValueType,
    /// Byte order over the registers.
    pub order: ByteOrder,
    /// `value = raw * scale + offset`, in `unit`.
    pub scale: f64,
    /// See `scale`.
    pub offset: f64,
    /// The unit of the scaled value.
    pub unit: Unit,
}

impl<F> Point<F> {
    /// The protocol value of a raw device value: `raw * scale + offset` in the point's unit,
    /// converted to the protocol's.
    #[must_use]
    pub fn to_protocol(&self, raw: f64) -> f64 {
        (raw * self.scale + self.offset) * self.unit.to_protocol()
    }

    /// The raw device value of a protocol value (the inverse of [`Point::to_protocol`]).
    #[must_use]
    pub fn to_raw(&self, value: f64) -> f64 {
        (value / self.unit.to_protocol() - self.offset) / self.scale
    }
}

/// Signing, or signing and encrypting, an OPC UA session's messages.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum SignMode {
    /// `security_mode = "sign"`.
    Sign,
    /// `security_mode = "sign_and_encrypt"`.
    SignAndEncrypt,
}

/// How an OPC UA session is secured: a security policy other than `None`, the client's
/// application instance certificate and key, and the one server certificate trusted.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct OpcuaSecurity {
    /// `security_policy`: `Basic256Sha256`, `Aes128_Sha256_RsaOaep` or `Aes256_Sha256_RsaPss`.
    pub policy: String,
    /// `security_mode`.
    pub mode: SignMode,
    /// `certificate`: the client's certificate (DER `.der` or PEM `.pem`, RSA).
    pub certificate: std::path::PathBuf,
    /// `private_key`: its private key (PEM).
    pub private_key: std::path::PathBuf,
    /// `server_certificate`: the server certificate to trust (DER or PEM); any other is
    /// refused.
    pub server_certificate: std::path::PathBuf,
}

/// The user an OPC UA session authenticates as; the password is read from the environment
/// when the bridge connects, never from the file.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct OpcuaUser {
    /// `user`.
    pub name: String,
    /// `password_env`: the environment variable holding the password.
    pub password_env: String,
}

/// A checked mapping file.
#[derive(Debug, Clone, PartialEq)]
pub struct Mapping {
    /// The robot id the bridge publishes as.
    pub robot: String,
    /// Its kind.
    pub kind: RobotKind,
    /// The device protocol.
    pub source: Source,
    /// `host:port` (Modbus) or the endpoint URL (OPC UA).
    pub address: String,
    /// Modbus unit id.
    pub unit_id: u8,
    /// Poll rate (or a subscription's publishing rate), Hz.
    pub poll_hz: f64,
    /// Polled, or subscribed to (OPC UA).
    pub mode: Mode,
    /// Telemetry fields.
    pub reads: Vec<Point<ReadField>>,
    /// Command fields.
    pub writes: Vec<Point<WriteField>>,
    /// OPC UA security (`None`: security policy None, as before).
    pub security: Option<OpcuaSecurity>,
    /// OPC UA user (`None`: anonymous).
    pub user: Option<OpcuaUser>,
}

pub(crate) mod parse;
#[cfg(test)]
mod tests;

pub use parse::{file_schema, parse};
