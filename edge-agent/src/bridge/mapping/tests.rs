//! The mapping file's parser: good files, and every error with its line and field.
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
    let e = error_of(&text.replace("source = \"opcua\"", "source = \"opcua\"\nmode = \"push\""));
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

#[test]
fn opcua_security_and_users_are_checked() {
    let text = r#"robot = "w-1"
kind = "wiring7"
source = "opcua"
address = "opc.tcp://127.0.0.1:4840/twin"
security_policy = "Basic256Sha256"
security_mode = "sign_and_encrypt"
certificate = "certs/edge.der"
private_key = "certs/edge.pem"
server_certificate = "certs/plc.der"
user = "operator"
password_env = "PLC_PASSWORD"

[[read]]
field = "joints.position.joint1"
node = "ns=2;s=Robot.Joint1"
"#;
    let m = parse(text).unwrap();
    let s = m.security.unwrap();
    assert_eq!(
        (s.policy.as_str(), s.mode),
        ("Basic256Sha256", super::SignMode::SignAndEncrypt)
    );
    assert_eq!(s.server_certificate, std::path::Path::new("certs/plc.der"));
    assert_eq!(m.user.unwrap().password_env, "PLC_PASSWORD");
    let e = error_of(&text.replace("Basic256Sha256", "Basic128Rsa15"));
    assert_eq!((e.line, e.field.as_str()), (5, "security_policy"), "{e}");
    let e = error_of(&text.replace("security_mode = \"sign_and_encrypt\"\n", ""));
    assert_eq!(e.field, "security_mode", "{e}");
    let e = error_of(&text.replace("server_certificate = \"certs/plc.der\"\n", ""));
    assert_eq!(e.field, "server_certificate", "{e}");
    let e = error_of(&text.replace("password_env = \"PLC_PASSWORD\"\n", ""));
    assert_eq!((e.line, e.field.as_str()), (10, "password_env"), "{e}");
    // A password in clear: refused.
    let clear = text
        .lines()
        .filter(|l| {
            !["security_", "certificate", "private_key"]
                .iter()
                .any(|k| l.starts_with(k) || l.starts_with(&format!("server_{k}")))
        })
        .collect::<Vec<_>>()
        .join("\n");
    let e = error_of(&clear);
    assert_eq!(e.field, "user", "{e}");
    assert!(e.message.contains("in clear"), "{e}");
    // Modbus has none of it.
    let e = error_of(&GOOD.replace("source = \"modbus\"", "source = \"modbus\"\nuser = \"x\""));
    assert_eq!(e.field, "user", "{e}");
}
