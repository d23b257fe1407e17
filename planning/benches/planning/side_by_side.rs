//! Ours next to OMPL's `RRTConnect` with a coal collision check and roboplan's RRT (C++,
//! Pinocchio and coal) on the same robots, shapes, cells and start/goal pairs, in one run: the
//! seed arms, and the Franka Panda from its vendor folder (`robots/panda`, registered by
//! `main`) standing in the open scene and at a table of this file's.
//!
//! The peers run in `tests/python/planning_peers.py` under the Python given by
//! `TWINMESH_PEERS_PYTHON` (default `.venv-tests/bin/python3`, which `test.sh` makes with
//! `ompl`, `pin` and `roboplan`). Every path is checked by the other side's collision check:
//! ours, sampled along the timed spline, by coal; the peers', along their straight edges, by
//! our exact parry world. The peers get the robot's shapes from the problem
//! (`planning::peers::problem`), never from the URDF's collision meshes, so the Panda's vendor
//! URDF needs no package path.

use std::fmt::Write as _;
use std::path::{Path, PathBuf};
use std::time::{Duration, Instant};

use nalgebra::Isometry3;
use planning::collision::CollisionWorld;
use planning::plan::{plan, Goal};
use planning::rrt::{edge_free, rrt_connect, RrtOptions};
use planning::scene::{Placed, ShapeDoc};
use planning::spheres::{SphereParams, SphereWorld};
use protocol::RobotKind;
use rand::rngs::StdRng;
use rand::{Rng, SeedableRng};
use serde_json::Value;

use planning::peers::SAMPLE_RESOLUTION;

/// OMPL simplifies the paths of the first this many problems of a set only.
const SIMPLIFY_FIRST: usize = 100;

/// One set of problems in one cell.
struct Set {
    name: String,
    kind: RobotKind,
    scene: Vec<Placed>,
    problems: Vec<(Vec<f64>, Vec<f64>)>,
}

#[derive(Default)]
struct Column {
    times_ms: Vec<f64>,
    lengths: Vec<f64>,
    solved: usize,
    n: usize,
    /// Paths in collision under the other side's check, of those checked.
    bad: usize,
}

impl Column {
    fn row(&mut self, set: &str, planner: &str) -> String {
        self.times_ms.sort_by(f64::total_cmp);
        let q = |p: f64| super::quantile(&self.times_ms, p);
        let mean_len = if self.lengths.is_empty() {
            "-".to_owned()
        } else {
            format!(
                "{:.2}",
                self.lengths.iter().sum::<f64>() / self.lengths.len() as f64
            )
        };
        format!(
            "| {set} | {planner} | {}/{} | {:.3} | {:.3} | {:.3} | {} | {} |",
            self.solved,
            self.n,
            q(0.5),
            q(0.95),
            q(1.0),
            mean_len,
            self.bad
        )
    }
}

fn python() -> PathBuf {
    std::env::var_os("TWINMESH_PEERS_PYTHON").map_or_else(
        || Path::new(env!("CARGO_MANIFEST_DIR")).join("../.venv-tests/bin/python3"),
        PathBuf::from,
    )
}

/// The posts and shelves of a harder cell per arm, added to its default cell.
fn cluttered(kind: RobotKind) -> Vec<Placed> {
    let mut s = planning::scene::default_placed(kind).unwrap_or_else(|e| panic!("{e}"));
    let boxed = |name: &str, size: [f64; 3], at: [f64; 3]| Placed {
        name: name.to_owned(),
        shape: ShapeDoc::Box { size_m: size },
        pose: Isometry3::translation(at[0], at[1], at[2]),
    };
    match kind {
        RobotKind::Jetcobot => {
            for (i, (x, y)) in [(0.2, 0.2), (0.2, -0.2), (-0.2, 0.2), (-0.2, -0.2)]
                .iter()
                .enumerate()
            {
                s.push(boxed(
                    &format!("post-{i}"),
                    [0.03, 0.03, 0.4],
                    [*x, *y, 0.2],
                ));
            }
            s.push(boxed("shelf", [0.12, 0.3, 0.01], [0.2, -0.02, 0.16]));
            s.push(boxed("roof", [0.43, 0.43, 0.01], [0.0, 0.0, 0.42]));
        }
        RobotKind::Ur5 => {
            for (i, (x, y)) in [(0.6, 0.6), (0.6, -0.6), (-0.6, 0.6), (-0.6, -0.6)]
                .iter()
                .enumerate()
            {
                s.push(boxed(
                    &format!("post-{i}"),
                    [0.06, 0.06, 1.2],
                    [*x, *y, 0.6],
                ));
            }
            s.push(boxed("shelf-low", [0.3, 0.8, 0.02], [0.55, -0.1, 0.45]));
            s.push(boxed("shelf-high", [0.3, 0.8, 0.02], [0.55, -0.1, 0.85]));
        }
        _ => {
            for (i, y) in [0.8, 1.6, 2.4, 3.2].iter().enumerate() {
                s.push(boxed(
                    &format!("tray-{i}"),
                    [0.05, 0.05, 0.35],
                    [0.38, *y, 0.125],
                ));
            }
            s.push(boxed("bar", [0.04, 4.4, 0.04], [0.6, 2.2, 0.55]));
        }
    }
    s
}

/// The Panda at a table of this bench's own: its base on a 1.2 m x 1.2 m top (z = 0, the base
/// link never checked against the cell, as every fixed link), a 25 cm crate on the table in
/// front of it and a 40 cm box to its left, so that there is something to avoid besides
/// itself.
fn panda_table() -> Vec<Placed> {
    let boxed = |name: &str, size: [f64; 3], at: [f64; 3]| Placed {
        name: name.to_owned(),
        shape: ShapeDoc::Box { size_m: size },
        pose: Isometry3::translation(at[0], at[1], at[2]),
    };
    vec![
        boxed("table", [1.2, 1.2, 0.04], [0.3, 0.0, -0.02]),
        boxed("crate", [0.25, 0.25, 0.25], [0.5, 0.0, 0.125]),
        boxed("box", [0.2, 0.2, 0.4], [0.1, 0.45, 0.2]),
    ]
}

fn random_free(
    w: &CollisionWorld,
    kind: RobotKind,
    n: usize,
    seed: u64,
) -> Vec<(Vec<f64>, Vec<f64>)> {
    let lim = kind.description().limits();
    let mut rng = StdRng::seed_from_u64(seed);
    let mut sample = || -> Vec<f64> {
        lim.iter()
            .map(|&(lo, hi)| rng.random_range(lo..hi))
            .collect()
    };
    let mut out = Vec::with_capacity(n);
    let mut tries = 0usize;
    while out.len() < n {
        let (a, b) = (sample(), sample());
        if w.check(&a).is_none() && w.check(&b).is_none() {
            out.push((a, b));
        }
        tries += 1;
        assert!(
            tries < 1000 * n.max(1),
            "{kind}: {} free pairs of {tries} drawn: the cell leaves no room",
            out.len()
        );
    }
    out
}

/// The sets: the seed 002 trials, random free pairs per arm, a cluttered cell per arm, and the
/// Panda's random free pairs in the open scene (self-collision only) and at its table.
fn sets(pairs: usize, panda: RobotKind) -> Vec<Set> {
    let exp: Value =
        serde_json::from_str(include_str!("../../../deploy/experiments/jetcobot-12.json"))
            .unwrap_or_default();
    let to_vec = |v: &Value| -> Vec<f64> {
        v.as_array()
            .map(|a| a.iter().filter_map(Value::as_f64).collect())
            .unwrap_or_default()
    };
    let mut trials = Vec::new();
    let mut start = to_vec(&exp["start"]);
    for t in exp["trials"].as_array().into_iter().flatten() {
        let goal = to_vec(&t["goal_joints"]);
        trials.push((start.clone(), goal.clone()));
        start = goal;
    }
    let jet = RobotKind::Jetcobot;
    let mut out = vec![Set {
        name: "jetcobot-12 (12 trials x 20 seeds)".into(),
        kind: jet,
        scene: planning::scene::default_placed(jet).unwrap_or_else(|e| panic!("{e}")),
        problems: (0..20).flat_map(|_| trials.clone()).collect(),
    }];
    for kind in [RobotKind::Jetcobot, RobotKind::Ur5, RobotKind::Wiring7] {
        let scene = planning::scene::default_placed(kind).unwrap_or_else(|e| panic!("{e}"));
        let w = CollisionWorld::new(kind, &scene).unwrap_or_else(|e| panic!("{e}"));
        out.push(Set {
            name: format!("{kind}: {pairs} random free pairs"),
            kind,
            problems: random_free(&w, kind, pairs, 77),
            scene,
        });
    }
    for kind in [RobotKind::Jetcobot, RobotKind::Ur5, RobotKind::Wiring7] {
        let scene = cluttered(kind);
        let w = CollisionWorld::new(kind, &scene).unwrap_or_else(|e| panic!("{e}"));
        let n = (pairs / 5).max(10);
        out.push(Set {
            name: format!("{kind} cluttered cell: {n} random free pairs"),
            kind,
            problems: random_free(&w, kind, n, 78),
            scene,
        });
    }
    let scene = planning::scene::default_placed(panda).unwrap_or_else(|e| panic!("{e}"));
    let w = CollisionWorld::new(panda, &scene).unwrap_or_else(|e| panic!("{e}"));
    out.push(Set {
        name: format!("{panda} (vendor URDF and meshes), open scene: {pairs} random free pairs"),
        kind: panda,
        problems: random_free(&w, panda, pairs, 77),
        scene,
    });
    let scene = panda_table();
    let w = CollisionWorld::new(panda, &scene).unwrap_or_else(|e| panic!("{e}"));
    let n = (pairs / 5).max(10);
    out.push(Set {
        name: format!("{panda} at a table: {n} random free pairs"),
        kind: panda,
        problems: random_free(&w, panda, n, 78),
        scene,
    });
    out
}

/// A peer's answer to one problem.
struct PeerRun {
    ok: bool,
    time_ms: f64,
    /// The answered path (OMPL: simplified).
    path: Vec<Vec<f64>>,
    /// OMPL: the path before simplification, and the simplification's time.
    raw: Vec<Vec<f64>>,
    simplify_ms: Option<f64>,
}

fn peer_runs(answer: &Value, name: &str) -> Vec<PeerRun> {
    answer[name]
        .as_array()
        .into_iter()
        .flatten()
        .map(|r| {
            let path = |k: &str| -> Vec<Vec<f64>> {
                serde_json::from_value(r[k].clone()).unwrap_or_default()
            };
            PeerRun {
                ok: r["ok"].as_bool().unwrap_or(false),
                time_ms: r["time_ms"].as_f64().unwrap_or(f64::NAN),
                path: path("path"),
                raw: path("raw"),
                simplify_ms: r["simplify_ms"].as_f64(),
            }
        })
        .collect()
}

/// Ours on every problem of a set: the search alone (column 0) and the whole pipeline
/// (column 1); the answered trajectories sampled along their splines.
fn ours(set: &Set, fast: &SphereWorld, cols: &mut [Column]) -> Vec<Vec<Vec<f64>>> {
    let lim = set.kind.description().limits();
    let mut dense = Vec::new();
    for (i, (a, b)) in set.problems.iter().enumerate() {
        let o = RrtOptions {
            seed: i as u64 + 1,
            time_budget: Duration::from_secs(5),
            ..RrtOptions::default()
        };
        let t = Instant::now();
        let r = rrt_connect(fast, &lim, a, b, &o);
        let c = &mut cols[0];
        c.times_ms.push(t.elapsed().as_secs_f64() * 1e3);
        c.n += 1;
        if let Ok(p) = &r {
            c.solved += 1;
            c.lengths.push(planning::plan::path_length(&p.waypoints));
        }
        let searched = r.is_ok();
        let t = Instant::now();
        let r = plan(fast, set.kind, a, &Goal::Joints(b.clone()), &o);
        let c = &mut cols[1];
        c.times_ms.push(t.elapsed().as_secs_f64() * 1e3);
        c.n += 1;
        match r {
            Ok(p) => {
                c.solved += 1;
                c.lengths.push(p.stats.path_length);
                dense.push(planning::peers::trajectory_samples(a, &p.trajectory));
            }
            Err(e) => {
                if searched {
                    // The search alone found a path and the pipeline gave it up: say why.
                    eprintln!("{}: problem {i}: the pipeline failed: {e}", set.name);
                }
                dense.push(Vec::new());
            }
        }
    }
    dense
}

/// Runs `peers.py` on a problem file and reads its answer.
fn run_peers(problem: &Value) -> Value {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("../target/planning-peers");
    let (input, output) = (dir.join("problem.json"), dir.join("answer.json"));
    std::fs::write(&input, problem.to_string()).unwrap_or_else(|e| panic!("{e}"));
    let py = python();
    let script = Path::new(env!("CARGO_MANIFEST_DIR")).join("../tests/python/planning_peers.py");
    let status = std::process::Command::new(&py)
        .arg(&script)
        .arg(&input)
        .arg(&output)
        .status()
        .unwrap_or_else(|e| panic!("{}: {e} (set TWINMESH_PEERS_PYTHON)", py.display()));
    assert!(
        status.success(),
        "{} {} failed: {status}",
        py.display(),
        script.display()
    );
    serde_json::from_str(&std::fs::read_to_string(&output).unwrap_or_default())
        .unwrap_or_else(|e| panic!("{}: {e}", output.display()))
}

/// The package directory that resolves the URDFs' `package://<model>/...` meshes: the
/// model folders' parent, each model folder a package.
fn package_dir() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../robots")
}

/// What the peers' answer adds besides the columns.
struct Peers {
    /// OMPL's Python validity calls and their time, ms.
    ompl_checks: u64,
    ompl_check_ms: f64,
    /// Why roboplan could not plan the set (a model it cannot take).
    roboplan_error: Option<String>,
}

/// Scores the peers' answer into the columns: coal's verdict on ours (column 1), OMPL's raw and
/// simplified paths (2, 3) and roboplan's (4), each peer path checked by our exact world.
fn score(set_name: &str, answer: &Value, w: &CollisionWorld, cols: &mut [Column]) -> Peers {
    for (k, o) in answer["ours_under_coal"]
        .as_array()
        .into_iter()
        .flatten()
        .enumerate()
    {
        if o["colliding"].as_u64().unwrap_or(0) > 0 {
            cols[1].bad += 1;
            eprintln!("{set_name}: problem {k}: our path collides under coal");
        }
    }
    let ours_collide = |path: &[Vec<f64>]| {
        path.iter().any(|q| w.check(q).is_some())
            || path
                .windows(2)
                .any(|e| !edge_free(w, &e[0], &e[1], SAMPLE_RESOLUTION))
    };
    let (mut ompl_checks, mut ompl_check_ms) = (0u64, 0.0f64);
    for r in answer["ompl"].as_array().into_iter().flatten() {
        ompl_checks += r["checks"].as_u64().unwrap_or(0);
        ompl_check_ms += r["check_ms"].as_f64().unwrap_or(0.0);
    }
    for r in peer_runs(answer, "ompl") {
        for (ci, extra, p) in [
            (2usize, 0.0, &r.raw),
            (3, r.simplify_ms.unwrap_or(0.0), &r.path),
        ] {
            // OMPL simplifies the paths of the first problems only (its Python checks make
            // that seconds per wiring path).
            if ci == 3 && r.ok && r.simplify_ms.is_none() {
                continue;
            }
            let c = &mut cols[ci];
            c.n += 1;
            c.times_ms.push(r.time_ms + extra);
            if r.ok {
                c.solved += 1;
                c.lengths.push(planning::plan::path_length(p));
                c.bad += usize::from(ours_collide(p));
            }
        }
    }
    let roboplan_error = answer["roboplan_error"].as_str().map(str::to_owned);
    if let Some(e) = &roboplan_error {
        eprintln!("{set_name}: roboplan could not plan: {e}");
    }
    for r in peer_runs(answer, "roboplan") {
        let c = &mut cols[4];
        c.n += 1;
        c.times_ms.push(r.time_ms);
        if r.ok {
            c.solved += 1;
            c.lengths.push(planning::plan::path_length(&r.path));
            c.bad += usize::from(ours_collide(&r.path));
        }
    }
    Peers {
        ompl_checks,
        ompl_check_ms,
        roboplan_error,
    }
}

/// Runs every set, ours and the peers, and appends the table.
pub fn run(md: &mut String, pairs: usize, panda: RobotKind) {
    let _ = writeln!(
        md,
        "\n## Side by side with OMPL and roboplan\n\nSame URDF, same shapes (the URDF's cylinders as capsules, the wiring robot's and the Panda's meshes as their convex hulls), same allowed-collision pairs, same cells, same start/goal pairs, one run. The peers are handed the shapes as `CollisionWorld` models them (`planning::peers`): OMPL's coal check builds them from the problem (a hull from its points), roboplan loads a copy of the URDF whose collision elements are these shapes (a capsule as a cylinder and two balls, a hull as an OBJ file of its faces, which coal reads as a triangle surface), and plans the problem's joints only (the Panda's fingers stay closed, as ours). No peer reads the URDF's own meshes: the Panda's vendor URDF (example-robot-data's, its meshes named `package://example-robot-data/robots/panda_description/meshes/...`) is planned on the hulls our loader made of its files. The Panda sets: random free pairs in the open scene (self-collision only), and at a table of the bench's own (a 1.2 m top at the base's height, a 25 cm crate in front of the arm and a 20 x 20 x 40 cm box to its left). Every planner: step 0.5, edges checked at 0.02 rad in every joint, 5 s budget. Times are wall-clock per problem (ours in Rust; OMPL's RRTConnect is C++ calling a Python validity check that runs Pinocchio's FK and coal; roboplan is C++ throughout). `in collision` counts paths that the other side's exact check finds colliding: ours sampled along the timed spline every {SAMPLE_RESOLUTION} rad under coal, the peers' along their straight edges every {SAMPLE_RESOLUTION} rad under our parry world.\n\n| problem set | planner | solved | median ms | p95 ms | max ms | mean path length | in collision |\n|---|---|---:|---:|---:|---:|---:|---:|"
    );
    let pkg = package_dir();
    let mut notes = Vec::new();
    for set in sets(pairs, panda) {
        eprintln!("{}: {} problems", set.name, set.problems.len());
        let w = CollisionWorld::new(set.kind, &set.scene).unwrap_or_else(|e| panic!("{e}"));
        let fast =
            SphereWorld::new(w.clone(), SphereParams::default()).unwrap_or_else(|e| panic!("{e}"));
        let mut cols: Vec<Column> = (0..5).map(|_| Column::default()).collect();
        let dense = ours(&set, &fast, &mut cols);
        let mut doc =
            planning::peers::problem(set.kind, &set.scene, &w, &set.problems, &dense, &pkg);
        doc["simplify_first"] = SIMPLIFY_FIRST.into();
        let answer = run_peers(&doc);
        let Peers {
            ompl_checks,
            ompl_check_ms,
            roboplan_error,
        } = score(&set.name, &answer, &w, &mut cols);
        let names = [
            "ours: RRTConnect, sphere lanes",
            "ours: + shortcut, smoothing, timing, exact re-check",
            "OMPL 2.0: RRTConnect, coal",
            "OMPL 2.0: RRTConnect + simplifySolution (first 100 problems), coal",
            "roboplan 0.7: RRT (connect), coal",
        ];
        for (c, name) in cols.iter_mut().zip(names) {
            if c.n == 0 && roboplan_error.is_some() {
                continue;
            }
            let _ = writeln!(md, "{}", c.row(&set.name, name));
        }
        let oms = median(&cols[0].times_ms);
        let roboplan = match &roboplan_error {
            Some(e) => format!("roboplan could not plan ({e})"),
            None => format!("roboplan {:.1}x", median(&cols[4].times_ms) / oms),
        };
        notes.push(format!(
            "- {}: coal and our exact check agree on {}/{} seeded random configurations; median search time: OMPL {:.1}x ours, {roboplan}; with post-processing: OMPL {:.1}x ours; OMPL's search spent {:.0} % of its time in {} Python validity calls ({:.1} us each).",
            set.name,
            answer["probe_agree"],
            answer["probe"],
            median(&cols[2].times_ms) / oms,
            median(&cols[3].times_ms) / median(&cols[1].times_ms),
            100.0 * ompl_check_ms / cols[2].times_ms.iter().sum::<f64>().max(1e-9),
            ompl_checks,
            1e3 * ompl_check_ms / ompl_checks.max(1) as f64,
        ));
    }
    let _ = writeln!(md, "\n{}", notes.join("\n"));
}

fn median(v: &[f64]) -> f64 {
    let mut s = v.to_vec();
    s.sort_by(f64::total_cmp);
    s.get(s.len() / 2).copied().unwrap_or(f64::NAN)
}
