//! Jerk-limited time parameterisation: Ruckig's time-optimal state-to-state profiles (the
//! pure-Rust port `rsruckig`) within every joint's velocity, acceleration and jerk limits.
//!
//! A planned path is timed segment by segment: each waypoint gets the velocity of
//! [`crate::post::waypoint_velocities`] (zero acceleration), each segment the time-synchronised
//! profile between its two end states. A profile with non-zero end velocities may leave the
//! collision-checked straight edge, so it is sampled no further apart than the edge resolution
//! in any joint and checked; where it collides, its waypoint velocities become zero and the
//! segment is re-timed phase-synchronised from rest to rest, which is the straight edge
//! itself. The result is sampled every [`SAMPLE_DT_S`] as the protocol's positions and
//! velocities (the edge agent's cubic Hermite between these samples follows the profile),
//! and [`crate::plan::plan`] re-checks it exactly.

use rsruckig::prelude::*;

use crate::checker::Checker;
use crate::post::{waypoint_velocities, TimedPoint};

/// Spacing of the timed samples, s.
pub const SAMPLE_DT_S: f64 = 0.02;

/// Why a path could not be timed.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum JerkError {
    /// Ruckig refused a segment from rest to rest (limits not positive, ...).
    #[error("segment {segment}: no jerk-limited profile: {message}")]
    Profile {
        /// Segment index.
        segment: usize,
        /// Ruckig's message.
        message: String,
    },
    /// Limits of the wrong length or not positive.
    #[error("limits: {0}")]
    Limits(String),
}

/// Per-joint limits.
#[derive(Debug, Clone, PartialEq)]
pub struct Limits {
    /// Velocity, rad/s (m/s for the rail).
    pub velocity: Vec<f64>,
    /// Acceleration.
    pub acceleration: Vec<f64>,
    /// Jerk.
    pub jerk: Vec<f64>,
}

impl Limits {
    /// The limits of a robot description.
    #[must_use]
    pub fn of(d: &protocol::robots::RobotDescription) -> Self {
        Self {
            velocity: d.max_velocities(),
            acceleration: d.max_accelerations(),
            jerk: d.max_jerks(),
        }
    }

    fn check(&self, dof: usize) -> Result<(), JerkError> {
        for (name, v) in [
            ("velocity", &self.velocity),
            ("acceleration", &self.acceleration),
            ("jerk", &self.jerk),
        ] {
            if v.len() != dof {
                return Err(JerkError::Limits(format!(
                    "{} {name} limits for {dof} joints",
                    v.len()
                )));
            }
            if let Some(j) = v.iter().position(|x| !(x.is_finite() && *x > 0.0)) {
                return Err(JerkError::Limits(format!(
                    "joint {j}: {name} limit {} is not positive",
                    v[j]
                )));
            }
        }
        Ok(())
    }
}

/// One timed segment.
struct Segment {
    traj: Trajectory<0>,
    /// The end state asked for (the last sample is exactly it).
    end: (Vec<f64>, Vec<f64>),
}

impl Segment {
    fn duration(&self) -> f64 {
        self.traj.get_duration()
    }

    fn state(&self, t: f64, dof: usize) -> (Vec<f64>, Vec<f64>) {
        let mut p = DataArrayOrVec::<f64, 0>::new(Some(dof), 0.0);
        let mut v = DataArrayOrVec::<f64, 0>::new(Some(dof), 0.0);
        self.traj.at_time(
            t.clamp(0.0, self.duration()),
            &mut Some(&mut p),
            &mut Some(&mut v),
            &mut None,
            &mut None,
            &mut None,
        );
        (
            (0..dof).map(|i| p[i]).collect(),
            (0..dof).map(|i| v[i]).collect(),
        )
    }
}

/// The time-optimal profile from `(p0, v0)` to `(p1, v1)` (accelerations zero): time
/// synchronised, or phase synchronised (a straight line) from rest to rest.
fn profile(
    p0: &[f64],
    v0: &[f64],
    p1: &[f64],
    v1: &[f64],
    limits: &Limits,
    minimum_duration: Option<f64>,
) -> Result<Segment, String> {
    let dof = p0.len();
    let mut input = InputParameter::<0>::new(Some(dof));
    let at_rest = v0.iter().chain(v1).all(|v| *v == 0.0);
    input.synchronization = if at_rest {
        Synchronization::Phase
    } else {
        Synchronization::Time
    };
    for i in 0..dof {
        input.current_position[i] = p0[i];
        input.current_velocity[i] = v0[i];
        input.current_acceleration[i] = 0.0;
        input.target_position[i] = p1[i];
        input.target_velocity[i] = v1[i];
        input.target_acceleration[i] = 0.0;
        input.max_velocity[i] = limits.velocity[i];
        input.max_acceleration[i] = limits.acceleration[i];
        input.max_jerk[i] = limits.jerk[i];
    }
    input.minimum_duration = minimum_duration;
    let mut otg = Ruckig::<0, ThrowErrorHandler>::new(Some(dof), SAMPLE_DT_S);
    let mut traj = Trajectory::<0>::new(Some(dof));
    otg.calculate(&input, &mut traj)
        .map_err(|e| format!("{e:?}"))?;
    Ok(Segment {
        traj,
        end: (p1.to_vec(), v1.to_vec()),
    })
}

/// True when the profile stays free: sampled so that no joint moves more than `resolution`
/// between two samples.
fn segment_free<C: Checker + ?Sized>(
    world: &C,
    s: &Segment,
    dof: usize,
    limits: &Limits,
    resolution: f64,
) -> bool {
    let fastest = limits.velocity.iter().copied().fold(0.0, f64::max);
    let steps = ((s.duration() * fastest / resolution).ceil() as usize).max(2);
    (1..steps).all(|i| {
        let (q, _) = s.state(s.duration() * i as f64 / steps as f64, dof);
        !world.collides(&q)
    })
}

/// Times a collision-checked path within velocity, acceleration and jerk limits (see the
/// module). The first point is the path's start at time 0, the last its end at rest.
///
/// # Errors
/// Limits of the wrong length or not positive; a rest-to-rest segment Ruckig cannot time.
pub fn time_parameterize_jerk<C: Checker + ?Sized>(
    world: &C,
    path: &[Vec<f64>],
    limits: &Limits,
    resolution: f64,
) -> Result<Vec<TimedPoint>, JerkError> {
    let dof = path.first().map_or(0, Vec::len);
    limits.check(dof)?;
    let Some(first) = path.first() else {
        return Ok(Vec::new());
    };
    let start = TimedPoint {
        time_s: 0.0,
        positions: first.clone(),
        velocities: vec![0.0; dof],
    };
    if path.len() < 2 {
        return Ok(vec![start]);
    }
    let (_, mut vel) = waypoint_velocities(path, &limits.velocity, &limits.acceleration);
    let segments = loop {
        let mut bad = Vec::new();
        let mut segments = Vec::with_capacity(path.len() - 1);
        for k in 0..path.len() - 1 {
            let rest = vel[k].iter().chain(&vel[k + 1]).all(|v| *v == 0.0);
            match profile(&path[k], &vel[k], &path[k + 1], &vel[k + 1], limits, None) {
                // From rest to rest the profile is the straight, already checked edge.
                Ok(s) if rest || segment_free(world, &s, dof, limits, resolution) => {
                    segments.push(s);
                }
                Err(message) if rest => {
                    return Err(JerkError::Profile {
                        segment: k,
                        message,
                    })
                }
                // Collides, or no profile between these velocities: stop at both ends.
                Ok(_) | Err(_) => bad.push(k),
            }
        }
        if bad.is_empty() {
            break segments;
        }
        // Every round stops at least one more waypoint, so this ends (all at rest at worst).
        for k in bad {
            vel[k] = vec![0.0; dof];
            vel[k + 1] = vec![0.0; dof];
        }
    };
    Ok(sample(start, &segments, dof))
}

/// The segments' samples every [`SAMPLE_DT_S`] (each segment's end exactly).
fn sample(start: TimedPoint, segments: &[Segment], dof: usize) -> Vec<TimedPoint> {
    let mut out = vec![start];
    let mut t0 = 0.0;
    for s in segments {
        let d = s.duration();
        let n = ((d / SAMPLE_DT_S).ceil() as usize).max(1);
        for i in 1..=n {
            let t = d * i as f64 / n as f64;
            let (positions, velocities) = if i == n {
                s.end.clone()
            } else {
                s.state(t, dof)
            };
            out.push(TimedPoint {
                time_s: t0 + t,
                positions,
                velocities,
            });
        }
        t0 += d;
    }
    out
}

/// A straight joint move from rest to rest, jerk-limited and phase-synchronised (every joint
/// on the line from `from` to `to`), taking at least `minimum_duration_s`: the samples, the
/// first at `from` at time 0.
///
/// # Errors
/// Limits of the wrong length or not positive, or a profile Ruckig cannot compute.
pub fn straight_move(
    from: &[f64],
    to: &[f64],
    limits: &Limits,
    minimum_duration_s: Option<f64>,
) -> Result<Vec<TimedPoint>, JerkError> {
    let dof = from.len();
    limits.check(dof)?;
    if to.len() != dof {
        return Err(JerkError::Limits(format!(
            "a goal of {} joints for {dof}",
            to.len()
        )));
    }
    let rest = vec![0.0; dof];
    let s = profile(from, &rest, to, &rest, limits, minimum_duration_s).map_err(|message| {
        JerkError::Profile {
            segment: 0,
            message,
        }
    })?;
    let start = TimedPoint {
        time_s: 0.0,
        positions: from.to_vec(),
        velocities: rest,
    };
    Ok(sample(start, &[s], dof))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::collision::CollisionWorld;
    use protocol::RobotKind;

    /// Velocity, acceleration and jerk from finite differences of dense samples stay within
    /// the limits (to the differencing error), and the path's waypoints are passed through.
    #[test]
    fn a_timed_path_keeps_every_limit_and_passes_its_waypoints() {
        let kind = RobotKind::Jetcobot;
        let world = CollisionWorld::in_default_cell(kind).unwrap();
        let limits = Limits::of(kind.description());
        let path = vec![
            vec![0.0, -0.3, 0.6, -0.3, 0.0, 0.0],
            vec![0.6, -0.4, 0.8, -0.3, 0.2, 0.3],
            vec![1.2, -0.5, 0.9, -0.4, 0.3, 0.5],
        ];
        let timed = time_parameterize_jerk(&world, &path, &limits, 0.02).unwrap();
        assert_eq!(timed.first().unwrap().positions, path[0]);
        let last = timed.last().unwrap();
        for (a, b) in last.positions.iter().zip(&path[2]) {
            assert!((a - b).abs() < 1e-9, "ends at {:?}", last.positions);
        }
        assert!(last.velocities.iter().all(|v| v.abs() < 1e-9));
        // Dense samples of the profiles: differences within the limits.
        let mut otg_samples = Vec::new();
        let (_, vel) = waypoint_velocities(&path, &limits.velocity, &limits.acceleration);
        for k in 0..2 {
            let s = profile(&path[k], &vel[k], &path[k + 1], &vel[k + 1], &limits, None).unwrap();
            let n = 4000;
            for i in 0..=n {
                otg_samples.push(s.state(s.duration() * f64::from(i) / f64::from(n), 6));
            }
            let h = s.duration() / f64::from(n);
            for j in 0..6 {
                let p: Vec<f64> = otg_samples
                    .iter()
                    .rev()
                    .take(n as usize + 1)
                    .rev()
                    .map(|x| x.0[j])
                    .collect();
                let v: Vec<f64> = p.windows(2).map(|w| (w[1] - w[0]) / h).collect();
                let a: Vec<f64> = v.windows(2).map(|w| (w[1] - w[0]) / h).collect();
                let jk: Vec<f64> = a.windows(2).map(|w| (w[1] - w[0]) / h).collect();
                let max = |x: &[f64]| x.iter().fold(0.0f64, |m, y| m.max(y.abs()));
                assert!(
                    max(&v) <= limits.velocity[j] * 1.001,
                    "joint {j}: v {}",
                    max(&v)
                );
                assert!(
                    max(&a) <= limits.acceleration[j] * 1.01,
                    "joint {j}: a {}",
                    max(&a)
                );
                // Jerk jumps between its phases: a finite difference straddling a jump reads
                // at most the limit plus the jump over one step.
                let within = jk
                    .iter()
                    .filter(|x| x.abs() <= limits.jerk[j] * 1.01)
                    .count();
                assert!(within as f64 >= 0.99 * jk.len() as f64, "joint {j}: jerk");
            }
        }
        let times: Vec<f64> = timed.iter().map(|p| p.time_s).collect();
        assert!(times.windows(2).all(|w| w[1] > w[0]));
        assert!(times.windows(2).all(|w| w[1] - w[0] <= SAMPLE_DT_S + 1e-9));
    }

    /// A straight move keeps every joint on the line and honours a minimum duration.
    #[test]
    fn a_straight_move_stays_on_its_line() {
        let limits = Limits::of(RobotKind::Ur5.description());
        let (a, b) = (vec![0.0; 6], vec![1.0, -0.5, 0.25, 0.0, 2.0, -1.0]);
        let m = straight_move(&a, &b, &limits, None).unwrap();
        for p in &m {
            let s = p.positions[4] / 2.0;
            for (j, q) in p.positions.iter().enumerate() {
                assert!((q - (a[j] + s * (b[j] - a[j]))).abs() < 1e-6, "{p:?}");
            }
        }
        let slow = straight_move(&a, &b, &limits, Some(10.0)).unwrap();
        assert!((slow.last().unwrap().time_s - 10.0).abs() < 1e-6);
        assert!(matches!(
            straight_move(&a, &b[..5], &limits, None),
            Err(JerkError::Limits(_))
        ));
    }
}
