//! Parsing the mapping file: TOML with spans, so every error names its line and field.

use std::collections::HashMap;

use protocol::toml_text::{field_in_message, line_of};
use protocol::RobotKind;
use serde::Deserialize;
use toml::Spanned;

use super::{
    ByteOrder, Location, Mapping, MappingError, Mode, Point, ReadField, Source, Table, Unit,
    ValueType, WriteField,
};

// The user guide's reference page (`docs/src/reference/mapping.md`) is generated from these
// structs' fields and doc comments (`file_schema`).
/// A mapping file (TOML): the device, then `[[read]]` and `[[write]]` entries.
#[derive(Deserialize, schemars::JsonSchema)]
#[serde(deny_unknown_fields)]
struct RawFile {
    /// The robot id the bridge publishes as (ASCII letters, digits, `-` and `_`).
    #[schemars(with = "String")]
    robot: Spanned<String>,
    /// The robot's kind: `wiring7`, `jackal`, `jetcobot` or `ur5`. Fixes the joints that
    /// `joints.*` fields name.
    #[schemars(with = "String")]
    kind: Spanned<String>,
    /// The device protocol: `modbus` or `opcua`; must match `--source`.
    #[schemars(with = "String")]
    source: Spanned<String>,
    /// Where the device is: `host:port` (Modbus TCP) or `opc.tcp://host:port/path` (OPC UA).
    #[schemars(with = "String")]
    address: Spanned<String>,
    /// Modbus unit (slave) id, 0-255. Default 1. Modbus only.
    #[schemars(with = "Option<i64>")]
    unit_id: Option<Spanned<i64>>,
    /// Poll rate, Hz (or an OPC UA subscription's publishing rate). Default 50.
    #[schemars(with = "Option<f64>")]
    poll_hz: Option<Spanned<f64>>,
    /// `poll` (read every point at `poll_hz`) or `subscribe` (OPC UA: one subscription with a
    /// monitored item per node; the device sends changes, and a read each second checks that
    /// it answers). Default `poll`.
    #[schemars(with = "Option<String>")]
    mode: Option<Spanned<String>>,
    /// OPC UA security policy: `None` (default), `Basic256Sha256`, `Aes128_Sha256_RsaOaep` or
    /// `Aes256_Sha256_RsaPss`. Any but `None` needs `certificate`, `private_key` and
    /// `server_certificate`.
    #[schemars(with = "Option<String>")]
    security_policy: Option<Spanned<String>>,
    /// OPC UA message security, required with a policy: `sign` or `sign_and_encrypt`.
    #[schemars(with = "Option<String>")]
    security_mode: Option<Spanned<String>>,
    /// The bridge's application certificate (DER or PEM), e.g. from `deploy/opcua-certs.sh`
    /// (a path, relative to the agent's working directory).
    #[schemars(with = "Option<String>")]
    certificate: Option<Spanned<String>>,
    /// The bridge's private key (PEM).
    #[schemars(with = "Option<String>")]
    private_key: Option<Spanned<String>>,
    /// The device's certificate (DER or PEM): the only server certificate trusted.
    #[schemars(with = "Option<String>")]
    server_certificate: Option<Spanned<String>>,
    /// OPC UA user name; needs a security policy (no passwords in clear).
    #[schemars(with = "Option<String>")]
    user: Option<Spanned<String>>,
    /// The environment variable that holds `user`'s password.
    #[schemars(with = "Option<String>")]
    password_env: Option<Spanned<String>>,
    /// Telemetry read from the device, one entry per field.
    #[serde(default)]
    read: Vec<RawPoint>,
    /// Commands written to the device, one entry per field.
    #[serde(default)]
    write: Vec<RawPoint>,
}

/// One `[[read]]` or `[[write]]` entry: a telemetry field or a command, and where it lives on
/// the device.
#[derive(Deserialize, schemars::JsonSchema)]
#[serde(deny_unknown_fields)]
struct RawPoint {
    /// Read: `joints.position.<joint>`, `joints.velocity.<joint>`, `gripper.opening_pct`,
    /// `gripper.current_ma`, `status.estop`, `status.manual`, `status.moving` (a move in
    /// progress). Write: `cmd.estop`, `cmd.manual`, `cmd.goal.<joint>`,
    /// `cmd.gripper.opening_pct`, `cmd.move` (written last: the device starts the move).
    #[schemars(with = "String")]
    field: Spanned<String>,
    /// Modbus: the address in the table (0-based).
    #[schemars(with = "Option<i64>")]
    register: Option<Spanned<i64>>,
    /// OPC UA: the node id, e.g. `ns=2;s=Robot.Rail`.
    #[schemars(with = "Option<String>")]
    node: Option<Spanned<String>>,
    /// The raw type on the device. Default `u16` (`bool` in coils and discrete inputs).
    #[serde(rename = "type")]
    #[schemars(with = "Option<ValueType>")]
    value_type: Option<Spanned<ValueType>>,
    /// Byte order over the registers (Modbus). Default `abcd`.
    #[schemars(with = "Option<ByteOrder>")]
    order: Option<Spanned<ByteOrder>>,
    /// The Modbus table. Default `holding`; commands go to holding registers or coils.
    #[schemars(with = "Option<Table>")]
    table: Option<Spanned<Table>>,
    /// value = raw * scale + offset, in `unit`. Default 1.
    #[schemars(with = "Option<f64>")]
    scale: Option<Spanned<f64>>,
    /// See `scale`. Default 0.
    #[schemars(with = "Option<f64>")]
    offset: Option<Spanned<f64>>,
    /// The unit of the scaled value, converted to the protocol's (SI, or `current_ma` and
    /// `opening_pct` as named). Default `none`.
    #[schemars(with = "Option<Unit>")]
    unit: Option<Spanned<Unit>>,
}

/// The JSON Schema of a mapping file's fields, as the parser takes them (the user guide's
/// reference page is generated from it).
#[must_use]
pub fn file_schema() -> schemars::Schema {
    schemars::schema_for!(RawFile)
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

/// A TOML error of a mapping file `text` (the Modbus/OPC UA mappings', the ROS 2 ones') as
/// a [`MappingError`]: its line, and the field it names or the one on that line.
pub(crate) fn toml_error(text: &str, e: &toml::de::Error) -> MappingError {
    let line = e.span().map_or(1, |s| line_of(text, s.start));
    let message = e.message().to_owned();
    let field = field_in_message(&message).map_or_else(
        || protocol::toml_text::place(text, line).field(),
        ToOwned::to_owned,
    );
    MappingError {
        line,
        field,
        message,
    }
}

/// Parses and checks a mapping file.
///
/// # Errors
/// The first problem, with its line and field.
pub fn parse(text: &str) -> Result<Mapping, MappingError> {
    let raw: RawFile = toml::from_str(text).map_err(|e| toml_error(text, &e))?;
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
    let (security, user) = security(&cx, &raw, source)?;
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
        security,
        user,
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

/// OPC UA security policies the bridge speaks besides `None`.
const POLICIES: [&str; 3] = [
    "Basic256Sha256",
    "Aes128_Sha256_RsaOaep",
    "Aes256_Sha256_RsaPss",
];

/// The OPC UA session's security and user.
fn security(
    cx: &Ctx<'_>,
    raw: &RawFile,
    source: Source,
) -> Result<(Option<super::OpcuaSecurity>, Option<super::OpcuaUser>), MappingError> {
    let opcua_only = [
        ("security_policy", &raw.security_policy),
        ("security_mode", &raw.security_mode),
        ("certificate", &raw.certificate),
        ("private_key", &raw.private_key),
        ("server_certificate", &raw.server_certificate),
        ("user", &raw.user),
        ("password_env", &raw.password_env),
    ];
    if source != Source::Opcua {
        if let Some((name, Some(v))) = opcua_only.iter().find(|(_, v)| v.is_some()) {
            return cx.err(
                v.span(),
                name,
                "an OPC UA setting; Modbus TCP has no security or users",
            );
        }
        return Ok((None, None));
    }
    let policy = raw
        .security_policy
        .as_ref()
        .map_or("None", |p| p.get_ref().as_str());
    let security = if policy == "None" {
        if let Some((name, Some(v))) = opcua_only[1..5].iter().find(|(_, v)| v.is_some()) {
            return cx.err(
                v.span(),
                name,
                "only with a security policy: set security_policy = \"Basic256Sha256\"",
            );
        }
        None
    } else {
        let at = raw.security_policy.as_ref().map_or(0..0, Spanned::span);
        if !POLICIES.contains(&policy) {
            return cx.err(
                at,
                "security_policy",
                format!("`{policy}`: use None, {}", POLICIES.join(", ")),
            );
        }
        let mode = match raw
            .security_mode
            .as_ref()
            .map(|m| (m.get_ref().as_str(), m.span()))
        {
            Some(("sign", _)) => super::SignMode::Sign,
            Some(("sign_and_encrypt", _)) => super::SignMode::SignAndEncrypt,
            Some((other, span)) => {
                return cx.err(
                    span,
                    "security_mode",
                    format!("`{other}`: use sign or sign_and_encrypt"),
                )
            }
            None => {
                return cx.err(
                    at,
                    "security_mode",
                    "a security policy needs security_mode = \"sign\" or \"sign_and_encrypt\"",
                )
            }
        };
        let path = |name: &str, v: &Option<Spanned<String>>| match v {
            Some(p) => Ok(std::path::PathBuf::from(p.get_ref())),
            None => cx.err(
                at.clone(),
                name,
                format!("a security policy needs {name} (a file path)"),
            ),
        };
        Some(super::OpcuaSecurity {
            policy: policy.to_owned(),
            mode,
            certificate: path("certificate", &raw.certificate)?,
            private_key: path("private_key", &raw.private_key)?,
            server_certificate: path("server_certificate", &raw.server_certificate)?,
        })
    };
    let user = user(cx, raw)?;
    if user.is_some() && security.is_none() {
        let at = raw.user.as_ref().map_or(0..0, Spanned::span);
        return cx.err(
            at,
            "user",
            "a password over security policy None travels in clear: set a security_policy",
        );
    }
    Ok((security, user))
}

/// The OPC UA user and the environment variable of its password.
fn user(cx: &Ctx<'_>, raw: &RawFile) -> Result<Option<super::OpcuaUser>, MappingError> {
    Ok(match (&raw.user, &raw.password_env) {
        (Some(u), Some(p)) => Some(super::OpcuaUser {
            name: u.get_ref().clone(),
            password_env: p.get_ref().clone(),
        }),
        (Some(u), None) => {
            return cx.err(
                u.span(),
                "password_env",
                "a user needs password_env: the environment variable holding the password",
            )
        }
        (None, Some(p)) => return cx.err(p.span(), "user", "password_env without a user"),
        (None, None) => None,
    })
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
