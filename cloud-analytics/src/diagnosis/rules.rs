//! The best single-feature rule per class: how far one threshold on one feature gets. A class
//! that one rule finds would make the classifiers' comparison meaningless (the emulator would
//! be giving the answer away), so the experiment states these rules next to its tables.

use serde::Serialize;

use crate::dataset::DriveSet;

use super::CLASSES;

/// "class `class` if `feature` `>` (or `<`) `threshold`", fitted on the training windows.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Rule {
    /// The class it finds (0..=5 for F0..F5).
    pub class: usize,
    /// The feature.
    pub feature: String,
    /// `true`: the class above the threshold; `false`: below.
    pub above: bool,
    /// The threshold, in the feature's own units.
    pub threshold: f64,
    /// F1 of the rule on the training windows (one class against the rest).
    pub train_f1: f64,
    /// Precision on the test windows.
    pub test_precision: f64,
    /// Recall on the test windows.
    pub test_recall: f64,
    /// F1 on the test windows.
    pub test_f1: f64,
}

fn f1(tp: usize, fp: usize, fneg: usize) -> f64 {
    if tp == 0 {
        0.0
    } else {
        2.0 * tp as f64 / (2 * tp + fp + fneg) as f64
    }
}

/// The best rule for every class: over every feature and both directions, the threshold with
/// the highest F1 on `train` (one class against the rest), then its figures on `test`.
#[must_use]
pub fn best_rules(set: &DriveSet, train: &[usize], test: &[usize]) -> Vec<Rule> {
    let nf = set.feature_names.len();
    let mut best: Vec<Option<(f64, usize, bool, f64)>> = vec![None; CLASSES];
    let mut order: Vec<usize> = train.to_vec();
    for f in 0..nf {
        order.sort_by(|a, b| set.features[*a][f].total_cmp(&set.features[*b][f]));
        for (class, slot) in best.iter_mut().enumerate() {
            let positives = order.iter().filter(|i| set.class[**i] == class).count();
            // Below: the first k rows (ascending) predicted `class`.
            let (mut tp, mut fp) = (0usize, 0usize);
            for k in 0..order.len() {
                if set.class[order[k]] == class {
                    tp += 1;
                } else {
                    fp += 1;
                }
                let v = set.features[order[k]][f];
                let next = order.get(k + 1).map(|i| set.features[*i][f]);
                if next.is_some_and(|n| n.total_cmp(&v).is_eq()) {
                    continue;
                }
                let t = next.map_or(v, |n| f64::midpoint(v, n));
                // Rows 0..=k below t: "below" predicts them; "above" predicts the rest.
                let below = f1(tp, fp, positives - tp);
                let above = f1(positives - tp, (order.len() - k - 1) - (positives - tp), tp);
                for (score, is_above) in [(below, false), (above, true)] {
                    if slot.is_none_or(|s| score > s.0) {
                        *slot = Some((score, f, is_above, t));
                    }
                }
            }
        }
    }
    best.into_iter()
        .enumerate()
        .filter_map(|(class, b)| {
            let (train_f1, f, above, threshold) = b?;
            let hit = |i: usize| {
                let v = set.features[i][f];
                if above {
                    v > threshold
                } else {
                    v < threshold
                }
            };
            let (mut tp, mut fp, mut fneg) = (0, 0, 0);
            for &i in test {
                match (hit(i), set.class[i] == class) {
                    (true, true) => tp += 1,
                    (true, false) => fp += 1,
                    (false, true) => fneg += 1,
                    (false, false) => {}
                }
            }
            Some(Rule {
                class,
                feature: set.feature_names[f].clone(),
                above,
                threshold,
                train_f1,
                test_precision: tp as f64 / (tp + fp).max(1) as f64,
                test_recall: tp as f64 / (tp + fneg).max(1) as f64,
                test_f1: f1(tp, fp, fneg),
            })
        })
        .collect()
}

#[cfg(test)]
pub(crate) mod tests {
    use super::*;
    use crate::dataset::drive::Operating;

    pub(crate) fn set(features: Vec<Vec<f64>>, class: Vec<usize>) -> DriveSet {
        let n = class.len();
        DriveSet {
            meta: crate::dataset::Meta {
                name: "drive-faults".into(),
                source: "test".into(),
                created_ns: 0,
                parameters: serde_json::Value::Null,
                columns: Vec::new(),
                rows: n,
                sha256: String::new(),
                raw_sha256: None,
            },
            feature_names: vec!["a".into(), "b".into()],
            features,
            class,
            severity: vec![0.5; n],
            operating: vec![Operating::Constant; n],
            episode: (0..n as u64).collect(),
            raw: None,
            window_samples: 64,
        }
    }

    #[test]
    fn finds_the_feature_and_side_that_separates_a_class() {
        // Class 5 has b below -1; the others are spread over a; a says nothing.
        let mut features = Vec::new();
        let mut class = Vec::new();
        for i in 0..120 {
            let c = i % 6;
            let b = if c == 5 {
                -2.0 - (i % 7) as f64 * 0.1
            } else {
                (i % 11) as f64 * 0.1
            };
            features.push(vec![(i % 13) as f64, b]);
            class.push(c);
        }
        let s = set(features, class);
        let all: Vec<usize> = (0..120).collect();
        let rules = best_rules(&s, &all[..90], &all[90..]);
        let f5 = &rules[5];
        assert_eq!((f5.feature.as_str(), f5.above), ("b", false));
        assert!((f5.train_f1 - 1.0).abs() < 1e-12 && (f5.test_f1 - 1.0).abs() < 1e-12);
        assert!(
            f5.threshold < 0.0 && f5.threshold > -2.0,
            "{}",
            f5.threshold
        );
        // Class 0 shares its ranges with the others: no rule finds it well.
        assert!(rules[0].train_f1 < 0.6, "{:?}", rules[0]);
    }
}
