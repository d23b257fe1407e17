//! (Integration tests unwrap freely: a panic is the failure report; each test is one scenario.)
#![allow(clippy::unwrap_used, clippy::too_many_lines)]
//! The secured mesh on loopback: a cloud and an edge zenohd router (Zenoh's own, as deployed)
//! joined by mutual TLS, with the access control and size limit that `deploy/secure.py`
//! generates from certificates made by `deploy/certs.sh`. twin-core (identity `twin-core`) and
//! the operator's tools (`operator`) on the cloud router, the agent of robot `a-1` (identity
//! `edge-a`) on the edge router. Intruders are the Python eclipse-zenoh client: a `guest`
//! (authenticated, read-only), the edge's own identity misbehaving, and a session with no
//! certificate. The cloud router runs as deployed, with its storage of the twin's learned state.
//!
//! Rights go by what a key does (`protocol::space::Access`): one test checks `secure.py`'s
//! lists against the key space, another tries every role on every key that acts (and every
//! key that reads) through the routers, and what the certificates let an identity pose as.

use std::collections::{BTreeMap, BTreeSet};
use std::path::{Path, PathBuf};
use std::process::Command;
use std::time::Duration;

use protocol::keys;
use protocol::messages::twin::{TwinState, TwinStats};
use protocol::space::{Access, Role, SPACE};
use twinmesh_tests::{cloud_router, wait_for, workspace_root, zenohd, Proc};
use zenoh::key_expr::KeyExpr;

fn run(program: &str, args: &[&str]) -> String {
    let out = twinmesh_tests::run_ok(
        Command::new(program)
            .args(args)
            .current_dir(workspace_root()),
    );
    String::from_utf8_lossy(&out.stdout).into_owned()
}

fn router(name: &str, config: &str, role: &[&str], certs: &Path, endpoints: &[String]) -> Proc {
    let mut secure = vec!["deploy/secure.py", "router"];
    secure.extend(role);
    let certs_arg = certs.display().to_string();
    secure.extend(["--certs", &certs_arg]);
    let mut options = endpoints.to_vec();
    options.extend(run("python3", &secure).lines().map(str::to_owned));
    if config == "router-cloud.json5" {
        // The cloud router as deployed: with its storage of the twin's learned state.
        return cloud_router(name, &certs.join("storage"), &options);
    }
    let mut args = vec![
        "-c".to_owned(),
        workspace_root()
            .join("deploy/zenoh")
            .join(config)
            .display()
            .to_string(),
    ];
    args.extend(options);
    Proc::start_program(name, &zenohd(), &args)
}

/// A client configuration for `identity` connecting to `port`.
fn client(certs: &Path, identity: &str, port: u16) -> PathBuf {
    let out = certs.join(format!("{identity}.client.json5"));
    let (c, o) = (certs.display().to_string(), out.display().to_string());
    let ep = format!("tls/127.0.0.1:{port}");
    run(
        "python3",
        &[
            "deploy/secure.py",
            "client",
            "--certs",
            &c,
            "--identity",
            identity,
            "--connect",
            &ep,
            "--out",
            &o,
        ],
    );
    out
}

/// Runs the Python intruder with `config`; returns (exit code, output).
fn intruder(config: &Path, action: &str, robot: &str) -> (i32, String) {
    let script = workspace_root().join("tests/python/intruder.py");
    let out = Command::new("python3")
        .arg(script)
        .arg(config)
        .args([action, robot])
        .output()
        .unwrap();
    let text = twinmesh_tests::combined(&out);
    (out.status.code().unwrap_or(-1), text)
}

async fn state(s: &zenoh::Session, robot: &str) -> Option<TwinState> {
    meshlink::query::get_one(s, &keys::twin_state(robot), Duration::from_secs(2))
        .await
        .ok()
}

/// The twin's stats; `None` when no answer came within 2 s (the routers may be busy taking an
/// oversized payload apart: the callers poll).
async fn stats(s: &zenoh::Session) -> Option<TwinStats> {
    meshlink::query::get_one(s, &keys::twin_stats("twin-core"), Duration::from_secs(2))
        .await
        .ok()
}

fn twinctl(config: &Path, args: &[&str]) -> twinmesh_tests::Output {
    let mut a = vec!["--zenoh-config".to_owned(), config.display().to_string()];
    a.extend(args.iter().map(|s| (*s).to_owned()));
    twinmesh_tests::run("twinctl", &a, Duration::from_secs(60)).unwrap()
}

/// The certificates (`deploy/certs.sh`'s default identities) and the two routers: the cloud
/// (sites a and b) and site a's edge router, connected to it.
struct Secured {
    certs: PathBuf,
    _cloud: Proc,
    _edge: Proc,
    /// The cloud router's port.
    pc: u16,
    /// The edge router's port.
    pe: u16,
}

impl Secured {
    fn start(tag: &str) -> Self {
        let certs = std::env::temp_dir().join(format!("twinmesh-{tag}-{}", std::process::id()));
        let _ = std::fs::remove_dir_all(&certs);
        let c = certs.display().to_string();
        let certs_sh = workspace_root().join("deploy/certs.sh");
        run(certs_sh.to_str().unwrap(), &[&c]);
        // Each router listens on a port its listener chooses and logs it.
        let reached = "Zenoh can be reached at: tls/127.0.0.1:";
        let mut cloud = router(
            "zenohd-cloud",
            "router-cloud.json5",
            &["cloud", "--sites", "a,b"],
            &certs,
            &["--cfg=listen/endpoints:[\"tls/127.0.0.1:0\"]".to_owned()],
        );
        let pc = cloud.logged_port(reached, Duration::from_secs(30));
        let mut edge = router(
            "zenohd-edge-a",
            "router-edge.json5",
            &["edge", "--site", "a"],
            &certs,
            &[
                "--cfg=listen/endpoints:[\"tls/127.0.0.1:0\"]".to_owned(),
                format!("--cfg=connect/endpoints:[\"tls/127.0.0.1:{pc}\"]"),
            ],
        );
        // Clients give up if their router is not there yet: the logged port is a bound
        // listener.
        let pe = edge.logged_port(reached, Duration::from_secs(30));
        Self {
            certs,
            _cloud: cloud,
            _edge: edge,
            pc,
            pe,
        }
    }

    /// twin-core (identity `twin-core`, recording) on the cloud router.
    fn twin(&self) -> Proc {
        Proc::start(
            "twin-core",
            &[
                "--zenoh-config".into(),
                client(&self.certs, "twin-core", self.pc)
                    .display()
                    .to_string(),
                "--record".into(),
                self.certs.join("recording").display().to_string(),
            ],
        )
    }

    /// The edge agent of jetcobot `a-1` (identity `edge-a`) on the edge router.
    fn agent(&self) -> Proc {
        Proc::start(
            "edge-agent",
            &[
                "--kind".into(),
                "jetcobot".into(),
                "--robot".into(),
                "a-1".into(),
                "--zenoh-config".into(),
                client(&self.certs, "edge-a", self.pe).display().to_string(),
            ],
        )
    }
}

#[tokio::test(flavor = "multi_thread")]
async fn only_the_twin_commands_and_each_edge_publishes_only_its_robots() {
    let _serial = twinmesh_tests::serial().await;
    let mesh = Secured::start("security");
    let certs = mesh.certs.clone();
    let (pc, pe) = (mesh.pc, mesh.pe);
    let operator = client(&certs, "operator", pc);
    let edge_a = client(&certs, "edge-a", pe);
    let guest = client(&certs, "guest", pe);
    let _twin = mesh.twin();
    let _agent = mesh.agent();
    let s = zenoh::open(zenoh::Config::from_file(&operator).unwrap())
        .await
        .unwrap();
    let first = wait_for(
        Duration::from_secs(30),
        "a-1 mirrored through both routers",
        || async { state(&s, "a-1").await.filter(|st| st.online) },
    )
    .await;
    println!(
        "a-1 mirrored through mTLS routers, seq {:?}",
        first.counters
    );

    // A guest (read-only) and the edge's own identity cannot e-stop the robot.
    for (who, conf) in [("guest", &guest), ("edge-a", &edge_a)] {
        let (code, out) = intruder(conf, "estop", "a-1");
        assert_eq!(code, 0, "{who}: {out}");
        tokio::time::sleep(Duration::from_millis(500)).await;
        let st = state(&s, "a-1").await.unwrap();
        assert!(
            !st.status.as_ref().is_some_and(|x| x.estop),
            "{who}'s e-stop reached the robot: {st:?}"
        );
    }
    // Neither can they write what the twin learned about a robot: the cloud router's storage
    // keeps nothing of theirs (the twin has executed nothing on a-1, so it holds nothing).
    for (who, conf) in [("guest", &guest), ("edge-a", &edge_a)] {
        let (code, out) = intruder(conf, "poison", "a-1");
        assert_eq!(code, 0, "{who}: {out}");
    }
    tokio::time::sleep(Duration::from_millis(500)).await;
    let stored = s
        .get(keys::twin_learned("a-1", keys::Learned::ServoModel))
        .timeout(Duration::from_secs(2))
        .await
        .unwrap();
    let mut poisoned = Vec::new();
    while let Ok(r) = stored.recv_async().await {
        if let Ok(sample) = r.result() {
            poisoned.push(sample.payload().try_to_string().unwrap().into_owned());
        }
    }
    assert!(
        poisoned.is_empty(),
        "an intruder's servo model was stored: {poisoned:?}"
    );
    // While the twin's identity's is (the storage works through these routers: the check
    // above can fail), and the operator reads it back.
    let twin_id = zenoh::open(zenoh::Config::from_file(client(&certs, "twin-core", pc)).unwrap())
        .await
        .unwrap();
    let key = keys::twin_learned("a-99", keys::Learned::ServoModel);
    twin_id
        .put(&key, "{\"schema\":\"twinmesh.learned_servo_model\"}")
        .await
        .unwrap();
    wait_for(Duration::from_secs(5), "the twin's put stored", || async {
        let replies = s.get(&key).await.ok()?;
        let r = replies.recv_async().await.ok()?;
        r.result().is_ok().then_some(())
    })
    .await;
    let _ = twin_id.close().await;

    // A session without a certificate is not let in at all.
    let no_cert = certs.join("nocert.client.json5");
    let mut conf: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(&edge_a).unwrap()).unwrap();
    let tls = conf["transport"]["link"]["tls"].as_object_mut().unwrap();
    for k in [
        "connect_private_key",
        "connect_certificate",
        "listen_private_key",
        "listen_certificate",
    ] {
        tls.remove(k);
    }
    std::fs::write(&no_cert, conf.to_string()).unwrap();
    let (code, out) = intruder(&no_cert, "estop", "a-1");
    assert_eq!(code, 3, "a session without a certificate opened: {out}");

    // Spoofing: edge-a's identity may not publish another site's robot, a guest not even
    // its own site's.
    let (code, out) = intruder(&edge_a, "spoof", "b-1");
    assert_eq!(code, 0, "{out}");
    let (code, out) = intruder(&guest, "spoof", "a-1");
    assert_eq!(code, 0, "{out}");
    tokio::time::sleep(Duration::from_millis(500)).await;
    assert!(
        state(&s, "b-1").await.is_none(),
        "b-1 was mirrored from edge-a's spoofing"
    );
    let history = twinctl(
        &operator,
        &["--json", "history", "a-1", "joints", "--since", "30s"],
    );
    let spoofed = history
        .stdout
        .lines()
        .filter(|l| l.contains(&format!("\"seq\":{}", 1_000_000_000)))
        .count();
    assert_eq!(spoofed, 0, "spoofed a-1 samples reached the twin");

    // Malformed payloads on a robot's own key are rejected by the twin and counted; an
    // oversized one is dropped by the routers' size limit; a-1 keeps being mirrored.
    let before = wait_for(Duration::from_secs(10), "the twin's stats", || stats(&s)).await;
    let (code, out) = intruder(&edge_a, "garbage", "a-1");
    assert_eq!(code, 0, "{out}");
    let (code, out) = intruder(&edge_a, "oversized", "a-1");
    assert_eq!(code, 0, "{out}");
    let after = wait_for(
        Duration::from_secs(15),
        "the rejections counted",
        || async {
            let st = stats(&s).await?;
            let n: u64 = st.rejected.values().sum();
            (n >= before.rejected.values().sum::<u64>() + 4).then_some(st)
        },
    )
    .await;
    println!("rejected by reason: {:?}", after.rejected);
    assert!(after.rejected.get("not_json").copied().unwrap_or(0) >= 2);
    assert!(
        after
            .rejected
            .get("unsupported_version")
            .copied()
            .unwrap_or(0)
            >= 1
    );
    assert_eq!(
        after.rejected.get("too_large"),
        before.rejected.get("too_large")
    );
    // None of a-1's samples was rejected with the garbage (the rejections are the intruder's
    // alone: counted by reason above). Telemetry travels with congestion control `Drop`: while
    // the routers take the oversized payload apart on two shared cores, a router may drop a
    // sample of a-1 (it did in about one run of five); that is printed, not failed, and a-1
    // must keep being mirrored (below).
    println!(
        "a-1 samples lost in transport during the garbage: {}",
        after.lost - before.lost
    );
    let seq_before = state(&s, "a-1").await.unwrap().counters;
    tokio::time::sleep(Duration::from_millis(300)).await;
    let seq_after = state(&s, "a-1").await.unwrap().counters;
    assert_ne!(seq_before, seq_after, "a-1 is no longer mirrored");

    // The operator's e-stop (through the twin's e-stop service) and the twin's own command
    // (execute) do reach the robot. Through two TLS routers on a machine the whole test
    // suite shares, the controller's confirmation took longer than twinctl's default 2 s,
    // and once (under the full suite, right after the routers took the oversized payload
    // apart) longer than 10 s: it is given 30 s. What this test checks is who may command,
    // not how fast (the e-stop's latency is benchmarked: bench-results/multi-host.md).
    let out = twinctl(&operator, &["estop", "a-1", "--timeout-ms", "30000"]);
    assert!(out.success, "{}{}", out.stdout, out.stderr);
    wait_for(
        Duration::from_secs(15),
        "a-1 e-stopped by the operator",
        || async {
            state(&s, "a-1")
                .await
                .filter(|st| st.status.as_ref().is_some_and(|x| x.estop))
        },
    )
    .await;
    let out = twinctl(
        &operator,
        &["estop", "a-1", "--release", "--timeout-ms", "30000"],
    );
    assert!(out.success, "{}{}", out.stdout, out.stderr);
    // The controller reports the release before the next motion is sent (a trajectory that
    // reaches it while it is still e-stopped is refused).
    wait_for(Duration::from_secs(5), "a-1 released", || async {
        state(&s, "a-1")
            .await
            .filter(|st| st.status.as_ref().is_some_and(|x| !x.estop))
    })
    .await;
    let out = twinctl(
        &operator,
        &[
            "execute",
            "a-1",
            "--goal-joints",
            "0.3,0.2,-0.3,0.1,0.2,0.1",
        ],
    );
    if !out.success {
        let st = stats(&s).await;
        panic!(
            "execute through the twin failed: {}{}\nthe twin's queries answered / refused: {:?}",
            out.stdout,
            out.stderr,
            st.map(|st| (st.queries, st.query_errors))
        );
    }
    let _ = s.close().await;
    let _ = std::fs::remove_dir_all(&certs);
}

/// `secure.py keys`: the queryables by what they do and the put rights, as the routers' rules
/// use them.
fn rights() -> serde_json::Value {
    serde_json::from_str(&run("python3", &["deploy/secure.py", "keys"])).unwrap()
}

fn patterns(v: &serde_json::Value) -> Vec<String> {
    v.as_array()
        .unwrap()
        .iter()
        .map(|p| p.as_str().unwrap().to_owned())
        .collect()
}

/// A key-space pattern as a key expression: every `<placeholder>` chunk a `*`.
fn wild(pattern: &str) -> String {
    pattern
        .split('/')
        .map(|c| if c.starts_with('<') { "*" } else { c })
        .collect::<Vec<_>>()
        .join("/")
}

/// True when one of `grants` includes `key`.
fn granted(grants: &[String], key: &str) -> bool {
    let key = KeyExpr::try_from(key).unwrap();
    grants
        .iter()
        .any(|g| KeyExpr::try_from(g.as_str()).unwrap().includes(&key))
}

/// Keys readable by a query although they are not queryables: the diagnosis (published, and
/// its latest answered) and the learned state (stored, answered by the storage).
fn queried_too(k: &protocol::space::KeySpec) -> bool {
    k.role == Role::Stored || k.pattern == "twin/<robot>/diagnosis"
}

#[test]
fn secure_py_grants_what_protocol_space_says_each_key_does() {
    let r = rights();
    let (read, act, publish) = (
        patterns(&r["read_queries"]),
        patterns(&r["act_queries"]),
        patterns(&r["publish_queries"]),
    );
    let (commands, twin_own, edge) = (
        patterns(&r["commands"]),
        patterns(&r["twin_own"]),
        patterns(&r["edge_telemetry"]),
    );
    for k in SPACE {
        let key = wild(k.pattern);
        let is = |grants: &[String]| granted(grants, &key);
        match k.access {
            // A read-only key is every reader's; an acting or publishing key is never a
            // read-only role's.
            Access::Read => assert!(is(&read) && !is(&act) && !is(&publish), "{key}"),
            Access::Act => assert!(is(&act) && !is(&read) && !is(&publish), "{key}"),
            Access::Publish => assert!(is(&publish) && !is(&read) && !is(&act), "{key}"),
            // Written by one writer; read by every reader where it answers queries.
            Access::Command => assert!(is(&commands) && !is(&read), "{key}"),
            Access::Twin => {
                assert!(is(&twin_own) && !is(&commands), "{key}");
                assert_eq!(is(&read), queried_too(k), "{key}");
            }
            Access::Edge => {
                let site = key.replacen('*', "a-1", 1);
                assert!(
                    granted(
                        &edge
                            .iter()
                            .map(|e| e.replace("<site>", "a"))
                            .collect::<Vec<_>>(),
                        &site
                    ) || key == "fleet/*/alive",
                    "{key}"
                );
                assert!(!is(&commands) && !is(&twin_own) && !is(&read), "{key}");
            }
            Access::Registry => assert!(key.starts_with("analytics/") && !is(&read), "{key}"),
        }
    }
    // No grant without a key behind it: each query pattern covers a key of its kind (the
    // edge agents' caches and the models' versions are not in the key space's table).
    let of = |access: &[Access], also: &dyn Fn(&protocol::space::KeySpec) -> bool| -> Vec<String> {
        SPACE
            .iter()
            .filter(|k| access.contains(&k.access) || also(k))
            .map(|k| wild(k.pattern))
            .collect()
    };
    for (grants, keys_of_kind) in [
        (&read, of(&[Access::Read], &queried_too)),
        (&act, of(&[Access::Act], &|_| false)),
        (&publish, of(&[Access::Publish], &|_| false)),
    ] {
        for g in grants {
            let extra = g.contains("/@adv/") || g.ends_with("/v$*");
            assert!(
                extra
                    || keys_of_kind
                        .iter()
                        .any(|k| granted(std::slice::from_ref(g), k)),
                "{g} grants no key of its kind"
            );
        }
    }
}

/// The roles of the table, with the router each connects to.
const ROLES: [(&str, bool); 6] = [
    ("twin-core", true),
    ("operator", true),
    ("maintenance", true),
    ("analytics", true),
    ("guest", true),
    ("edge-a", false),
];

/// Whether `role` may use a key of `access` (a query of a queryable, a put or a token of the
/// rest), by design.
fn may(role: &str, access: Access) -> bool {
    match access {
        Access::Read => role != "edge-a",
        Access::Act => matches!(role, "twin-core" | "operator" | "maintenance"),
        Access::Publish => matches!(role, "twin-core" | "analytics"),
        Access::Command => matches!(role, "twin-core" | "maintenance"),
        Access::Twin => role == "twin-core",
        Access::Registry => role == "analytics",
        Access::Edge => role == "edge-a",
    }
}

/// A key-space pattern made concrete for the table: robot `robot`, the twin's instance, the
/// registry's gripper model, the joints stream.
fn concrete(pattern: &str, robot: &str) -> String {
    pattern
        .replace("<robot>", robot)
        .replace("<instance>", "twin-core")
        .replace("<name>", "gripper-current")
        .replace("<stream>", "joints")
}

/// Whether a get of `selector` with `payload` is answered at all (a document or an error).
/// Tried three times: a get the routers let through may still lose its reply in a burst of
/// a hundred at once on two shared cores, while a get the routers drop is never answered,
/// however often it is sent.
async fn answered(s: zenoh::Session, selector: String, payload: &'static str) -> bool {
    for _ in 0..3 {
        let Ok(replies) = s
            .get(&selector)
            .payload(payload)
            .timeout(Duration::from_secs(10))
            .await
        else {
            continue;
        };
        if replies.recv_async().await.is_ok() {
            return true;
        }
    }
    false
}

#[tokio::test(flavor = "multi_thread")]
async fn every_role_against_every_acting_key_through_the_routers() {
    let _serial = twinmesh_tests::serial().await;
    let mesh = Secured::start("acl");
    let certs = mesh.certs.clone();
    let mut twin = mesh.twin();
    let _agent = mesh.agent();
    let registry = twinmesh_tests::registry_copy("acl");
    let _registry = Proc::start(
        "cloud-analytics",
        &[
            "--zenoh-config".into(),
            client(&certs, "analytics", mesh.pc).display().to_string(),
            "registry".into(),
            "--dir".into(),
            registry.display().to_string(),
        ],
    );
    let mut sessions = BTreeMap::new();
    for (role, cloud) in ROLES {
        let conf = client(&certs, role, if cloud { mesh.pc } else { mesh.pe });
        sessions.insert(
            role,
            zenoh::open(zenoh::Config::from_file(&conf).unwrap())
                .await
                .unwrap(),
        );
    }
    let twin_id = sessions["twin-core"].clone();
    wait_for(Duration::from_secs(30), "a-1 mirrored", || async {
        state(&twin_id, "a-1").await.filter(|st| st.online)
    })
    .await;
    // The registry's models and the learned state are there to be read.
    wait_for(Duration::from_secs(30), "the registry", || async {
        let r = twin_id
            .get(keys::model("gripper-current", None))
            .timeout(Duration::from_secs(2))
            .await
            .ok()?;
        r.recv_async().await.ok()?.result().is_ok().then_some(())
    })
    .await;
    for what in keys::Learned::ALL {
        twin_id
            .put(keys::twin_learned("a-1", what), "{\"stored\":true}")
            .await
            .unwrap();
    }
    wait_for(
        Duration::from_secs(10),
        "the learned state stored",
        || async {
            let r = twin_id
                .get(keys::twin_learned_robot("a-1"))
                .timeout(Duration::from_secs(2))
                .await
                .ok()?;
            let mut n = 0;
            while let Ok(reply) = r.recv_async().await {
                n += usize::from(reply.result().is_ok());
            }
            (n == keys::Learned::ALL.len()).then_some(())
        },
    )
    .await;

    // Queries: every role on every queryable of the key space (and the keys read by a query),
    // at once; each carries a payload no service takes, so whoever answers refuses it
    // (`bad_request` and the like) and nothing moves. Answered means the routers let it through.
    let mut queries = tokio::task::JoinSet::new();
    for k in SPACE
        .iter()
        .filter(|k| k.role == Role::Queryable || queried_too(k))
    {
        let selector = match concrete(k.pattern, "a-1") {
            h if k.pattern.contains("/history/") => format!("{h}?_time=[now(-5s)..]"),
            c => c,
        };
        let access = if k.role == Role::Queryable {
            k.access
        } else {
            Access::Read
        };
        for (role, _) in ROLES {
            let (s, selector) = (sessions[role].clone(), selector.clone());
            queries.spawn(async move {
                let got = answered(s, selector.clone(), "not a request").await;
                (role, selector, access, got)
            });
        }
    }
    // Puts and tokens: every role on every other key, observed by the twin's identity (which
    // may read everything) at the cloud router. Robots a-9x are nobody's: an allowed command
    // reaches no controller.
    let observer =
        zenoh::open(zenoh::Config::from_file(client(&certs, "twin-core", mesh.pc)).unwrap())
            .await
            .unwrap();
    let seen = std::sync::Arc::new(parking_lot::Mutex::new(BTreeSet::new()));
    let mut subs = Vec::new();
    for ke in ["**", "twin/@core/**", "twin/@learned/**"] {
        let seen = std::sync::Arc::clone(&seen);
        subs.push(
            observer
                .declare_subscriber(ke)
                .callback(move |sample| {
                    let text = sample.payload().try_to_string().unwrap_or_default();
                    if let Some(tag) = text.strip_prefix("acl-test ") {
                        seen.lock().insert(tag.to_owned());
                    }
                })
                .await
                .unwrap(),
        );
    }
    let tokens_seen = std::sync::Arc::new(parking_lot::Mutex::new(BTreeSet::new()));
    let t = std::sync::Arc::clone(&tokens_seen);
    let _tokens_sub = observer
        .liveliness()
        .declare_subscriber("**")
        .callback(move |sample| {
            t.lock().insert(sample.key_expr().as_str().to_owned());
        })
        .await
        .unwrap();
    let _members_sub = {
        let t = std::sync::Arc::clone(&tokens_seen);
        observer
            .liveliness()
            .declare_subscriber("twin/@core/**")
            .callback(move |sample| {
                t.lock().insert(sample.key_expr().as_str().to_owned());
            })
            .await
            .unwrap()
    };
    tokio::time::sleep(Duration::from_secs(1)).await;
    let mut puts = Vec::new();
    let mut tokens = Vec::new();
    for k in SPACE.iter().filter(|k| k.role != Role::Queryable) {
        for (role, _) in ROLES {
            let s = &sessions[role];
            if k.role == Role::Liveliness {
                // Its own robot or instance per role, so the observer tells them apart.
                let key = concrete(
                    &k.pattern.replace("<instance>", &format!("acl-{role}")),
                    &format!("a-96-{role}"),
                );
                tokens.push((
                    role,
                    key.clone(),
                    k.access,
                    s.liveliness().declare_token(key).await.unwrap(),
                ));
                continue;
            }
            let key = concrete(k.pattern, "a-97");
            let tag = format!("{role} {key}");
            s.put(&key, format!("acl-test {tag}")).await.unwrap();
            puts.push((role, key, k.access, tag));
        }
    }
    // What the routers let through arrives (looked for until every allowed put and token is
    // seen, 30 s at most), then a second more for anything they should not have let through.
    let deadline = std::time::Instant::now() + Duration::from_secs(30);
    while std::time::Instant::now() < deadline {
        let puts_in = puts
            .iter()
            .filter(|(role, _, access, _)| may(role, *access))
            .all(|(_, _, _, tag)| seen.lock().contains(tag));
        let tokens_in = tokens
            .iter()
            .filter(|(role, _, access, _)| may(role, *access))
            .all(|(_, key, _, _)| tokens_seen.lock().contains(key));
        if puts_in && tokens_in {
            break;
        }
        tokio::time::sleep(Duration::from_millis(50)).await;
    }
    tokio::time::sleep(Duration::from_secs(1)).await;
    let mut table: Vec<(String, String, bool, bool)> = Vec::new();
    while let Some(r) = queries.join_next().await {
        let (role, selector, access, got) = r.unwrap();
        table.push((
            role.to_owned(),
            format!("get {selector}"),
            may(role, access),
            got,
        ));
    }
    for (role, key, access, tag) in &puts {
        table.push((
            (*role).to_owned(),
            format!("put {key}"),
            may(role, *access),
            seen.lock().contains(tag),
        ));
    }
    for (role, key, access, _) in &tokens {
        table.push((
            (*role).to_owned(),
            format!("token {key}"),
            may(role, *access),
            tokens_seen.lock().contains(key),
        ));
    }
    table.sort();
    let mut wrong = Vec::new();
    for (role, what, expected, got) in &table {
        let word = |b: &bool| if *b { "allowed" } else { "denied" };
        println!("{role:12} {what:55} {}", word(got));
        if expected != got {
            wrong.push(format!(
                "{role} {what}: {} (expected {})",
                word(got),
                word(expected)
            ));
        }
    }
    assert!(
        table.iter().any(|(_, _, e, g)| *e && *g) && table.iter().any(|(_, _, e, g)| !*e && !*g),
        "the table has both outcomes"
    );
    assert!(
        wrong.is_empty(),
        "{} of {} wrong:\n{}",
        wrong.len(),
        table.len(),
        wrong.join("\n")
    );
    drop(tokens);
    drop(subs);

    // Certificates: only routers' may serve TLS (serverAuth), every identity's may connect.
    for (role, _) in ROLES {
        let pem = certs.join(format!("{role}.pem")).display().to_string();
        let ca = certs.join("ca.pem").display().to_string();
        let server = Command::new("openssl")
            .args(["verify", "-purpose", "sslserver", "-CAfile", &ca, &pem])
            .output()
            .unwrap();
        let client_ok = Command::new("openssl")
            .args(["verify", "-purpose", "sslclient", "-CAfile", &ca, &pem])
            .output()
            .unwrap();
        assert!(
            !server.status.success(),
            "{role}'s certificate can serve TLS"
        );
        assert!(
            client_ok.status.success(),
            "{role}'s certificate cannot connect"
        );
    }
    // A client's key cannot pose as a router: a zenohd listening with twin-core's
    // certificate on loopback is refused by a client that trusts the CA.
    let key = certs.join("twin-core.key").display().to_string();
    let pem = certs.join("twin-core.pem").display().to_string();
    let ca = certs.join("ca.pem").display().to_string();
    let mut rogue = Proc::start_program(
        "zenohd-rogue",
        &zenohd(),
        &[
            "-c".into(),
            workspace_root()
                .join("deploy/zenoh/router-edge.json5")
                .display()
                .to_string(),
            "--cfg=listen/endpoints:[\"tls/127.0.0.1:0\"]".into(),
            format!(
                "--cfg=transport/link/tls:{}",
                serde_json::json!({"root_ca_certificate": ca, "listen_private_key": key,
                    "listen_certificate": pem, "enable_mtls": true})
            ),
        ],
    );
    let rogue_port = rogue.logged_port(
        "Zenoh can be reached at: tls/127.0.0.1:",
        Duration::from_secs(30),
    );
    let fooled = client(&certs, "guest", rogue_port);
    let (code, out) = intruder(&fooled, "estop", "a-1");
    assert_eq!(
        code, 3,
        "a client opened a session to a router posing with twin-core's key: {out}"
    );

    // With the twin down, the maintenance identity e-stops a robot directly (confirmed by its
    // controller); the operator cannot, neither through the twin (gone) nor directly.
    twin.kill_now();
    let operator = client(&certs, "operator", mesh.pc);
    let maintenance = client(&certs, "maintenance", mesh.pc);
    let out = twinctl(&operator, &["estop", "a-1"]);
    assert!(
        !out.success,
        "the operator's e-stop without a twin: {}",
        out.stdout
    );
    let out = twinctl(&operator, &["estop", "a-1", "--direct"]);
    assert!(!out.success, "the operator's direct e-stop: {}", out.stdout);
    let out = twinctl(
        &maintenance,
        &[
            "--json",
            "estop",
            "a-1",
            "--direct",
            "--timeout-ms",
            "30000",
        ],
    );
    assert!(out.success, "{}{}", out.stdout, out.stderr);
    assert!(
        out.stderr.contains("bypassing the twin"),
        "not logged: {}",
        out.stderr
    );
    let doc: serde_json::Value = serde_json::from_str(out.stdout.trim()).unwrap();
    assert_eq!(doc["estop"], true, "{doc}");
    assert_eq!(doc["direct"], true, "{doc}");
    println!("maintenance e-stop with the twin down: {doc}");
    let out = twinctl(
        &maintenance,
        &[
            "estop",
            "a-1",
            "--direct",
            "--release",
            "--timeout-ms",
            "30000",
        ],
    );
    assert!(out.success, "{}{}", out.stdout, out.stderr);
    for (_, s) in sessions {
        let _ = s.close().await;
    }
    let _ = observer.close().await;
    let _ = std::fs::remove_dir_all(&certs);
    let _ = std::fs::remove_dir_all(&registry);
}
