//! Post-processing of a joint-space path: shortcutting (waypoint reduction), cubic-spline
//! smoothing re-checked for collisions, and time parameterisation within per-joint velocity and
//! acceleration limits.
//!
//! The timed result is a cubic Hermite spline through the waypoints
//! (`kinematics::spline::hermite`, which the edge agent samples too): interior velocities from the neighbouring segments (Catmull-Rom
//! style, zero where the path turns back in a joint), zero at both ends. Each segment's
//! duration is the shortest for which the segment's peak velocity and acceleration stay within
//! every joint's limits (found by bisection on the closed-form peaks). Where the smoothed
//! segment would leave the collision-checked straight edge into a collision, that waypoint's
//! velocity is set to zero, which makes its segments straight again (and is re-timed).

use rand::rngs::StdRng;
use rand::{Rng, SeedableRng};

use kinematics::spline::hermite;

use crate::checker::Checker;
use crate::collision::Collision;
use crate::rrt::bisection_order;

/// Removes waypoints: random shortcuts (`attempts`, seeded) and then a greedy pass, every
/// new edge checked at `resolution`.
#[must_use]
pub fn shortcut<C: Checker + ?Sized>(
    world: &C,
    path: &[Vec<f64>],
    resolution: f64,
    attempts: usize,
    seed: u64,
) -> Vec<Vec<f64>> {
    let mut p: Vec<Vec<f64>> = path.to_vec();
    let mut rng = StdRng::seed_from_u64(seed);
    for _ in 0..attempts {
        if p.len() < 3 {
            break;
        }
        let i = rng.random_range(0..p.len() - 2);
        let j = rng.random_range(i + 2..p.len());
        if world.motion_free(&p[i], &p[j], resolution, false) {
            p.drain(i + 1..j);
        }
    }
    // Greedy: from each kept waypoint jump to the farthest directly reachable one.
    let mut out = vec![p[0].clone()];
    let mut i = 0;
    while i < p.len() - 1 {
        let mut j = p.len() - 1;
        while j > i + 1 && !world.motion_free(&p[i], &p[j], resolution, false) {
            j -= 1;
        }
        out.push(p[j].clone());
        i = j;
    }
    out
}

/// A timed point of the spline.
#[derive(Debug, Clone, PartialEq)]
pub struct TimedPoint {
    /// Time from the start, s.
    pub time_s: f64,
    /// Positions.
    pub positions: Vec<f64>,
    /// Velocities.
    pub velocities: Vec<f64>,
}

/// Peak |velocity| and |acceleration| of a cubic Hermite segment (one joint).
fn peaks(p0: f64, p1: f64, v0: f64, v1: f64, t: f64) -> (f64, f64) {
    // q(s) = h00 p0 + h10 T v0 + h01 p1 + h11 T v1, s in [0, 1]; dq/dt = q'(s) / T.
    let a = 6.0 * (p0 - p1) / t + 3.0 * (v0 + v1); // coefficient of s^2 in dq/dt
    let b = 6.0 * (p1 - p0) / t - 4.0 * v0 - 2.0 * v1; // coefficient of s
    let c = v0;
    let vel = |s: f64| a * s * s + b * s + c;
    let mut vmax = vel(0.0).abs().max(vel(1.0).abs());
    if a.abs() > 1e-12 {
        let s = -b / (2.0 * a);
        if (0.0..=1.0).contains(&s) {
            vmax = vmax.max(vel(s).abs());
        }
    }
    // Acceleration is linear in s: peak at an end.
    let acc = |s: f64| (2.0 * a * s + b) / t;
    (vmax, acc(0.0).abs().max(acc(1.0).abs()))
}

/// The protocol's trajectory points of a timed path, its first point (the start, at time 0)
/// left out: a trajectory begins where the robot is.
#[must_use]
pub fn trajectory_points(
    timed: &[TimedPoint],
) -> Vec<protocol::messages::command::TrajectoryPoint> {
    timed
        .iter()
        .skip(1)
        .map(|p| protocol::messages::command::TrajectoryPoint {
            time_from_start_s: p.time_s,
            positions: p.positions.clone(),
            velocities: p.velocities.clone(),
        })
        .collect()
}

/// Velocities through the waypoints of a path: at each interior waypoint the mean of the
/// neighbouring segments' slopes (by a provisional time per segment within the limits),
/// clamped to the velocity limit, zero where the path turns back in a joint and at both
/// ends. Returns the provisional segment times and the velocities.
#[must_use]
pub fn waypoint_velocities(
    path: &[Vec<f64>],
    max_velocity: &[f64],
    max_acceleration: &[f64],
) -> (Vec<f64>, Vec<Vec<f64>>) {
    let n = path.len();
    let dof = path.first().map_or(0, Vec::len);
    let seg_time = |a: &[f64], b: &[f64]| -> f64 {
        a.iter()
            .zip(b)
            .enumerate()
            .map(|(j, (x, y))| {
                let d = (y - x).abs();
                (1.5 * d / max_velocity[j]).max((6.0 * d / max_acceleration[j]).sqrt())
            })
            .fold(1e-3, f64::max)
    };
    let provisional: Vec<f64> = path.windows(2).map(|w| seg_time(&w[0], &w[1])).collect();
    let mut vel = vec![vec![0.0; dof]; n];
    for k in 1..n.saturating_sub(1) {
        for j in 0..dof {
            let s0 = (path[k][j] - path[k - 1][j]) / provisional[k - 1];
            let s1 = (path[k + 1][j] - path[k][j]) / provisional[k];
            vel[k][j] = if s0 * s1 > 0.0 {
                let v = 0.5 * (s0 + s1);
                v.clamp(-max_velocity[j], max_velocity[j])
            } else {
                0.0
            };
        }
    }
    (provisional, vel)
}

/// Times a path within the limits: returns the spline's points.
#[must_use]
pub fn time_parameterize<C: Checker + ?Sized>(
    world: &C,
    path: &[Vec<f64>],
    max_velocity: &[f64],
    max_acceleration: &[f64],
    resolution: f64,
) -> Vec<TimedPoint> {
    let n = path.len();
    let dof = path[0].len();
    let (provisional, mut vel) = waypoint_velocities(path, max_velocity, max_acceleration);
    // Durations for these velocities; then every segment's spline is checked with its final
    // duration, and where one leaves the free corridor its end velocities become zero (a
    // segment with zero end velocities is the straight, already checked edge); repeat.
    loop {
        let durations: Vec<f64> = (0..n - 1)
            .map(|k| {
                segment_duration(
                    &path[k],
                    &path[k + 1],
                    &vel[k],
                    &vel[k + 1],
                    provisional[k],
                    max_velocity,
                    max_acceleration,
                )
            })
            .collect();
        // A segment at rest at both ends is the straight edge the planner checked (the
        // spline only changes its timing): it is not re-checked, which also bounds this loop
        // (every round zeroes at least one more waypoint velocity).
        let at_rest = |k: usize| vel[k].iter().chain(&vel[k + 1]).all(|v| *v == 0.0);
        let bad: Vec<usize> = (0..n - 1)
            .filter(|&k| {
                !at_rest(k)
                    && !spline_free(
                        world,
                        &path[k],
                        &path[k + 1],
                        &vel[k],
                        &vel[k + 1],
                        durations[k],
                        resolution,
                    )
            })
            .collect();
        if bad.is_empty() {
            let mut out = Vec::with_capacity(n);
            let mut time = 0.0;
            for k in 0..n {
                if k > 0 {
                    time += durations[k - 1];
                }
                out.push(TimedPoint {
                    time_s: time,
                    positions: path[k].clone(),
                    velocities: vel[k].clone(),
                });
            }
            return out;
        }
        for k in bad {
            vel[k] = vec![0.0; dof];
            vel[k + 1] = vec![0.0; dof];
        }
    }
}

/// The shortest duration of one segment for which every joint's peak velocity and
/// acceleration stay within the limits (bisection on the closed-form peaks).
fn segment_duration(
    p0: &[f64],
    p1: &[f64],
    v0: &[f64],
    v1: &[f64],
    guess: f64,
    max_velocity: &[f64],
    max_acceleration: &[f64],
) -> f64 {
    let ok = |t: f64| {
        (0..p0.len()).all(|j| {
            let (v, a) = peaks(p0[j], p1[j], v0[j], v1[j], t);
            v <= max_velocity[j] * (1.0 + 1e-9) && a <= max_acceleration[j] * (1.0 + 1e-9)
        })
    };
    let mut hi = guess.max(1e-3);
    while !ok(hi) {
        hi *= 2.0;
    }
    let mut lo = hi / 64.0;
    for _ in 0..40 {
        let mid = 0.5 * (lo + hi);
        if ok(mid) {
            hi = mid;
        } else {
            lo = mid;
        }
    }
    hi
}

/// Samples a Hermite segment at `resolution` and checks every sample.
fn spline_free<C: Checker + ?Sized>(
    world: &C,
    p0: &[f64],
    p1: &[f64],
    v0: &[f64],
    v1: &[f64],
    t: f64,
    resolution: f64,
) -> bool {
    let span = p0
        .iter()
        .zip(p1)
        .map(|(a, b)| (a - b).abs())
        .fold(0.0, f64::max);
    let steps = ((span / resolution).ceil() as usize).max(2) * 2;
    let mut q = vec![0.0; p0.len()];
    bisection_order(steps).all(|i| {
        let s = i as f64 / steps as f64;
        for j in 0..q.len() {
            q[j] = hermite(p0[j], p1[j], v0[j], v1[j], t, s).0;
        }
        !world.collides(&q)
    })
}

/// The re-check of a timed trajectory before it is answered: the cubic Hermite between every
/// two points sampled by [`segment_samples`], every sample checked by `world` (the exact world
/// for the parry re-check). Returns the first segment that collides and what with.
#[must_use]
pub fn first_collision<C: Checker + ?Sized>(
    world: &C,
    timed: &[TimedPoint],
    resolution: f64,
) -> Option<(usize, Collision)> {
    timed.windows(2).enumerate().find_map(|(k, w)| {
        segment_samples(&w[0], &w[1], resolution, 1).find_map(|q| world.check(&q).map(|c| (k, c)))
    })
}

/// The cubic Hermite between two timed points (what the edge agent executes) sampled no
/// further apart than `resolution` in any joint between the points, in at least
/// `steps_at_least` steps: the end included, the start not.
pub fn segment_samples<'a>(
    a: &'a TimedPoint,
    b: &'a TimedPoint,
    resolution: f64,
    steps_at_least: usize,
) -> impl Iterator<Item = Vec<f64>> + 'a {
    let steps = crate::rrt::edge_steps(&a.positions, &b.positions, resolution).max(steps_at_least);
    let t = b.time_s - a.time_s;
    (1..=steps).map(move |i| {
        let s = i as f64 / steps as f64;
        (0..a.positions.len())
            .map(|j| {
                hermite(
                    a.positions[j],
                    b.positions[j],
                    a.velocities[j],
                    b.velocities[j],
                    t,
                    s,
                )
                .0
            })
            .collect()
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::collision::CollisionWorld;
    use crate::rrt::{edge_free, rrt_connect, RrtOptions};
    use protocol::RobotKind;

    #[test]
    fn shortcut_and_timing_keep_the_path_free_and_within_limits() {
        let kind = RobotKind::Jetcobot;
        let world = CollisionWorld::in_default_cell(kind).unwrap();
        let d = kind.description();
        let (limits, vmax, amax) = (d.limits(), d.max_velocities(), d.max_accelerations());
        let o = RrtOptions::default();
        let mut rng = StdRng::seed_from_u64(3);
        let mut sample = || -> Vec<f64> {
            limits
                .iter()
                .map(|&(lo, hi)| rng.random_range(lo..hi))
                .collect()
        };
        let mut planned = 0;
        while planned < 10 {
            let (a, b) = (sample(), sample());
            if world.check(&a).is_some()
                || world.check(&b).is_some()
                || edge_free(&world, &a, &b, o.edge_resolution)
            {
                continue;
            }
            let raw = rrt_connect(&world, &limits, &a, &b, &o).unwrap().waypoints;
            let short = shortcut(&world, &raw, o.edge_resolution, 100, 1);
            assert!(short.len() <= raw.len());
            assert_eq!(short.first(), raw.first());
            assert_eq!(short.last(), raw.last());
            let timed = time_parameterize(&world, &short, &vmax, &amax, o.edge_resolution);
            assert_eq!(timed.len(), short.len());
            assert!(timed.windows(2).all(|w| w[1].time_s > w[0].time_s));
            assert!(timed[0]
                .velocities
                .iter()
                .chain(&timed[timed.len() - 1].velocities)
                .all(|v| *v == 0.0));
            for w in timed.windows(2) {
                let t = w[1].time_s - w[0].time_s;
                for j in 0..6 {
                    let (v, acc) = peaks(
                        w[0].positions[j],
                        w[1].positions[j],
                        w[0].velocities[j],
                        w[1].velocities[j],
                        t,
                    );
                    assert!(v <= vmax[j] * 1.000_001 && acc <= amax[j] * 1.000_001);
                }
                assert!(spline_free(
                    &world,
                    &w[0].positions,
                    &w[1].positions,
                    &w[0].velocities,
                    &w[1].velocities,
                    t,
                    o.edge_resolution / 2.0
                ));
            }
            planned += 1;
        }
    }
}
