//! `twinctl model`: robot model folders. `check` loads folders on this machine with the loader
//! every node uses and shows what it read and inferred (or the mistake, by file, element and
//! field); `list` shows the models the mesh serves.

use std::path::PathBuf;

use protocol::robot_model::RobotModel;
use protocol::robots::JointType;

use crate::Ctx;

/// What to do with robot models. (Velocities, accelerations and jerks show in degrees per
/// second for rotations, metres per second for translations.)
#[derive(Debug, clap::Subcommand)]
pub enum ModelCommand {
    /// Load model folders (a vendor's URDF, its meshes and an optional model.toml; a folder
    /// of model folders works too) and show each model as the nodes will run it: family,
    /// frames, joints with their limits, gripper, meshes, hash. Exits non-zero when a folder
    /// is not a valid model, with the file, element and field of the mistake.
    Check {
        /// The folders.
        #[arg(required = true)]
        folders: Vec<PathBuf>,
    },
    /// The robot models the mesh serves (`robots/*/index`): name, hash, files, bytes.
    List,
}

fn limit(t: JointType, v: f64) -> String {
    match t {
        JointType::Prismatic => format!("{v:.4} m"),
        _ if v.is_infinite() => "-".into(),
        _ => format!("{:.2}°", v.to_degrees()),
    }
}

fn rate(t: JointType, v: f64) -> String {
    match t {
        JointType::Prismatic => format!("{v:.3}"),
        _ => format!("{:.1}", v.to_degrees()),
    }
}

/// The summary of a model as a JSON document.
fn summary(m: &RobotModel) -> serde_json::Value {
    serde_json::json!({
        "model": m.name, "hash": m.hash, "title": m.title, "family": m.family.as_str(),
        "urdf": m.urdf_path, "base": m.base, "flange": m.flange, "tool": m.tool,
        "rate_hz": m.rate_hz, "joints": m.joints, "gripper": m.gripper,
        "meshes": m.meshes.len(), "files": m.files.len(), "bytes": m.files.total_bytes(),
    })
}

fn show(m: &RobotModel) {
    let mut t = crate::render::table(&[
        "model", "family", "urdf", "base", "flange", "tool", "meshes", "hash",
    ]);
    t.add_row(vec![
        m.name.clone(),
        m.family.as_str().to_owned(),
        m.urdf_path.clone(),
        m.base.clone(),
        m.flange.clone().unwrap_or_else(|| "-".into()),
        m.tool.clone().unwrap_or_else(|| "-".into()),
        m.meshes.len().to_string(),
        m.hash.chars().take(19).collect(),
    ]);
    println!("{t}");
    let mut j = crate::render::table(&[
        "joint",
        "type",
        "lower",
        "upper",
        "velocity °/s",
        "acceleration °/s²",
        "jerk °/s³",
        "home",
    ]);
    for s in &m.joints {
        j.add_row(vec![
            s.name.clone(),
            format!("{:?}", s.joint_type).to_lowercase(),
            limit(s.joint_type, s.lower),
            limit(s.joint_type, s.upper),
            rate(s.joint_type, s.max_velocity),
            rate(s.joint_type, s.max_acceleration),
            rate(s.joint_type, s.max_jerk),
            limit(s.joint_type, s.home),
        ]);
    }
    println!("{j}");
    if let Some(g) = &m.gripper {
        println!(
            "gripper: joint {}, stroke {:.1} mm, stall {:.0} mA, damage {:.0} mA",
            g.joint.as_deref().unwrap_or("-"),
            g.stroke_mm,
            g.max_current_ma,
            g.damage_current_ma
        );
    }
}

/// `twinctl model check`: loads each folder (or every model folder in it).
///
/// # Errors
/// A folder that cannot be read or is not a valid model.
pub fn check(folders: &[PathBuf], json: bool) -> anyhow::Result<()> {
    let mut failed = Vec::new();
    for dir in folders {
        let found = robot_models::model_folders(dir)?;
        if found.is_empty() {
            failed.push(format!(
                "{}: no model folder (no *.urdf in it or its sub-folders)",
                dir.display()
            ));
        }
        for folder in found {
            match robot_models::load_folder(&folder) {
                Ok(m) if json => println!("{}", summary(&m)),
                Ok(m) => show(&m),
                Err(e) => failed.push(e.to_string()),
            }
        }
    }
    if failed.is_empty() {
        Ok(())
    } else {
        anyhow::bail!("{}", failed.join("\n"))
    }
}

/// `twinctl model list`: the models the mesh serves.
///
/// # Errors
/// The query failed.
pub async fn list(ctx: &Ctx) -> anyhow::Result<()> {
    let served = robot_models::mesh::indexes(
        &ctx.session,
        protocol::keys::ROBOT_MODEL_INDEX_ALL,
        ctx.timeout,
    )
    .await?;
    let mut rows: std::collections::BTreeMap<(String, String), (usize, u64, usize)> =
        std::collections::BTreeMap::new();
    for i in served {
        let bytes = i.files.iter().map(|f| f.bytes).sum();
        let e = rows
            .entry((i.name.clone(), i.hash.clone()))
            .or_insert((i.files.len(), bytes, 0));
        e.2 += 1;
    }
    if ctx.json {
        for ((name, hash), (files, bytes, servers)) in &rows {
            println!(
                "{}",
                serde_json::json!({"model": name, "hash": hash, "files": files, "bytes": bytes, "servers": servers})
            );
        }
        return Ok(());
    }
    let mut t = crate::render::table(&["model", "hash", "files", "bytes", "servers"]);
    for ((name, hash), (files, bytes, servers)) in &rows {
        t.add_row(vec![
            name.clone(),
            hash.chars().take(19).collect(),
            files.to_string(),
            bytes.to_string(),
            servers.to_string(),
        ]);
    }
    println!("{t}");
    Ok(())
}
