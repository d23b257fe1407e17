//! A random forest classifier (Breiman's: bootstrap samples, CART trees grown on the Gini
//! impurity with `floor(sqrt(n_features))` features drawn at every node, depth limited),
//! predicting by the trees' averaged class distributions, as scikit-learn's
//! `RandomForestClassifier` does.
//!
//! Written here because smartcore 0.7's forest, with the same trees, depth and features per
//! split, reached 47 % on the drive-fault windows where scikit-learn's reaches 75 % on the same
//! split (`bench-results/analytics.md`); the cause inside smartcore was not found.

use rand::seq::index::sample;
use rand::{Rng, SeedableRng};

/// One node: a split, or a leaf's class distribution.
#[derive(Debug, Clone)]
enum Node {
    Split {
        feature: usize,
        threshold: f64,
        left: usize,
        right: usize,
    },
    Leaf(Vec<f64>),
}

/// One tree, its nodes in an arena (the root first).
#[derive(Debug, Clone)]
struct Tree {
    nodes: Vec<Node>,
}

impl Tree {
    fn distribution(&self, row: &[f64]) -> &[f64] {
        let mut at = 0;
        loop {
            match &self.nodes[at] {
                Node::Split {
                    feature,
                    threshold,
                    left,
                    right,
                } => {
                    at = if row[*feature] <= *threshold {
                        *left
                    } else {
                        *right
                    }
                }
                Node::Leaf(p) => return p,
            }
        }
    }
}

/// The forest's settings.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct ForestParams {
    /// Trees.
    pub trees: usize,
    /// Depth limit (the root is depth 0).
    pub max_depth: usize,
    /// Seed of the bootstrap samples and the features drawn.
    pub seed: u64,
}

/// A trained random forest.
#[derive(Debug, Clone)]
pub struct Forest {
    nf: usize,
    classes: usize,
    trees: Vec<Tree>,
}

fn gini(counts: &[usize], n: usize) -> f64 {
    if n == 0 {
        return 0.0;
    }
    let n = n as f64;
    1.0 - counts.iter().map(|c| (*c as f64 / n).powi(2)).sum::<f64>()
}

/// Grows one tree on the bootstrap sample `rows` (indices into `x`, repeated as drawn).
fn grow(
    x: &[f64],
    y: &[usize],
    nf: usize,
    classes: usize,
    rows: Vec<usize>,
    max_depth: usize,
    rng: &mut impl Rng,
) -> Tree {
    let mtry = ((nf as f64).sqrt().floor() as usize).max(1);
    let mut nodes = vec![Node::Leaf(Vec::new())];
    let mut stack = vec![(0usize, rows, 0usize)];
    let mut pairs: Vec<(f64, usize)> = Vec::new();
    while let Some((id, rows, depth)) = stack.pop() {
        let mut counts = vec![0usize; classes];
        for &r in &rows {
            counts[y[r]] += 1;
        }
        let n = rows.len();
        let leaf = |counts: &[usize]| {
            Node::Leaf(counts.iter().map(|c| *c as f64 / n.max(1) as f64).collect())
        };
        let pure = counts.iter().filter(|c| **c > 0).count() <= 1;
        if depth >= max_depth || pure || n < 2 {
            nodes[id] = leaf(&counts);
            continue;
        }
        let parent = gini(&counts, n);
        // The best (gain, feature, threshold) over the features drawn for this node.
        let mut best: Option<(f64, usize, f64)> = None;
        for feature in sample(rng, nf, mtry.min(nf)) {
            pairs.clear();
            pairs.extend(rows.iter().map(|r| (x[r * nf + feature], y[*r])));
            pairs.sort_unstable_by(|a, b| a.0.total_cmp(&b.0));
            let mut left = vec![0usize; classes];
            for k in 0..n - 1 {
                left[pairs[k].1] += 1;
                if pairs[k].0.total_cmp(&pairs[k + 1].0).is_eq() {
                    continue;
                }
                let nl = k + 1;
                let nr = n - nl;
                let right: Vec<usize> = counts.iter().zip(&left).map(|(c, l)| c - l).collect();
                let gain = parent
                    - (nl as f64 * gini(&left, nl) + nr as f64 * gini(&right, nr)) / n as f64;
                if best.is_none_or(|b| gain > b.0) {
                    best = Some((gain, feature, f64::midpoint(pairs[k].0, pairs[k + 1].0)));
                }
            }
        }
        let Some((_, feature, threshold)) = best.filter(|b| b.0 > 0.0) else {
            nodes[id] = leaf(&counts);
            continue;
        };
        let (l, r): (Vec<usize>, Vec<usize>) = rows
            .into_iter()
            .partition(|row| x[row * nf + feature] <= threshold);
        let (li, ri) = (nodes.len(), nodes.len() + 1);
        nodes.push(Node::Leaf(Vec::new()));
        nodes.push(Node::Leaf(Vec::new()));
        nodes[id] = Node::Split {
            feature,
            threshold,
            left: li,
            right: ri,
        };
        stack.push((li, l, depth + 1));
        stack.push((ri, r, depth + 1));
    }
    Tree { nodes }
}

impl Forest {
    /// Trains on `x` (`y.len()` rows of `nf`, row-major) with classes `y` (`0..classes`), the
    /// trees on `threads`; tree `t` draws from seed `seed + t`, so a seed gives one forest.
    #[must_use]
    pub fn train(x: &[f64], y: &[usize], classes: usize, p: ForestParams, threads: usize) -> Self {
        let n = y.len();
        let nf = x.len() / n.max(1);
        let ids: Vec<usize> = (0..p.trees).collect();
        let trees = super::par_map(&ids, threads, |t| {
            let mut rng = rand::rngs::StdRng::seed_from_u64(p.seed.wrapping_add(*t as u64));
            let rows: Vec<usize> = (0..n).map(|_| rng.random_range(0..n)).collect();
            grow(x, y, nf, classes, rows, p.max_depth, &mut rng)
        });
        Self { nf, classes, trees }
    }

    /// The predicted classes of the rows of `x` (row-major): the class with the highest mean
    /// probability over the trees.
    #[must_use]
    pub fn predict(&self, x: &[f64]) -> Vec<usize> {
        x.chunks(self.nf.max(1))
            .map(|row| {
                let mut p = vec![0.0; self.classes];
                for t in &self.trees {
                    for (a, b) in p.iter_mut().zip(t.distribution(row)) {
                        *a += b;
                    }
                }
                p.iter()
                    .enumerate()
                    .max_by(|a, b| a.1.total_cmp(b.1).then(b.0.cmp(&a.0)))
                    .map_or(0, |(k, _)| k)
            })
            .collect()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn learns_an_axis_aligned_checkerboard_and_a_seed_gives_one_forest() {
        let mut rng = rand::rngs::StdRng::seed_from_u64(2);
        let (mut x, mut y) = (Vec::new(), Vec::new());
        for _ in 0..800 {
            let (a, b): (f64, f64) = (rng.random_range(0.0..4.0), rng.random_range(0.0..4.0));
            // Two classes on a 2 x 2 board (exclusive or: no single split and no sum of
            // single splits tells them apart), plus a noise feature.
            let class = usize::from((a > 2.0) != (b > 2.0));
            x.extend([a, b, rng.random_range(0.0..1.0)]);
            y.push(class);
        }
        let p = ForestParams {
            trees: 30,
            max_depth: 6,
            seed: 4,
        };
        let f = Forest::train(&x[..600 * 3], &y[..600], 2, p, 2);
        let pred = f.predict(&x[600 * 3..]);
        let acc = pred.iter().zip(&y[600..]).filter(|(a, b)| a == b).count() as f64 / 200.0;
        assert!(acc > 0.95, "{acc}");
        let again = Forest::train(&x[..600 * 3], &y[..600], 2, p, 1);
        assert_eq!(again.predict(&x[600 * 3..]), pred);
        // A stump cannot draw the board.
        let stump = Forest::train(
            &x[..600 * 3],
            &y[..600],
            4,
            ForestParams { max_depth: 1, ..p },
            2,
        );
        let acc1 = stump
            .predict(&x[600 * 3..])
            .iter()
            .zip(&y[600..])
            .filter(|(a, b)| a == b)
            .count() as f64
            / 200.0;
        assert!(acc1 < 0.7, "{acc1}");
    }
}
