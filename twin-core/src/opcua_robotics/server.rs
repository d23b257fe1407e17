//! `twin-core --opcua <addr>`: every mirrored robot as an OPC 40010-1 `MotionDeviceSystem`
//! ([`super::tree`]) on async-opcua's server.
//!
//! * Security: `Basic256Sha256` and `Aes256_Sha256_RsaPss`, sign and encrypt only. The server's
//!   certificate and key are `--opcua-cert`/`--opcua-key` (`deploy/opcua-certs.sh <dir> twin
//!   urn:twinmesh:twin-core`); a client's certificate must be trusted (`--opcua-trust`, or
//!   moved from the PKI's `rejected/` to `trusted/`), others are refused.
//! * Users: `--opcua-users`, the web HMI's file format (`<user> <password>`, passwords of 16
//!   characters or more, compared as digests in constant time); anonymous sessions only with
//!   `--opcua-anonymous`.
//! * Connections: async-opcua listens on an ephemeral loopback port behind a
//!   [`crate::limits::Front`] on the address asked for (caps, idle timeout, the accept loop's
//!   back-off); its `Hello` timeout is the listeners' header timeout. Past [`MAX_FAILURES`]
//!   wrong passwords of one user name in [`FAILURE_WINDOW`] each further one is answered late
//!   (from [`FAILURE_DELAY`], doubling, to [`MAX_FAILURE_DELAY`]).
//! * Values: the intake marks a robot on each live sample; one task reads the marked robots'
//!   mirrored state (each robot once per round, however many samples came) and sets their
//!   variables, notifying the subscriptions. Every second it also visits every robot (the
//!   liveliness, robots that left the mirror).

use std::collections::HashMap;
use std::net::SocketAddr;
use std::path::{Path, PathBuf};
use std::sync::Arc;
use std::time::Duration;

use opcua::crypto::CertificateStore;
use opcua::server::authenticator::{
    user_pass_security_policy_id, AuthManager, Password, UserToken,
};
use opcua::server::node_manager::memory::{simple_node_manager_imports, SimpleNodeManager};
use opcua::server::{ServerBuilder, ServerEndpoint, ServerHandle, SubscriptionCache};
use opcua::types::{Error, StatusCode, UAString, UserTokenPolicy, UserTokenType};
use protocol::messages::telemetry::Stream;

use super::tree::{self, RobotNodes, Spec, TYPES};
use super::values;
use super::{object_types, DI_URI, ROBOTICS_URI};
use crate::hmi::auth::Users;
use crate::mirror::Mirror;
use crate::node::TwinError;
use crate::safety::Changed;

/// The twin's OPC UA application URI: the first subject alternative name of its certificate.
pub const APPLICATION_URI: &str = "urn:twinmesh:twin-core";
/// The namespace of the instances and of Twinmesh's vendor parameters.
pub const TWINMESH_URI: &str = "urn:twinmesh:twin";
/// The shortest sampling and publishing interval, ms (the telemetry comes at 50 Hz).
pub const MIN_INTERVAL_MS: f64 = 10.0;

/// The OPC UA Robotics server's settings (`--opcua*`).
#[derive(Debug, Clone)]
pub struct OpcuaConfig {
    /// Where it listens (port 0: any free port; logged).
    pub addr: SocketAddr,
    /// The server's application instance certificate (DER).
    pub certificate: PathBuf,
    /// Its private key (PEM).
    pub private_key: PathBuf,
    /// Client certificates to trust (DER or PEM).
    pub trusted: Vec<PathBuf>,
    /// The users who may open a session.
    pub users: Option<Users>,
    /// Anonymous sessions are accepted too (still signed and encrypted).
    pub anonymous: bool,
    /// The PKI directory (`trusted/`, `rejected/`); default: one per process in the
    /// temporary directory.
    pub pki: Option<PathBuf>,
}

impl OpcuaConfig {
    /// Checks the settings that need no file.
    ///
    /// # Errors
    /// Neither users nor anonymous access were given.
    pub fn validate(&self) -> Result<(), String> {
        if self.users.is_none() && !self.anonymous {
            return Err(
                "--opcua needs its users (--opcua-users <file> of `<user> <password>` \
                 lines) or --opcua-anonymous to accept anonymous sessions"
                    .into(),
            );
        }
        Ok(())
    }
}

/// The minimal `NodeSet2` of Twinmesh's own namespace, so that the one node manager that
/// holds the companion specifications holds the instances too.
const TWINMESH_NODESET: &str = r#"<?xml version="1.0" encoding="utf-8"?>
<UANodeSet xmlns="http://opcfoundation.org/UA/2011/03/UANodeSet.xsd">
  <NamespaceUris><Uri>urn:twinmesh:twin</Uri></NamespaceUris>
</UANodeSet>"#;

/// Failed logins of one user name before its further failures are answered late.
pub const MAX_FAILURES: u32 = 5;
/// The window of [`MAX_FAILURES`].
pub const FAILURE_WINDOW: Duration = Duration::from_secs(60);
/// The first delay of a failure past [`MAX_FAILURES`]; it doubles with each further one up to
/// [`MAX_FAILURE_DELAY`].
pub const FAILURE_DELAY: Duration = Duration::from_millis(500);
/// The longest delay of a failed login.
pub const MAX_FAILURE_DELAY: Duration = Duration::from_secs(8);
/// User names whose failures are remembered at most (the oldest windows go first).
const FAILURE_NAMES: usize = 10_000;

/// Failed logins by user name (the OPC UA stack does not tell the authenticator the client's
/// address, and the relay would hide it): past [`MAX_FAILURES`] in [`FAILURE_WINDOW`], each
/// further failure is answered only after a delay, so passwords cannot be tried at the
/// stack's speed; the right password is never delayed or refused.
#[derive(Debug, Default)]
struct Failures(parking_lot::Mutex<HashMap<String, (u32, std::time::Instant)>>);

impl Failures {
    /// Counts a failure of `user`: how long its answer waits.
    fn failed(&self, user: &str) -> Duration {
        let mut f = self.0.lock();
        if f.len() >= FAILURE_NAMES && !f.contains_key(user) {
            f.retain(|_, (_, since)| since.elapsed() < FAILURE_WINDOW);
            if f.len() >= FAILURE_NAMES {
                if let Some(oldest) = f
                    .iter()
                    .min_by_key(|(_, (_, t))| *t)
                    .map(|(k, _)| k.clone())
                {
                    f.remove(&oldest);
                }
            }
        }
        let e = f
            .entry(user.to_owned())
            .or_insert((0, std::time::Instant::now()));
        if e.1.elapsed() >= FAILURE_WINDOW {
            *e = (0, std::time::Instant::now());
        }
        e.0 = e.0.saturating_add(1);
        match e.0.checked_sub(MAX_FAILURES + 1) {
            None => Duration::ZERO,
            Some(past) => FAILURE_DELAY
                .saturating_mul(1 << past.min(8))
                .min(MAX_FAILURE_DELAY),
        }
    }
}

/// Accepts the configured users' passwords, and anonymous sessions when allowed.
struct TwinAuth {
    users: Option<Users>,
    anonymous: bool,
    failures: Failures,
}

#[async_trait::async_trait]
impl AuthManager for TwinAuth {
    async fn authenticate_anonymous_token(&self, _: &ServerEndpoint) -> Result<(), Error> {
        if self.anonymous {
            Ok(())
        } else {
            Err(Error::new(
                StatusCode::BadIdentityTokenRejected,
                "anonymous sessions are not accepted (twin-core --opcua-anonymous)",
            ))
        }
    }

    async fn authenticate_username_identity_token(
        &self,
        _: &ServerEndpoint,
        username: &str,
        password: &Password,
    ) -> Result<UserToken, Error> {
        match self.users.as_ref().and_then(|u| u.check(password.get())) {
            Some(user) if user == username => Ok(UserToken(user.to_owned())),
            _ => {
                let delay = self.failures.failed(username);
                tracing::warn!(
                    user = username,
                    "OPC UA: wrong user or password (answered after {} ms)",
                    delay.as_millis()
                );
                tokio::time::sleep(delay).await;
                Err(Error::new(
                    StatusCode::BadUserAccessDenied,
                    "wrong user or password",
                ))
            }
        }
    }

    fn user_token_policies(&self, endpoint: &ServerEndpoint) -> Vec<UserTokenPolicy> {
        let mut policies = Vec::new();
        if self.anonymous {
            policies.push(UserTokenPolicy {
                // async-opcua's anonymous policy id.
                policy_id: "anonymous".into(),
                token_type: UserTokenType::Anonymous,
                issued_token_type: UAString::null(),
                issuer_endpoint_url: UAString::null(),
                security_policy_uri: UAString::null(),
            });
        }
        if self.users.is_some() {
            policies.push(UserTokenPolicy {
                policy_id: user_pass_security_policy_id(endpoint),
                token_type: UserTokenType::UserName,
                issued_token_type: UAString::null(),
                issuer_endpoint_url: UAString::null(),
                security_policy_uri: UAString::null(),
            });
        }
        policies
    }
}

/// The running server: it stops when dropped.
pub struct OpcuaRobotics {
    handle: ServerHandle,
    changed: Arc<Changed>,
    port: u16,
    pki: PathBuf,
    tasks: Vec<tokio::task::JoinHandle<()>>,
}

impl std::fmt::Debug for OpcuaRobotics {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("OpcuaRobotics")
            .field("port", &self.port)
            .field("pki", &self.pki)
            .finish_non_exhaustive()
    }
}

impl Drop for OpcuaRobotics {
    fn drop(&mut self) {
        self.handle.cancel();
        for t in &self.tasks {
            t.abort();
        }
    }
}

/// The PKI directory: `trusted/` with the trusted client certificates, `rejected/` where the
/// stack puts the refused ones. The server's own certificate and key are checked readable,
/// and the certificate's URI checked.
/// The OPC UA server on `addr` with the companion specifications and Twinmesh's node set
/// (a function of its own, not async: the node-set imports are not `Send` and must not live
/// across an await, since twin-core's run future is spawned).
fn build_server(
    config: &OpcuaConfig,
    addr: std::net::SocketAddr,
    hello: u32,
    (dir, certificate, private_key): (&Path, &Path, &Path),
) -> Result<(opcua::server::Server, opcua::server::ServerHandle), String> {
    let mut imports = super::imports()?;
    imports.push(Box::new(
        opcua::nodes::NodeSet2Import::new_str("en", TWINMESH_NODESET, Vec::new())
            .map_err(|e| e.to_string())?,
    ));
    let mut limits = opcua::server::Limits::default();
    limits.subscriptions.min_publishing_interval_ms = MIN_INTERVAL_MS;
    limits.subscriptions.min_sampling_interval_ms = MIN_INTERVAL_MS;
    ServerBuilder::new()
        .application_name("twinmesh twin-core")
        .application_uri(APPLICATION_URI)
        .product_uri("urn:twinmesh")
        .host(addr.ip().to_string())
        .port(addr.port())
        .limits(limits)
        .subscription_poll_interval_ms(MIN_INTERVAL_MS as u64)
        .hello_timeout(hello)
        .pki_dir(dir)
        .certificate_path(certificate)
        .private_key_path(private_key)
        .create_sample_keypair(false)
        .trust_client_certs(false)
        .add_endpoint(
            "basic256sha256",
            ServerEndpoint::new_basic256sha256_sign_encrypt("/", &[]),
        )
        .add_endpoint(
            "aes256sha256rsapss",
            ServerEndpoint::new_aes256_sha256_rsapss_sign_encrypt("/", &[]),
        )
        .discovery_urls(vec!["/".to_owned()])
        .with_authenticator(Arc::new(TwinAuth {
            users: config.users.clone(),
            anonymous: config.anonymous,
            failures: Failures::default(),
        }))
        .with_node_manager(simple_node_manager_imports(imports, "twinmesh-robotics"))
        .build()
}

fn pki(config: &OpcuaConfig, instance: &str) -> Result<(PathBuf, PathBuf, PathBuf), String> {
    let absolute = |p: &Path, what: &str| {
        std::fs::canonicalize(p).map_err(|e| format!("{what} {}: {e}", p.display()))
    };
    let certificate = absolute(&config.certificate, "--opcua-cert")?;
    let private_key = absolute(&config.private_key, "--opcua-key")?;
    let own = CertificateStore::read_cert(&certificate)
        .map_err(|e| format!("--opcua-cert {}: {e}", certificate.display()))?;
    own.is_application_uri_valid(APPLICATION_URI).map_err(|_| {
        format!(
            "--opcua-cert {}: its application URI is not {APPLICATION_URI} (make it with \
             deploy/opcua-certs.sh <dir> twin {APPLICATION_URI})",
            certificate.display()
        )
    })?;
    CertificateStore::read_pkey(&private_key)
        .map_err(|e| format!("--opcua-key {}: {e}", private_key.display()))?;
    let dir = config.pki.clone().unwrap_or_else(|| {
        std::env::temp_dir().join(format!("twinmesh-opcua-{instance}-{}", std::process::id()))
    });
    let trusted = dir.join("trusted");
    std::fs::create_dir_all(&trusted)
        .and_then(|()| std::fs::create_dir_all(dir.join("rejected")))
        .map_err(|e| format!("--opcua PKI {}: {e}", dir.display()))?;
    for path in &config.trusted {
        let cert = CertificateStore::read_cert(path)
            .map_err(|e| format!("--opcua-trust {}: {e}", path.display()))?;
        let der = cert
            .to_der()
            .map_err(|e| format!("--opcua-trust {}: {e}", path.display()))?;
        let name = CertificateStore::cert_file_name(&cert);
        std::fs::write(trusted.join(name), der)
            .map_err(|e| format!("{}: {e}", trusted.display()))?;
    }
    Ok((dir, certificate, private_key))
}

impl OpcuaRobotics {
    /// Starts the server, reading the robots from `mirror`; `interlocks`: the twin's safety
    /// interlocks are on.
    ///
    /// # Errors
    /// [`TwinError::Config`]: a certificate, key or the PKI directory is unusable, the address
    /// cannot be bound, or the companion specifications do not load.
    pub async fn start(
        config: &OpcuaConfig,
        instance: &str,
        mirror: &Arc<Mirror>,
        interlocks: bool,
    ) -> Result<Arc<Self>, TwinError> {
        let err = |e: String| TwinError::Config(format!("--opcua {}: {e}", config.addr));
        config.validate().map_err(TwinError::Config)?;
        let (dir, certificate, private_key) = pki(config, instance).map_err(err)?;
        let (front, addr, listener, backend) = bind(config.addr).await.map_err(err)?;
        let hello = u32::try_from(front.settings().header_timeout.as_secs()).unwrap_or(u32::MAX);
        let (server, handle) =
            build_server(config, addr, hello, (&dir, &certificate, &private_key)).map_err(err)?;
        let manager = handle
            .node_managers()
            .get_of_type::<SimpleNodeManager>()
            .ok_or_else(|| err("no node manager".into()))?;
        let index = |uri: &str| {
            handle
                .get_namespace_index(uri)
                .ok_or_else(|| err(format!("namespace {uri} not loaded")))
        };
        let (di, robotics, twinmesh) = (index(DI_URI)?, index(ROBOTICS_URI)?, index(TWINMESH_URI)?);
        let types = {
            let space = manager.address_space().read();
            let mut types = Vec::new();
            for (is_di, name) in TYPES {
                let ns = if is_di { di } else { robotics };
                let found = object_types(&space, ns, &[name]).pop().flatten();
                types.push(found.ok_or_else(|| err(format!("type {name} not found")))?);
            }
            types
        };
        let spec = Spec {
            di,
            robotics,
            twinmesh,
            types,
            interlocks,
        };
        let changed = Arc::new(Changed::default());
        let serve = tokio::spawn(async move {
            if let Err(e) = server.run_with(listener).await {
                tracing::error!("OPC UA server: {e}");
            }
        });
        let relay = behind_front(&handle, &serve, front, backend)
            .await
            .map_err(err)?;
        let update = tokio::spawn(update_loop(
            Arc::clone(&changed),
            Arc::clone(mirror),
            manager,
            Arc::clone(handle.subscriptions()),
            spec,
        ));
        tracing::info!(
            pki = %dir.display(),
            "OPC UA Robotics server on opc.tcp://{addr}/ (Basic256Sha256, Aes256_Sha256_RsaPss; sign and encrypt)"
        );
        Ok(Arc::new(Self {
            handle,
            changed,
            port: addr.port(),
            pki: dir,
            tasks: vec![relay, serve, update],
        }))
    }

    /// The port it listens on.
    #[must_use]
    pub fn port(&self) -> u16 {
        self.port
    }

    /// The PKI directory (refused client certificates land in its `rejected/`).
    #[must_use]
    pub fn pki(&self) -> &Path {
        &self.pki
    }
}

/// The front on `addr` and the loopback listener of async-opcua behind it: async-opcua
/// listens on loopback only, behind the front that caps, times out and relays the clients
/// ([`crate::limits`]): its accept loop neither caps nor backs off.
async fn bind(
    addr: SocketAddr,
) -> Result<
    (
        crate::limits::Front,
        SocketAddr,
        tokio::net::TcpListener,
        SocketAddr,
    ),
    String,
> {
    let front = crate::limits::Front::bind("OPC UA", addr, 3)
        .await
        .map_err(|e| e.to_string())?;
    let public = front.local_addr().map_err(|e| e.to_string())?;
    let listener = tokio::net::TcpListener::bind((std::net::Ipv4Addr::LOCALHOST, 0))
        .await
        .map_err(|e| e.to_string())?;
    let backend = listener.local_addr().map_err(|e| e.to_string())?;
    Ok((front, public, listener, backend))
}

/// Relays the connections `front` admits to the server on `backend`, once it runs: its
/// endpoint URLs then name the front's port (`run_with` takes its listener's).
async fn behind_front(
    handle: &ServerHandle,
    serve: &tokio::task::JoinHandle<()>,
    front: crate::limits::Front,
    backend: SocketAddr,
) -> Result<tokio::task::JoinHandle<()>, String> {
    let public = front.local_addr().map_err(|e| e.to_string())?;
    let info = handle.info();
    let since = std::time::Instant::now();
    while info.port.load(std::sync::atomic::Ordering::Relaxed) != backend.port() {
        if since.elapsed() > Duration::from_secs(30) || serve.is_finished() {
            return Err("the OPC UA server did not start".into());
        }
        tokio::time::sleep(Duration::from_millis(5)).await;
    }
    info.port
        .store(public.port(), std::sync::atomic::Ordering::Relaxed);
    Ok(tokio::spawn(crate::limits::relay::serve(
        front,
        backend,
        crate::limits::relay::Carried::Bytes,
        "OPC UA",
    )))
}

/// Keeps every mirrored robot's nodes and values current.
async fn update_loop(
    changed: Arc<Changed>,
    mirror: Arc<Mirror>,
    manager: Arc<SimpleNodeManager>,
    subscriptions: Arc<SubscriptionCache>,
    spec: Spec,
) {
    let mut robots: HashMap<String, RobotNodes> = HashMap::new();
    let mut sweep = tokio::time::interval(Duration::from_secs(1));
    sweep.set_missed_tick_behavior(tokio::time::MissedTickBehavior::Delay);
    loop {
        let mut round = tokio::select! {
            () = changed.wait() => changed.take(),
            _ = sweep.tick() => {
                let mut all = changed.take();
                all.extend(mirror.robot_ids());
                all.extend(robots.keys().cloned());
                all
            }
        };
        // A round is synchronous work on the address space (bounded by the fleet, not by the
        // message rate): off the runtime's async workers.
        tokio::task::block_in_place(|| {
            update(
                &mut round,
                &mut robots,
                &mirror,
                &manager,
                &subscriptions,
                &spec,
            );
        });
    }
}

/// One round: each marked robot's nodes made if new, its values set, or its nodes removed when
/// it left the mirror.
fn update(
    round: &mut std::collections::HashSet<String>,
    robots: &mut HashMap<String, RobotNodes>,
    mirror: &Mirror,
    manager: &SimpleNodeManager,
    subscriptions: &SubscriptionCache,
    spec: &Spec,
) {
    for robot in round.drain() {
        let Some(state) = mirror.state(&robot) else {
            if let Some(nodes) = robots.remove(&robot) {
                let mut space = manager.address_space().write();
                for id in nodes.all.iter().rev() {
                    space.delete(id, true);
                }
                tracing::info!(robot, "OPC UA: the robot left the mirror");
            }
            continue;
        };
        let nodes = robots.entry(robot).or_insert_with_key(|robot| {
            let mut space = manager.address_space().write();
            tree::build(&mut space, spec, robot, state.kind)
        });
        let values = values::values(nodes, &state);
        if let Err(e) = manager.set_values(
            subscriptions,
            values.iter().map(|(id, v)| (id, None, v.clone())),
        ) {
            tracing::warn!("OPC UA: setting values: {e}");
        }
    }
}

/// The server as a consumer of the intake: a live joints, gripper, drive or status sample
/// marks its robot (coalescing: it never drops).
#[derive(Debug)]
pub struct OpcuaFeed(pub Arc<OpcuaRobotics>);

impl crate::intake::Consumer for OpcuaFeed {
    fn name(&self) -> &'static str {
        "opcua"
    }

    fn wants(&self, s: &crate::intake::Probe<'_>) -> bool {
        !s.late && s.stream() != Stream::Events
    }

    fn offer_probe(&self, s: &crate::intake::Probe<'_>) -> Option<bool> {
        self.0.changed.mark(s.robot);
        Some(true)
    }

    fn offer(&self, s: &Arc<crate::intake::Arrived>) -> bool {
        self.0.changed.mark(&s.robot);
        true
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn config(users: Option<Users>, anonymous: bool) -> OpcuaConfig {
        OpcuaConfig {
            addr: "127.0.0.1:0".parse().unwrap(),
            certificate: "twin.der".into(),
            private_key: "twin.pem".into(),
            trusted: Vec::new(),
            users,
            anonymous,
            pki: None,
        }
    }

    #[test]
    fn failed_logins_past_the_limit_are_answered_later_and_later() {
        let f = Failures::default();
        for _ in 0..MAX_FAILURES {
            assert_eq!(f.failed("scada"), Duration::ZERO);
        }
        assert_eq!(f.failed("scada"), FAILURE_DELAY);
        assert_eq!(f.failed("scada"), FAILURE_DELAY * 2);
        for _ in 0..20 {
            f.failed("scada");
        }
        assert_eq!(f.failed("scada"), MAX_FAILURE_DELAY);
        // Another user name has its own count.
        assert_eq!(f.failed("ops"), Duration::ZERO);
    }

    #[test]
    fn the_server_needs_users_or_an_explicit_anonymous_access() {
        let e = config(None, false).validate().unwrap_err();
        assert!(
            e.contains("--opcua-users") && e.contains("--opcua-anonymous"),
            "{e}"
        );
        config(None, true).validate().unwrap();
        let users = Users::parse("scada integrator-password-0123\n").unwrap();
        config(Some(users), false).validate().unwrap();
    }

    #[tokio::test]
    async fn anonymous_sessions_only_when_asked_for_and_only_the_right_password() {
        let endpoint = ServerEndpoint::new_basic256sha256_sign_encrypt("/", &[]);
        let users =
            Users::parse("scada integrator-password-0123\nops another-password-45678\n").unwrap();
        let strict = TwinAuth {
            users: Some(users.clone()),
            anonymous: false,
            failures: Failures::default(),
        };
        let kinds = |a: &TwinAuth| -> Vec<UserTokenType> {
            a.user_token_policies(&endpoint)
                .iter()
                .map(|p| p.token_type)
                .collect()
        };
        assert_eq!(kinds(&strict), [UserTokenType::UserName]);
        let refused = strict.authenticate_anonymous_token(&endpoint).await;
        assert_eq!(
            refused.unwrap_err().status(),
            StatusCode::BadIdentityTokenRejected
        );
        let pass = |p: &str| Password::new(p.to_owned());
        let ok = strict
            .authenticate_username_identity_token(
                &endpoint,
                "scada",
                &pass("integrator-password-0123"),
            )
            .await
            .unwrap();
        assert_eq!(ok.0, "scada");
        for (user, password) in [
            ("scada", "integrator-password-0124"),
            // Another user's password is not this user's.
            ("scada", "another-password-45678"),
            ("nobody", "integrator-password-0123"),
        ] {
            let e = strict
                .authenticate_username_identity_token(&endpoint, user, &pass(password))
                .await
                .unwrap_err();
            assert_eq!(e.status(), StatusCode::BadUserAccessDenied, "{user}");
        }
        let open = TwinAuth {
            users: None,
            anonymous: true,
            failures: Failures::default(),
        };
        assert_eq!(kinds(&open), [UserTokenType::Anonymous]);
        open.authenticate_anonymous_token(&endpoint).await.unwrap();
    }
}
