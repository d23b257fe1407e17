//! The collision model of a vendor arm, checked by a third party: Pinocchio and coal
//! (`tests/python/collision_check.py`) read the Panda's and the UR10's own URDFs with their own
//! collision meshes (coal's triangle BVHs, not our convex hulls) and check the same seeded
//! random configurations for self-collision, skipping the same allowed pairs. Every
//! configuration coal finds in collision, the sphere model (its outer spheres alone) and the
//! exact world (the hulls) find in collision too, and every link pair coal finds colliding
//! the hulls find colliding: no collision is missed. How many more they flag (their
//! conservatism) is printed, with the spheres' measured bounds and the allowed pairs; the
//! configurations the inner spheres prove colliding coal finds colliding too.

use std::collections::{BTreeMap, BTreeSet};
use std::path::{Path, PathBuf};

use planning::collision::{allowed_pairs, CollisionWorld, ShapeSource};
use planning::spheres::{SphereParams, SphereWorld};
use protocol::RobotKind;
use rand::rngs::StdRng;
use rand::{Rng, SeedableRng};
use serde_json::Value;

/// Random configurations per arm.
const CONFIGURATIONS: usize = 4000;

type Pair = (String, String);

fn root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("..")
}

/// The model folder `robots/<name>`, registered.
fn vendor(name: &str) -> (RobotKind, PathBuf) {
    let folder = root()
        .join("robots")
        .join(name)
        .canonicalize()
        .expect("the vendor folder");
    let model = robot_models::load_folder(&folder).expect("the vendor model loads");
    (RobotKind::register(model).expect("registers"), folder)
}

/// The model's URDF with every mesh filename (`package://example-robot-data/...`) replaced by
/// the absolute path of the folder's file it resolves to, written into `dir`.
fn urdf_for_pinocchio(kind: RobotKind, folder: &Path, dir: &Path) -> PathBuf {
    let m = kind.model();
    let mut text = m.urdf.clone();
    for (filename, path) in &m.meshes {
        let to = folder.join(path);
        assert!(to.is_file(), "{}", to.display());
        text = text.replace(&format!("\"{filename}\""), &format!("\"{}\"", to.display()));
    }
    assert!(!text.contains("package://"), "every mesh resolved");
    let out = dir.join(format!("{kind}.urdf"));
    std::fs::write(&out, text).expect("the URDF copy is written");
    out
}

/// Every link pair of `world` colliding at `q` (the hulls), each as (lesser, greater) name.
fn exact_pairs(world: &CollisionWorld, q: &[f64]) -> BTreeSet<Pair> {
    world
        .self_collisions(q)
        .into_iter()
        .map(|c| (c.link.clone().min(c.other.clone()), c.link.max(c.other)))
        .collect()
}

/// Prints the allowed pairs and the spheres' bounds; the spheres cover the meshes and the
/// inner ones are inside them.
fn report_model(kind: RobotKind, fast: &SphereWorld) {
    println!("{kind}: allowed pairs (never checked)");
    for p in allowed_pairs(kind).expect("the pairs") {
        println!("  {:<20} {:<20} {}", p.a, p.b, p.reason);
    }
    println!("{kind}: spheres (default parameters), mm");
    for b in fast.bounds() {
        println!(
            "  {:<18} outer {:>4} inner {:>2} | outer beyond hull <= {:5.1} | hull beyond mesh {:5.1} | uncovered {:.1} | inner outside {:.1} | inner short of surface {:5.1}",
            b.link,
            b.outer_spheres,
            b.inner_spheres,
            b.outer_excess_m * 1e3,
            b.shape_excess_m * 1e3,
            b.uncovered_m * 1e3,
            b.inner_outside_m * 1e3,
            b.inner_shortfall_m.unwrap_or(f64::NAN) * 1e3
        );
        assert!(
            b.uncovered_m <= 1e-9 && b.inner_outside_m <= 1e-9,
            "{kind}: {b:?}"
        );
    }
}

/// Seeded random configurations within the limits (at most ±π).
fn configurations(kind: RobotKind) -> Vec<Vec<f64>> {
    let limits = kind.description().limits();
    let mut rng = StdRng::seed_from_u64(0x36);
    (0..CONFIGURATIONS)
        .map(|_| {
            limits
                .iter()
                .map(|&(lo, hi)| {
                    rng.random_range(lo.max(-std::f64::consts::PI)..hi.min(std::f64::consts::PI))
                })
                .collect()
        })
        .collect()
}

/// Coal's answer on `configurations` of the model in `folder`, with `world`'s allowed pairs.
fn coal_answer(
    kind: RobotKind,
    folder: &Path,
    world: &CollisionWorld,
    configurations: &[Vec<f64>],
    dir: &Path,
) -> Value {
    let mut allowed = Vec::new();
    for a in 0..world.tree.links.len() {
        for b in a + 1..world.tree.links.len() {
            if world.allowed[a][b] {
                allowed.push([&world.tree.links[a], &world.tree.links[b]]);
            }
        }
    }
    let problem = serde_json::json!({
        "urdf": urdf_for_pinocchio(kind, folder, dir),
        "joints": kind.description().joint_names(),
        "allowed": allowed,
        "configurations": configurations,
    });
    let (input, output) = (
        dir.join(format!("{kind}.json")),
        dir.join(format!("{kind}-answer.json")),
    );
    std::fs::write(&input, problem.to_string()).expect("the problem is written");
    twinmesh_tests::run_ok(
        std::process::Command::new("python3")
            .arg(root().join("tests/python/collision_check.py"))
            .arg(&input)
            .arg(&output),
    );
    let answer: Value =
        serde_json::from_str(&std::fs::read_to_string(&output).expect("coal answered"))
            .expect("coal's answer is JSON");
    // Coal checked the vendor's meshes, not ours: one triangle BVH per URDF mesh.
    let meshes = answer["geometries"].as_array().map_or(0, |g| {
        g.iter()
            .filter(|g| {
                g["type"]
                    .as_str()
                    .is_some_and(|t| t.starts_with("BVHModel"))
            })
            .count()
    });
    let urdf_meshes = world
        .shapes
        .iter()
        .filter(|s| matches!(s.source, ShapeSource::Mesh(_)))
        .count();
    assert_eq!(meshes, urdf_meshes, "{kind}: {}", answer["geometries"]);
    assert!(answer["pairs"].as_u64().is_some_and(|n| n > 10), "{kind}");
    answer
}

/// What each side found.
#[derive(Debug, Default)]
struct Tally {
    coal: usize,
    spheres: usize,
    exact: usize,
    proved: usize,
    spheres_not_coal: usize,
    exact_not_coal: usize,
    proved_not_coal: usize,
    /// Configurations the spheres of 1.5 cm cells flag, and of those coal finds free.
    fine: usize,
    fine_not_coal: usize,
    coal_pairs: BTreeMap<Pair, usize>,
    /// Per link pair, configurations the hulls find it colliding and coal does not.
    hull_only_pairs: BTreeMap<Pair, usize>,
}

/// Compares coal's verdicts with ours, configuration by configuration: no miss.
fn compare(kind: RobotKind, fast: &SphereWorld, qs: &[Vec<f64>], answer: &Value) -> Tally {
    let world = fast.world();
    let fine = SphereWorld::new(
        world.clone(),
        SphereParams {
            spacing_m: 0.01,
            cell_m: 0.015,
        },
    )
    .expect("the fine sphere model");
    let coal = answer["colliding"].as_array().expect("coal's verdicts");
    assert_eq!(coal.len(), qs.len());
    let mut t = Tally::default();
    for (q, c) in qs.iter().zip(coal) {
        let coal_pairs: BTreeSet<Pair> = c
            .as_array()
            .into_iter()
            .flatten()
            .filter_map(|p| Some((p[0].as_str()?.to_owned(), p[1].as_str()?.to_owned())))
            .collect();
        let by_coal = !coal_pairs.is_empty();
        let by_spheres = fast.collides_conservative(q);
        let exact = exact_pairs(world, q);
        let by_exact = world.check(q).is_some();
        assert_eq!(by_exact, !exact.is_empty(), "{kind}: {q:?}");
        assert_eq!(fast.collides(q), by_exact, "{kind}: {q:?}");
        let by_inner = fast.collision_proved(q);
        let by_fine = fine.collides_conservative(q);
        if by_coal {
            assert!(
                by_spheres && by_fine,
                "{kind}: coal finds {coal_pairs:?} at {q:?}, the spheres miss it"
            );
            assert!(
                coal_pairs.is_subset(&exact),
                "{kind}: coal finds {coal_pairs:?} at {q:?}, the hulls {exact:?}"
            );
        }
        for p in exact.difference(&coal_pairs) {
            *t.hull_only_pairs.entry(p.clone()).or_default() += 1;
        }
        for p in coal_pairs {
            *t.coal_pairs.entry(p).or_default() += 1;
        }
        t.fine += usize::from(by_fine);
        t.fine_not_coal += usize::from(by_fine && !by_coal);
        t.coal += usize::from(by_coal);
        t.spheres += usize::from(by_spheres);
        t.exact += usize::from(by_exact);
        t.proved += usize::from(by_inner);
        t.spheres_not_coal += usize::from(by_spheres && !by_coal);
        t.exact_not_coal += usize::from(by_exact && !by_coal);
        t.proved_not_coal += usize::from(by_inner && !by_coal);
    }
    t
}

#[test]
fn no_self_collision_coal_finds_on_the_vendor_meshes_is_missed_by_the_spheres() {
    let dir = std::env::temp_dir().join(format!("twinmesh-{}-collision-model", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    for name in ["panda", "ur10"] {
        let (kind, folder) = vendor(name);
        let world = CollisionWorld::new(kind, &[]).unwrap();
        let fast = SphereWorld::new(world.clone(), SphereParams::default()).unwrap();
        report_model(kind, &fast);
        let qs = configurations(kind);
        let answer = coal_answer(kind, &folder, &world, &qs, &dir);
        let t = compare(kind, &fast, &qs, &answer);
        println!(
            "{kind}: {} configurations, coal {:.2} s over {} pairs: coal finds {} in self-collision; \
             the outer spheres flag {} ({} coal finds free), the exact hulls {} ({} coal finds free), \
             the inner spheres prove {} ({} coal finds free); with 1.5 cm cells the outer spheres flag {} \
             ({} coal finds free); misses: 0",
            qs.len(),
            answer["seconds"].as_f64().unwrap_or(f64::NAN),
            answer["pairs"],
            t.coal,
            t.spheres,
            t.spheres_not_coal,
            t.exact,
            t.exact_not_coal,
            t.proved,
            t.proved_not_coal,
            t.fine,
            t.fine_not_coal,
        );
        println!(
            "{kind}: link pairs coal finds colliding (configurations): {:?}",
            t.coal_pairs
        );
        println!(
            "{kind}: link pairs only the hulls find colliding (configurations): {:?}",
            t.hull_only_pairs
        );
        assert!(
            t.coal > CONFIGURATIONS / 50,
            "{kind}: only {} collisions: the comparison says little",
            t.coal
        );
        assert!(t.spheres >= t.exact && t.exact >= t.coal, "{kind}: {t:?}");
        // The inner spheres are inside the vendor's solids: what they prove, coal finds.
        assert_eq!(t.proved_not_coal, 0, "{kind}: {t:?}");
    }
    let _ = std::fs::remove_dir_all(&dir);
}
