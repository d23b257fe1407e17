//! A commanded joint trajectory, checked against a robot and sampled: the edge agent executes
//! it, twin-core rehearses it, both through this one definition.
//!
//! A trajectory starts where the robot is when the controller accepts it: the segment from the
//! current positions to the first point takes that point's `time_from_start_s` (so a single
//! point is a timed move to a joint goal). Between points the reference is a cubic Hermite
//! spline where both ends have velocities, linear otherwise.

use protocol::messages::command::JointTrajectory;
use protocol::robots::RobotDescription;

/// Why a trajectory is refused.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum TrajectoryError {
    /// A joint name the robot does not have.
    #[error("joint `{name}` is not a joint of this {kind} robot; its joints are {known}")]
    UnknownJoint {
        /// The name.
        name: String,
        /// Robot kind.
        kind: String,
        /// Known joint names.
        known: String,
    },
    /// A robot joint the trajectory does not mention.
    #[error("trajectory does not set joint `{0}`; every joint must be given")]
    MissingJoint(String),
    /// A position outside the joint's limits.
    #[error("point {point}: joint `{joint}` position {value:.4} is outside its limits [{lower:.4}, {upper:.4}]")]
    OutOfLimits {
        /// Point index.
        point: usize,
        /// Joint name.
        joint: String,
        /// The position.
        value: f64,
        /// Lower limit.
        lower: f64,
        /// Upper limit.
        upper: f64,
    },
}

/// A trajectory being executed, its points reordered into the robot's joint order.
#[derive(Debug, Clone)]
pub struct TimedTrajectory {
    /// Trajectory id.
    pub id: String,
    times: Vec<f64>,
    positions: Vec<Vec<f64>>,
    velocities: Vec<Option<Vec<f64>>>,
    /// Time since acceptance, s.
    pub elapsed_s: f64,
}

impl TimedTrajectory {
    /// Checks `traj` against the robot and prepares it to start from `current` positions.
    pub fn accept(
        traj: &JointTrajectory,
        description: &RobotDescription,
        current: &[f64],
    ) -> Result<Self, TrajectoryError> {
        let n = description.joints.len();
        let mut index = Vec::with_capacity(n);
        for name in &traj.joint_names {
            match description.joints.iter().position(|j| &j.name == name) {
                Some(i) => index.push(i),
                None => {
                    return Err(TrajectoryError::UnknownJoint {
                        name: name.clone(),
                        kind: description.kind.to_string(),
                        known: description.joint_names().join(", "),
                    })
                }
            }
        }
        if let Some(missing) = description
            .joints
            .iter()
            .enumerate()
            .find(|(i, _)| !index.contains(i))
        {
            return Err(TrajectoryError::MissingJoint(missing.1.name.clone()));
        }
        let mut times = vec![0.0];
        let mut positions = vec![current.to_vec()];
        let mut velocities = vec![Some(vec![0.0; n])];
        for (p_i, p) in traj.points.iter().enumerate() {
            let mut pos = vec![0.0; n];
            for (k, &i) in index.iter().enumerate() {
                let spec = &description.joints[i];
                let value = p.positions[k];
                if !spec.within_limits(value) {
                    return Err(TrajectoryError::OutOfLimits {
                        point: p_i,
                        joint: spec.name.clone(),
                        value,
                        lower: spec.lower,
                        upper: spec.upper,
                    });
                }
                pos[i] = value;
            }
            let vel = (!p.velocities.is_empty()).then(|| {
                let mut v = vec![0.0; n];
                for (k, &i) in index.iter().enumerate() {
                    v[i] = p.velocities[k];
                }
                v
            });
            if p_i == 0 && p.time_from_start_s <= 0.0 {
                // The first point is "now": it replaces the start.
                positions[0] = pos;
                velocities[0] = vel.or(Some(vec![0.0; n]));
                continue;
            }
            times.push(p.time_from_start_s);
            positions.push(pos);
            velocities.push(vel);
        }
        // The last point is a goal: the robot comes to rest there.
        if let Some(last) = velocities.last_mut() {
            if last.is_none() {
                *last = Some(vec![0.0; n]);
            }
        }
        Ok(Self {
            id: traj.id.clone(),
            times,
            positions,
            velocities,
            elapsed_s: 0.0,
        })
    }

    /// Duration, s.
    #[must_use]
    pub fn duration_s(&self) -> f64 {
        self.times.last().copied().unwrap_or(0.0)
    }

    /// Final positions.
    #[must_use]
    pub fn goal(&self) -> &[f64] {
        self.positions.last().map_or(&[], Vec::as_slice)
    }

    /// Fraction of the duration elapsed, 0..=1.
    #[must_use]
    pub fn progress(&self) -> f64 {
        let d = self.duration_s();
        if d <= 0.0 {
            1.0
        } else {
            (self.elapsed_s / d).clamp(0.0, 1.0)
        }
    }

    /// Reference positions and velocities at `t` seconds after acceptance.
    #[must_use]
    pub fn sample(&self, t: f64) -> (Vec<f64>, Vec<f64>) {
        let n = self.positions[0].len();
        let last = self.times.len() - 1;
        if t >= self.times[last] || last == 0 {
            return (self.positions[last].clone(), vec![0.0; n]);
        }
        let seg = self
            .times
            .partition_point(|&ti| ti <= t)
            .saturating_sub(1)
            .min(last - 1);
        let (t0, t1) = (self.times[seg], self.times[seg + 1]);
        let h = t1 - t0;
        let s = ((t - t0) / h).clamp(0.0, 1.0);
        let (p0, p1) = (&self.positions[seg], &self.positions[seg + 1]);
        let mut pos = vec![0.0; n];
        let mut vel = vec![0.0; n];
        match (&self.velocities[seg], &self.velocities[seg + 1]) {
            (Some(v0), Some(v1)) => {
                for i in 0..n {
                    (pos[i], vel[i]) = crate::spline::hermite(p0[i], p1[i], v0[i], v1[i], h, s);
                }
            }
            _ => {
                for i in 0..n {
                    pos[i] = p0[i] + s * (p1[i] - p0[i]);
                    vel[i] = (p1[i] - p0[i]) / h;
                }
            }
        }
        (pos, vel)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use protocol::messages::command::{CommandHeader, TrajectoryPoint};
    use protocol::RobotKind;

    fn traj(names: Vec<String>, points: Vec<(f64, Vec<f64>)>) -> JointTrajectory {
        JointTrajectory {
            header: CommandHeader::now("test"),
            id: "t1".into(),
            joint_names: names,
            points: points
                .into_iter()
                .map(|(t, p)| TrajectoryPoint {
                    time_from_start_s: t,
                    positions: p,
                    velocities: vec![],
                })
                .collect(),
        }
    }

    #[test]
    fn single_point_is_a_timed_move_from_current_positions() {
        let d = RobotKind::Jetcobot.description();
        let t = traj(d.joint_names(), vec![(2.0, vec![1.0; 6])]);
        let a = TimedTrajectory::accept(&t, d, &[0.0; 6]).unwrap();
        let (p, v) = a.sample(1.0);
        assert!(p.iter().all(|x| (x - 0.5).abs() < 1e-9), "{p:?}");
        assert!(v.iter().all(|x| x.abs() > 0.0));
        let (p, v) = a.sample(3.0);
        assert_eq!(p, vec![1.0; 6]);
        assert_eq!(v, vec![0.0; 6]);
    }

    #[test]
    fn reorders_joints_and_checks_limits() {
        let d = RobotKind::Jetcobot.description();
        let mut names = d.joint_names();
        names.reverse();
        let t = traj(names, vec![(1.0, vec![0.6, 0.5, 0.4, 0.3, 0.2, 0.1])]);
        let a = TimedTrajectory::accept(&t, d, &[0.0; 6]).unwrap();
        assert!((a.goal()[0] - 0.1).abs() < 1e-12);
        let t = traj(
            d.joint_names(),
            vec![(1.0, vec![0.0, 9.0, 0.0, 0.0, 0.0, 0.0])],
        );
        let err = TimedTrajectory::accept(&t, d, &[0.0; 6]).unwrap_err();
        assert!(matches!(err, TrajectoryError::OutOfLimits { ref joint, .. } if joint == "joint2"));
        let t = traj(vec!["elbow".into()], vec![(1.0, vec![0.0])]);
        assert!(TimedTrajectory::accept(&t, d, &[0.0; 6])
            .unwrap_err()
            .to_string()
            .contains("joint1"));
    }
}
