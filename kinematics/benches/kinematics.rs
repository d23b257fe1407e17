//! Kinematics benchmark: our FK and closed-form IK next to the `k` crate's FK and Jacobian
//! IK on the same chains (loaded by `k` from our URDF), in the same run.
//!
//! `cargo bench -p kinematics` runs criterion on every case, then measures IK success rates
//! on random reachable targets and writes `bench-results/kinematics.md` with the machine.

use std::fmt::Write as _;
use std::hint::black_box;
use std::time::Instant;

use criterion::Criterion;
use k::InverseKinematicsSolver as _;
use kinematics::ik::{jetcobot, wiring7};
use kinematics::Chain;
use protocol::RobotKind;
use rand::{Rng, SeedableRng};

fn random_q(kind: RobotKind, rng: &mut impl Rng) -> Vec<f64> {
    kind.description()
        .joints
        .iter()
        .map(|j| rng.random_range(j.lower..j.upper))
        .collect()
}

/// `k`'s serial chain of an arm, from our URDF (written to a temporary file: `k` reads files).
fn k_arm(kind: RobotKind) -> k::SerialChain<f64> {
    let path = std::env::temp_dir().join(format!("twinmesh-bench-{kind}.urdf"));
    std::fs::write(&path, kind.urdf()).unwrap_or_else(|e| panic!("{e}"));
    let chain = k::Chain::<f64>::from_urdf_file(&path).unwrap_or_else(|e| panic!("{e}"));
    let end = chain
        .find("flange_mount")
        .unwrap_or_else(|| panic!("no flange_mount in {kind}"));
    k::SerialChain::from_end(end)
}

fn k_pose(t: &kinematics::Isometry3<f64>) -> k::Isometry3<f64> {
    let p = t.translation.vector;
    let q = t.rotation.quaternion();
    k::Isometry3::from_parts(
        k::Translation3::new(p.x, p.y, p.z),
        k::UnitQuaternion::from_quaternion(k::nalgebra::Quaternion::new(q.w, q.i, q.j, q.k)),
    )
}

/// Median nanoseconds per call of `f` over `n` calls, in 21 batches.
fn ns_per_call(n: usize, mut f: impl FnMut(usize)) -> f64 {
    let mut batches: Vec<f64> = (0..21)
        .map(|b| {
            let t = Instant::now();
            for i in 0..n {
                f(b * n + i);
            }
            t.elapsed().as_secs_f64() * 1e9 / n as f64
        })
        .collect();
    batches.sort_by(f64::total_cmp);
    batches[10]
}

struct Row {
    case: String,
    ours_ns: f64,
    k_ns: Option<f64>,
    note: String,
}

// One pass over the cases, each timed by criterion and again for the side-by-side table;
// the cases read top to bottom, and splitting them would only thread `c`, `rng` and `rows`
// through helpers.
#[allow(clippy::too_many_lines)]
fn main() {
    let mut c = Criterion::default().configure_from_args();
    let mut rng = rand::rngs::StdRng::seed_from_u64(11);
    let mut rows = Vec::new();
    for kind in [RobotKind::Jetcobot, RobotKind::Wiring7] {
        let ours = Chain::of(kind).unwrap_or_else(|e| panic!("{e}"));
        let theirs = k_arm(kind);
        let qs: Vec<Vec<f64>> = (0..256).map(|_| random_q(kind, &mut rng)).collect();
        let poses: Vec<_> = qs
            .iter()
            .map(|q| ours.fk(q).unwrap_or_else(|e| panic!("{e}")))
            .collect();

        c.bench_function(&format!("{kind}/fk_all_frames/ours"), |b| {
            let mut i = 0;
            b.iter(|| {
                i = (i + 1) % qs.len();
                black_box(ours.frames(black_box(&qs[i])).ok())
            });
        });
        c.bench_function(&format!("{kind}/fk_all_frames/k"), |b| {
            let mut i = 0;
            b.iter(|| {
                i = (i + 1) % qs.len();
                theirs.set_joint_positions_unchecked(black_box(&qs[i]));
                black_box(theirs.update_transforms())
            });
        });
        let ours_fk = ns_per_call(2000, |i| {
            black_box(ours.frames(&qs[i % qs.len()]).ok());
        });
        let k_fk = ns_per_call(2000, |i| {
            theirs.set_joint_positions_unchecked(&qs[i % qs.len()]);
            black_box(theirs.update_transforms());
        });
        rows.push(Row {
            case: format!("{kind}: FK of every link frame"),
            ours_ns: ours_fk,
            k_ns: Some(k_fk),
            note: format!("{} frames", ours.frame_count()),
        });

        // IK: ours closed form; k's Jacobian solver from a start perturbed by up to 0.3 rad.
        let solver = k::JacobianIkSolver::new(1e-6, 1e-4, 0.5, 100);
        let starts: Vec<Vec<f64>> = qs
            .iter()
            .map(|q| q.iter().map(|v| v + rng.random_range(-0.3..0.3)).collect())
            .collect();
        let solve_ours = |i: usize| -> bool {
            let j = i % poses.len();
            match kind {
                RobotKind::Jetcobot => jetcobot::solve(&poses[j], Some(&starts[j])).is_ok(),
                _ => wiring7::solve_at_rail(&poses[j], qs[j][0], Some(&starts[j])).is_ok(),
            }
        };
        c.bench_function(&format!("{kind}/ik/ours_closed_form"), |b| {
            let mut i = 0;
            b.iter(|| {
                i += 1;
                black_box(solve_ours(i))
            });
        });
        let solve_k = |i: usize| -> bool {
            let j = i % poses.len();
            let () = theirs.set_joint_positions_clamped(&starts[j]);
            theirs.update_transforms();
            let target = k_pose(&poses[j]);
            {
                solver.solve(&theirs, &target).is_ok()
            }
        };
        c.bench_function(&format!("{kind}/ik/k_jacobian"), |b| {
            let mut i = 0;
            b.iter(|| {
                i += 1;
                black_box(solve_k(i))
            });
        });
        let n = qs.len();
        let ours_ok = (0..n).filter(|&i| solve_ours(i)).count();
        let k_ok = (0..n).filter(|&i| solve_k(i)).count();
        let ours_ik = ns_per_call(50, |i| {
            black_box(solve_ours(i));
        });
        let k_ik = ns_per_call(20, |i| {
            black_box(solve_k(i));
        });
        rows.push(Row {
            case: format!(
                "{kind}: IK{}",
                if kind == RobotKind::Wiring7 {
                    " (rail fixed)"
                } else {
                    ""
                }
            ),
            ours_ns: ours_ik,
            k_ns: Some(k_ik),
            note: format!(
                "success: ours {ours_ok}/{n} (all branches), k {k_ok}/{n} (one answer, start within 0.3 rad{})",
                if kind == RobotKind::Wiring7 { "; k moves the rail too, 7-DOF pseudo-inverse" } else { "" }
            ),
        });
        if kind == RobotKind::Wiring7 {
            let hier = ns_per_call(3, |i| {
                black_box(wiring7::solve(&poses[i % n], None).ok());
            });
            let before = ns_per_call(3, |i| {
                black_box(wiring7::solve_reference(&poses[i % n], None).ok());
            });
            rows.push(Row {
                case: "wiring7: hierarchical IK (rail optimised)".into(),
                ours_ns: hier,
                k_ns: None,
                note: format!(
                    "{:.1}x faster than as first written (next row); the reachable rail in closed form, scanned at 50 mm, Brent's search from every local minimum and from each singular end to 0.01 mm, the rail cost without allocation (one 3 x 3 Cholesky per arm posture)",
                    before / hier
                ),
            });
            rows.push(Row {
                case: "wiring7: hierarchical IK as first written (9418d29)".into(),
                ours_ns: before,
                k_ns: None,
                note: "20 mm scan of the target's reach, golden section from the best sample, every candidate's Jacobian and SVD pseudo-inverse".into(),
            });
            // The rail optimiser against a brute-force scan of the whole travel at 1 mm.
            let targets = 20;
            let mut gaps = Vec::new();
            let mut brute_ns = 0.0;
            for pose in poses.iter().take(targets) {
                let (Some((_, opt)), t) = (wiring7::optimised_rail(pose, None), Instant::now())
                else {
                    continue;
                };
                let brute = wiring7::brute_force_rail(pose, None);
                brute_ns += t.elapsed().as_secs_f64() * 1e9;
                if let Some((_, b)) = brute {
                    gaps.push(opt - b);
                }
            }
            let worst = gaps.iter().copied().fold(f64::NEG_INFINITY, f64::max);
            let mean = gaps.iter().sum::<f64>() / gaps.len().max(1) as f64;
            let better = gaps.iter().filter(|g| **g <= 0.0).count();
            rows.push(Row {
                case: "wiring7: rail by brute force (1 mm over 0-4.4 m)".into(),
                ours_ns: brute_ns / targets as f64,
                k_ns: None,
                note: format!(
                    "cost gap optimiser - brute force over {} targets: mean {mean:.2e}, worst {worst:.2e}; optimiser at or below brute force on {better}",
                    gaps.len()
                ),
            });
        }
    }

    let mut md = String::new();
    let _ = writeln!(md, "# cargo bench -p kinematics\n");
    let _ = writeln!(
        md,
        "Machine:\n\n{}\n",
        meshlink::machine::describe().join("\n")
    );
    let _ = writeln!(md, "| case | ours ns/call | k ns/call | k / ours | notes |");
    let _ = writeln!(md, "|---|---:|---:|---:|---|");
    for r in &rows {
        let (k, ratio) = r.k_ns.map_or(("-".into(), "-".into()), |k| {
            (format!("{k:.0}"), format!("{:.1}x", k / r.ours_ns))
        });
        let _ = writeln!(
            md,
            "| {} | {:.0} | {k} | {ratio} | {} |",
            r.case, r.ours_ns, r.note
        );
    }
    let _ = writeln!(
        md,
        "\nMedian of 21 batches in one run; criterion's own estimates are in target/criterion."
    );
    println!("\n{md}");
    let out =
        std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../bench-results/kinematics.md");
    if std::env::args().any(|a| a == "--bench") {
        std::fs::write(&out, &md).unwrap_or_else(|e| panic!("writing {}: {e}", out.display()));
        println!("results written to {}", out.display());
    }
    c.final_summary();
}
