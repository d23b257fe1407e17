//! The emulated PLC's OPC UA address space (async-opcua server): one variable per point of a
//! mapping file, under an `Objects/Robot` folder, in the PLC's own namespace. The controller's
//! state is set on the read points every tick; clients write the command points.

use std::str::FromStr;
use std::sync::Arc;

use opcua::server::address_space::{AccessLevel, Variable};
use opcua::server::diagnostics::NamespaceMetadata;
use opcua::server::node_manager::memory::{simple_node_manager, SimpleNodeManager};
use opcua::server::{ServerBuilder, ServerHandle, SubscriptionCache};
use opcua::types::{
    DataEncoding, DataValue, NodeId, NumericRange, QualifiedName, TimestampsToReturn, Variant,
};

use super::mapping::{Location, Mapping, Point, ValueType};
use super::opcua::{number, variant};

/// The namespace of the PLC's nodes.
pub const NAMESPACE_URI: &str = "urn:twinmesh:plc";

/// Why the OPC UA server could not start.
#[derive(Debug, thiserror::Error)]
pub enum ServerError {
    /// The mapping does not fit the server.
    #[error("PLC OPC UA mapping: {0}")]
    Mapping(String),
    /// The server failed to build.
    #[error("PLC OPC UA server: {0}")]
    Server(String),
}

/// The PLC's variables: read and set by the PLC, written by clients.
#[derive(Clone)]
pub struct NodeStore {
    manager: Arc<SimpleNodeManager>,
    subscriptions: Arc<SubscriptionCache>,
}

impl std::fmt::Debug for NodeStore {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str("NodeStore")
    }
}

fn node_id<F>(p: &Point<F>) -> Option<NodeId> {
    match &p.location {
        Location::Node(n) => NodeId::from_str(n).ok(),
        Location::Register(..) => None,
    }
}

impl NodeStore {
    /// The point's value in protocol units (`None`: no such node or not a number).
    #[must_use]
    pub fn get<F>(&self, p: &Point<F>) -> Option<f64> {
        let id = node_id(p)?;
        let space = self.manager.address_space().read();
        let opcua::server::address_space::NodeType::Variable(v) = space.find(&id)? else {
            return None;
        };
        let dv = v.value(
            TimestampsToReturn::Neither,
            &NumericRange::None,
            &DataEncoding::Binary,
            0.0,
        );
        let raw = number(dv.value.as_ref()?)?;
        Some(p.to_protocol(raw))
    }

    /// Sets the points to the values (protocol units), notifying subscribed clients; values
    /// that do not fit a point's type are left out.
    pub fn set_all<F>(&self, values: &[(&Point<F>, f64)]) {
        let updates: Vec<(NodeId, Variant)> = values
            .iter()
            .filter_map(|(p, v)| Some((node_id(p)?, variant(p, *v)?)))
            .collect();
        let result = self.manager.set_values(
            &self.subscriptions,
            updates
                .iter()
                .map(|(id, v)| (id, None, DataValue::new_now(v.clone()))),
        );
        if let Err(e) = result {
            tracing::warn!("PLC OPC UA: setting values: {e}");
        }
    }
}

/// A running server: its variables and the handle that stops it (on drop too).
pub struct OpcuaPlc {
    /// The variables.
    pub store: NodeStore,
    handle: ServerHandle,
    task: tokio::task::JoinHandle<()>,
}

impl std::fmt::Debug for OpcuaPlc {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str("OpcuaPlc")
    }
}

impl Drop for OpcuaPlc {
    fn drop(&mut self) {
        self.handle.cancel();
        self.task.abort();
    }
}

/// The shortest publishing and sampling interval the emulated PLC's subscriptions accept, ms.
pub const MIN_INTERVAL_MS: f64 = 10.0;

/// Serves the points of `map` on `listener` (security None, anonymous): reads as read-only
/// variables, writes as writable ones, initial values 0.
///
/// # Errors
/// A point has no node, a node is outside the PLC's namespace or given twice, or the server
/// could not be built.
pub fn serve(listener: tokio::net::TcpListener, map: &Mapping) -> Result<OpcuaPlc, ServerError> {
    let addr = listener
        .local_addr()
        .map_err(|e| ServerError::Server(e.to_string()))?;
    // The endpoint is security None only, but the stack wants an application instance
    // certificate: a self-signed one, made once in a directory of ours, under a lock.
    let pki = std::env::temp_dir().join("twinmesh-opcua-plc-pki");
    // A PLC's cycle is a few ms: subscriptions publish and sample down to 10 ms (the stack's
    // default floor is 100 ms, its subscription timer ticking every 100 ms).
    let mut limits = opcua::server::Limits::default();
    limits.subscriptions.min_publishing_interval_ms = MIN_INTERVAL_MS;
    limits.subscriptions.min_sampling_interval_ms = MIN_INTERVAL_MS;
    let (server, handle) = super::with_pki_lock(&pki, || {
        ServerBuilder::new_anonymous("twinmesh emulated PLC")
            .limits(limits)
            .subscription_poll_interval_ms(MIN_INTERVAL_MS as u64)
            .application_uri("urn:twinmesh:plc-server")
            .product_uri("urn:twinmesh")
            .host(addr.ip().to_string())
            .port(addr.port())
            .create_sample_keypair(true)
            .pki_dir(&pki)
            .trust_client_certs(true)
            .with_node_manager(simple_node_manager(
                NamespaceMetadata {
                    namespace_uri: NAMESPACE_URI.to_owned(),
                    ..Default::default()
                },
                "twinmesh-plc",
            ))
            .build()
    })
    .map_err(ServerError::Server)?;
    let manager = handle
        .node_managers()
        .get_of_type::<SimpleNodeManager>()
        .ok_or_else(|| ServerError::Server("no node manager".into()))?;
    let ns = handle
        .get_namespace_index(NAMESPACE_URI)
        .ok_or_else(|| ServerError::Server("namespace not registered".into()))?;
    let variables = variables(map, ns)?;
    {
        let mut space = manager.address_space().write();
        let folder = NodeId::new(ns, "Robot");
        space.add_folder(
            &folder,
            QualifiedName::new(ns, "Robot"),
            "Robot",
            &NodeId::objects_folder_id(),
        );
        space.add_variables(variables, &folder);
    }
    let store = NodeStore {
        manager,
        subscriptions: handle.subscriptions().clone(),
    };
    let task = tokio::spawn(async move {
        if let Err(e) = server.run_with(listener).await {
            tracing::warn!("PLC OPC UA server: {e}");
        }
    });
    Ok(OpcuaPlc {
        store,
        handle,
        task,
    })
}

/// One variable per point of `map` in namespace `ns`: reads read-only, writes writable.
fn variables(map: &Mapping, ns: u16) -> Result<Vec<Variable>, ServerError> {
    let mut variables = Vec::new();
    let mut seen = std::collections::HashSet::new();
    let points = map
        .reads
        .iter()
        .map(|p| {
            (
                p.location.clone(),
                p.value_type,
                format!("{:?}", p.field),
                false,
            )
        })
        .chain(map.writes.iter().map(|p| {
            (
                p.location.clone(),
                p.value_type,
                format!("{:?}", p.field),
                true,
            )
        }));
    for (location, value_type, field, writable) in points {
        let Location::Node(text) = &location else {
            return Err(ServerError::Mapping(format!(
                "{field} has a register, not a node"
            )));
        };
        let id = NodeId::from_str(text)
            .map_err(|_| ServerError::Mapping(format!("`{text}` is not a node id")))?;
        if id.namespace != ns {
            return Err(ServerError::Mapping(format!(
                "node `{text}` is in namespace {}; the PLC's nodes are in namespace {ns} ({NAMESPACE_URI})",
                id.namespace
            )));
        }
        if !seen.insert(id.clone()) {
            return Err(ServerError::Mapping(format!("node `{text}` given twice")));
        }
        let initial = match value_type {
            ValueType::Bool => Variant::Boolean(false),
            ValueType::U16 => Variant::UInt16(0),
            ValueType::I16 => Variant::Int16(0),
            ValueType::U32 => Variant::UInt32(0),
            ValueType::I32 => Variant::Int32(0),
            ValueType::F32 => Variant::Float(0.0),
            ValueType::F64 => Variant::Double(0.0),
        };
        let name = match &id.identifier {
            opcua::types::Identifier::String(s) => s.to_string(),
            other => other.to_string(),
        };
        let mut v = Variable::new(
            &id,
            QualifiedName::new(ns, name.as_str()),
            name.as_str(),
            initial,
        );
        if writable {
            let level = AccessLevel::CURRENT_READ | AccessLevel::CURRENT_WRITE;
            v.set_access_level(level);
            v.set_user_access_level(level);
        }
        variables.push(v);
    }
    Ok(variables)
}
