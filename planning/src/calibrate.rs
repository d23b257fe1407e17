//! Reality optimising virtuality (seed 000): after an execution, the twin compares the motion
//! it rehearsed with the motion the robot reported, and re-estimates the servo model it
//! rehearses with so that the next rehearsal predicts better.

use kinematics::optimize::golden_section;
use kinematics::servo::ServoModel;
use protocol::messages::command::JointTrajectory;
use protocol::messages::twin::Deviation;
use protocol::robots::RobotDescription;

use crate::rehearse::simulate;

/// Position of a motion `(t, q)` (sorted by `t`) at time `t`, linearly interpolated; before
/// the first sample it is `start`, after the last one the last sample.
#[must_use]
pub fn position_at(motion: &[(f64, Vec<f64>)], start: &[f64], t: f64) -> Vec<f64> {
    if motion.is_empty() {
        return start.to_vec();
    }
    let i = motion.partition_point(|(ti, _)| *ti <= t);
    if i == 0 {
        let (t1, q1) = &motion[0];
        if *t1 <= 0.0 || t <= 0.0 {
            return start.to_vec();
        }
        let f = (t / t1).clamp(0.0, 1.0);
        return start.iter().zip(q1).map(|(a, b)| a + f * (b - a)).collect();
    }
    if i == motion.len() {
        return motion[i - 1].1.clone();
    }
    let (t0, q0) = &motion[i - 1];
    let (t1, q1) = &motion[i];
    let f = ((t - t0) / (t1 - t0)).clamp(0.0, 1.0);
    q0.iter().zip(q1).map(|(a, b)| a + f * (b - a)).collect()
}

/// Measured positions `(t, q)` (t after the robot started the trajectory) against a predicted
/// motion shifted by `shift_s` (the prediction is read at `t + shift_s`).
#[must_use]
pub fn compare(
    predicted: &[(f64, Vec<f64>)],
    start: &[f64],
    measured: &[(f64, Vec<f64>)],
    shift_s: f64,
) -> Deviation {
    let mut sum = 0.0;
    let mut n = 0usize;
    let mut max: f64 = 0.0;
    for (t, q) in measured {
        let p = position_at(predicted, start, t + shift_s);
        for (a, b) in p.iter().zip(q) {
            let d = a - b;
            sum += d * d;
            n += 1;
            max = max.max(d.abs());
        }
    }
    Deviation {
        rms: if n == 0 { 0.0 } else { (sum / n as f64).sqrt() },
        max,
        samples: measured.len(),
    }
}

/// Sets one parameter of a model.
type Setter = fn(&mut ServoModel, f64);

/// The fitted parameters and their ranges.
const PARAMS: [(Setter, f64, f64); 3] = [
    (|m, v| m.feedforward = v, 0.0, 1.0),
    (|m, v| m.lag_s = v, 0.005, 0.3),
    (|m, v| m.dead_time_s = v, 0.0, 0.1),
];

/// The golden ratio's conjugate, for the line searches.
const PHI: f64 = 0.618_033_988_749_894_9;

/// Largest absolute difference over the joints `select` picks (by index) and every measured
/// sample, predicted read at `t + shift_s` (seed 002 eq. 4 with `shift_s` the latency).
#[must_use]
pub fn max_error(
    predicted: &[(f64, Vec<f64>)],
    start: &[f64],
    measured: &[(f64, Vec<f64>)],
    shift_s: f64,
    select: impl Fn(usize) -> bool,
) -> f64 {
    let mut max: f64 = 0.0;
    for (t, q) in measured {
        let p = position_at(predicted, start, t + shift_s);
        for (i, (a, b)) in p.iter().zip(q).enumerate() {
            if select(i) {
                max = max.max((a - b).abs());
            }
        }
    }
    max
}

/// Re-estimates the servo model from one execution: coordinate descent with golden-section
/// line searches over the lag, the feed-forward and the dead time, minimising the RMS
/// deviation between the model's motion along `trajectory` and the `measured` one. Returns
/// the model and its deviation (never worse than `initial`'s).
#[must_use]
pub fn fit_servo_model(
    description: &RobotDescription,
    trajectory: &JointTrajectory,
    start: &[f64],
    control_rate_hz: f64,
    measured: &[(f64, Vec<f64>)],
    initial: ServoModel,
) -> (ServoModel, Deviation) {
    let cost = |m: ServoModel| -> Deviation {
        match simulate(description, trajectory, start, m, control_rate_hz, 1.0) {
            Ok(motion) => compare(&motion, start, measured, 0.0),
            Err(_) => Deviation {
                rms: f64::INFINITY,
                max: f64::INFINITY,
                samples: 0,
            },
        }
    };
    let mut best = initial;
    let mut best_dev = cost(best);
    for _round in 0..3 {
        for (set, lo, hi) in PARAMS {
            let eval = |v: f64| {
                let mut m = best;
                set(&mut m, v);
                cost(m).rms
            };
            // 18 golden-section steps: the bracket shrinks to 0.618^18 of the range.
            let (v, _) = golden_section(eval, lo, hi, (hi - lo) * PHI.powi(18));
            let mut m = best;
            set(&mut m, v);
            let dev = cost(m);
            if dev.rms < best_dev.rms {
                best = m;
                best_dev = dev;
            }
        }
    }
    (best, best_dev)
}

#[cfg(test)]
mod tests {
    use super::*;
    use protocol::messages::command::{CommandHeader, TrajectoryPoint};
    use protocol::RobotKind;

    #[test]
    fn recovers_a_hidden_servo_model_from_its_motion() {
        let kind = RobotKind::Jetcobot;
        let d = kind.description();
        let start = d.home();
        let goal: Vec<f64> = start.iter().map(|q| q + 0.8).collect();
        let mid: Vec<f64> = start.iter().map(|q| q + 0.3).collect();
        let traj = JointTrajectory {
            header: CommandHeader::now("test"),
            id: "c1".into(),
            joint_names: d.joint_names(),
            points: vec![
                TrajectoryPoint {
                    time_from_start_s: 0.6,
                    positions: mid,
                    velocities: vec![0.6; 6],
                },
                TrajectoryPoint {
                    time_from_start_s: 1.5,
                    positions: goal,
                    velocities: vec![],
                },
            ],
        };
        let hidden = ServoModel {
            lag_s: 0.04,
            feedforward: 0.7,
            dead_time_s: 0.008,
        };
        let measured = simulate(d, &traj, &start, hidden, 100.0, 1.0).unwrap();
        let before = compare(
            &simulate(d, &traj, &start, ServoModel::NOMINAL, 100.0, 1.0).unwrap(),
            &start,
            &measured,
            0.0,
        );
        let (fitted, after) =
            fit_servo_model(d, &traj, &start, 100.0, &measured, ServoModel::NOMINAL);
        assert!(after.rms < before.rms / 10.0, "{before:?} -> {after:?}");
        // Lag, feed-forward and dead time all make the joint trail: different combinations
        // predict nearly the same motion, so the test asks for the prediction, not the values.
        assert!(
            after.max < 0.2 * before.max,
            "{fitted:?}: {before:?} -> {after:?}"
        );
    }

    #[test]
    fn interpolates_and_holds_the_ends() {
        let m = vec![(0.1, vec![1.0]), (0.2, vec![3.0])];
        assert_eq!(position_at(&m, &[0.0], 0.05), vec![0.5]);
        assert!((position_at(&m, &[0.0], 0.15)[0] - 2.0).abs() < 1e-12);
        assert_eq!(position_at(&m, &[0.0], 9.0), vec![3.0]);
        let d = compare(&m, &[0.0], &[(0.15, vec![2.5])], 0.0);
        assert!((d.rms - 0.5).abs() < 1e-12 && d.samples == 1);
    }
}
