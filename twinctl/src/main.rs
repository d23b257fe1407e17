//! `twinctl`: the Twinmesh operator CLI over Zenoh.

mod analytics;
mod closed_loop;
mod control;
mod exit;
mod inspect;
mod kin;
mod models;
mod recording;
mod render;
mod replay;
mod teleop;
mod wire;

use std::time::Duration;

use anyhow::Context;
use clap::{Parser, Subcommand};
use meshlink::ZenohArgs;

/// Operate a Twinmesh: list robots, inspect and watch their twins, command them.
///
/// With no --connect, --listen or --zenoh-config, twinctl connects to tcp/127.0.0.1:7447,
/// where the README's demo twin-core listens. Without --zenoh-mode or a configuration file it
/// joins as a Zenoh client of that node.
#[derive(Debug, Parser)]
#[command(name = "twinctl", version, about, after_help = exit::HELP)]
struct Cli {
    /// Print JSON instead of tables (one document per line).
    #[arg(long, global = true)]
    json: bool,
    /// How long to wait for replies, ms.
    #[arg(long, global = true, default_value_t = 2000)]
    timeout_ms: u64,
    #[command(flatten)]
    zenoh: ZenohArgs,
    #[command(subcommand)]
    command: Command,
}

#[derive(Debug, Subcommand)]
enum Command {
    /// List every mirrored robot (a get on twin/*/state).
    Robots(inspect::RobotsArgs),
    /// Show the mirrored state of one robot.
    State {
        /// Robot id.
        robot: String,
    },
    /// Follow the mirrored state of one robot live.
    Watch(inspect::WatchArgs),
    /// Recorded telemetry of one robot and stream over a time range (from a twin-core
    /// running with `--record`).
    History(inspect::HistoryArgs),
    /// Replay a recording's telemetry into the mesh (marked as a replay; commands are never
    /// replayed).
    Replay(replay::ReplayArgs),
    /// Engage (or release) a robot's emergency stop, through the twin's e-stop service
    /// (`--direct`: straight to the robot, for the maintenance identity with the twin down).
    Estop(control::EstopArgs),
    /// Move an arm to a joint goal (a one-point timed trajectory, rehearsed and executed by the
    /// twin).
    Move(control::MoveArgs),
    /// Drive a mobile robot with a velocity command (through the twin).
    Twist(control::TwistArgs),
    /// Command a gripper opening (through the twin).
    Gripper(control::GripperArgs),
    /// Switch a controller's mode, auto or manual (through the twin).
    Mode(control::ModeArgs),
    /// Forward kinematics of an arm: the flange pose in the world frame.
    Fk(kin::FkArgs),
    /// Inverse kinematics of an arm: every joint solution of a flange pose.
    Ik(kin::IkArgs),
    /// Plan a collision-free, timed trajectory for an arm in its cell (not dispatched).
    Plan(kin::PlanArgs),
    /// Rehearse a motion on the virtual robot (simulation mode): plan to a goal or take a
    /// trajectory file, step it at the control rate, report pass or the first violation.
    Rehearse(closed_loop::MotionArgs),
    /// Plan, rehearse, dispatch and wait for completion; report sync error, deviation and the
    /// latency decomposition. Exits non-zero on a failed rehearsal or an aborted motion.
    Execute(closed_loop::ExecuteArgs),
    /// The harness wiring task: lay a blueprint's wire segments (planned, rehearsed against the
    /// bench and its pillars, executed with adaptive clamping); prints a per-segment table.
    Wire(wire::WireArgs),
    /// Inject a drive fault into an emulated jackal (the test bench), through the twin: F0
    /// clears it.
    Fault(control::FaultArgs),
    /// The twin's online fault diagnosis of a jackal (the deployed GA-BP model).
    Diagnosis(analytics::DiagnosisArgs),
    /// Adaptive clamping: the gripper opening the deployed PSO-BP model gives for a cable.
    Clamp(analytics::ClampArgs),
    /// Drive a jackal by velocity commands from the keyboard or a script, through the twin;
    /// prints the command-to-mirror latency the twin measured.
    Teleop(teleop::TeleopArgs),
    /// Run a seed experiment through the twin (`jetcobot-12`: seed 002's 12 planning trials).
    Experiment(twinlab::experiment::ExperimentArgs),
    /// Recording files on this machine: repair what a killed recorder left.
    #[command(subcommand)]
    Recording(recording::RecordingCommand),
    /// Robot model folders: check one on this machine (what the nodes will read and infer),
    /// or list the models the mesh serves.
    #[command(subcommand)]
    Model(models::ModelCommand),
    /// Benchmarks that print a table and write a results file.
    #[command(subcommand)]
    Bench(twinlab::bench::BenchCommand),
}

/// What every subcommand gets (shared with the experiments and benchmarks).
pub use twinlab::Ctx;

/// Calls the twin's service on `key` with `request` and waits `timeout` for the answer. A
/// session just opened may not have learned the twin's queryables yet (a get sent then
/// reaches nobody and ends at once with no reply): the call waits, up to `--timeout-ms`, until
/// the service is reachable.
pub async fn service<Req: protocol::Document, Rep: protocol::Document>(
    ctx: &Ctx,
    key: &str,
    request: &Req,
    timeout: Duration,
) -> anyhow::Result<Rep> {
    meshlink::query::wait_matched(&ctx.session, key, ctx.timeout).await?;
    Ok(meshlink::query::call(&ctx.session, key, request, timeout).await?)
}

/// How long twinctl waits for the mesh's robot model indexes.
const MODEL_SYNC_TIMEOUT: Duration = Duration::from_secs(3);

fn main() -> std::process::ExitCode {
    meshlink::init_tracing_with("warn,zenoh=error");
    match real_main() {
        Ok(()) => std::process::ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("error: {e:#}");
            std::process::ExitCode::from(exit::code(&e))
        }
    }
}

fn real_main() -> anyhow::Result<()> {
    meshlink::markdown_help::<Cli>();
    let mut cli = Cli::parse();
    let runtime = meshlink::runtime().context("starting the tokio runtime")?;
    runtime.block_on(async move {
        // Benchmarks start their own processes and sessions.
        if let Command::Bench(b) = cli.command {
            return twinlab::bench::run(b, &cli.zenoh).await;
        }
        // Local files only: no session.
        if let Command::Recording(r) = &cli.command {
            return recording::run(r, cli.json);
        }
        if let Command::Model(models::ModelCommand::Check { folders }) = &cli.command {
            return models::check(folders, cli.json);
        }
        if cli.zenoh.is_unconfigured() {
            cli.zenoh.connect = vec!["tcp/127.0.0.1:7447".into()];
        }
        // A short-lived tool joins as a Zenoh client of the peer it connects to (which routes
        // for it), not as a peer of the whole mesh.
        if cli.zenoh.mode.is_none() && cli.zenoh.zenoh_config.is_none() {
            cli.zenoh.mode = Some(meshlink::ZenohMode::Client);
        }
        let session = meshlink::open_session(&cli.zenoh).await.with_context(|| {
            format!(
                "opening the Zenoh session (is a twin-core or router listening on {}?)",
                cli.zenoh.connect.join(", ")
            )
        })?;
        // The robot models served on the mesh that this build lacks (a user's model folders),
        // so that the documents naming them decode; not before an e-stop, which needs none.
        if !matches!(cli.command, Command::Estop(_)) {
            if let Err(e) = robot_models::mesh::sync(&session, MODEL_SYNC_TIMEOUT).await {
                tracing::warn!("listing the robot models on the mesh: {e}");
            }
        }
        let ctx = Ctx {
            session,
            json: cli.json,
            timeout: Duration::from_millis(cli.timeout_ms),
        };
        let result = match cli.command {
            Command::Robots(a) => inspect::robots(&ctx, &a).await,
            Command::State { robot } => inspect::state(&ctx, &robot).await,
            Command::Watch(a) => inspect::watch(&ctx, &a).await,
            Command::History(a) => inspect::history(&ctx, &a).await,
            Command::Replay(a) => replay::replay(&ctx, &a).await,
            Command::Estop(a) => control::estop(&ctx, &a).await,
            Command::Move(a) => control::move_joints(&ctx, &a).await,
            Command::Twist(a) => control::twist(&ctx, &a).await,
            Command::Gripper(a) => control::gripper(&ctx, &a).await,
            Command::Mode(a) => control::mode(&ctx, &a).await,
            Command::Fk(a) => kin::fk(&ctx, &a).await,
            Command::Ik(a) => kin::ik(&ctx, &a).await,
            Command::Plan(a) => kin::plan(&ctx, &a).await,
            Command::Rehearse(a) => closed_loop::rehearse(&ctx, &a).await,
            Command::Execute(a) => closed_loop::execute(&ctx, &a).await,
            Command::Wire(a) => wire::wire(&ctx, &a).await,
            Command::Teleop(a) => teleop::run(&ctx, &a).await,
            Command::Fault(a) => control::fault(&ctx, &a).await,
            Command::Diagnosis(a) => analytics::diagnosis(&ctx, &a).await,
            Command::Clamp(a) => analytics::clamp(&ctx, &a).await,
            Command::Experiment(a) => twinlab::experiment::run(&ctx, &a).await,
            Command::Model(models::ModelCommand::List) => models::list(&ctx).await,
            Command::Bench(_)
            | Command::Recording(_)
            | Command::Model(models::ModelCommand::Check { .. }) => {
                unreachable!("handled above")
            }
        };
        let _ = ctx.session.close().await;
        result
    })
}

#[cfg(test)]
mod tests {
    use clap::{CommandFactory, Parser};

    use super::Cli;

    #[test]
    fn subcommands_parse_next_to_the_global_zenoh_flags() {
        Cli::command().debug_assert();
        // `mode`'s positional once shared its id with the global `--zenoh-mode`, and clap
        // panicked on `twinctl mode <robot> manual`.
        for args in [
            &["twinctl", "mode", "r-1", "manual"][..],
            &["twinctl", "--zenoh-mode", "peer", "mode", "r-1", "auto"],
            &["twinctl", "--json", "robots", "--kind", "jackal"],
            &[
                "twinctl",
                "estop",
                "r-1",
                "--release",
                "--connect",
                "tcp/127.0.0.1:1",
            ],
            &["twinctl", "estop", "r-1", "--direct"],
            &["twinctl", "twist", "r-1", "--linear", "0.2", "--direct"],
            &[
                "twinctl", "move", "r-1", "--joints", "0,0", "--direct", "--wait",
            ],
        ] {
            if let Err(e) = Cli::try_parse_from(args) {
                panic!("{args:?}: {e}");
            }
        }
    }
}
