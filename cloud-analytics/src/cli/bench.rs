//! `cloud-analytics bench`: training and inference times of the seeds' models on the real
//! data sets, side by side in the same run with the Python peers (scikit-learn, pygad,
//! pyswarms: `cloud-analytics/bench/peers.py`) on the same exported data.

use std::fmt::Write as _;
use std::path::Path;
use std::time::Instant;

use anyhow::Context;
use cloud_analytics::diagnosis::{self, Settings};
use cloud_analytics::nn::mlp::Batch;
use cloud_analytics::nn::sgd::Sgd;
use models::ModelDocument;
use protocol::ModelName;

fn secs<T>(f: impl FnOnce() -> T) -> (T, f64) {
    let t0 = Instant::now();
    let r = f();
    (r, t0.elapsed().as_secs_f64())
}

/// Mean inference time of `doc` over `rows`, µs per sample (scaling included).
fn inference_us(doc: &ModelDocument, rows: &[Vec<f64>]) -> anyhow::Result<f64> {
    let reps = (20_000 / rows.len().max(1)).max(1);
    let t0 = Instant::now();
    let mut sink = 0.0;
    for _ in 0..reps {
        for r in rows {
            sink += doc.predict(r)?[0];
        }
    }
    std::hint::black_box(sink);
    Ok(t0.elapsed().as_secs_f64() * 1e6 / (reps * rows.len()).max(1) as f64)
}

/// One row of our table: what, time, result, reference.
type Row = (String, String, String, String);
/// One row of the peers' table: peer, training time, result.
type PeerRow = (String, String, String);

/// Runs the benchmark on the data sets in `dir` and the deployed models in `models_dir`, with
/// the Python peers when `peers`; prints the table and writes it to `out`.
pub fn run(dir: &Path, models_dir: &Path, peers: bool, out: &Path) -> anyhow::Result<()> {
    let set = cloud_analytics::dataset::load_drive(dir)?;
    let bar = indicatif::ProgressBar::new_spinner();
    bar.enable_steady_tick(std::time::Duration::from_millis(200));
    let mut rows = drive_rows(&set, &bar);
    let g: Vec<[f64; 3]> = cloud_analytics::dataset::load_gripper_rows(dir)?
        .1
        .iter()
        .map(|r| [r.0, r.1, r.2])
        .collect();
    rows.extend(gripper_rows(&g));
    rows.extend(inference_rows(&set, &g, models_dir)?);
    let (peer_rows, versions) = if peers {
        bar.set_message("Python peers (scikit-learn, pygad, pyswarms) on the same exported data");
        python_peers(dir)?
    } else {
        (Vec::new(), String::new())
    };
    bar.finish_and_clear();
    let mut md = String::from("# cloud-analytics bench\n\n");
    for l in meshlink::machine::describe() {
        let _ = writeln!(md, "{l}");
    }
    let _ = writeln!(
        md,
        "\nData: {} drive-fault windows (sha256 {}), {} gripper runs. Release build; one run, the peers in the same run on the same exported CSVs.\n",
        set.features.len(),
        set.meta.sha256,
        g.len()
    );
    let _ = writeln!(
        md,
        "## Ours\n\n| what | time | result | reference |\n|---|---:|---|---|"
    );
    for (a, b, c, d) in &rows {
        let _ = writeln!(md, "| {a} | {b} | {c} | {d} |");
    }
    if peers {
        let _ = writeln!(md, "\n## Python peers (same run, same data; {versions})\n\n| peer | training | result |\n|---|---:|---|");
        for (a, b, c) in &peer_rows {
            let _ = writeln!(md, "| {a} | {b} | {c} |");
        }
    }
    println!("{md}");
    std::fs::write(out, &md).with_context(|| format!("writing {}", out.display()))?;
    Ok(())
}

/// Seed 001's classifiers on the drive-fault windows: GA-BP, the GA alone, PSO-BP, BPNN.
fn drive_rows(set: &cloud_analytics::dataset::DriveSet, bar: &indicatif::ProgressBar) -> Vec<Row> {
    let settings = Settings {
        seeds: vec![1],
        ..Settings::default()
    };
    let prep = diagnosis::prepare(set, 1);
    let mut rows: Vec<Row> = Vec::new();
    let acc = |net: &models::mlp::Mlp| {
        let nf = prep.n_features;
        let n = prep.test.class.len();
        (0..n)
            .filter(|r| {
                let p = net.predict(&prep.test.x[r * nf..(r + 1) * nf]);
                let best = p
                    .iter()
                    .enumerate()
                    .max_by(|a, b| a.1.total_cmp(b.1))
                    .map_or(0, |(k, _)| k);
                best == prep.test.class[*r]
            })
            .count() as f64
            / n.max(1) as f64
    };
    bar.set_message(format!(
        "GA-BP: GA (50 x 300) then BP on {} training windows",
        prep.train.class.len()
    ));
    let (ga_bp, ga_bp_s) = secs(|| diagnosis::train_ga_bp(&prep, &settings, 1, |_, _, _| {}));
    let ga_only = Settings {
        sgd: Sgd {
            epochs: 0,
            ..Sgd::default()
        },
        ..settings.clone()
    };
    let (ga, ga_s) = secs(|| diagnosis::train_ga_bp(&prep, &ga_only, 1, |_, _, _| {}));
    rows.push((
        "GA-BP full training (GA 50 x 300 + BP)".into(),
        format!("{ga_bp_s:.2} s"),
        format!(
            "accuracy {:.1} %, {} hidden",
            100.0 * acc(&ga_bp.net),
            ga_bp.net.n_hidden
        ),
        "seed 001: 25 min".into(),
    ));
    rows.push((
        "GA alone (50 x 300, fitness on 600 rows)".into(),
        format!("{ga_s:.2} s"),
        format!(
            "best fitness {:.2}",
            ga.curve.last().copied().unwrap_or(0.0)
        ),
        String::new(),
    ));
    bar.set_message("PSO-BP classifier, BPNN");
    let (pso, pso_s) = secs(|| diagnosis::train_pso_bp(&prep, &settings, 1, |_, _, _| {}));
    rows.push((
        "PSO-BP classifier (PSO 50 x 200 + BP)".into(),
        format!("{pso_s:.2} s"),
        format!("accuracy {:.1} %", 100.0 * acc(&pso.net)),
        String::new(),
    ));
    bar.set_message("SVM (ours, SMO), C 10, gamma scale, on the whole training set");
    rows.push(svm_row(&prep));
    bar.set_message("random forest (ours), 100 trees, depth 10");
    rows.push(forest_row(&prep));
    let (bp, bp_s) = secs(|| diagnosis::train_bpnn(&prep, 6, &settings.sgd, 1, |_, _, _| {}));
    rows.push((
        "BPNN classifier (6 hidden, GD lr 0.05)".into(),
        format!("{bp_s:.2} s"),
        format!("accuracy {:.1} %", 100.0 * acc(&bp.net)),
        String::new(),
    ));

    rows
}

/// Our random forest as the peers' (100 trees, depth at most 10) on the whole training set.
fn forest_row(prep: &diagnosis::Prepared) -> Row {
    use cloud_analytics::nn::forest::{Forest, ForestParams};
    let p = ForestParams {
        trees: 100,
        max_depth: 10,
        seed: 1,
    };
    let (rf, s) = secs(|| {
        Forest::train(
            &prep.train.x,
            &prep.train.class,
            6,
            p,
            cloud_analytics::nn::cores(),
        )
    });
    let acc = cloud_analytics::nn::metrics::accuracy(&rf.predict(&prep.test.x), &prep.test.class);
    (
        format!(
            "random forest (ours; 100 trees, depth 10) on {} training windows",
            prep.train.class.len()
        ),
        format!("{s:.2} s"),
        format!("accuracy {:.1} %", 100.0 * acc),
        "scikit-learn RandomForestClassifier below".into(),
    )
}

/// Our SVM with scikit-learn's defaults (C 10 as the peers, gamma `scale`) on the whole training
/// set: the side-by-side row for scikit-learn's `SVC`.
fn svm_row(prep: &diagnosis::Prepared) -> Row {
    let (svm_row, svm_s) = secs(|| {
        use cloud_analytics::nn::svm::{Distances, Svm, SvmParams};
        let threads = cloud_analytics::nn::cores();
        let x = &prep.train.x;
        let gamma = cloud_analytics::nn::svm::scale_gamma(x, prep.n_features);
        let d = Distances::of(x, prep.n_features, threads);
        let p = SvmParams {
            c: 10.0,
            gamma,
            eps: 1e-3,
        };
        let m = Svm::train(x, &prep.train.class, 6, &d, p, threads);
        let pred = m.predict(&prep.test.x, threads);
        let acc = cloud_analytics::nn::metrics::accuracy(&pred, &prep.test.class);
        (acc, m.support_vectors())
    });
    (
        format!(
            "SVM (ours, SMO; C 10, gamma scale) on {} training windows",
            prep.train.class.len()
        ),
        format!("{svm_s:.2} s"),
        format!(
            "accuracy {:.1} %, {} support vectors",
            100.0 * svm_row.0,
            svm_row.1
        ),
        "scikit-learn SVC below".into(),
    )
}

/// Seed 000's PSO-BP regressor on the gripper runs, and the PSO alone.
fn gripper_rows(g: &[[f64; 3]]) -> Vec<Row> {
    let mut rows: Vec<Row> = Vec::new();
    let mm = |k: usize| {
        let (lo, hi) = g
            .iter()
            .fold((f64::MAX, f64::MIN), |(l, h), r| (l.min(r[k]), h.max(r[k])));
        (lo, (hi - lo).max(1e-12))
    };
    let (sd, so, sc) = (mm(0), mm(1), mm(2));
    let x: Vec<f64> = g
        .iter()
        .flat_map(|r| [(r[0] - sd.0) / sd.1, (r[1] - so.0) / so.1])
        .collect();
    let y: Vec<f64> = g.iter().map(|r| (r[2] - sc.0) / sc.1).collect();
    let batch = Batch {
        x: &x,
        y: &y,
        n: g.len(),
    };
    let mut rng = <rand::rngs::StdRng as rand::SeedableRng>::seed_from_u64(1);
    let ((_, curve), pso_bp_s) =
        secs(|| cloud_analytics::experiment::fit_pso_bp(&batch, &mut rng, |_| {}));
    let probe = models::mlp::Mlp::new(
        2,
        10,
        1,
        models::mlp::Hidden::Relu,
        models::mlp::Output::Linear,
        vec![0.0; 41],
    );
    let (_, pso_only_s) = secs(|| {
        cloud_analytics::nn::pso::Pso::default().minimize(
            41,
            |p| probe.loss_with(p, &batch),
            &mut rng,
            |_| {},
        )
    });
    rows.push((
        "PSO-BP regressor full training (PSO 50 x 200 + Adam 500)".into(),
        format!("{:.1} ms", pso_bp_s * 1e3),
        format!("PSO best MSE {:.5}", curve.last().copied().unwrap_or(0.0)),
        "goal < 100 ms".into(),
    ));
    rows.push((
        "PSO alone (50 x 200)".into(),
        format!("{:.1} ms", pso_only_s * 1e3),
        String::new(),
        String::new(),
    ));
    rows
}

/// Inference of the deployed documents (scaling included).
fn inference_rows(
    set: &cloud_analytics::dataset::DriveSet,
    g: &[[f64; 3]],
    models_dir: &Path,
) -> anyhow::Result<Vec<Row>> {
    let mut rows: Vec<Row> = Vec::new();
    for (name, inputs) in [
        (
            ModelName::DriveFaults,
            set.features.iter().take(2000).cloned().collect::<Vec<_>>(),
        ),
        (
            ModelName::GripperCurrent,
            g.iter().map(|r| vec![r[0], r[1]]).collect::<Vec<_>>(),
        ),
    ] {
        let path = models_dir.join(name.as_str()).join("v1.json");
        let doc: ModelDocument = protocol::decode(
            &std::fs::read(&path).with_context(|| format!("reading {}", path.display()))?,
        )?;
        rows.push((
            format!(
                "inference, {name} v1 ({}-{}-{})",
                doc.network.n_in, doc.network.n_hidden, doc.network.n_out
            ),
            format!("{:.2} us/sample", inference_us(&doc, &inputs)?),
            String::new(),
            if name == ModelName::DriveFaults {
                "seed 001: 1.2 ms; goal < 10 us".into()
            } else {
                "seed 000: 2.5 ms; goal < 10 us".into()
            },
        ));
    }
    Ok(rows)
}

/// The Python peers on the same data sets, exported to CSV: their rows and versions.
fn python_peers(dir: &Path) -> anyhow::Result<(Vec<PeerRow>, String)> {
    let tmp = std::env::temp_dir().join(format!("twinmesh-bench-{}", std::process::id()));
    std::fs::create_dir_all(&tmp)?;
    let gripper_csv = tmp.join("gripper.csv");
    let drive_csv = tmp.join("drive-faults.csv");
    cloud_analytics::dataset::export_gripper(dir, &gripper_csv)?;
    export_with_split(dir, &drive_csv)?;
    let result = peers_on(&drive_csv, &gripper_csv);
    let _ = std::fs::remove_dir_all(&tmp);
    result
}

/// The drive-fault windows for the peers: the features, our split of seed 1 (`split`: train,
/// val or test, by episode) and the `label`, so both sides train and test on the same windows.
fn export_with_split(dir: &Path, out: &Path) -> anyhow::Result<()> {
    let set = cloud_analytics::dataset::load_drive(dir)?;
    let [train, val, test] = {
        let all: Vec<usize> = (0..set.features.len()).collect();
        diagnosis::episode_split(&set, &all, 1)
    };
    let mut part = vec![""; set.features.len()];
    for (name, rows) in [("train", &train), ("val", &val), ("test", &test)] {
        for &i in rows {
            part[i] = name;
        }
    }
    let mut w = csv::Writer::from_path(out)?;
    let mut head = set.feature_names.clone();
    head.extend(["split".to_owned(), "label".to_owned()]);
    w.write_record(&head)?;
    for (i, f) in set.features.iter().enumerate() {
        let mut r: Vec<String> = f.iter().map(|v| format!("{v}")).collect();
        r.push(part[i].to_owned());
        r.push(format!("F{}", set.class[i]));
        w.write_record(&r)?;
    }
    w.flush()?;
    Ok(())
}

fn peers_on(drive_csv: &Path, gripper_csv: &Path) -> anyhow::Result<(Vec<PeerRow>, String)> {
    let mut peer_rows: Vec<PeerRow> = Vec::new();
    let script = Path::new(env!("CARGO_MANIFEST_DIR")).join("bench/peers.py");
    let out = std::process::Command::new("python3")
        .arg(&script)
        .arg("--drive")
        .arg(drive_csv)
        .arg("--gripper")
        .arg(gripper_csv)
        .output()
        .context("running python3 (pip install -r cloud-analytics/bench/requirements.txt)")?;
    if !out.status.success() {
        anyhow::bail!(
            "{} failed: {}",
            script.display(),
            String::from_utf8_lossy(&out.stderr)
        );
    }
    let doc: serde_json::Value = serde_json::from_slice(&out.stdout)?;
    let versions = doc["versions"].to_string();
    if let Some(p) = doc["peers"].as_object() {
        for (name, v) in p {
            let t = v["train_s"].as_f64().unwrap_or(f64::NAN);
            let mut extra = Vec::new();
            if let Some(a) = v["accuracy"].as_f64() {
                extra.push(format!("accuracy {:.1} %", 100.0 * a));
            }
            if let Some(u) = v["infer_us"].as_f64() {
                extra.push(format!("{u:.1} us/sample"));
            }
            if let Some(r) = v["rows"].as_u64() {
                extra.push(format!("{r} training rows"));
            }
            if let Some(f) = v["best_fitness"].as_f64() {
                extra.push(format!("best fitness {f:.2}"));
            }
            if let Some(m) = v["best_mse"].as_f64() {
                extra.push(format!("best MSE {m:.5}"));
            }
            peer_rows.push((name.clone(), format!("{t:.2} s"), extra.join(", ")));
        }
    }
    Ok((peer_rows, versions))
}
