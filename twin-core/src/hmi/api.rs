//! The page's HTTP routes: the embedded files, the kinds' models, and the JSON API of the
//! controls (each one the twin service or robot command `twinctl` uses).

use protocol::{Command, ErrorCode};
use std::sync::Arc;
use std::time::Duration;

use axum::body::Bytes;
use axum::extract::{Path, Query, State};
use axum::http::{header, StatusCode};
use axum::response::{IntoResponse, Response};
use axum::routing::{get, post};
use axum::{Json, Router};
use meshlink::publish::send_command;
use meshlink::query::QueryError;
use protocol::keys;
use protocol::messages::analytics::{ClampReply, ClampRequest};
use protocol::messages::command::{
    CommandHeader, EStop, GripperCommand, ModeCommand, TwistCommand,
};
use protocol::messages::telemetry::{ControllerMode, Stream};
use protocol::messages::twin::{
    ExecuteReply, ExecuteRequest, PlanReply, PlanRequest, RehearseReply, RehearseRequest, TwinState,
};
use protocol::{Document, RobotKind};
use serde::{Deserialize, Serialize};

use super::session::Operator;
use super::Shared;

/// How long a command waits for the robot's subscriber, and a query for its answer.
const COMMAND_TIMEOUT: Duration = Duration::from_secs(2);
const PLAN_TIMEOUT: Duration = Duration::from_secs(10);
const EXECUTE_TIMEOUT: Duration = Duration::from_secs(120);
/// A teleoperation twist holds this long unless the next one arrives (dead man).
pub const TWIST_HOLD_S: f64 = protocol::messages::command::TELEOP_TWIST_HOLD_S;

/// An error for the page: HTTP status and the twin's `{code, message}`.
#[derive(Debug)]
pub struct ApiError {
    status: StatusCode,
    code: ErrorCode,
    message: String,
}

impl ApiError {
    pub(super) fn new(status: StatusCode, code: ErrorCode, message: impl Into<String>) -> Self {
        Self {
            status,
            code,
            message: message.into(),
        }
    }
}

impl IntoResponse for ApiError {
    fn into_response(self) -> Response {
        (
            self.status,
            Json(serde_json::json!({"code": self.code, "message": self.message})),
        )
            .into_response()
    }
}

impl From<QueryError> for ApiError {
    fn from(e: QueryError) -> Self {
        match e {
            QueryError::Service(r) => {
                let status = match r.code {
                    ErrorCode::UnknownRobot => StatusCode::NOT_FOUND,
                    ErrorCode::Offline
                    | ErrorCode::Replayed
                    | ErrorCode::Duplicate
                    | ErrorCode::Rejected
                    | ErrorCode::NotAcknowledged => StatusCode::CONFLICT,
                    ErrorCode::Timeout => StatusCode::GATEWAY_TIMEOUT,
                    ErrorCode::Internal => StatusCode::INTERNAL_SERVER_ERROR,
                    _ => StatusCode::UNPROCESSABLE_ENTITY,
                };
                Self::new(status, r.code, r.message)
            }
            QueryError::NoReply { .. } => Self::new(
                StatusCode::GATEWAY_TIMEOUT,
                ErrorCode::NoReply,
                e.to_string(),
            ),
            other => Self::new(StatusCode::BAD_GATEWAY, ErrorCode::Link, other.to_string()),
        }
    }
}

type ApiResult<T> = Result<T, ApiError>;

pub fn router(shared: Arc<Shared>) -> Router {
    let protected = Router::new()
        .route("/api/info", get(info))
        .route("/api/robots", get(robots))
        .route("/api/robots/{robot}/state", get(state))
        .route("/api/robots/{robot}/history/{stream}", get(history))
        .route("/api/robots/{robot}/plan", post(plan))
        .route("/api/robots/{robot}/rehearse", post(rehearse))
        .route("/api/robots/{robot}/execute", post(execute))
        .route("/api/robots/{robot}/estop", post(estop))
        .route("/api/robots/{robot}/mode", post(mode))
        .route("/api/robots/{robot}/twist", post(twist))
        .route("/api/robots/{robot}/gripper", post(gripper))
        .route("/api/robots/{robot}/clamp", post(clamp))
        .route("/api/estop-all", post(estop_all))
        .route("/api/alarms", get(alarms))
        .route("/api/kinds/{kind}/model", get(model))
        .route("/meshes/{*path}", get(mesh))
        .route("/ws", get(super::live::upgrade))
        // The body is read once the request is admitted (no token, no memory).
        .route_layer(axum::middleware::from_fn(super::serve::buffered))
        .route_layer(axum::middleware::from_fn_with_state(
            Arc::clone(&shared),
            super::session::gate,
        ));
    Router::new()
        .merge(protected)
        .route(
            "/api/login",
            post(super::session::login).layer(axum::middleware::from_fn(super::serve::buffered)),
        )
        .route("/api/logout", post(super::session::logout))
        .fallback(get(asset))
        .with_state(shared)
}

async fn asset(uri: axum::http::Uri) -> Response {
    let path = if uri.path() == "/index.html" {
        "/"
    } else {
        uri.path()
    };
    // Page development: `TWINMESH_WEB_DIR=twin-core/web` serves our own files from disk.
    if let (Some(dir), Some((_, content_type, _))) = (
        std::env::var_os("TWINMESH_WEB_DIR"),
        super::assets::find(path).filter(|a| !a.0.starts_with("/vendor/")),
    ) {
        let file = if path == "/" {
            "index.html"
        } else {
            &path[1..]
        };
        if let Ok(bytes) = tokio::fs::read(std::path::Path::new(&dir).join(file)).await {
            return ([(header::CONTENT_TYPE, *content_type)], bytes).into_response();
        }
    }
    match super::assets::find(path) {
        Some((_, content_type, bytes)) => (
            [
                (header::CONTENT_TYPE, *content_type),
                (header::CACHE_CONTROL, "no-cache"),
            ],
            *bytes,
        )
            .into_response(),
        None => ApiError::new(
            StatusCode::NOT_FOUND,
            ErrorCode::NotFound,
            format!("no page file at {path}"),
        )
        .into_response(),
    }
}

#[derive(Serialize)]
struct Info {
    instance_issuer: String,
    recording: bool,
    kinds: Vec<RobotKind>,
    twist_hold_s: f64,
}

async fn info(State(s): State<Arc<Shared>>) -> Json<Info> {
    Json(Info {
        instance_issuer: s.issuer.clone(),
        recording: s.recording,
        kinds: RobotKind::registered(),
        twist_hold_s: TWIST_HOLD_S,
    })
}

/// One row of the fleet table.
#[derive(Debug, Clone, Serialize)]
pub struct Summary {
    /// Robot id.
    pub robot: String,
    /// Kind.
    pub kind: RobotKind,
    /// Liveliness.
    pub online: bool,
    /// Replayed from a recording.
    pub replayed: bool,
    /// Controller mode.
    pub mode: Option<ControllerMode>,
    /// E-stop engaged.
    pub estop: bool,
    /// Trajectory phase and progress.
    pub phase: Option<String>,
    /// 0..=1.
    pub progress: Option<f64>,
    /// Diagnosed fault (jackals with the model deployed).
    pub fault: Option<String>,
    /// Active controller faults.
    pub faults: Vec<String>,
    /// Emission-to-mirror latency of the newest telemetry, ms.
    pub latency_ms: f64,
    /// Age of the newest telemetry, s.
    pub age_s: f64,
}

pub fn summary(s: &Shared, st: &TwinState, now_ns: u64) -> Summary {
    let status = st.status.as_ref();
    Summary {
        robot: st.robot.clone(),
        kind: st.kind,
        online: st.online,
        replayed: st.replayed,
        mode: status.map(|x| x.mode),
        estop: status.is_some_and(|x| x.estop),
        phase: status
            .and_then(|x| x.trajectory.as_ref())
            .map(|t| format!("{:?}", t.phase).to_lowercase()),
        progress: status
            .and_then(|x| x.trajectory.as_ref())
            .map(|t| t.progress),
        fault: s
            .diagnosis
            .lock()
            .get(&st.robot)
            .map(|d| format!("{:?}", d.fault)),
        faults: status.map(|x| x.faults.clone()).unwrap_or_default(),
        latency_ms: (st.latency_ms * 100.0).round() / 100.0,
        age_s: now_ns.saturating_sub(st.last_update_ns) as f64 * 1e-9,
    }
}

async fn robots(State(s): State<Arc<Shared>>) -> Json<Vec<Summary>> {
    let now = protocol::time::now_ns();
    let mut all: Vec<Summary> = s
        .mirror
        .states(|_| true)
        .iter()
        .map(|st| summary(&s, st, now))
        .collect();
    all.sort_by(|a, b| a.robot.cmp(&b.robot));
    Json(all)
}

fn mirrored(s: &Shared, robot: &str) -> ApiResult<TwinState> {
    keys::validate_robot_id(robot).map_err(|e| {
        ApiError::new(
            StatusCode::BAD_REQUEST,
            ErrorCode::BadRobotId,
            e.to_string(),
        )
    })?;
    s.mirror.state(robot).ok_or_else(|| {
        ApiError::new(
            StatusCode::NOT_FOUND,
            ErrorCode::UnknownRobot,
            format!("the twin mirrors no robot `{robot}`"),
        )
    })
}

async fn state(
    State(s): State<Arc<Shared>>,
    Path(robot): Path<String>,
) -> ApiResult<Json<TwinState>> {
    mirrored(&s, &robot).map(Json)
}

#[derive(Deserialize)]
struct HistoryParams {
    since_s: Option<f64>,
}

/// The recorder's history of one stream (`twin/<robot>/history/<stream>`), as a JSON array
/// of the recorded documents, oldest first.
async fn history(
    State(s): State<Arc<Shared>>,
    Path((robot, stream)): Path<(String, String)>,
    Query(p): Query<HistoryParams>,
) -> ApiResult<Response> {
    mirrored(&s, &robot)?;
    let stream: Stream = stream
        .parse()
        .map_err(|e: protocol::catalogue::UnknownStream| {
            ApiError::new(StatusCode::BAD_REQUEST, ErrorCode::BadStream, e.to_string())
        })?;
    if !s.recording {
        return Err(ApiError::new(
            StatusCode::SERVICE_UNAVAILABLE,
            ErrorCode::NotRecording,
            "history needs the recorder: start twin-core with --record <dir>",
        ));
    }
    let since = p.since_s.unwrap_or(60.0);
    if !(since.is_finite() && since > 0.0 && since <= 3600.0) {
        return Err(ApiError::new(
            StatusCode::BAD_REQUEST,
            ErrorCode::BadParameters,
            format!("since_s {since} must be in (0, 3600]"),
        ));
    }
    let selector = format!(
        "{}?_time=[now(-{}ms)..]",
        keys::twin_history(&robot, stream),
        (since * 1e3) as u64
    );
    // The replies come from this process's own recorder: they are handed to this callback
    // synchronously on the replying task, so it must never block (a bounded handler that
    // fills up would stall the runtime's workers while this handler waits to drain it).
    let (tx, mut rx) = tokio::sync::mpsc::unbounded_channel();
    s.session
        .get(selector.as_str())
        .consolidation(zenoh::query::ConsolidationMode::None)
        .timeout(PLAN_TIMEOUT)
        .callback(move |reply| {
            let _ = tx.send(reply);
        })
        .await
        .map_err(|e| ApiError::new(StatusCode::BAD_GATEWAY, ErrorCode::Link, e.to_string()))?;
    let mut body = Vec::with_capacity(64 * 1024);
    body.push(b'[');
    let mut n = 0usize;
    while let Some(reply) = rx.recv().await {
        match reply.result() {
            Ok(sample) => {
                if n > 0 {
                    body.push(b',');
                }
                body.extend_from_slice(&sample.payload().to_bytes());
                n += 1;
            }
            Err(e) => {
                let text = e.payload().try_to_string().unwrap_or_default().into_owned();
                return Err(ApiError::new(
                    StatusCode::BAD_GATEWAY,
                    ErrorCode::History,
                    text,
                ));
            }
        }
    }
    body.push(b']');
    Ok(([(header::CONTENT_TYPE, "application/json")], body).into_response())
}

/// A request document from the page's JSON (its `schema` and `version` may be left out, and
/// are taken where a whole document is nested: a trajectory); unknown fields are refused.
fn request<T: Document + for<'de> Deserialize<'de>>(body: &Bytes) -> ApiResult<T> {
    const ENVELOPES: [&str; 4] = [
        "schema",
        "version",
        "trajectory.schema",
        "trajectory.version",
    ];
    let doc: T = body_as(body, &ENVELOPES)?;
    doc.validate()
        .map_err(|e| ApiError::new(StatusCode::BAD_REQUEST, ErrorCode::BadRequest, e))?;
    Ok(doc)
}

/// A request body as `T` (unknown fields refused, but for the top-level ones `allowed`): a 400
/// `bad_request` otherwise.
fn body_as<T: serde::de::DeserializeOwned>(body: &[u8], allowed: &[&str]) -> ApiResult<T> {
    super::serve::strict(body, allowed)
        .map_err(|e| ApiError::new(StatusCode::BAD_REQUEST, ErrorCode::BadRequest, e))
}

/// Refuses commands to robots the twin does not mirror live.
fn commandable(s: &Shared, robot: &str) -> ApiResult<TwinState> {
    let st = mirrored(s, robot)?;
    if st.replayed {
        return Err(ApiError::new(
            StatusCode::CONFLICT,
            ErrorCode::Replayed,
            format!("`{robot}` is a replay of a recording: nothing is sent to it"),
        ));
    }
    if !st.online {
        return Err(ApiError::new(
            StatusCode::CONFLICT,
            ErrorCode::Offline,
            format!("`{robot}` is offline (no liveliness token): the command was not sent"),
        ));
    }
    Ok(st)
}

async fn plan(
    State(s): State<Arc<Shared>>,
    Path(robot): Path<String>,
    body: Bytes,
) -> ApiResult<Json<PlanReply>> {
    mirrored(&s, &robot)?;
    let req: PlanRequest = request(&body)?;
    Ok(Json(
        meshlink::query::call(&s.session, &keys::twin_plan(&robot), &req, PLAN_TIMEOUT).await?,
    ))
}

async fn rehearse(
    State(s): State<Arc<Shared>>,
    Path(robot): Path<String>,
    body: Bytes,
) -> ApiResult<Json<RehearseReply>> {
    mirrored(&s, &robot)?;
    let req: RehearseRequest = request(&body)?;
    Ok(Json(
        meshlink::query::call(&s.session, &keys::twin_rehearse(&robot), &req, PLAN_TIMEOUT).await?,
    ))
}

async fn execute(
    State(s): State<Arc<Shared>>,
    Path(robot): Path<String>,
    body: Bytes,
) -> ApiResult<Json<ExecuteReply>> {
    commandable(&s, &robot)?;
    let req: ExecuteRequest = request(&body)?;
    Ok(Json(
        meshlink::query::call(
            &s.session,
            &keys::twin_execute(&robot),
            &req,
            EXECUTE_TIMEOUT,
        )
        .await?,
    ))
}

async fn send(s: &Shared, robot: &str, command: Command) -> ApiResult<()> {
    send_command(&s.session, robot, &command, COMMAND_TIMEOUT)
        .await
        .map_err(|e| {
            ApiError::new(
                StatusCode::GATEWAY_TIMEOUT,
                ErrorCode::NotSent,
                e.to_string(),
            )
        })
}

#[derive(Deserialize)]
struct EstopBody {
    #[serde(default = "yes")]
    engage: bool,
    #[serde(default)]
    reason: Option<String>,
}

fn yes() -> bool {
    true
}

#[derive(Serialize)]
struct Sent {
    robot: String,
    sent: &'static str,
}

async fn estop(
    State(s): State<Arc<Shared>>,
    axum::Extension(op): axum::Extension<Operator>,
    Path(robot): Path<String>,
    body: Bytes,
) -> ApiResult<Json<Sent>> {
    // An e-stop goes to the robot whatever the twin knows of it (as `twinctl estop`); only a
    // replayed robot is refused.
    keys::validate_robot_id(&robot).map_err(|e| {
        ApiError::new(
            StatusCode::BAD_REQUEST,
            ErrorCode::BadRobotId,
            e.to_string(),
        )
    })?;
    if s.mirror.state(&robot).is_some_and(|st| st.replayed) {
        return Err(ApiError::new(
            StatusCode::CONFLICT,
            ErrorCode::Replayed,
            format!("`{robot}` is a replay of a recording: nothing is sent to it"),
        ));
    }
    let b: EstopBody = if body.is_empty() {
        EstopBody {
            engage: true,
            reason: None,
        }
    } else {
        body_as(&body, &[])?
    };
    let doc = EStop {
        header: CommandHeader::now(&op.issuer(&s)),
        engage: b.engage,
        reason: b
            .reason
            .unwrap_or_else(|| "operator e-stop (web HMI)".into()),
    };
    send(&s, &robot, doc.clone().into()).await?;
    Ok(Json(Sent {
        robot,
        sent: if doc.engage {
            "estop.engage"
        } else {
            "estop.release"
        },
    }))
}

#[derive(Serialize)]
struct EstopAll {
    sent: Vec<String>,
    failed: Vec<serde_json::Value>,
}

async fn estop_all(
    State(s): State<Arc<Shared>>,
    axum::Extension(op): axum::Extension<Operator>,
) -> Json<EstopAll> {
    let issuer = op.issuer(&s);
    let robots: Vec<String> = s
        .mirror
        .states(|st| st.online && !st.replayed)
        .into_iter()
        .map(|st| st.robot)
        .collect();
    let publishers = robots.iter().map(|robot| {
        let (s, issuer) = (&s, &issuer);
        async move {
            let doc = EStop {
                header: CommandHeader::now(issuer),
                engage: true,
                reason: "operator e-stop all (web HMI)".into(),
            };
            (robot.clone(), send(s, robot, doc.clone().into()).await)
        }
    });
    let mut out = EstopAll {
        sent: Vec::new(),
        failed: Vec::new(),
    };
    for (robot, r) in futures::future::join_all(publishers).await {
        match r {
            Ok(()) => out.sent.push(robot),
            Err(e) => out
                .failed
                .push(serde_json::json!({"robot": robot, "message": e.message})),
        }
    }
    Json(out)
}

#[derive(Deserialize)]
struct ModeBody {
    mode: ControllerMode,
}

async fn mode(
    State(s): State<Arc<Shared>>,
    axum::Extension(op): axum::Extension<Operator>,
    Path(robot): Path<String>,
    body: Bytes,
) -> ApiResult<Json<Sent>> {
    commandable(&s, &robot)?;
    let b: ModeBody = super::serve::strict(&body, &[]).map_err(|e| {
        ApiError::new(
            StatusCode::BAD_REQUEST,
            ErrorCode::BadRequest,
            format!("{e} (expected {{\"mode\": \"auto\"|\"manual\"}})"),
        )
    })?;
    let doc = ModeCommand {
        header: CommandHeader::now(&op.issuer(&s)),
        mode: b.mode,
    };
    send(&s, &robot, doc.into()).await?;
    Ok(Json(Sent {
        robot,
        sent: "mode",
    }))
}

#[derive(Deserialize)]
struct TwistBody {
    linear: f64,
    angular: f64,
}

async fn twist(
    State(s): State<Arc<Shared>>,
    axum::Extension(op): axum::Extension<Operator>,
    Path(robot): Path<String>,
    body: Bytes,
) -> ApiResult<Json<Sent>> {
    let st = commandable(&s, &robot)?;
    if !st.kind.description().is_mobile() {
        return Err(ApiError::new(
            StatusCode::UNPROCESSABLE_ENTITY,
            ErrorCode::NotMobile,
            format!(
                "`{robot}` is a {} arm: teleoperation drives mobile robots",
                st.kind
            ),
        ));
    }
    let b: TwistBody = body_as(&body, &[])?;
    if !(b.linear.is_finite() && b.angular.is_finite()) {
        return Err(ApiError::new(
            StatusCode::BAD_REQUEST,
            ErrorCode::BadRequest,
            "linear and angular must be finite numbers",
        ));
    }
    let doc = TwistCommand {
        header: CommandHeader::now(&op.issuer(&s)),
        linear: b.linear,
        angular: b.angular,
        timeout_s: TWIST_HOLD_S,
    };
    send(&s, &robot, doc.into()).await?;
    Ok(Json(Sent {
        robot,
        sent: "twist",
    }))
}

#[derive(Deserialize)]
struct GripperBody {
    opening_pct: f64,
    #[serde(default)]
    cable_diameter_mm: Option<f64>,
}

async fn gripper(
    State(s): State<Arc<Shared>>,
    axum::Extension(op): axum::Extension<Operator>,
    Path(robot): Path<String>,
    body: Bytes,
) -> ApiResult<Json<Sent>> {
    let st = commandable(&s, &robot)?;
    if st.gripper.is_none() {
        return Err(ApiError::new(
            StatusCode::UNPROCESSABLE_ENTITY,
            ErrorCode::NoGripper,
            format!("`{robot}` ({}) has no gripper", st.kind),
        ));
    }
    let b: GripperBody = body_as(&body, &[])?;
    let doc = GripperCommand {
        header: CommandHeader::now(&op.issuer(&s)),
        opening_pct: b.opening_pct,
        cable_diameter_mm: b.cable_diameter_mm,
    };
    doc.validate()
        .map_err(|e| ApiError::new(StatusCode::BAD_REQUEST, ErrorCode::BadRequest, e))?;
    send(&s, &robot, doc.into()).await?;
    Ok(Json(Sent {
        robot,
        sent: "gripper",
    }))
}

/// The twin's adaptive clamping (`twin/<robot>/clamp`, the deployed PSO-BP model).
async fn clamp(
    State(s): State<Arc<Shared>>,
    Path(robot): Path<String>,
    body: Bytes,
) -> ApiResult<Json<ClampReply>> {
    mirrored(&s, &robot)?;
    let req: ClampRequest = request(&body)?;
    Ok(Json(
        meshlink::query::call(&s.session, &keys::twin_clamp(&robot), &req, PLAN_TIMEOUT).await?,
    ))
}

async fn alarms(State(s): State<Arc<Shared>>) -> Json<Vec<super::AlarmEntry>> {
    Json(s.alarms.lock().iter().cloned().collect())
}

async fn model(
    State(s): State<Arc<Shared>>,
    Path(kind): Path<String>,
) -> ApiResult<Json<super::geometry::KindModel>> {
    let k: RobotKind = kind.parse().map_err(|_| {
        ApiError::new(
            StatusCode::NOT_FOUND,
            ErrorCode::UnknownKind,
            format!("no robot kind `{kind}` ({})", RobotKind::names()),
        )
    })?;
    s.models
        .model(k)
        .cloned()
        .map(Json)
        .ok_or_else(|| ApiError::new(StatusCode::NOT_FOUND, ErrorCode::UnknownKind, kind))
}

async fn mesh(Path(path): Path<String>) -> Response {
    match super::geometry::mesh(&path) {
        Some(bytes) => (
            [(
                header::CONTENT_TYPE,
                protocol::robot_model::mesh_media_type(&path),
            )],
            bytes,
        )
            .into_response(),
        None => ApiError::new(
            StatusCode::NOT_FOUND,
            ErrorCode::NotFound,
            format!("no mesh {path}"),
        )
        .into_response(),
    }
}
