//! Configuration of a twin-core process.

use meshlink::ZenohArgs;

/// Everything a twin-core process needs.
#[derive(Debug, Clone)]
pub struct TwinConfig {
    /// Instance id, the `<instance>` of `twin/@core/<instance>/stats`.
    pub instance: String,
    /// Zenoh flags.
    pub zenoh: ZenohArgs,
    /// Safety interlocks.
    pub safety: crate::safety::SafetyConfig,
    /// The recorder role (`--record <dir>`).
    pub record: Option<recorder::RecordConfig>,
    /// What the recording is (`--record-profile`).
    pub record_profile: RecordProfile,
    /// The web HMI's address (`--http`; port 0: any free port).
    pub http: Option<std::net::SocketAddr>,
    /// The live Foxglove WebSocket server's address (`--foxglove`; port 0: any free port).
    pub foxglove: Option<std::net::SocketAddr>,
    /// `--foxglove` may listen on a non-loopback address (`--foxglove-public`).
    pub foxglove_public: bool,
    /// The web HMI's operators (`--http-users`, `TWINMESH_HTTP_TOKEN`); without them the HMI
    /// is open and may listen on loopback only.
    pub http_users: Option<crate::hmi::auth::Users>,
    /// The web HMI over TLS (`--http-tls-cert`, `--http-tls-key`).
    pub http_tls: Option<crate::hmi::tls::TlsFiles>,
    /// Subscribe to telemetry with recovery from the agents' caches (`--recover`): after a
    /// partition the mirror and the recorder get what was published during the cut.
    pub recover: bool,
    /// Join the sharded twin (`--shard`): share the fleet with the other members.
    pub shard: bool,
    /// The ROS 2 gateway role (`--ros2`).
    pub ros2: Option<Ros2Config>,
    /// The OPC UA Robotics server (`--opcua`).
    pub opcua: Option<crate::opcua_robotics::OpcuaConfig>,
    /// Which robots and readings the mirror takes (`--robot-id`, `--max-robots`,
    /// `--evict-after-s`, `--max-clock-skew-ms`, `--sensor-fault-after`).
    pub admission: crate::mirror::Admission,
}

/// What `--record` writes.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, clap::ValueEnum)]
pub enum RecordProfile {
    /// Twinmesh's own: every key's documents as JSON with their schemas, the Foxglove
    /// channels derived from them; the twin's history queries read it.
    #[default]
    Twinmesh,
    /// A rosbag2 bag (MCAP storage, the `ros2` profile): the ROS 2 gateway's topics as CDR
    /// with their `ros2msg` schemas, for `ros2 bag`, `rosbags`, Foxglove's ROS 2 support.
    Ros2,
}

/// The ROS 2 gateway role: where DDS runs and whether ROS 2 may command.
#[derive(Debug, Clone, Default, PartialEq, Eq)]
pub struct Ros2Config {
    /// Domain (`--ros2-domain`) and interfaces (`--ros2-networks`).
    pub dds: ros2_gateway::DdsConfig,
    /// Take `cmd_vel`, `joint_trajectory` and the e-stop service from ROS 2
    /// (`--ros2-commands`).
    pub commands: bool,
}

impl TwinConfig {
    /// A configuration with the given Zenoh flags and the instance id `twin-core`.
    #[must_use]
    pub fn new(zenoh: ZenohArgs) -> Self {
        Self {
            instance: "twin-core".into(),
            zenoh,
            safety: crate::safety::SafetyConfig::default(),
            record: None,
            record_profile: RecordProfile::Twinmesh,
            http: None,
            foxglove: None,
            foxglove_public: false,
            http_users: None,
            http_tls: None,
            recover: false,
            shard: false,
            ros2: None,
            opcua: None,
            admission: crate::mirror::Admission::default(),
        }
    }

    /// Checks the configuration.
    pub fn validate(&self) -> Result<(), String> {
        let r = self.safety.collision_radius_m;
        if !(r.is_finite() && r >= 0.0) {
            return Err(format!("--collision-radius-m {r} must be a distance >= 0"));
        }
        if let Some(l) = self.safety.current_limit_ma {
            if !(l.is_finite() && l > 0.0) {
                return Err(format!("--current-limit-ma {l} must be positive"));
            }
        }
        if let Some(r) = &self.record {
            if r.sync_interval.is_zero() || r.max_file_bytes < 1 << 20 || r.max_file_age.is_zero() {
                return Err(
                    "--record-sync-ms, --record-max-file-s must be positive and --record-max-file-mib at least 1"
                        .into(),
                );
            }
        }
        if let (Some(addr), None) = (self.http, &self.http_users) {
            if !addr.ip().is_loopback() {
                return Err(format!(
                    "--http {addr} is not a loopback address: the web HMI commands robots, so \
                     give its operators (--http-users <file> of `<user> <token>` lines, or \
                     {}=<token>), or listen on 127.0.0.1",
                    crate::hmi::auth::TOKEN_ENV
                ));
            }
        }
        if let Some(addr) = self.foxglove {
            if !addr.ip().is_loopback() && !self.foxglove_public {
                return Err(format!(
                    "--foxglove {addr} is not a loopback address: the Foxglove protocol has no \
                     authentication, so anyone reaching the port sees the fleet; add \
                     --foxglove-public to mean it, or listen on 127.0.0.1"
                ));
            }
        }
        if let Some(o) = &self.opcua {
            o.validate()?;
        }
        self.admission.validate()?;
        if let Some(r) = &self.ros2 {
            if r.dds.domain > ros2_gateway::dds::MAX_DOMAIN {
                return Err(format!(
                    "--ros2-domain {} is out of range 0-{}",
                    r.dds.domain,
                    ros2_gateway::dds::MAX_DOMAIN
                ));
            }
        }
        protocol::keys::validate_robot_id(&self.instance).map_err(|e| {
            format!(
                "--instance: {}",
                e.to_string().replace("robot id", "instance id")
            )
        })
    }
}
