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

use std::collections::HashMap;

use protocol::RobotKind;
use serde::Deserialize;
use toml::Spanned;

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
#[derive(Debug, Clone, Copy, PartialEq, Eq, Deserialize)]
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
#[derive(Debug, Clone, Copy, PartialEq, Eq, Deserialize, Default)]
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
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Deserialize, Default)]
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
#[derive(Debug, Clone, Copy, PartialEq, Eq, Deserialize, Default)]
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
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct RawFile {
    robot: Spanned<String>,
    kind: Spanned<String>,
    source: Spanned<String>,
    address: Spanned<String>,
    unit_id: Option<Spanned<i64>>,
    poll_hz: Option<Spanned<f64>>,
    mode: Option<Spanned<String>>,
    #[serde(default)]
    read: Vec<RawPoint>,
    #[serde(default)]
    write: Vec<RawPoint>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct RawPoint {
    field: Spanned<String>,
    register: Option<Spanned<i64>>,
    node: Option<Spanned<String>>,
    #[serde(rename = "type")]
    value_type: Option<Spanned<ValueType>>,
    order: Option<Spanned<ByteOrder>>,
    table: Option<Spanned<Table>>,
    scale: Option<Spanned<f64>>,
    offset: Option<Spanned<f64>>,
    unit: Option<Spanned<Unit>>,
}

/// Byte offset to 1-based line.
fn line_of(text: &str, offset: usize) -> usize {
    text[..offset.min(text.len())].matches('\n').count() + 1
}

struct Ctx<'a> {
    text: &'a str,
}

impl Ctx<'_> {
    fn err<T>(
        &self,
        at: std::ops::Range<usize>,
        field: &str,
        message: impl Into<String>,
    ) -> Result<T, MappingError> {
        Err(MappingError {
            line: line_of(self.text, at.start),
            field: field.to_owned(),
            message: message.into(),
        })
    }
}

/// The key written on `line` (1-based) of `text`, with its table: `read[2].type`, `poll_hz`;
/// `(file)` when the line holds no key.
fn key_at(text: &str, line: usize) -> String {
    let mut table: Option<(&str, usize)> = None;
    let mut counts: HashMap<&str, usize> = HashMap::new();
    for (i, l) in text.lines().enumerate() {
        let t = l.trim();
        if let Some(name) = t.strip_prefix("[[").and_then(|r| r.strip_suffix("]]")) {
            let name = name.trim();
            let n = counts.entry(name).or_default();
            table = Some((name, *n));
            *n += 1;
        }
        if i + 1 == line {
            let Some((key, _)) = t.split_once('=') else {
                return "(file)".to_owned();
            };
            let key = key.trim();
            return match table {
                Some((name, n)) => format!("{name}[{n}].{key}"),
                None => key.to_owned(),
            };
        }
    }
    "(file)".to_owned()
}

/// Parses and checks a mapping file.
///
/// # Errors
/// The first problem, with its line and field.
pub fn parse(text: &str) -> Result<Mapping, MappingError> {
    let raw: RawFile = toml::from_str(text).map_err(|e| {
        let line = e.span().map_or(1, |s| line_of(text, s.start));
        let message = e.message().to_owned();
        let field = message
            .strip_prefix("unknown field `")
            .and_then(|m| m.split('`').next())
            .or_else(|| {
                message
                    .strip_prefix("missing field `")
                    .and_then(|m| m.split('`').next())
            })
            .map_or_else(|| key_at(text, line), ToOwned::to_owned);
        MappingError {
            line,
            field,
            message,
        }
    })?;
    let cx = Ctx { text };
    let (kind, source, address, unit_id, poll_hz) = device(&cx, &raw)?;
    let joints = kind.description().joint_names();
    let mut reads = Vec::new();
    for (i, p) in raw.read.iter().enumerate() {
        let name = format!("read[{i}]");
        let field = read_field(&cx, &name, &p.field, &joints)?;
        reads.push(point(&cx, &name, p, field, source)?);
    }
    let mut writes = Vec::new();
    for (i, p) in raw.write.iter().enumerate() {
        let name = format!("write[{i}]");
        let field = write_field(&cx, &name, &p.field, &joints)?;
        writes.push(point(&cx, &name, p, field, source)?);
    }
    check_unique(&cx, &raw.read, &reads, "read")?;
    check_unique(&cx, &raw.write, &writes, "write")?;
    if source == Source::Modbus {
        check_overlaps(&cx, &raw.read, &reads, &raw.write, &writes)?;
    }
    let mode = mode(&cx, &raw, source)?;
    Ok(Mapping {
        robot: raw.robot.into_inner(),
        kind,
        source,
        address,
        unit_id,
        poll_hz,
        mode,
        reads,
        writes,
    })
}

/// The file's device part: kind, source, address, unit id, poll rate.
fn device(
    cx: &Ctx<'_>,
    raw: &RawFile,
) -> Result<(RobotKind, Source, String, u8, f64), MappingError> {
    if let Err(e) = protocol::keys::validate_robot_id(raw.robot.get_ref()) {
        return cx.err(raw.robot.span(), "robot", e.to_string());
    }
    let kind: RobotKind = match raw.kind.get_ref().parse() {
        Ok(k) => k,
        Err(e) => return cx.err(raw.kind.span(), "kind", format!("{e}")),
    };
    let source = match raw.source.get_ref().as_str() {
        "modbus" => Source::Modbus,
        "opcua" => Source::Opcua,
        other => {
            return cx.err(
                raw.source.span(),
                "source",
                format!("`{other}`: use modbus or opcua"),
            )
        }
    };
    let address = raw.address.get_ref().clone();
    match source {
        Source::Modbus if address.parse::<std::net::SocketAddr>().is_err() => {
            return cx.err(raw.address.span(), "address", format!("`{address}`: a Modbus device is host:port with an IP address, e.g. 127.0.0.1:502"));
        }
        Source::Opcua if !address.starts_with("opc.tcp://") => {
            return cx.err(
                raw.address.span(),
                "address",
                format!("`{address}`: an OPC UA endpoint is opc.tcp://host:port[/path]"),
            );
        }
        _ => {}
    }
    let unit_id = match &raw.unit_id {
        None => 1,
        Some(u) => match u8::try_from(*u.get_ref()) {
            Ok(v) => v,
            Err(_) => {
                return cx.err(
                    u.span(),
                    "unit_id",
                    format!("{} is not a Modbus unit id (0-255)", u.get_ref()),
                )
            }
        },
    };
    let poll_hz = match &raw.poll_hz {
        None => 50.0,
        Some(p) if p.get_ref().is_finite() && (0.1..=1000.0).contains(p.get_ref()) => *p.get_ref(),
        Some(p) => {
            return cx.err(
                p.span(),
                "poll_hz",
                format!("{} Hz: use 0.1 to 1000", p.get_ref()),
            )
        }
    };
    Ok((kind, source, address, unit_id, poll_hz))
}

fn mode(cx: &Ctx<'_>, raw: &RawFile, source: Source) -> Result<Mode, MappingError> {
    let Some(m) = &raw.mode else {
        return Ok(Mode::Poll);
    };
    match (m.get_ref().as_str(), source) {
        ("poll", _) => Ok(Mode::Poll),
        ("subscribe", Source::Opcua) => Ok(Mode::Subscribe),
        ("subscribe", Source::Modbus) => cx.err(
            m.span(),
            "mode",
            "Modbus TCP has no subscriptions: use mode = \"poll\"",
        ),
        (other, _) => cx.err(
            m.span(),
            "mode",
            format!("`{other}`: use poll or subscribe"),
        ),
    }
}

fn joint_index(
    cx: &Ctx<'_>,
    name: &str,
    f: &Spanned<String>,
    joint: &str,
    joints: &[String],
) -> Result<usize, MappingError> {
    joints.iter().position(|j| j == joint).map_or_else(
        || {
            cx.err(
                f.span(),
                &format!("{name}.field"),
                format!("no joint `{joint}`; this kind has {}", joints.join(", ")),
            )
        },
        Ok,
    )
}

fn read_field(
    cx: &Ctx<'_>,
    name: &str,
    f: &Spanned<String>,
    joints: &[String],
) -> Result<ReadField, MappingError> {
    let s = f.get_ref().as_str();
    Ok(match s {
        "gripper.opening_pct" => ReadField::GripperOpening,
        "gripper.current_ma" => ReadField::GripperCurrent,
        "status.estop" => ReadField::Estop,
        "status.manual" => ReadField::Manual,
        "status.moving" => ReadField::Moving,
        _ => {
            if let Some(j) = s.strip_prefix("joints.position.") {
                ReadField::JointPosition(joint_index(cx, name, f, j, joints)?)
            } else if let Some(j) = s.strip_prefix("joints.velocity.") {
                ReadField::JointVelocity(joint_index(cx, name, f, j, joints)?)
            } else {
                return cx.err(f.span(), &format!("{name}.field"), format!("`{s}` is not a telemetry field; use joints.position.<joint>, joints.velocity.<joint>, gripper.opening_pct, gripper.current_ma, status.estop, status.manual or status.moving"));
            }
        }
    })
}

fn write_field(
    cx: &Ctx<'_>,
    name: &str,
    f: &Spanned<String>,
    joints: &[String],
) -> Result<WriteField, MappingError> {
    let s = f.get_ref().as_str();
    Ok(match s {
        "cmd.estop" => WriteField::Estop,
        "cmd.manual" => WriteField::Manual,
        "cmd.gripper.opening_pct" => WriteField::GripperOpening,
        "cmd.move" => WriteField::Move,
        _ => match s.strip_prefix("cmd.goal.") {
            Some(j) => WriteField::Goal(joint_index(cx, name, f, j, joints)?),
            None => return cx.err(f.span(), &format!("{name}.field"), format!("`{s}` is not a command field; use cmd.estop, cmd.manual, cmd.goal.<joint>, cmd.gripper.opening_pct or cmd.move")),
        },
    })
}

fn point<F>(
    cx: &Ctx<'_>,
    name: &str,
    p: &RawPoint,
    field: F,
    source: Source,
) -> Result<Point<F>, MappingError> {
    let write = name.starts_with("write");
    let table = table(cx, name, p, source, write)?;
    let location = match (source, &p.register, &p.node) {
        (Source::Modbus, Some(r), None) => match u16::try_from(*r.get_ref()) {
            Ok(v) => Location::Register(table, v),
            Err(_) => {
                return cx.err(
                    r.span(),
                    &format!("{name}.register"),
                    format!("{} is not a register address (0-65535)", r.get_ref()),
                )
            }
        },
        (Source::Opcua, None, Some(n)) => {
            let id = n.get_ref();
            if !id.starts_with("ns=") || !id.contains(';') {
                return cx.err(
                    n.span(),
                    &format!("{name}.node"),
                    format!("`{id}` is not a node id like ns=2;s=Robot.Rail"),
                );
            }
            Location::Node(id.clone())
        }
        (Source::Modbus, _, Some(n)) => {
            return cx.err(
                n.span(),
                &format!("{name}.node"),
                "a Modbus device has registers, not nodes: use register = <address>",
            )
        }
        (Source::Opcua, Some(r), _) => {
            return cx.err(
                r.span(),
                &format!("{name}.register"),
                "an OPC UA device has nodes, not registers: use node = \"ns=..;..\"",
            )
        }
        (Source::Modbus, None, None) => {
            return cx.err(
                p.field.span(),
                &format!("{name}.register"),
                "missing: where the value lives (register = <address>)",
            )
        }
        (Source::Opcua, None, None) => {
            return cx.err(
                p.field.span(),
                &format!("{name}.node"),
                "missing: where the value lives (node = \"ns=..;..\")",
            )
        }
    };
    let scale = p.scale.as_ref().map_or(Ok(1.0), |s| {
        if s.get_ref().is_finite() && *s.get_ref() != 0.0 {
            Ok(*s.get_ref())
        } else {
            cx.err(
                s.span(),
                &format!("{name}.scale"),
                format!("{} must be finite and non-zero", s.get_ref()),
            )
        }
    })?;
    let offset = p.offset.as_ref().map_or(Ok(0.0), |o| {
        if o.get_ref().is_finite() {
            Ok(*o.get_ref())
        } else {
            cx.err(o.span(), &format!("{name}.offset"), "must be finite")
        }
    })?;
    let value_type = match (&p.value_type, table.bits()) {
        (None, false) => ValueType::U16,
        (None, true) => ValueType::Bool,
        (Some(t), true) if *t.get_ref() != ValueType::Bool => {
            return cx.err(
                t.span(),
                &format!("{name}.type"),
                format!("a {table} holds one bit: type = \"bool\""),
            )
        }
        (Some(t), _) => *t.get_ref(),
    };
    Ok(Point {
        field,
        location,
        value_type,
        order: p.order.as_ref().map_or(ByteOrder::Abcd, |o| *o.get_ref()),
        scale,
        offset,
        unit: p.unit.as_ref().map_or(Unit::None, |u| *u.get_ref()),
    })
}

/// The point's Modbus table (holding registers unless it says): read-only tables refused for
/// writes, tables refused for OPC UA.
fn table(
    cx: &Ctx<'_>,
    name: &str,
    p: &RawPoint,
    source: Source,
    write: bool,
) -> Result<Table, MappingError> {
    let Some(t) = &p.table else {
        return Ok(Table::Holding);
    };
    let field = format!("{name}.table");
    if source == Source::Opcua {
        return cx.err(
            t.span(),
            &field,
            "an OPC UA device has nodes, not Modbus tables: remove `table`",
        );
    }
    let table = *t.get_ref();
    if write && !table.writable() {
        return cx.err(
            t.span(),
            &field,
            format!("a {table} is read only: commands go to a holding register or a coil"),
        );
    }
    Ok(table)
}

fn check_unique<F: Eq + std::hash::Hash + Copy>(
    cx: &Ctx<'_>,
    raw: &[RawPoint],
    points: &[Point<F>],
    what: &str,
) -> Result<(), MappingError> {
    let mut seen: HashMap<F, usize> = HashMap::new();
    for (i, p) in points.iter().enumerate() {
        if let Some(first) = seen.insert(p.field, i) {
            return cx.err(
                raw[i].field.span(),
                &format!("{what}[{i}].field"),
                format!(
                    "`{}` is mapped twice (also {what}[{first}])",
                    raw[i].field.get_ref()
                ),
            );
        }
    }
    Ok(())
}

fn check_overlaps(
    cx: &Ctx<'_>,
    raw_r: &[RawPoint],
    reads: &[Point<ReadField>],
    raw_w: &[RawPoint],
    writes: &[Point<WriteField>],
) -> Result<(), MappingError> {
    let mut taken: HashMap<(Table, u16), String> = HashMap::new();
    let all = reads
        .iter()
        .zip(raw_r)
        .enumerate()
        .map(|(i, (p, r))| (format!("read[{i}]"), &p.location, p.value_type, r))
        .chain(
            writes
                .iter()
                .zip(raw_w)
                .enumerate()
                .map(|(i, (p, r))| (format!("write[{i}]"), &p.location, p.value_type, r)),
        );
    for (name, loc, t, raw) in all {
        if let Location::Register(table, first) = loc {
            for reg in u32::from(*first)..u32::from(*first) + u32::from(t.registers()) {
                let Ok(reg) = u16::try_from(reg) else {
                    return cx.err(
                        raw.field.span(),
                        &format!("{name}.register"),
                        "a 32-bit value does not fit after register 65535",
                    );
                };
                if let Some(other) = taken.insert((*table, reg), name.clone()) {
                    return cx.err(
                        raw.register
                            .as_ref()
                            .map_or(raw.field.span(), Spanned::span),
                        &format!("{name}.register"),
                        format!("{table} {reg} is also used by {other}"),
                    );
                }
            }
        }
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    const GOOD: &str = r#"robot = "wiring7-1"
kind = "wiring7"
source = "modbus"
address = "127.0.0.1:5020"

[[read]]
field = "joints.position.rail"
register = 0
type = "f32"
unit = "mm"

[[read]]
field = "gripper.current_ma"
register = 2
scale = 0.1
unit = "ma"

[[write]]
field = "cmd.estop"
register = 100
type = "bool"
"#;

    #[test]
    fn a_good_file_parses_with_defaults() {
        let m = parse(GOOD).unwrap();
        assert_eq!(m.kind, RobotKind::Wiring7);
        assert_eq!(m.source, Source::Modbus);
        assert_eq!((m.unit_id, m.poll_hz, m.mode), (1, 50.0, Mode::Poll));
        assert_eq!(m.reads[0].field, ReadField::JointPosition(0));
        assert_eq!(m.reads[0].location, Location::Register(Table::Holding, 0));
        assert_eq!(m.reads[0].value_type, ValueType::F32);
        assert!((m.reads[0].unit.to_protocol() - 1e-3).abs() < 1e-15);
        assert_eq!(m.reads[1].value_type, ValueType::U16);
        assert_eq!(m.writes[0].field, WriteField::Estop);
    }

    fn error_of(text: &str) -> MappingError {
        parse(text).unwrap_err()
    }

    #[test]
    fn errors_name_the_line_and_the_field() {
        let e = error_of(&GOOD.replace("joints.position.rail", "joints.position.elbow"));
        assert_eq!((e.line, e.field.as_str()), (7, "read[0].field"), "{e}");
        assert!(e.message.contains("rail, joint1"), "{e}");

        let e = error_of(&GOOD.replace("register = 2", "register = 1"));
        assert_eq!((e.line, e.field.as_str()), (14, "read[1].register"), "{e}");
        assert!(
            e.message.contains("register 1 is also used by read[0]"),
            "{e}"
        );

        let e = error_of(&GOOD.replace("type = \"f32\"", "type = \"f128\""));
        assert_eq!((e.line, e.field.as_str()), (9, "read[0].type"), "{e}");
        let e = error_of(&GOOD.replace("scale = 0.1", "scale = \"tenth\""));
        assert_eq!((e.line, e.field.as_str()), (15, "read[1].scale"), "{e}");

        let e = error_of(&GOOD.replace("scale = 0.1", "scale = 0.1\nbyte_order = \"x\""));
        assert_eq!((e.line, e.field.as_str()), (16, "byte_order"), "{e}");

        let e = error_of(&GOOD.replace("kind = \"wiring7\"", "kind = \"scara\""));
        assert_eq!((e.line, e.field.as_str()), (2, "kind"), "{e}");

        let e = error_of(&GOOD.replace("127.0.0.1:5020", "plc.local"));
        assert_eq!((e.line, e.field.as_str()), (4, "address"), "{e}");

        let e = error_of(&GOOD.replace("register = 100", "register = 70000"));
        assert_eq!((e.line, e.field.as_str()), (20, "write[0].register"), "{e}");

        let e = error_of(&GOOD.replace("field = \"cmd.estop\"", "field = \"cmd.launch\""));
        assert_eq!((e.line, e.field.as_str()), (19, "write[0].field"), "{e}");

        let e = error_of(&format!(
            "{GOOD}\n[[read]]\nfield = \"gripper.current_ma\"\nregister = 9\n"
        ));
        assert_eq!(e.field, "read[2].field", "{e}");
        assert!(e.message.contains("mapped twice"), "{e}");

        let e = error_of(&GOOD.replace("register = 0\n", "node = \"ns=2;s=Rail\"\n"));
        assert_eq!((e.line, e.field.as_str()), (8, "read[0].node"), "{e}");

        let e = error_of(&GOOD.replace("type = \"f32\"", "type = \"f32\"\norder = \"dbca\""));
        assert_eq!((e.line, e.field.as_str()), (10, "read[0].order"), "{e}");
    }

    #[test]
    fn tables_and_byte_orders() {
        let text = GOOD
            .replace(
                "type = \"f32\"",
                "type = \"f32\"\ntable = \"input\"\norder = \"little\"",
            )
            .replace("register = 2\n", "register = 0\n")
            .replace(
                "register = 100\ntype = \"bool\"",
                "register = 100\ntable = \"coil\"",
            );
        let m = parse(&text).unwrap();
        // The same address in two tables is two places.
        assert_eq!(m.reads[0].location, Location::Register(Table::Input, 0));
        assert_eq!(m.reads[1].location, Location::Register(Table::Holding, 0));
        assert_eq!(m.reads[0].order, ByteOrder::Cdab);
        assert_eq!(m.writes[0].location, Location::Register(Table::Coil, 100));
        assert_eq!(m.writes[0].value_type, ValueType::Bool);
        assert_eq!(
            parse(&text.replace("\"little\"", "\"badc\""))
                .unwrap()
                .reads[0]
                .order,
            ByteOrder::Badc
        );

        let e = error_of(&GOOD.replace("register = 100\n", "register = 100\ntable = \"input\"\n"));
        assert_eq!((e.line, e.field.as_str()), (21, "write[0].table"), "{e}");
        assert!(e.message.contains("input register is read only"), "{e}");
        let e = error_of(&GOOD.replace("type = \"f32\"", "type = \"f32\"\ntable = \"discrete\""));
        assert_eq!((e.line, e.field.as_str()), (9, "read[0].type"), "{e}");
        assert!(e.message.contains("discrete input holds one bit"), "{e}");
        let e = error_of(&GOOD.replace("type = \"f32\"", "type = \"f32\"\ntable = \"eeprom\""));
        assert_eq!((e.line, e.field.as_str()), (10, "read[0].table"), "{e}");
    }

    #[test]
    fn opcua_files_use_nodes() {
        let text = r#"robot = "w-1"
kind = "wiring7"
source = "opcua"
address = "opc.tcp://127.0.0.1:4840/twin"

[[read]]
field = "joints.position.joint1"
node = "ns=2;s=Robot.Joint1"
type = "f32"
unit = "deg"
"#;
        let m = parse(text).unwrap();
        assert_eq!(
            m.reads[0].location,
            Location::Node("ns=2;s=Robot.Joint1".into())
        );
        assert_eq!(m.reads[0].field, ReadField::JointPosition(1));
        let e = error_of(&text.replace("node = \"ns=2;s=Robot.Joint1\"", "register = 3"));
        assert_eq!((e.line, e.field.as_str()), (8, "read[0].register"), "{e}");
        assert_eq!(
            parse(&text.replace(
                "source = \"opcua\"",
                "source = \"opcua\"\nmode = \"subscribe\""
            ))
            .unwrap()
            .mode,
            Mode::Subscribe
        );
        let e =
            error_of(&text.replace("source = \"opcua\"", "source = \"opcua\"\nmode = \"push\""));
        assert_eq!((e.line, e.field.as_str()), (4, "mode"), "{e}");
        let e = error_of(&GOOD.replace(
            "source = \"modbus\"",
            "source = \"modbus\"\nmode = \"subscribe\"",
        ));
        assert_eq!((e.line, e.field.as_str()), (4, "mode"), "{e}");
        assert!(e.message.contains("no subscriptions"), "{e}");
        let e = error_of(&text.replace("unit = \"deg\"", "unit = \"deg\"\ntable = \"input\""));
        assert_eq!((e.line, e.field.as_str()), (11, "read[0].table"), "{e}");
    }
}
