//! The deployed models, run online (seed 000's and seed 001's intelligent services).
//!
//! * Loading: at start the twin asks the registry for the latest `drive-faults` and
//!   `gripper-current` models (and asks again every few seconds while one is missing); every
//!   announcement of a newer version on `analytics/models/*/announce` is fetched by version
//!   and swapped in without a restart. A document that does not check is refused and the
//!   model in use stays.
//! * Fault diagnosis: every jackal's drive telemetry is cut into sliding windows of
//!   [`DRIVE_WINDOW_SAMPLES`] samples, one every [`HOP_SAMPLES`]; each window's features
//!   (`models::features`, the code the data set was built with) go through the classifier, and
//!   a [`Diagnosis`] is published on `twin/<robot>/diagnosis` (a get there answers with the
//!   latest). Windows of a robot standing still (mean wheel surface speed below
//!   [`MOVING_M_S`]) are not diagnosed: the classifier was trained on driving robots, and a
//!   drive at rest shows none of the faults' signatures. The reported fault is the majority of the last [`VOTE_WINDOWS`] windows; when it
//!   changes from F0 to a fault an alarm `diagnosis.fault` is raised on `twin/<robot>/alarms`,
//!   and `diagnosis.cleared` when it returns to F0.
//! * Adaptive clamping: `twin/<robot>/clamp` answers the tightest gripper opening whose
//!   predicted current for the cable stays at or below the damage level minus a margin.
//! * Current mismatch: while a wiring gripper holds a cable of known diameter, the measured
//!   current is compared with the prediction; [`MISMATCH_SAMPLES`] samples in a row further
//!   than the tolerance (4 x the model's RMSE, at least [`MISMATCH_MIN_MA`]) raise
//!   `gripper.current_mismatch`, once per mismatch and model version.

use protocol::ErrorCode;
use std::collections::{HashMap, VecDeque};
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::Arc;
use std::time::Duration;

use meshlink::LinkError;
use models::features::{drive_window_features, DRIVE_WINDOW_SAMPLES};
use models::ModelDocument;
use parking_lot::RwLock;
use protocol::keys;
use protocol::messages::analytics::{ClampReply, ClampRequest, Diagnosis, ModelAnnouncement};
use protocol::messages::command::DriveFault;
use protocol::messages::telemetry::{DriveState, GripperState, Severity, Stream};
use protocol::{EventCode, ModelName};
use protocol::{RobotKind, Telemetry};
use zenoh::bytes::Encoding;
use zenoh::query::Query;
use zenoh::Session;

use crate::alarms::Alarms;
use crate::intake::{Arrived, Intake, Queue};
use crate::mirror::Mirror;
use crate::services::{self, ServiceReply};
use crate::shard::Shard;

/// Mean wheel surface speed below which a window is not diagnosed, m/s.
pub const MOVING_M_S: f64 = 0.15;
/// New samples between two diagnosed windows.
pub const HOP_SAMPLES: usize = 16;
/// Windows in the majority vote of the reported fault.
pub const VOTE_WINDOWS: usize = 5;
/// Consecutive mismatching gripper samples that raise the alarm.
pub const MISMATCH_SAMPLES: usize = 5;
/// Smallest mismatch tolerance, mA.
pub const MISMATCH_MIN_MA: f64 = 5.0;
/// Default clamping margin below the damage current, mA.
pub const CLAMP_MARGIN_MA: f64 = 5.0;

/// The models in use.
#[derive(Debug, Default)]
pub struct Deployed {
    drive: RwLock<Option<Arc<ModelDocument>>>,
    gripper: RwLock<Option<Arc<ModelDocument>>>,
    has_drive: AtomicBool,
    has_gripper: AtomicBool,
}

impl Deployed {
    fn slot(&self, name: &str) -> Option<(&RwLock<Option<Arc<ModelDocument>>>, &AtomicBool)> {
        match ModelName::parse(name) {
            ModelName::DriveFaults => Some((&self.drive, &self.has_drive)),
            ModelName::GripperCurrent => Some((&self.gripper, &self.has_gripper)),
            ModelName::Other(_) => None,
        }
    }

    /// The version in use of model `name`.
    #[must_use]
    pub fn version(&self, name: &str) -> Option<u32> {
        self.slot(name)
            .and_then(|(s, _)| s.read().as_ref().map(|m| m.model_version))
    }

    /// Installs `doc` if it checks, fits its slot and is newer; says what happened.
    fn install(&self, doc: ModelDocument) -> Result<bool, String> {
        let (slot, flag) = self
            .slot(&doc.name)
            .ok_or_else(|| format!("the twin runs no model named `{}`", doc.name))?;
        doc.check().map_err(|e| e.to_string())?;
        match (ModelName::parse(&doc.name), &doc.task) {
            (ModelName::DriveFaults, models::Task::Classification { classes })
                if classes.len() == DriveFault::ALL.len()
                    && doc.network.n_in == models::features::drive_feature_names().len() => {}
            (ModelName::GripperCurrent, models::Task::Regression { outputs, .. })
                if outputs.len() == 1 && doc.network.n_in == 2 => {}
            _ => {
                return Err(format!(
                    "model `{}` v{} has the wrong shape for its use ({} inputs, {:?})",
                    doc.name, doc.model_version, doc.network.n_in, doc.task
                ))
            }
        }
        let mut s = slot.write();
        if s.as_ref()
            .is_some_and(|m| m.model_version >= doc.model_version)
        {
            return Ok(false);
        }
        tracing::info!(
            model = doc.name,
            version = doc.model_version,
            "loaded model {} v{} ({}, {} hidden)",
            doc.name,
            doc.model_version,
            doc.algorithm,
            doc.network.n_hidden
        );
        *s = Some(Arc::new(doc));
        flag.store(true, Ordering::Release);
        Ok(true)
    }

    fn drive(&self) -> Option<Arc<ModelDocument>> {
        self.drive.read().clone()
    }

    /// The gripper-current model in use.
    #[must_use]
    pub fn gripper(&self) -> Option<Arc<ModelDocument>> {
        self.gripper.read().clone()
    }

    /// The deployed gripper-current model's prediction for a cable and an opening, mA, and
    /// the model's version (`None` while no model is loaded).
    #[must_use]
    pub fn predict_gripper_current(
        &self,
        diameter_mm: f64,
        opening_pct: f64,
    ) -> Option<(f64, u32)> {
        let m = self.gripper()?;
        predicted_current(&m, diameter_mm, opening_pct).map(|c| (c, m.model_version))
    }
}

/// The running analytics: its subscriber, tasks and the latest diagnosis per robot. Dropping
/// it stops them.
#[derive(Debug)]
pub struct Analytics {
    /// The models in use.
    pub deployed: Arc<Deployed>,
    /// The latest diagnosis document of every diagnosed robot (what `twin/<robot>/diagnosis`
    /// answers).
    pub latest: Arc<Latest>,
    _announcements: zenoh::pubsub::Subscriber<()>,
    tasks: Vec<tokio::task::JoinHandle<()>>,
}

impl Drop for Analytics {
    fn drop(&mut self) {
        for t in &self.tasks {
            t.abort();
        }
    }
}

/// What the analytics worker takes: a sample from the intake, or a model announcement.
enum Input {
    Sample(Arc<Arrived>),
    Announcement(ModelAnnouncement),
}

/// The latest encoded [`Diagnosis`] per robot.
pub type Latest = parking_lot::Mutex<HashMap<String, Vec<u8>>>;

/// Samples the analytics' intake queue holds before the intake counts drops (a few seconds
/// of a large fleet's drive stream; the worker keeps up with far more).
pub const QUEUE: usize = 16_384;

/// Model announcements queued for the worker (a registry announces one per published version).
const ANNOUNCEMENTS: usize = 64;

/// Starts the analytics on `session`: its consumer joins `intake` (drive and gripper samples
/// of owned robots, while a model for them is loaded).
pub async fn start(session: &Session, intake: &mut Intake) -> Result<Analytics, LinkError> {
    let deployed = Arc::new(Deployed::default());
    let latest = Arc::new(Latest::default());
    let (d, sh) = (Arc::clone(&deployed), Arc::clone(intake.shard()));
    let (feed, samples) = Queue::new("analytics", &[Stream::Drive, Stream::Gripper], QUEUE);
    intake.add(feed.gated(move |s| {
        let loaded = match s.stream() {
            Stream::Drive => &d.has_drive,
            _ => &d.has_gripper,
        };
        loaded.load(Ordering::Acquire) && sh.owns(s.robot)
    }));
    let (tx, announced) = tokio::sync::mpsc::channel::<ModelAnnouncement>(ANNOUNCEMENTS);
    let dropped = std::sync::atomic::AtomicU64::new(0);
    let announcements = session
        .declare_subscriber(keys::MODEL_ANNOUNCE_ALL)
        .callback(
            move |s| match protocol::decode::<ModelAnnouncement>(&s.payload().to_bytes()) {
                Ok(a) => {
                    if tx.try_send(a).is_err() {
                        let n = dropped.fetch_add(1, Ordering::Relaxed) + 1;
                        tracing::warn!(key = %s.key_expr(), dropped = n, "model announcement queue full: announcement dropped");
                    }
                }
                Err(e) => tracing::warn!(key = %s.key_expr(), "bad model announcement: {e}"),
            },
        )
        .await
        .map_err(|e| LinkError::zenoh("declare announcement subscriber", &e))?;
    let loader = tokio::spawn(fetch_missing(session.clone(), Arc::clone(&deployed)));
    let worker = tokio::spawn(work(
        session.clone(),
        Arc::clone(&latest),
        Arc::clone(&deployed),
        samples,
        announced,
    ));
    Ok(Analytics {
        deployed,
        latest,
        _announcements: announcements,
        tasks: vec![loader, worker],
    })
}

/// `twin/<robot>/diagnosis`: the latest diagnosis of every owned robot the key expression
/// covers; for one robot with none yet, why.
#[must_use]
pub fn diagnosis(
    key_expr: &zenoh::key_expr::KeyExpr<'_>,
    latest: &Latest,
    deployed: &Deployed,
    shard: &Shard,
) -> Vec<ServiceReply> {
    let replies: Vec<ServiceReply> = latest
        .lock()
        .iter()
        .filter(|(r, _)| shard.owns(r))
        .filter_map(|(robot, bytes)| {
            let k = keys::twin_diagnosis(robot);
            zenoh::key_expr::KeyExpr::new(k.as_str())
                .is_ok_and(|ke| ke.intersects(key_expr))
                .then(|| ServiceReply::Ok {
                    key: k,
                    payload: bytes.clone(),
                })
        })
        .collect();
    if replies.is_empty() && !key_expr.as_str().contains('*') {
        let why = if deployed.drive().is_none() {
            "no drive-faults model is deployed (start `cloud-analytics registry` with one)"
                .to_owned()
        } else {
            format!("no diagnosis yet for `{key_expr}`: the twin needs {DRIVE_WINDOW_SAMPLES} drive samples of a jackal")
        };
        return vec![services::error_reply(ErrorCode::NoDiagnosis, why)];
    }
    replies
}

/// Fetches `name` (latest, or a version) from the registry and installs it.
async fn fetch(session: &Session, deployed: &Deployed, name: &str, version: Option<u32>) {
    let key = keys::model(name, version);
    match meshlink::query::get_one::<ModelDocument>(session, &key, Duration::from_secs(3)).await {
        Ok(doc) => {
            if let Err(e) = deployed.install(doc) {
                tracing::warn!(model = name, "refused {key}: {e}");
            }
        }
        Err(e) => tracing::debug!(model = name, "{key}: {e}"),
    }
}

/// Asks for the latest version of every model the twin does not have yet, every 5 s.
async fn fetch_missing(session: Session, deployed: Arc<Deployed>) {
    loop {
        for name in [ModelName::DriveFaults, ModelName::GripperCurrent] {
            if deployed.version(name.as_str()).is_none() {
                fetch(&session, &deployed, name.as_str(), None).await;
            }
        }
        tokio::time::sleep(Duration::from_secs(5)).await;
    }
}

/// One robot's diagnosis state.
#[derive(Debug, Default)]
struct DriveWindow {
    samples: VecDeque<DriveState>,
    since_last: usize,
    votes: VecDeque<usize>,
    reported: usize,
    windows: u64,
    latest: Option<Vec<u8>>,
}

#[derive(Debug, Default)]
struct GripperWatch {
    mismatched: usize,
    /// The model version the current mismatch was raised under (a newly deployed model that
    /// still mismatches raises it again, naming itself).
    alarmed: Option<u32>,
}

async fn work(
    session: Session,
    latest: Arc<Latest>,
    deployed: Arc<Deployed>,
    mut samples: tokio::sync::mpsc::Receiver<Arc<Arrived>>,
    mut announced: tokio::sync::mpsc::Receiver<ModelAnnouncement>,
) {
    let mut alarms = Alarms::new(session.clone());
    let mut drives: HashMap<String, DriveWindow> = HashMap::new();
    let mut grippers: HashMap<String, GripperWatch> = HashMap::new();
    loop {
        let input = tokio::select! {
            Some(a) = announced.recv() => Input::Announcement(a),
            Some(s) = samples.recv() => Input::Sample(s),
            else => return,
        };
        match input {
            Input::Announcement(a) => {
                if deployed
                    .version(&a.name)
                    .is_none_or(|v| v < a.model_version)
                {
                    fetch(&session, &deployed, &a.name, Some(a.model_version)).await;
                }
            }
            Input::Sample(s) => match &s.doc {
                Telemetry::Drive(d) => {
                    let Some(model) = deployed.drive() else {
                        continue;
                    };
                    let robot = &s.robot;
                    let w = drives.entry(robot.clone()).or_default();
                    let tick = d.header.tick;
                    w.samples.push_back(d.clone());
                    while w.samples.len() > DRIVE_WINDOW_SAMPLES {
                        w.samples.pop_front();
                    }
                    w.since_last += 1;
                    if w.samples.len() < DRIVE_WINDOW_SAMPLES || w.since_last < HOP_SAMPLES {
                        continue;
                    }
                    w.since_last = 0;
                    diagnose(&session, &mut alarms, robot, tick, w, &model).await;
                    if let Some(bytes) = &w.latest {
                        latest.lock().insert(robot.clone(), bytes.clone());
                    }
                }
                Telemetry::Gripper(g) => {
                    let Some(model) = deployed.gripper() else {
                        continue;
                    };
                    let watch = grippers.entry(s.robot.clone()).or_default();
                    check_gripper(&mut alarms, &s.robot, g, watch, &model).await;
                }
                _ => {}
            },
        }
    }
}

fn fault_name(f: DriveFault) -> &'static str {
    match f {
        DriveFault::F0 => "normal",
        DriveFault::F1 => "motor-bearing wear",
        DriveFault::F2 => "reducer gear tooth breakage",
        DriveFault::F3 => "motor-driver open phase",
        DriveFault::F4 => "tyre pressure loss",
        DriveFault::F5 => "encoder signal loss",
    }
}

impl DriveWindow {
    /// The window's mean wheel surface speed, m/s.
    fn surface_speed_m_s(&self) -> f64 {
        let radius = RobotKind::Jackal
            .description()
            .mobile_base
            .as_ref()
            .map_or(0.098, |b| b.wheel_radius_m);
        let motors = self
            .samples
            .iter()
            .map(|s| s.motors.len())
            .sum::<usize>()
            .max(1);
        radius
            * self
                .samples
                .iter()
                .flat_map(|s| s.motors.iter().map(|m| m.wheel_speed_rad_s.abs()))
                .sum::<f64>()
            / motors as f64
    }

    /// Counts one window's class among the last [`VOTE_WINDOWS`]; the reported fault becomes
    /// their strict majority (a tie keeps what is reported). Returns the votes per class.
    fn vote(&mut self, class: usize) -> [usize; 6] {
        self.windows += 1;
        self.votes.push_back(class.min(5));
        while self.votes.len() > VOTE_WINDOWS {
            self.votes.pop_front();
        }
        let mut counts = [0usize; 6];
        for v in &self.votes {
            counts[*v] += 1;
        }
        let top = (0..6)
            .max_by_key(|c| (counts[*c], *c == self.reported))
            .unwrap_or(0);
        if counts[top] * 2 > self.votes.len() {
            self.reported = top;
        }
        counts
    }
}

/// Diagnoses a full window of a moving robot: classifies it, votes, publishes the diagnosis
/// and raises an alarm when the reported fault changes.
async fn diagnose(
    session: &Session,
    alarms: &mut Alarms,
    robot: &str,
    tick: u64,
    w: &mut DriveWindow,
    model: &ModelDocument,
) {
    if w.surface_speed_m_s() < MOVING_M_S {
        return;
    }
    let x = drive_window_features(&w.samples.iter());
    let (class, probabilities) = match model.classify(&x) {
        Ok(r) => r,
        Err(e) => {
            tracing::warn!(robot, "diagnosis: {e}");
            return;
        }
    };
    let previous = w.reported;
    let counts = w.vote(class);
    let doc = Diagnosis {
        robot: robot.to_owned(),
        stamp_ns: protocol::time::now_ns(),
        model: model.name.clone(),
        model_version: model.model_version,
        window_class: DriveFault::ALL[class.min(5)],
        probabilities,
        fault: DriveFault::ALL[w.reported],
        windows: w.windows,
    };
    match protocol::encode(&doc) {
        Ok(bytes) => {
            if let Err(e) = session
                .put(keys::twin_diagnosis(robot), bytes.clone())
                .encoding(Encoding::APPLICATION_JSON)
                .await
            {
                tracing::warn!(robot, "publishing the diagnosis: {e}");
            }
            w.latest = Some(bytes);
        }
        Err(e) => tracing::warn!(robot, "encoding the diagnosis: {e}"),
    }
    if w.reported != previous {
        let (severity, code, text) = diagnosis_change(&doc, counts, w.votes.len(), model);
        alarms
            .raise(robot, RobotKind::Jackal, tick, severity, code, text)
            .await;
    }
}

/// The alarm for a change of the reported fault: cleared (back to F0) or a fault.
fn diagnosis_change(
    doc: &Diagnosis,
    counts: [usize; 6],
    votes: usize,
    model: &ModelDocument,
) -> (Severity, EventCode, String) {
    let f = doc.fault;
    let p = doc.probabilities[f as usize];
    if f == DriveFault::F0 {
        tracing::info!(robot = doc.robot, "drive fault cleared");
        (
            Severity::Info,
            EventCode::DiagnosisCleared,
            format!(
                "drive diagnosed normal again (p {p:.2}, {} v{})",
                model.name, model.model_version
            ),
        )
    } else {
        tracing::warn!(robot = doc.robot, fault = ?f, "drive fault diagnosed");
        (
            Severity::Alarm,
            EventCode::DiagnosisFault,
            format!(
                "drive fault {f:?} ({}) diagnosed in {} of the last {votes} windows (p {p:.2}, {} v{})",
                fault_name(f),
                counts[f as usize],
                model.name,
                model.model_version
            ),
        )
    }
}

fn predicted_current(model: &ModelDocument, diameter_mm: f64, opening_pct: f64) -> Option<f64> {
    model
        .predict(&[diameter_mm, opening_pct])
        .ok()
        .and_then(|v| v.first().copied())
}

async fn check_gripper(
    alarms: &mut Alarms,
    robot: &str,
    g: &GripperState,
    watch: &mut GripperWatch,
    model: &ModelDocument,
) {
    let (true, Some(d)) = (g.gripping, g.cable_diameter_mm) else {
        watch.mismatched = 0;
        watch.alarmed = None;
        return;
    };
    let opening = g.commanded_pct.unwrap_or(g.opening_pct);
    let Some(predicted) = predicted_current(model, d, opening) else {
        return;
    };
    let rmse = model.metrics.get("rmse").copied().unwrap_or(1.0);
    let tolerance = (4.0 * rmse).max(MISMATCH_MIN_MA);
    if (g.current_ma - predicted).abs() <= tolerance {
        watch.mismatched = 0;
        watch.alarmed = None;
        return;
    }
    watch.mismatched += 1;
    if watch.mismatched >= MISMATCH_SAMPLES && watch.alarmed != Some(model.model_version) {
        watch.alarmed = Some(model.model_version);
        tracing::warn!(robot, "gripper current mismatch");
        alarms
            .raise(
                robot,
                g.header.kind,
                g.header.tick,
                Severity::Alarm,
                EventCode::GripperCurrentMismatch,
                format!(
                    "gripper current {:.1} mA on a {d:.2} mm cable at {:.0} % opening, predicted {predicted:.1} mA ({} v{}): off by more than {tolerance:.1} mA for {MISMATCH_SAMPLES} samples (wrong cable, worn jaws or a sensor fault)",
                    g.current_ma, opening, model.name, model.model_version
                ),
            )
            .await;
    }
}

/// The clamping service: the tightest opening (0.5 % steps) whose predicted current stays at
/// or below the damage current minus the margin.
#[allow(clippy::single_match_else)]
pub fn clamp(q: &Query, mirror: &Mirror, model: Option<&ModelDocument>) -> ServiceReply {
    let key = q.key_expr().as_str();
    let Some(robot) = keys::parse(key).and_then(|k| k.robot()) else {
        return services::error_reply(
            ErrorCode::BadRequest,
            format!("ask `twin/<robot>/clamp` for one robot, not `{key}`"),
        );
    };
    let Some(kind) = mirror.kind(robot) else {
        return services::unknown_robot(mirror, robot);
    };
    let Some(gripper) = kind.description().gripper.clone() else {
        return services::error_reply(
            ErrorCode::NoGripper,
            format!("robot `{robot}` ({kind}) has no gripper"),
        );
    };
    let request = match q.payload() {
        Some(p) => match protocol::decode::<ClampRequest>(&p.to_bytes()) {
            Ok(r) => r,
            Err(e) => return services::error_reply(ErrorCode::BadRequest, e.to_string()),
        },
        None => {
            let params = match services::parse_parameters(
                q.parameters().as_str(),
                &["cable_diameter_mm", "margin_ma"],
            ) {
                Ok(p) => p,
                Err(e) => return services::error_reply(ErrorCode::BadParameters, e),
            };
            let mut r = ClampRequest {
                cable_diameter_mm: f64::NAN,
                margin_ma: None,
            };
            for (k, v) in params {
                let Ok(x) = v.parse::<f64>() else {
                    return services::error_reply(
                        ErrorCode::BadParameters,
                        format!("{k}={v} is not a number"),
                    );
                };
                match k {
                    "cable_diameter_mm" => r.cable_diameter_mm = x,
                    _ => r.margin_ma = Some(x),
                }
            }
            r
        }
    };
    if let Err(e) = protocol::Document::validate(&request) {
        return services::error_reply(ErrorCode::BadRequest, e);
    }
    let Some(model) = model else {
        return services::error_reply(
            ErrorCode::NoModel,
            "no gripper-current model is deployed (start `cloud-analytics registry` with one)"
                .into(),
        );
    };
    let margin = request.margin_ma.unwrap_or(CLAMP_MARGIN_MA);
    let limit = gripper.damage_current_ma - margin;
    let d = request.cable_diameter_mm;
    let best = (20..=200).map(|k| f64::from(k) * 0.5).find_map(|o| {
        predicted_current(model, d, o)
            .filter(|c| *c <= limit)
            .map(|c| (o, c))
    });
    match best {
        Some((opening_pct, predicted_current_ma)) => services::encode_reply(
            key,
            &ClampReply {
                opening_pct,
                predicted_current_ma,
                damage_current_ma: gripper.damage_current_ma,
                margin_ma: margin,
                model_version: model.model_version,
            },
        ),
        None => services::error_reply(
            ErrorCode::NoSafeOpening,
            format!(
                "no opening from 10 to 100 % keeps the predicted current for a {d} mm cable at or below {limit:.1} mA ({} mA damage level - {margin} mA margin)",
                gripper.damage_current_ma
            ),
        ),
    }
}

#[cfg(test)]
#[path = "analytics_tests.rs"]
mod tests;
