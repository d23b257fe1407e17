//! The robot data files stay consistent.

#[test]
fn committed_urdf_files_are_what_the_generator_writes() {
    let script = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../robots/gen_urdf.py");
    twinmesh_tests::run_ok(
        std::process::Command::new("python3")
            .arg(&script)
            .arg("--check"),
    );
}

#[tokio::test(flavor = "multi_thread")]
async fn the_gripper_data_set_is_collected_through_the_mesh_and_exported() {
    let _g = twinmesh_tests::serial().await;
    // The damage runs would trip the twin's over-current interlock: the experiment runs with
    // the interlocks off (with them on, it stops with a clear error, checked below; without
    // them the twin refuses wiring tasks, also checked).
    let mut mesh = twinmesh_tests::Mesh::twin_with(&["--no-interlocks"]);
    mesh.agent("wiring7", "w-data", &[]);
    let s = twinmesh_tests::session(&mesh.endpoint()).await;
    twinmesh_tests::wait_for(
        std::time::Duration::from_secs(10),
        "w-data mirrored",
        || async {
            meshlink::query::get_one::<protocol::messages::twin::TwinState>(
                &s,
                &protocol::keys::twin_state("w-data"),
                std::time::Duration::from_secs(1),
            )
            .await
            .ok()
            .filter(|st| st.gripper.is_some())
        },
    )
    .await;
    let dir = std::env::temp_dir().join(format!("twinmesh-{}-gripper", std::process::id()));
    let out = mesh.tool(
        "cloud-analytics",
        &[
            "dataset",
            "collect",
            "gripper",
            "--robot",
            "w-data",
            "--dir",
            dir.to_str().unwrap(),
            "--diameters-mm",
            "0.5,3.5",
            "--openings-pct",
            "10,100",
            "--samples",
            "5",
        ],
        std::time::Duration::from_secs(60),
    );
    assert!(out.success, "{}{}", out.stdout, out.stderr);
    assert!(
        out.stdout.contains("4 runs, 1 above 55 mA"),
        "{}",
        out.stdout
    );
    let csv = dir.join("export.csv");
    let out = mesh.tool(
        "cloud-analytics",
        &[
            "dataset",
            "export",
            "gripper",
            "--dir",
            dir.to_str().unwrap(),
            "--out",
            csv.to_str().unwrap(),
        ],
        std::time::Duration::from_secs(10),
    );
    assert!(out.success, "{}", out.stderr);
    let text = std::fs::read_to_string(&csv).unwrap();
    let lines: Vec<&str> = text.lines().collect();
    assert_eq!(lines[0], "diameter_mm,opening_pct,label");
    assert_eq!(lines.len(), 4, "{text}");
    // Thin cable, nearly closed jaws: squeezed a little (13 mA nominal: the idle 10.8 plus the
    // 0.3 mm squeeze through insulation and pads); thick cable squeezed hard: left out.
    let first: Vec<f64> = lines[1].split(',').map(|v| v.parse().unwrap()).collect();
    assert!((first[2] - 13.0).abs() < 1.5, "{text}");
    let _ = std::fs::remove_dir_all(&dir);
    wiring_is_refused_without_interlocks(&mesh, "w-data");
    drop(mesh);

    let mut mesh = twinmesh_tests::Mesh::twin();
    mesh.agent("wiring7", "w-data2", &[]);
    tokio::time::sleep(std::time::Duration::from_secs(2)).await;
    let out = mesh.tool(
        "cloud-analytics",
        &[
            "dataset",
            "collect",
            "gripper",
            "--robot",
            "w-data2",
            "--dir",
            dir.to_str().unwrap(),
            "--diameters-mm",
            "3.5",
            "--openings-pct",
            "10,100",
        ],
        std::time::Duration::from_secs(60),
    );
    assert!(!out.success);
    assert!(
        out.stderr.contains("e-stopped during run") && out.stderr.contains("--no-interlocks"),
        "{}",
        out.stderr
    );
    assert!(!dir.join("gripper.csv").exists(), "nothing saved");
}

/// A twin without interlocks refuses to dispatch a wiring task (it clamps cables).
fn wiring_is_refused_without_interlocks(mesh: &twinmesh_tests::Mesh, robot: &str) {
    let blueprint = twinmesh_tests::workspace_root().join("deploy/blueprints/harness-a.toml");
    let out = mesh.twinctl(&[
        "wire",
        robot,
        "--blueprint",
        &blueprint.display().to_string(),
    ]);
    assert!(!out.success);
    assert!(
        out.stderr.contains("interlocks_off") && out.stderr.contains("--no-interlocks"),
        "{}",
        out.stderr
    );
}

#[tokio::test(flavor = "multi_thread")]
async fn drive_fault_windows_are_collected_from_a_fleet_as_bench_episodes_and_reproduce_byte_for_byte(
) {
    let _g = twinmesh_tests::serial().await;
    let mut mesh = twinmesh_tests::Mesh::twin();
    mesh.agent("jackal", "flt", &["--count", "6"]);
    tokio::time::sleep(std::time::Duration::from_secs(2)).await;
    let base = std::env::temp_dir().join(format!("twinmesh-{}-faults", std::process::id()));
    let collect = |dir: &std::path::Path| {
        let out = mesh.tool(
            "cloud-analytics",
            &[
                "dataset",
                "collect",
                "drive-faults",
                "--robot",
                "flt",
                "--count",
                "6",
                "--windows-per-class",
                "4",
                "--windows-per-episode",
                "2",
                "--dir",
                dir.to_str().unwrap(),
            ],
            std::time::Duration::from_secs(90),
        );
        assert!(out.success, "{}{}", out.stdout, out.stderr);
        assert!(
            out.stdout
                .contains("drive-faults: 24 windows of 12 episodes"),
            "{}",
            out.stdout
        );
    };
    let (first, second) = (base.join("a"), base.join("b"));
    collect(&first);
    // The same schedule again on the same fleet, which has driven on meanwhile: every
    // episode restarts from its seed, so the files are the same, byte for byte.
    collect(&second);
    for file in ["drive-faults.csv", "drive-faults.raw"] {
        let (a, b) = (
            std::fs::read(first.join(file)).unwrap(),
            std::fs::read(second.join(file)).unwrap(),
        );
        assert!(
            !a.is_empty() && a == b,
            "{file} differs between two collections"
        );
    }
    // 24 windows x 4 motors x 3 signals x 64 samples of f32.
    assert_eq!(
        std::fs::metadata(first.join("drive-faults.raw"))
            .unwrap()
            .len(),
        24 * 4 * 3 * 64 * 4
    );
    let csv = base.join("export.csv");
    let out = mesh.tool(
        "cloud-analytics",
        &[
            "dataset",
            "export",
            "drive-faults",
            "--dir",
            first.to_str().unwrap(),
            "--out",
            csv.to_str().unwrap(),
        ],
        std::time::Duration::from_secs(10),
    );
    assert!(out.success, "{}", out.stderr);
    let text = std::fs::read_to_string(&csv).unwrap();
    let header: Vec<&str> = text.lines().next().unwrap().split(',').collect();
    assert_eq!(header.last(), Some(&"label"));
    assert!(
        !header.contains(&"severity") && !header.contains(&"motor") && header.len() == 181,
        "{}",
        header.len()
    );
    for class in ["F0", "F1", "F2", "F3", "F4", "F5"] {
        let n = text
            .lines()
            .filter(|l| l.ends_with(&format!(",{class}")))
            .count();
        assert_eq!(n, 4, "{class}");
    }
    let _ = std::fs::remove_dir_all(base);
}

#[test]
fn the_seed_001_experiment_runs_on_the_committed_drive_subset_without_a_fleet() {
    // The committed subset (its hashes checked on load), BPNN and the tuned SVM on one seed.
    let dir = twinmesh_tests::workspace_root().join("data/drive-faults-subset");
    let out = twinmesh_tests::run(
        "cloud-analytics",
        &[
            "experiment".into(),
            "ga-bp".into(),
            "--dir".into(),
            dir.display().to_string(),
            "--seeds".into(),
            "1".into(),
            "--models".into(),
            "bpnn,svm".into(),
            "--json".into(),
        ],
        std::time::Duration::from_secs(600),
    )
    .unwrap();
    assert!(out.success, "{}{}", out.stdout, out.stderr);
    let doc: serde_json::Value = serde_json::from_str(out.stdout.trim()).unwrap();
    for m in ["bpnn", "svm"] {
        let acc = doc["models"][m]["accuracy"].as_f64().unwrap();
        // Six classes: better than chance, and not given away.
        assert!(acc > 0.3 && acc < 0.99, "{m}: {acc}");
        assert_eq!(
            doc["models"][m]["noise_accuracy"].as_array().unwrap().len(),
            4
        );
    }
    assert!(doc["models"]["svm"]["tuned"][0]["chosen"]
        .as_str()
        .unwrap()
        .starts_with("C "));
    // Table 4: trained on the constant condition, tested on all six.
    assert_eq!(doc["table_4"]["bpnn"].as_object().unwrap().len(), 6);
    // No class is found by one threshold on one feature.
    let rules = doc["single_feature_rules"].as_array().unwrap();
    assert_eq!(rules.len(), 6);
    for r in rules {
        assert!(r["test_f1"].as_f64().unwrap() < 0.9, "{r}");
    }
    // Train, validation and test windows add up to the subset, split by episode.
    let split = &doc["split"];
    let n: u64 = ["train", "validation", "test"]
        .iter()
        .map(|k| split[k].as_u64().unwrap())
        .sum();
    assert_eq!(n, doc["rows"].as_u64().unwrap());
}
