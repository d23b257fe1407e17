//! (Integration tests unwrap freely: a panic is the failure report.)
#![allow(clippy::unwrap_used)]
//! End-to-end tests of the spine: real `twin-core`, `edge-agent` and `twinctl` processes on
//! 127.0.0.1 with free ports and multicast scouting off.

use std::collections::BTreeMap;
use std::time::{Duration, Instant};

use meshlink::query::{self, Reply};
use protocol::keys;
use protocol::messages::telemetry::{Event, JointState, Stream};
use protocol::messages::twin::TwinState;
use protocol::RobotKind;
use twinmesh_tests::{
    core_stats, next_sample, run, serial, session, states, wait_for, wait_mirrored, Mesh,
};
use zenoh::sample::Sample;

const T: Duration = Duration::from_secs(2);

#[tokio::test(flavor = "multi_thread")]
async fn three_robots_are_mirrored_within_one_second_and_answer_wildcard_once_each() {
    let _g = serial().await;
    let mesh = Mesh::twin();
    let s = session(&mesh.endpoint()).await;
    let mut mesh = mesh;
    for kind in ["wiring7", "jackal", "jetcobot"] {
        mesh.agent(kind, &format!("{kind}-1"), &[]);
    }
    // "Start" is when each agent's session is up, i.e. its liveliness token is visible.
    let live = s
        .liveliness()
        .declare_subscriber(keys::ALIVE_ALL)
        .history(true)
        .await
        .unwrap();
    let mut up = std::collections::HashSet::new();
    let deadline = Instant::now() + Duration::from_secs(30);
    while up.len() < 3 {
        let left = deadline.saturating_duration_since(Instant::now());
        let sample = tokio::time::timeout(left, live.recv_async())
            .await
            .expect("agents did not come up")
            .unwrap();
        up.insert(sample.key_expr().as_str().to_owned());
    }
    let started = Instant::now();
    let robots = ["wiring7-1", "jackal-1", "jetcobot-1"];
    let st = wait_mirrored(&s, &robots, Duration::from_secs(1)).await;
    eprintln!(
        "all three robots mirrored {:?} after their agents came up",
        started.elapsed()
    );

    // One reply per robot on the wildcard, unconsolidated.
    let replies = query::get::<TwinState>(&s, keys::TWIN_STATE_ALL, T)
        .await
        .unwrap();
    let mut keys_seen: Vec<String> = replies
        .iter()
        .map(|r| match r {
            Reply::Doc { key, .. } => key.clone(),
            other => panic!("unexpected reply {other:?}"),
        })
        .collect();
    keys_seen.sort();
    assert_eq!(
        keys_seen,
        vec![
            "twin/jackal-1/state",
            "twin/jetcobot-1/state",
            "twin/wiring7-1/state"
        ]
    );
    assert_eq!(st["wiring7-1"].kind, RobotKind::Wiring7);
    assert_eq!(st["wiring7-1"].joints.names.len(), 7);
    assert_eq!(st["wiring7-1"].joints.names[0], "rail");
    assert!(st["wiring7-1"].gripper.is_some());
    let jackal = &st["jackal-1"];
    assert_eq!(jackal.kind, RobotKind::Jackal);
    assert!(jackal.pose.is_some() && jackal.motors.as_ref().is_some_and(|m| m.len() == 4));
    assert_eq!(st["jetcobot-1"].joints.names.len(), 6);

    // Filters.
    let only = query::get::<TwinState>(&s, &format!("{}?kind=jackal", keys::TWIN_STATE_ALL), T)
        .await
        .unwrap();
    assert_eq!(only.len(), 1);
    drop(mesh);
}

#[tokio::test(flavor = "multi_thread")]
async fn move_reaches_the_goal_and_the_mirror_shows_it() {
    let _g = serial().await;
    let mesh = Mesh::demo();
    let s = session(&mesh.endpoint()).await;
    wait_mirrored(&s, &["wiring7-1", "jetcobot-1"], Duration::from_secs(30)).await;
    let goal = [1.2, 0.3, 0.6, -1.2, 0.2, 0.5, -0.4];
    let joints = format!(
        "--joints={}",
        goal.iter()
            .map(f64::to_string)
            .collect::<Vec<_>>()
            .join(",")
    );
    let out = mesh.twinctl(&["--json", "move", "wiring7-1", "--wait", &joints]);
    assert!(
        out.success,
        "twinctl move failed: {}\n{}",
        out.stdout, out.stderr
    );
    let result: serde_json::Value = serde_json::from_str(out.stdout.trim()).unwrap();
    assert_eq!(result["result"], "completed", "{result}");

    // Our own query of the mirror agrees.
    let st = states(&s).await;
    let w = &st["wiring7-1"];
    for (q, g) in w.joints.position.iter().zip(goal) {
        assert!((q - g).abs() < 2e-3, "mirrored {q} vs goal {g}");
    }
    let traj = w
        .status
        .as_ref()
        .and_then(|s| s.trajectory.clone())
        .unwrap();
    assert_eq!(
        traj.phase,
        protocol::messages::telemetry::TrajectoryPhase::Completed
    );

    // Resending the same id is acknowledged as a duplicate and not executed again.
    let id = result["id"].as_str().unwrap().to_owned();
    let same_id = format!("--id={id}");
    let out = mesh.twinctl(&[
        "--json",
        "move",
        "wiring7-1",
        "--joints=0.5,0,0,0,0,0,0",
        &same_id,
    ]);
    assert!(out.success, "{}", out.stderr);
    let dup: serde_json::Value = serde_json::from_str(out.stdout.trim()).unwrap();
    assert_eq!(dup["result"], "duplicate", "{dup}");
    tokio::time::sleep(Duration::from_millis(300)).await;
    let st = states(&s).await;
    assert!(
        (st["wiring7-1"].joints.position[0] - goal[0]).abs() < 2e-3,
        "duplicate was executed"
    );

    // A goal outside the limits is refused before anything is sent.
    let out = mesh.twinctl(&["move", "jetcobot-1", "--degrees", "--joints=0,170,0,0,0,0"]);
    assert!(!out.success);
    assert!(
        out.stderr.contains("joint2") && out.stderr.contains("outside its limits"),
        "{}",
        out.stderr
    );
}

fn decode<T: protocol::Document>(sample: &Sample) -> T {
    protocol::decode(&sample.payload().to_bytes()).unwrap()
}

#[tokio::test(flavor = "multi_thread")]
async fn estop_halts_a_moving_robot_at_its_next_physics_step_and_it_stays_there() {
    let _g = serial().await;
    let mut mesh = Mesh::twin();
    mesh.agent("wiring7", "wiring7-1", &[]);
    let s = session(&mesh.endpoint()).await;
    wait_mirrored(&s, &["wiring7-1"], Duration::from_secs(30)).await;
    let joints = s
        .declare_subscriber(keys::telemetry("wiring7-1", Stream::Joints))
        .await
        .unwrap();
    let events = s
        .declare_subscriber(keys::telemetry("wiring7-1", Stream::Events))
        .await
        .unwrap();
    // A long rail move: 0.5 m -> 4.0 m over 6 s (twinctl move answers when the twin's
    // execution ends: it runs beside the test, and ends aborted by the e-stop).
    let mover = {
        let args: Vec<String> = mesh
            .connect_args()
            .into_iter()
            .chain(
                [
                    "move",
                    "wiring7-1",
                    "--duration-s=6",
                    "--joints=4.0,0,0.785,-1.571,0,0.785,0",
                ]
                .map(str::to_owned),
            )
            .collect();
        std::thread::spawn(move || run("twinctl", &args, Duration::from_secs(60)))
    };
    // Wait until the rail really moves.
    let mut last: Option<JointState> = None;
    while last.as_ref().is_none_or(|j| j.velocity[0] < 0.3) {
        let j: JointState = decode(
            &next_sample(
                &joints,
                Duration::from_secs(20),
                "the rail to move at 0.3 m/s",
            )
            .await,
        );
        last = Some(j);
    }
    let out = mesh.twinctl(&["estop", "wiring7-1", "--reason=test"]);
    assert!(out.success, "{}", out.stderr);
    let engaged: Event = loop {
        let e: Event =
            decode(&next_sample(&events, Duration::from_secs(10), "the estop.engaged event").await);
        if e.code == "estop.engaged" {
            break e;
        }
    };
    let k = engaged.tick;
    // Collect joint samples around the e-stop, starting with the last one seen moving.
    let mut samples: Vec<JointState> = last.into_iter().collect();
    while samples.last().is_none_or(|j| j.header.tick < k + 10) {
        samples.push(decode(
            &next_sample(
                &joints,
                Duration::from_secs(10),
                "joint samples 10 ticks past the e-stop",
            )
            .await,
        ));
    }
    let before = samples
        .iter()
        .rev()
        .find(|j| j.header.tick <= k)
        .expect("a sample before the e-stop");
    assert!(
        before.velocity[0] > 0.3,
        "the rail was moving before the e-stop: {:?}",
        before.velocity
    );
    let after: Vec<&JointState> = samples.iter().filter(|j| j.header.tick > k).collect();
    // The controller handles commands between ticks and halts on the next physics step, so
    // the very first sample after tick k is already at rest: at most one control period.
    // (Under load an agent may catch up several steps before publishing; the sample's tick
    // then jumps, but it still shows the robot at rest.)
    let first = after.first().expect("samples after the e-stop");
    assert!(
        first.velocity.iter().all(|v| v.abs() < 1e-3),
        "the first sample after the e-stop (tick {}) still moves: {:?}",
        first.header.tick,
        first.velocity
    );
    let periods = first.header.tick - k;
    eprintln!(
        "halted: first sample after the e-stop (handled at tick {k}) is tick {} and at rest",
        first.header.tick
    );
    if periods > 2 {
        eprintln!("note: the agent caught up {periods} steps before publishing (loaded machine)");
    }
    // And it stays where it stopped.
    for w in after.windows(2) {
        assert!(
            (w[1].position[0] - w[0].position[0]).abs() < 1e-3,
            "moved after e-stop"
        );
    }
    let st = states(&s).await;
    assert!(st["wiring7-1"].status.as_ref().unwrap().estop);
    // The interrupted move says so.
    let moved = mover.join().unwrap().unwrap();
    assert!(!moved.success, "{}{}", moved.stdout, moved.stderr);
}

#[tokio::test(flavor = "multi_thread")]
async fn unknown_robot_and_bad_parameters_get_error_replies() {
    let _g = serial().await;
    let mut mesh = Mesh::twin();
    mesh.agent("jetcobot", "jetcobot-1", &[]);
    let s = session(&mesh.endpoint()).await;
    wait_mirrored(&s, &["jetcobot-1"], Duration::from_secs(30)).await;
    match query::get_one::<TwinState>(&s, &keys::twin_state("nobody"), T).await {
        Err(query::QueryError::Service(e)) => {
            assert_eq!(e.code, "unknown_robot");
            assert!(
                e.message.contains("nobody") && e.message.contains("jetcobot-1"),
                "{}",
                e.message
            );
        }
        other => panic!("expected an error reply, got {other:?}"),
    }
    for bad in [
        "twin/*/state?colour=red",
        "twin/*/state?kind=ur10",
        "twin/*/state?online=maybe",
    ] {
        match query::get_one::<TwinState>(&s, bad, T).await {
            Err(query::QueryError::Service(e)) => {
                assert_eq!(e.code, "bad_parameters", "{bad}: {}", e.message);
            }
            other => panic!("{bad}: expected an error reply, got {other:?}"),
        }
    }
    let out = mesh.twinctl(&["state", "nobody"]);
    assert!(!out.success);
    assert!(
        out.stderr
            .contains("robot `nobody` is unknown; known: jetcobot-1"),
        "{}",
        out.stderr
    );
    let st = core_stats(&s).await;
    assert!(st.query_errors >= 4, "{st:?}");
    // The Zenoh flags are accepted after the subcommand too.
    let after = run(
        "twinctl",
        &[
            "state".into(),
            "nobody".into(),
            "--connect".into(),
            mesh.endpoint(),
        ],
        Duration::from_secs(30),
    )
    .unwrap();
    assert!(
        after
            .stderr
            .contains("robot `nobody` is unknown; known: jetcobot-1"),
        "{}",
        after.stderr
    );
    // An e-stop for a robot nobody serves is not sent into the void.
    let out = mesh.twinctl(&["--timeout-ms=300", "estop", "nobody"]);
    assert!(!out.success);
    assert!(out.stderr.contains("nothing was sent"), "{}", out.stderr);
}

#[tokio::test(flavor = "multi_thread")]
async fn malformed_and_wrong_version_telemetry_is_rejected_and_counted_while_good_telemetry_flows()
{
    let _g = serial().await;
    let mut mesh = Mesh::twin();
    mesh.agent("jetcobot", "jetcobot-1", &[]);
    let s = session(&mesh.endpoint()).await;
    let before = wait_mirrored(&s, &["jetcobot-1"], Duration::from_secs(30)).await;
    let received_before = before["jetcobot-1"].counters.received;

    // A valid document to corrupt in several ways.
    let joints = s
        .declare_subscriber(keys::telemetry("jetcobot-1", Stream::Joints))
        .await
        .unwrap();
    let good = next_sample(
        &joints,
        Duration::from_secs(10),
        "a joints sample of jetcobot-1",
    )
    .await
    .payload()
    .to_bytes()
    .to_vec();
    let good_text = String::from_utf8(good).unwrap();
    let key = keys::telemetry("jetcobot-1", Stream::Joints);
    let bad: Vec<(&str, String, &str)> = vec![
        ("not_json", "{{{ not json".into(), key.as_str()),
        (
            "unsupported_version",
            good_text.replace(r#""version":1"#, r#""version":7"#),
            key.as_str(),
        ),
        (
            "wrong_schema",
            good_text.replace("twinmesh.joint_state", "twinmesh.drive_state"),
            key.as_str(),
        ),
        ("missing_schema", r#"{"names":[]}"#.into(), key.as_str()),
        (
            "malformed",
            r#"{"schema":"twinmesh.joint_state","version":1,"names":7}"#.into(),
            key.as_str(),
        ),
        (
            "robot_mismatch",
            good_text.clone(),
            "fleet/impostor/telemetry/joints",
        ),
        (
            "unknown_stream",
            good_text.clone(),
            "fleet/jetcobot-1/telemetry/sonar",
        ),
    ];
    for (_, payload, k) in &bad {
        for _ in 0..3 {
            s.put(*k, payload.clone()).await.unwrap();
        }
    }
    // Invalid by its own invariants: arrays of different lengths.
    let invalid = good_text.replacen(r#""velocity":["#, r#""velocity":[0.0,"#, 1);
    s.put(key.as_str(), invalid).await.unwrap();

    let expected: BTreeMap<String, u64> = bad
        .iter()
        .map(|(r, _, _)| ((*r).to_owned(), 3))
        .chain(std::iter::once(("invalid".to_owned(), 1)))
        .collect();
    let st = wait_for(
        Duration::from_secs(10),
        "every rejection counted",
        || async {
            let st = core_stats(&s).await;
            (st.rejected == expected).then_some(st)
        },
    )
    .await;
    assert_eq!(st.rejected, expected);

    // Good telemetry kept flowing and the mirror is intact.
    let after = wait_for(
        Duration::from_secs(10),
        "good telemetry after the bad",
        || async {
            let st = states(&s).await;
            st.get("jetcobot-1")
                .filter(|x| x.counters.received > received_before + 20)
                .cloned()
        },
    )
    .await;
    assert!(after.online);
    assert_eq!(after.joints.position.len(), 6);
    assert!(
        after.joints.position.iter().all(|p| p.abs() < 0.01),
        "{:?}",
        after.joints.position
    );
    assert!(after.counters.rejected >= 13, "{:?}", after.counters);
    assert!(!states(&s).await.contains_key("impostor"));
}

#[tokio::test(flavor = "multi_thread")]
async fn python_eclipse_zenoh_client_gets_every_twin_state() {
    let _g = serial().await;
    let mesh = Mesh::demo();
    let s = session(&mesh.endpoint()).await;
    wait_mirrored(
        &s,
        &["wiring7-1", "jackal-1", "jetcobot-1"],
        Duration::from_secs(30),
    )
    .await;
    let script = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("python/get_states.py");
    let out = std::process::Command::new("python3")
        .arg(&script)
        .arg(mesh.endpoint())
        .output()
        .expect("python3 not found; .ci/run installs it with eclipse-zenoh");
    assert!(
        out.status.success(),
        "the Python eclipse-zenoh client failed (pip install eclipse-zenoh~=1.10.0): {}",
        String::from_utf8_lossy(&out.stderr)
    );
    let replies: Vec<serde_json::Value> = serde_json::from_slice(&out.stdout).unwrap();
    let mut robots: Vec<&str> = replies
        .iter()
        .map(|r| r["robot"].as_str().unwrap())
        .collect();
    robots.sort_unstable();
    assert_eq!(robots, vec!["jackal-1", "jetcobot-1", "wiring7-1"]);
    for r in &replies {
        assert_eq!(r["encoding"], "application/json", "{r}");
        assert_eq!(r["schema"], "twinmesh.twin_state");
        assert_eq!(r["version"], 1);
        assert_eq!(r["online"], true);
        assert_eq!(
            r["key"],
            format!("twin/{}/state", r["robot"].as_str().unwrap())
        );
    }
    let jackal = replies.iter().find(|r| r["robot"] == "jackal-1").unwrap();
    assert_eq!(jackal["kind"], "jackal");
    assert!(jackal["pose"]["x"].is_number());
}

#[tokio::test(flavor = "multi_thread")]
async fn twist_drives_the_jackal_and_the_mirror_follows() {
    let _g = serial().await;
    let mut mesh = Mesh::twin();
    // This agent also reads the deploy/ peer configuration file (--connect overrides its
    // endpoint).
    let config =
        std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../deploy/zenoh/peer.json5");
    mesh.agent(
        "jackal",
        "jackal-1",
        &["--zenoh-config", config.to_str().unwrap()],
    );
    let s = session(&mesh.endpoint()).await;
    let st = wait_mirrored(&s, &["jackal-1"], Duration::from_secs(30)).await;
    let x0 = st["jackal-1"].pose.unwrap().x;
    let out = mesh.twinctl(&["twist", "jackal-1", "--linear=0.5", "--duration-s=1"]);
    assert!(out.success, "{}", out.stderr);
    let moved = wait_for(
        Duration::from_secs(10),
        "the jackal to drive and stop",
        || async {
            let st = states(&s).await;
            let j = st.get("jackal-1")?;
            let (p, tw) = (j.pose?, j.twist?);
            (p.x - x0 > 0.3 && tw.linear.abs() < 1e-9).then_some(p)
        },
    )
    .await;
    // 1 s at 0.5 m/s with a 0.25 s ramp up and down: about 0.5 m.
    assert!(
        (moved.x - x0 - 0.5).abs() < 0.1,
        "drove {:.3} m",
        moved.x - x0
    );
    // A gripper command to a jackal is refused by the twin, which knows the robot's kind
    // (nothing is sent to the robot).
    let out = mesh.twinctl(&["gripper", "jackal-1", "--opening-pct=20"]);
    assert!(!out.success);
    assert!(
        out.stderr.contains("no_gripper") && out.stderr.contains("(jackal) has no gripper"),
        "{}",
        out.stderr
    );
}

#[test]
fn bad_flags_get_clear_errors() {
    let cases: Vec<(&str, Vec<&str>, &str)> = vec![
        (
            "edge-agent",
            vec!["--kind", "ur10", "--robot", "x"],
            "unknown robot kind `ur10`; known kinds: wiring7, jackal, jetcobot, ur5 (a model folder's name needs --models <dir> holding that folder)",
        ),
        (
            "edge-agent",
            vec!["--kind", "jackal", "--robot", "a/b"],
            "robot id `a/b` contains `/`",
        ),
        (
            "edge-agent",
            vec!["--kind", "jackal", "--robot", "j", "--rate-hz", "0"],
            "--rate-hz 0 must be in (0, 10000]",
        ),
        (
            "edge-agent",
            vec![
                "--kind",
                "jackal",
                "--robot",
                "j",
                "--zenoh-config",
                "/nonexistent/z.json5",
            ],
            "/nonexistent/z.json5",
        ),
        (
            "twin-core",
            vec!["--connect", "carrier-pigeon"],
            "carrier-pigeon",
        ),
        (
            "twinctl",
            vec!["--connect", "tcp/127.0.0.1:1", "estop", "nobody"],
            "is a twin-core or router listening on tcp/127.0.0.1:1?",
        ),
        (
            "twinctl",
            vec!["--zenoh-mode", "star", "robots"],
            "[possible values: peer, client, router]",
        ),
        (
            "twinctl",
            vec!["--cfg", "transport/link/tx/lease", "robots"],
            "--cfg `transport/link/tx/lease`: expected KEY:VALUE",
        ),
    ];
    for (bin, args, expected) in cases {
        let args: Vec<String> = args.into_iter().map(str::to_owned).collect();
        let out = run(bin, &args, Duration::from_secs(30)).unwrap();
        assert!(!out.success, "{bin} {args:?} should fail");
        assert!(
            out.stderr.contains(expected),
            "{bin} {args:?}: expected `{expected}` in:\n{}",
            out.stderr
        );
    }
}

#[test]
fn twinctls_exit_codes_tell_a_script_what_happened() {
    // twinctl's exit codes tell a script what happened (twinctl --help lists them): 2 for a
    // usage error (clap's, or a bad Zenoh configuration), 3 for an unreachable mesh.
    for (args, code) in [
        (vec!["--zenoh-mode", "star", "robots"], 2),
        (vec!["--cfg", "no-colon", "robots"], 2),
        (vec!["--connect", "tcp/127.0.0.1:1", "estop", "nobody"], 3),
    ] {
        let args: Vec<String> = args.into_iter().map(str::to_owned).collect();
        let out = run("twinctl", &args, Duration::from_secs(30)).unwrap();
        assert_eq!(out.code, Some(code), "twinctl {args:?}: {}", out.stderr);
    }
    // A mesh without a twin (only an agent): the service is nobody's, nothing is asked (3).
    let mut agent = twinmesh_tests::Proc::start(
        "edge-agent",
        &[
            "--kind".into(),
            "jetcobot".into(),
            "--robot".into(),
            "lonely".into(),
            "--listen".into(),
            twinmesh_tests::endpoint(0),
        ],
    );
    let port = agent.listening_port(Duration::from_secs(30));
    let out = run(
        "twinctl",
        &[
            "--connect".into(),
            twinmesh_tests::endpoint(port),
            "execute".into(),
            "lonely".into(),
            "--goal-joints".into(),
            "0,0,0,0,0,0".into(),
        ],
        Duration::from_secs(30),
    )
    .unwrap();
    assert_eq!(out.code, Some(3), "{}", out.stderr);
    assert!(
        out.stderr.contains("nobody serves `twin/lonely/execute`"),
        "{}",
        out.stderr
    );
    drop(agent);
    let help = run("twinctl", &["--help".to_owned()], Duration::from_secs(30)).unwrap();
    assert!(
        help.stdout.contains("Exit codes: 0 done"),
        "{}",
        help.stdout
    );
}

#[tokio::test(flavor = "multi_thread")]
async fn cloud_analytics_collects_a_stream_from_the_mesh() {
    let _g = serial().await;
    let mut mesh = Mesh::twin();
    mesh.agent("wiring7", "wiring7-1", &[]);
    let s = session(&mesh.endpoint()).await;
    wait_mirrored(&s, &["wiring7-1"], Duration::from_secs(30)).await;
    let out_file =
        std::env::temp_dir().join(format!("twinmesh-collect-{}.jsonl", std::process::id()));
    let mut args = mesh.connect_args();
    args.extend([
        "collect".into(),
        "--robot=wiring7-1".into(),
        "--stream=gripper".into(),
        "--count=25".into(),
        format!("--out={}", out_file.display()),
    ]);
    let out =
        tokio::task::spawn_blocking(move || run("cloud-analytics", &args, Duration::from_secs(60)))
            .await
            .unwrap()
            .unwrap();
    assert!(out.success, "{}", out.stderr);
    assert!(
        out.stdout.contains("collected 25 documents (0 rejected)"),
        "{}",
        out.stdout
    );
    let text = std::fs::read_to_string(&out_file).unwrap();
    let docs: Vec<protocol::messages::telemetry::GripperState> = text
        .lines()
        .map(|l| protocol::decode(l.as_bytes()).unwrap())
        .collect();
    assert_eq!(docs.len(), 25);
    // In order and without duplicates. Telemetry travels with congestion control `Drop`, so
    // on a loaded machine a sample may be dropped: gaps are printed, not failed.
    let seqs: Vec<u64> = docs.iter().map(|d| d.header.seq).collect();
    assert!(
        seqs.windows(2).all(|w| w[1] > w[0]),
        "in order, no duplicates: {seqs:?}"
    );
    let gaps = seqs.windows(2).filter(|w| w[1] != w[0] + 1).count();
    println!(
        "collected seq {}..{}: {gaps} gaps",
        seqs[0],
        seqs[seqs.len() - 1]
    );
    let _ = std::fs::remove_file(out_file);
}
