//! A trained model as a document: the network, the input scaling fitted on its training data,
//! what its outputs mean, and where it came from (algorithm, metrics, data-set hash, version).

use std::collections::BTreeMap;

use protocol::codec::Document;
use serde::{Deserialize, Serialize};

use crate::mlp::{Mlp, Output};

/// Why a model document cannot be used.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum ModelError {
    /// The document's parts do not fit together.
    #[error("model `{name}` v{version}: {message}")]
    Inconsistent {
        /// Model name.
        name: String,
        /// Version.
        version: u32,
        /// What does not fit.
        message: String,
    },
    /// An input vector of the wrong length.
    #[error("model `{name}` takes {expected} inputs, got {found}")]
    Inputs {
        /// Model name.
        name: String,
        /// Inputs the model takes.
        expected: usize,
        /// Inputs given.
        found: usize,
    },
}

/// An affine scaling per column: `scaled = (x - offset) / scale` (z-score: mean and standard
/// deviation; min-max: minimum and range), then limited to `[-clip, clip]` if set (seed 001's
/// 3-sigma outlier treatment: an outlier is pulled back to 3 standard deviations).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Scaler {
    /// Subtracted per column.
    pub offset: Vec<f64>,
    /// Divided by per column (never zero).
    pub scale: Vec<f64>,
    /// Scaled values are limited to `[-clip, clip]`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub clip: Option<f64>,
}

impl Scaler {
    /// The z-score scaler of `rows` (each `n` columns).
    #[must_use]
    pub fn z_score<'a>(rows: impl Iterator<Item = &'a [f64]> + Clone, n: usize) -> Self {
        let mut mean = vec![0.0; n];
        let mut count = 0.0;
        for r in rows.clone() {
            for (m, v) in mean.iter_mut().zip(r) {
                *m += v;
            }
            count += 1.0;
        }
        for m in &mut mean {
            *m /= f64::max(count, 1.0);
        }
        let mut var = vec![0.0; n];
        for r in rows {
            for (k, v) in r.iter().enumerate().take(n) {
                var[k] += (v - mean[k]).powi(2);
            }
        }
        Self {
            offset: mean,
            scale: var
                .iter()
                .map(|v| (v / f64::max(count, 1.0)).sqrt().max(1e-12))
                .collect(),
            clip: None,
        }
    }

    /// Scales `x` into `out`.
    pub fn apply_into(&self, x: &[f64], out: &mut Vec<f64>) {
        out.clear();
        let clip = self.clip.unwrap_or(f64::INFINITY);
        out.extend(
            x.iter()
                .zip(self.offset.iter().zip(&self.scale))
                .map(|(v, (o, s))| ((v - o) / s).clamp(-clip, clip)),
        );
    }

    /// Scales `x`.
    #[must_use]
    pub fn apply(&self, x: &[f64]) -> Vec<f64> {
        let mut out = Vec::with_capacity(x.len());
        self.apply_into(x, &mut out);
        out
    }

    /// Undoes the scaling of one column's value.
    #[must_use]
    pub fn invert(&self, column: usize, scaled: f64) -> f64 {
        scaled * self.scale[column] + self.offset[column]
    }
}

/// What a model predicts.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Task {
    /// Class probabilities over these class names.
    Classification {
        /// Class names, in output order.
        classes: Vec<String>,
    },
    /// One value per output, scaled back with `output_scaler`.
    Regression {
        /// Output names.
        outputs: Vec<String>,
        /// Scaling of the outputs (the network predicts scaled values).
        output_scaler: Scaler,
    },
}

/// A trained model.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ModelDocument {
    /// Registry name (`drive-faults`, `gripper-current`).
    pub name: String,
    /// Version, assigned by the registry on publication (0 before). (`version` is the
    /// envelope's schema version.)
    pub model_version: u32,
    /// Training algorithm (`ga-bp`, `pso-bp`, `bpnn`, ...).
    pub algorithm: String,
    /// Training time, ns since the Unix epoch.
    pub trained_ns: u64,
    /// Test metrics of the training run (accuracy, `macro_f1`, r2, rmse, ...).
    pub metrics: BTreeMap<String, f64>,
    /// SHA-256 of the data set it was trained on.
    pub dataset_sha256: String,
    /// Input names, in order.
    pub inputs: Vec<String>,
    /// Input scaling.
    pub input_scaler: Scaler,
    /// What the outputs are.
    pub task: Task,
    /// The network.
    pub network: Mlp,
}

impl Document for ModelDocument {
    const SCHEMA: &'static str = "twinmesh.model";
    const VERSION: u32 = 1;

    fn validate(&self) -> Result<(), String> {
        self.check().map_err(|e| e.to_string())
    }
}

impl ModelDocument {
    /// Checks that the parts fit: input names, scaler and network sizes, outputs, finite
    /// parameters.
    pub fn check(&self) -> Result<(), ModelError> {
        let bad = |message: String| ModelError::Inconsistent {
            name: self.name.clone(),
            version: self.model_version,
            message,
        };
        let n = &self.network;
        if n.params.len() != Mlp::param_count(n.n_in, n.n_hidden, n.n_out) {
            return Err(bad(format!(
                "{} parameters for a {}-{}-{} network (expected {})",
                n.params.len(),
                n.n_in,
                n.n_hidden,
                n.n_out,
                Mlp::param_count(n.n_in, n.n_hidden, n.n_out)
            )));
        }
        if self.inputs.len() != n.n_in
            || self.input_scaler.offset.len() != n.n_in
            || self.input_scaler.scale.len() != n.n_in
        {
            return Err(bad(format!(
                "{} input names and a {}/{}-column scaler for {} network inputs",
                self.inputs.len(),
                self.input_scaler.offset.len(),
                self.input_scaler.scale.len(),
                n.n_in
            )));
        }
        if self.input_scaler.scale.contains(&0.0) {
            return Err(bad("an input scale is zero".into()));
        }
        match &self.task {
            Task::Classification { classes } => {
                if classes.len() != n.n_out || n.output != Output::Softmax {
                    return Err(bad(format!(
                        "{} classes for {} {:?} outputs (a classifier has softmax outputs, one per class)",
                        classes.len(),
                        n.n_out,
                        n.output
                    )));
                }
            }
            Task::Regression {
                outputs,
                output_scaler,
            } => {
                if outputs.len() != n.n_out
                    || output_scaler.offset.len() != n.n_out
                    || output_scaler.scale.len() != n.n_out
                {
                    return Err(bad(format!(
                        "{} output names and a {}-column output scaler for {} outputs",
                        outputs.len(),
                        output_scaler.offset.len(),
                        n.n_out
                    )));
                }
            }
        }
        if n.params
            .iter()
            .chain(&self.input_scaler.offset)
            .chain(&self.input_scaler.scale)
            .any(|v| !v.is_finite())
        {
            return Err(bad("a parameter is not finite".into()));
        }
        Ok(())
    }

    /// The model's outputs for raw inputs `x`: class probabilities, or values in their units.
    pub fn predict(&self, x: &[f64]) -> Result<Vec<f64>, ModelError> {
        if x.len() != self.network.n_in {
            return Err(ModelError::Inputs {
                name: self.name.clone(),
                expected: self.network.n_in,
                found: x.len(),
            });
        }
        let out = self.network.predict(&self.input_scaler.apply(x));
        Ok(match &self.task {
            Task::Classification { .. } => out,
            Task::Regression { output_scaler, .. } => out
                .iter()
                .enumerate()
                .map(|(k, v)| output_scaler.invert(k, *v))
                .collect(),
        })
    }

    /// The most probable class and the probabilities (for a classifier; a regressor's first
    /// output index otherwise).
    pub fn classify(&self, x: &[f64]) -> Result<(usize, Vec<f64>), ModelError> {
        let p = self.predict(x)?;
        let best = p
            .iter()
            .enumerate()
            .max_by(|a, b| a.1.total_cmp(b.1))
            .map_or(0, |(k, _)| k);
        Ok((best, p))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::mlp::Hidden;

    fn regressor() -> ModelDocument {
        let n = Mlp::param_count(2, 3, 1);
        ModelDocument {
            name: protocol::ModelName::GripperCurrent.to_string(),
            model_version: 1,
            algorithm: "pso-bp".into(),
            trained_ns: 0,
            metrics: BTreeMap::new(),
            dataset_sha256: "00".into(),
            inputs: vec!["diameter_mm".into(), "opening_pct".into()],
            input_scaler: Scaler {
                offset: vec![0.5, 10.0],
                scale: vec![3.0, 90.0],
                clip: None,
            },
            task: Task::Regression {
                outputs: vec!["current_ma".into()],
                output_scaler: Scaler {
                    offset: vec![10.0],
                    scale: vec![45.0],
                    clip: None,
                },
            },
            network: Mlp::new(2, 3, 1, Hidden::Relu, Output::Linear, vec![0.1; n]),
        }
    }

    #[test]
    fn a_consistent_model_predicts_in_its_units_and_round_trips() {
        let m = regressor();
        m.check().unwrap();
        let scaled = m.network.predict(&[0.5, 0.5])[0];
        let y = m.predict(&[2.0, 55.0]).unwrap()[0];
        assert!((y - (10.0 + 45.0 * scaled)).abs() < 1e-12);
        let bytes = protocol::encode(&m).unwrap();
        assert_eq!(protocol::decode::<ModelDocument>(&bytes).unwrap(), m);
        assert!(matches!(
            m.predict(&[1.0]),
            Err(ModelError::Inputs {
                expected: 2,
                found: 1,
                ..
            })
        ));
    }

    #[test]
    fn inconsistent_models_are_refused_with_the_reason() {
        let mut m = regressor();
        m.inputs.pop();
        assert!(m.check().unwrap_err().to_string().contains("1 input names"));
        let mut m = regressor();
        m.network.params.pop();
        assert!(m.check().unwrap_err().to_string().contains("parameters"));
        let mut m = regressor();
        m.task = Task::Classification {
            classes: vec!["a".into()],
        };
        assert!(m.check().unwrap_err().to_string().contains("softmax"));
    }

    #[test]
    fn z_score_scaling_centres_and_inverts() {
        let rows = [[1.0, 10.0], [3.0, 30.0]];
        let s = Scaler::z_score(rows.iter().map(<[f64; 2]>::as_slice), 2);
        assert_eq!(s.apply(&[2.0, 20.0]), vec![0.0, 0.0]);
        let clipped = Scaler {
            clip: Some(3.0),
            ..s.clone()
        };
        assert_eq!(clipped.apply(&[100.0, 20.0]), vec![3.0, 0.0]);
        assert!((s.invert(1, 1.0) - 30.0).abs() < 1e-12);
    }
}
