//! `edge-agent`: emulates one robot controller, or a fleet of one kind, on the Twinmesh.

use anyhow::Context;
use clap::Parser;
use edge_agent::controller::EmulatorParams;
use edge_agent::emulator::{DriveParams, GripperParams, ServoParams};
use edge_agent::AgentConfig;
use meshlink::ZenohArgs;

/// Emulate robot controllers and publish their telemetry on Zenoh.
#[derive(Debug, Parser)]
#[command(name = "edge-agent", version, about)]
struct Cli {
    /// Where the robot's state comes from: the built-in emulator, a real device bridged
    /// over Modbus TCP or OPC UA, or a ROS 2 robot's topics (each with --mapping).
    #[arg(long, value_enum, default_value_t = Source::Emulator)]
    source: Source,
    /// Folders of robot model folders (each sub-folder holding a URDF is a model, named after
    /// its folder; a model folder itself also works), whose models this agent can run
    /// besides the built-in kinds. Repeatable.
    #[arg(long = "models", value_name = "DIR")]
    models: Vec<std::path::PathBuf>,
    /// The robot's model: a built-in kind (wiring7, jackal, jetcobot, ur5) or the name of a
    /// model folder under --models (the emulator; a bridge takes it from its mapping file).
    #[arg(
        long = "model",
        visible_alias = "kind",
        value_name = "NAME",
        required_unless_present = "mapping"
    )]
    model: Option<String>,
    /// Robot id; with --count N > 1 the robots are `<robot>-1` .. `<robot>-N`.
    #[arg(long, required_unless_present = "mapping")]
    robot: Option<String>,
    /// The device's mapping file with --source modbus|opcua (TOML; see
    /// edge-agent/src/bridge/mapping.rs and deploy/mappings/): the robot, its kind, the
    /// device's address and where each telemetry field and command lives on it. With
    /// --source ros2: the robot, its kind, its ROS 2 domain and topics
    /// (edge-agent/src/bridge/ros2/mapping.rs, deploy/mappings/rosbot-ros2.toml).
    #[arg(long, conflicts_with_all = ["model", "robot", "count"])]
    mapping: Option<std::path::PathBuf>,
    /// Number of robots in this process (one Zenoh session for all).
    #[arg(long, default_value_t = 1)]
    count: usize,
    /// Control and telemetry rate, Hz.
    #[arg(long, default_value_t = 50.0)]
    rate_hz: f64,
    /// Rate of the periodic controller status, Hz (also sent on every change).
    #[arg(long, default_value_t = 10.0)]
    status_rate_hz: f64,
    /// Seed of the emulators' noise.
    #[arg(long, default_value_t = 1)]
    seed: u64,
    /// The emulated servos' position-loop bandwidth, Hz (their physics: inertia, friction with
    /// stiction, backlash, a torque limit; the twin estimates a first-order model of it).
    #[arg(long, default_value_t = ServoParams::default().bandwidth_hz)]
    servo_bandwidth_hz: f64,
    /// Fraction of the reference velocity the servos feed forward, 0..=1 (less: the joints
    /// trail a moving reference).
    #[arg(long, default_value_t = ServoParams::default().feedforward)]
    servo_feedforward: f64,
    /// Servo actuation dead time, s.
    #[arg(long, default_value_t = ServoParams::default().dead_time_s)]
    servo_dead_time_s: f64,
    /// Backlash of the revolute joints' gears, rad.
    #[arg(long, default_value_t = ServoParams::default().backlash_rad)]
    servo_backlash_rad: f64,
    /// Standard deviation of measured joint positions, rad (m for the rail).
    #[arg(long, default_value_t = ServoParams::default().position_noise)]
    position_noise: f64,
    /// Payload carried by a jackal, kg.
    #[arg(long, default_value_t = 0.0)]
    payload_kg: f64,
    /// Keep this many seconds of telemetry per key in an advanced-publisher cache, so that a
    /// twin-core with `--recover` gets what a partition made it miss (0: off).
    #[arg(long, default_value_t = 0.0)]
    cache_s: f64,
    /// Serve the emulated robot's PLC on this address (with --plc-mapping; one robot per
    /// process). Repeat the pair to serve both protocols.
    #[arg(long, requires = "plc_mapping")]
    plc_listen: Vec<std::net::SocketAddr>,
    /// The PLC's points for the --plc-listen of the same position: a mapping file whose
    /// `source` picks Modbus TCP (deploy/mappings/wiring7-plc.toml) or OPC UA
    /// (deploy/mappings/wiring7-opcua.toml); its reads are where the PLC puts the
    /// controller's state, its writes the command points.
    #[arg(long, requires = "plc_listen")]
    plc_mapping: Vec<std::path::PathBuf>,
    #[command(flatten)]
    zenoh: ZenohArgs,
}

/// Where a robot's state comes from.
#[derive(Debug, Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
enum Source {
    /// The built-in controller emulator.
    Emulator,
    /// A Modbus TCP device (PLC), by --mapping.
    Modbus,
    /// An OPC UA server, by --mapping.
    Opcua,
    /// A ROS 2 robot's topics (DDS), by --mapping (edge-agent/src/bridge/ros2/mapping.rs,
    /// deploy/mappings/rosbot-ros2.toml).
    Ros2,
}

fn read_mapping(path: &std::path::Path) -> anyhow::Result<edge_agent::bridge::mapping::Mapping> {
    let text = std::fs::read_to_string(path)
        .with_context(|| format!("reading the mapping file {}", path.display()))?;
    edge_agent::bridge::mapping::parse(&text)
        .with_context(|| format!("mapping file {}", path.display()))
}

/// The emulators' parameters from the command line.
fn emulator_params(cli: &Cli) -> EmulatorParams {
    EmulatorParams {
        servo: ServoParams {
            bandwidth_hz: cli.servo_bandwidth_hz,
            feedforward: cli.servo_feedforward,
            dead_time_s: cli.servo_dead_time_s,
            backlash_rad: cli.servo_backlash_rad,
            position_noise: cli.position_noise,
            ..ServoParams::default()
        },
        gripper: GripperParams::default(),
        drive: DriveParams {
            payload_kg: cli.payload_kg,
            ..DriveParams::default()
        },
    }
}

fn main() -> anyhow::Result<()> {
    meshlink::init_tracing();
    meshlink::markdown_help::<Cli>();
    let cli = Cli::parse();
    // The models of --models become robot kinds before anything names one (the mapping files
    // too).
    robot_models::register_dirs(&cli.models).context("--models")?;
    if let (Some(path), Source::Ros2) = (&cli.mapping, cli.source) {
        let text = std::fs::read_to_string(path)
            .with_context(|| format!("reading the mapping file {}", path.display()))?;
        let mapping = edge_agent::bridge::ros2::parse(&text)
            .with_context(|| format!("mapping file {}", path.display()))?;
        let runtime = meshlink::runtime().context("starting the tokio runtime")?;
        return runtime
            .block_on(edge_agent::bridge::ros2::run(
                mapping,
                &cli.zenoh,
                meshlink::shutdown::signal(),
            ))
            .context("edge-agent (ROS 2 bridge) failed");
    }
    if let Some(path) = &cli.mapping {
        let mapping = read_mapping(path)?;
        let wanted = match cli.source {
            Source::Emulator => anyhow::bail!(
                "--mapping bridges a device: give --source modbus or --source opcua with it"
            ),
            Source::Modbus => edge_agent::bridge::mapping::Source::Modbus,
            Source::Opcua => edge_agent::bridge::mapping::Source::Opcua,
            Source::Ros2 => unreachable!("a ROS 2 mapping is parsed above"),
        };
        if mapping.source != wanted {
            anyhow::bail!(
                "mapping file {}: its source is {}, not {} as --source says",
                path.display(),
                format!("{:?}", mapping.source).to_lowercase(),
                format!("{wanted:?}").to_lowercase()
            );
        }
        let runtime = meshlink::runtime().context("starting the tokio runtime")?;
        return runtime
            .block_on(edge_agent::bridge::run::run(
                mapping,
                &cli.zenoh,
                meshlink::shutdown::signal(),
            ))
            .context("edge-agent (bridge) failed");
    }
    if cli.source != Source::Emulator {
        anyhow::bail!(
            "--source {} needs --mapping <file>: the device's address and points",
            format!("{:?}", cli.source).to_lowercase()
        );
    }
    let (Some(model), Some(robot)) = (cli.model.as_deref(), cli.robot.clone()) else {
        anyhow::bail!(
            "--model and --robot are needed to emulate a robot (or --mapping to bridge one)"
        );
    };
    let kind = robot_models::kind_named(model).map_err(|e| anyhow::anyhow!("--model: {e}"))?;
    let params = emulator_params(&cli);
    if cli.plc_listen.len() != cli.plc_mapping.len() {
        anyhow::bail!(
            "{} --plc-listen and {} --plc-mapping: give them in pairs",
            cli.plc_listen.len(),
            cli.plc_mapping.len()
        );
    }
    let plc = cli
        .plc_listen
        .iter()
        .zip(&cli.plc_mapping)
        .map(|(addr, path)| Ok((*addr, read_mapping(path)?)))
        .collect::<anyhow::Result<Vec<_>>>()?;
    let config = AgentConfig {
        kind,
        robot,
        count: cli.count,
        rate_hz: cli.rate_hz,
        status_rate_hz: cli.status_rate_hz,
        seed: cli.seed,
        params,
        cache_s: cli.cache_s,
        zenoh: cli.zenoh,
        plc,
    };
    let runtime = meshlink::runtime().context("starting the tokio runtime")?;
    runtime
        .block_on(edge_agent::run(config, meshlink::shutdown::signal()))
        .context("edge-agent failed")
}
