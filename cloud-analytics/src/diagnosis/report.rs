//! The experiment's summaries, the seed's figures, and the report (JSON, markdown, PNG).

use models::mlp::Mlp;
use models::Scaler;
use serde::Serialize;

use crate::dataset::drive::Operating;
use crate::experiment::{mean_std, MeanStd};
use crate::nn::logistic::Classification;

use super::{ModelRun, MODELS};

/// A model's results over the seeds.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ModelSummary {
    /// Accuracy.
    pub accuracy: MeanStd,
    /// Macro precision.
    pub macro_precision: MeanStd,
    /// Macro recall.
    pub macro_recall: MeanStd,
    /// Macro F1.
    pub macro_f1: MeanStd,
    /// Accuracy at each SNR.
    pub noise_accuracy: Vec<MeanStd>,
    /// Accuracy per operating condition.
    pub condition_accuracy: Vec<MeanStd>,
    /// Training time, ms.
    pub train_ms: MeanStd,
    /// Inference per sample, µs.
    pub inference_us: MeanStd,
    /// Confusion matrix of the first seed.
    pub confusion: Vec<Vec<usize>>,
    /// Hidden nodes per seed (networks).
    pub hidden: Vec<usize>,
    /// What a baseline's grid search chose, per seed.
    pub tuned: Vec<super::Tuned>,
}

/// The whole experiment.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct GaBpReport {
    /// Windows.
    pub rows: usize,
    /// Train / validation / test windows per seed.
    pub split: (usize, usize, usize),
    /// Seeds.
    pub seeds: Vec<u64>,
    /// SNR levels.
    pub snr_db: Vec<f64>,
    /// The models run, in [`MODELS`] order.
    pub models: Vec<(String, ModelSummary)>,
    /// GA best fitness per generation (first seed).
    pub ga_fitness_curve: Vec<f64>,
    /// The hidden-node sweep 4-15 (first seed): (hidden nodes, test accuracy of the BP
    /// network trained with that many).
    pub hidden_sweep: Vec<(usize, f64)>,
    /// Table 4 by seed 001's protocol: the networks trained on the constant condition only,
    /// their accuracy per condition ([`Operating::ALL`] order) over the seeds.
    pub table_4: Vec<(String, Vec<MeanStd>)>,
    /// Table 4's train / validation / test windows (the last seed).
    pub table_4_split: (usize, usize, usize),
    /// The best single-feature rule per class (first seed's split).
    pub rules: Vec<super::rules::Rule>,
    /// The GA-BP network of the first seed, to deploy.
    #[serde(skip)]
    pub ga_bp_net: Option<(Mlp, Scaler, Classification)>,
}

pub(super) fn summarize(runs: &[ModelRun]) -> ModelSummary {
    let col = |f: &dyn Fn(&ModelRun) -> f64| mean_std(&runs.iter().map(f).collect::<Vec<_>>());
    let levels = runs.first().map_or(0, |r| r.noise_accuracy.len());
    ModelSummary {
        accuracy: col(&|r| r.test.accuracy),
        macro_precision: col(&|r| r.test.macro_precision),
        macro_recall: col(&|r| r.test.macro_recall),
        macro_f1: col(&|r| r.test.macro_f1),
        noise_accuracy: (0..levels).map(|i| col(&|r| r.noise_accuracy[i])).collect(),
        condition_accuracy: (0..Operating::ALL.len())
            .map(|i| col(&|r| r.condition_accuracy[i]))
            .collect(),
        train_ms: col(&|r| r.train_ms),
        inference_us: col(&|r| r.inference_us),
        confusion: runs
            .first()
            .map(|r| r.test.confusion.clone())
            .unwrap_or_default(),
        hidden: runs.iter().filter_map(|r| r.hidden).collect(),
        tuned: runs.iter().filter_map(|r| r.tuned.clone()).collect(),
    }
}

/// Seed 001's Table 3 (accuracy, macro precision, recall, F1, %), in [`MODELS`] order.
pub const SEED_TABLE_3: [[f64; 4]; 5] = [
    [85.2, 83.5, 82.1, 82.8],
    [94.7, 93.8, 93.0, 93.4],
    [92.1, 90.5, 90.0, 90.2],
    [88.9, 87.0, 85.4, 86.2],
    [90.3, 89.1, 88.3, 88.7],
];

/// Seed 001's accuracy at 5 dB SNR (%): BPNN, GA-BP, SVM (the models it reports).
pub const SEED_NOISE_5DB: [(&str, f64); 3] = [("bpnn", 55.3), ("ga_bp", 77.8), ("svm", 63.9)];

/// Seed 001's Table 4 (GA-BP accuracy per condition, %), in [`Operating::ALL`] order (no
/// figure for our `mixed` condition).
pub const SEED_TABLE_4: [Option<f64>; 6] = [
    Some(94.5),
    Some(91.2),
    Some(89.7),
    Some(88.3),
    Some(86.8),
    None,
];

/// Display names of [`MODELS`].
pub const MODEL_NAMES: [&str; 5] = ["BPNN", "GA-BP", "PSO-BP", "SVM (RBF)", "RF"];

pub(super) fn index_of(name: &str) -> usize {
    MODELS.iter().position(|m| *m == name).unwrap_or(0)
}

pub(super) fn display(name: &str) -> &'static str {
    MODEL_NAMES[index_of(name)]
}

impl GaBpReport {
    /// The JSON document: `{"models": {"<name>": {accuracy, macro_precision, ..., *_std}}}`
    /// plus the other tables and the seed's figures.
    #[must_use]
    pub fn to_json(&self) -> serde_json::Value {
        let mut models = serde_json::Map::new();
        for (name, m) in &self.models {
            let mut o = serde_json::Map::new();
            for (k, v) in [
                ("accuracy", m.accuracy),
                ("macro_precision", m.macro_precision),
                ("macro_recall", m.macro_recall),
                ("macro_f1", m.macro_f1),
                ("train_ms", m.train_ms),
                ("inference_us", m.inference_us),
            ] {
                o.insert(k.into(), v.mean.into());
                o.insert(format!("{k}_std"), v.std.into());
            }
            o.insert(
                "noise_accuracy".into(),
                self.snr_db
                    .iter()
                    .zip(&m.noise_accuracy)
                    .map(|(s, a)| serde_json::json!({"snr_db": s, "accuracy": a.mean, "accuracy_std": a.std}))
                    .collect(),
            );
            o.insert(
                "condition_accuracy".into(),
                Operating::ALL
                    .iter()
                    .zip(&m.condition_accuracy)
                    .map(|(c, a)| (c.name().to_owned(), serde_json::json!(a.mean)))
                    .collect::<serde_json::Map<_, _>>()
                    .into(),
            );
            o.insert("confusion".into(), serde_json::json!(m.confusion));
            if !m.hidden.is_empty() {
                o.insert("hidden".into(), serde_json::json!(m.hidden));
            }
            if !m.tuned.is_empty() {
                o.insert("tuned".into(), serde_json::json!(m.tuned));
            }
            models.insert(name.clone(), o.into());
        }
        let seed3: serde_json::Map<String, serde_json::Value> = MODELS
            .iter()
            .zip(SEED_TABLE_3)
            .map(|(n, t)| {
                (
                    (*n).to_owned(),
                    serde_json::json!({"accuracy": t[0] / 100.0, "macro_precision": t[1] / 100.0,
                        "macro_recall": t[2] / 100.0, "macro_f1": t[3] / 100.0}),
                )
            })
            .collect();
        serde_json::json!({
            "experiment": "ga-bp",
            "rows": self.rows,
            "split": {"train": self.split.0, "validation": self.split.1, "test": self.split.2},
            "seeds": self.seeds,
            "models": models,
            "hidden_sweep": self.hidden_sweep.iter().map(|(h, a)| serde_json::json!({"hidden": h, "accuracy": a})).collect::<Vec<_>>(),
            "ga_fitness_curve": self.ga_fitness_curve,
            "table_4": self.table_4.iter().map(|(n, a)| ((*n).clone(), Operating::ALL.iter().zip(a).map(|(c, a)| (c.name().to_owned(), serde_json::json!({"accuracy": a.mean, "accuracy_std": a.std}))).collect::<serde_json::Map<_, _>>().into())).collect::<serde_json::Map<String, serde_json::Value>>(),
            "table_4_split": {"train": self.table_4_split.0, "validation": self.table_4_split.1, "test": self.table_4_split.2},
            "single_feature_rules": self.rules,
            "seed_001": {
                "table_3": seed3,
                "noise_5db": SEED_NOISE_5DB.iter().map(|(n, a)| ((*n).to_owned(), serde_json::json!(a / 100.0))).collect::<serde_json::Map<_, _>>(),
                "table_4_ga_bp": Operating::ALL.iter().zip(SEED_TABLE_4).filter_map(|(c, a)| a.map(|a| (c.name().to_owned(), serde_json::json!(a / 100.0)))).collect::<serde_json::Map<_, _>>(),
                "training_s": 1500.0, "inference_ms": 1.2,
            },
        })
    }

    /// The markdown tables, each next to the seed's figures.
    #[must_use]
    pub fn to_markdown(&self) -> String {
        use std::fmt::Write as _;
        let mut md = String::new();
        let n = self.seeds.len();
        let _ = writeln!(
            md,
            "{} windows; per seed {} train / {} validation / {} test, split by episode (each class's bench episodes 70 / 15 / 15: no episode has windows on both sides); {n} seeds; mean +- std over the seeds.\n",
            self.rows, self.split.0, self.split.1, self.split.2
        );
        self.table_3(&mut md);
        self.tuned(&mut md);
        self.noise_table(&mut md);
        self.table_4(&mut md);
        self.rules_table(&mut md);
        self.confusion(&mut md);
        self.sweep_table(&mut md);
        md
    }

    /// What the baselines' grid searches chose.
    fn tuned(&self, md: &mut String) {
        use std::fmt::Write as _;
        for (name, m) in &self.models {
            if m.tuned.is_empty() {
                continue;
            }
            let _ = writeln!(
                md,
                "{} grid search ({} points per seed, by validation accuracy):",
                display(name),
                m.tuned[0].fits
            );
            for t in &m.tuned {
                let _ = writeln!(
                    md,
                    "- {} (validation {:.1} %, search {:.0} s)",
                    t.chosen,
                    100.0 * t.val_accuracy,
                    t.search_ms / 1e3
                );
            }
            let _ = writeln!(md);
        }
    }

    /// The best single-feature rule per class.
    fn rules_table(&self, md: &mut String) {
        use std::fmt::Write as _;
        if self.rules.is_empty() {
            return;
        }
        let _ = writeln!(
            md,
            "\n## The best single-feature rule per class (first seed)\n\nOver every feature and both directions, the threshold with the highest F1 of one class against the rest on the training windows; its figures on the test windows.\n"
        );
        let _ = writeln!(
            md,
            "| class | rule | train F1 | test precision | test recall | test F1 |\n|---|---|---:|---:|---:|---:|"
        );
        for r in &self.rules {
            let _ = writeln!(
                md,
                "| F{} | `{}` {} {:.4} | {:.2} | {:.2} | {:.2} | {:.2} |",
                r.class,
                r.feature,
                if r.above { ">" } else { "<" },
                r.threshold,
                r.train_f1,
                r.test_precision,
                r.test_recall,
                r.test_f1
            );
        }
    }

    /// Table 3: the test metrics per model, and the GA's hidden nodes.
    fn table_3(&self, md: &mut String) {
        use std::fmt::Write as _;
        let pct = |m: MeanStd| format!("{:.1} +- {:.1}", 100.0 * m.mean, 100.0 * m.std);
        let _ = writeln!(md, "## Table 3: diagnosis on the test windows (%)\n");
        let _ = writeln!(
            md,
            "| model | accuracy | macro P | macro R | macro F1 | seed 001 (acc / P / R / F1) | training ms | inference us/sample |"
        );
        let _ = writeln!(md, "|---|---:|---:|---:|---:|---|---:|---:|");
        for (name, m) in &self.models {
            let s = SEED_TABLE_3[index_of(name)];
            let _ = writeln!(
                md,
                "| {} | {} | {} | {} | {} | {} / {} / {} / {} | {:.0} | {:.2} |",
                display(name),
                pct(m.accuracy),
                pct(m.macro_precision),
                pct(m.macro_recall),
                pct(m.macro_f1),
                s[0],
                s[1],
                s[2],
                s[3],
                m.train_ms.mean,
                m.inference_us.mean
            );
        }
        let _ = writeln!(
            md,
            "\nSeed 001: training 25 minutes, inference 1.2 ms per sample. Hidden nodes chosen by the GA per seed: {:?} (seed 001: 6).\n",
            self.models
                .iter()
                .find(|m| m.0 == "ga_bp")
                .map(|m| m.1.hidden.clone())
                .unwrap_or_default()
        );
    }

    /// Accuracy under Gaussian noise per SNR.
    fn noise_table(&self, md: &mut String) {
        use std::fmt::Write as _;
        let pct = |m: MeanStd| format!("{:.1} +- {:.1}", 100.0 * m.mean, 100.0 * m.std);
        let _ = writeln!(
            md,
            "## Noise robustness: test accuracy with Gaussian white noise on the raw signals (%)\n\nEvery test window's current, voltage and speed series of every motor gets noise of the series' power over 10^(SNR/10); the features are computed again from the noisy window.\n"
        );
        let mut head = String::from("| model |");
        let mut rule = String::from("|---|");
        for s in &self.snr_db {
            let _ = write!(head, " {s} dB |");
            rule.push_str("---:|");
        }
        let _ = writeln!(md, "{head} seed 001 at 5 dB |\n{rule}---:|");
        for (name, m) in &self.models {
            let seed = SEED_NOISE_5DB
                .iter()
                .find(|(n, _)| n == name)
                .map_or("-".to_owned(), |(_, a)| format!("{a}"));
            let cells: Vec<String> = m.noise_accuracy.iter().map(|a| pct(*a)).collect();
            let _ = writeln!(md, "| {} | {} | {seed} |", display(name), cells.join(" | "));
        }
    }

    /// Table 4: accuracy per operating condition.
    fn table_4(&self, md: &mut String) {
        use std::fmt::Write as _;
        let mut head = String::from("| model |");
        let mut rule = String::from("|---|");
        for c in Operating::ALL {
            let _ = write!(head, " {} |", c.name());
            rule.push_str("---:|");
        }
        let seed4: Vec<String> = SEED_TABLE_4
            .iter()
            .map(|a| a.map_or("-".into(), |a| format!("{a}")))
            .collect();
        let _ = writeln!(
            md,
            "\n## Table 4: trained on the constant condition only, tested on each condition (%)\n\nSeed 001's protocol: the networks are trained on the constant-speed nominal condition (0.5 m/s, no payload, flat; its episodes split 70 / 15 / 15: {} train / {} validation windows), then tested on that condition's test episodes and on every window of the conditions they never saw ({} test windows in all); mean over the seeds.\n",
            self.table_4_split.0, self.table_4_split.1, self.table_4_split.2
        );
        let _ = writeln!(md, "{head}\n{rule}");
        for (name, accs) in &self.table_4 {
            let cells: Vec<String> = accs
                .iter()
                .map(|a| format!("{:.1} +- {:.1}", 100.0 * a.mean, 100.0 * a.std))
                .collect();
            let _ = writeln!(md, "| {} | {} |", display(name), cells.join(" | "));
        }
        let _ = writeln!(md, "| GA-BP (seed 001) | {} |", seed4.join(" | "));
        let _ = writeln!(
            md,
            "\n### The Table 3 models (trained on every condition) per condition of their test windows (%)\n"
        );
        let _ = writeln!(md, "{head}\n{rule}");
        for (name, m) in &self.models {
            let cells: Vec<String> = m
                .condition_accuracy
                .iter()
                .map(|a| format!("{:.1}", 100.0 * a.mean))
                .collect();
            let _ = writeln!(md, "| {} | {} |", display(name), cells.join(" | "));
        }
    }

    /// The confusion matrices of the first seed.
    fn confusion(&self, md: &mut String) {
        use std::fmt::Write as _;
        let _ = writeln!(
            md,
            "\n## Confusion matrices (first seed; rows: truth F0..F5, columns: predicted)\n"
        );
        for (name, m) in &self.models {
            let _ = writeln!(md, "{}:\n```", display(name));
            for (c, row) in m.confusion.iter().enumerate() {
                let cells: Vec<String> = row.iter().map(|v| format!("{v:4}")).collect();
                let _ = writeln!(md, "F{c} {}", cells.join(" "));
            }
            let _ = writeln!(md, "```");
        }
    }

    /// The hidden-node sweep, when it ran.
    fn sweep_table(&self, md: &mut String) {
        use std::fmt::Write as _;
        if !self.hidden_sweep.is_empty() {
            let _ = writeln!(md, "\n## Hidden-node sweep (BP network, first seed)\n");
            let _ = writeln!(md, "| hidden | test accuracy % |\n|---:|---:|");
            for (h, a) in &self.hidden_sweep {
                let _ = writeln!(md, "| {h} | {:.1} |", 100.0 * a);
            }
        }
    }

    /// Writes the PNG plots into `dir`: the GA fitness curve, the hidden-node sweep and the
    /// noise robustness; returns their paths.
    pub fn plots(
        &self,
        dir: &std::path::Path,
    ) -> Result<Vec<std::path::PathBuf>, plots::PlotError> {
        let mut out = Vec::new();
        let fitness: Vec<(f64, f64)> = self
            .ga_fitness_curve
            .iter()
            .enumerate()
            .map(|(g, f)| ((g + 1) as f64, *f))
            .collect();
        let p = dir.join("ga-bp-fitness.png");
        plots::lines(
            &p,
            "GA-BP: best fitness 1/(E + delta) per generation (first seed)",
            "generation",
            "fitness",
            &[("best fitness", &fitness)],
        )?;
        out.push(p);
        if !self.hidden_sweep.is_empty() {
            let sweep: Vec<(f64, f64)> = self
                .hidden_sweep
                .iter()
                .map(|(h, a)| (*h as f64, 100.0 * a))
                .collect();
            let p = dir.join("ga-bp-hidden-sweep.png");
            plots::lines(
                &p,
                "BP network: test accuracy vs hidden nodes (first seed)",
                "hidden nodes",
                "accuracy, %",
                &[("test accuracy", &sweep)],
            )?;
            out.push(p);
        }
        let curves: Vec<(String, Vec<(f64, f64)>)> = self
            .models
            .iter()
            .map(|(name, m)| {
                (
                    display(name).to_owned(),
                    self.snr_db
                        .iter()
                        .zip(&m.noise_accuracy)
                        .map(|(s, a)| (*s, 100.0 * a.mean))
                        .collect(),
                )
            })
            .collect();
        let series: Vec<(&str, &[(f64, f64)])> = curves
            .iter()
            .map(|(n, c)| (n.as_str(), c.as_slice()))
            .collect();
        let p = dir.join("ga-bp-noise.png");
        plots::lines(
            &p,
            "Test accuracy vs SNR of added Gaussian noise",
            "SNR, dB",
            "accuracy, %",
            &series,
        )?;
        out.push(p);
        Ok(out)
    }
}
