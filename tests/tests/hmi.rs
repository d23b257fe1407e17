//! (Integration tests unwrap freely: a panic is the failure report; each test is one scenario.)
#![allow(clippy::unwrap_used, clippy::too_many_lines)]
//! The web HMI in a real headless Chromium (Debian's `chromium`, driven by `playwright-core`
//! from `tests/web`, both installed by `.ci/run`): the page loads with no console errors and
//! no request off the twin's host, the 3D canvas draws more than its background, the charts
//! hold the recorder's history, values update,
//! plan / rehearse / execute / adaptive clamping / teleoperation go through the twin's services and show their
//! errors, the status shows a rehearsed wiring task and the rail's motion, the fleet view
//! lists and filters 100+ robots, and pressing E-STOP halts the
//! emulated robot (checked here, over Zenoh, on the twin's mirror). The twin runs with an
//! operator (`--http-users`): without the token the API refuses every control (checked with
//! plain HTTP requests), and the browser logs in on the page's form first.

use std::path::Path;
use std::time::Duration;

use protocol::keys;
use protocol::messages::twin::TwinState;
use twinmesh_tests::{session, twin_state, wait_for, Mesh};

const FLEET: usize = 100;

#[tokio::test(flavor = "multi_thread")]
async fn the_web_page_shows_the_twin_and_its_controls_reach_the_robots() {
    let _serial = twinmesh_tests::serial().await;
    let web = Path::new(env!("CARGO_MANIFEST_DIR")).join("web");
    assert!(
        web.join("node_modules/playwright-core").is_dir(),
        "tests/web needs its npm packages: npm ci --prefix tests/web (.ci/run does it)"
    );
    let http_any = "127.0.0.1:0";
    let record = std::env::temp_dir().join(format!("twinmesh-hmi-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&record);
    // The page's operator (`--http-users`): nothing but the page's files without the token.
    let users = std::env::temp_dir().join(format!("twinmesh-hmi-users-{}", std::process::id()));
    std::fs::write(&users, format!("# operators\nalice {TOKEN}\n")).unwrap();
    let mut mesh = Mesh::twin_with(&[
        "--http",
        http_any,
        "--http-users",
        users.to_str().unwrap(),
        "--record",
        record.to_str().unwrap(),
    ]);
    // The page's port, as its listener got it.
    let http = format!(
        "127.0.0.1:{}",
        mesh.procs[0].logged_port("web HMI at http://127.0.0.1:", Duration::from_secs(30))
    );
    for kind in ["wiring7", "jackal", "jetcobot", "ur5"] {
        mesh.agent(kind, &format!("{kind}-1"), &[]);
    }
    mesh.agent("jackal", "fleet", &["--count", &FLEET.to_string()]);
    // The model registry on the committed models (read only: nothing is published).
    let models = Path::new(env!("CARGO_MANIFEST_DIR")).join("../data/models");
    mesh.procs.push(mesh.registry(&models));
    let s = session(&mesh.endpoint()).await;
    wait_for(
        Duration::from_secs(30),
        "the twin mirrors every robot",
        || async {
            let replies =
                meshlink::query::get::<TwinState>(&s, keys::TWIN_STATE_ALL, Duration::from_secs(2))
                    .await
                    .ok()?;
            (replies.len() >= FLEET + 4).then_some(())
        },
    )
    .await;

    // A rehearsed wiring task (nothing moves): the page shows it in the arm's status.
    let blueprint =
        Path::new(env!("CARGO_MANIFEST_DIR")).join("../deploy/blueprints/harness-a.toml");
    let wire = mesh.tool(
        "twinctl",
        &[
            "--json",
            "wire",
            "wiring7-1",
            "--blueprint",
            &blueprint.display().to_string(),
            "--rehearse-only",
        ],
        Duration::from_secs(300),
    );
    assert!(wire.success, "{}{}", wire.stdout, wire.stderr);

    // Without the token no request can e-stop, execute or teleoperate (the robots stay as
    // they are); with it as a bearer header the API answers.
    for (path, body) in [
        ("/api/robots/wiring7-1/estop", "{}"),
        ("/api/estop-all", ""),
        (
            "/api/robots/jetcobot-1/execute",
            r#"{"goal":{"joints":[0.3,0.2,-0.3,0.1,0.2,0.1]}}"#,
        ),
        (
            "/api/robots/jackal-1/twist",
            r#"{"linear":0.5,"angular":0}"#,
        ),
    ] {
        let (status, reply) = twinmesh_tests::http_request(&http, "POST", path, "", body);
        assert_eq!(status, 401, "{path}: {reply}");
        assert!(reply.contains("\"unauthorized\""), "{reply}");
    }
    let (status, _) = twinmesh_tests::http_request(&http, "GET", "/api/robots", "", "");
    assert_eq!(status, 401);
    let (status, reply) = twinmesh_tests::http_request(
        &http,
        "GET",
        "/api/info",
        &format!("Authorization: Bearer {TOKEN}\r\n"),
        "",
    );
    assert_eq!(status, 200, "{reply}");
    tokio::time::sleep(Duration::from_millis(500)).await;
    for robot in ["wiring7-1", "jetcobot-1", "jackal-1"] {
        let st = twin_state(&s, robot).await.unwrap();
        assert!(
            !st.status
                .as_ref()
                .is_some_and(|x| x.estop || x.trajectory.is_some()),
            "{robot} was commanded without a token: {:?}",
            st.status
        );
        assert!(
            st.twist.is_none_or(|t| t.linear.abs() < 0.05),
            "{robot} drives: {:?}",
            st.twist
        );
    }

    let shot = Path::new(env!("CARGO_TARGET_TMPDIR")).join("hmi-screenshot.png");
    let url = format!("http://{http}/");
    let fleet = (FLEET + 4).to_string();
    let shot_arg = shot.to_string_lossy();
    let (report, succeeded) = twinmesh_tests::hmi_mjs(
        &[
            url.as_str(),
            "wiring7-1",
            "jackal-1",
            &fleet,
            &shot_arg,
            "ur5-1",
            TOKEN,
        ],
        Duration::from_secs(240),
    )
    .await;
    println!("{}", serde_json::to_string_pretty(&report).unwrap());
    assert!(
        succeeded,
        "the browser test failed at `{}`: {}\nconsole errors: {}\nforeign requests: {}",
        report["failed"], report["detail"], report["console_errors"], report["foreign_requests"]
    );
    assert_eq!(report["console_errors"], serde_json::json!([]));
    assert!(report["fleet_rows"].as_u64().unwrap() >= (FLEET + 4) as u64);
    // The UR5 (the fourth kind) is drawn from its URDF with every link and planned for.
    let ur5 = &report["second_arm"];
    assert_eq!(ur5["kind"], "ur5", "{ur5}");
    assert_eq!(ur5["drawn_links"], ur5["model_links"], "{ur5}");
    assert!(ur5["model_links"].as_u64().unwrap() >= 7, "{ur5}");
    assert!(ur5["plan"].as_str().unwrap().starts_with("plan: "), "{ur5}");
    assert_eq!(report["filtered_rows"], 1);
    assert!(
        report["canvas"]["non_background_fraction"]
            .as_f64()
            .unwrap()
            > 0.01
    );
    assert!(report["service_error_shown"]
        .as_str()
        .unwrap()
        .contains("outside"));
    assert!(report["execute_result"]
        .as_str()
        .unwrap()
        .contains("aborted: e-stop"));
    assert!(report["clamp"]
        .as_str()
        .unwrap()
        .contains("gripper-current v"));
    assert!(report["gripper_prediction"]
        .as_str()
        .unwrap()
        .contains("mA"));
    assert!(report["history_span_s"].as_f64().unwrap() > 5.0);
    let task = report["wiring_task"].as_str().unwrap();
    assert!(
        task.contains("harness-a done") && task.contains("100 %"),
        "{task}"
    );
    assert!(report["rail_status"].as_str().unwrap().contains("m/s"));
    assert!(shot.is_file(), "the screenshot {}", shot.display());
    println!("screenshot: {}", shot.display());
    let plan_shot = std::path::PathBuf::from(report["plan_screenshot"].as_str().unwrap());
    assert!(
        plan_shot.is_file(),
        "the plan screenshot {}",
        plan_shot.display()
    );
    // The README's picture of the web HMI (TWINMESH_REFRESH_PICTURES=1 replaces it).
    if std::env::var_os("TWINMESH_REFRESH_PICTURES").is_some() {
        let to = twinmesh_tests::workspace_root().join("docs/src/images/hmi.png");
        std::fs::copy(&plan_shot, &to).unwrap();
        println!("picture refreshed: {}", to.display());
    }

    // The emulated robot halted: e-stop engaged in its controller, and it does not move.
    let a = wait_for(Duration::from_secs(5), "wiring7-1 e-stopped", || async {
        twin_state(&s, "wiring7-1")
            .await
            .filter(|st| st.status.as_ref().is_some_and(|x| x.estop))
    })
    .await;
    tokio::time::sleep(Duration::from_millis(500)).await;
    let b = twin_state(&s, "wiring7-1").await.unwrap();
    let moved = a
        .joints
        .position
        .iter()
        .zip(&b.joints.position)
        .map(|(x, y)| (x - y).abs())
        .fold(0.0, f64::max);
    assert!(
        moved < 1e-3,
        "the e-stopped robot still moves: {moved} in 0.5 s"
    );
    assert!(b.joints.velocity.iter().all(|v| v.abs() < 1e-3));
    drop(mesh);
    let _ = std::fs::remove_dir_all(&record);
    let _ = std::fs::remove_file(&users);
}

/// The operator's token in this test.
const TOKEN: &str = "hmi-test-token-0123456789";

/// The HMI over TLS with the deploy certificates (`deploy/certs.sh`): Python's own TLS client
/// (the standard library's `ssl`, verifying against the deploy CA) gets the API with the token
/// and a `Secure` session cookie, not without; plain HTTP gets no page; a key that is not a
/// key stops twin-core with an error naming the file.
#[tokio::test(flavor = "multi_thread")]
async fn the_hmi_serves_tls_with_the_deploy_certificates() {
    let _serial = twinmesh_tests::serial().await;
    let dir = std::env::temp_dir().join(format!("twinmesh-hmi-tls-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    let certs_sh = twinmesh_tests::workspace_root().join("deploy/certs.sh");
    // A web server's certificate (serverAuth, the address, its own CA): the mesh's identities
    // are clients and cannot serve TLS.
    twinmesh_tests::run_ok(
        std::process::Command::new(&certs_sh)
            .arg(&dir)
            .arg("web:twin-core=127.0.0.1"),
    );
    let users = dir.join("users");
    std::fs::write(&users, format!("alice {TOKEN}\n")).unwrap();
    let (cert, key) = (dir.join("web-twin-core.pem"), dir.join("web-twin-core.key"));
    let path = |p: &Path| p.to_str().unwrap().to_owned();
    let mut mesh = Mesh::twin_with(&[
        "--http",
        "127.0.0.1:0",
        "--http-users",
        &path(&users),
        "--http-tls-cert",
        &path(&cert),
        "--http-tls-key",
        &path(&key),
    ]);
    let port = mesh.procs[0].logged_port("web HMI at https://127.0.0.1:", Duration::from_secs(30));
    let client = r#"
import http.client, json, ssl, sys
port, ca, token = int(sys.argv[1]), sys.argv[2], sys.argv[3]
ctx = ssl.create_default_context(cafile=ca)
def call(method, path, headers=None, body=None):
    c = http.client.HTTPSConnection("127.0.0.1", port, context=ctx, timeout=10)
    c.request(method, path, body=body, headers=headers or {})
    r = c.getresponse()
    return r.status, r.getheader("Set-Cookie") or "", r.read().decode()
out = {
    "tls": ssl.OPENSSL_VERSION,
    "info": call("GET", "/api/info", {"Authorization": "Bearer " + token})[0],
    "no_token": call("POST", "/api/robots/x/estop", body="{}")[0],
    "login": call("POST", "/api/login", {"Content-Type": "application/json"},
                  json.dumps({"token": token})),
}
print(json.dumps(out))
"#;
    let out = twinmesh_tests::run_ok(std::process::Command::new("python3").args([
        "-c",
        client,
        &port.to_string(),
        &path(&dir.join("web-ca.pem")),
        TOKEN,
    ]));
    let text = String::from_utf8_lossy(&out.stdout);
    let r: serde_json::Value = serde_json::from_str(text.trim()).unwrap();
    println!("{r}");
    assert_eq!(r["info"], 200, "{r}");
    assert_eq!(r["no_token"], 401, "{r}");
    assert_eq!(r["login"][0], 200, "{r}");
    let cookie = r["login"][1].as_str().unwrap();
    assert!(
        cookie.contains("; Secure") && cookie.contains("HttpOnly"),
        "{cookie}"
    );
    // Plain HTTP on the TLS port: no HTTP answer.
    let (status, _) =
        twinmesh_tests::http_request(&format!("127.0.0.1:{port}"), "GET", "/api/info", "", "");
    assert_eq!(status, 0);
    drop(mesh);

    // A key file that holds no key: twin-core stops, naming it.
    let out = twinmesh_tests::run(
        "twin-core",
        &[
            "--listen".into(),
            twinmesh_tests::endpoint(0),
            "--http".into(),
            "127.0.0.1:0".into(),
            "--http-tls-cert".into(),
            path(&cert),
            "--http-tls-key".into(),
            path(&cert),
        ],
        Duration::from_secs(30),
    )
    .unwrap();
    assert!(!out.success);
    assert!(
        out.stderr.contains("--http-tls-key") && out.stderr.contains("twin-core.pem"),
        "{}",
        out.stderr
    );
    let _ = std::fs::remove_dir_all(&dir);
}
