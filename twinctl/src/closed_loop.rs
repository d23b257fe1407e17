//! `twinctl rehearse` and `twinctl execute`: the twin's simulation mode and its
//! plan-rehearse-dispatch loop, through `twin/<robot>/rehearse` and `twin/<robot>/execute`.

use std::time::Duration;

use anyhow::{bail, Context};
use protocol::keys;
use protocol::messages::command::JointTrajectory;
use protocol::messages::twin::{
    ExecuteReply, ExecuteRequest, Rehearsal, RehearseReply, RehearseRequest,
};

use crate::kin::GoalArgs;
use crate::{render, Ctx};

/// What to rehearse or execute.
#[derive(Debug, clap::Args)]
pub struct MotionArgs {
    /// Robot id.
    robot: String,
    #[command(flatten)]
    goal: GoalArgs,
    /// A trajectory document (`twinmesh.joint_trajectory` JSON) to use as it is instead of
    /// planning; its id makes the dispatch idempotent.
    #[arg(long, conflicts_with_all = ["goal_joints", "goal_pose"])]
    trajectory: Option<std::path::PathBuf>,
}

impl MotionArgs {
    fn parts(
        &self,
    ) -> anyhow::Result<(
        Option<protocol::messages::twin::PlanGoal>,
        Option<JointTrajectory>,
    )> {
        keys::validate_robot_id(&self.robot)?;
        let trajectory = match &self.trajectory {
            Some(path) => {
                let bytes =
                    std::fs::read(path).with_context(|| format!("reading {}", path.display()))?;
                Some(
                    protocol::decode::<JointTrajectory>(&bytes)
                        .with_context(|| format!("{} is not a trajectory", path.display()))?,
                )
            }
            None => None,
        };
        let goal = self.goal.goal()?;
        if goal.is_none() && trajectory.is_none() {
            bail!("give --goal-joints, --goal-pose or --trajectory");
        }
        Ok((goal, trajectory))
    }
}

/// `twinctl execute`
#[derive(Debug, clap::Args)]
pub struct ExecuteArgs {
    #[command(flatten)]
    motion: MotionArgs,
    /// Dispatch even if the rehearsal fails.
    #[arg(long)]
    force: bool,
}

fn rehearsal_line(r: &Rehearsal) -> String {
    if r.passed {
        format!(
            "passed ({} steps at {:.0} Hz, {:.3} s simulated, min clearance {})",
            r.steps,
            r.control_rate_hz,
            r.simulated_s,
            r.min_clearance_m
                .map_or_else(|| "> 0.25 m".to_owned(), |c| format!("{:.1} mm", c * 1e3))
        )
    } else {
        format!(
            "FAILED: {}",
            r.violation
                .as_ref()
                .map_or("no reason given", |v| v.message.as_str())
        )
    }
}

pub async fn rehearse(ctx: &Ctx, args: &MotionArgs) -> anyhow::Result<()> {
    let (goal, trajectory) = args.parts()?;
    let request = RehearseRequest {
        goal,
        trajectory,
        options: args.goal.options(),
    };
    let reply: RehearseReply = crate::service(
        ctx,
        &keys::twin_rehearse(&args.robot),
        &request,
        ctx.timeout + args.goal.budget(),
    )
    .await
    .with_context(|| format!("rehearsing for `{}`", args.robot))?;
    if ctx.json {
        println!("{}", String::from_utf8_lossy(&protocol::encode(&reply)?));
    } else {
        println!(
            "trajectory {}: rehearsal {}",
            reply.trajectory.id,
            rehearsal_line(&reply.rehearsal)
        );
    }
    if !reply.rehearsal.passed {
        return Err(crate::exit::Refused(format!(
            "rehearsal failed: {}",
            reply
                .rehearsal
                .violation
                .map_or_else(|| "no reason given".to_owned(), |v| v.message)
        ))
        .into());
    }
    Ok(())
}

pub async fn execute(ctx: &Ctx, args: &ExecuteArgs) -> anyhow::Result<()> {
    let (goal, trajectory) = args.motion.parts()?;
    let nominal = trajectory
        .as_ref()
        .and_then(|t| t.points.last().map(|p| p.time_from_start_s))
        .unwrap_or(30.0);
    let request = ExecuteRequest {
        goal,
        trajectory,
        force: args.force,
        options: args.motion.goal.options(),
    };
    // The twin answers when the motion is over.
    let timeout = ctx.timeout
        + args.motion.goal.budget()
        + Duration::from_secs_f64(nominal.max(0.0))
        + Duration::from_secs(15);
    let reply: ExecuteReply = crate::service(
        ctx,
        &keys::twin_execute(&args.motion.robot),
        &request,
        timeout,
    )
    .await
    .with_context(|| format!("executing on `{}`", args.motion.robot))?;
    if ctx.json {
        println!("{}", String::from_utf8_lossy(&protocol::encode(&reply)?));
    } else {
        println!(
            "trajectory {}: rehearsal {}{}",
            reply.trajectory_id,
            rehearsal_line(&reply.rehearsal),
            if reply.forced { " (forced)" } else { "" }
        );
        let mut t = render::table(&[
            "completed",
            "final error",
            "sync error deg",
            "uncompensated deg",
            "deviation rms",
            "after re-estimate",
            "twin->edge ms",
            "execution ms",
            "edge->twin ms",
            "total ms",
        ]);
        let l = &reply.latency_ms;
        t.add_row(vec![
            reply.completed.to_string(),
            format!("{:.5}", reply.final_error_rad),
            format!("{:.3}", reply.sync_error_deg),
            format!("{:.3}", reply.sync_error_uncompensated_deg),
            format!("{:.5}", reply.deviation.rms),
            format!("{:.5}", reply.deviation_after.rms),
            format!("{:.2}", l.twin_to_edge_ms),
            format!("{:.1}", l.edge_execution_ms),
            format!("{:.2}", l.edge_to_twin_ms),
            format!("{:.1}", l.total_ms),
        ]);
        println!("{t}");
    }
    if !reply.completed {
        return Err(crate::exit::Refused(format!(
            "trajectory {} did not complete: {}",
            reply.trajectory_id,
            reply.aborted.as_deref().unwrap_or("no reason given")
        ))
        .into());
    }
    Ok(())
}
