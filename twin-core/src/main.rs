//! `twin-core`: mirrors every robot of the mesh and answers twin queries.

use anyhow::Context;
use clap::Parser;
use meshlink::ZenohArgs;
use twin_core::limits::ListenerLimits;
use twin_core::safety::SafetyConfig;
use twin_core::TwinConfig;

/// `meshlink::init_tracing`'s filter: `RustDDS` warns of every reader it has no locator for yet
/// during discovery, and ros2-client of every topic it creates.
const LOG_FILTER: &str = "info,zenoh=warn,zenoh_transport=warn,rustdds=error,ros2_client=error";

/// Mirror every robot's telemetry and serve `twin/<robot>/state` over Zenoh.
#[derive(Debug, Parser)]
#[command(name = "twin-core", version, about)]
struct Cli {
    /// Folders of robot model folders (each sub-folder holding a URDF is a model, named after
    /// its folder; a model folder itself also works) whose robots this twin mirrors, besides
    /// the built-in kinds. Repeatable.
    #[arg(long = "models", value_name = "DIR")]
    models: Vec<std::path::PathBuf>,
    /// Instance id (the `<instance>` of `twin/@core/<instance>/stats`).
    #[arg(long, default_value = "twin-core")]
    instance: String,
    /// Gripper current that trips the e-stop, mA (default: each robot's damage level).
    #[arg(long)]
    current_limit_ma: Option<f64>,
    /// A moving link closer than this to a scene object trips the e-stop, m.
    #[arg(long, default_value_t = SafetyConfig::default().collision_radius_m)]
    collision_radius_m: f64,
    /// Turn the safety interlocks off (the robots' own limits still hold).
    #[arg(long)]
    no_interlocks: bool,
    /// Record every telemetry, command, event and twin message to MCAP files in this
    /// directory (rotated, chunked, zstd; synced every `--record-sync-ms`).
    #[arg(long)]
    record: Option<std::path::PathBuf>,
    /// Start a new recording file at this size, MiB.
    #[arg(long, default_value_t = 512)]
    record_max_file_mib: u64,
    /// Start a new recording file at this age, s.
    #[arg(long, default_value_t = 60)]
    record_max_file_s: u64,
    /// Close the chunk and fsync the recording this often, ms (a crash loses at most this).
    #[arg(long, default_value_t = 1000)]
    record_sync_ms: u64,
    /// Recent telemetry kept in memory for history queries, s (at least twice the file age;
    /// about 10 MB per 50 Hz stream per 10 minutes). Older ranges are read from the files.
    #[arg(long, default_value_t = 120)]
    record_window_s: u64,
    /// What --record writes: twinmesh (every key's documents, the Foxglove channels; the
    /// twin's history queries read it) or ros2 (a rosbag2 bag of the ROS 2 gateway's topics,
    /// for `ros2 bag` and other ROS 2 tools; no history queries).
    #[arg(long, value_enum, default_value_t = twin_core::config::RecordProfile::Twinmesh, requires = "record")]
    record_profile: twin_core::config::RecordProfile,
    /// Serve the web HMI (3D view, charts, alarms, controls) on this address, e.g.
    /// `127.0.0.1:8080` (port 0: any free port; the address is logged).
    #[arg(long)]
    http: Option<std::net::SocketAddr>,
    /// The web HMI's operators: a file of `<user> <token>` lines (tokens of 16 characters or
    /// more; `#` comments). Or one token in the environment, `TWINMESH_HTTP_TOKEN` (user
    /// `operator`). With operators the API asks for a token (bearer header) or a login
    /// session; without them `--http` must be a loopback address.
    #[arg(long)]
    http_users: Option<std::path::PathBuf>,
    /// Serve the web HMI over TLS with this certificate chain (PEM; e.g. deploy/certs.sh's
    /// `<identity>.pem`); needs `--http-tls-key`.
    #[arg(long, requires = "http_tls_key")]
    http_tls_cert: Option<std::path::PathBuf>,
    /// The private key of `--http-tls-cert` (PEM).
    #[arg(long, requires = "http_tls_cert")]
    http_tls_key: Option<std::path::PathBuf>,
    /// Recover telemetry missed during a partition from the edge agents' caches (agents run
    /// with `--cache-s`): the mirror and the recording get every sample, in order.
    #[arg(long)]
    recover: bool,
    /// Share the fleet with the other twin-core instances started with `--shard` (each
    /// needs its own `--instance`): each owns a subset of the robots (rendezvous hashing over
    /// the members' liveliness tokens), and a dead member's robots pass to the others.
    #[arg(long)]
    shard: bool,
    #[command(flatten)]
    admission: AdmissionArgs,
    #[command(flatten)]
    ros2: Ros2Args,
    #[command(flatten)]
    foxglove: FoxgloveArgs,
    #[command(flatten)]
    opcua: OpcuaArgs,
    #[command(flatten)]
    listeners: ListenerArgs,
    #[command(flatten)]
    zenoh: ZenohArgs,
}

/// The caps and timeouts of the listeners (`--http`, `--foxglove`, `--opcua`: each has its
/// own caps).
#[derive(Debug, clap::Args)]
struct ListenerArgs {
    /// The time a client has for its request head, WebSocket upgrade, TLS handshake or OPC
    /// UA `Hello`, s.
    #[arg(long = "listener-header-timeout-s", value_name = "LISTENER_HEADER_TIMEOUT_S",
          default_value_t = ListenerLimits::default().header_timeout.as_secs(),
          value_parser = clap::value_parser!(u64).range(1..))]
    header_timeout_s: u64,
    /// Close a listener's connection that moves no byte either way this long, s (a Foxglove
    /// client is pinged after half of it; the HMI's requests may take longer).
    #[arg(long = "listener-idle-timeout-s", value_name = "LISTENER_IDLE_TIMEOUT_S",
          default_value_t = ListenerLimits::default().idle_timeout.as_secs(),
          value_parser = clap::value_parser!(u64).range(2..))]
    idle_timeout_s: u64,
    /// Connections of one client address to one listener at most (more are closed at once).
    #[arg(long = "listener-max-per-address", value_name = "LISTENER_MAX_PER_ADDRESS",
          default_value_t = ListenerLimits::default().max_per_address)]
    max_per_address: usize,
    /// Connections of one listener at most (more are closed at once).
    #[arg(long = "listener-max-connections", value_name = "LISTENER_MAX_CONNECTIONS",
          default_value_t = ListenerLimits::default().max_connections)]
    max_connections: usize,
    /// Open files the listeners' connections leave to Zenoh (an e-stop session can always be
    /// opened), the recorder and the rest; at most a quarter of the limit, which twin-core
    /// raises to the hard limit at start.
    #[arg(long = "listener-fd-reserve", value_name = "LISTENER_FD_RESERVE",
          default_value_t = ListenerLimits::default().fd_reserve)]
    fd_reserve: usize,
}

impl ListenerArgs {
    fn limits(&self) -> ListenerLimits {
        ListenerLimits {
            header_timeout: std::time::Duration::from_secs(self.header_timeout_s),
            idle_timeout: std::time::Duration::from_secs(self.idle_timeout_s),
            max_per_address: self.max_per_address,
            max_connections: self.max_connections,
            fd_reserve: self.fd_reserve,
            ..ListenerLimits::default()
        }
    }
}

/// Which robots and readings the mirror takes.
#[derive(Debug, clap::Args)]
struct AdmissionArgs {
    /// Mirror only this robot (repeat the flag for more; default: every announced robot).
    /// Telemetry of another robot is refused and counted (`not_configured`).
    #[arg(long = "robot-id", value_name = "ID")]
    robot_ids: Vec<String>,
    /// The most robots mirrored at once; telemetry of a further robot is refused and
    /// counted (`robot_limit`).
    #[arg(long, default_value_t = twin_core::mirror::Admission::default().max_robots)]
    max_robots: usize,
    /// Forget a robot (the mirror and every view: HMI, OPC UA, Foxglove, ROS 2) once it has
    /// been gone this long (no liveliness token), s; 0: never.
    #[arg(long, default_value_t = 600)]
    evict_after_s: u64,
    /// Refuse telemetry stamped further ahead of the twin's clock than this, ms (counted
    /// `future_stamp`); older live stamps are mirrored but kept out of the latency figures.
    #[arg(long, default_value_t = 10_000)]
    max_clock_skew_ms: u64,
    /// Raise a robot's sensor-fault alarm after this many consecutive impossible readings
    /// (outside the joint limits, faster than the robot can move).
    #[arg(long, default_value_t = twin_core::mirror::Admission::default().sensor_fault_after)]
    sensor_fault_after: u64,
    /// Mirror telemetry of robots without a liveliness token too (tools that publish
    /// telemetry without announcing a robot; not for a plant).
    #[arg(long)]
    accept_unannounced: bool,
}

impl AdmissionArgs {
    fn admission(self) -> twin_core::mirror::Admission {
        twin_core::mirror::Admission {
            require_announcement: !self.accept_unannounced,
            robots: (!self.robot_ids.is_empty()).then(|| self.robot_ids.into_iter().collect()),
            max_robots: self.max_robots,
            evict_after: (self.evict_after_s > 0)
                .then(|| std::time::Duration::from_secs(self.evict_after_s)),
            clock_skew: std::time::Duration::from_millis(self.max_clock_skew_ms),
            sensor_fault_after: self.sensor_fault_after,
            ..twin_core::mirror::Admission::default()
        }
    }
}

/// The live Foxglove server's flags.
#[derive(Debug, clap::Args)]
struct FoxgloveArgs {
    /// Serve the twin live to the Foxglove app over the Foxglove WebSocket protocol on this
    /// address, e.g. `127.0.0.1:8765` (port 0: any free port; the address is logged): the
    /// robots drawn by link, their frames, paths, plans, logs, as in the recordings.
    #[arg(long)]
    foxglove: Option<std::net::SocketAddr>,
    /// Let `--foxglove` listen on a non-loopback address (the protocol has no
    /// authentication: anyone who reaches the port sees the fleet).
    #[arg(long, requires = "foxglove")]
    foxglove_public: bool,
}

/// The OPC UA Robotics server's flags.
#[derive(Debug, clap::Args)]
struct OpcuaArgs {
    /// Serve every mirrored robot as an OPC UA Robotics (OPC 40010-1) `MotionDeviceSystem`
    /// under DI's `DeviceSet` on this address, e.g. `127.0.0.1:4840` or
    /// `opc.tcp://0.0.0.0:4840` (port 0: any free port; the address is logged). Sign and
    /// encrypt only (`Basic256Sha256`, `Aes256_Sha256_RsaPss`).
    #[arg(long, value_parser = parse_opcua_addr, requires_all = ["opcua_cert", "opcua_key"])]
    opcua: Option<std::net::SocketAddr>,
    /// The server's certificate (DER), made by `deploy/opcua-certs.sh <dir> twin
    /// urn:twinmesh:twin-core`.
    #[arg(long, requires = "opcua")]
    opcua_cert: Option<std::path::PathBuf>,
    /// The private key of `--opcua-cert` (PEM).
    #[arg(long, requires = "opcua")]
    opcua_key: Option<std::path::PathBuf>,
    /// A client certificate to trust (DER or PEM; repeat the flag for more). Others are
    /// refused and copied to the PKI directory's `rejected/`.
    #[arg(long, requires = "opcua")]
    opcua_trust: Vec<std::path::PathBuf>,
    /// The users: a file of `<user> <password>` lines (passwords of 16 characters or more;
    /// `#` comments), the web HMI's format.
    #[arg(long, requires = "opcua")]
    opcua_users: Option<std::path::PathBuf>,
    /// Accept anonymous sessions too (still signed and encrypted).
    #[arg(long, requires = "opcua")]
    opcua_anonymous: bool,
    /// The PKI directory (`trusted/`, `rejected/`; default: a new one in the temporary
    /// directory). Certificates already in its `trusted/` are trusted.
    #[arg(long, requires = "opcua")]
    opcua_pki: Option<std::path::PathBuf>,
}

/// `host:port`, or an `opc.tcp://host:port[/]` endpoint URL.
fn parse_opcua_addr(s: &str) -> Result<std::net::SocketAddr, String> {
    let bare = s
        .strip_prefix("opc.tcp://")
        .unwrap_or(s)
        .trim_end_matches('/');
    bare.parse()
        .map_err(|e| format!("`{s}`: {e} (give ip:port or opc.tcp://ip:port)"))
}

/// The ROS 2 gateway role's flags.
#[derive(Debug, clap::Args)]
struct Ros2Args {
    /// Show every mirrored robot in ROS 2 (DDS, no ROS installation needed): under
    /// `/<robot id with - as _>` its `joint_states`, `robot_description`, a mobile robot's
    /// `odom`, and `/tf`, `/tf_static`, `/diagnostics`.
    #[arg(long)]
    ros2: bool,
    /// The ROS 2 domain (`ROS_DOMAIN_ID`, 0-232).
    #[arg(long, default_value_t = 0, env = "ROS_DOMAIN_ID")]
    ros2_domain: u16,
    /// The local addresses whose interfaces DDS discovery and data use, comma separated
    /// (default: every interface); `127.0.0.1` keeps ROS 2 traffic on this machine.
    #[arg(long, value_delimiter = ',', requires = "ros2")]
    ros2_networks: Vec<std::net::IpAddr>,
    /// Take commands from ROS 2: `/<ns>/cmd_vel` (mobile robots), `/<ns>/joint_trajectory`
    /// (arms; rehearsed, refused when the rehearsal fails) and the `/<ns>/estop` service.
    #[arg(long, requires = "ros2")]
    ros2_commands: bool,
}

fn main() -> anyhow::Result<()> {
    // The listeners' libraries' lines limited per call site (a client can cause them).
    twin_core::limits::init_tracing(LOG_FILTER);
    meshlink::markdown_help::<Cli>();
    let cli = Cli::parse();
    // The models of --models become robot kinds before the twin mirrors anything.
    robot_models::register_dirs(&cli.models).context("--models")?;
    // The open-file limit raised, the listeners' budget made and logged.
    twin_core::limits::configure(cli.listeners.limits());
    let http_users = match (
        &cli.http_users,
        std::env::var(twin_core::hmi::auth::TOKEN_ENV),
    ) {
        (Some(file), _) => Some(twin_core::hmi::auth::Users::from_file(file)?),
        (None, Ok(token)) => Some(twin_core::hmi::auth::Users::single(&token)?),
        (None, Err(_)) => None,
    };
    let opcua = match cli.opcua.opcua {
        Some(addr) => Some(twin_core::opcua_robotics::OpcuaConfig {
            addr,
            certificate: cli.opcua.opcua_cert.context("--opcua needs --opcua-cert")?,
            private_key: cli.opcua.opcua_key.context("--opcua needs --opcua-key")?,
            trusted: cli.opcua.opcua_trust,
            users: cli
                .opcua
                .opcua_users
                .as_deref()
                .map(twin_core::hmi::auth::Users::from_file)
                .transpose()
                .context("--opcua-users")?,
            anonymous: cli.opcua.opcua_anonymous,
            pki: cli.opcua.opcua_pki,
        }),
        None => None,
    };
    let config = TwinConfig {
        instance: cli.instance,
        zenoh: cli.zenoh,
        safety: SafetyConfig {
            enabled: !cli.no_interlocks,
            current_limit_ma: cli.current_limit_ma,
            collision_radius_m: cli.collision_radius_m,
        },
        record: cli.record.map(|dir| {
            let mut r = recorder::RecordConfig::new(dir);
            r.max_file_bytes = cli.record_max_file_mib << 20;
            r.max_file_age = std::time::Duration::from_secs(cli.record_max_file_s);
            r.sync_interval = std::time::Duration::from_millis(cli.record_sync_ms);
            r.history_window = std::time::Duration::from_secs(cli.record_window_s);
            r.recover = cli.recover;
            r
        }),
        record_profile: cli.record_profile,
        http: cli.http,
        foxglove: cli.foxglove.foxglove,
        foxglove_public: cli.foxglove.foxglove_public,
        opcua,
        http_users,
        http_tls: cli
            .http_tls_cert
            .zip(cli.http_tls_key)
            .map(|(cert, key)| twin_core::hmi::tls::TlsFiles { cert, key }),
        recover: cli.recover,
        shard: cli.shard,
        ros2: cli.ros2.ros2.then_some(twin_core::config::Ros2Config {
            dds: ros2_gateway::DdsConfig {
                domain: cli.ros2.ros2_domain,
                networks: cli.ros2.ros2_networks,
            },
            commands: cli.ros2.ros2_commands,
        }),
        admission: cli.admission.admission(),
    };
    let runtime = meshlink::runtime().context("starting the tokio runtime")?;
    runtime
        .block_on(twin_core::run(config, meshlink::shutdown::signal()))
        .context("twin-core failed")
}
