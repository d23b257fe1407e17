//! OPC UA (async-opcua client): reads of the mapped nodes' values, or a subscription with a
//! monitored item per node (`mode = "subscribe"`), and writes of commands. The mapping's
//! `type` is the node's data type for writes; reads accept any numeric or boolean value, then
//! scale, offset and unit as for registers.

use std::collections::HashMap;
use std::str::FromStr;
use std::sync::Arc;

use opcua::client::{ClientBuilder, DataChangeCallback, IdentityToken, MonitoredItem, Session};
use opcua::types::{
    AttributeId, DataValue, MessageSecurityMode, MonitoredItemCreateRequest, NodeId, NumericRange,
    ReadValueId, TimestampsToReturn, UserTokenPolicy, Variant, WriteValue,
};

use super::mapping::{Location, Mapping, OpcuaSecurity, Point, ReadField, SignMode, ValueType};

/// An OPC UA request that failed.
#[derive(Debug, thiserror::Error)]
pub enum OpcuaError {
    /// No session, or a service failed.
    #[error("opc ua {endpoint}: {message}")]
    Service {
        /// The endpoint.
        endpoint: String,
        /// What the client or server said.
        message: String,
    },
    /// A node answered with a bad status or a value of another type.
    #[error("opc ua {endpoint}: node {node}: {message}")]
    Node {
        /// The endpoint.
        endpoint: String,
        /// The node id.
        node: String,
        /// What is wrong.
        message: String,
    },
}

fn node_of<F>(p: &Point<F>) -> Option<NodeId> {
    match &p.location {
        Location::Node(n) => NodeId::from_str(n).ok(),
        Location::Register(..) => None,
    }
}

/// A variant as a number (booleans 0 or 1).
#[must_use]
pub fn number(v: &Variant) -> Option<f64> {
    Some(match v {
        Variant::Boolean(b) => f64::from(u8::from(*b)),
        Variant::SByte(x) => f64::from(*x),
        Variant::Byte(x) => f64::from(*x),
        Variant::Int16(x) => f64::from(*x),
        Variant::UInt16(x) => f64::from(*x),
        Variant::Int32(x) => f64::from(*x),
        Variant::UInt32(x) => f64::from(*x),
        Variant::Float(x) => f64::from(*x),
        Variant::Double(x) => *x,
        _ => return None,
    })
}

/// The variant of the point's type holding the raw value of protocol value `value`.
#[must_use]
pub fn variant<F>(p: &Point<F>, value: f64) -> Option<Variant> {
    let raw = p.to_raw(value);
    let r = raw.round();
    Some(match p.value_type {
        ValueType::Bool => Variant::Boolean(raw != 0.0),
        ValueType::U16 => Variant::UInt16(u16::try_from(r as i64).ok()?),
        ValueType::I16 => Variant::Int16(i16::try_from(r as i64).ok()?),
        ValueType::U32 => Variant::UInt32(u32::try_from(r as i64).ok()?),
        ValueType::I32 => Variant::Int32(i32::try_from(r as i64).ok()?),
        ValueType::F32 => Variant::Float(raw as f32),
        ValueType::F64 => Variant::Double(raw),
    })
}

/// The bridge's OPC UA application URI: a secured device's client certificate carries it as
/// its first subject alternative name (`deploy/opcua-certs.sh` writes it so).
pub const APPLICATION_URI: &str = "urn:twinmesh:edge-agent";

/// The user token of `m` (anonymous, or its user with the password from the environment).
fn identity(m: &Mapping) -> Result<IdentityToken, String> {
    let Some(u) = &m.user else {
        return Ok(IdentityToken::Anonymous);
    };
    let password = std::env::var(&u.password_env).map_err(|_| {
        format!(
            "user `{}`: the password variable {} is not set in the environment",
            u.name, u.password_env
        )
    })?;
    Ok(IdentityToken::new_user_name(u.name.clone(), password))
}

/// A private PKI directory for a secured device, and the mapping's certificate and key as
/// absolute paths (the stack reads them relative to the directory otherwise).
struct SecuredPki {
    dir: std::path::PathBuf,
    certificate: std::path::PathBuf,
    private_key: std::path::PathBuf,
}

/// The device's PKI: the mapping's certificate and key (checked readable) as the client's
/// own, and its server certificate as the only one trusted.
fn secured_pki(s: &OpcuaSecurity) -> Result<SecuredPki, String> {
    use opcua::crypto::CertificateStore;
    let server = CertificateStore::read_cert(&s.server_certificate)
        .map_err(|e| format!("server_certificate {}: {e}", s.server_certificate.display()))?;
    let absolute = |p: &std::path::Path, what: &str| {
        std::fs::canonicalize(p).map_err(|e| format!("{what} {}: {e}", p.display()))
    };
    let certificate = absolute(&s.certificate, "certificate")?;
    let private_key = absolute(&s.private_key, "private_key")?;
    CertificateStore::read_cert(&certificate)
        .map_err(|e| format!("certificate {}: {e}", certificate.display()))?;
    CertificateStore::read_pkey(&private_key)
        .map_err(|e| format!("private_key {}: {e}", private_key.display()))?;
    let name = CertificateStore::cert_file_name(&server);
    let dir =
        std::env::temp_dir().join(format!("twinmesh-opcua-pki-{}-{name}", std::process::id()));
    let trusted = dir.join("trusted");
    std::fs::create_dir_all(&trusted)
        .and_then(|()| std::fs::create_dir_all(dir.join("rejected")))
        .map_err(|e| format!("{}: {e}", dir.display()))?;
    let der = server
        .to_der()
        .map_err(|e| format!("server_certificate: {e}"))?;
    std::fs::write(trusted.join(name), der).map_err(|e| format!("{}: {e}", trusted.display()))?;
    Ok(SecuredPki {
        dir,
        certificate,
        private_key,
    })
}

/// The client settings both security modes share.
fn client_builder(pki: &std::path::Path) -> ClientBuilder {
    ClientBuilder::new()
        .application_name("twinmesh edge-agent")
        .application_uri(APPLICATION_URI)
        .pki_dir(pki)
        .session_retry_limit(0)
}

/// Connects to the endpoint of `m`: security None and anonymous, or the mapping's security
/// policy and mode with its certificates (the server's certificate must be the one the
/// mapping trusts) and user. Returns the session and its event loop task (aborted with the
/// returned handle).
///
/// # Errors
/// The endpoint could not be reached, refused the security or the user, or a certificate or
/// the password is missing.
pub async fn connect(
    m: &Mapping,
) -> Result<
    (
        Arc<Session>,
        tokio::task::JoinHandle<opcua::types::StatusCode>,
    ),
    OpcuaError,
> {
    let err = |message: String| OpcuaError::Service {
        endpoint: m.address.clone(),
        message,
    };
    let identity = identity(m).map_err(err)?;
    let token_policy = match &m.user {
        Some(_) => UserTokenPolicy {
            token_type: opcua::types::UserTokenType::UserName,
            ..UserTokenPolicy::anonymous()
        },
        None => UserTokenPolicy::anonymous(),
    };
    let (session, event_loop) = if let Some(sec) = &m.security {
        let pki = secured_pki(sec).map_err(err)?;
        let mut client = client_builder(&pki.dir)
            .certificate_path(pki.certificate)
            .private_key_path(pki.private_key)
            .create_sample_keypair(false)
            .trust_server_certs(false)
            .client()
            .map_err(|e| err(format!("client configuration: {e:?}")))?;
        let mode = match sec.mode {
            SignMode::Sign => MessageSecurityMode::Sign,
            SignMode::SignAndEncrypt => MessageSecurityMode::SignAndEncrypt,
        };
        let endpoint: opcua::types::EndpointDescription =
            (m.address.as_str(), sec.policy.as_str(), mode, token_policy).into();
        client
            .connect_to_matching_endpoint(endpoint, identity)
            .await
            .map_err(|e| err(e.to_string()))?
    } else {
        // Security None still wants an application instance certificate: a self-signed one
        // made once in a directory of ours (not the working directory), under a lock.
        let pki = std::env::temp_dir().join("twinmesh-opcua-pki");
        let mut client = super::with_pki_lock(&pki, || {
            client_builder(&pki)
                .create_sample_keypair(true)
                .trust_server_certs(true)
                .client()
        })
        .map_err(|e| err(format!("client configuration: {e:?}")))?;
        let endpoint: opcua::types::EndpointDescription = (
            m.address.as_str(),
            "None",
            MessageSecurityMode::None,
            token_policy,
        )
            .into();
        client
            .connect_to_endpoint_directly(endpoint, identity)
            .map_err(|e| err(e.to_string()))?
    };
    let handle = event_loop.spawn();
    if !tokio::time::timeout(
        std::time::Duration::from_secs(3),
        session.wait_for_connection(),
    )
    .await
    .unwrap_or(false)
    {
        // The event loop's end status says why (a refused user, an untrusted certificate).
        let why = if handle.is_finished() {
            match handle.await {
                Ok(status) => format!("the server ended the session: {status}"),
                Err(e) => format!("the session failed: {e}"),
            }
        } else {
            handle.abort();
            "no session within 3 s".to_owned()
        };
        return Err(err(why));
    }
    Ok((session, handle))
}

/// Reads every mapped node of `m`, in protocol units.
///
/// # Errors
/// The read failed, or a node has a bad status or a non-numeric value.
pub async fn read_all(
    session: &Session,
    m: &Mapping,
) -> Result<HashMap<ReadField, f64>, OpcuaError> {
    let ids: Vec<ReadValueId> = m
        .reads
        .iter()
        .filter_map(node_of)
        .map(ReadValueId::from)
        .collect();
    let values: Vec<DataValue> = session
        .read(&ids, TimestampsToReturn::Neither, 0.0)
        .await
        .map_err(|e| OpcuaError::Service {
            endpoint: m.address.clone(),
            message: e.to_string(),
        })?;
    let mut out = HashMap::new();
    for (p, dv) in m.reads.iter().zip(values) {
        let v = value_of(p, &dv).map_err(|message| OpcuaError::Node {
            endpoint: m.address.clone(),
            node: node_name(p),
            message,
        })?;
        out.insert(p.field, v);
    }
    Ok(out)
}

fn node_name<F>(p: &Point<F>) -> String {
    match &p.location {
        Location::Node(n) => n.clone(),
        Location::Register(t, r) => format!("{t} {r}"),
    }
}

/// The protocol value of a node's data value: a good status and a number, scaled.
fn value_of<F>(p: &Point<F>, dv: &DataValue) -> Result<f64, String> {
    if let Some(status) = dv.status {
        if !status.is_good() {
            return Err(format!("status {status}"));
        }
    }
    let raw = dv
        .value
        .as_ref()
        .and_then(number)
        .ok_or_else(|| format!("value {:?} is not a number", dv.value))?;
    Ok(p.to_protocol(raw))
}

/// What a subscription delivered so far: the latest value of each point, and the first bad
/// value (a node with a bad status or not a number), which ends the bridge's session.
#[derive(Debug, Default)]
pub struct Latest {
    /// The newest value per field.
    pub values: HashMap<ReadField, f64>,
    /// Set by a bad notification.
    pub error: Option<String>,
}

/// A subscription of the mapping's read nodes: `latest` is updated by every notification,
/// then `changed` is notified (once per batch: waiters wake once for several items).
#[derive(Debug, Clone)]
pub struct Subscribed {
    /// See [`Latest`].
    pub latest: Arc<parking_lot::Mutex<Latest>>,
    /// Woken after each notification.
    pub changed: Arc<tokio::sync::Notify>,
}

/// Subscribes to every read node of `m`: one subscription published at `m.poll_hz`, one
/// monitored item per point (sampled as fast as the server samples, queue of one).
///
/// # Errors
/// The subscription or an item was refused.
pub async fn subscribe(session: &Session, m: &Mapping) -> Result<Subscribed, OpcuaError> {
    let service = |message: String| OpcuaError::Service {
        endpoint: m.address.clone(),
        message,
    };
    let sub = Subscribed {
        latest: Arc::default(),
        changed: Arc::new(tokio::sync::Notify::new()),
    };
    let (latest, changed, reads) = (
        Arc::clone(&sub.latest),
        Arc::clone(&sub.changed),
        m.reads.clone(),
    );
    let callback = DataChangeCallback::new(move |dv: DataValue, item: &MonitoredItem| {
        let Some(p) = usize::try_from(item.client_handle())
            .ok()
            .and_then(|h| h.checked_sub(1))
            .and_then(|i| reads.get(i))
        else {
            return;
        };
        {
            let mut l = latest.lock();
            match value_of(p, &dv) {
                Ok(v) => {
                    l.values.insert(p.field, v);
                }
                Err(e) => {
                    l.error.get_or_insert(format!("node {}: {e}", node_name(p)));
                }
            }
        }
        changed.notify_one();
    });
    let period = std::time::Duration::from_secs_f64(1.0 / m.poll_hz);
    let id = session
        .create_subscription(period, 60, 10, 0, 0, true, callback)
        .await
        .map_err(|e| service(format!("create subscription: {e}")))?;
    let mut items = Vec::new();
    for (i, p) in m.reads.iter().enumerate() {
        let node =
            node_of(p).ok_or_else(|| service(format!("{} is not a node id", node_name(p))))?;
        let mut item = MonitoredItemCreateRequest::from(node);
        item.requested_parameters.client_handle = u32::try_from(i + 1).unwrap_or(u32::MAX);
        item.requested_parameters.sampling_interval = 0.0;
        item.requested_parameters.queue_size = 1;
        item.requested_parameters.discard_oldest = true;
        items.push(item);
    }
    let created = session
        .create_monitored_items(id, TimestampsToReturn::Neither, items)
        .await
        .map_err(|e| service(format!("create monitored items: {e}")))?;
    for (p, c) in m.reads.iter().zip(&created) {
        if !c.result.status_code.is_good() {
            return Err(OpcuaError::Node {
                endpoint: m.address.clone(),
                node: node_name(p),
                message: format!("monitored item refused: {}", c.result.status_code),
            });
        }
    }
    Ok(sub)
}

/// Writes `value` (protocol units) to the point's node.
///
/// # Errors
/// The value does not fit the node's type, or the write failed.
pub async fn write_point<F>(
    session: &Session,
    endpoint: &str,
    p: &Point<F>,
    value: f64,
) -> Result<(), OpcuaError> {
    let node = node_of(p).ok_or_else(|| OpcuaError::Service {
        endpoint: endpoint.to_owned(),
        message: "a point without a node in an OPC UA mapping".into(),
    })?;
    let bad = |message: String| OpcuaError::Node {
        endpoint: endpoint.to_owned(),
        node: node.to_string(),
        message,
    };
    let v =
        variant(p, value).ok_or_else(|| bad(format!("{value} does not fit {:?}", p.value_type)))?;
    let results = session
        .write(&[WriteValue {
            node_id: node.clone(),
            attribute_id: AttributeId::Value as u32,
            index_range: NumericRange::None,
            value: DataValue::value_only(v),
        }])
        .await
        .map_err(|e| bad(e.to_string()))?;
    match results.first() {
        Some(s) if s.is_good() => Ok(()),
        Some(s) => Err(bad(format!("write refused: {s}"))),
        None => Err(bad("no write result".into())),
    }
}
