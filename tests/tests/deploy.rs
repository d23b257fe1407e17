//! (Integration tests unwrap freely: a panic is the failure report.)
#![allow(clippy::unwrap_used)]
//! The deployment files: the systemd units pass `systemd-analyze verify` (in a root of their
//! own, with stand-ins for the binaries), and `deploy.py plan` on the example topology gives
//! every service its keys and the cloud router its storage. The compose file's secured mesh
//! runs from what `deploy/secure.py compose` makes, without a container engine (none runs on
//! the machines these tests run on): `tests/python/compose_run.py` in a network and mount
//! namespace of its own.

use std::path::Path;
use std::process::Command;

use twinmesh_tests::workspace_root;

fn copy_dir(from: &Path, to: &Path) {
    std::fs::create_dir_all(to).unwrap();
    for e in std::fs::read_dir(from).unwrap() {
        let e = e.unwrap();
        let target = to.join(e.file_name());
        let ty = e.file_type().unwrap();
        if ty.is_dir() {
            copy_dir(&e.path(), &target);
        } else if ty.is_symlink() {
            let link = std::fs::read_link(e.path()).unwrap();
            let _ = std::os::unix::fs::symlink(link, target);
        } else {
            std::fs::copy(e.path(), target).unwrap();
        }
    }
}

#[test]
fn the_systemd_units_verify() {
    let root = std::env::temp_dir().join(format!("twinmesh-units-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&root);
    // systemd's own units (targets the ours depend on), ours, and executable stand-ins.
    copy_dir(
        Path::new("/usr/lib/systemd/system"),
        &root.join("usr/lib/systemd/system"),
    );
    let units = workspace_root().join("deploy/systemd");
    let mut names = Vec::new();
    std::fs::create_dir_all(root.join("etc/systemd/system")).unwrap();
    for e in std::fs::read_dir(&units).unwrap() {
        let name = e.unwrap().file_name().into_string().unwrap();
        if let Some(stem) = name.strip_suffix(".service") {
            std::fs::copy(
                units.join(&name),
                root.join("etc/systemd/system").join(&name),
            )
            .unwrap();
            names.push(if stem.ends_with('@') {
                format!("{stem}a.service")
            } else {
                name.clone()
            });
        }
    }
    assert_eq!(names.len(), 4, "{names:?}");
    let bin = root.join("usr/local/bin");
    std::fs::create_dir_all(&bin).unwrap();
    for b in [
        "twin-core",
        "edge-agent",
        "cloud-analytics",
        "twinmesh-router",
        "zenohd",
    ] {
        std::fs::write(bin.join(b), "#!/bin/sh\n").unwrap();
        Command::new("chmod")
            .arg("+x")
            .arg(bin.join(b))
            .status()
            .unwrap();
    }
    let out = Command::new("systemd-analyze")
        .arg("verify")
        .arg(format!("--root={}", root.display()))
        .args(["--man=no", "--generators=no"])
        .args(&names)
        .output()
        .unwrap_or_else(|e| panic!("systemd-analyze (Debian's systemd): {e}"));
    let text = twinmesh_tests::combined(&out);
    assert!(out.status.success() && text.trim().is_empty(), "{text}");
    // Every unit is hardened the same way.
    for name in &names {
        let file = name.replace("@a.", "@.");
        let unit = std::fs::read_to_string(units.join(&file)).unwrap();
        for line in [
            "ProtectSystem=strict",
            "ReadWritePaths=/var/lib/twinmesh",
            "PrivateTmp=yes",
            "NoNewPrivileges=yes",
            "StartLimitBurst=10",
            "User=twinmesh",
        ] {
            assert!(unit.lines().any(|l| l == line), "{file} lacks {line}");
        }
    }
    let _ = std::fs::remove_dir_all(&root);
}

#[test]
fn the_secure_install_gives_each_service_its_keys_and_the_cloud_router_its_storage() {
    let dir = twinmesh_tests::scratch_dir("deploy");
    let topology = dir.join("topology.json");
    std::fs::copy(
        workspace_root().join("deploy/topology.example.json"),
        &topology,
    )
    .unwrap();
    let out = twinmesh_tests::run_ok(
        Command::new("python3")
            .arg(workspace_root().join("deploy/deploy.py"))
            .arg(&topology)
            .arg("plan"),
    );
    let plan = String::from_utf8_lossy(&out.stdout).into_owned();
    let hosts = plan
        .lines()
        .filter(|l| l.contains("useradd --system"))
        .count();
    assert_eq!(hosts, 3, "{plan}");
    // Each host's keys, once copied, belong to the services' user and only to it.
    let copies = plan
        .lines()
        .filter(|l| l.starts_with("scp ") && l.contains(":/etc/twinmesh/certs/"))
        .count();
    let owned = plan
        .lines()
        .filter(|l| {
            l.contains("chown twinmesh /etc/twinmesh/certs/*")
                && l.contains("chmod 600 /etc/twinmesh/certs/*.key")
        })
        .count();
    assert_eq!((copies, owned), (3, 3), "{plan}");
    // The cloud router gets the storage plugins and a directory for them.
    assert_eq!(
        plan.lines()
            .filter(|l| l.contains("libzenoh_backend_fs.so") && l.contains(":/usr/local/lib/"))
            .count(),
        1,
        "{plan}"
    );
    assert!(
        plan.contains("ZENOH_BACKEND_FS_ROOT=/var/lib/twinmesh/storage"),
        "{plan}"
    );
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn the_compose_files_secured_mesh_runs_from_what_secure_py_makes() {
    let dir = std::env::temp_dir().join(format!("twinmesh-compose-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    let secure = dir.join("secure");
    twinmesh_tests::run_ok(
        Command::new("python3")
            .arg(workspace_root().join("deploy/secure.py"))
            .args(["compose", "--out"])
            .arg(&secure),
    );
    // Each service's directory holds the CA and its own identity only.
    for (service, identity) in [
        ("router-cloud", "router-cloud"),
        ("router-edge-a", "router-edge-a"),
        ("twin-core", "twin-core"),
        ("registry", "analytics"),
        ("agents", "edge-a"),
        ("twinctl", "operator"),
    ] {
        let mut files: Vec<String> = std::fs::read_dir(secure.join(service))
            .unwrap()
            .map(|e| e.unwrap().file_name().into_string().unwrap())
            .filter(|f| Path::new(f).extension().is_some_and(|x| x == "key"))
            .collect();
        files.sort();
        assert_eq!(files, [format!("{identity}.key")], "{service}");
    }
    let zenohd = twinmesh_tests::zenohd().display().to_string();
    let out = Command::new("unshare")
        .args(["--net", "--mount", "python3"])
        .arg(workspace_root().join("tests/python/compose_run.py"))
        .arg("--compose")
        .arg(workspace_root().join("deploy/compose.yaml"))
        .arg("--secure")
        .arg(&secure)
        .arg("--bin")
        .arg(workspace_root().join("target/debug"))
        .args(["--zenohd", &zenohd, "--plugins"])
        .arg(twinmesh_tests::zenoh_plugins_dir())
        .arg("--state")
        .arg(dir.join("state"))
        .env("TWINMESH_HTTP_TOKEN", "compose-test-token-0123456789")
        .output()
        .unwrap();
    let text = twinmesh_tests::combined(&out);
    println!("{text}");
    assert!(
        out.status.success() && text.contains("compose mesh: ok"),
        "the compose mesh did not work (logs in {}):\n{text}",
        dir.join("state/logs").display()
    );
    assert!(
        text.contains("robots online through the compose mesh: 5"),
        "{text}"
    );
    let _ = std::fs::remove_dir_all(&dir);
}
