//! The HMI's JSON API below the process level: the router called in process (`tower`'s
//! `oneshot`), on a mirror fed directly and a Zenoh session of its own (no peer: the test
//! itself is the rest of the mesh).

use std::sync::atomic::{AtomicU64, Ordering};
use std::sync::Arc;

use axum::body::Body;
use axum::http::{Request, StatusCode};
use parking_lot::Mutex;
use protocol::messages::command::EStop;
use protocol::RobotKind;
use tower::ServiceExt;

use super::{api, geometry, Shared};
use crate::analytics::Deployed;
use crate::mirror::Mirror;
use crate::testing::{arm_joints, status};

async fn shared() -> Arc<Shared> {
    shared_with(None).await
}

async fn shared_with(users: Option<super::auth::Users>) -> Arc<Shared> {
    let session = crate::testing::lone_session().await;
    let mirror = Arc::new(Mirror::new());
    let now = protocol::time::now_ns();
    for (robot, kind) in [("c-1", RobotKind::Jetcobot), ("u-1", RobotKind::Ur5)] {
        let home = kind.description().home();
        for (k, b) in [
            arm_joints(robot, kind, 0, &home),
            status(robot, kind, 1, false),
        ] {
            assert!(mirror.ingest(&k, &b, now).is_ok(), "{k}");
        }
    }
    Arc::new(Shared {
        session,
        mirror,
        deployed: Arc::new(Deployed::default()),
        models: geometry::Models::new().unwrap_or_else(|e| unreachable!("{e}")),
        issuer: "twin-core/test/hmi".into(),
        recording: false,
        gate: super::auth::Gate::new(users),
        secure: false,
        alarms: Mutex::default(),
        alarm_count: AtomicU64::new(0),
        diagnosis: Mutex::default(),
    })
}

/// Calls the API: status and JSON body.
async fn call(
    s: &Arc<Shared>,
    method: &str,
    path: &str,
    body: &str,
) -> (StatusCode, serde_json::Value) {
    let (status, _, doc) = call_with(s, method, path, body, &[]).await;
    (status, doc)
}

/// Calls the API with extra headers: status, the `Set-Cookie` header and the JSON body.
async fn call_with(
    s: &Arc<Shared>,
    method: &str,
    path: &str,
    body: &str,
    headers: &[(&str, &str)],
) -> (StatusCode, Option<String>, serde_json::Value) {
    let mut req = Request::builder()
        .method(method)
        .uri(path)
        .header("content-type", "application/json");
    for (k, v) in headers {
        req = req.header(*k, *v);
    }
    let req = req
        .body(Body::from(body.to_owned()))
        .unwrap_or_else(|e| unreachable!("{e}"));
    let resp = api::router(Arc::clone(s))
        .oneshot(req)
        .await
        .unwrap_or_else(|e| unreachable!("{e}"));
    let status = resp.status();
    let cookie = resp
        .headers()
        .get("set-cookie")
        .and_then(|v| v.to_str().ok())
        .map(str::to_owned);
    let bytes = axum::body::to_bytes(resp.into_body(), 16 << 20)
        .await
        .unwrap_or_else(|e| unreachable!("{e}"));
    let doc = serde_json::from_slice(&bytes).unwrap_or(serde_json::Value::Null);
    (status, cookie, doc)
}

#[tokio::test(flavor = "multi_thread")]
async fn the_fleet_a_state_and_the_kinds_models_are_served() {
    let s = shared().await;
    let (st, info) = call(&s, "GET", "/api/info", "").await;
    assert_eq!(st, StatusCode::OK);
    assert_eq!(
        info["kinds"],
        serde_json::json!(["wiring7", "jackal", "jetcobot", "ur5"])
    );
    let (st, robots) = call(&s, "GET", "/api/robots", "").await;
    assert_eq!(st, StatusCode::OK);
    let ids: Vec<&str> = robots
        .as_array()
        .map(|a| a.iter().filter_map(|r| r["robot"].as_str()).collect())
        .unwrap_or_default();
    assert_eq!(ids, ["c-1", "u-1"], "sorted by id: {robots}");
    let (st, state) = call(&s, "GET", "/api/robots/u-1/state", "").await;
    assert_eq!(st, StatusCode::OK);
    assert_eq!(state["kind"], "ur5");
    let (st, model) = call(&s, "GET", "/api/kinds/ur5/model", "").await;
    assert_eq!(st, StatusCode::OK);
    assert!(
        model["links"].as_array().is_some_and(|l| l.len() >= 7),
        "{model}"
    );
}

#[tokio::test(flavor = "multi_thread")]
async fn bad_requests_get_their_status_and_code() {
    let s = shared().await;
    let cases = [
        (
            "GET",
            "/api/robots/nobody/state",
            "",
            StatusCode::NOT_FOUND,
            "unknown_robot",
        ),
        (
            "GET",
            "/api/robots/a%2Fb/state",
            "",
            StatusCode::BAD_REQUEST,
            "bad_robot_id",
        ),
        (
            "GET",
            "/api/kinds/ur10/model",
            "",
            StatusCode::NOT_FOUND,
            "unknown_kind",
        ),
        (
            "GET",
            "/api/robots/c-1/history/bogus",
            "",
            StatusCode::BAD_REQUEST,
            "bad_stream",
        ),
        (
            "GET",
            "/api/robots/c-1/history/joints",
            "",
            StatusCode::SERVICE_UNAVAILABLE,
            "not_recording",
        ),
        (
            "POST",
            "/api/robots/c-1/estop",
            "{not json",
            StatusCode::BAD_REQUEST,
            "bad_request",
        ),
    ];
    for (method, path, body, want, code) in cases {
        let (st, doc) = call(&s, method, path, body).await;
        assert_eq!(
            (st, doc["code"].as_str()),
            (want, Some(code)),
            "{method} {path}: {doc}"
        );
        assert!(
            doc["message"].as_str().is_some_and(|m| !m.is_empty()),
            "{doc}"
        );
    }
    let (_, doc) = call(&s, "GET", "/api/kinds/ur10/model", "").await;
    assert!(
        doc["message"]
            .as_str()
            .is_some_and(|m| m.contains("wiring7, jackal, jetcobot, ur5")),
        "{doc}"
    );
    // A plan needs the twin's plan service; this mesh has none: the page is told so.
    let (st, doc) = call(
        &s,
        "POST",
        "/api/robots/c-1/plan",
        r#"{"goal":{"joints":[0,0,0,0,0,0]}}"#,
    )
    .await;
    assert_eq!(
        (st, doc["code"].as_str()),
        (StatusCode::GATEWAY_TIMEOUT, Some("no_reply")),
        "{doc}"
    );
}

#[tokio::test(flavor = "multi_thread")]
async fn unknown_fields_and_bodies_over_the_limit_get_json_errors() {
    let s = shared().await;
    // Unknown fields are refused by name, nested ones by their path.
    for (path, body, field) in [
        (
            "/api/robots/c-1/estop",
            r#"{"engage":true,"urgent":1}"#,
            "`urgent`",
        ),
        (
            "/api/robots/c-1/plan",
            r#"{"goal":{"joints":[0],"jointz":[1]}}"#,
            "`goal.jointz`",
        ),
        ("/api/login", r#"{"token":"x","user":"y"}"#, "`user`"),
    ] {
        let (st, doc) = call(&s, "POST", path, body).await;
        assert_eq!(
            (st, doc["code"].as_str()),
            (StatusCode::BAD_REQUEST, Some("bad_request")),
            "{path}: {doc}"
        );
        assert!(
            doc["message"].as_str().is_some_and(|m| m.contains(field)),
            "{path}: {doc}"
        );
    }
    // Bodies over the limits get the JSON error document, the login's too.
    for (path, limit) in [
        ("/api/robots/c-1/plan", super::serve::BODY_LIMIT),
        ("/api/login", super::serve::LOGIN_BODY_LIMIT),
    ] {
        let big = format!(r#"{{"token":"{}"}}"#, "x".repeat(limit));
        let (st, doc) = call(&s, "POST", path, &big).await;
        assert_eq!(
            (st, doc["code"].as_str()),
            (StatusCode::PAYLOAD_TOO_LARGE, Some("too_large")),
            "{path}: {doc}"
        );
    }
}

/// `POST /api/login` with `token`: status, `Set-Cookie` and body.
async fn login(s: &Arc<Shared>, token: &str) -> (StatusCode, Option<String>, serde_json::Value) {
    let body = serde_json::json!({ "token": token }).to_string();
    call_with(s, "POST", "/api/login", &body, &[]).await
}

/// The e-stops that reach `robot`'s command key (key, document), in a bounded queue whose
/// overflow is counted: the robot's subscriber never blocks a Zenoh thread.
async fn estops_of(
    s: &Arc<Shared>,
    robot: &str,
) -> (
    tokio::sync::mpsc::Receiver<(String, EStop)>,
    Arc<AtomicU64>,
    zenoh::pubsub::Subscriber<()>,
) {
    let (tx, rx) = tokio::sync::mpsc::channel::<(String, EStop)>(16);
    let overflow = Arc::new(AtomicU64::new(0));
    let full = Arc::clone(&overflow);
    let subscriber = s
        .session
        .declare_subscriber(protocol::keys::command(
            robot,
            protocol::messages::command::CommandKind::Estop,
        ))
        .callback(move |sample| {
            if let Ok(e) = protocol::decode::<EStop>(&sample.payload().to_bytes()) {
                if tx.try_send((sample.key_expr().to_string(), e)).is_err() {
                    full.fetch_add(1, Ordering::Relaxed);
                }
            }
        })
        .await
        .unwrap_or_else(|e| unreachable!("{e}"));
    (rx, overflow, subscriber)
}

/// The next e-stop of [`estops_of`]'s queue, within 5 s.
async fn next_estop(rx: &mut tokio::sync::mpsc::Receiver<(String, EStop)>) -> (String, EStop) {
    tokio::time::timeout(std::time::Duration::from_secs(5), rx.recv())
        .await
        .unwrap_or_else(|_| unreachable!("no e-stop within 5 s"))
        .unwrap_or_else(|| unreachable!("closed"))
}

#[tokio::test(flavor = "multi_thread")]
async fn an_estop_from_the_page_reaches_the_robot_on_its_key() {
    let s = shared().await;
    let (mut rx, overflow, _robot) = estops_of(&s, "c-1").await;
    let (st, doc) = call(
        &s,
        "POST",
        "/api/robots/c-1/estop",
        r#"{"engage":true,"reason":"test"}"#,
    )
    .await;
    assert_eq!(st, StatusCode::OK, "{doc}");
    let (key, e) = next_estop(&mut rx).await;
    assert_eq!(key, "fleet/c-1/cmd/estop");
    assert!(e.engage);
    assert!(e.reason.contains("test"), "{}", e.reason);
    assert_eq!(e.header.issuer, "twin-core/test/hmi/local");
    assert_eq!(
        overflow.load(Ordering::Relaxed),
        0,
        "e-stops overflowed the queue"
    );
}

#[tokio::test(flavor = "multi_thread")]
// One operator session told in order (refused, logged in, commanding, logged out, locked
// out): each step depends on the state the previous one left.
#[allow(clippy::too_many_lines)]
async fn with_operators_nothing_moves_without_a_token_and_commands_name_their_operator() {
    let users = super::auth::Users::parse("alice 0123456789abcdef\nbob fedcba9876543210\n")
        .unwrap_or_else(|e| unreachable!("{e}"));
    let s = shared_with(Some(users)).await;
    let (mut rx, _, _robot) = estops_of(&s, "c-1").await;
    // No token, or a wrong one: e-stop, execute, teleoperation and the data are refused.
    for (method, path, body) in [
        ("POST", "/api/robots/c-1/estop", "{}"),
        (
            "POST",
            "/api/robots/c-1/execute",
            r#"{"goal":{"joints":[0,0,0,0,0,0]}}"#,
        ),
        (
            "POST",
            "/api/robots/c-1/twist",
            r#"{"linear":0.5,"angular":0}"#,
        ),
        ("POST", "/api/estop-all", ""),
        ("GET", "/api/robots", ""),
        ("GET", "/ws", ""),
    ] {
        let (st, doc) = call(&s, method, path, body).await;
        assert_eq!(st, StatusCode::UNAUTHORIZED, "{method} {path}: {doc}");
        assert_eq!(doc["code"], "unauthorized", "{doc}");
    }
    let (st, _, _) = call_with(
        &s,
        "POST",
        "/api/robots/c-1/estop",
        "{}",
        &[("authorization", "Bearer not-a-token-of-anyone")],
    )
    .await;
    assert_eq!(st, StatusCode::UNAUTHORIZED);
    assert!(rx.try_recv().is_err(), "a refused e-stop reached the robot");
    // The page itself is served to anyone (it holds no data).
    let (st, _) = call(&s, "GET", "/", "").await;
    assert_eq!(st, StatusCode::OK);

    // Bob's bearer token: the e-stop goes out, naming him.
    let (st, _, doc) = call_with(
        &s,
        "POST",
        "/api/robots/c-1/estop",
        r#"{"engage":true,"reason":"test"}"#,
        &[("authorization", "Bearer fedcba9876543210")],
    )
    .await;
    assert_eq!(st, StatusCode::OK, "{doc}");
    let (_, e) = next_estop(&mut rx).await;
    assert_eq!(e.header.issuer, "twin-core/test/hmi/bob");
    // Alice logs in: her session cookie opens the API, and closes it at logout.
    let (st, cookie, doc) = login(&s, "0123456789abcdef").await;
    assert_eq!((st, doc["user"].as_str()), (StatusCode::OK, Some("alice")));
    let cookie = cookie.unwrap_or_default();
    assert!(
        cookie.contains("HttpOnly") && cookie.contains("SameSite=Strict"),
        "{cookie}"
    );
    let session = cookie.split(';').next().unwrap_or_default().to_owned();
    let (st, _, _) = call_with(&s, "GET", "/api/robots", "", &[("cookie", &session)]).await;
    assert_eq!(st, StatusCode::OK);
    let (st, _, _) = call_with(&s, "POST", "/api/logout", "", &[("cookie", &session)]).await;
    assert_eq!(st, StatusCode::NO_CONTENT);
    let (st, _, _) = call_with(&s, "GET", "/api/robots", "", &[("cookie", &session)]).await;
    assert_eq!(st, StatusCode::UNAUTHORIZED);
    // Failed attempts are limited per address: after five, wrong tokens get 429, while the
    // right one still logs in and still e-stops.
    for _ in 0..5 {
        let _ = login(&s, "wrong-token-0000").await;
    }
    let (st, _, doc) = login(&s, "wrong-token-0000").await;
    assert_eq!(st, StatusCode::TOO_MANY_REQUESTS, "{doc}");
    assert_eq!(doc["code"], "too_many_attempts");
    let (st, _, doc) = login(&s, "0123456789abcdef").await;
    assert_eq!(st, StatusCode::OK, "{doc}");
    let (st, _, doc) = call_with(
        &s,
        "POST",
        "/api/robots/c-1/estop",
        "{}",
        &[("authorization", "Bearer fedcba9876543210")],
    )
    .await;
    assert_eq!(st, StatusCode::OK, "{doc}");
    let (_, e) = next_estop(&mut rx).await;
    assert_eq!(e.header.issuer, "twin-core/test/hmi/bob");
}
