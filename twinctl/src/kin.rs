//! `fk` and `ik`: the twin's kinematics services.

use anyhow::{bail, Context};
use meshlink::query::call;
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
    let reply: FkReply = call(
        &ctx.session,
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
        required = true
    )]
    rotation: Vec<f64>,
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
    if args.rotation.len() != 9 {
        bail!(
            "--rotation needs 9 values (the matrix row by row), got {}",
            args.rotation.len()
        );
    }
    let r = &args.rotation;
    let request = IkRequest {
        pose: PoseDoc {
            position_m: [x, y, z],
            rotation: [[r[0], r[1], r[2]], [r[3], r[4], r[5]], [r[6], r[7], r[8]]],
        },
        near: args.near.clone(),
    };
    let reply: IkReply = call(
        &ctx.session,
        &keys::twin_ik(&args.robot),
        &request,
        ctx.timeout,
    )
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
    /// Goal flange pose: x,y,z then the rotation matrix row by row (12 values).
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
            Some(v) if v.len() == 12 => Some(PoseDoc {
                position_m: [v[0], v[1], v[2]],
                rotation: [[v[3], v[4], v[5]], [v[6], v[7], v[8]], [v[9], v[10], v[11]]],
            }),
            Some(v) => bail!(
                "--goal-pose needs 12 values (x,y,z and the rotation row by row), got {}",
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
    let reply: PlanReply = call(
        &ctx.session,
        &keys::twin_plan(&args.robot),
        &request,
        timeout,
    )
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
