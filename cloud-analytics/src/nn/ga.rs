//! The genetic algorithm of seed 001's GA-BP: a chromosome is the hidden-node count plus every
//! weight and threshold of the network (sized for the largest hidden layer; a smaller count
//! uses the first nodes), population 50, 300 generations, crossover 0.9, mutation 0.1, fitness
//! `1 / (E + delta)` with `E` the network's training error.

use rand::Rng;
use rand_distr::{Distribution, Normal};

use super::mlp::Mlp;

/// GA settings.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Ga {
    /// Population size.
    pub population: usize,
    /// Generations.
    pub generations: usize,
    /// Probability that two parents cross over.
    pub crossover: f64,
    /// Probability that a gene mutates.
    pub mutation: f64,
    /// The `delta` of the fitness `1 / (E + delta)`.
    pub delta: f64,
    /// Hidden-node counts searched, inclusive.
    pub hidden: (usize, usize),
    /// Weights start uniform in `[-bound, bound]` and are kept there.
    pub bound: f64,
    /// Standard deviation of a weight mutation.
    pub mutation_sigma: f64,
    /// Best chromosomes copied unchanged into the next generation.
    pub elite: usize,
    /// Tournament size of the parent selection.
    pub tournament: usize,
    /// Threads evaluating a generation's chromosomes.
    pub threads: usize,
}

impl Default for Ga {
    fn default() -> Self {
        Self {
            population: 50,
            generations: 300,
            crossover: 0.9,
            mutation: 0.1,
            delta: 1e-3,
            hidden: (4, 15),
            bound: 1.0,
            mutation_sigma: 0.3,
            elite: 2,
            tournament: 3,
            threads: 1,
        }
    }
}

/// A chromosome: the hidden-node count and the genes of the largest network.
#[derive(Debug, Clone, PartialEq)]
pub struct Chromosome {
    /// Hidden nodes used.
    pub hidden: usize,
    /// Weights and thresholds of a `n_in -> max_hidden -> n_out` network (its flat layout).
    pub genes: Vec<f64>,
}

/// The parameters of the `n_in -> hidden -> n_out` network a chromosome encodes: the first
/// `hidden` nodes of the largest network's layout.
#[must_use]
pub fn decode(c: &Chromosome, n_in: usize, max_hidden: usize, n_out: usize) -> Vec<f64> {
    let h = c.hidden;
    let g = &c.genes;
    let mut p = Vec::with_capacity(Mlp::param_count(n_in, h, n_out));
    p.extend_from_slice(&g[..h * n_in]); // w1 rows
    let b1 = max_hidden * n_in;
    p.extend_from_slice(&g[b1..b1 + h]); // b1
    let w2 = b1 + max_hidden;
    for k in 0..n_out {
        p.extend_from_slice(&g[w2 + k * max_hidden..w2 + k * max_hidden + h]); // w2 rows
    }
    let b2 = w2 + n_out * max_hidden;
    p.extend_from_slice(&g[b2..b2 + n_out]);
    p
}

/// The result of an evolution.
#[derive(Debug, Clone, PartialEq)]
pub struct Evolved {
    /// The fittest chromosome.
    pub best: Chromosome,
    /// Its training error.
    pub error: f64,
    /// Best fitness after each generation.
    pub fitness_curve: Vec<f64>,
}

impl Ga {
    /// Evolves networks `n_in -> hidden -> n_out`; `error(hidden, params)` is the training
    /// error of a network; `progress` is called after every generation.
    pub fn evolve(
        &self,
        n_in: usize,
        n_out: usize,
        error: impl Fn(usize, &[f64]) -> f64 + Sync,
        rng: &mut impl Rng,
        mut progress: impl FnMut(usize),
    ) -> Evolved {
        let (h_lo, h_hi) = (
            self.hidden.0.max(1),
            self.hidden.1.max(self.hidden.0.max(1)),
        );
        let len = Mlp::param_count(n_in, h_hi, n_out);
        let b = self.bound;
        let eval = |c: &Chromosome| error(c.hidden, &decode(c, n_in, h_hi, n_out));
        // Chromosomes are drawn in order (the RNG stays sequential, so a seed gives one
        // result), then evaluated on `threads` threads.
        let evaluate = |cs: Vec<Chromosome>| -> Vec<(Chromosome, f64)> {
            let errors = super::par_map(&cs, self.threads, eval);
            cs.into_iter().zip(errors).collect()
        };
        let first: Vec<Chromosome> = (0..self.population.max(2))
            .map(|_| Chromosome {
                hidden: rng.random_range(h_lo..=h_hi),
                genes: (0..len).map(|_| rng.random_range(-b..b)).collect(),
            })
            .collect();
        let mut pop = evaluate(first);
        let noise = Normal::new(0.0, self.mutation_sigma.max(1e-12)).ok();
        let mut curve = Vec::with_capacity(self.generations);
        for generation in 0..self.generations {
            pop.sort_by(|a, c| a.1.total_cmp(&c.1));
            let mut next: Vec<(Chromosome, f64)> = pop
                .iter()
                .take(self.elite.min(pop.len()))
                .cloned()
                .collect();
            let mut children = Vec::with_capacity(pop.len());
            while next.len() + children.len() < pop.len() {
                let pa = self.pick(&pop, rng);
                let pb = self.pick(&pop, rng);
                let mut child = pa.clone();
                if rng.random::<f64>() < self.crossover {
                    // Blend crossover per gene; the hidden count from either parent.
                    for (g, (x, y)) in child.genes.iter_mut().zip(pa.genes.iter().zip(&pb.genes)) {
                        let a: f64 = rng.random();
                        *g = a * x + (1.0 - a) * y;
                    }
                    if rng.random::<bool>() {
                        child.hidden = pb.hidden;
                    }
                }
                for g in &mut child.genes {
                    if rng.random::<f64>() < self.mutation {
                        *g = (*g + noise.map_or(0.0, |n| n.sample(rng))).clamp(-b, b);
                    }
                }
                if rng.random::<f64>() < self.mutation {
                    let step: i64 = if rng.random::<bool>() { 1 } else { -1 };
                    child.hidden =
                        (child.hidden as i64 + step).clamp(h_lo as i64, h_hi as i64) as usize;
                }
                children.push(child);
            }
            next.extend(evaluate(children));
            pop = next;
            let best = pop.iter().map(|p| p.1).fold(f64::INFINITY, f64::min);
            curve.push(1.0 / (best + self.delta));
            progress(generation + 1);
        }
        pop.sort_by(|a, c| a.1.total_cmp(&c.1));
        let (best, error) = pop.swap_remove(0);
        Evolved {
            best,
            error,
            fitness_curve: curve,
        }
    }

    /// Tournament selection.
    fn pick<'a>(&self, pop: &'a [(Chromosome, f64)], rng: &mut impl Rng) -> &'a Chromosome {
        let mut best = rng.random_range(0..pop.len());
        for _ in 1..self.tournament.max(1) {
            let i = rng.random_range(0..pop.len());
            if pop[i].1 < pop[best].1 {
                best = i;
            }
        }
        &pop[best].0
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::nn::mlp::{Batch, Hidden, Output};
    use rand::SeedableRng;

    #[test]
    fn decoding_a_full_chromosome_is_the_identity() {
        let n = Mlp::param_count(3, 5, 2);
        let c = Chromosome {
            hidden: 5,
            genes: (0..n).map(|i| i as f64).collect(),
        };
        assert_eq!(decode(&c, 3, 5, 2), c.genes);
        let small = Chromosome { hidden: 2, ..c };
        assert_eq!(decode(&small, 3, 5, 2).len(), Mlp::param_count(3, 2, 2));
    }

    #[test]
    fn evolves_a_classifier_of_two_blobs_and_is_seeded() {
        let mut rng = rand::rngs::StdRng::seed_from_u64(9);
        let (mut x, mut y) = (Vec::new(), Vec::new());
        for i in 0..120 {
            let class = i % 2;
            let c = if class == 0 { -0.5 } else { 0.5 };
            x.extend([
                c + rng.random_range(-0.3..0.3),
                c + rng.random_range(-0.3..0.3),
            ]);
            y.extend(if class == 0 { [1.0, 0.0] } else { [0.0, 1.0] });
        }
        let batch = Batch {
            x: &x,
            y: &y,
            n: 120,
        };
        let error = |h: usize, p: &[f64]| {
            Mlp::new(2, h, 2, Hidden::Sigmoid, Output::Softmax, p.to_vec()).loss(&batch)
        };
        let ga = Ga {
            generations: 60,
            ..Ga::default()
        };
        let run = |seed| {
            let mut rng = rand::rngs::StdRng::seed_from_u64(seed);
            ga.evolve(2, 2, error, &mut rng, |_| {})
        };
        let r = run(1);
        assert!(r.error < 0.3, "{}", r.error);
        assert!(
            r.fitness_curve.windows(2).all(|w| w[1] >= w[0]),
            "elitism keeps the best"
        );
        assert_eq!(run(1), r);
    }
}
