//! The ROS 2 gateway role (`--ros2`, the `ros2-gateway` crate) as a consumer of the twin's
//! intake: each mirrored joints or drive sample tells the gateway to publish that robot's
//! state (read from the mirror, so ROS 2 sees what the twin holds), each controller event
//! goes to `/diagnostics`. The gateway's commands go through the twin's own services and
//! gates over the process's one Zenoh session.

use std::sync::Arc;

use protocol::messages::telemetry::Stream;
use protocol::Telemetry;
use ros2_gateway::{BagConfig, BagRecorder, Gateway, GatewayConfig, Update, UpdateSink};
use zenoh::Session;

use crate::config::Ros2Config;
use crate::intake::{Arrived, Consumer, Probe};
use crate::mirror::Mirror;
use crate::node::TwinError;

/// The mirror as the gateway and the rosbag2 recording read it.
fn view(mirror: &Arc<Mirror>) -> ros2_gateway::MirrorView {
    let m = Arc::clone(mirror);
    Arc::new(move |robot: &str| m.state(robot))
}

/// Starts the gateway on `session`, reading `mirror`.
pub async fn start(
    session: &Session,
    config: &Ros2Config,
    instance: &str,
    mirror: &Arc<Mirror>,
) -> Result<Arc<Gateway>, TwinError> {
    let gateway = Gateway::start(
        session,
        GatewayConfig {
            dds: config.dds.clone(),
            commands: config.commands,
            issuer: format!("ros2-gateway/{instance}"),
        },
        view(mirror),
    )
    .await
    .map_err(|e| TwinError::Config(format!("--ros2: {e}")))?;
    Ok(Arc::new(gateway))
}

/// Starts the rosbag2 recording (`--record <dir> --record-profile ros2`) of what the gateway
/// would publish.
pub async fn start_bag(
    session: &Session,
    record: &recorder::RecordConfig,
    mirror: &Arc<Mirror>,
) -> Result<Arc<dyn UpdateSink>, TwinError> {
    let bag = BagRecorder::start(
        session,
        BagConfig {
            dir: record.dir.clone(),
            max_file_age: record.max_file_age,
            max_file_bytes: record.max_file_bytes,
            sync_interval: record.sync_interval,
        },
        view(mirror),
    )
    .await
    .map_err(|e| TwinError::Config(format!("--record-profile ros2: {e}")))?;
    Ok(Arc::new(bag))
}

/// The gateway (or a rosbag2 recording) as a consumer of the intake, by its name in the
/// twin's stats.
#[derive(Debug)]
pub struct Ros2Feed(pub &'static str, pub Arc<dyn UpdateSink>);

impl Consumer for Ros2Feed {
    fn name(&self) -> &'static str {
        self.0
    }

    fn wants(&self, s: &Probe<'_>) -> bool {
        !s.late && matches!(s.stream(), Stream::Joints | Stream::Drive | Stream::Events)
    }

    fn offer_probe(&self, s: &Probe<'_>) -> Option<bool> {
        match s.doc {
            Telemetry::Events(_) => None,
            _ => Some(self.1.offer(Update::Mirrored(s.robot.to_owned()))),
        }
    }

    fn offer(&self, s: &Arc<Arrived>) -> bool {
        match &s.doc {
            Telemetry::Events(e) => self.1.offer(Update::Event(e.clone())),
            _ => self.1.offer(Update::Mirrored(s.robot.clone())),
        }
    }

    fn forget(&self, robot: &str) {
        // The gateway finds the robot gone from the mirror and drops its topics.
        self.1.offer(Update::Mirrored(robot.to_owned()));
    }
}
