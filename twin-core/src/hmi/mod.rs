//! The web HMI (`twin-core --http <addr>`): a page served with its front-end packages embedded
//! (no CDN, works offline), a WebSocket that streams the mirror (link poses for the 3D view,
//! the selected robot's state for the charts and the status panel, the fleet table, the alarm
//! list), and a JSON API for the controls.
//!
//! Every control goes through the twin's own services, exactly as `twinctl` uses them: plan,
//! rehearse and execute are Zenoh queries on `twin/<robot>/{plan,rehearse,execute}`; e-stop,
//! mode and twist are commands on `fleet/<robot>/cmd/...` with the same traffic classes
//! (e-stop at `RealTime` priority, express). Their errors go back to the page as
//! `{"code": .., "message": ..}` with an HTTP status. With operators configured
//! (`--http-users`, `TWINMESH_HTTP_TOKEN`) every route but the page's files asks for one
//! ([`auth`]). The connections are capped and timed out ([`crate::limits`]): `serve`.

mod api;
pub mod assets;
pub mod auth;
pub mod geometry;
mod live;
mod serve;
mod session;
#[cfg(test)]
mod tests;
pub mod tls;

use std::collections::{HashMap, VecDeque};
use std::net::SocketAddr;
use std::sync::atomic::{AtomicU64, Ordering};
use std::sync::Arc;

use parking_lot::Mutex;
use protocol::keys;
use protocol::messages::analytics::Diagnosis;
use protocol::messages::telemetry::{Event, Severity};
use serde::Serialize;
use zenoh::Session;

use crate::analytics::Deployed;
use crate::mirror::Mirror;
use crate::TwinError;

/// Alarms and events the page keeps, newest last.
pub const ALARM_LIST: usize = 200;

/// One entry of the alarm list.
#[derive(Debug, Clone, Serialize)]
pub struct AlarmEntry {
    /// Number in the list (grows by one per entry).
    pub n: u64,
    /// Robot.
    pub robot: String,
    /// `twin` (the twin's interlocks and models) or `robot` (the controller's own events).
    pub source: &'static str,
    /// Severity.
    pub severity: Severity,
    /// Stable code.
    pub code: protocol::EventCode,
    /// Text.
    pub message: String,
    /// Emission stamp, ns.
    pub stamp_ns: u64,
}

/// What the HTTP handlers share.
#[derive(Debug)]
pub struct Shared {
    session: Session,
    mirror: Arc<Mirror>,
    deployed: Arc<Deployed>,
    models: geometry::Models,
    issuer: String,
    recording: bool,
    gate: auth::Gate,
    /// Served over TLS (the session cookie is then `Secure`).
    secure: bool,
    alarms: Mutex<VecDeque<AlarmEntry>>,
    alarm_count: AtomicU64,
    diagnosis: Mutex<HashMap<String, Diagnosis>>,
}

impl Shared {
    /// Adds an event to the alarm list (the robot is the event header's: the intake checked
    /// that it is the key's).
    fn push_alarm(&self, source: &'static str, e: Event) {
        let n = self.alarm_count.fetch_add(1, Ordering::Relaxed) + 1;
        let mut list = self.alarms.lock();
        list.push_back(AlarmEntry {
            n,
            robot: e.header.robot,
            source,
            severity: e.severity,
            code: e.code,
            message: e.message,
            stamp_ns: e.header.stamp_ns,
        });
        while list.len() > ALARM_LIST {
            list.pop_front();
        }
    }
}

/// A running web HMI; dropping it stops the server.
#[derive(Debug)]
pub struct Hmi {
    /// The address it listens on.
    pub addr: SocketAddr,
    task: tokio::task::JoinHandle<()>,
    events_task: tokio::task::JoinHandle<()>,
    _subscribers: Vec<zenoh::pubsub::Subscriber<()>>,
}

impl Drop for Hmi {
    fn drop(&mut self) {
        self.task.abort();
        self.events_task.abort();
    }
}

/// Where and for whom the page is served.
#[derive(Debug, Clone)]
pub struct HmiConfig {
    /// The address (port 0: any free port).
    pub addr: SocketAddr,
    /// The operators (`None`: open, loopback only).
    pub users: Option<auth::Users>,
    /// TLS (`--http-tls-cert`, `--http-tls-key`); `None`: plain HTTP.
    pub tls: Option<tls::TlsFiles>,
}

/// Starts the page on `http.addr`.
pub async fn start(
    session: &Session,
    mirror: Arc<Mirror>,
    deployed: Arc<Deployed>,
    mut events: tokio::sync::mpsc::Receiver<Arc<crate::intake::Arrived>>,
    http: HmiConfig,
    instance: &str,
    recording: bool,
) -> Result<Hmi, TwinError> {
    let addr = http.addr;
    // The TLS files are checked before anything listens.
    let tls = http
        .tls
        .as_ref()
        .map(tls::server_config)
        .transpose()
        .map_err(TwinError::Config)?;
    let secure = tls.is_some();
    let models = geometry::Models::new().map_err(TwinError::Config)?;
    let shared = Arc::new(Shared {
        session: session.clone(),
        mirror,
        deployed,
        models,
        issuer: format!("twin-core/{instance}/hmi"),
        recording,
        gate: auth::Gate::new(http.users),
        secure,
        alarms: Mutex::new(VecDeque::new()),
        alarm_count: AtomicU64::new(0),
        diagnosis: Mutex::new(HashMap::new()),
    });

    let mut subscribers = Vec::new();
    // The twin's alarms (interlocks, models).
    let s = Arc::clone(&shared);
    subscribers.push(
        session
            .declare_subscriber(keys::TWIN_ALARMS_ALL)
            .callback(move |sample| {
                if let Ok(e) = protocol::decode::<Event>(&sample.payload().to_bytes()) {
                    s.push_alarm("twin", e);
                }
            })
            .await
            .map_err(|e| {
                meshlink::LinkError::zenoh(
                    format!("declare subscriber {}", keys::TWIN_ALARMS_ALL),
                    &e,
                )
            })?,
    );
    // The controllers' warnings and alarms, from the twin's intake.
    let s = Arc::clone(&shared);
    let events_task = tokio::spawn(async move {
        while let Some(sample) = events.recv().await {
            if let protocol::Telemetry::Events(e) = &sample.doc {
                s.push_alarm("robot", e.clone());
            }
        }
    });
    let s = Arc::clone(&shared);
    subscribers.push(
        session
            .declare_subscriber(keys::TWIN_DIAGNOSIS_ALL)
            .callback(move |sample| {
                if let Ok(d) = protocol::decode::<Diagnosis>(&sample.payload().to_bytes()) {
                    s.diagnosis.lock().insert(d.robot.clone(), d);
                }
            })
            .await
            .map_err(|e| {
                meshlink::LinkError::zenoh(
                    format!("declare subscriber {}", keys::TWIN_DIAGNOSIS_ALL),
                    &e,
                )
            })?,
    );

    // One open file per connection (the relayed listeners count three).
    let front = crate::limits::Front::bind("web HMI", addr, 1)
        .await
        .map_err(|e| TwinError::Config(format!("--http {addr}: cannot listen: {e}")))?;
    let addr = front
        .local_addr()
        .map_err(|e| TwinError::Config(format!("--http {addr}: {e}")))?;
    let app = api::router(shared);
    let task = tokio::spawn(serve::serve(front, app, tls));
    let scheme = if secure { "https" } else { "http" };
    tracing::info!("web HMI at {scheme}://{addr}/");
    Ok(Hmi {
        addr,
        task,
        events_task,
        _subscribers: subscribers,
    })
}
