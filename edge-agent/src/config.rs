//! Configuration of an edge-agent process.

use meshlink::ZenohArgs;
use protocol::RobotKind;

use crate::controller::EmulatorParams;

/// Everything an edge-agent process needs.
#[derive(Debug, Clone)]
pub struct AgentConfig {
    /// Kind of every robot of this process.
    pub kind: RobotKind,
    /// Robot id (with `count` > 1, the prefix of `<robot>-1` .. `<robot>-<count>`).
    pub robot: String,
    /// Number of robots emulated by this process.
    pub count: usize,
    /// Control and telemetry rate, Hz.
    pub rate_hz: f64,
    /// Rate of the periodic status document, Hz (it is also sent on every change).
    pub status_rate_hz: f64,
    /// Seed of the emulators' noise (robot `i` uses `seed + i`).
    pub seed: u64,
    /// Physics parameters and imperfections.
    pub params: EmulatorParams,
    /// Telemetry kept per key for recovery after a partition, s (0: plain publishers). A
    /// twin-core with `--recover` fetches what it missed from this cache.
    pub cache_s: f64,
    /// Zenoh flags.
    pub zenoh: ZenohArgs,
    /// Serve the robot's PLC on these addresses, each with the points of its mapping: Modbus
    /// TCP or OPC UA by the mapping's `source` (`--plc-listen`, `--plc-mapping`, in pairs; one
    /// robot per process).
    pub plc: Vec<(std::net::SocketAddr, crate::bridge::mapping::Mapping)>,
}

impl AgentConfig {
    /// A configuration for one robot with default physics.
    #[must_use]
    pub fn new(kind: RobotKind, robot: &str) -> Self {
        Self {
            kind,
            robot: robot.to_owned(),
            count: 1,
            rate_hz: 50.0,
            status_rate_hz: 10.0,
            seed: 1,
            params: EmulatorParams::default(),
            cache_s: 0.0,
            zenoh: ZenohArgs::default(),
            plc: Vec::new(),
        }
    }

    /// The robot ids of this process.
    #[must_use]
    pub fn robot_ids(&self) -> Vec<String> {
        if self.count == 1 {
            vec![self.robot.clone()]
        } else {
            (1..=self.count)
                .map(|i| format!("{}-{i}", self.robot))
                .collect()
        }
    }

    /// Samples of a stream published at `rate_hz` that the cache keeps (0: no cache).
    #[must_use]
    pub fn cache_samples(&self, rate_hz: f64) -> usize {
        if self.cache_s > 0.0 {
            (self.cache_s * rate_hz).ceil().max(1.0) as usize
        } else {
            0
        }
    }

    /// Checks the configuration.
    pub fn validate(&self) -> Result<(), String> {
        if !(self.cache_s.is_finite() && (0.0..=3600.0).contains(&self.cache_s)) {
            return Err(format!("--cache-s {} must be in 0..=3600", self.cache_s));
        }
        if self.count == 0 {
            return Err("--count must be at least 1".into());
        }
        for (_, m) in &self.plc {
            if self.count != 1 {
                return Err("--plc-listen serves one robot: use --count 1".into());
            }
            if m.kind != self.kind {
                return Err(format!(
                    "--plc-mapping is for a {} and this agent emulates a {}",
                    m.kind, self.kind
                ));
            }
        }
        if self.rate_hz.is_nan() || self.rate_hz <= 0.0 || self.rate_hz > 10_000.0 {
            return Err(format!("--rate-hz {} must be in (0, 10000]", self.rate_hz));
        }
        if self.status_rate_hz.is_nan() || self.status_rate_hz <= 0.0 {
            return Err(format!(
                "--status-rate-hz {} must be positive",
                self.status_rate_hz
            ));
        }
        for id in self.robot_ids() {
            protocol::keys::validate_robot_id(&id).map_err(|e| e.to_string())?;
        }
        self.params.servo.validate()
    }
}
