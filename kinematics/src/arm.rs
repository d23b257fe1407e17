//! The kinematics of any arm model, from its URDF: the chain from the model's base to its
//! flange ([`SerialChain`]), FK, joint frames and the numeric IK ([`NumericIk`]), built once
//! per kind. The built-in kinds keep their D-H chains and closed-form solvers
//! ([`crate::Chain`], [`crate::ik::solve`]), which a test checks against these.

use std::sync::OnceLock;

use nalgebra::Isometry3;
use protocol::RobotKind;

use crate::ik::numeric::{Budget, IkOptions, NumericIk, NumericIkError};
use crate::ik::{IkError, IkSolution};
use crate::serial::{SerialChain, SerialError};

/// Why a kind has no arm kinematics.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum ArmError {
    /// The model is not an arm (a differential drive).
    #[error("a {0} has no arm")]
    NotAnArm(RobotKind),
    /// The URDF does not parse (the model loader parsed it: not expected).
    #[error("the URDF of {kind} does not parse: {message}")]
    Urdf {
        /// Kind.
        kind: RobotKind,
        /// Parser message.
        message: String,
    },
    /// The chain from base to flange cannot be built.
    #[error("the arm of {kind}: {source}")]
    Chain {
        /// Kind.
        kind: RobotKind,
        /// Why.
        source: SerialError,
    },
    /// The chain's joints are not the model's wire joints.
    #[error("the arm of {kind} moves {chain:?}, its joints on the wire are {wire:?}")]
    Joints {
        /// Kind.
        kind: RobotKind,
        /// The chain's joints.
        chain: Vec<String>,
        /// The wire joints.
        wire: Vec<String>,
    },
}

/// An arm model's kinematics.
#[derive(Debug)]
pub struct Arm {
    /// The kind.
    pub kind: RobotKind,
    ik: NumericIk,
}

/// How many distinct solutions the twin's IK looks for before it chooses (seed 000's
/// criterion picks among them).
pub const SOLUTIONS: usize = 4;

impl Arm {
    /// The arm of `kind` (built at its first use, then shared).
    ///
    /// # Errors
    /// The model is not an arm, or its chain cannot be built.
    pub fn of(kind: RobotKind) -> Result<&'static Arm, ArmError> {
        static ARMS: [OnceLock<Result<Arm, ArmError>>; protocol::robots::MAX_MODELS] =
            [const { OnceLock::new() }; protocol::robots::MAX_MODELS];
        ARMS[kind.index()]
            .get_or_init(|| Self::build(kind))
            .as_ref()
            .map_err(Clone::clone)
    }

    fn build(kind: RobotKind) -> Result<Arm, ArmError> {
        let model = kind.model();
        let Some(flange) = model.flange.as_deref() else {
            return Err(ArmError::NotAnArm(kind));
        };
        let robot = urdf_rs::read_from_string(&model.urdf).map_err(|e| ArmError::Urdf {
            kind,
            message: e.to_string(),
        })?;
        let chain = SerialChain::new(&robot, &model.base, flange)
            .map_err(|source| ArmError::Chain { kind, source })?;
        let names: Vec<String> = chain
            .joint_names()
            .iter()
            .map(|s| (*s).to_owned())
            .collect();
        let wire = kind.description().joint_names();
        if names != wire {
            return Err(ArmError::Joints {
                kind,
                chain: names,
                wire,
            });
        }
        let options = IkOptions {
            budget: Budget {
                solutions: SOLUTIONS,
                ..Budget::default()
            },
            ..IkOptions::default()
        };
        Ok(Arm {
            kind,
            ik: NumericIk::new(chain).with_options(options),
        })
    }

    /// The chain from base to flange.
    #[must_use]
    pub fn chain(&self) -> &SerialChain {
        self.ik.chain()
    }

    /// The flange pose in the base frame for joints `q` (wire order).
    #[must_use]
    pub fn fk(&self, q: &[f64]) -> Isometry3<f64> {
        self.chain().fk(q)
    }

    /// Every joint frame, then the flange, in the base frame.
    #[must_use]
    pub fn frames(&self, q: &[f64]) -> Vec<Isometry3<f64>> {
        self.chain().frames(q)
    }

    /// The configurations that put the flange at `target` (base frame): the distinct ones the
    /// numeric IK finds within its budget, the chosen one by seed 000's criterion
    /// (conditioning plus distance to `near`; without `near`, the home configuration).
    ///
    /// # Errors
    /// [`IkError::NearLength`] or [`IkError::Unreachable`] with the closest miss.
    pub fn ik(&self, target: &Isometry3<f64>, near: Option<&[f64]>) -> Result<IkSolution, IkError> {
        let home = self.kind.description().home();
        let near = near.unwrap_or(&home);
        let map = |e: NumericIkError| match e {
            NumericIkError::NearLength { expected, found } => {
                IkError::NearLength { expected, found }
            }
            other => IkError::Unreachable(other.to_string()),
        };
        // One search for the distinct solutions, then seed 000's choice among them.
        let candidates = self
            .ik
            .solutions(target, near, &self.ik.options().budget)
            .map_err(map)?;
        let pick = self.ik.choose(&candidates, near).unwrap_or(0);
        let joints = candidates[pick].clone();
        Ok(IkSolution { joints, candidates })
    }
}

#[cfg(test)]
mod tests {
    #![allow(clippy::unwrap_used)]

    use super::*;

    /// The URDF chain of each built-in arm is its D-H chain, and the numeric IK finds the
    /// closed form's poses.
    #[test]
    fn the_built_in_arms_agree_with_their_d_h_chains() {
        for kind in [RobotKind::Jetcobot, RobotKind::Ur5, RobotKind::Wiring7] {
            let arm = Arm::of(kind).unwrap();
            let dh = crate::Chain::of(kind).unwrap();
            let q = kind.description().home();
            let (a, b) = (arm.fk(&q), dh.fk(&q).unwrap());
            assert!(
                (a.translation.vector - b.translation.vector).norm() < 1e-9,
                "{kind}: {a} vs {b}"
            );
            assert!(a.rotation.angle_to(&b.rotation) < 1e-9, "{kind}");
            let sol = arm.ik(&b, Some(&q)).unwrap();
            let back = arm.fk(&sol.joints);
            assert!(
                (back.translation.vector - b.translation.vector).norm() < 1e-4,
                "{kind}"
            );
        }
        assert!(matches!(
            Arm::of(RobotKind::Jackal),
            Err(ArmError::NotAnArm(_))
        ));
    }
}
