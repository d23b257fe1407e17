//! A multi-class RBF support vector machine (C-SVC, one-vs-one with voting, as LIBSVM and
//! scikit-learn's `SVC`), trained by sequential minimal optimisation with second-order working
//! set selection (Fan, Chen and Lin 2005, LIBSVM's solver without shrinking).
//!
//! Written here because the seed tunes C and gamma over a grid on the whole training set
//! (8,400 windows): smartcore's solver needs about a minute per fit at 2,400 rows. Speed
//! comes from the data, not from approximation: the squared distances between all training
//! rows are computed once ([`Distances`], eight-lane dot products on scoped threads) and every
//! grid point's kernel is `exp(-gamma d2)` of them; each binary problem keeps its kernel
//! matrix in memory, so an SMO iteration is two column reads and one pass over the gradient.

/// Squared Euclidean distances between all rows of a data set (`f32`, row-major `n x n`).
#[derive(Debug, Clone)]
pub struct Distances {
    n: usize,
    d2: Vec<f32>,
}

/// Dot product in eight lanes (vectorised by the compiler).
fn dot(a: &[f32], b: &[f32]) -> f32 {
    let mut acc = [0.0f32; 8];
    let (ca, cb) = (a.chunks_exact(8), b.chunks_exact(8));
    let (ra, rb) = (ca.remainder(), cb.remainder());
    for (x, y) in ca.zip(cb) {
        for k in 0..8 {
            acc[k] += x[k] * y[k];
        }
    }
    let mut s: f32 = acc.iter().sum();
    for (x, y) in ra.iter().zip(rb) {
        s += x * y;
    }
    s
}

/// Row-major `f32` copy of `x` (`n` rows of `nf`).
fn to_f32(x: &[f64]) -> Vec<f32> {
    x.iter().map(|v| *v as f32).collect()
}

/// Squared distances of every row of `a` to every row of `b` (`na x nb`), on `threads`.
fn cross_d2(a: &[f32], b: &[f32], nf: usize, threads: usize) -> Vec<f32> {
    let (na, nb) = (a.len() / nf.max(1), b.len() / nf.max(1));
    let norm = |m: &[f32]| -> Vec<f32> { m.chunks(nf.max(1)).map(|r| dot(r, r)).collect() };
    let (sa, sb) = (norm(a), norm(b));
    let rows: Vec<usize> = (0..na).collect();
    let chunk = na.div_ceil(threads.max(1)).max(1);
    let parts = super::par_map(&rows.chunks(chunk).collect::<Vec<_>>(), threads, |rs| {
        let mut out = Vec::with_capacity(rs.len() * nb);
        for &i in *rs {
            let ai = &a[i * nf..(i + 1) * nf];
            for j in 0..nb {
                let d = sa[i] + sb[j] - 2.0 * dot(ai, &b[j * nf..(j + 1) * nf]);
                out.push(d.max(0.0));
            }
        }
        out
    });
    parts.concat()
}

impl Distances {
    /// The distances between the `n` rows of `x` (row-major, `nf` features), on `threads`.
    #[must_use]
    pub fn of(x: &[f64], nf: usize, threads: usize) -> Self {
        let xf = to_f32(x);
        let n = xf.len() / nf.max(1);
        Self {
            n,
            d2: cross_d2(&xf, &xf, nf, threads),
        }
    }

    fn at(&self, i: usize, j: usize) -> f32 {
        self.d2[i * self.n + j]
    }
}

/// scikit-learn's `gamma = "scale"` for the rows `x` of `nf` features: `1 / (nf var(x))`,
/// the variance over every value.
#[must_use]
pub fn scale_gamma(x: &[f64], nf: usize) -> f64 {
    let n = x.len().max(1) as f64;
    let mean = x.iter().sum::<f64>() / n;
    let var = x.iter().map(|v| (v - mean).powi(2)).sum::<f64>() / n;
    1.0 / (nf as f64 * var.max(1e-12))
}

/// One binary C-SVC of the one-vs-one set: class `a` (+1) against class `b` (-1).
#[derive(Debug, Clone)]
struct Binary {
    a: usize,
    b: usize,
    /// Support vectors (training-row indices) and their `alpha y`.
    sv: Vec<(usize, f64)>,
    rho: f64,
    iterations: usize,
}

/// The analytic step on the pair `(i, j)`, clipped to the box `[0, c]` (LIBSVM's update).
fn step_pair(
    alpha: &mut [f64],
    (i, j): (usize, usize),
    (yi, yj): (f64, f64),
    (gi, gj): (f64, f64),
    quad: f64,
    c: f64,
) {
    let (oi, oj) = (alpha[i], alpha[j]);
    if (yi - yj).abs() > 0.0 {
        let delta = (-gi - gj) / quad;
        let diff = oi - oj;
        alpha[i] += delta;
        alpha[j] += delta;
        if diff > 0.0 {
            if alpha[j] < 0.0 {
                alpha[j] = 0.0;
                alpha[i] = diff;
            }
        } else if alpha[i] < 0.0 {
            alpha[i] = 0.0;
            alpha[j] = -diff;
        }
        if diff > 0.0 {
            if alpha[i] > c {
                alpha[i] = c;
                alpha[j] = c - diff;
            }
        } else if alpha[j] > c {
            alpha[j] = c;
            alpha[i] = c + diff;
        }
    } else {
        let delta = (gi - gj) / quad;
        let sum = oi + oj;
        alpha[i] -= delta;
        alpha[j] += delta;
        if sum > c {
            if alpha[i] > c {
                alpha[i] = c;
                alpha[j] = sum - c;
            }
        } else if alpha[j] < 0.0 {
            alpha[j] = 0.0;
            alpha[i] = sum;
        }
        if sum > c {
            if alpha[j] > c {
                alpha[j] = c;
                alpha[i] = sum - c;
            }
        } else if alpha[i] < 0.0 {
            alpha[i] = 0.0;
            alpha[j] = sum;
        }
    }
}

/// rho: the mean of `y G` over the free alphas, else the middle of its bounds.
fn rho_of(alpha: &[f64], y: &[f64], g: &[f64], c: f64) -> f64 {
    let (mut ub, mut lb, mut free, mut sum) = (f64::INFINITY, f64::NEG_INFINITY, 0usize, 0.0);
    for t in 0..y.len() {
        let yg = y[t] * g[t];
        if alpha[t] >= c {
            if y[t] < 0.0 {
                ub = ub.min(yg);
            } else {
                lb = lb.max(yg);
            }
        } else if alpha[t] <= 0.0 {
            if y[t] > 0.0 {
                ub = ub.min(yg);
            } else {
                lb = lb.max(yg);
            }
        } else {
            free += 1;
            sum += yg;
        }
    }
    if free > 0 {
        sum / free as f64
    } else {
        f64::midpoint(ub, lb)
    }
}

/// SMO on one binary problem with its kernel matrix `k` (`m x m`), labels `y` (+-1), bound
/// `c`, stopping tolerance `eps` (LIBSVM's 1e-3): `(alpha, rho, iterations)`.
#[allow(clippy::many_single_char_names)]
fn smo(k: &[f32], y: &[f64], c: f64, eps: f64) -> (Vec<f64>, f64, usize) {
    const TAU: f64 = 1e-12;
    let m = y.len();
    let kk = |i: usize, j: usize| f64::from(k[i * m + j]);
    let mut alpha = vec![0.0; m];
    let mut g = vec![-1.0; m];
    let up = |t: usize, al: &[f64]| (y[t] > 0.0 && al[t] < c) || (y[t] < 0.0 && al[t] > 0.0);
    let low = |t: usize, al: &[f64]| (y[t] > 0.0 && al[t] > 0.0) || (y[t] < 0.0 && al[t] < c);
    let max_iter = (100 * m).max(10_000_000);
    let mut iter = 0;
    while iter < max_iter {
        // i: the most violating index of I_up.
        let mut gmax = f64::NEG_INFINITY;
        let mut i = usize::MAX;
        for t in 0..m {
            if up(t, &alpha) {
                let v = -y[t] * g[t];
                if v >= gmax {
                    gmax = v;
                    i = t;
                }
            }
        }
        if i == usize::MAX {
            break;
        }
        // j: the second-order choice in I_low.
        let mut gmax2 = f64::NEG_INFINITY;
        let mut best = f64::INFINITY;
        let mut j = usize::MAX;
        let kii = kk(i, i);
        let row_i = &k[i * m..(i + 1) * m];
        for t in 0..m {
            if low(t, &alpha) {
                let ytg = y[t] * g[t];
                gmax2 = gmax2.max(ytg);
                let b = gmax + ytg;
                if b > 0.0 {
                    let a = kii + kk(t, t) - 2.0 * f64::from(row_i[t]);
                    let obj = -(b * b) / if a > 0.0 { a } else { TAU };
                    if obj <= best {
                        best = obj;
                        j = t;
                    }
                }
            }
        }
        if gmax + gmax2 < eps || j == usize::MAX {
            break;
        }
        iter += 1;
        let (oi, oj) = (alpha[i], alpha[j]);
        let kij = f64::from(row_i[j]);
        let quad = (kii + kk(j, j) - 2.0 * kij).max(TAU);
        step_pair(&mut alpha, (i, j), (y[i], y[j]), (g[i], g[j]), quad, c);
        let (di, dj) = (alpha[i] - oi, alpha[j] - oj);
        let row_j = &k[j * m..(j + 1) * m];
        for t in 0..m {
            g[t] += y[t] * (y[i] * f64::from(row_i[t]) * di + y[j] * f64::from(row_j[t]) * dj);
        }
    }
    let rho = rho_of(&alpha, y, &g, c);
    (alpha, rho, iter)
}

/// A trained multi-class RBF SVM.
#[derive(Debug, Clone)]
pub struct Svm {
    nf: usize,
    gamma: f64,
    /// The training rows the support vectors point into (`f32`, row-major).
    rows: Vec<f32>,
    machines: Vec<Binary>,
    classes: usize,
}

/// The C-SVC's settings.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SvmParams {
    /// Bound of the dual variables (regularisation).
    pub c: f64,
    /// RBF kernel `exp(-gamma |x - y|^2)`.
    pub gamma: f64,
    /// Stopping tolerance on the KKT violation (LIBSVM's default 1e-3).
    pub eps: f64,
}

impl Svm {
    /// Trains the one-vs-one machines on `x` (`n` rows of `nf`, row-major) with classes `y`
    /// (`0..classes`), using the precomputed `d` of those rows, on `threads`.
    #[must_use]
    pub fn train(
        x: &[f64],
        y: &[usize],
        classes: usize,
        d: &Distances,
        p: SvmParams,
        threads: usize,
    ) -> Self {
        let nf = x.len() / y.len().max(1);
        let pairs: Vec<(usize, usize)> = (0..classes)
            .flat_map(|a| ((a + 1)..classes).map(move |b| (a, b)))
            .collect();
        let machines = super::par_map(&pairs, threads, |&(a, b)| {
            let idx: Vec<usize> = (0..y.len()).filter(|i| y[*i] == a || y[*i] == b).collect();
            let m = idx.len();
            let mut k = vec![0.0f32; m * m];
            for (r, &i) in idx.iter().enumerate() {
                for (s, &j) in idx.iter().enumerate() {
                    k[r * m + s] = (-(p.gamma as f32) * d.at(i, j)).exp();
                }
            }
            let labels: Vec<f64> = idx
                .iter()
                .map(|i| if y[*i] == a { 1.0 } else { -1.0 })
                .collect();
            let (alpha, rho, iterations) = smo(&k, &labels, p.c, p.eps);
            let sv = idx
                .iter()
                .zip(&alpha)
                .zip(&labels)
                .filter(|((_, al), _)| **al > 0.0)
                .map(|((i, al), l)| (*i, al * l))
                .collect();
            Binary {
                a,
                b,
                sv,
                rho,
                iterations,
            }
        });
        Self {
            nf,
            gamma: p.gamma,
            rows: to_f32(x),
            machines,
            classes,
        }
    }

    /// Support vectors (distinct training rows over all machines).
    #[must_use]
    pub fn support_vectors(&self) -> usize {
        let mut all: Vec<usize> = self
            .machines
            .iter()
            .flat_map(|m| m.sv.iter().map(|s| s.0))
            .collect();
        all.sort_unstable();
        all.dedup();
        all.len()
    }

    /// SMO iterations summed over the machines.
    #[must_use]
    pub fn iterations(&self) -> usize {
        self.machines.iter().map(|m| m.iterations).sum()
    }

    /// The predicted classes of the `n` rows of `x` (row-major), on `threads`.
    #[must_use]
    pub fn predict(&self, x: &[f64], threads: usize) -> Vec<usize> {
        let nf = self.nf;
        let mut used: Vec<usize> = self
            .machines
            .iter()
            .flat_map(|m| m.sv.iter().map(|s| s.0))
            .collect();
        used.sort_unstable();
        used.dedup();
        let mut at = vec![usize::MAX; self.rows.len() / nf.max(1)];
        let mut svs = Vec::with_capacity(used.len() * nf);
        for (k, &i) in used.iter().enumerate() {
            at[i] = k;
            svs.extend_from_slice(&self.rows[i * nf..(i + 1) * nf]);
        }
        let xf = to_f32(x);
        let d2 = cross_d2(&xf, &svs, nf, threads);
        let nsv = used.len();
        (0..xf.len() / nf.max(1))
            .map(|r| {
                let kr: Vec<f64> = d2[r * nsv..(r + 1) * nsv]
                    .iter()
                    .map(|d| (-self.gamma * f64::from(*d)).exp())
                    .collect();
                let mut votes = vec![0usize; self.classes];
                for m in &self.machines {
                    let f: f64 =
                        m.sv.iter().map(|(i, coef)| coef * kr[at[*i]]).sum::<f64>() - m.rho;
                    votes[if f > 0.0 { m.a } else { m.b }] += 1;
                }
                // The first class with the most votes, as LIBSVM.
                let top = votes.iter().copied().max().unwrap_or(0);
                votes.iter().position(|v| *v == top).unwrap_or(0)
            })
            .collect()
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use rand::{Rng, SeedableRng};

    #[test]
    fn separates_three_classes_on_rings_that_no_line_separates() {
        // Three concentric rings in 2-D plus noise dimensions.
        let mut rng = rand::rngs::StdRng::seed_from_u64(3);
        let (mut x, mut y) = (Vec::new(), Vec::new());
        for n in 0..600 {
            let class = n % 3;
            let r = 1.0 + class as f64 + rng.random_range(-0.3..0.3);
            let a: f64 = rng.random_range(0.0..std::f64::consts::TAU);
            x.extend([r * a.cos(), r * a.sin(), rng.random_range(-0.1..0.1)]);
            y.push(class);
        }
        let (train_x, test_x) = x.split_at(450 * 3);
        let (train_y, test_y) = y.split_at(450);
        let d = Distances::of(train_x, 3, 2);
        let p = SvmParams {
            c: 10.0,
            gamma: 1.0,
            eps: 1e-3,
        };
        let svm = Svm::train(train_x, train_y, 3, &d, p, 2);
        let pred = svm.predict(test_x, 2);
        let acc = pred.iter().zip(test_y).filter(|(a, b)| a == b).count() as f64 / 150.0;
        assert!(acc > 0.95, "{acc}");
        assert!(svm.support_vectors() < 450);
        // A linear-ish kernel (tiny gamma) cannot separate rings.
        let flat = Svm::train(train_x, train_y, 3, &d, SvmParams { gamma: 1e-4, ..p }, 2);
        let pred = flat.predict(test_x, 2);
        let acc = pred.iter().zip(test_y).filter(|(a, b)| a == b).count() as f64 / 150.0;
        assert!(acc < 0.8, "{acc}");
    }

    #[test]
    fn the_dual_solution_meets_the_kkt_conditions() {
        let mut rng = rand::rngs::StdRng::seed_from_u64(5);
        let m = 80;
        let pts: Vec<[f64; 2]> = (0..m)
            .map(|i| {
                let s = if i % 2 == 0 { 1.0 } else { -1.0 };
                [
                    s * 0.5 + rng.random_range(-1.0..1.0),
                    rng.random_range(-1.0..1.0),
                ]
            })
            .collect();
        let y: Vec<f64> = (0..m)
            .map(|i| if i % 2 == 0 { 1.0 } else { -1.0 })
            .collect();
        let k: Vec<f32> = (0..m * m)
            .map(|n| {
                let (a, b) = (pts[n / m], pts[n % m]);
                (-((a[0] - b[0]).powi(2) + (a[1] - b[1]).powi(2))).exp() as f32
            })
            .collect();
        let c = 2.0;
        let (alpha, rho, _) = smo(&k, &y, c, 1e-4);
        let sum: f64 = alpha.iter().zip(&y).map(|(a, l)| a * l).sum();
        assert!(sum.abs() < 1e-9, "y'alpha = {sum}");
        for t in 0..m {
            let f: f64 = (0..m)
                .map(|s| alpha[s] * y[s] * f64::from(k[t * m + s]))
                .sum::<f64>()
                - rho;
            let margin = y[t] * f;
            if alpha[t] <= 0.0 {
                assert!(margin >= 1.0 - 1e-2, "{t}: alpha 0, margin {margin}");
            } else if alpha[t] >= c {
                assert!(margin <= 1.0 + 1e-2, "{t}: alpha C, margin {margin}");
            } else {
                assert!((margin - 1.0).abs() < 1e-2, "{t}: free, margin {margin}");
            }
        }
    }
}
