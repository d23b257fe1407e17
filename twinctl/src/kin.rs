//! `fk` and `ik`: the twin's kinematics services.

use anyhow::{bail, Context};
use protocol::keys;
use protocol::messages::twin::{FkReply, FkRequest, IkReply, IkRequest, PoseDoc};

use crate::render;
use crate::Ctx;

/// `twinctl fk`
#[derive(Debug, clap::Args)]
pub struct FkArgs {
    /// Robot id.
    robot: String,
    /// Joint values in the robot's joint order (wiring7: rail in m first, then six angles in
    /// rad); default: the mirrored joints.
    #[arg(long, value_delimiter = ',', allow_hyphen_values = true)]
    joints: Option<Vec<f64>>,
    /// Print every link frame too.
    #[arg(long)]
    frames: bool,
}

pub async fn fk(ctx: &Ctx, args: &FkArgs) -> anyhow::Result<()> {
    keys::validate_robot_id(&args.robot)?;
    let reply: FkReply = crate::service(
        ctx,
        &keys::twin_fk(&args.robot),
        &FkRequest {
            joints: args.joints.clone(),
        },
        ctx.timeout,
    )
    .await
    .with_context(|| format!("forward kinematics of `{}`", args.robot))?;
    if ctx.json {
        let mut out = serde_json::json!({
            "position_m": reply.flange.position_m,
            "rotation": reply.flange.rotation,
        });
        if args.frames {
            out["frames"] = serde_json::to_value(&reply.frames)?;
        }
        println!("{out}");
        return Ok(());
    }
    let mut t = render::table(&["frame", "x m", "y m", "z m", "rotation (rows)"]);
    let rows: Vec<(String, &PoseDoc)> = if args.frames {
        reply
            .frames
            .iter()
            .enumerate()
            .map(|(i, f)| {
                (
                    if i == 0 {
                        "base".to_owned()
                    } else {
                        format!("link {i}")
                    },
                    f,
                )
            })
            .collect()
    } else {
        vec![("flange".to_owned(), &reply.flange)]
    };
    for (name, f) in rows {
        let r = f.rotation;
        t.add_row(vec![
            name,
            format!("{:.6}", f.position_m[0]),
            format!("{:.6}", f.position_m[1]),
            format!("{:.6}", f.position_m[2]),
            format!(
                "[{:.4} {:.4} {:.4}] [{:.4} {:.4} {:.4}] [{:.4} {:.4} {:.4}]",
                r[0][0], r[0][1], r[0][2], r[1][0], r[1][1], r[1][2], r[2][0], r[2][1], r[2][2]
            ),
        ]);
    }
    println!("{t}");
    Ok(())
}

/// `twinctl ik`
#[derive(Debug, clap::Args)]
pub struct IkArgs {
    /// Robot id.
    robot: String,
    /// Flange position in the world frame, m: x,y,z.
    #[arg(
        long,
        value_delimiter = ',',
        allow_hyphen_values = true,
        required = true
    )]
    position: Vec<f64>,
    /// Flange rotation matrix, row by row: r00,r01,r02,r10,...,r22.
    #[arg(
        long,
        value_delimiter = ',',
        allow_hyphen_values = true,
        required_unless_present_any = ["quaternion", "rpy"],
        conflicts_with_all = ["quaternion", "rpy"]
    )]
    rotation: Option<Vec<f64>>,
    /// Flange orientation as a unit quaternion w,x,y,z (normalised here).
    #[arg(
        long,
        value_delimiter = ',',
        allow_hyphen_values = true,
        conflicts_with = "rpy"
    )]
    quaternion: Option<Vec<f64>>,
    /// Flange orientation as roll,pitch,yaw in rad about the fixed world x, y, z axes (REP-103:
    /// R = Rz(yaw) Ry(pitch) Rx(roll)).
    #[arg(long, value_delimiter = ',', allow_hyphen_values = true)]
    rpy: Option<Vec<f64>>,
    /// The previous configuration, for the continuity choice.
    #[arg(long, value_delimiter = ',', allow_hyphen_values = true)]
    near: Option<Vec<f64>>,
}

pub async fn ik(ctx: &Ctx, args: &IkArgs) -> anyhow::Result<()> {
    keys::validate_robot_id(&args.robot)?;
    let [x, y, z] = args.position[..] else {
        bail!(
            "--position needs 3 values (x,y,z), got {}",
            args.position.len()
        );
    };
    let rotation = match (&args.rotation, &args.quaternion, &args.rpy) {
        (Some(m), _, _) if m.len() == 9 => orientation(m)?,
        (Some(m), _, _) => bail!(
            "--rotation needs 9 values (the matrix row by row), got {}",
            m.len()
        ),
        (None, Some(q), _) if q.len() == 4 => orientation(q)?,
        (None, Some(q), _) => bail!("--quaternion needs 4 values (w,x,y,z), got {}", q.len()),
        (None, None, Some(e)) if e.len() == 3 => orientation(e)?,
        (None, None, Some(e)) => bail!("--rpy needs 3 values (roll,pitch,yaw), got {}", e.len()),
        (None, None, None) => bail!("give --rotation, --quaternion or --rpy"),
    };
    let request = IkRequest {
        pose: PoseDoc {
            position_m: [x, y, z],
            rotation,
        },
        near: args.near.clone(),
    };
    let reply: IkReply = crate::service(ctx, &keys::twin_ik(&args.robot), &request, ctx.timeout)
        .await
        .with_context(|| format!("inverse kinematics of `{}`", args.robot))?;
    if ctx.json {
        println!(
            "{}",
            serde_json::json!({"joints": reply.joints, "candidates": reply.candidates})
        );
        return Ok(());
    }
    let fmt = |q: &[f64]| {
        q.iter()
            .map(|v| format!("{v:.6}"))
            .collect::<Vec<_>>()
            .join(", ")
    };
    println!("chosen:     [{}]", fmt(&reply.joints));
    for (i, c) in reply.candidates.iter().enumerate() {
        println!("candidate {}: [{}]", i + 1, fmt(c));
    }
    Ok(())
}

/// A rotation matrix (rows) from an orientation on the command line: 9 values (the matrix
/// row by row, as given: the twin checks it), 4 (a quaternion w,x,y,z, normalised) or 3 (roll,
/// pitch, yaw in rad about the fixed x, y, z axes: R = Rz(yaw) Ry(pitch) Rx(roll), REP-103).
pub fn orientation(v: &[f64]) -> anyhow::Result<[[f64; 3]; 3]> {
    use nalgebra::{Matrix3, Quaternion, Rotation3, UnitQuaternion};
    if v.iter().any(|x| !x.is_finite()) {
        bail!("the orientation has a value that is not a finite number: {v:?}");
    }
    let m: Matrix3<f64> = match v.len() {
        // As given: the twin checks that it is a rotation.
        9 => Matrix3::from_row_slice(v),
        4 => {
            let q = Quaternion::new(v[0], v[1], v[2], v[3]);
            if q.norm() < 1e-9 {
                bail!("the quaternion {v:?} has no length");
            }
            *UnitQuaternion::from_quaternion(q)
                .to_rotation_matrix()
                .matrix()
        }
        3 => *Rotation3::from_euler_angles(v[0], v[1], v[2]).matrix(),
        n => bail!(
            "an orientation is 9 (matrix), 4 (quaternion) or 3 (roll,pitch,yaw) values, got {n}"
        ),
    };
    Ok(std::array::from_fn(|r| std::array::from_fn(|c| m[(r, c)])))
}

/// A goal on the command line: joints or a flange pose, and planner options.
#[derive(Debug, clap::Args)]
pub struct GoalArgs {
    /// Goal joints, in the robot's joint order.
    #[arg(
        long,
        value_delimiter = ',',
        allow_hyphen_values = true,
        conflicts_with = "goal_pose"
    )]
    pub goal_joints: Option<Vec<f64>>,
    /// Goal flange pose: x,y,z (m) then the orientation: the rotation matrix row by row (12
    /// values in all), a unit quaternion w,x,y,z (7) or roll,pitch,yaw in rad about the fixed
    /// x, y, z axes (6).
    #[arg(long, value_delimiter = ',', allow_hyphen_values = true)]
    pub goal_pose: Option<Vec<f64>>,
    /// RNG seed of the planner.
    #[arg(long)]
    pub seed: Option<u64>,
    /// Planning time budget, ms.
    #[arg(long)]
    pub time_budget_ms: Option<f64>,
}

impl GoalArgs {
    /// The goal, if one was given.
    pub fn goal(&self) -> anyhow::Result<Option<protocol::messages::twin::PlanGoal>> {
        let pose = match &self.goal_pose {
            Some(v) if matches!(v.len(), 6 | 7 | 12) => Some(PoseDoc {
                position_m: [v[0], v[1], v[2]],
                rotation: orientation(&v[3..])?,
            }),
            Some(v) => bail!(
                "--goal-pose needs x,y,z and an orientation: 12 values (the rotation row by row), 7 (a quaternion w,x,y,z) or 6 (roll,pitch,yaw); got {}",
                v.len()
            ),
            None => None,
        };
        if pose.is_none() && self.goal_joints.is_none() {
            return Ok(None);
        }
        Ok(Some(protocol::messages::twin::PlanGoal {
            joints: self.goal_joints.clone(),
            pose,
        }))
    }

    /// The planner options.
    #[must_use]
    pub fn options(&self) -> protocol::messages::twin::PlanOptionsDoc {
        protocol::messages::twin::PlanOptionsDoc {
            seed: self.seed,
            time_budget_ms: self.time_budget_ms,
        }
    }

    /// The planning time budget, for query timeouts.
    #[must_use]
    pub fn budget(&self) -> std::time::Duration {
        std::time::Duration::from_secs_f64(self.time_budget_ms.unwrap_or(2000.0) / 1000.0)
    }
}

/// `twinctl plan`
#[derive(Debug, clap::Args)]
pub struct PlanArgs {
    /// Robot id.
    robot: String,
    #[command(flatten)]
    goal: GoalArgs,
    /// Start joints (default: the mirrored joints).
    #[arg(long, value_delimiter = ',', allow_hyphen_values = true)]
    start: Option<Vec<f64>>,
}

pub async fn plan(ctx: &Ctx, args: &PlanArgs) -> anyhow::Result<()> {
    use protocol::messages::twin::{PlanReply, PlanRequest};
    keys::validate_robot_id(&args.robot)?;
    let Some(goal) = args.goal.goal()? else {
        bail!("give --goal-joints or --goal-pose");
    };
    let request = PlanRequest {
        goal,
        start: args.start.clone(),
        options: args.goal.options(),
    };
    let timeout = ctx.timeout + args.goal.budget();
    let reply: PlanReply = crate::service(ctx, &keys::twin_plan(&args.robot), &request, timeout)
        .await
        .with_context(|| format!("planning for `{}`", args.robot))?;
    if ctx.json {
        println!("{}", String::from_utf8_lossy(&protocol::encode(&reply)?));
        return Ok(());
    }
    let s = &reply.stats;
    let mut t = render::table(&[
        "trajectory",
        "planning ms",
        "post ms",
        "waypoints raw",
        "waypoints",
        "path length",
        "duration s",
    ]);
    t.add_row(vec![
        reply.trajectory.id.clone(),
        format!("{:.3}", s.planning_time_ms),
        format!("{:.3}", s.post_time_ms),
        s.waypoints_raw.to_string(),
        s.waypoints.to_string(),
        format!("{:.3}", s.path_length),
        format!("{:.3}", s.duration_s),
    ]);
    println!("{t}");
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::orientation;

    fn close(a: [[f64; 3]; 3], b: [[f64; 3]; 3]) -> bool {
        a.iter()
            .flatten()
            .zip(b.iter().flatten())
            .all(|(x, y)| (x - y).abs() < 1e-9)
    }

    #[test]
    fn the_three_orientation_forms_agree() {
        let yaw90 = [[0.0, -1.0, 0.0], [1.0, 0.0, 0.0], [0.0, 0.0, 1.0]];
        let h = std::f64::consts::FRAC_1_SQRT_2;
        let rows = |m: [[f64; 3]; 3]| m.iter().flatten().copied().collect::<Vec<_>>();
        for given in [
            rows(yaw90),
            vec![h, 0.0, 0.0, h],
            vec![2.0 * h, 0.0, 0.0, 2.0 * h],
            vec![0.0, 0.0, std::f64::consts::FRAC_PI_2],
        ] {
            let got = orientation(&given).unwrap_or_else(|e| panic!("{given:?}: {e}"));
            assert!(close(got, yaw90), "{given:?}: {got:?}");
        }
        // Roll then pitch about the fixed axes: Ry(pi/2) Rx(pi/2).
        let got = orientation(&[
            std::f64::consts::FRAC_PI_2,
            std::f64::consts::FRAC_PI_2,
            0.0,
        ])
        .unwrap_or_else(|e| panic!("{e}"));
        assert!(
            close(got, [[0.0, 1.0, 0.0], [0.0, 0.0, -1.0], [-1.0, 0.0, 0.0]]),
            "{got:?}"
        );
        for bad in [vec![0.0; 4], vec![1.0; 5], vec![f64::NAN, 0.0, 0.0]] {
            assert!(orientation(&bad).is_err(), "{bad:?}");
        }
    }
}
