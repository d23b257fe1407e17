//! The DDS side shared by the gateway and the edge agent's ROS 2 source: a participant on a
//! chosen domain and interfaces, one node with its spinner, and the `QoS` profiles of the
//! topics (those of the ROS 2 tools that publish the same topics).

use std::net::IpAddr;
use std::time::Duration;

use ros2_client::dds::rustdds::DomainParticipantBuilder;
use ros2_client::qos::{Durability, History, WhenFull};
use ros2_client::{
    Context, MessageTypeName, Name, Node, NodeName, NodeOptions, QosProfile, ServiceTypeName,
};

use crate::msgs::RosType;

/// Where DDS runs: the ROS domain and the interfaces discovery and data use.
#[derive(Debug, Clone, Default, PartialEq, Eq)]
pub struct DdsConfig {
    /// `ROS_DOMAIN_ID` (0-232 on Linux's default port range).
    pub domain: u16,
    /// The local addresses whose interfaces discovery (SPDP multicast) and data use; empty
    /// for every interface. `127.0.0.1` keeps the participant on this machine (ROS 2's
    /// `ROS_AUTOMATIC_DISCOVERY_RANGE=LOCALHOST`).
    pub networks: Vec<IpAddr>,
}

/// The highest domain id the ports of the DDS specification fit in (ROS 2's own limit).
pub const MAX_DOMAIN: u16 = 232;

/// DDS failed.
#[derive(Debug, thiserror::Error)]
pub enum DdsError {
    /// A bad configuration.
    #[error("ROS 2: {0}")]
    Config(String),
    /// The participant, node, topic or endpoint could not be created.
    #[error("ROS 2: creating {what}: {error}")]
    Create {
        /// What.
        what: String,
        /// Why.
        error: String,
    },
}

impl DdsError {
    /// A creation error about `what`.
    pub fn create(what: impl Into<String>, error: impl std::fmt::Debug) -> Self {
        Self::Create {
            what: what.into(),
            error: format!("{error:?}"),
        }
    }
}

/// A node on its own participant, its spinner running on a thread of its own.
pub struct RosNode {
    /// The node (entities are created through it).
    pub node: Node,
    _context: Context,
}

impl std::fmt::Debug for RosNode {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("RosNode")
            .field("name", &self.node.fully_qualified_name())
            .finish_non_exhaustive()
    }
}

impl RosNode {
    /// Starts a participant on `config`'s domain and interfaces and a node `/<name>` on it.
    ///
    /// # Errors
    /// A domain out of range, or DDS could not start.
    pub fn start(config: &DdsConfig, name: &str) -> Result<Self, DdsError> {
        if config.domain > MAX_DOMAIN {
            return Err(DdsError::Config(format!(
                "domain {} is out of range 0-{MAX_DOMAIN}",
                config.domain
            )));
        }
        let mut builder = DomainParticipantBuilder::new(config.domain);
        if !config.networks.is_empty() {
            builder = builder.with_only_networks(config.networks.iter().copied());
        }
        let participant = builder.build().map_err(|e| {
            DdsError::create(format!("a participant on domain {}", config.domain), e)
        })?;
        let context = Context::from_domain_participant(participant)
            .map_err(|e| DdsError::create("the ROS 2 context", e))?;
        let node_name = NodeName::new("/", name)
            .map_err(|e| DdsError::Config(format!("node name `{name}`: {e:?}")))?;
        let mut node = context
            .new_node(node_name, NodeOptions::new().enable_rosout(false))
            .map_err(|e| DdsError::create(format!("node {name}"), e))?;
        let spinner = node
            .spinner()
            .map_err(|e| DdsError::create("the node's spinner", e))?;
        std::thread::Builder::new()
            .name(format!("ros2-{name}"))
            .spawn(move || {
                if let Err(e) = futures::executor::block_on(spinner.spin()) {
                    tracing::warn!("ROS 2 spinner stopped: {e:?}");
                }
            })
            .map_err(|e| DdsError::create("the spinner thread", e))?;
        Ok(Self {
            node,
            _context: context,
        })
    }

    /// A publisher of `T` on `namespace`/`topic` with `qos`.
    ///
    /// # Errors
    /// The name is not a ROS 2 name, or DDS refused.
    pub fn publisher<T: RosType + serde::Serialize>(
        &mut self,
        namespace: &str,
        topic: &str,
        qos: &QosProfile,
    ) -> Result<ros2_client::Publisher<T>, DdsError> {
        let t = self.topic::<T>(namespace, topic, qos)?;
        self.node
            .create_publisher::<T>(&t, None)
            .map_err(|e| DdsError::create(format!("publisher {namespace}/{topic}"), e))
    }

    /// A subscription to `T` on `namespace`/`topic` with `qos`.
    ///
    /// # Errors
    /// The name is not a ROS 2 name, or DDS refused.
    pub fn subscription<T: RosType + 'static>(
        &mut self,
        namespace: &str,
        topic: &str,
        qos: &QosProfile,
    ) -> Result<ros2_client::Subscription<T>, DdsError> {
        let t = self.topic::<T>(namespace, topic, qos)?;
        self.node
            .create_subscription::<T>(&t, None)
            .map_err(|e| DdsError::create(format!("subscription {namespace}/{topic}"), e))
    }

    /// A `std_srvs/Trigger` server on `namespace`/`service`.
    ///
    /// # Errors
    /// The name is not a ROS 2 name, or DDS refused.
    pub fn trigger_server(
        &mut self,
        namespace: &str,
        service: &str,
    ) -> Result<
        ros2_client::Server<crate::msgs::TriggerRequest, crate::msgs::TriggerResponse>,
        DdsError,
    > {
        let name = Name::new(namespace, service)
            .map_err(|e| DdsError::Config(format!("service {namespace}/{service}: {e:?}")))?;
        self.node
            .create_server(
                ros2_client::ServiceMapping::Enhanced,
                &name,
                &ServiceTypeName::new("std_srvs", "Trigger"),
                service_qos(),
                service_qos(),
            )
            .map_err(|e| DdsError::create(format!("service {namespace}/{service}"), e))
    }

    fn topic<T: RosType>(
        &mut self,
        namespace: &str,
        topic: &str,
        qos: &QosProfile,
    ) -> Result<ros2_client::dds::rustdds::Topic, DdsError> {
        let name = Name::new(namespace, topic)
            .map_err(|e| DdsError::Config(format!("topic {namespace}/{topic}: {e:?}")))?;
        self.node
            .create_topic(&name, MessageTypeName::new(T::PACKAGE, T::NAME), qos)
            .map_err(|e| DdsError::create(format!("topic {namespace}/{topic}"), e))
    }
}

/// State topics (`joint_states`, `odom`, `/tf`, `/diagnostics`): reliable, the last 10; a
/// writer whose send buffer is full waits 5 ms at most (a slow reader never holds the
/// gateway up).
#[must_use]
pub fn state_qos() -> QosProfile {
    QosProfile::publisher_default()
        .reliability_reliable(WhenFull::Wait(Duration::from_millis(5)))
        .durability(Durability::Volatile)
        .history(History::KeepLast { depth: 10 })
}

/// Latched topics (`robot_description`, `/tf_static`): reliable, transient local, the last
/// one, as `robot_state_publisher` and tf2's static broadcaster publish them; a subscriber
/// asks for transient local to get the value published before it joined.
#[must_use]
pub fn latched_qos() -> QosProfile {
    QosProfile::publisher_default()
        .reliability_reliable(WhenFull::Wait(Duration::from_millis(5)))
        .durability(Durability::TransientLocal)
        .history(History::KeepLast { depth: 1 })
}

/// Services: reliable, volatile, the last 10 (rclpy's default).
#[must_use]
pub fn service_qos() -> QosProfile {
    state_qos()
}

/// How long a command waits for the robot's Zenoh subscriber, and a query for the twin.
pub const COMMAND_TIMEOUT: Duration = Duration::from_secs(2);
