//! Data sets collected through the mesh, saved as CSV next to a metadata file with their
//! generation parameters and the SHA-256 of the CSV (checked on every load).
//!
//! * [`gripper`]: seed 000's full-factorial gripper experiment;
//! * [`drive`]: seed 001's drive-fault windows from a jackal fleet.

pub mod drive;
pub mod gripper;

use std::path::{Path, PathBuf};

use serde::{Deserialize, Serialize};
use sha2::{Digest, Sha256};

/// Why a data set cannot be saved, loaded or exported.
#[derive(Debug, thiserror::Error)]
pub enum DatasetError {
    /// File trouble.
    #[error("{path}: {message}")]
    File {
        /// The file.
        path: PathBuf,
        /// What went wrong.
        message: String,
    },
    /// The CSV does not match its recorded hash.
    #[error("{path}: content hash {found} differs from the recorded {recorded}: the file was changed after collection")]
    Tampered {
        /// The CSV.
        path: PathBuf,
        /// Recorded hash.
        recorded: String,
        /// Hash of the file now.
        found: String,
    },
}

/// The metadata of a saved data set (`<name>.meta.json`).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Meta {
    /// Data set name (`gripper`, ...).
    pub name: String,
    /// Where it was collected from.
    pub source: String,
    /// Collection time, ns since the Unix epoch.
    pub created_ns: u64,
    /// Generation parameters.
    pub parameters: serde_json::Value,
    /// Column names.
    pub columns: Vec<String>,
    /// Rows.
    pub rows: usize,
    /// SHA-256 of the CSV file, hex.
    pub sha256: String,
    /// SHA-256 of the raw windows (`<name>.raw`), hex, for data sets that keep them.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub raw_sha256: Option<String>,
}

fn file_err(path: &Path, e: impl std::fmt::Display) -> DatasetError {
    DatasetError::File {
        path: path.to_owned(),
        message: e.to_string(),
    }
}

/// The raw windows' path of data set `name` in `dir`.
#[must_use]
pub fn raw_path(dir: &Path, name: &str) -> PathBuf {
    dir.join(format!("{name}.raw"))
}

/// The CSV and metadata paths of data set `name` in `dir`.
#[must_use]
pub fn paths(dir: &Path, name: &str) -> (PathBuf, PathBuf) {
    (
        dir.join(format!("{name}.csv")),
        dir.join(format!("{name}.meta.json")),
    )
}

fn sha256_hex(bytes: &[u8]) -> String {
    use std::fmt::Write as _;
    Sha256::digest(bytes)
        .iter()
        .fold(String::with_capacity(64), |mut s, b| {
            let _ = write!(s, "{b:02x}");
            s
        })
}

/// Writes `rows` under `columns` as CSV bytes.
fn csv_bytes(
    path: &Path,
    columns: &[String],
    rows: &[Vec<String>],
) -> Result<Vec<u8>, DatasetError> {
    let mut w = csv::Writer::from_writer(Vec::new());
    w.write_record(columns).map_err(|e| file_err(path, e))?;
    for r in rows {
        w.write_record(r).map_err(|e| file_err(path, e))?;
    }
    w.into_inner().map_err(|e| file_err(path, e))
}

/// Saves a data set: `<dir>/<name>.csv` and `<dir>/<name>.meta.json`.
pub fn save(
    dir: &Path,
    name: &str,
    source: &str,
    parameters: serde_json::Value,
    columns: &[&str],
    rows: &[Vec<String>],
) -> Result<Meta, DatasetError> {
    save_with_raw(dir, name, source, parameters, columns, rows, None)
}

/// Saves a data set with its raw windows (`<dir>/<name>.raw`) when given.
pub fn save_with_raw(
    dir: &Path,
    name: &str,
    source: &str,
    parameters: serde_json::Value,
    columns: &[&str],
    rows: &[Vec<String>],
    raw: Option<&[u8]>,
) -> Result<Meta, DatasetError> {
    std::fs::create_dir_all(dir).map_err(|e| file_err(dir, e))?;
    let raw_sha256 = match raw {
        Some(bytes) => {
            let path = raw_path(dir, name);
            std::fs::write(&path, bytes).map_err(|e| file_err(&path, e))?;
            Some(sha256_hex(bytes))
        }
        None => None,
    };
    let (csv_path, meta_path) = paths(dir, name);
    let columns: Vec<String> = columns.iter().map(|c| (*c).to_owned()).collect();
    let bytes = csv_bytes(&csv_path, &columns, rows)?;
    std::fs::write(&csv_path, &bytes).map_err(|e| file_err(&csv_path, e))?;
    let meta = Meta {
        name: name.to_owned(),
        source: source.to_owned(),
        created_ns: protocol::time::now_ns(),
        parameters,
        columns,
        rows: rows.len(),
        sha256: sha256_hex(&bytes),
        raw_sha256,
    };
    let text = serde_json::to_string_pretty(&meta).map_err(|e| file_err(&meta_path, e))?;
    std::fs::write(&meta_path, text).map_err(|e| file_err(&meta_path, e))?;
    Ok(meta)
}

/// Loads a data set, checking its hash: the metadata and the rows (as strings).
pub fn load(dir: &Path, name: &str) -> Result<(Meta, Vec<Vec<String>>), DatasetError> {
    let (csv_path, meta_path) = paths(dir, name);
    let meta: Meta =
        serde_json::from_slice(&std::fs::read(&meta_path).map_err(|e| file_err(&meta_path, e))?)
            .map_err(|e| file_err(&meta_path, e))?;
    let bytes = std::fs::read(&csv_path).map_err(|e| file_err(&csv_path, e))?;
    let found = sha256_hex(&bytes);
    if found != meta.sha256 {
        return Err(DatasetError::Tampered {
            path: csv_path,
            recorded: meta.sha256,
            found,
        });
    }
    let mut r = csv::Reader::from_reader(bytes.as_slice());
    let mut rows = Vec::new();
    for rec in r.records() {
        let rec = rec.map_err(|e| file_err(&csv_path, e))?;
        rows.push(rec.iter().map(str::to_owned).collect());
    }
    Ok((meta, rows))
}

/// Exports the gripper data set for training: the runs that did not damage the cable, as
/// `diameter_mm,opening_pct,label` with the measured current (mA) as the label.
pub fn export_gripper(dir: &Path, out: &Path) -> Result<usize, DatasetError> {
    let (meta, rows) = load(dir, "gripper")?;
    let col = |name: &str| {
        meta.columns
            .iter()
            .position(|c| c == name)
            .ok_or_else(|| file_err(&paths(dir, "gripper").0, format!("no column `{name}`")))
    };
    let (d, o, c, damaged) = (
        col("diameter_mm")?,
        col("opening_pct")?,
        col("current_ma")?,
        col("damaged")?,
    );
    let kept: Vec<Vec<String>> = rows
        .iter()
        .filter(|r| r[damaged] != "true")
        .map(|r| vec![r[d].clone(), r[o].clone(), r[c].clone()])
        .collect();
    let columns = ["diameter_mm", "opening_pct", "label"].map(str::to_owned);
    let bytes = csv_bytes(out, &columns, &kept)?;
    std::fs::write(out, bytes).map_err(|e| file_err(out, e))?;
    Ok(kept.len())
}

/// One usable gripper run: `(diameter_mm, opening_pct, current_ma)`.
pub type GripperRow = (f64, f64, f64);

/// The usable gripper runs (damage runs left out), and the data set's metadata.
pub fn load_gripper_rows(dir: &Path) -> Result<(Meta, Vec<GripperRow>), DatasetError> {
    let (meta, rows) = load(dir, "gripper")?;
    let csv_path = paths(dir, "gripper").0;
    let col = |name: &str| {
        meta.columns
            .iter()
            .position(|c| c == name)
            .ok_or_else(|| file_err(&csv_path, format!("no column `{name}`")))
    };
    let (d, o, c, damaged) = (
        col("diameter_mm")?,
        col("opening_pct")?,
        col("current_ma")?,
        col("damaged")?,
    );
    let mut out = Vec::new();
    for (n, r) in rows
        .iter()
        .enumerate()
        .filter(|(_, r)| r[damaged] != "true")
    {
        let num = |i: usize| {
            r[i].parse::<f64>().map_err(|e| {
                file_err(
                    &csv_path,
                    format!("row {}, column `{}`: {e}", n + 2, meta.columns[i]),
                )
            })
        };
        out.push((num(d)?, num(o)?, num(c)?));
    }
    Ok((meta, out))
}

/// Exports the drive-fault data set for training: every feature column and `label` (the
/// condition columns, [`drive::CONDITION_COLUMNS`], are left out: a classifier must not see
/// them).
pub fn export_drive_faults(dir: &Path, out: &Path) -> Result<usize, DatasetError> {
    let (meta, rows) = load(dir, "drive-faults")?;
    let keep: Vec<usize> = (0..meta.columns.len())
        .filter(|i| !drive::CONDITION_COLUMNS.contains(&meta.columns[*i].as_str()))
        .collect();
    let columns: Vec<String> = keep.iter().map(|i| meta.columns[*i].clone()).collect();
    let kept: Vec<Vec<String>> = rows
        .iter()
        .map(|r| keep.iter().map(|i| r[*i].clone()).collect())
        .collect();
    let bytes = csv_bytes(out, &columns, &kept)?;
    std::fs::write(out, bytes).map_err(|e| file_err(out, e))?;
    Ok(kept.len())
}

/// Writes the drive-fault data set's first `episodes_per_class` episodes of every class (by
/// episode number) from `dir` to `out`, CSV rows and raw windows unchanged: a subset small
/// enough to commit, from which the experiments run without a fleet. Its metadata names the
/// full set's hashes.
pub fn subset_drive(
    dir: &Path,
    out: &Path,
    episodes_per_class: usize,
) -> Result<Meta, DatasetError> {
    let (set, rows) = load_drive_with_rows(dir)?;
    let meta = &set.meta;
    let raw = set.raw.as_ref().ok_or_else(|| {
        file_err(
            &raw_path(dir, "drive-faults"),
            "the data set keeps no raw windows",
        )
    })?;
    let per_row =
        models::features::DRIVE_MOTORS * models::features::DRIVE_SIGNALS * set.window_samples;
    let mut taken: std::collections::BTreeMap<u64, usize> = std::collections::BTreeMap::new();
    let mut per_class = [0usize; 6];
    let mut keep = Vec::new();
    for (i, &e) in set.episode.iter().enumerate() {
        let c = set.class[i];
        if !taken.contains_key(&e) && per_class[c] < episodes_per_class {
            taken.insert(e, c);
            per_class[c] += 1;
        }
        if taken.contains_key(&e) {
            keep.push(i);
        }
    }
    let kept_rows: Vec<Vec<String>> = keep.iter().map(|i| rows[*i].clone()).collect();
    let bytes: Vec<u8> = keep
        .iter()
        .flat_map(|i| {
            raw[i * per_row..(i + 1) * per_row]
                .iter()
                .flat_map(|v| v.to_le_bytes())
        })
        .collect();
    let mut parameters = meta.parameters.clone();
    parameters["subset"] = serde_json::json!({
        "episodes_per_class": episodes_per_class,
        "of_csv_sha256": meta.sha256,
        "of_raw_sha256": meta.raw_sha256,
        "of_rows": meta.rows,
    });
    let cols: Vec<&str> = meta.columns.iter().map(String::as_str).collect();
    save_with_raw(
        out,
        "drive-faults",
        &format!(
            "{} (the first {episodes_per_class} episodes of each class)",
            meta.source
        ),
        parameters,
        &cols,
        &kept_rows,
        Some(&bytes),
    )
}

/// The drive-fault data set, typed: one entry per window.
#[derive(Debug, Clone, PartialEq)]
pub struct DriveSet {
    /// The data set's metadata (its hash identifies the data a model was trained on).
    pub meta: Meta,
    /// Feature names.
    pub feature_names: Vec<String>,
    /// Features per window.
    pub features: Vec<Vec<f64>>,
    /// Class per window (0..=5 for F0..F5).
    pub class: Vec<usize>,
    /// Fault severity per window.
    pub severity: Vec<f64>,
    /// Operating condition per window.
    pub operating: Vec<drive::Operating>,
    /// The episode of every window (windows of one episode are never split apart).
    pub episode: Vec<u64>,
    /// The raw windows, concatenated ([`models::features::drive_raw_window`]'s layout), when
    /// the data set keeps them.
    pub raw: Option<Vec<f32>>,
    /// Samples per raw series.
    pub window_samples: usize,
}

impl DriveSet {
    /// The raw window of row `i`, if the data set keeps them.
    #[must_use]
    pub fn raw_window(&self, i: usize) -> Option<&[f32]> {
        let n =
            models::features::DRIVE_MOTORS * models::features::DRIVE_SIGNALS * self.window_samples;
        self.raw.as_ref().and_then(|r| r.get(i * n..(i + 1) * n))
    }
}

fn load_raw(
    dir: &Path,
    meta: &Meta,
    rows: usize,
    samples: usize,
) -> Result<Option<Vec<f32>>, DatasetError> {
    let Some(recorded) = &meta.raw_sha256 else {
        return Ok(None);
    };
    let path = raw_path(dir, &meta.name);
    let bytes = std::fs::read(&path).map_err(|e| file_err(&path, e))?;
    let found = sha256_hex(&bytes);
    if &found != recorded {
        return Err(DatasetError::Tampered {
            path,
            recorded: recorded.clone(),
            found,
        });
    }
    let per_row = models::features::DRIVE_MOTORS * models::features::DRIVE_SIGNALS * samples;
    if bytes.len() != rows * per_row * 4 {
        return Err(file_err(
            &path,
            format!(
                "{} bytes, not {rows} windows of {per_row} f32 values",
                bytes.len()
            ),
        ));
    }
    Ok(Some(
        bytes
            .chunks_exact(4)
            .map(|b| f32::from_le_bytes([b[0], b[1], b[2], b[3]]))
            .collect(),
    ))
}

/// Loads the drive-fault data set (hashes checked) with typed columns; a bad cell is an error
/// naming its row and column.
pub fn load_drive(dir: &Path) -> Result<DriveSet, DatasetError> {
    load_drive_with_rows(dir).map(|(set, _)| set)
}

/// [`load_drive`], and the CSV rows as strings.
fn load_drive_with_rows(dir: &Path) -> Result<(DriveSet, Vec<Vec<String>>), DatasetError> {
    let (meta, rows) = load(dir, "drive-faults")?;
    let csv_path = paths(dir, "drive-faults").0;
    let col = |name: &str| {
        meta.columns.iter().position(|c| c == name).ok_or_else(|| {
            file_err(
                &csv_path,
                format!("no column `{name}` (a data set of an older collector: collect it again)"),
            )
        })
    };
    let (label, sev, cond, episode) = (
        col("label")?,
        col("severity")?,
        col("condition")?,
        col("episode")?,
    );
    let window_samples = meta.parameters["plan"]["window_samples"]
        .as_u64()
        .map_or(models::features::DRIVE_WINDOW_SAMPLES, |v| v as usize);
    let features_at: Vec<usize> = (0..meta.columns.len())
        .filter(|i| *i != label && !drive::CONDITION_COLUMNS.contains(&meta.columns[*i].as_str()))
        .collect();
    let mut set = DriveSet {
        feature_names: features_at
            .iter()
            .map(|i| meta.columns[*i].clone())
            .collect(),
        features: Vec::with_capacity(rows.len()),
        class: Vec::with_capacity(rows.len()),
        severity: Vec::with_capacity(rows.len()),
        operating: Vec::with_capacity(rows.len()),
        episode: Vec::with_capacity(rows.len()),
        raw: load_raw(dir, &meta, rows.len(), window_samples)?,
        window_samples,
        meta: meta.clone(),
    };
    for (n, r) in rows.iter().enumerate() {
        let bad = |c: usize, e: &dyn std::fmt::Display| {
            file_err(
                &csv_path,
                format!("row {}, column `{}`: {e}", n + 2, meta.columns[c]),
            )
        };
        let class = ["F0", "F1", "F2", "F3", "F4", "F5"]
            .iter()
            .position(|c| *c == r[label])
            .ok_or_else(|| bad(label, &format!("unknown label `{}`", r[label])))?;
        let mut f = Vec::with_capacity(features_at.len());
        for &i in &features_at {
            f.push(r[i].parse::<f64>().map_err(|e| bad(i, &e))?);
        }
        set.features.push(f);
        set.class.push(class);
        set.severity
            .push(r[sev].parse::<f64>().map_err(|e| bad(sev, &e))?);
        set.episode
            .push(r[episode].parse::<u64>().map_err(|e| bad(episode, &e))?);
        set.operating.push(
            drive::Operating::parse(&r[cond])
                .ok_or_else(|| bad(cond, &format!("unknown condition `{}`", r[cond])))?,
        );
    }
    Ok((set, rows))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn saved_sets_load_and_a_changed_file_is_refused() {
        let dir = std::env::temp_dir().join(format!("twinmesh-ds-{}", std::process::id()));
        let rows = vec![
            vec!["0.5".into(), "10".into(), "12.5".into(), "false".into()],
            vec!["3.5".into(), "10".into(), "80.0".into(), "true".into()],
        ];
        let cols = ["diameter_mm", "opening_pct", "current_ma", "damaged"];
        let meta = save(
            &dir,
            "gripper",
            "test",
            serde_json::json!({"k": 1}),
            &cols,
            &rows,
        )
        .unwrap();
        assert_eq!(meta.rows, 2);
        let (m, back) = load(&dir, "gripper").unwrap();
        assert_eq!((m, back), (meta, rows));
        let out = dir.join("export.csv");
        assert_eq!(export_gripper(&dir, &out).unwrap(), 1);
        let text = std::fs::read_to_string(&out).unwrap();
        assert_eq!(text, "diameter_mm,opening_pct,label\n0.5,10,12.5\n");
        let (csv_path, _) = paths(&dir, "gripper");
        std::fs::write(&csv_path, "diameter_mm\n9\n").unwrap();
        assert!(matches!(
            load(&dir, "gripper"),
            Err(DatasetError::Tampered { .. })
        ));
        let _ = std::fs::remove_dir_all(dir);
    }
}
