//! Seed 001's drive-fault data set, collected through the mesh from a fleet of jackal edge
//! agents: each robot in turn gets a random condition (a fault class F0-F5 injected at a random
//! severity from incipient 0.1 to 1, and a speed: constant in 0.2-1.0 m/s or a sinusoidal
//! 0.2-1.0 m/s sweep, forward or backward, sometimes turning), drives it for one window, and the
//! window of drive telemetry (every motor's current, voltage and speed) becomes one feature
//! vector ([`crate::features`]) labelled with the fault. The classes overlap because the
//! severity goes down to incipient, the speed changes what every signal looks like, the
//! measurement noise is the emulator's, and F0 shares the fleet with the others.
//!
//! Not yet varied here: the load (`edge-agent --payload-kg` is per process) and the slope.

use std::collections::HashMap;
use std::time::Duration;

use meshlink::{LinkError, Traffic, TypedPublisher};
use protocol::keys;
use protocol::messages::command::{
    CommandHeader, CommandKind, DriveFault, FaultCommand, TwistCommand,
};
use protocol::messages::telemetry::{DriveState, Stream};
use rand::{Rng, SeedableRng};
use serde::{Deserialize, Serialize};
use tokio::sync::mpsc;
use zenoh::Session;

use crate::features::{feature_names, window_features};

/// The collection's design.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct DrivePlan {
    /// Windows to collect per class.
    pub windows_per_class: usize,
    /// Drive samples per window.
    pub window_samples: usize,
    /// Samples dropped after a condition changes (the transient).
    pub settle_samples: usize,
    /// Seed of the conditions.
    pub seed: u64,
}

impl Default for DrivePlan {
    fn default() -> Self {
        Self {
            windows_per_class: 2000,
            window_samples: 64,
            settle_samples: 16,
            seed: 1,
        }
    }
}

/// One robot's current condition.
#[derive(Debug, Clone, Copy)]
struct Condition {
    fault: DriveFault,
    severity: f64,
    speed: f64,
    sweep: bool,
    turn: f64,
}

/// The column names of the data set: features of every motor's current, voltage and speed,
/// then `severity`, `speed_m_s` and `label`.
#[must_use]
pub fn columns() -> Vec<String> {
    let mut c = Vec::new();
    for m in 0..4 {
        for s in ["current", "voltage", "speed"] {
            c.extend(feature_names(&format!("m{m}_{s}")));
        }
    }
    c.extend(["severity", "speed_m_s", "label"].map(str::to_owned));
    c
}

/// Collects from the robots `robots`; `progress(windows so far)` after every window.
pub async fn collect(
    session: &Session,
    robots: &[String],
    plan: &DrivePlan,
    mut progress: impl FnMut(usize),
) -> Result<Vec<Vec<String>>, LinkError> {
    let (tx, mut rx) = mpsc::unbounded_channel::<(String, DriveState)>();
    let mut subs = Vec::new();
    for r in robots {
        let tx = tx.clone();
        let robot = r.clone();
        let key = keys::telemetry(r, Stream::Drive);
        subs.push(
            session
                .declare_subscriber(&key)
                .callback(move |s| {
                    if let Ok(d) = protocol::decode::<DriveState>(&s.payload().to_bytes()) {
                        let _ = tx.send((robot.clone(), d));
                    }
                })
                .await
                .map_err(|e| LinkError::zenoh(format!("declare subscriber {key}"), &e))?,
        );
    }
    let mut faults = HashMap::new();
    let mut twists = HashMap::new();
    for r in robots {
        faults.insert(
            r.clone(),
            TypedPublisher::<FaultCommand>::declare(
                session,
                keys::command(r, CommandKind::Fault),
                Traffic::Command,
            )
            .await?,
        );
        twists.insert(
            r.clone(),
            TypedPublisher::<TwistCommand>::declare(
                session,
                keys::command(r, CommandKind::Twist),
                Traffic::Command,
            )
            .await?,
        );
    }
    tokio::time::sleep(Duration::from_millis(500)).await;
    let mut rng = rand::rngs::StdRng::seed_from_u64(plan.seed);
    let mut per_class = [0usize; 6];
    let mut state: HashMap<String, (Condition, Vec<DriveState>, usize, f64)> = HashMap::new();
    let mut rows = Vec::new();
    let draw = |rng: &mut rand::rngs::StdRng, per_class: &[usize; 6]| -> Condition {
        // The class with the fewest windows so far, ties at random: the classes fill evenly.
        let least = *per_class.iter().min().unwrap_or(&0);
        let open: Vec<usize> = (0..6).filter(|c| per_class[*c] == least).collect();
        let fault = DriveFault::ALL[open[rng.random_range(0..open.len())]];
        Condition {
            fault,
            severity: if fault == DriveFault::F0 {
                0.0
            } else {
                rng.random_range(0.1..1.0)
            },
            speed: rng.random_range(0.2..1.0) * if rng.random_bool(0.2) { -1.0 } else { 1.0 },
            sweep: rng.random_bool(0.3),
            turn: if rng.random_bool(0.3) {
                rng.random_range(-0.8..0.8)
            } else {
                0.0
            },
        }
    };
    for r in robots {
        let c = draw(&mut rng, &per_class);
        apply(&faults[r], &twists[r], &c, 0.0).await?;
        state.insert(r.clone(), (c, Vec::new(), 0, 0.0));
    }
    let target = plan.windows_per_class * 6;
    let mut last_twist = tokio::time::Instant::now();
    while rows.len() < target {
        let Ok(Some((robot, d))) = tokio::time::timeout(Duration::from_secs(5), rx.recv()).await
        else {
            return Err(LinkError::Unmatched {
                key: "fleet/*/telemetry/drive".into(),
                timeout_ms: 5000,
            });
        };
        let Some((cond, buf, seen, phase)) = state.get_mut(&robot) else {
            continue;
        };
        *seen += 1;
        *phase += 0.02;
        if *seen <= plan.settle_samples {
            continue;
        }
        buf.push(d);
        if buf.len() < plan.window_samples {
            continue;
        }
        let class = cond.fault.index();
        if per_class[class] < plan.windows_per_class {
            let mut row: Vec<String> = Vec::new();
            for m in 0..4 {
                let series =
                    |f: fn(&protocol::messages::telemetry::MotorState) -> f64| -> Vec<f64> {
                        buf.iter().map(|s| s.motors.get(m).map_or(0.0, f)).collect()
                    };
                for x in [
                    series(|s| s.current_a),
                    series(|s| s.voltage_v),
                    series(|s| s.wheel_speed_rad_s),
                ] {
                    row.extend(window_features(&x).iter().map(|v| format!("{v:.6}")));
                }
            }
            row.push(format!("{:.3}", cond.severity));
            row.push(format!("{:.3}", cond.speed));
            row.push(format!("{:?}", cond.fault));
            rows.push(row);
            per_class[class] += 1;
            progress(rows.len());
        }
        let c = draw(&mut rng, &per_class);
        apply(&faults[&robot], &twists[&robot], &c, 0.0).await?;
        *cond = c;
        buf.clear();
        *seen = 0;
        // Sweeping robots get their speed refreshed.
        if last_twist.elapsed() > Duration::from_millis(100) {
            last_twist = tokio::time::Instant::now();
            for r in robots {
                let (c, _, _, ph) = &state[r];
                twist(&twists[r], c, *ph).await?;
            }
        }
    }
    for r in robots {
        let clear = Condition {
            fault: DriveFault::F0,
            severity: 0.0,
            speed: 0.0,
            sweep: false,
            turn: 0.0,
        };
        apply(&faults[r], &twists[r], &clear, 0.0).await?;
    }
    drop(subs);
    Ok(rows)
}

async fn twist(
    p: &TypedPublisher<TwistCommand>,
    c: &Condition,
    phase: f64,
) -> Result<(), LinkError> {
    let v = if c.sweep {
        c.speed.signum() * (0.6 + 0.4 * (phase * 1.3).sin())
    } else {
        c.speed
    };
    p.put(&TwistCommand {
        header: CommandHeader::now("cloud-analytics"),
        linear: v,
        angular: c.turn,
        timeout_s: 2.0,
    })
    .await
}

async fn apply(
    f: &TypedPublisher<FaultCommand>,
    t: &TypedPublisher<TwistCommand>,
    c: &Condition,
    phase: f64,
) -> Result<(), LinkError> {
    f.put(&FaultCommand {
        header: CommandHeader::now("cloud-analytics"),
        fault: c.fault,
        severity: c.severity,
    })
    .await?;
    twist(t, c, phase).await
}
