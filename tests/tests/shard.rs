//! (Integration tests unwrap freely: a panic is the failure report; each test is one scenario.)
#![allow(clippy::unwrap_used, clippy::too_many_lines)]
//! The sharded twin: two twin-core instances (`--shard`) share a fleet of two edge-agent
//! processes ("two edge hosts") on loopback. Every robot is owned by exactly one instance,
//! `twin/*/state` answers once per robot, a query naming one robot gets one reply (also the
//! error for an unknown robot), each instance receives the telemetry of its own robots only
//! (counted at its subscriber), and when an instance is killed the survivor takes its robots
//! over with no gap in their mirrored sequence (the agents' caches fill the hand-over); when
//! it comes back the fleet is shared again.

use std::collections::BTreeMap;
use std::time::{Duration, Instant};

use protocol::keys;
use protocol::messages::twin::{ErrorReply, FkReply, FkRequest, TwinState, TwinStats};
use twinmesh_tests::{endpoint, session, Mesh, Proc};
use zenoh::query::ConsolidationMode;

const ROBOTS_PER_HOST: usize = 12;

/// Every reply to `selector` (no consolidation): the successful ones decoded as `T`, and the
/// error replies.
async fn all_replies<T: protocol::Document>(
    s: &zenoh::Session,
    selector: &str,
    payload: Option<Vec<u8>>,
) -> (Vec<(String, T)>, Vec<ErrorReply>) {
    let mut get = s
        .get(selector)
        .consolidation(ConsolidationMode::None)
        .timeout(Duration::from_secs(2));
    if let Some(p) = payload {
        get = get.payload(p);
    }
    let replies = get.await.unwrap();
    let (mut ok, mut err) = (Vec::new(), Vec::new());
    while let Ok(r) = replies.recv_async().await {
        match r.result() {
            Ok(sample) => ok.push((
                sample.key_expr().as_str().to_owned(),
                protocol::decode::<T>(&sample.payload().to_bytes()).unwrap(),
            )),
            Err(e) => err.push(protocol::decode::<ErrorReply>(&e.payload().to_bytes()).unwrap()),
        }
    }
    (ok, err)
}

/// Robots each instance mirrors, from every instance's stats.
async fn shares(s: &zenoh::Session) -> BTreeMap<String, TwinStats> {
    let (stats, _) = all_replies::<TwinStats>(s, keys::TWIN_STATS_ALL, None).await;
    stats
        .into_iter()
        .map(|(_, t)| (t.instance.clone(), t))
        .collect()
}

fn all_robots() -> Vec<String> {
    let mut v: Vec<String> = (1..=ROBOTS_PER_HOST)
        .flat_map(|i| [format!("a-{i}"), format!("b-{i}")])
        .collect();
    v.sort();
    v
}

/// Waits until `twin/*/state` answers every robot exactly once, each from the owner that
/// `protocol::shard::owner` names among `members`, and every instance's stats agree.
async fn wait_until_shared(s: &zenoh::Session, members: &[&str], what: &str) -> Duration {
    let start = Instant::now();
    let last = std::sync::Mutex::new(String::new());
    let deadline = Duration::from_secs(20);
    loop {
        match shared(s, members).await {
            Ok(()) => return start.elapsed(),
            Err(why) => *last.lock().unwrap() = why,
        }
        assert!(
            start.elapsed() < deadline,
            "timed out after {deadline:?} waiting for {what}: {}",
            last.lock().unwrap()
        );
        tokio::time::sleep(Duration::from_millis(10)).await;
    }
}

/// Whether the fleet is shared by `members` as it should be; otherwise what is not yet.
async fn shared(s: &zenoh::Session, members: &[&str]) -> Result<(), String> {
    let sh = shares(s).await;
    let seen: Vec<&str> = sh.keys().map(String::as_str).collect();
    if seen != members {
        return Err(format!("instances answering stats: {seen:?}"));
    }
    for st in sh.values() {
        let m = &st.shard.as_ref().ok_or("no shard stats")?.members;
        if m.iter().map(String::as_str).collect::<Vec<_>>() != members {
            return Err(format!("{} sees members {m:?}", st.instance));
        }
        let expected = all_robots()
            .iter()
            .filter(|r| protocol::shard::owner(r, members.iter().copied()) == Some(&st.instance))
            .count() as u64;
        if st.robots != expected {
            return Err(format!(
                "{} mirrors {} robots, owns {expected}",
                st.instance, st.robots
            ));
        }
    }
    let (states, errors) = all_replies::<TwinState>(s, keys::TWIN_STATE_ALL, None).await;
    let mut robots: Vec<String> = states.iter().map(|(_, st)| st.robot.clone()).collect();
    robots.sort();
    if !errors.is_empty() || robots != all_robots() {
        return Err(format!(
            "twin/*/state answered {robots:?}, errors {errors:?}"
        ));
    }
    Ok(())
}

#[tokio::test(flavor = "multi_thread")]
async fn two_instances_share_the_fleet_and_take_over_from_each_other() {
    let _serial = twinmesh_tests::serial().await;
    let mut mesh = Mesh::twin_with(&["--shard", "--instance", "twin-a", "--recover"]);
    let a_endpoint = mesh.endpoint();
    let b_args = |port: u16| {
        vec![
            "--shard".to_owned(),
            "--instance".into(),
            "twin-b".into(),
            "--recover".into(),
            "--listen".into(),
            endpoint(port),
            "--connect".into(),
            a_endpoint.clone(),
        ]
    };
    let mut twin_b = Proc::start("twin-core", &b_args(0));
    // Two edge hosts: one agent process each, one Zenoh session for its robots.
    let count = ROBOTS_PER_HOST.to_string();
    let cache = ["--cache-s", "5"];
    mesh.agent(
        "jetcobot",
        "a",
        &["--count", &count, "--rate-hz", "50", cache[0], cache[1]],
    );
    mesh.agent(
        "jackal",
        "b",
        &["--count", &count, "--rate-hz", "50", cache[0], cache[1]],
    );
    let s = session(&mesh.endpoint()).await;

    let t = wait_until_shared(
        &s,
        &["twin-a", "twin-b"],
        "both instances sharing the fleet",
    )
    .await;
    println!("fleet shared by twin-a and twin-b after {t:?}");
    // Each instance receives its own robots' telemetry only: over a second after a reset,
    // not one sample of the other's robots reached its subscribers.
    let _ = all_replies::<TwinStats>(&s, keys::TWIN_STATS_RESET_ALL, None).await;
    tokio::time::sleep(Duration::from_secs(1)).await;
    let sh = shares(&s).await;
    for (name, st) in &sh {
        let shard = st.shard.as_ref().unwrap();
        println!(
            "{name}: {} robots, {} subscribed, {} samples mirrored in 1 s, {} of the other's received",
            st.robots, shard.subscribed_robots, st.received, shard.dropped_not_owned
        );
        assert!(st.robots > 0, "{name} owns no robot: {st:?}");
        assert!(st.received > 0, "{name} mirrored nothing: {st:?}");
        assert_eq!(shard.subscribed_robots, st.robots, "{name}: {shard:?}");
        assert_eq!(
            shard.dropped_not_owned, 0,
            "{name} received samples of robots it does not own"
        );
    }

    // A query naming one robot: one reply, from its owner, through either instance.
    for robot in all_robots() {
        let (states, errors) = all_replies::<TwinState>(&s, &keys::twin_state(&robot), None).await;
        assert_eq!(states.len(), 1, "{robot}: {} replies", states.len());
        assert!(errors.is_empty(), "{robot}: {errors:?}");
    }
    // The would-be owner answers for a robot nobody has: one error, not one per instance.
    let (states, errors) = all_replies::<TwinState>(&s, &keys::twin_state("nobody-1"), None).await;
    assert!(states.is_empty());
    assert_eq!(errors.len(), 1, "{errors:?}");
    assert_eq!(errors[0].code, "unknown_robot");
    // A request/reply service on a robot of each instance.
    let fk = protocol::encode(&FkRequest { joints: None }).unwrap();
    for robot in ["a-1", "a-2", "a-3", "a-4"] {
        let (replies, errors) =
            all_replies::<FkReply>(&s, &keys::twin_fk(robot), Some(fk.clone())).await;
        assert_eq!((replies.len(), errors.len()), (1, 0), "{robot}: {errors:?}");
    }

    // Kill twin-b: twin-a takes every robot over, from where twin-b was (the agents' caches
    // give what was published between twin-b's last sample and twin-a's subscription).
    let b_robots = sh["twin-b"].robots;
    let (states, _) = all_replies::<TwinState>(&s, keys::TWIN_STATE_ALL, None).await;
    let owner_b: BTreeMap<String, u64> = states
        .iter()
        .filter(|(_, st)| protocol::shard::owner(&st.robot, ["twin-a", "twin-b"]) == Some("twin-b"))
        .map(|(_, st)| (st.robot.clone(), st.counters.joints_seq.unwrap().last))
        .collect();
    assert_eq!(owner_b.len() as u64, b_robots);
    twin_b.kill_now();
    let t = wait_until_shared(&s, &["twin-a"], "twin-a owning the whole fleet").await;
    println!(
        "twin-b killed: twin-a mirrors all {} robots (took over {b_robots}) after {t:?}",
        all_robots().len()
    );
    let a = &shares(&s).await["twin-a"];
    assert!(a.shard.as_ref().unwrap().member_changes >= 2);
    for (robot, b_last) in &owner_b {
        let (st, _) = all_replies::<TwinState>(&s, &keys::twin_state(robot), None).await;
        let st = &st[0].1;
        let seqs = st.counters.joints_seq.unwrap();
        println!(
            "{robot}: twin-b mirrored joints up to seq {b_last}; twin-a from {} (now {}), {} lost",
            seqs.first, seqs.last, st.counters.lost
        );
        assert!(
            seqs.first <= b_last + 1,
            "{robot}: a gap at the hand-over: twin-b's last joints seq {b_last}, twin-a's first {}",
            seqs.first
        );
        assert_eq!(st.counters.lost, 0, "{robot}: {:?}", st.counters);
    }

    // twin-b comes back: the fleet is shared again, every robot once.
    let _twin_b = Proc::start("twin-core", &b_args(0));
    let t = wait_until_shared(&s, &["twin-a", "twin-b"], "the fleet shared again").await;
    println!("twin-b restarted: fleet shared again after {t:?}");
}
