//! Particle swarm optimisation (seed 000: 50 particles, 200 iterations, c1 = 1.5, c2 = 1.7,
//! inertia falling linearly from 0.9 to 0.4), used to find the BP network's initial weights.

use rand::Rng;

/// PSO settings.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Pso {
    /// Swarm size.
    pub particles: usize,
    /// Iterations.
    pub iterations: usize,
    /// Cognitive coefficient (towards the particle's best).
    pub c1: f64,
    /// Social coefficient (towards the swarm's best).
    pub c2: f64,
    /// Inertia at the first iteration.
    pub inertia_start: f64,
    /// Inertia at the last iteration.
    pub inertia_end: f64,
    /// Positions start uniform in `[-bound, bound]` and are kept there.
    pub bound: f64,
    /// Velocity limit per dimension.
    pub max_velocity: f64,
    /// Threads evaluating the swarm's positions.
    pub threads: usize,
}

impl Default for Pso {
    fn default() -> Self {
        Self {
            particles: 50,
            iterations: 200,
            c1: 1.5,
            c2: 1.7,
            inertia_start: 0.9,
            inertia_end: 0.4,
            bound: 1.0,
            max_velocity: 0.5,
            threads: 1,
        }
    }
}

/// The result of a search.
#[derive(Debug, Clone, PartialEq)]
pub struct Found {
    /// The best position.
    pub best: Vec<f64>,
    /// Its cost.
    pub cost: f64,
    /// The best cost after each iteration.
    pub curve: Vec<f64>,
}

impl Pso {
    /// Minimises `cost` over `dim` dimensions; `progress` is called after every iteration.
    /// On one thread the updates are asynchronous (each particle is evaluated as it moves,
    /// and the global best follows at once); on several, synchronous: every particle moves,
    /// the swarm is evaluated on `threads` threads, then the bests are updated.
    pub fn minimize(
        &self,
        dim: usize,
        cost: impl Fn(&[f64]) -> f64 + Sync,
        rng: &mut impl Rng,
        mut progress: impl FnMut(usize),
    ) -> Found {
        let n = self.particles.max(1);
        let b = self.bound;
        let mut x: Vec<f64> = (0..n * dim).map(|_| rng.random_range(-b..b)).collect();
        let mut v: Vec<f64> = (0..n * dim)
            .map(|_| rng.random_range(-self.max_velocity..self.max_velocity))
            .collect();
        let mut pbest = x.clone();
        let evaluate = |x: &[f64]| -> Vec<f64> {
            let rows: Vec<&[f64]> = x.chunks(dim.max(1)).collect();
            super::par_map(&rows, self.threads, |p| cost(p))
        };
        let mut pcost: Vec<f64> = evaluate(&x);
        let g = (0..n)
            .min_by(|a, c| pcost[*a].total_cmp(&pcost[*c]))
            .unwrap_or(0);
        let mut gbest = pbest[g * dim..(g + 1) * dim].to_vec();
        let mut gcost = pcost[g];
        let mut curve = Vec::with_capacity(self.iterations);
        for it in 0..self.iterations {
            let f = if self.iterations > 1 {
                it as f64 / (self.iterations - 1) as f64
            } else {
                0.0
            };
            let w = self.inertia_start + (self.inertia_end - self.inertia_start) * f;
            let sequential = self.threads <= 1;
            let mut improve = |i: usize,
                               c: f64,
                               x: &[f64],
                               pcost: &mut [f64],
                               pbest: &mut [f64],
                               gbest: &mut [f64]| {
                if c < pcost[i] {
                    pcost[i] = c;
                    pbest[i * dim..(i + 1) * dim].copy_from_slice(&x[i * dim..(i + 1) * dim]);
                    if c < gcost {
                        gcost = c;
                        gbest.copy_from_slice(&x[i * dim..(i + 1) * dim]);
                    }
                }
            };
            for i in 0..n {
                for d in 0..dim {
                    let k = i * dim + d;
                    let (r1, r2): (f64, f64) = (rng.random(), rng.random());
                    v[k] = (w * v[k]
                        + self.c1 * r1 * (pbest[k] - x[k])
                        + self.c2 * r2 * (gbest[d] - x[k]))
                        .clamp(-self.max_velocity, self.max_velocity);
                    x[k] = (x[k] + v[k]).clamp(-b, b);
                }
                if sequential {
                    // Asynchronous update: the next particle already follows this one's best.
                    let c = cost(&x[i * dim..(i + 1) * dim]);
                    improve(i, c, &x, &mut pcost, &mut pbest, &mut gbest);
                }
            }
            if !sequential {
                let costs = evaluate(&x);
                for (i, &c) in costs.iter().enumerate() {
                    improve(i, c, &x, &mut pcost, &mut pbest, &mut gbest);
                }
            }
            curve.push(gcost);
            progress(it + 1);
        }
        Found {
            best: gbest,
            cost: gcost,
            curve,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use rand::SeedableRng;

    #[test]
    fn finds_the_minimum_of_a_shifted_sphere_and_is_seeded() {
        let cost = |p: &[f64]| p.iter().map(|x| (x - 0.3) * (x - 0.3)).sum::<f64>();
        let run = |seed| {
            let mut rng = rand::rngs::StdRng::seed_from_u64(seed);
            Pso::default().minimize(8, cost, &mut rng, |_| {})
        };
        let a = run(1);
        assert!(a.cost < 1e-6, "{}", a.cost);
        assert!(a.curve.windows(2).all(|w| w[1] <= w[0]));
        assert_eq!(run(1), a);
        // Synchronous on two threads: also converges, also seeded.
        let par = |seed| {
            let mut rng = rand::rngs::StdRng::seed_from_u64(seed);
            Pso {
                threads: 2,
                ..Pso::default()
            }
            .minimize(8, cost, &mut rng, |_| {})
        };
        let p = par(1);
        assert!(p.cost < 1e-6, "{}", p.cost);
        assert_eq!(par(1), p);
    }
}
