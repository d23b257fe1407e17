//! (Integration tests unwrap freely: a panic is the failure report; each test is one scenario.)
#![allow(clippy::unwrap_used, clippy::too_many_lines)]
//! Rights go by what a key does (`protocol::space::Access`): one test checks `secure.py`'s
//! lists against the key space, another tries every role on every key that acts (and every
//! key that reads) through the secured routers (`twinmesh_tests::secured`), and what the
//! certificates let an identity pose as.

use std::collections::{BTreeMap, BTreeSet};
use std::process::Command;
use std::time::Duration;

use protocol::keys;

use protocol::space::{Access, Role, SPACE};
use twinmesh_tests::secured::{client, intruder, run, state, twinctl, Secured};
use twinmesh_tests::{wait_for, workspace_root, zenohd, Proc};
use zenoh::key_expr::KeyExpr;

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
/// registry's gripper model, the joints stream, the agent's robot model and one of its files.
fn concrete(pattern: &str, robot: &str) -> String {
    pattern
        .replace("<robot>", robot)
        .replace("<instance>", "twin-core")
        .replace("<name>", "gripper-current")
        .replace("<stream>", "joints")
        .replace("<model>", "jetcobot")
        .replace("<path>", "model.toml")
}

/// Every key a query reads or acts on (the queryables and the keys read by a query), as a
/// selector on robot a-1, with what its use is.
fn queried() -> Vec<(String, Access)> {
    SPACE
        .iter()
        .filter(|k| k.role == Role::Queryable || queried_too(k))
        .map(|k| {
            let selector = match concrete(k.pattern, "a-1") {
                h if k.pattern.contains("/history/") => format!("{h}?_time=[now(-5s)..]"),
                c => c,
            };
            let access = if k.role == Role::Queryable {
                k.access
            } else {
                Access::Read
            };
            (selector, access)
        })
        .collect()
}

/// Whether a get of `selector` with `payload` is answered at all (a document or an error).
/// Tried three times: a get the routers let through may still lose its reply in a burst of
/// a hundred at once on two shared cores, while a get the routers drop is never answered
/// by a service, however often it is sent.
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
        // A reply from a service: a get dropped on its way ends in a `Timeout` error (from
        // the session or a router that forwarded it), which no service sends.
        while let Ok(reply) = replies.recv_async().await {
            let timeout = reply
                .result()
                .err()
                .is_some_and(|e| e.payload().to_bytes().as_ref() == b"Timeout");
            if !timeout {
                return true;
            }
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

    // Queries: every role on every queryable of the key space (and the keys read by a query);
    // each carries a payload no service takes, so whoever answers refuses it (`bad_request`
    // and the like) and nothing moves. Answered means the routers let it through. A client
    // session sends a get only to a router that declared a matching queryable to it, and the
    // routers declare the twin's queryables to each session in its own time: the allowed gets
    // are tried until answered (30 s at most), all at once; then the refused ones, three times
    // each, on sessions that know every queryable their rights let them see.
    let mut table: Vec<(String, String, bool, bool)> = Vec::new();
    for allowed in [true, false] {
        let mut queries = tokio::task::JoinSet::new();
        for (selector, access) in queried() {
            for (role, _) in ROLES.into_iter().filter(|(r, _)| may(r, access) == allowed) {
                let (s, selector) = (sessions[role].clone(), selector.clone());
                queries.spawn(async move {
                    let deadline = std::time::Instant::now() + Duration::from_secs(30);
                    let mut got = answered(s.clone(), selector.clone(), "not a request").await;
                    while allowed && !got && std::time::Instant::now() < deadline {
                        tokio::time::sleep(Duration::from_millis(200)).await;
                        got = answered(s.clone(), selector.clone(), "not a request").await;
                    }
                    (role, selector, got)
                });
            }
        }
        while let Some(r) = queries.join_next().await {
            let (role, selector, got) = r.unwrap();
            table.push((role.to_owned(), format!("get {selector}"), allowed, got));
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
