//! `twinctl bench models`: what a robot model folder costs to load and to fetch over the mesh.
//! Per folder: reading its files from disk, loading it (read, URDF parse, inference, checks,
//! hash), the loader alone on the files in memory; then fetching it (index, every file, hash
//! check, load) from a second Zenoh session over loopback TCP, next to raw Zenoh gets of the
//! same files from a plain queryable in the same run (the baseline).

use std::fmt::Write as _;
use std::path::{Path, PathBuf};
use std::time::{Duration, Instant};

use anyhow::Context;
use protocol::RobotKind;
use zenoh::query::ConsolidationMode;

/// `twinctl bench models`
#[derive(Debug, clap::Args)]
pub struct ModelsArgs {
    /// The model folders.
    #[arg(long = "folder", default_values = ["robots/panda", "robots/ur10", "robots/jetcobot"])]
    folders: Vec<PathBuf>,
    /// Repetitions of each measurement (the median is reported).
    #[arg(long, default_value_t = 15)]
    rounds: usize,
    /// Markdown results file.
    #[arg(long, default_value = "bench-results/robot-models.md")]
    out: PathBuf,
}

fn median_ms(mut v: Vec<Duration>) -> f64 {
    v.sort();
    v.get(v.len() / 2)
        .map_or(f64::NAN, |d| d.as_secs_f64() * 1e3)
}

fn time<T>(rounds: usize, mut f: impl FnMut() -> anyhow::Result<T>) -> anyhow::Result<f64> {
    let mut times = Vec::with_capacity(rounds);
    for _ in 0..rounds {
        let t = Instant::now();
        f()?;
        times.push(t.elapsed());
    }
    Ok(median_ms(times))
}

/// Two Zenoh peers on loopback: the server listening, the client connected to it.
async fn peers() -> anyhow::Result<(zenoh::Session, zenoh::Session)> {
    let config = |listen: Option<&str>, connect: Option<String>| -> anyhow::Result<zenoh::Config> {
        let mut c = zenoh::Config::default();
        c.insert_json5("scouting/multicast/enabled", "false")
            .map_err(|e| anyhow::anyhow!("{e}"))?;
        if let Some(l) = listen {
            c.insert_json5("listen/endpoints", &format!("[\"{l}\"]"))
                .map_err(|e| anyhow::anyhow!("{e}"))?;
        }
        if let Some(e) = connect {
            c.insert_json5("connect/endpoints", &format!("[\"{e}\"]"))
                .map_err(|e| anyhow::anyhow!("{e}"))?;
            c.insert_json5("listen/endpoints", "[]")
                .map_err(|e| anyhow::anyhow!("{e}"))?;
        }
        Ok(c)
    };
    let server = zenoh::open(config(Some("tcp/127.0.0.1:0"), None)?)
        .await
        .map_err(|e| anyhow::anyhow!("opening the serving session: {e}"))?;
    let locator = server
        .info()
        .locators()
        .await
        .into_iter()
        .next()
        .context("the serving session listens nowhere")?;
    let client = zenoh::open(config(None, Some(locator.to_string()))?)
        .await
        .map_err(|e| anyhow::anyhow!("opening the fetching session: {e}"))?;
    Ok((server, client))
}

/// One folder's figures.
struct Row {
    name: String,
    files: usize,
    mb: f64,
    read_ms: f64,
    load_ms: f64,
    loader_ms: f64,
    fetch_ms: f64,
    raw_ms: f64,
}

async fn measure(
    folder: &Path,
    rounds: usize,
    server: &zenoh::Session,
    client: &zenoh::Session,
) -> anyhow::Result<Row> {
    let read_ms = time(rounds, || Ok(robot_models::read_folder(folder)?))?;
    let load_ms = time(rounds, || Ok(robot_models::load_folder(folder)?))?;
    let model = robot_models::load_folder(folder)?;
    let name = model.name.clone();
    let files = model.files.clone();
    let loader_ms = time(rounds, || {
        protocol::robot_model::load(&name, files.clone()).map_err(|e| anyhow::anyhow!("{e}"))
    })?;
    let kind = RobotKind::register(model.clone())?;
    let _served = robot_models::mesh::serve(server, &[kind]).await?;
    // The baseline: the same files from a plain queryable, one get each, in the same order.
    let raw_files = model.files.clone();
    let raw = server
        .declare_queryable(format!("bench/raw/{name}/**"))
        .await
        .map_err(|e| anyhow::anyhow!("declaring the raw queryable: {e}"))?;
    let prefix = format!("bench/raw/{name}/");
    let raw_task = tokio::spawn(async move {
        while let Ok(q) = raw.recv_async().await {
            let key = q.key_expr().as_str().to_owned();
            if let Some(bytes) = key.strip_prefix(&prefix).and_then(|p| raw_files.get(p)) {
                let _ = q.reply(key.clone(), bytes.to_vec()).await;
            }
        }
    });
    let timeout = Duration::from_secs(30);
    // Warm: the client learns the new queryables by gossip (a get before reaches nobody).
    let deadline = Instant::now() + timeout;
    while let Err(e) = robot_models::mesh::fetch(client, &name, Some(&model.hash), timeout).await {
        anyhow::ensure!(Instant::now() < deadline, "fetching {name}: {e}");
        tokio::time::sleep(Duration::from_millis(50)).await;
    }
    let mut fetch = Vec::with_capacity(rounds);
    let mut rawt = Vec::with_capacity(rounds);
    for _ in 0..rounds {
        let t = Instant::now();
        let got = robot_models::mesh::fetch(client, &name, Some(&model.hash), timeout).await?;
        fetch.push(t.elapsed());
        anyhow::ensure!(got.hash == model.hash, "the fetched model differs");
        let t = Instant::now();
        for (path, bytes) in model.files.iter() {
            let replies = client
                .get(format!("bench/raw/{name}/{path}"))
                .consolidation(ConsolidationMode::None)
                .timeout(timeout)
                .await
                .map_err(|e| anyhow::anyhow!("raw get: {e}"))?;
            let mut n = 0;
            while let Ok(r) = replies.recv_async().await {
                if let Ok(s) = r.result() {
                    n = s.payload().len();
                }
            }
            anyhow::ensure!(n == bytes.len(), "raw get of {path}: {n} bytes");
        }
        rawt.push(t.elapsed());
    }
    raw_task.abort();
    Ok(Row {
        name,
        files: model.files.len(),
        mb: model.files.total_bytes() as f64 / 1e6,
        read_ms,
        load_ms,
        loader_ms,
        fetch_ms: median_ms(fetch),
        raw_ms: median_ms(rawt),
    })
}

/// Runs the benchmark and writes its results file.
///
/// # Errors
/// A folder that cannot be loaded, a session or a fetch that fails.
pub async fn run(args: &ModelsArgs) -> anyhow::Result<()> {
    let machine = meshlink::machine::describe();
    println!("machine:\n{}", machine.join("\n"));
    let (server, client) = peers().await?;
    let mut rows = Vec::new();
    for f in &args.folders {
        println!("{} ...", f.display());
        rows.push(measure(f, args.rounds, &server, &client).await?);
    }
    let mut table = String::new();
    writeln!(table, "| model | files | MB | read ms | load ms | loader alone ms | fetch over the mesh ms | raw Zenoh gets ms | fetch / raw |")?;
    writeln!(table, "|---|---:|---:|---:|---:|---:|---:|---:|---:|")?;
    for r in &rows {
        writeln!(
            table,
            "| {} | {} | {:.2} | {:.2} | {:.2} | {:.2} | {:.1} | {:.1} | {:.2} |",
            r.name,
            r.files,
            r.mb,
            r.read_ms,
            r.load_ms,
            r.loader_ms,
            r.fetch_ms,
            r.raw_ms,
            r.fetch_ms / r.raw_ms
        )?;
    }
    println!("{table}");
    let mut md = super::results_head("twinctl bench models", &machine);
    writeln!(
        md,
        "Medians of {} rounds. `read`: the folder's files from disk (`robot_models::read_folder`); \
         `load`: read, URDF parse, defaults inferred, every check, the folder's SHA-256 \
         (`load_folder`); `loader alone`: `protocol::robot_model::load` on the files in memory. \
         `fetch`: `robot_models::mesh::fetch` from a second Zenoh session over loopback TCP (the \
         index, one get per file, the hash checked, the model loaded); `raw Zenoh gets`: one \
         plain get per file of the same bytes from a plain queryable, same sessions, same run. \
         Both peers and the benchmark share this machine's two cores.\n",
        args.rounds
    )?;
    writeln!(md, "{table}")?;
    let _ = client.close().await;
    let _ = server.close().await;
    super::write_results(&args.out, &md)
}
