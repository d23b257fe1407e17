//! The experiments' reports: JSON for scripts, markdown for people, PNG plots next to the
//! markdown file.

use std::fmt::Write as _;
use std::path::{Path, PathBuf};

use super::{BaselineReport, ModelReport, PsoBpReport};

/// Seed 000's Table 2: (model, R2, RMSE mA, MAE mA, MAPE %, max error mA).
const SEED_000_TABLE_2: [(&str, f64, f64, f64, f64, f64); 2] = [
    ("BPNN", 0.924, 1.42, 1.15, 8.7, 1.7),
    ("PSO-BP", 0.981, 0.68, 0.52, 3.2, 0.2),
];

fn metrics(m: &ModelReport) -> serde_json::Value {
    serde_json::json!({
        "r2": m.r2.mean, "r2_std": m.r2.std, "rmse": m.rmse.mean, "rmse_std": m.rmse.std,
        "mae": m.mae.mean, "mae_std": m.mae.std, "mape": m.mape.mean, "mape_std": m.mape.std,
        "max_error": m.max_error.mean, "max_error_std": m.max_error.std,
        "train_ms": m.train_ms.mean, "inference_us": m.inference_us,
    })
}

impl PsoBpReport {
    /// The results with seed 000's Table 2 beside them (`cloud-analytics experiment pso-bp
    /// --json`).
    #[must_use]
    pub fn to_json(&self) -> serde_json::Value {
        let table: serde_json::Map<String, serde_json::Value> = SEED_000_TABLE_2
            .iter()
            .map(|(name, r2, rmse, mae, mape, max_error)| {
                (
                    name.to_lowercase().replace('-', "_"),
                    serde_json::json!({"r2": r2, "rmse": rmse, "mae": mae, "mape": mape, "max_error": max_error}),
                )
            })
            .collect();
        serde_json::json!({
            "experiment": "pso-bp", "rows": self.rows, "train_rows": self.train_rows,
            "test_rows": self.test_rows, "seeds": self.seeds,
            "models": {"bpnn": metrics(&self.bpnn), "pso_bp": metrics(&self.pso_bp)},
            "seed_000_table_2": table,
            "pso_curve": self.pso_curve,
        })
    }

    /// The results as a markdown table, ours over the seeds then seed 000's.
    #[must_use]
    pub fn to_markdown(&self) -> String {
        let mut md = String::new();
        let _ = writeln!(
            md,
            "| model | R2 | RMSE mA | MAE mA | MAPE % | max error mA | training ms |"
        );
        let _ = writeln!(md, "|---|---:|---:|---:|---:|---:|---:|");
        for (name, m) in [("BPNN", &self.bpnn), ("PSO-BP", &self.pso_bp)] {
            let _ = writeln!(
                md,
                "| {name} (ours, {} seeds) | {:.3} +- {:.3} | {:.2} +- {:.2} | {:.2} +- {:.2} | {:.1} +- {:.1} | {:.2} +- {:.2} | {:.1} |",
                self.seeds.len(), m.r2.mean, m.r2.std, m.rmse.mean, m.rmse.std, m.mae.mean,
                m.mae.std, m.mape.mean, m.mape.std, m.max_error.mean, m.max_error.std,
                m.train_ms.mean
            );
        }
        for (name, r2, rmse, mae, mape, max_error) in SEED_000_TABLE_2 {
            let _ = writeln!(
                md,
                "| {name} (seed 000) | {r2} | {rmse} | {mae} | {mape} | {max_error} | - |"
            );
        }
        let _ = writeln!(
            md,
            "\n{} rows ({} train / {} test per seed, stratified by diameter); inference {:.2} us per sample (PSO-BP).",
            self.rows, self.train_rows, self.test_rows, self.pso_bp.inference_us
        );
        md
    }

    /// Draws the swarm's convergence (first seed) in `dir`; returns the file written.
    ///
    /// # Errors
    /// When the plot cannot be drawn or written.
    pub fn plots(&self, dir: &Path) -> Result<Vec<PathBuf>, plots::PlotError> {
        let png = dir.join("pso-bp-convergence.png");
        let curve: Vec<(f64, f64)> = self
            .pso_curve
            .iter()
            .enumerate()
            .map(|(i, c)| ((i + 1) as f64, *c))
            .collect();
        plots::lines(
            &png,
            "PSO-BP: best training MSE (scaled) per PSO iteration (first seed)",
            "iteration",
            "MSE",
            &[("swarm best", &curve)],
        )?;
        Ok(vec![png])
    }
}

impl BaselineReport {
    /// The results as JSON (`cloud-analytics experiment drive-baseline --json`).
    #[must_use]
    pub fn to_json(&self) -> serde_json::Value {
        serde_json::json!({"experiment": "drive-baseline", "models": {"logistic_regression": self}})
    }

    /// The results as text: the metrics, then the confusion matrix.
    #[must_use]
    pub fn to_text(&self) -> String {
        let mut s = String::new();
        let _ = writeln!(
            s,
            "logistic regression on {} windows ({} train / {} test): accuracy {:.1} %, macro P/R/F1 {:.1} / {:.1} / {:.1} %; incipient faults (severity < 0.3) {:.1} %, developed {:.1} %; trained in {:.0} ms",
            self.rows,
            self.train_rows,
            self.test_rows,
            100.0 * self.test.accuracy,
            100.0 * self.test.macro_precision,
            100.0 * self.test.macro_recall,
            100.0 * self.test.macro_f1,
            100.0 * self.incipient_accuracy,
            100.0 * self.developed_accuracy,
            self.train_ms
        );
        let _ = writeln!(s, "confusion (rows: truth F0..F5, columns: predicted):");
        for (c, row) in self.test.confusion.iter().enumerate() {
            let _ = writeln!(s, "  F{c}: {row:?}");
        }
        s
    }
}

/// Writes a markdown report: `title`, the body, then the images (files next to `path`).
///
/// # Errors
/// When the file cannot be written.
pub fn write_report(
    path: &Path,
    title: &str,
    body: &str,
    images: &[PathBuf],
) -> std::io::Result<()> {
    let images: Vec<String> = images
        .iter()
        .filter_map(|p| {
            p.file_name()
                .map(|f| format!("![{0}]({0})", f.to_string_lossy()))
        })
        .collect();
    std::fs::write(
        path,
        format!("# {title}\n\n{body}\n{}\n", images.join("\n\n")),
    )
}
