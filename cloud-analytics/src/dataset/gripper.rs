//! Seed 000's gripper data set, collected through the mesh from a wiring robot's edge agent:
//! the full-factorial experiment (cable diameter 0.5-3.5 mm step 0.3, opening 10-100 % step
//! 10: 110 runs). Each run opens the jaws with no cable, then closes them to the opening on the
//! cable, waits for the current to settle and averages the controller's (sliding-average
//! filtered) current over a number of gripper telemetry samples. A run above the robot's
//! damage level (55 mA) is kept but flagged `damaged`; the training set leaves those out.
//!
//! Run it against an agent whose twin does not e-stop on over-current (`twin-core
//! --no-interlocks`, or the agent alone): the damage runs are part of the experiment.

use std::time::Duration;

use meshlink::publish::send_command;
use meshlink::{LinkError, TypedPublisher};
use protocol::keys;
use protocol::messages::command::{CommandHeader, GripperCommand};
use protocol::messages::telemetry::{ControllerStatus, GripperState, Stream};
use serde::{Deserialize, Serialize};
use tokio::sync::mpsc;
use zenoh::Session;

/// The experiment's design.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct GripperPlan {
    /// Cable diameters, mm.
    pub diameters_mm: Vec<f64>,
    /// Openings, % of the stroke.
    pub openings_pct: Vec<f64>,
    /// Telemetry samples averaged per run.
    pub samples: usize,
    /// Wait after closing before sampling, s.
    pub settle_s: f64,
    /// Wait after opening with no cable, s.
    pub release_s: f64,
}

impl Default for GripperPlan {
    fn default() -> Self {
        Self {
            diameters_mm: (0..11).map(|i| 0.5 + 0.3 * f64::from(i)).collect(),
            openings_pct: (1..=10).map(|i| 10.0 * f64::from(i)).collect(),
            samples: 10,
            settle_s: 0.8,
            release_s: 0.5,
        }
    }
}

/// One run.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct GripperRun {
    /// Cable diameter, mm.
    pub diameter_mm: f64,
    /// Opening, % of the stroke.
    pub opening_pct: f64,
    /// Mean measured (filtered) current, mA.
    pub current_ma: f64,
    /// Above the damage level.
    pub damaged: bool,
}

/// Why a collection failed.
#[derive(Debug, thiserror::Error)]
pub enum GripperError {
    /// Zenoh failed, or the robot is not there.
    #[error(transparent)]
    Link(#[from] LinkError),
    /// The robot was e-stopped during the experiment (by the twin's interlock, say): the
    /// remaining runs would measure a halted gripper.
    #[error("robot `{robot}` was e-stopped during run {run} ({reason}); nothing was saved. Run the experiment with the twin's interlocks off (`twin-core --no-interlocks`) or on the agent alone: its damage runs trip the over-current interlock")]
    EStopped {
        /// Robot.
        robot: String,
        /// The run (1-based) during which it happened.
        run: usize,
        /// The e-stop reason the controller reported.
        reason: String,
    },
    /// The robot sent too little gripper telemetry.
    #[error("robot `{robot}` sent {got} of {want} gripper samples within {timeout_s} s (is it a wiring7 robot, and running?)")]
    Starved {
        /// Robot.
        robot: String,
        /// Samples received.
        got: usize,
        /// Samples wanted.
        want: usize,
        /// Time waited.
        timeout_s: f64,
    },
}

fn command(opening_pct: f64, cable: Option<f64>) -> GripperCommand {
    GripperCommand {
        header: CommandHeader::now("cloud-analytics"),
        opening_pct,
        cable_diameter_mm: cable,
    }
}

/// Runs the experiment on `robot`; `progress` is called after every run.
pub async fn collect(
    session: &Session,
    robot: &str,
    plan: &GripperPlan,
    damage_ma: f64,
    mut progress: impl FnMut(usize, &GripperRun),
) -> Result<Vec<GripperRun>, GripperError> {
    let (tx, mut rx) = mpsc::unbounded_channel::<f64>();
    let key = keys::telemetry(robot, Stream::Gripper);
    let _sub = session
        .declare_subscriber(&key)
        .callback(move |s| {
            if let Ok(g) = protocol::decode::<GripperState>(&s.payload().to_bytes()) {
                let _ = tx.send(g.current_ma);
            }
        })
        .await
        .map_err(|e| LinkError::zenoh(format!("declare subscriber {key}"), &e))?;
    let estop: std::sync::Arc<parking_lot::Mutex<Option<String>>> = std::sync::Arc::default();
    let flag = std::sync::Arc::clone(&estop);
    let status_key = keys::telemetry(robot, Stream::Status);
    let _status = session
        .declare_subscriber(&status_key)
        .callback(move |s| {
            if let Ok(st) = protocol::decode::<ControllerStatus>(&s.payload().to_bytes()) {
                if st.estop {
                    *flag.lock() = Some(st.estop_reason.unwrap_or_else(|| "no reason".into()));
                }
            }
        })
        .await
        .map_err(|e| LinkError::zenoh(format!("declare subscriber {status_key}"), &e))?;
    send_command(
        session,
        robot,
        &command(100.0, None).into(),
        Duration::from_secs(5),
    )
    .await?;
    let publisher = TypedPublisher::<GripperCommand>::command(session, robot).await?;
    let mut runs = Vec::new();
    for &d in &plan.diameters_mm {
        for &o in &plan.openings_pct {
            publisher.put(&command(100.0, None)).await?;
            tokio::time::sleep(Duration::from_secs_f64(plan.release_s)).await;
            publisher.put(&command(o, Some(d))).await?;
            tokio::time::sleep(Duration::from_secs_f64(plan.settle_s)).await;
            while rx.try_recv().is_ok() {}
            let mut got = Vec::with_capacity(plan.samples);
            let timeout_s = 5.0;
            let deadline = tokio::time::Instant::now() + Duration::from_secs_f64(timeout_s);
            while got.len() < plan.samples {
                match tokio::time::timeout_at(deadline, rx.recv()).await {
                    Ok(Some(c)) => got.push(c),
                    _ => {
                        return Err(GripperError::Starved {
                            robot: robot.to_owned(),
                            got: got.len(),
                            want: plan.samples,
                            timeout_s,
                        })
                    }
                }
            }
            if let Some(reason) = estop.lock().clone() {
                return Err(GripperError::EStopped {
                    robot: robot.to_owned(),
                    run: runs.len() + 1,
                    reason,
                });
            }
            let current_ma = got.iter().sum::<f64>() / got.len() as f64;
            let run = GripperRun {
                diameter_mm: d,
                opening_pct: o,
                current_ma,
                damaged: current_ma > damage_ma,
            };
            progress(runs.len() + 1, &run);
            runs.push(run);
        }
    }
    publisher.put(&command(100.0, None)).await?;
    Ok(runs)
}

/// Saves the runs as the `gripper` data set in `dir` (the damage runs kept, flagged).
///
/// # Errors
/// When the files cannot be written.
pub fn save(
    dir: &std::path::Path,
    robot: &str,
    plan: &GripperPlan,
    damage_ma: f64,
    runs: &[GripperRun],
) -> Result<super::Meta, super::DatasetError> {
    let rows: Vec<Vec<String>> = runs
        .iter()
        .map(|r| {
            vec![
                format!("{}", r.diameter_mm),
                format!("{}", r.opening_pct),
                format!("{:.4}", r.current_ma),
                r.damaged.to_string(),
            ]
        })
        .collect();
    super::save(
        dir,
        "gripper",
        &format!("robot {robot} through the mesh"),
        serde_json::json!({"plan": plan, "damage_current_ma": damage_ma}),
        &["diameter_mm", "opening_pct", "current_ma", "damaged"],
        &rows,
    )
}
