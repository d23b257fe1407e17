//! Numeric IK of any serial chain read from a URDF (`kinematics::ik::numeric`) next to
//! TRAC-IK and ikpy on the same URDF, chain, poses and seed configuration, in one run.
//!
//! Per robot (the Franka Panda, 7 joints, and the UR10, 6), 10,000 reachable poses: the FK of
//! uniformly random configurations within the limits (seeded). Every solver starts every pose
//! from the same seed configuration, the middle of the limits (for the UR10 its stretched,
//! singular zero; a second UR10 case starts from its usual home). The peers run in
//! `tests/python/ik_peers.py` under the Python given by `TWINMESH_PEERS_PYTHON` (default
//! `.venv-tests/bin/python3`, with `pytracik` and `ikpy` from `tests/python/requirements.txt`),
//! which reads the poses from a temporary file and prints its answers; every answer, ours and
//! theirs, is checked here by our FK with the same tolerances and limits.
//!
//! `cargo bench -p kinematics --bench ik_any_chain [-- --poses N] [-- --ikpy-poses N]
//! [-- --no-peers]` prints the table; with `TWINMESH_WRITE_RESULTS=1` it also writes
//! `bench-results/ik-any-chain.md` with the machine.

use std::fmt::Write as _;
use std::path::{Path, PathBuf};
use std::time::Instant;

use kinematics::ik::numeric::{Budget, IkOptions, NumericIk};
use kinematics::serial::SerialChain;
use kinematics::Isometry3;
use rand::rngs::StdRng;
use rand::{Rng, SeedableRng};
use serde_json::{json, Value};

/// A solver's answer counts when its tip is within this of the target (our FK), m.
const SUCCESS_POSITION_M: f64 = 1e-4;
/// ... and within this angle, rad.
const SUCCESS_ORIENTATION_RAD: f64 = 1e-3;
/// ... and every joint within its limits, give or take this (rad or m): pytracik holds its
/// limits in single precision, and its answers can pass a limit by its rounding (1.2e-7 rad).
const LIMIT_SLACK: f64 = 1e-6;
/// TRAC-IK's per-pose timeout, s, and its tolerance (per twist component).
const TRAC_IK_TIMEOUT_S: f64 = 0.005;
const TRAC_IK_EPSILON: f64 = 1e-5;

struct Robot {
    /// The name in the table.
    name: &'static str,
    urdf: &'static str,
    base: &'static str,
    tip: &'static str,
    /// The seed configuration (`None`: the middle of the limits).
    seed: Option<&'static [f64]>,
    /// How many poses ikpy solves (`None`: all; `Some(0)`: none).
    ikpy_poses: Option<usize>,
}

/// The UR10's usual home (elbow up, wrist down), away from the stretched singular zero.
const UR10_HOME: [f64; 6] = [
    0.0,
    -std::f64::consts::FRAC_PI_2,
    std::f64::consts::FRAC_PI_2,
    -std::f64::consts::FRAC_PI_2,
    -std::f64::consts::FRAC_PI_2,
    0.0,
];

/// ikpy takes about 15-20 ms a pose: all of the Panda's, the first 1000 of the UR10's
/// (`--ikpy-poses`), none from the UR10's second seed.
const ROBOTS: [Robot; 3] = [
    Robot {
        name: "panda",
        urdf: "robots/panda/urdf/panda.urdf",
        base: "panda_link0",
        tip: "panda_link8",
        seed: None,
        ikpy_poses: None,
    },
    Robot {
        name: "ur10",
        urdf: "robots/ur10/urdf/ur10_robot.urdf",
        base: "world",
        tip: "tool0",
        seed: None,
        ikpy_poses: Some(1000),
    },
    Robot {
        name: "ur10, home seed",
        urdf: "robots/ur10/urdf/ur10_robot.urdf",
        base: "world",
        tip: "tool0",
        seed: Some(&UR10_HOME),
        ikpy_poses: Some(0),
    },
];

/// One solver's record on one robot.
#[derive(Default)]
struct Column {
    times_us: Vec<f64>,
    poses: usize,
    ok: usize,
    no_answer: usize,
    out_of_limits: usize,
    off_target: usize,
    steps: Option<usize>,
    attempts: Option<usize>,
}

impl Column {
    /// Checks one answer with our FK.
    fn check(&mut self, chain: &SerialChain, target: &Isometry3<f64>, answer: Option<&[f64]>) {
        self.poses += 1;
        let Some(q) = answer else {
            self.no_answer += 1;
            return;
        };
        let within = q.len() == chain.dof()
            && q.iter()
                .zip(chain.limits())
                .all(|(v, (lo, hi))| *v >= lo - LIMIT_SLACK && *v <= hi + LIMIT_SLACK);
        if !within {
            self.out_of_limits += 1;
            return;
        }
        let t = chain.fk(q);
        if (t.translation.vector - target.translation.vector).norm() <= SUCCESS_POSITION_M
            && t.rotation.angle_to(&target.rotation) <= SUCCESS_ORIENTATION_RAD
        {
            self.ok += 1;
        } else {
            self.off_target += 1;
        }
    }

    fn row(&mut self, robot: &str, solver: &str) -> String {
        self.times_us.sort_by(f64::total_cmp);
        let q = |p: f64| quantile(&self.times_us, p);
        let per = |v: Option<usize>| {
            v.map_or("-".to_owned(), |v| {
                format!("{:.1}", v as f64 / self.poses.max(1) as f64)
            })
        };
        format!(
            "| {robot} | {solver} | {} | {:.2} % | {:.1} | {:.1} | {:.1} | {:.1} | {} | {} | {} / {} / {} |",
            self.poses,
            100.0 * self.ok as f64 / self.poses.max(1) as f64,
            q(0.5),
            q(0.9),
            q(0.99),
            self.times_us.iter().sum::<f64>() / self.times_us.len().max(1) as f64,
            per(self.steps),
            per(self.attempts),
            self.no_answer,
            self.out_of_limits,
            self.off_target,
        )
    }
}

/// The `p` quantile of sorted values (NaN for none).
fn quantile(sorted: &[f64], p: f64) -> f64 {
    if sorted.is_empty() {
        f64::NAN
    } else {
        sorted[((sorted.len() - 1) as f64 * p).round() as usize]
    }
}

fn root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("..")
}

fn python() -> PathBuf {
    std::env::var_os("TWINMESH_PEERS_PYTHON")
        .map_or_else(|| root().join(".venv-tests/bin/python3"), PathBuf::from)
}

/// `n` reachable poses: the FK of uniformly random configurations within the limits.
fn poses(chain: &SerialChain, n: usize, seed: u64) -> Vec<Isometry3<f64>> {
    let mut rng = StdRng::seed_from_u64(seed);
    (0..n)
        .map(|_| {
            let q: Vec<f64> = chain
                .limits()
                .iter()
                .map(|&(lo, hi)| rng.random_range(lo..=hi))
                .collect();
            chain.fk(&q)
        })
        .collect()
}

/// Ours on every pose from `seed_q`, timed one by one (after a warm-up pass).
fn ours(ik: &NumericIk, targets: &[Isometry3<f64>], seed_q: &[f64]) -> Column {
    for t in targets.iter().take(1000) {
        std::hint::black_box(ik.solve(t, seed_q).ok());
    }
    let mut col = Column {
        steps: Some(0),
        attempts: Some(0),
        ..Column::default()
    };
    for t in targets {
        let start = Instant::now();
        let (r, stats) = ik.solve_with_stats(t, seed_q);
        col.times_us.push(start.elapsed().as_secs_f64() * 1e6);
        col.steps = col.steps.map(|s| s + stats.iterations);
        col.attempts = col.attempts.map(|s| s + stats.attempts);
        col.check(ik.chain(), t, r.ok().as_deref());
    }
    col
}

/// Runs `ik_peers.py` on the poses file and reads its answer.
fn run_peers(doc: &Value) -> Value {
    let input = std::env::temp_dir().join("twinmesh-ik-any-chain-poses.json");
    std::fs::write(&input, doc.to_string()).unwrap_or_else(|e| panic!("{}: {e}", input.display()));
    let py = python();
    let script = root().join("tests/python/ik_peers.py");
    let out = std::process::Command::new(&py)
        .arg(&script)
        .arg(&input)
        .stderr(std::process::Stdio::inherit())
        .output()
        .unwrap_or_else(|e| panic!("{}: {e} (set TWINMESH_PEERS_PYTHON)", py.display()));
    assert!(
        out.status.success(),
        "{} {} failed: {}",
        py.display(),
        script.display(),
        out.status
    );
    serde_json::from_slice(&out.stdout)
        .unwrap_or_else(|e| panic!("{} printed no JSON: {e}", script.display()))
}

/// A peer's answers checked by our FK.
fn peer_column(chain: &SerialChain, targets: &[Isometry3<f64>], answer: &Value) -> Column {
    let mut col = Column::default();
    let qs = answer["q"].as_array().cloned().unwrap_or_default();
    let times = answer["time_us"].as_array().cloned().unwrap_or_default();
    for ((q, t), target) in qs.iter().zip(&times).zip(targets) {
        col.times_us.push(t.as_f64().unwrap_or(f64::NAN));
        let q: Option<Vec<f64>> = q
            .as_array()
            .map(|a| a.iter().map(|v| v.as_f64().unwrap_or(f64::NAN)).collect());
        col.check(chain, target, q.as_deref());
    }
    col
}

fn arg(args: &[String], name: &str) -> Option<usize> {
    args.iter()
        .position(|a| a == name)
        .and_then(|i| args.get(i + 1))
        .and_then(|v| v.parse().ok())
}

/// One robot of the run: its chain, poses and seed configuration.
struct Case {
    robot: &'static Robot,
    chain: SerialChain,
    targets: Vec<Isometry3<f64>>,
    seed_q: Vec<f64>,
}

impl Case {
    fn load(k: usize, robot: &'static Robot, n: usize) -> Self {
        let path = root().join(robot.urdf);
        let text =
            std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
        let chain = SerialChain::from_urdf_str(&text, robot.base, robot.tip)
            .unwrap_or_else(|e| panic!("{e}"));
        // The UR10's two cases share their poses.
        let targets = poses(&chain, n, 36 + k.min(1) as u64);
        let seed_q = robot.seed.map_or_else(
            || {
                chain
                    .limits()
                    .iter()
                    .map(|&(lo, hi)| 0.5 * (lo + hi))
                    .collect()
            },
            <[f64]>::to_vec,
        );
        Self {
            robot,
            chain,
            targets,
            seed_q,
        }
    }

    /// The robot's entry of the poses file.
    fn document(&self, ikpy_poses: Option<usize>) -> Value {
        let path = root().join(self.robot.urdf);
        json!({
            "name": self.robot.name,
            "urdf": path.canonicalize().unwrap_or(path),
            "base": self.robot.base,
            "tip": self.robot.tip,
            "joints": self.chain.joint_names(),
            "lower": self.chain.limits().iter().map(|l| l.0).collect::<Vec<_>>(),
            "upper": self.chain.limits().iter().map(|l| l.1).collect::<Vec<_>>(),
            "seed": self.seed_q,
            "poses": self.targets.iter().map(|t| {
                let p = t.translation.vector;
                let q = t.rotation.coords;
                [p.x, p.y, p.z, q.x, q.y, q.z, q.w]
            }).collect::<Vec<_>>(),
            "ikpy_poses": ikpy_poses,
        })
    }

    /// Our two rows and the robot's note.
    fn ours(&self, best_of: usize, rows: &mut Vec<String>, notes: &mut Vec<String>) {
        let name = self.robot.name;
        eprintln!("{name}: ours on {} poses", self.targets.len());
        let first = NumericIk::new(self.chain.clone());
        let best = NumericIk::new(self.chain.clone()).with_options(IkOptions {
            budget: Budget {
                solutions: best_of,
                ..Budget::default()
            },
            ..IkOptions::default()
        });
        rows.push(
            ours(&first, &self.targets, &self.seed_q)
                .row(name, "ours: `solve`, default budget (first solution)"),
        );
        rows.push(ours(&best, &self.targets, &self.seed_q).row(
            name,
            &format!("ours: `solve`, best of {best_of} distinct solutions by seed 000's criterion"),
        ));
        notes.push(format!(
            "- {name}: {} joints from `{}` to `{}` of `{}`, family {:?}; seed configuration {:?}.",
            self.chain.dof(),
            self.robot.base,
            self.robot.tip,
            self.robot.urdf,
            self.chain.family(),
            self.seed_q
                .iter()
                .map(|v| (v * 1e4).round() / 1e4)
                .collect::<Vec<_>>()
        ));
    }
}

/// The peers' rows and notes; returns the Python packages' line for the machine section.
fn peers(
    cases: &[Case],
    ikpy_ur10: usize,
    rows: &mut Vec<String>,
    notes: &mut Vec<String>,
) -> String {
    let doc = json!({
        "robots": cases
            .iter()
            .map(|c| c.document(c.robot.ikpy_poses.map(|k| if k == 0 { 0 } else { ikpy_ur10 }.min(c.targets.len()))))
            .collect::<Vec<_>>(),
        "trac_ik": {"timeout_s": TRAC_IK_TIMEOUT_S, "epsilon": TRAC_IK_EPSILON, "solver_type": "Speed"},
    });
    let answer = run_peers(&doc);
    let v = &answer["versions"];
    let version = |k: &str| v[k].as_str().unwrap_or("?").to_owned();
    for c in cases {
        let a = &answer["robots"][c.robot.name];
        rows.push(peer_column(&c.chain, &c.targets, &a["trac_ik"]).row(
            c.robot.name,
            &format!(
                "TRAC-IK {} (`Speed`, {} ms timeout, epsilon {TRAC_IK_EPSILON:e})",
                version("pytracik"),
                TRAC_IK_TIMEOUT_S * 1e3,
            ),
        ));
        if c.robot.ikpy_poses != Some(0) {
            rows.push(peer_column(&c.chain, &c.targets, &a["ikpy"]).row(
                c.robot.name,
                &format!("ikpy {} (SciPy least squares)", version("ikpy")),
            ));
        }
        notes.push(format!(
            "- {}: the limits pytracik read from the URDF (replaced by the URDF's before solving): lower {}, upper {}.",
            c.robot.name, a["trac_ik"]["limits_read"][0], a["trac_ik"]["limits_read"][1]
        ));
    }
    format!(
        "- python: {}, pytracik {}, ikpy {}, numpy {}, scipy {}",
        version("python"),
        version("pytracik"),
        version("ikpy"),
        version("numpy"),
        version("scipy"),
    )
}

fn main() {
    let args: Vec<String> = std::env::args().collect();
    let n = arg(&args, "--poses").unwrap_or(10_000);
    let ikpy_ur10 = arg(&args, "--ikpy-poses").unwrap_or(1000);
    let with_peers = !args.iter().any(|a| a == "--no-peers");
    let best_of = 4;
    let cases: Vec<Case> = ROBOTS
        .iter()
        .enumerate()
        .map(|(k, r)| Case::load(k, r, n))
        .collect();
    let machine = meshlink::machine::describe().join("\n");
    let (mut rows, mut notes) = (Vec::new(), Vec::new());
    for c in &cases {
        c.ours(best_of, &mut rows, &mut notes);
    }
    let python = if with_peers {
        peers(&cases, ikpy_ur10, &mut rows, &mut notes)
    } else {
        "- python peers: not run (--no-peers)".to_owned()
    };
    let load_end = std::fs::read_to_string("/proc/loadavg").map_or_else(
        |_| "unknown".into(),
        |s| s.split_whitespace().take(3).collect::<Vec<_>>().join(" "),
    );
    let mut md = String::new();
    let _ = writeln!(md, "# cargo bench -p kinematics --bench ik_any_chain\n");
    let _ = writeln!(
        md,
        "Machine:\n\n{machine}\n- load average at the end: {load_end}\n{python}"
    );
    let _ = writeln!(
        md,
        "\n{n} poses per robot: the FK of uniformly random configurations within the limits (seeded), every solver starting every pose from the same seed configuration (below the table). A success is an answer within the limits (give or take {LIMIT_SLACK:e}: pytracik holds its limits in single precision, and its answers can pass a limit by that rounding, 1.2e-7 rad) whose tip, by our FK, is within {SUCCESS_POSITION_M:e} m and {SUCCESS_ORIENTATION_RAD:e} rad of the target; ours solves to 1e-5 m and 1e-4 rad, TRAC-IK to {TRAC_IK_EPSILON:e} per twist component, ikpy to SciPy's defaults. Times are wall-clock per pose: ours in Rust around `solve`, one thread; TRAC-IK around the `pytracik.ik` call (C++; its KDL and SQP solvers race in two threads on the two cores); ikpy around `inverse_kinematics` (Python and SciPy). TRAC-IK's budget is wall-clock, so its successes move with the load on the shared cores from run to run; ours and ikpy's are deterministic. Steps: FK-and-Jacobian evaluations per pose; descents: our starts per pose (the first from the seed configuration, then seeded random restarts).\n\n| robot | solver | poses | success | median us | p90 us | p99 us | mean us | steps | descents | no answer / out of limits / off target |\n|---|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|"
    );
    for r in &rows {
        let _ = writeln!(md, "{r}");
    }
    let _ = writeln!(md, "\n{}", notes.join("\n"));
    let _ = writeln!(md, "\n{DESIGN}");
    println!("\n{md}");
    if std::env::var_os("TWINMESH_WRITE_RESULTS").is_some_and(|v| v == "1") {
        let out = root().join("bench-results/ik-any-chain.md");
        std::fs::write(&out, &md).unwrap_or_else(|e| panic!("writing {}: {e}", out.display()));
        println!("results written to {}", out.display());
    }
}

/// How the solver's constants were chosen: steps and descents per pose are deterministic
/// (the same on any machine), so they compare variants without the shared cores' noise.
const DESIGN: &str = "## How the solver was chosen\n\nMeasured during development on the same 10,000 Panda poses from the same seed configuration (steps and descents per pose are deterministic, unlike times on two shared cores; successes of 10,000):\n\n| variant | steps | descents | successes |\n|---|---:|---:|---:|\n| Sugihara's damping, `lambda = E + 1e-6` | 39.6 | 2.74 | 9991 |\n| `lambda = 0.5 E + 1e-6` | 31.2 | 2.42 | 9993 |\n| `lambda = 0.02 E + 1e-6` (kept) | 24.2 | 2.22 | 9996 |\n| `lambda = 0.005 E + 1e-6` | 26.4 | 2.32 | 9997 |\n| `lambda = 1e-6` (undamped) | 46.9 | 4.49 | 9990 |\n| `lambda = 0.02 E + 1e-4` / `0.5 E + 1e-3` | 27.7 / 49.8 | 2.40 / 3.24 | 9989 / 9940 |\n| monotone LM: steps that raise the error rejected, damping x2 to x10 | 30.1-34.3 | 2.82-2.94 | 9990-9991 |\n| steps capped at 0.3 rad / 1 rad | 34.5 / 24.4 | 2.46 / 2.22 | 9994 / 9997 |\n| null-space pull to mid-range, gain 0.05 / 0.2 | 32.7 / 58.0 | 3.18 / 4.25 | 9991 / 9901 |\n| restarts seeded by the options alone (every pose the same restarts) | 24.2 | 2.22 | 9996 |\n| restarts seeded by the options mixed with the target (kept) | 23.9 | 2.14 | 9996 |\n| stall after 4 / 6 (kept) / 8 steps without halving the error | 21.1 / 23.9 / 26.9 | 2.46 / 2.14 / 2.03 | 9992 / 9996 / 9996 |\n\nnalgebra's generic Cholesky and solve of the 6 x 6 system took about 215 ns here; written out, the mean iteration went from about 0.65 to 0.57 us (single runs on the shared cores), about half of which is the FK and Jacobian pass (250-290 ns for 7 joints, one `sin_cos` each).";
