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
    let req = Request::builder()
        .method(method)
        .uri(path)
        .header("content-type", "application/json")
        .body(Body::from(body.to_owned()))
        .unwrap_or_else(|e| unreachable!("{e}"));
    let resp = api::router(Arc::clone(s))
        .oneshot(req)
        .await
        .unwrap_or_else(|e| unreachable!("{e}"));
    let status = resp.status();
    let bytes = axum::body::to_bytes(resp.into_body(), 16 << 20)
        .await
        .unwrap_or_else(|e| unreachable!("{e}"));
    let doc = serde_json::from_slice(&bytes).unwrap_or(serde_json::Value::Null);
    (status, doc)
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
async fn an_estop_from_the_page_reaches_the_robot_on_its_key() {
    let s = shared().await;
    // Bounded, overflow counted: the robot's subscriber never blocks a Zenoh thread.
    let (tx, mut rx) = tokio::sync::mpsc::channel::<(String, EStop)>(16);
    let overflow = Arc::new(AtomicU64::new(0));
    let full = Arc::clone(&overflow);
    let _robot = s
        .session
        .declare_subscriber(protocol::keys::command(
            "c-1",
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
    let (st, doc) = call(
        &s,
        "POST",
        "/api/robots/c-1/estop",
        r#"{"engage":true,"reason":"test"}"#,
    )
    .await;
    assert_eq!(st, StatusCode::OK, "{doc}");
    let (key, e) = tokio::time::timeout(std::time::Duration::from_secs(5), rx.recv())
        .await
        .unwrap_or_else(|_| unreachable!("no e-stop within 5 s"))
        .unwrap_or_else(|| unreachable!("closed"));
    assert_eq!(key, "fleet/c-1/cmd/estop");
    assert!(e.engage);
    assert!(e.reason.contains("test"), "{}", e.reason);
    assert_eq!(e.header.issuer, "twin-core/test/hmi");
    assert_eq!(
        overflow.load(Ordering::Relaxed),
        0,
        "e-stops overflowed the queue"
    );
}
