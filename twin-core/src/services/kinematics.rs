//! `twin/<robot>/fk` and `twin/<robot>/ik`: forward and inverse kinematics of a robot's arm.
//!
//! The request is the query payload (`FkRequest`, `IkRequest`); an `fk` query without payload
//! uses the mirrored joints. Poses are the flange (the last D-H frame of a built-in kind, the
//! model's flange link otherwise) in the world frame, with the arm's base at the world origin
//! (for wiring7, the rail's zero).

use kinematics::ik::{self, IkError};
use kinematics::{Chain, Isometry3, Matrix3, Rotation3, Translation3, UnitQuaternion};
use protocol::keys::{self, ParsedKey};
use protocol::messages::twin::{FkReply, FkRequest, IkReply, IkRequest, PoseDoc};
use protocol::ErrorCode;
use protocol::RobotKind;
use zenoh::key_expr::KeyExpr;

use super::{encode_reply, error_reply, unknown_robot, ServiceReply};
use crate::mirror::Mirror;

/// A pose as a document.
#[must_use]
pub fn pose_doc(t: &Isometry3<f64>) -> PoseDoc {
    let r = t.rotation.to_rotation_matrix();
    let m = r.matrix();
    let p = t.translation.vector;
    PoseDoc {
        position_m: [p.x, p.y, p.z],
        rotation: [
            [m[(0, 0)], m[(0, 1)], m[(0, 2)]],
            [m[(1, 0)], m[(1, 1)], m[(1, 2)]],
            [m[(2, 0)], m[(2, 1)], m[(2, 2)]],
        ],
    }
}

/// A document as a pose, refusing matrices that are not rotations.
pub fn pose_of(doc: &PoseDoc) -> Result<Isometry3<f64>, String> {
    let r = doc.rotation;
    let m = Matrix3::new(
        r[0][0], r[0][1], r[0][2], r[1][0], r[1][1], r[1][2], r[2][0], r[2][1], r[2][2],
    );
    let orth = (m.transpose() * m - Matrix3::identity()).abs().max();
    let det = m.determinant();
    if orth > 1e-6 || (det - 1.0).abs() > 1e-6 {
        return Err(format!(
            "rotation is not a rotation matrix (|R^T R - I| = {orth:.2e}, det = {det:.6})"
        ));
    }
    let rot = UnitQuaternion::from_rotation_matrix(&Rotation3::from_matrix_unchecked(m));
    let p = doc.position_m;
    Ok(Isometry3::from_parts(
        Translation3::new(p[0], p[1], p[2]),
        rot,
    ))
}

/// The robot of a concrete service key, or an error reply.
fn robot_of<'a>(key_expr: &'a KeyExpr<'_>, service: &str) -> Result<&'a str, ServiceReply> {
    match keys::parse(key_expr.as_str()) {
        Some(ParsedKey::TwinService { robot, .. })
            if !robot.contains('*') && !robot.contains('$') =>
        {
            Ok(robot)
        }
        _ => Err(error_reply(
            ErrorCode::BadRequest,
            format!(
                "`{service}` answers for one robot: query twin/<robot>/{service}, not {key_expr}"
            ),
        )),
    }
}

/// An arm's chain: a built-in kind's D-H chain, any other arm model's URDF chain.
enum ArmChain {
    Dh(Chain),
    Urdf(&'static kinematics::arm::Arm),
}

impl ArmChain {
    /// Every frame, the flange last.
    fn frames(&self, q: &[f64]) -> Result<Vec<Isometry3<f64>>, String> {
        match self {
            Self::Dh(c) => c.frames(q).map_err(|e| e.to_string()),
            Self::Urdf(a) => {
                let n = a.chain().dof();
                if q.len() == n {
                    Ok(a.frames(q))
                } else {
                    Err(format!("{} joint values for an arm of {n} joints", q.len()))
                }
            }
        }
    }
}

fn arm_of(mirror: &Mirror, robot: &str) -> Result<(RobotKind, ArmChain), ServiceReply> {
    let Some(kind) = mirror.kind(robot) else {
        return Err(unknown_robot(mirror, robot));
    };
    let no_arm = |e: String| error_reply(ErrorCode::NoArm, format!("robot `{robot}`: {e}"));
    if kind.is_built_in() {
        Chain::of(kind)
            .map(|c| (kind, ArmChain::Dh(c)))
            .map_err(|e| no_arm(e.to_string()))
    } else {
        kinematics::arm::Arm::of(kind)
            .map(|a| (kind, ArmChain::Urdf(a)))
            .map_err(|e| no_arm(e.to_string()))
    }
}

/// Answers `twin/<robot>/fk`.
#[must_use]
pub fn fk(mirror: &Mirror, key_expr: &KeyExpr<'_>, payload: Option<&[u8]>) -> ServiceReply {
    let robot = match robot_of(key_expr, "fk") {
        Ok(r) => r,
        Err(e) => return e,
    };
    let (kind, chain) = match arm_of(mirror, robot) {
        Ok(x) => x,
        Err(e) => return e,
    };
    let joints = match payload.filter(|p| !p.is_empty()) {
        Some(bytes) => match protocol::decode::<FkRequest>(bytes) {
            Ok(FkRequest { joints: Some(j) }) => j,
            Ok(FkRequest { joints: None }) => mirror
                .state(robot)
                .map(|s| s.joints.position)
                .unwrap_or_default(),
            Err(e) => return error_reply(ErrorCode::BadRequest, e.to_string()),
        },
        None => mirror
            .state(robot)
            .map(|s| s.joints.position)
            .unwrap_or_default(),
    };
    let frames = match chain.frames(&joints) {
        Ok(f) => f,
        Err(e) => return error_reply(ErrorCode::BadRequest, e),
    };
    let doc = FkReply {
        robot: robot.to_owned(),
        kind,
        joints,
        flange: pose_doc(&frames[frames.len() - 1]),
        frames: frames.iter().map(pose_doc).collect(),
    };
    encode_reply(&keys::twin_fk(robot), &doc)
}

/// Answers `twin/<robot>/ik`.
#[must_use]
pub fn ik(mirror: &Mirror, key_expr: &KeyExpr<'_>, payload: Option<&[u8]>) -> ServiceReply {
    let robot = match robot_of(key_expr, "ik") {
        Ok(r) => r,
        Err(e) => return e,
    };
    let (kind, _) = match arm_of(mirror, robot) {
        Ok(x) => x,
        Err(e) => return e,
    };
    let Some(bytes) = payload.filter(|p| !p.is_empty()) else {
        return error_reply(
            ErrorCode::BadRequest,
            "ik needs a twinmesh.ik_request payload: {\"pose\":{\"position_m\":[..],\"rotation\":[[..],[..],[..]]},\"near\":null}".into(),
        );
    };
    let request = match protocol::decode::<IkRequest>(bytes) {
        Ok(r) => r,
        Err(e) => return error_reply(ErrorCode::BadRequest, e.to_string()),
    };
    let target = match pose_of(&request.pose) {
        Ok(t) => t,
        Err(e) => return error_reply(ErrorCode::BadRequest, e),
    };
    let near = request.near.as_deref();
    match ik::solve(kind, &target, near) {
        Ok(sol) => encode_reply(
            &keys::twin_ik(robot),
            &IkReply {
                robot: robot.to_owned(),
                kind,
                joints: sol.joints,
                candidates: sol.candidates,
            },
        ),
        Err(e) => {
            let code = match e {
                IkError::Unreachable(_) => ErrorCode::Unreachable,
                IkError::Singular(_) => ErrorCode::Singular,
                IkError::OutOfLimits { .. } => ErrorCode::OutOfLimits,
                IkError::NotAnArm(_) | IkError::Arm(_) => ErrorCode::NoArm,
                IkError::Chain(_) | IkError::NearLength { .. } => ErrorCode::BadRequest,
            };
            error_reply(code, format!("robot `{robot}`: {e}"))
        }
    }
}
