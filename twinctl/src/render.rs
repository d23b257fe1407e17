//! Human-readable tables of twin documents.

use std::fmt::Write as _;

use protocol::messages::twin::TwinState;
use protocol::robots::JointType;

/// Columns of [`robot_row`].
pub const ROBOT_COLUMNS: [&str; 8] = [
    "robot",
    "kind",
    "online",
    "mode",
    "e-stop",
    "age ms",
    "latency ms",
    "trajectory",
];

pub use twinlab::table;

/// Age of the newest telemetry, ms.
pub fn age_ms(s: &TwinState) -> f64 {
    protocol::time::delta_ms(s.last_update_ns, protocol::time::now_ns()).max(0.0)
}

/// A joint value in its display unit (deg for revolute, m for prismatic, rad for wheels).
pub fn joint_value(s: &TwinState, i: usize, value: f64) -> String {
    let d = s.kind.description();
    match d.joints.get(i).map(|j| j.joint_type) {
        Some(JointType::Revolute) => format!("{:.2}°", value.to_degrees()),
        Some(JointType::Prismatic) => format!("{value:.4} m"),
        _ => format!("{value:.3} rad"),
    }
}

/// One line of the robot list.
pub fn robot_row(s: &TwinState) -> Vec<String> {
    let (mode, estop, traj) = match &s.status {
        Some(st) => (
            st.mode.to_string(),
            if st.estop {
                "ENGAGED".to_owned()
            } else {
                "-".to_owned()
            },
            st.trajectory.as_ref().map_or("-".to_owned(), |t| {
                format!("{} {:?} {:.0}%", t.id, t.phase, t.progress * 100.0).to_lowercase()
            }),
        ),
        None => ("?".into(), "?".into(), "-".into()),
    };
    vec![
        s.robot.clone(),
        s.kind.to_string(),
        if s.online { "yes".into() } else { "NO".into() },
        mode,
        estop,
        format!("{:.0}", age_ms(s)),
        format!("{:.2}", s.latency_ms),
        traj,
    ]
}

/// The full state of one robot as text.
pub fn state_text(s: &TwinState) -> String {
    let mut out = String::new();
    let mut head = table(&ROBOT_COLUMNS);
    head.add_row(robot_row(s));
    out.push_str(&head.to_string());
    out.push('\n');
    let mut joints = table(&["joint", "position", "velocity", "effort"]);
    for (i, name) in s.joints.names.iter().enumerate() {
        let p = s.joints.position.get(i).copied().unwrap_or(f64::NAN);
        let v = s.joints.velocity.get(i).copied().unwrap_or(f64::NAN);
        let e = s.joints.effort.get(i).copied().unwrap_or(f64::NAN);
        joints.add_row(vec![
            name.clone(),
            joint_value(s, i, p),
            format!("{v:.4}"),
            format!("{e:.3}"),
        ]);
    }
    out.push_str(&joints.to_string());
    out.push('\n');
    if let Some(g) = &s.gripper {
        let mut t = table(&["gripper opening %", "current mA", "gripping", "cable mm"]);
        t.add_row(vec![
            format!("{:.1}", g.opening_pct),
            format!("{:.2}", g.current_ma),
            g.gripping.to_string(),
            g.cable_diameter_mm
                .map_or("-".into(), |d| format!("{d:.2}")),
        ]);
        out.push_str(&t.to_string());
        out.push('\n');
    }
    if let (Some(p), Some(tw)) = (&s.pose, &s.twist) {
        let mut t = table(&["x m", "y m", "heading °", "v m/s", "ω rad/s"]);
        t.add_row(vec![
            format!("{:.3}", p.x),
            format!("{:.3}", p.y),
            format!("{:.2}", p.heading.to_degrees()),
            format!("{:.3}", tw.linear),
            format!("{:.3}", tw.angular),
        ]);
        out.push_str(&t.to_string());
        out.push('\n');
    }
    if let Some(motors) = &s.motors {
        let mut t = table(&["motor", "current A", "voltage V", "wheel rad/s", "encoder"]);
        for m in motors {
            t.add_row(vec![
                m.name.clone(),
                format!("{:.3}", m.current_a),
                format!("{:.2}", m.voltage_v),
                format!("{:.3}", m.wheel_speed_rad_s),
                m.encoder_count.to_string(),
            ]);
        }
        out.push_str(&t.to_string());
        out.push('\n');
    }
    if let Some(st) = &s.status {
        if !st.faults.is_empty() {
            let _ = writeln!(out, "faults: {}", st.faults.join(", "));
        }
        if let Some(r) = &st.estop_reason {
            let _ = writeln!(out, "e-stop reason: {r}");
        }
    }
    let _ = writeln!(
        out,
        "telemetry: {} received, {} lost, {} rejected",
        s.counters.received, s.counters.lost, s.counters.rejected
    );
    out
}
