//! The page's WebSocket: the page says what it shows (`{"watch": [robots in the 3D view],
//! "detail": robot or null, "filter": text}`), and the twin sends, throttled whatever the
//! telemetry rate: link poses of the watched robots and the detail robot's state 10 times a
//! second, the fleet table once a second (the rows matching the filter, at most
//! [`FLEET_ROWS`]), the alarm list when it changes.

use std::sync::atomic::Ordering;
use std::sync::Arc;
use std::time::Duration;

use axum::extract::ws::{Message, Utf8Bytes, WebSocket, WebSocketUpgrade};
use axum::extract::State;
use axum::response::Response;
use serde::{Deserialize, Serialize};

use super::api::{summary, Summary};
use super::Shared;

/// Refresh period of the 3D view and the charts.
pub const FRAME_PERIOD: Duration = Duration::from_millis(100);
/// The fleet table is sent every this many frames.
pub const FLEET_EVERY: u64 = 10;
/// Rows of the fleet table sent at most.
pub const FLEET_ROWS: usize = 300;
/// Robots posed in the 3D view at most.
pub const WATCH_MAX: usize = 64;

/// The largest message the page sends (a subscription), bytes.
pub const MAX_MESSAGE: usize = 64 << 10;

pub async fn upgrade(
    ws: WebSocketUpgrade,
    State(s): State<Arc<Shared>>,
    idle: Option<axum::Extension<crate::limits::IdleSwitch>>,
) -> Response {
    ws.max_message_size(MAX_MESSAGE)
        .max_frame_size(MAX_MESSAGE)
        .on_upgrade(move |socket| {
            // A WebSocket is idle when no byte moves either way (the stream sends ten times a
            // second to a page that reads it).
            if let Some(axum::Extension(idle)) = idle {
                idle.arm();
            }
            serve(socket, s)
        })
}

#[derive(Debug, Default, Deserialize)]
struct Subscription {
    #[serde(default)]
    watch: Vec<String>,
    #[serde(default)]
    detail: Option<String>,
    #[serde(default)]
    filter: String,
}

#[derive(Serialize)]
struct Posed<'a> {
    robot: &'a str,
    kind: protocol::RobotKind,
    online: bool,
    estop: bool,
    links: Vec<[f64; 7]>,
}

#[derive(Serialize)]
#[serde(tag = "type", rename_all = "snake_case")]
enum Out<'a> {
    Frame {
        t_ns: u64,
        robots: Vec<Posed<'a>>,
    },
    Detail {
        t_ns: u64,
        state: &'a protocol::messages::twin::TwinState,
        prediction_ma: Option<f64>,
        model_version: Option<u32>,
        diagnosis: Option<protocol::messages::analytics::Diagnosis>,
    },
    Fleet {
        total: usize,
        online: usize,
        matched: usize,
        rows: Vec<Summary>,
    },
    Alarms {
        alarms: Vec<super::AlarmEntry>,
    },
    Error {
        message: String,
    },
}

async fn put(socket: &mut WebSocket, out: &Out<'_>) -> bool {
    match serde_json::to_string(out) {
        Ok(text) => socket
            .send(Message::Text(Utf8Bytes::from(text)))
            .await
            .is_ok(),
        Err(e) => {
            tracing::warn!("encoding a web HMI message: {e}");
            true
        }
    }
}

fn matches(filter: &str, s: &Summary) -> bool {
    filter.split_whitespace().all(|word| {
        let w = word.to_lowercase();
        match w.as_str() {
            "online" => s.online,
            "offline" => !s.online,
            "estop" => s.estop,
            "fault" => s.fault.as_deref().is_some_and(|f| f != "F0") || !s.faults.is_empty(),
            _ => s.robot.to_lowercase().contains(&w) || s.kind.as_str() == w,
        }
    })
}

async fn serve(mut socket: WebSocket, s: Arc<Shared>) {
    let mut sub = Subscription::default();
    let mut tick = tokio::time::interval(FRAME_PERIOD);
    tick.set_missed_tick_behavior(tokio::time::MissedTickBehavior::Skip);
    let mut frame = 0u64;
    let mut alarms_sent = 0u64;
    let mut fleet_due = true;
    loop {
        tokio::select! {
            msg = socket.recv() => match msg {
                Some(Ok(Message::Text(t))) => match super::serve::strict::<Subscription>(t.as_bytes(), &[]) {
                    Ok(mut x) => {
                        x.watch.truncate(WATCH_MAX);
                        fleet_due |= x.filter != sub.filter;
                        sub = x;
                    }
                    Err(e) => {
                        let message = format!("bad subscription: {e} (expected {{\"watch\": [..], \"detail\": .., \"filter\": ..}})");
                        if !put(&mut socket, &Out::Error { message }).await {
                            break;
                        }
                    }
                },
                Some(Ok(Message::Close(_)) | Err(_)) | None => break,
                Some(Ok(_)) => {}
            },
            _ = tick.tick() => {
                let now = protocol::time::now_ns();
                let states: Vec<_> = sub.watch.iter().filter_map(|r| s.mirror.state(r)).collect();
                let robots = states
                    .iter()
                    .map(|st| Posed {
                        robot: &st.robot,
                        kind: st.kind,
                        online: st.online,
                        estop: st.status.as_ref().is_some_and(|x| x.estop),
                        links: s.models.link_poses(st),
                    })
                    .collect();
                if !put(&mut socket, &Out::Frame { t_ns: now, robots }).await {
                    break;
                }
                if let Some(st) = sub.detail.as_deref().and_then(|r| s.mirror.state(r)) {
                    let prediction = st.gripper.as_ref().and_then(|g| {
                        let d = g.cable_diameter_mm?;
                        s.deployed.predict_gripper_current(d, g.opening_pct)
                    });
                    let diagnosis = s.diagnosis.lock().get(&st.robot).cloned();
                    let out = Out::Detail {
                        t_ns: now,
                        state: &st,
                        prediction_ma: prediction.map(|p| p.0),
                        model_version: prediction.map(|p| p.1),
                        diagnosis,
                    };
                    if !put(&mut socket, &out).await {
                        break;
                    }
                }
                if fleet_due || frame.is_multiple_of(FLEET_EVERY) {
                    fleet_due = false;
                    let mut all: Vec<Summary> =
                        s.mirror.states(|_| true).iter().map(|st| summary(&s, st, now)).collect();
                    all.sort_by(|a, b| a.robot.cmp(&b.robot));
                    let total = all.len();
                    let online = all.iter().filter(|r| r.online).count();
                    let rows: Vec<Summary> =
                        all.into_iter().filter(|r| matches(&sub.filter, r)).collect();
                    let matched = rows.len();
                    let rows = rows.into_iter().take(FLEET_ROWS).collect();
                    if !put(&mut socket, &Out::Fleet { total, online, matched, rows }).await {
                        break;
                    }
                }
                let count = s.alarm_count.load(Ordering::Relaxed);
                if count != alarms_sent || frame == 0 {
                    alarms_sent = count;
                    let alarms = s.alarms.lock().iter().rev().take(100).cloned().collect();
                    if !put(&mut socket, &Out::Alarms { alarms }).await {
                        break;
                    }
                }
                frame += 1;
            }
        }
    }
}
