//! (Integration tests unwrap freely: a panic is the failure report.)
#![allow(clippy::unwrap_used)]
//! twin-core and edge-agent in process, as mini-redis tests its server: the library `run`
//! functions the binaries wrap, started on port 0 (each listener takes the port it gets; the
//! test learns its own session's from Zenoh), stopped through their `shutdown` futures.

use std::time::Duration;

use meshlink::ZenohArgs;
use protocol::messages::twin::TwinState;
use protocol::RobotKind;
use twinmesh_tests::wait_for;

const ANY_PORT: &str = "tcp/127.0.0.1:0";

/// The test's own session, listening on a port its listener chose: the session and that
/// endpoint.
async fn hub() -> (zenoh::Session, String) {
    let s = meshlink::open_session(&ZenohArgs::listen_on(ANY_PORT))
        .await
        .unwrap();
    let endpoint = meshlink::listening(&s)
        .await
        .into_iter()
        .find(|e| e.starts_with("tcp/127.0.0.1:"))
        .unwrap_or_else(|| panic!("the test's session listens on no 127.0.0.1 endpoint"));
    assert!(!endpoint.ends_with(":0"), "{endpoint}: the bound port");
    (s, endpoint)
}

fn args(connect: &str) -> ZenohArgs {
    ZenohArgs {
        connect: vec![connect.to_owned()],
        listen: vec![ANY_PORT.to_owned()],
        ..ZenohArgs::default()
    }
}

#[tokio::test(flavor = "multi_thread")]
async fn the_nodes_run_in_process_on_port_zero_and_stop_on_shutdown() {
    let (s, hub_endpoint) = hub().await;
    let (stop_twin, twin_stopped) = tokio::sync::oneshot::channel::<()>();
    let (stop_agent, agent_stopped) = tokio::sync::oneshot::channel::<()>();
    let twin = tokio::spawn(twin_core::run(
        twin_core::TwinConfig::new(args(&hub_endpoint)),
        async {
            let _ = twin_stopped.await;
        },
    ));
    let mut agent_config = edge_agent::AgentConfig::new(RobotKind::Ur5, "ip-1");
    agent_config.zenoh = args(&hub_endpoint);
    agent_config.seed = 9;
    let agent = tokio::spawn(edge_agent::run(agent_config, async {
        let _ = agent_stopped.await;
    }));

    // The twin mirrors the agent's robot: the two found each other through the test's
    // session (gossip), every listener on a port it chose.
    let state: TwinState = wait_for(
        Duration::from_secs(30),
        "the in-process twin mirrors the in-process agent's ur5",
        || async {
            meshlink::query::get_one::<TwinState>(
                &s,
                &protocol::keys::twin_state("ip-1"),
                Duration::from_secs(1),
            )
            .await
            .ok()
            .filter(|st| st.online && st.status.is_some())
        },
    )
    .await;
    assert_eq!(state.kind, RobotKind::Ur5);
    // At home, within the emulator's position noise.
    let home = RobotKind::Ur5.description().home();
    for (a, b) in state.joints.position.iter().zip(&home) {
        assert!((a - b).abs() < 1e-3, "{:?}", state.joints.position);
    }

    // A clean stop: each `run` returns Ok once its shutdown resolves.
    stop_agent.send(()).unwrap();
    let r = tokio::time::timeout(Duration::from_secs(15), agent)
        .await
        .expect("edge-agent's run returns within 15 s of its shutdown")
        .unwrap();
    assert!(r.is_ok(), "{r:?}");
    stop_twin.send(()).unwrap();
    let r = tokio::time::timeout(Duration::from_secs(15), twin)
        .await
        .expect("twin-core's run returns within 15 s of its shutdown")
        .unwrap();
    assert!(r.is_ok(), "{r:?}");
}

#[tokio::test(flavor = "multi_thread")]
async fn a_bad_configuration_is_refused_before_any_session_opens() {
    let mut config = twin_core::TwinConfig::new(ZenohArgs::listen_on(ANY_PORT));
    config.safety.collision_radius_m = -1.0;
    let e = twin_core::run(config, std::future::pending::<()>())
        .await
        .unwrap_err();
    assert!(e.to_string().contains("--collision-radius-m -1"), "{e}");
    let mut agent = edge_agent::AgentConfig::new(RobotKind::Jackal, "bad id/1");
    agent.zenoh = ZenohArgs::listen_on(ANY_PORT);
    let e = edge_agent::run(agent, std::future::pending::<()>())
        .await
        .unwrap_err();
    assert!(e.to_string().contains("robot"), "{e}");
}
