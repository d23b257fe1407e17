//! Planning benchmark, one run: our `RRTConnect` (alone and with post-processing, on the exact
//! world and on the sphere lanes) next to the `rrt` crate's `dual_rrt_connect` on the seed 002
//! scenario (12 sequential trials, 20 seeds each) and random free pairs per arm; one
//! configuration's check three ways; the wiring task's IK per segment; and ours next to OMPL
//! and roboplan (`side_by_side.rs`) on the same shapes, cells and problems. The arms are the
//! built-in seed arms and the Franka Panda, a model folder (`robots/panda`: example-robot-data's
//! URDF and meshes) loaded and registered as a kind when the bench starts.
//!
//! `cargo bench -p planning [-- --pairs N]` prints a table and writes
//! `bench-results/planning.md` with the machine. The `rrt` crate checks only the nodes it
//! adds, not the edges between them; its paths are therefore re-checked with our edge check
//! at the same resolution, and a path that crosses an obstacle counts as a failure.

mod side_by_side;

use std::cell::RefCell;
use std::fmt::Write as _;
use std::time::{Duration, Instant};

use planning::collision::CollisionWorld;
use planning::plan::{plan, Goal};
use planning::rrt::{edge_free, rrt_connect, RrtOptions};
use planning::spheres::{SphereParams, SphereWorld};
use protocol::RobotKind;
use rand::rngs::StdRng;
use rand::{Rng, SeedableRng};

struct Stats {
    times_ms: Vec<f64>,
    ok: usize,
    n: usize,
}

impl Stats {
    fn new() -> Self {
        Self {
            times_ms: Vec::new(),
            ok: 0,
            n: 0,
        }
    }
    fn row(&mut self) -> String {
        self.times_ms.sort_by(f64::total_cmp);
        let q = |p: f64| quantile(&self.times_ms, p);
        format!(
            "{:.3} | {:.3} | {:.3} | {}/{} ({:.1} %)",
            q(0.5),
            q(0.95),
            q(1.0),
            self.ok,
            self.n,
            100.0 * self.ok as f64 / self.n.max(1) as f64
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

fn world(kind: RobotKind) -> CollisionWorld {
    CollisionWorld::in_default_cell(kind).unwrap_or_else(|e| panic!("{e}"))
}

fn spheres(w: &CollisionWorld) -> SphereWorld {
    SphereWorld::new(w.clone(), SphereParams::default()).unwrap_or_else(|e| panic!("{e}"))
}

fn limits(kind: RobotKind) -> Vec<(f64, f64)> {
    kind.description().limits()
}

/// The Panda's model folder (`robots/panda`), loaded and registered: a kind of this process.
fn panda() -> RobotKind {
    let folder = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../robots/panda");
    let model =
        robot_models::load_folder(&folder).unwrap_or_else(|e| panic!("{}: {e}", folder.display()));
    RobotKind::register(model).unwrap_or_else(|e| panic!("{}: {e}", folder.display()))
}

const PLANNERS: usize = 5;

/// Runs every planner on one problem and records them.
fn run_problem(
    w: &CollisionWorld,
    fast: &SphereWorld,
    kind: RobotKind,
    start: &[f64],
    goal: &[f64],
    seed: u64,
    s: &mut [Stats; PLANNERS],
) {
    let lim = limits(kind);
    let o = RrtOptions {
        seed,
        time_budget: Duration::from_secs(5),
        ..RrtOptions::default()
    };
    let mut record = |i: usize, t: Instant, ok: bool| {
        s[i].times_ms.push(t.elapsed().as_secs_f64() * 1e3);
        s[i].n += 1;
        s[i].ok += usize::from(ok);
    };
    let goal_j = Goal::Joints(goal.to_vec());
    let t = Instant::now();
    let r = rrt_connect(w, &lim, start, goal, &o);
    record(0, t, r.is_ok());
    let t = Instant::now();
    let r = plan(w, kind, start, &goal_j, &o);
    record(1, t, r.is_ok());
    let t = Instant::now();
    let r = rrt_connect(fast, &lim, start, goal, &o);
    record(2, t, r.is_ok());
    let t = Instant::now();
    let r = plan(fast, kind, start, &goal_j, &o);
    record(3, t, r.is_ok());
    // The rrt crate, with the same collision function and step.
    let rng = RefCell::new(StdRng::seed_from_u64(seed));
    let t = Instant::now();
    let r = rrt::dual_rrt_connect(
        start,
        goal,
        |q: &[f64]| w.check(q).is_none(),
        || {
            lim.iter()
                .map(|&(lo, hi)| rng.borrow_mut().random_range(lo..hi))
                .collect()
        },
        o.max_step,
        o.max_iterations,
    );
    let elapsed = t;
    let valid = r.is_ok_and(|p| {
        p.windows(2)
            .all(|e| edge_free(w, &e[0], &e[1], o.edge_resolution))
    });
    record(4, elapsed, valid);
}

/// One collision check per configuration, three ways, on the same seeded configurations.
fn checks(md: &mut String, panda: RobotKind) {
    const N: usize = 20_000;
    let _ = writeln!(
        md,
        "\n## One configuration's collision check\n\n{N} seeded random configurations per arm (how many collide under the exact check is in each arm's last row; the Panda in the open scene, so its own links only), ns per check.\n\n| arm | check | median ns | mean ns | same answer as exact |\n|---|---|---:|---:|---:|"
    );
    for kind in [
        RobotKind::Jetcobot,
        RobotKind::Wiring7,
        RobotKind::Ur5,
        panda,
    ] {
        let w = world(kind);
        let spheres = spheres(&w);
        let lim = limits(kind);
        let mut rng = StdRng::seed_from_u64(5);
        let qs: Vec<Vec<f64>> = (0..N)
            .map(|_| {
                lim.iter()
                    .map(|&(lo, hi)| rng.random_range(lo..hi))
                    .collect()
            })
            .collect();
        let exact: Vec<bool> = qs.iter().map(|q| w.check(q).is_some()).collect();
        let colliding = exact.iter().filter(|&&e| e).count();
        let mut time = |name: &str, f: &dyn Fn(&[f64]) -> bool| {
            let mut ns = Vec::with_capacity(N);
            let mut same = 0;
            for (q, e) in qs.iter().zip(&exact) {
                let t = Instant::now();
                let hit = std::hint::black_box(f(q));
                ns.push(t.elapsed().as_nanos() as f64);
                same += usize::from(hit == *e);
            }
            let mean = ns.iter().sum::<f64>() / N as f64;
            ns.sort_by(f64::total_cmp);
            let _ = writeln!(
                md,
                "| {kind} | {name} | {:.0} | {mean:.0} | {same}/{N} |",
                ns[N / 2]
            );
        };
        time(
            "exact: `CollisionWorld::check` (AABB broad phase, parry)",
            &|q| w.check(q).is_some(),
        );
        time(
            "sphere lanes only: `SphereWorld::collides_conservative`",
            &|q| spheres.collides_conservative(q),
        );
        let before = spheres.stats();
        time(
            "sphere lanes, parry for the undecided: `SphereWorld::collides`",
            &|q| spheres.collides(q),
        );
        let after = spheres.stats();
        let _ = writeln!(
            md,
            "| {kind} | (colliding: {colliding} of {N}; undecided by the spheres: {} of {N}) | | | |",
            after.exact - before.exact
        );
    }
}

/// Ours on the exact world and on the sphere lanes, and the `rrt` crate, on the seed 002
/// trials and random free pairs.
fn ours_and_rrt(md: &mut String, pairs: usize, panda: RobotKind) {
    let _ = writeln!(
        *md,
        "| problem set | planner | median ms | p95 ms | max ms | success |"
    );
    let _ = writeln!(*md, "|---|---|---:|---:|---:|---:|");
    let names = [
        "ours: RRTConnect, exact parry check",
        "ours: RRTConnect + post-processing, exact parry check",
        "ours: RRTConnect, sphere lanes",
        "ours: RRTConnect + post-processing + exact re-check, sphere lanes",
        "rrt crate: dual_rrt_connect, exact parry check",
    ];

    // The seed 002 scenario: 12 sequential trials, 20 seeds each.
    let exp: serde_json::Value =
        serde_json::from_str(include_str!("../../../deploy/experiments/jetcobot-12.json"))
            .unwrap_or_default();
    let w = world(RobotKind::Jetcobot);
    let fast = spheres(&w);
    let mut s: [Stats; PLANNERS] = std::array::from_fn(|_| Stats::new());
    let to_vec = |v: &serde_json::Value| -> Vec<f64> {
        v.as_array()
            .map(|a| a.iter().filter_map(serde_json::Value::as_f64).collect())
            .unwrap_or_default()
    };
    for seed in 1..=20 {
        let mut start = to_vec(&exp["start"]);
        for t in exp["trials"].as_array().into_iter().flatten() {
            let goal = to_vec(&t["goal_joints"]);
            run_problem(&w, &fast, RobotKind::Jetcobot, &start, &goal, seed, &mut s);
            start = goal;
        }
    }
    for (name, st) in names.iter().zip(s.iter_mut()) {
        let _ = writeln!(
            md,
            "| jetcobot-12 (12 trials x 20 seeds) | {name} | {} |",
            st.row()
        );
    }

    // Random collision-free pairs per arm (the Panda in the open scene: self-collision only).
    for kind in [
        RobotKind::Jetcobot,
        RobotKind::Wiring7,
        RobotKind::Ur5,
        panda,
    ] {
        let w = world(kind);
        let fast = spheres(&w);
        let lim = limits(kind);
        let mut rng = StdRng::seed_from_u64(77);
        let mut s: [Stats; PLANNERS] = std::array::from_fn(|_| Stats::new());
        let mut done = 0;
        while done < pairs {
            let a: Vec<f64> = lim
                .iter()
                .map(|&(lo, hi)| rng.random_range(lo..hi))
                .collect();
            let b: Vec<f64> = lim
                .iter()
                .map(|&(lo, hi)| rng.random_range(lo..hi))
                .collect();
            if w.check(&a).is_some() || w.check(&b).is_some() {
                continue;
            }
            run_problem(&w, &fast, kind, &a, &b, done as u64 + 1, &mut s);
            done += 1;
            if done % 100 == 0 {
                eprintln!("{kind}: {done}/{pairs} pairs");
            }
        }
        let cell = if kind == panda {
            " (open scene, self-collision only)"
        } else {
            ""
        };
        for (name, st) in names.iter().zip(s.iter_mut()) {
            let _ = writeln!(
                md,
                "| {kind}{cell}: {pairs} random free pairs | {name} | {} |",
                st.row()
            );
        }
    }
    let _ = writeln!(
        *md,
        "\nStep 0.5 and 20,000 iterations for every planner. Ours runs on the exact world \
         (`CollisionWorld::check`) and on its sphere lanes (`SphereWorld`: the same answers, most \
         without parry), checking every edge at 0.02; the post-processed rows include the \
         jerk-limited timing and the exact re-check of the timed trajectory. The rrt crate uses \
         the exact check on its nodes only (its paths are re-checked here at 0.02 and count as \
         failures when they cross an obstacle). The seed arms stand in their default cells, the \
         Panda (its vendor URDF, every mesh as its convex hull) in the open scene."
    );
}

/// The wiring task's IK per segment of the example blueprint: the coordinated rail by the
/// warm-started search (the default) and by the window scan it replaced, and the seed's
/// per-point rail optimum by ours and by the optimiser as first written, in one run.
fn wiring_ik(md: &mut String) {
    use planning::wiring::ik::{solve_path_with, Policy, Search};
    let bp = planning::wiring::blueprint::parse(include_str!(
        "../../../deploy/blueprints/harness-a.toml"
    ))
    .unwrap_or_else(|e| panic!("{e}"));
    let _ = writeln!(
        md,
        "\n## The wiring task's IK per segment\n\nThe example blueprint's segments, solved from the end of the previous one; median of 5 runs per row. The `before` rows are the rail searches as first written (the window scan with the seed's choice at every rail; `kinematics::ik::wiring7::solve_reference`: a 20 mm scan, golden section from the best sample, every candidate's Jacobian by SVD). They run on today's closed form and candidate choice, which are faster than then, so they understate the gain: on 2026-12-16 the same rows took 934/1074/1317 ms (coordinated) and 465/402/651 ms (per point).\n\n| segment | points | rail search | IK ms per segment | interruptions | arm joint displacement rad | rail displacement m |\n|---|---:|---|---:|---:|---:|---:|"
    );
    let mut q = RobotKind::Wiring7.description().home();
    for seg in &bp.segments {
        let path = planning::wiring::path::segment_path(&bp, seg).unwrap_or_else(|e| panic!("{e}"));
        let mut last = None;
        for (name, policy, search) in [
            (
                "coordinated, warm-started (ours)",
                Policy::Coordinated,
                Search::Warm,
            ),
            (
                "coordinated, window scan (before)",
                Policy::Coordinated,
                Search::Scan,
            ),
            (
                "the seed's optimum per point (ours)",
                Policy::PerPoint,
                Search::Warm,
            ),
            (
                "the seed's optimum per point, as first written (before)",
                Policy::PerPoint,
                Search::Scan,
            ),
        ] {
            let mut runs: Vec<_> = (0..5)
                .map(|_| solve_path_with(&path, &q, policy, search))
                .collect();
            runs.sort_by(|a, b| a.solve_ms.total_cmp(&b.solve_ms));
            let r = &runs[2];
            let _ = writeln!(
                md,
                "| {} | {} | {name} | {:.1} | {} | {:.3} | {:.4} |",
                seg.id,
                path.points.len(),
                r.solve_ms,
                r.interruptions,
                r.arm_displacement_rad,
                r.rail_displacement_m
            );
            if policy == Policy::Coordinated && search == Search::Warm {
                last = r.q.last().cloned().flatten();
            }
        }
        if let Some(l) = last {
            q = l;
        }
    }
}

fn main() {
    let args: Vec<String> = std::env::args().collect();
    let pairs = args
        .iter()
        .position(|a| a == "--pairs")
        .and_then(|i| args.get(i + 1))
        .and_then(|v| v.parse().ok())
        .unwrap_or(1000usize);
    let panda = panda();
    let mut md = String::new();
    let _ = writeln!(md, "# cargo bench -p planning\n");
    let _ = writeln!(
        md,
        "Machine:\n\n{}\n",
        meshlink::machine::describe().join("\n")
    );
    // `--section <name>` runs one table only (ours, checks, wiring-ik, peers) and writes no
    // results file: for measuring while working.
    let section = args
        .iter()
        .position(|a| a == "--section")
        .and_then(|i| args.get(i + 1))
        .map(String::as_str);
    let run = |name: &str| section.is_none_or(|s| s == name);
    if run("ours") {
        ours_and_rrt(&mut md, pairs, panda);
    }
    if run("checks") {
        checks(&mut md, panda);
    }
    if run("wiring-ik") {
        wiring_ik(&mut md);
    }
    if run("peers") {
        side_by_side::run(&mut md, pairs, panda);
    }
    println!("\n{md}");
    if section.is_none() && args.iter().any(|a| a == "--bench") {
        let out =
            std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../bench-results/planning.md");
        std::fs::write(&out, &md).unwrap_or_else(|e| panic!("writing {}: {e}", out.display()));
        println!("results written to {}", out.display());
    }
}
