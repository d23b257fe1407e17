//! Seed 001's drive-fault data set, collected through the mesh from a fleet of jackal edge
//! agents as test-bench episodes.
//!
//! The whole collection is drawn from the plan's seed before it starts ([`schedule`]): every
//! episode's fault class (the classes filled evenly), severity (incipient 0.1 to 1), the motor
//! it hits, its onset and (F3, F5) intermittency, the operating condition ([`Operating`],
//! spread evenly over each class) and its motion, and the seed the emulator draws the robot's
//! run-to-run variation and its noise from. Episode `k` runs on robot `k mod N`, each robot
//! working through its own episodes in order. The emulator restarts its physics from the
//! episode (`FaultCommand::episode`) and stamps every drive sample with the episode and its
//! tick (`DriveState::bench`), so a window is the ticks `settle + w * window ..` of its episode,
//! whatever arrives when; an episode with a missing sample is run again, and gives the same
//! samples. The same plan and fleet give the same files, byte for byte.
//!
//! Each window is kept raw (every motor's current, voltage and speed, `f32`, in
//! `drive-faults.raw`, layout in the metadata) next to its feature vector
//! ([`models::features::drive_raw_features`] of that raw window) in the CSV.

use std::collections::BTreeMap;
use std::time::Duration;

use meshlink::{LinkError, TypedPublisher};
use protocol::keys;
use protocol::messages::command::{
    BenchCondition, BenchEpisode, CommandHeader, DriveFault, FaultCommand,
};
use protocol::messages::telemetry::{DriveState, Stream};
use rand::seq::SliceRandom;
use rand::{Rng, SeedableRng};
use serde::{Deserialize, Serialize};
use tokio::sync::mpsc;
use zenoh::Session;

use models::features::{drive_feature_names, drive_raw_features, drive_raw_window};

/// The collection's design.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct DrivePlan {
    /// Windows to collect per class.
    pub windows_per_class: usize,
    /// Drive samples per window.
    pub window_samples: usize,
    /// Samples dropped at an episode's start (the transient).
    pub settle_samples: usize,
    /// Consecutive windows per episode.
    pub windows_per_episode: usize,
    /// Seed of the schedule.
    pub seed: u64,
}

impl Default for DrivePlan {
    fn default() -> Self {
        Self {
            windows_per_class: 2000,
            window_samples: 64,
            settle_samples: 16,
            windows_per_episode: 4,
            seed: 1,
        }
    }
}

impl DrivePlan {
    /// Episodes per class.
    #[must_use]
    pub fn episodes_per_class(&self) -> usize {
        self.windows_per_class
            .div_ceil(self.windows_per_episode.max(1))
    }

    /// Ticks an episode runs until its last window is complete.
    #[must_use]
    pub fn episode_ticks(&self) -> usize {
        self.settle_samples + self.windows_per_episode * self.window_samples
    }
}

/// The operating conditions of seed 001's Table 4, plus a mixed one, each drawn for a sixth
/// of every class's episodes.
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

/// One planned episode.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Planned {
    /// The fault class.
    pub fault: DriveFault,
    /// Its severity (0 for F0).
    pub severity: f64,
    /// The operating condition.
    pub operating: Operating,
    /// Payload, kg.
    pub payload_kg: f64,
    /// Slope, degrees.
    pub slope_deg: f64,
    /// The episode as the emulator gets it.
    pub episode: BenchEpisode,
}

/// The whole collection, drawn from the plan's seed: every class's episodes (conditions
/// spread evenly over each class), shuffled.
#[must_use]
pub fn schedule(plan: &DrivePlan) -> Vec<Planned> {
    let mut rng = rand::rngs::StdRng::seed_from_u64(plan.seed);
    let per_class = plan.episodes_per_class();
    let mut slots: Vec<(DriveFault, Operating)> = Vec::with_capacity(per_class * 6);
    for fault in DriveFault::ALL {
        for i in 0..per_class {
            slots.push((fault, Operating::ALL[i % Operating::ALL.len()]));
        }
    }
    slots.shuffle(&mut rng);
    let window_s = plan.window_samples as f64 * 0.02;
    let settle_s = plan.settle_samples as f64 * 0.02;
    slots
        .into_iter()
        .enumerate()
        .map(|(id, (fault, operating))| {
            let mut speed: f64 = rng.random_range(0.2..1.0);
            let (mut sweep, mut angular, mut payload, mut slope) = (0.0, 0.0, 0.0, 0.0);
            match operating {
                Operating::Constant => speed = 0.5,
                Operating::Variable => {
                    speed = 0.6;
                    sweep = 0.4;
                }
                Operating::Load15 => payload = 15.0,
                Operating::Slope5 => slope = 5.0,
                Operating::Slope10 => slope = 10.0,
                Operating::Mixed => {
                    if rng.random_bool(0.25) {
                        speed = -speed;
                    }
                    if rng.random_bool(0.35) {
                        angular = rng.random_range(-0.8..0.8);
                    }
                    payload = rng.random_range(0.0..10.0);
                }
            }
            let intermittent = matches!(fault, DriveFault::F3 | DriveFault::F5);
            Planned {
                fault,
                severity: if fault == DriveFault::F0 {
                    0.0
                } else {
                    rng.random_range(0.1..1.0)
                },
                operating,
                payload_kg: payload,
                slope_deg: slope,
                episode: BenchEpisode {
                    id: id as u64,
                    seed: rng.random(),
                    motor: rng.random_range(0..4),
                    // At the latest half-way through the first window.
                    onset_s: rng.random_range(0.0..settle_s + window_s / 2.0),
                    duty: if intermittent {
                        rng.random_range(0.3..1.0)
                    } else {
                        1.0
                    },
                    speed_m_s: speed,
                    sweep_m_s: sweep,
                    sweep_period_s: rng.random_range(2.0..4.0),
                    angular_rad_s: angular,
                },
            }
        })
        .collect()
}

/// The columns that describe a window's condition (not features: a classifier must not see
/// them).
pub const CONDITION_COLUMNS: [&str; 11] = [
    "episode",
    "window",
    "robot",
    "severity",
    "motor",
    "onset_s",
    "duty",
    "speed_m_s",
    "payload_kg",
    "slope_deg",
    "condition",
];

/// The column names of the data set: features of every motor's current, voltage and speed,
/// then the [`CONDITION_COLUMNS`] and the `label`.
#[must_use]
pub fn columns() -> Vec<String> {
    let mut c = drive_feature_names();
    c.extend(CONDITION_COLUMNS.map(str::to_owned));
    c.push("label".to_owned());
    c
}

/// Collected windows: the CSV rows and the raw windows, in the same order (episode, window).
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Collected {
    /// CSV rows ([`columns`]).
    pub rows: Vec<Vec<String>>,
    /// Raw windows ([`models::features::drive_raw_window`]'s layout), concatenated.
    pub raw: Vec<f32>,
    /// Episodes run again for a missing sample.
    pub reruns: usize,
}

/// One robot's progress through its episodes.
struct Runner {
    queue: Vec<usize>,
    at: usize,
    samples: Vec<DriveState>,
    tries: usize,
    /// Since when a rerun was asked for and its first sample (tick 0) not seen: samples of
    /// the run before it, still arriving, are skipped meanwhile.
    rerun_since: Option<std::time::Instant>,
}

/// How long a rerun's first sample may take before it is asked for again.
const RERUN_WAIT: Duration = Duration::from_secs(3);

/// How often an episode may be run again before the collection gives up.
const MAX_RERUNS: usize = 5;

/// Why a collection stopped.
#[derive(Debug, thiserror::Error)]
pub enum CollectError {
    /// The mesh.
    #[error(transparent)]
    Link(#[from] LinkError),
    /// No bench samples came for a while.
    #[error("no bench drive samples from the fleet for {seconds} s (are the jackal agents running with these ids?)")]
    Silent {
        /// How long, s.
        seconds: u64,
    },
    /// An episode lost samples every time it ran.
    #[error("episode {episode} on {robot} lost samples in each of its {runs} runs: the mesh drops its drive samples (fewer robots per agent, or a less loaded machine), or two agents publish as {robot}")]
    Lost {
        /// The episode.
        episode: u64,
        /// The robot.
        robot: String,
        /// Runs.
        runs: usize,
    },
}

/// Collects the plan on the robots `robots`; `progress(windows so far)` after every episode.
pub async fn collect(
    session: &Session,
    robots: &[String],
    plan: &DrivePlan,
    mut progress: impl FnMut(usize),
) -> Result<Collected, CollectError> {
    let planned = schedule(plan);
    let (subs, mut rx) = subscribe(session, robots).await?;
    let mut faults = Vec::new();
    for r in robots {
        faults.push(TypedPublisher::<FaultCommand>::command(session, r).await?);
    }
    tokio::time::sleep(Duration::from_millis(500)).await;
    let n = robots.len().max(1);
    let mut runners: Vec<Runner> = (0..robots.len())
        .map(|i| Runner {
            queue: (i..planned.len()).step_by(n).collect(),
            at: 0,
            samples: Vec::new(),
            tries: 0,
            rerun_since: None,
        })
        .collect();
    for (i, r) in runners.iter().enumerate() {
        if let Some(k) = r.queue.first() {
            start(&faults[i], &planned[*k]).await?;
        }
    }
    let ticks = plan.episode_ticks();
    let mut done: BTreeMap<usize, (Vec<Vec<String>>, Vec<f32>)> = BTreeMap::new();
    let mut reruns = 0;
    let mut windows = 0;
    let timeout = Duration::from_secs(10);
    while done.len() < planned.len() {
        let Ok(Some((i, d))) = tokio::time::timeout(timeout, rx.recv()).await else {
            return Err(CollectError::Silent {
                seconds: timeout.as_secs(),
            });
        };
        let r = &mut runners[i];
        let Some(&k) = r.queue.get(r.at) else {
            continue;
        };
        let Some(b) = d.bench.filter(|b| b.episode == planned[k].episode.id) else {
            continue;
        };
        if let Some(since) = r.rerun_since {
            // The run before the rerun may still be arriving: wait for the rerun's start.
            if b.tick != 0 {
                if since.elapsed() > RERUN_WAIT {
                    rerun(r, &planned[k], &robots[i], &mut reruns)?;
                    start(&faults[i], &planned[k]).await?;
                }
                continue;
            }
            r.rerun_since = None;
        }
        if b.tick as usize != r.samples.len() {
            // A sample of this episode was lost: run it again from its start (it gives the
            // same samples).
            if b.tick as usize > r.samples.len() {
                rerun(r, &planned[k], &robots[i], &mut reruns)?;
                start(&faults[i], &planned[k]).await?;
            }
            continue;
        }
        r.samples.push(d);
        if r.samples.len() < ticks {
            continue;
        }
        let out = windows_of(plan, &planned[k], &robots[i], &r.samples);
        windows += out.0.len();
        done.insert(k, out);
        r.samples.clear();
        r.tries = 0;
        r.at += 1;
        progress(windows);
        if let Some(&next) = r.queue.get(r.at) {
            start(&faults[i], &planned[next]).await?;
        } else {
            clear(&faults[i]).await?;
        }
    }
    drop(subs);
    let mut c = Collected {
        reruns,
        ..Collected::default()
    };
    for (_, (rows, raw)) in done {
        c.rows.extend(rows);
        c.raw.extend(raw);
    }
    Ok(c)
}

/// Samples queued between the subscribers and the collection: a bounded queue; a sample that
/// finds it full is dropped, and its episode runs again (the same samples).
const QUEUE: usize = 65_536;

/// Every robot's bench drive samples, tagged with the robot's index.
async fn subscribe(
    session: &Session,
    robots: &[String],
) -> Result<
    (
        Vec<zenoh::pubsub::Subscriber<()>>,
        mpsc::Receiver<(usize, DriveState)>,
    ),
    LinkError,
> {
    let (tx, rx) = mpsc::channel::<(usize, DriveState)>(QUEUE);
    let mut subs = Vec::new();
    for (i, r) in robots.iter().enumerate() {
        let tx = tx.clone();
        let key = keys::telemetry(r, Stream::Drive);
        subs.push(
            session
                .declare_subscriber(&key)
                .callback(move |s| {
                    if let Ok(d) = protocol::decode::<DriveState>(&s.payload().to_bytes()) {
                        if d.bench.is_some() {
                            let _ = tx.try_send((i, d));
                        }
                    }
                })
                .await
                .map_err(|e| LinkError::zenoh(format!("declare subscriber {key}"), &e))?,
        );
    }
    Ok((subs, rx))
}

/// Books a rerun of episode `p` on `robot`: its samples so far dropped, the wait for its start.
fn rerun(r: &mut Runner, p: &Planned, robot: &str, reruns: &mut usize) -> Result<(), CollectError> {
    r.tries += 1;
    *reruns += 1;
    if r.tries > MAX_RERUNS {
        return Err(CollectError::Lost {
            episode: p.episode.id,
            robot: robot.to_owned(),
            runs: r.tries,
        });
    }
    r.samples.clear();
    r.rerun_since = Some(std::time::Instant::now());
    Ok(())
}

/// The windows of one finished episode: rows and raw values.
fn windows_of(
    plan: &DrivePlan,
    p: &Planned,
    robot: &str,
    samples: &[DriveState],
) -> (Vec<Vec<String>>, Vec<f32>) {
    let mut rows = Vec::new();
    let mut raw = Vec::new();
    for w in 0..plan.windows_per_episode {
        let from = plan.settle_samples + w * plan.window_samples;
        let window = &samples[from..from + plan.window_samples];
        let values = drive_raw_window(&window.iter());
        let mut row: Vec<String> = drive_raw_features(&values, plan.window_samples)
            .iter()
            .map(|v| format!("{v:.6}"))
            .collect();
        let e = &p.episode;
        row.extend([
            e.id.to_string(),
            w.to_string(),
            robot.to_owned(),
            format!("{:.3}", p.severity),
            e.motor.to_string(),
            format!("{:.3}", e.onset_s),
            format!("{:.3}", e.duty),
            format!("{:.3}", e.speed_m_s),
            format!("{:.1}", p.payload_kg),
            format!("{:.1}", p.slope_deg),
            p.operating.name().to_owned(),
            format!("{:?}", p.fault),
        ]);
        rows.push(row);
        raw.extend(values);
    }
    (rows, raw)
}

async fn start(f: &TypedPublisher<FaultCommand>, p: &Planned) -> Result<(), LinkError> {
    f.put(&FaultCommand {
        header: CommandHeader::now("cloud-analytics"),
        fault: p.fault,
        joint: None,
        severity: p.severity,
        condition: Some(BenchCondition {
            payload_kg: p.payload_kg,
            slope_deg: p.slope_deg,
        }),
        episode: Some(p.episode),
    })
    .await
}

/// Clears the fault and the bench condition; the robot stops (no twist is held).
async fn clear(f: &TypedPublisher<FaultCommand>) -> Result<(), LinkError> {
    f.put(&FaultCommand {
        header: CommandHeader::now("cloud-analytics"),
        fault: DriveFault::F0,
        joint: None,
        severity: 0.0,
        condition: Some(BenchCondition::default()),
        episode: None,
    })
    .await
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

/// The layout of the raw windows, recorded in the metadata.
#[must_use]
pub fn raw_layout(plan: &DrivePlan) -> serde_json::Value {
    serde_json::json!({
        "file": "drive-faults.raw",
        "dtype": "f32 little-endian",
        "shape": ["rows", models::features::DRIVE_MOTORS, models::features::DRIVE_SIGNALS, plan.window_samples],
        "motors": ["front_left", "rear_left", "front_right", "rear_right"],
        "signals": ["current_a", "voltage_v", "wheel_speed_rad_s"],
    })
}

/// Saves the windows as the `drive-faults` data set in `dir` (CSV, raw windows, metadata).
///
/// # Errors
/// When the files cannot be written.
pub fn save(
    dir: &std::path::Path,
    prefix: &str,
    robots: usize,
    plan: &DrivePlan,
    collected: &Collected,
) -> Result<super::Meta, super::DatasetError> {
    let cols = columns();
    let cols: Vec<&str> = cols.iter().map(String::as_str).collect();
    let bytes: Vec<u8> = collected.raw.iter().flat_map(|v| v.to_le_bytes()).collect();
    super::save_with_raw(
        dir,
        "drive-faults",
        &format!("{robots} jackals ({prefix}) through the mesh"),
        serde_json::json!({"plan": plan, "robots": robots, "raw": raw_layout(plan)}),
        &cols,
        &collected.rows,
        Some(&bytes),
    )
}
