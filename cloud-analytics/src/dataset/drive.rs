//! Seed 001's drive-fault data set, collected through the mesh from a fleet of jackal edge
//! agents: each robot in turn gets a random condition (a fault class F0-F5 injected at a random
//! severity from incipient 0.1 to 1, and an operating condition, [`Operating`]), drives it for
//! one window, and the window of drive telemetry (every motor's current, voltage and speed)
//! becomes one feature vector ([`crate::features`]) labelled with the fault. The fault and the
//! bench condition (payload, slope) are runtime commands of the agent (`fleet/<robot>/cmd/fault`).
//!
//! The classes overlap because the severity goes down to incipient, the speed (0.2-1.0 m/s,
//! forward and backward, sweeping or turning), the payload (0-15 kg) and the grade (up to 10
//! degrees up or down) change what every signal looks like more than an incipient fault does,
//! and the measurement noise is the emulator's.

use std::collections::HashMap;
use std::time::Duration;

use meshlink::{LinkError, TypedPublisher};
use protocol::keys;
use protocol::messages::command::{
    BenchCondition, CommandHeader, DriveFault, FaultCommand, TwistCommand,
};
use protocol::messages::telemetry::{DriveState, Stream};
use rand::{Rng, SeedableRng};
use serde::{Deserialize, Serialize};
use tokio::sync::mpsc;
use zenoh::Session;

use models::features::{drive_feature_names, drive_window_features};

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

/// The operating conditions of seed 001's Table 4, plus a mixed one, each drawn for a sixth
/// of the windows.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Operating {
    /// Constant 0.5 m/s, straight, no payload, flat ground.
    Constant,
    /// Speed sweeping sinusoidally over 0.2-1.0 m/s, no payload, flat.
    Variable,
    /// +15 kg payload, constant speed 0.2-1.0 m/s, flat.
    Load15,
    /// A 5 degree slope (the grade along the heading varies with the heading), 0.2-1.0 m/s.
    Slope5,
    /// A 10 degree slope, 0.2-1.0 m/s.
    Slope10,
    /// Constant 0.2-1.0 m/s, forward or backward, turning in a third of the windows, payload
    /// 0-10 kg, flat.
    Mixed,
}

impl Operating {
    /// Every condition, in Table 4's order, then `Mixed`.
    pub const ALL: [Operating; 6] = [
        Operating::Constant,
        Operating::Variable,
        Operating::Load15,
        Operating::Slope5,
        Operating::Slope10,
        Operating::Mixed,
    ];

    /// The column value.
    #[must_use]
    pub fn name(self) -> &'static str {
        match self {
            Operating::Constant => "constant",
            Operating::Variable => "variable",
            Operating::Load15 => "load15",
            Operating::Slope5 => "slope5",
            Operating::Slope10 => "slope10",
            Operating::Mixed => "mixed",
        }
    }

    /// The condition of a column value.
    #[must_use]
    pub fn parse(s: &str) -> Option<Self> {
        Self::ALL.into_iter().find(|o| o.name() == s)
    }
}

/// One robot's current condition.
#[derive(Debug, Clone, Copy)]
struct Condition {
    fault: DriveFault,
    severity: f64,
    operating: Operating,
    speed: f64,
    sweep: bool,
    turn: f64,
    payload_kg: f64,
    slope_deg: f64,
}

/// The columns that describe a window's condition (not features: a classifier must not see
/// them).
pub const CONDITION_COLUMNS: [&str; 5] = [
    "severity",
    "speed_m_s",
    "payload_kg",
    "slope_deg",
    "condition",
];

/// The column names of the data set: features of every motor's current, voltage and speed,
/// then the condition columns `severity`, `speed_m_s`, `payload_kg`, `slope_deg`, `condition`
/// and the `label`.
#[must_use]
pub fn columns() -> Vec<String> {
    let mut c = drive_feature_names();
    c.extend(CONDITION_COLUMNS.map(str::to_owned));
    c.push("label".to_owned());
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
            TypedPublisher::<FaultCommand>::command(session, r).await?,
        );
        twists.insert(
            r.clone(),
            TypedPublisher::<TwistCommand>::command(session, r).await?,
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
        let operating = Operating::ALL[rng.random_range(0..Operating::ALL.len())];
        let mut c = Condition {
            fault,
            severity: if fault == DriveFault::F0 {
                0.0
            } else {
                rng.random_range(0.1..1.0)
            },
            operating,
            speed: rng.random_range(0.2..1.0),
            sweep: false,
            turn: 0.0,
            payload_kg: 0.0,
            slope_deg: 0.0,
        };
        match operating {
            Operating::Constant => c.speed = 0.5,
            Operating::Variable => c.sweep = true,
            Operating::Load15 => c.payload_kg = 15.0,
            Operating::Slope5 => c.slope_deg = 5.0,
            Operating::Slope10 => c.slope_deg = 10.0,
            Operating::Mixed => {
                if rng.random_bool(0.25) {
                    c.speed = -c.speed;
                }
                if rng.random_bool(0.35) {
                    c.turn = rng.random_range(-0.8..0.8);
                }
                c.payload_kg = rng.random_range(0.0..10.0);
            }
        }
        c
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
            let mut row: Vec<String> = drive_window_features(&buf.iter())
                .iter()
                .map(|v| format!("{v:.6}"))
                .collect();
            row.push(format!("{:.3}", cond.severity));
            row.push(format!("{:.3}", cond.speed));
            row.push(format!("{:.1}", cond.payload_kg));
            row.push(format!("{:.1}", cond.slope_deg));
            row.push(cond.operating.name().to_owned());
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
            operating: Operating::Constant,
            speed: 0.0,
            sweep: false,
            turn: 0.0,
            payload_kg: 0.0,
            slope_deg: 0.0,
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
        0.6 + 0.4 * (phase * 1.3).sin()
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
        condition: Some(BenchCondition {
            payload_kg: c.payload_kg,
            slope_deg: c.slope_deg,
        }),
    })
    .await?;
    twist(t, c, phase).await
}

/// The robots of a fleet started with `edge-agent --count N --robot <prefix>`: `<prefix>-1` ..
/// `<prefix>-N`, or `<prefix>` alone for one robot.
///
/// # Errors
/// When an id is not a valid robot id.
pub fn fleet(prefix: &str, count: usize) -> Result<Vec<String>, keys::RobotIdError> {
    let robots: Vec<String> = if count <= 1 {
        vec![prefix.to_owned()]
    } else {
        (1..=count).map(|i| format!("{prefix}-{i}")).collect()
    };
    for r in &robots {
        keys::validate_robot_id(r)?;
    }
    Ok(robots)
}

/// Saves the windows as the `drive-faults` data set in `dir`.
///
/// # Errors
/// When the files cannot be written.
pub fn save(
    dir: &std::path::Path,
    prefix: &str,
    robots: usize,
    plan: &DrivePlan,
    rows: &[Vec<String>],
) -> Result<super::Meta, super::DatasetError> {
    let cols = columns();
    let cols: Vec<&str> = cols.iter().map(String::as_str).collect();
    super::save(
        dir,
        "drive-faults",
        &format!("{robots} jackals ({prefix}) through the mesh"),
        serde_json::json!({"plan": plan, "robots": robots}),
        &cols,
        rows,
    )
}
