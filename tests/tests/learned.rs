//! (Integration tests unwrap freely: a panic is the failure report; each test is one scenario.)
#![allow(clippy::unwrap_used, clippy::too_many_lines)]
//! What the twin learns about a robot outlives the instance that learned it. The cloud
//! router as deployed (`deploy/zenoh/router-cloud.json5`: zenohd with Zenoh's storage manager
//! and its filesystem backend) keeps `twin/@learned/**` on disk. Two sharded twin-core
//! instances share a jetcobot and a wiring robot (both owned by `twin-a`); `twin-a` executes a
//! motion, which re-estimates the jetcobot's servo model, and rehearses a harness wiring task.
//! Then it is killed: `twin-b` takes both robots over and reads what `twin-a` learned, so its
//! first rehearsal runs the estimated servo model, its execution's sync error stays at the
//! level after estimation, and its mirror shows the last task. Then everything stops, the
//! router too; a fresh router on the same storage directory and a fresh twin-core (not
//! sharded) take the robots on again from disk.

use std::path::Path;
use std::time::Duration;

use meshlink::query::get_one;
use protocol::keys::{self, Learned};
use protocol::messages::twin::{LearnedServoModel, RehearseReply, TwinState, TwinStats};
use protocol::messages::wiring::TaskProgress;
use protocol::robots::ServoModel;
use twinmesh_tests::{cloud_router, endpoint, session, wait_for, workspace_root, Mesh, Proc};

const T: Duration = Duration::from_secs(3);
const MEMBERS: [&str; 2] = ["twin-a", "twin-b"];

/// The first id `<prefix>-<n>` that `twin-a` owns among both members.
fn owned_by_a(prefix: &str) -> String {
    (1..100)
        .map(|n| format!("{prefix}-{n}"))
        .find(|r| protocol::shard::owner(r, MEMBERS) == Some("twin-a"))
        .unwrap()
}

/// The cloud router with its storage under `dir`, listening on a port it chooses.
fn router(dir: &Path) -> (Proc, u16) {
    let mut r = cloud_router(
        "zenohd-cloud",
        dir,
        &["--cfg=listen/endpoints:[\"tcp/127.0.0.1:0\"]".to_owned()],
    );
    let port = r.logged_port(
        "Zenoh can be reached at: tcp/127.0.0.1:",
        Duration::from_secs(30),
    );
    (r, port)
}

fn twin(port: u16, extra: &[&str]) -> Proc {
    let mut args = vec![
        "--connect".to_owned(),
        endpoint(port),
        "--listen".into(),
        endpoint(0),
    ];
    args.extend(extra.iter().map(|s| (*s).to_owned()));
    Proc::start("twin-core", &args)
}

/// The jetcobot `jc` and the wiring robot `w` (their agents on the router at `port`), and the
/// test's session there.
async fn robots(port: u16, jc: &str, w: &str) -> (Mesh, zenoh::Session) {
    let mut mesh = Mesh {
        port,
        procs: Vec::new(),
    };
    mesh.agent("jetcobot", jc, &["--seed", "3"]);
    mesh.agent("wiring7", w, &[]);
    (mesh, session(&endpoint(port)).await)
}

fn shard_member(port: u16, instance: &str) -> Proc {
    twin(port, &["--shard", "--instance", instance, "--recover"])
}

/// Waits until `instance` mirrors `robots` online with status and has restored at least
/// `models` servo models and `tasks` task progresses.
async fn taken_on(
    s: &zenoh::Session,
    instance: &str,
    robots: &[&str],
    (models, tasks): (u64, u64),
) -> TwinStats {
    for robot in robots {
        wait_for(
            Duration::from_secs(30),
            &format!("{robot} mirrored by {instance}"),
            || async {
                let st = get_one::<TwinState>(s, &keys::twin_state(robot), T)
                    .await
                    .ok()?;
                (st.online && st.status.is_some()).then_some(())
            },
        )
        .await;
    }
    wait_for(
        Duration::from_secs(20),
        &format!("{instance} restoring what was learned"),
        || async {
            twinmesh_tests::twin_stats(s, instance).await.filter(|st| {
                st.learned.models_restored >= models && st.learned.tasks_restored >= tasks
            })
        },
    )
    .await
}

fn rehearsed_model(mesh: &Mesh, robot: &str, goal: &str) -> ServoModel {
    let out = mesh.twinctl(&["--json", "rehearse", robot, "--goal-joints", goal]);
    assert!(out.success, "{}{}", out.stdout, out.stderr);
    let r: RehearseReply = protocol::decode(out.stdout.trim().as_bytes()).unwrap();
    r.rehearsal.model
}

async fn task_of(s: &zenoh::Session, robot: &str) -> Option<TaskProgress> {
    get_one::<TwinState>(s, &keys::twin_state(robot), T)
        .await
        .ok()?
        .task
}

const GOAL_1: &str = "0.5,-0.3,0.4,0.2,0.1,0.3";
const GOAL_2: &str = "-0.4,0.2,0.5,-0.2,0.3,-0.3";

#[tokio::test(flavor = "multi_thread")]
async fn the_learned_servo_model_and_task_survive_a_take_over_and_a_restart() {
    let _serial = twinmesh_tests::serial().await;
    let dir = twinmesh_tests::scratch_dir("learned");
    let (jc, w) = (owned_by_a("jc"), owned_by_a("w"));

    let (mut zenohd, port) = router(&dir);
    let mut twin_a = shard_member(port, "twin-a");
    let mut twin_b = shard_member(port, "twin-b");
    let (mut mesh, s) = robots(port, &jc, &w).await;
    let a = taken_on(&s, "twin-a", &[&jc, &w], (0, 0)).await;
    assert_eq!(a.robots, 2, "twin-a owns both robots: {a:?}");
    assert_eq!(a.learned.models_restored, 0, "a fresh storage: {a:?}");

    // twin-a learns: an execution re-estimates the servo model, a wiring task is rehearsed.
    let r1 = mesh.execute(&jc, GOAL_1);
    assert_eq!(r1.rehearsal.model, ServoModel::NOMINAL, "{r1:?}");
    assert_ne!(r1.model_after, ServoModel::NOMINAL, "{r1:?}");
    let blueprint = workspace_root().join("deploy/blueprints/harness-a.toml");
    let out = mesh.twinctl(&[
        "wire",
        &w,
        "--blueprint",
        &blueprint.display().to_string(),
        "--rehearse-only",
    ]);
    assert!(out.success, "{}{}", out.stdout, out.stderr);
    // The storage holds both (read back by the test's own session).
    let kept = wait_for(T, "the servo model in the storage", || async {
        get_one::<LearnedServoModel>(&s, &keys::twin_learned(&jc, Learned::ServoModel), T)
            .await
            .ok()
    })
    .await;
    assert_eq!(
        (
            kept.model,
            kept.instance.as_str(),
            kept.trajectory_id.as_str()
        ),
        (r1.model_after, "twin-a", r1.trajectory_id.as_str())
    );
    let task = get_one::<TaskProgress>(&s, &keys::twin_learned(&w, Learned::Task), T)
        .await
        .unwrap();
    assert_eq!(
        (task.blueprint.as_str(), task.state.as_str()),
        ("harness-a", "done")
    );
    println!(
        "twin-a learned {:?} from {}",
        r1.model_after, r1.trajectory_id
    );

    // Kill twin-a: twin-b takes both robots over with what twin-a learned.
    twin_a.kill_now();
    let b = taken_on(&s, "twin-b", &[&jc, &w], (1, 1)).await;
    println!("twin-b took over: {:?}", b.learned);
    assert_eq!(b.learned.refused, 0, "{b:?}");
    assert_eq!(rehearsed_model(&mesh, &jc, GOAL_2), r1.model_after);
    let task = task_of(&s, &w).await.unwrap();
    assert_eq!(
        (task.blueprint.as_str(), task.state.as_str()),
        ("harness-a", "done")
    );
    let r2 = mesh.execute(&jc, GOAL_2);
    assert_eq!(r2.rehearsal.model, r1.model_after);
    println!(
        "sync error: {:.3} deg with the nominal model (twin-a), {:.3} deg with the restored one (twin-b)",
        r1.sync_error_deg, r2.sync_error_deg
    );
    assert!(
        r2.sync_error_deg < r1.sync_error_deg,
        "the restored model predicts the motion better: {} then {}",
        r1.sync_error_deg,
        r2.sync_error_deg
    );

    // Everything stops, the router and its storage too; a new router on the same directory,
    // a new (unsharded) twin and new agents for the same robots.
    twin_b.kill_now();
    mesh.procs.clear();
    zenohd.kill_now();
    drop(s);
    let (_zenohd, port) = router(&dir);
    let _twin_c = twin(port, &["--instance", "twin-c"]);
    let (mesh, s) = robots(port, &jc, &w).await;
    let c = taken_on(&s, "twin-c", &[&jc, &w], (1, 1)).await;
    println!("twin-c after the restart: {:?}", c.learned);
    assert_eq!(rehearsed_model(&mesh, &jc, GOAL_1), r2.model_after);
    let task = task_of(&s, &w).await.unwrap();
    assert_eq!(
        (task.blueprint.as_str(), task.state.as_str()),
        ("harness-a", "done")
    );
    let _ = std::fs::remove_dir_all(&dir);
}
