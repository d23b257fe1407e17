//! A segment's gripper path: pick-up at the start connector, the cable laid along its route
//! at the segment's height, placement at the end connector. Seen from above the gripper points
//! straight down; its jaws hold the cable across them, so the flange's z axis runs along the
//! cable: at the connectors it is the connector's direction (the mating orientation of seed
//! 000's `R_E`), along the route the cable's direction, blended in and out over [`BLEND_M`].

use nalgebra::{Isometry3, Matrix3, Rotation3, Translation3, UnitQuaternion, Vector3};

use super::blueprint::{Blueprint, BlueprintError, Segment};
use super::route::{route, Piece, Route};

/// Distance from the flange to the held cable along the gripper's axis, m (the jaws' middle:
/// the fingers reach 32-70 mm below the flange, `robots/gen_urdf.py`).
pub const TCP_OFFSET_M: f64 = 0.06;
/// Height of the approach and retreat above the cable's height, m.
pub const APPROACH_M: f64 = 0.05;
/// Spacing of the path's points, m.
pub const STEP_M: f64 = 0.005;
/// Length over which the gripper turns from a connector's direction to the cable's, m.
pub const BLEND_M: f64 = 0.03;

/// What the gripper is doing at a point.
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Phase {
    /// Descending onto the start connector (gripper open).
    Approach,
    /// Laying the cable (gripper closed).
    Route,
    /// Rising from the end connector (gripper open).
    Retreat,
}

impl Phase {
    /// Its name in trajectory ids and progress documents (as serialized).
    #[must_use]
    pub fn name(self) -> &'static str {
        match self {
            Self::Approach => "approach",
            Self::Route => "route",
            Self::Retreat => "retreat",
        }
    }
}

/// One point of a gripper path.
#[derive(Debug, Clone, PartialEq)]
pub struct PathPoint {
    /// The held cable's position, m.
    pub tcp: [f64; 3],
    /// The cable's direction across the jaws, rad from +x.
    pub yaw: f64,
    /// The flange pose (the IK target).
    pub flange: Isometry3<f64>,
    /// What the gripper does.
    pub phase: Phase,
    /// Route entries passed so far (pillars wrapped).
    pub wraps_done: usize,
    /// Distance along the laid cable, m (0 before, the route's length after).
    pub laid_m: f64,
}

/// A segment's gripper path and the route it lays.
#[derive(Debug, Clone, PartialEq)]
pub struct SegmentPath {
    /// The points, every [`STEP_M`] or closer.
    pub points: Vec<PathPoint>,
    /// The cable route on the bench.
    pub route: Route,
}

/// The flange pose holding the cable at `tcp` across direction `yaw`, gripper down.
#[must_use]
pub fn flange_pose(tcp: [f64; 3], yaw: f64) -> Isometry3<f64> {
    let (s, c) = yaw.sin_cos();
    let x = Vector3::new(-s, c, 0.0);
    let y = Vector3::z();
    let z = Vector3::new(c, s, 0.0);
    let r = Rotation3::from_matrix_unchecked(Matrix3::from_columns(&[x, y, z]));
    Isometry3::from_parts(
        Translation3::new(tcp[0], tcp[1], tcp[2] + TCP_OFFSET_M),
        UnitQuaternion::from_rotation_matrix(&r),
    )
}

/// The angle equal to `a` modulo pi nearest to `near` (the jaws hold the cable either way).
fn nearest_mod_pi(a: f64, near: f64) -> f64 {
    let pi = std::f64::consts::PI;
    a + ((near - a) / pi).round() * pi
}

/// The gripper path of segment `seg`.
///
/// # Errors
/// The route is impossible ([`route`]).
pub fn segment_path(bp: &Blueprint, seg: &Segment) -> Result<SegmentPath, BlueprintError> {
    let route = route(bp, seg)?;
    let z = bp.bench.top_z_m + seg.height_m;
    let start_yaw = seg.start.angle_deg.to_radians();
    let end_yaw = seg.end.angle_deg.to_radians();
    let mut points = Vec::new();
    let mut push = |tcp: [f64; 3], yaw: f64, phase: Phase, wraps_done: usize, laid_m: f64| {
        points.push(PathPoint {
            tcp,
            yaw,
            flange: flange_pose(tcp, yaw),
            phase,
            wraps_done,
            laid_m,
        });
    };
    let steps = (APPROACH_M / STEP_M).ceil() as usize;
    let [sx, sy] = seg.start.position_m;
    for k in 0..steps {
        let h = APPROACH_M * (1.0 - k as f64 / steps as f64);
        push([sx, sy, z + h], start_yaw, Phase::Approach, 0, 0.0);
    }
    // Along the route: yaw follows the cable (mod pi, continuously), blended from and to the
    // connectors' directions.
    let total = route.length();
    let mut laid = 0.0;
    let mut yaw_prev = start_yaw;
    let mut done = 0;
    for piece in &route.pieces {
        let n = (piece.length() / STEP_M).ceil().max(1.0) as usize;
        for k in 0..n {
            let t = k as f64 / n as f64;
            let (p, dir) = piece.at(t);
            let s = laid + piece.length() * t;
            let along = nearest_mod_pi(dir, yaw_prev);
            let from_start = (s / BLEND_M).min(1.0);
            let to_end = ((total - s) / BLEND_M).min(1.0);
            let a = nearest_mod_pi(start_yaw, along);
            let b = nearest_mod_pi(end_yaw, along);
            let mut yaw = a + (along - a) * from_start;
            yaw = b + (yaw - b) * to_end;
            let yaw = nearest_mod_pi(yaw, yaw_prev);
            yaw_prev = yaw;
            push([p[0], p[1], z], yaw, Phase::Route, done, s);
        }
        laid += piece.length();
        if let Piece::Arc { wrap, .. } = piece {
            done = wrap + 1;
        }
    }
    let [ex, ey] = seg.end.position_m;
    let end = nearest_mod_pi(end_yaw, yaw_prev);
    push([ex, ey, z], end, Phase::Route, done, total);
    for k in 1..=steps {
        let h = APPROACH_M * k as f64 / steps as f64;
        push([ex, ey, z + h], end, Phase::Retreat, done, total);
    }
    Ok(SegmentPath { points, route })
}

#[cfg(test)]
mod tests {
    use super::super::blueprint::{parse, tests::SMALL};
    use super::*;

    #[test]
    fn the_path_holds_the_cable_along_the_route_gripper_down() {
        let bp = parse(SMALL).unwrap();
        let p = segment_path(&bp, &bp.segments[0]).unwrap();
        let route: Vec<&PathPoint> = p
            .points
            .iter()
            .filter(|q| q.phase == Phase::Route)
            .collect();
        for w in p.points.windows(2) {
            let d = w[0].flange.translation.vector - w[1].flange.translation.vector;
            assert!(d.norm() <= STEP_M + 1e-9, "{d}");
            let dyaw = (w[0].yaw - w[1].yaw).abs();
            assert!(dyaw < 0.3, "yaw jumps {dyaw}");
        }
        // Gripper down: the flange's y axis is world up, the cable TCP_OFFSET below it.
        let f = &route[40].flange;
        let y = f.rotation * Vector3::y();
        assert!((y - Vector3::z()).norm() < 1e-12);
        assert!((f.translation.z - (-0.05 + 0.06 + TCP_OFFSET_M)).abs() < 1e-12);
        // At the connectors the jaws are across the connector's direction.
        assert!((route[0].yaw - 90f64.to_radians()).abs() < 1e-12);
        let last = route.last().unwrap();
        assert!(
            ((last.yaw + 90f64.to_radians()) / std::f64::consts::PI)
                .fract()
                .abs()
                < 1e-9
        );
        assert_eq!(last.wraps_done, 2);
        assert!((last.laid_m - p.route.length()).abs() < 1e-12);
        assert_eq!(p.points.last().unwrap().phase, Phase::Retreat);
    }
}

/// The held cable's position for a flange pose (the inverse of [`flange_pose`]'s offset).
#[must_use]
pub fn tcp_of(flange: &Isometry3<f64>) -> [f64; 3] {
    let p = flange.translation.vector - flange.rotation * Vector3::y() * TCP_OFFSET_M;
    [p.x, p.y, p.z]
}

/// Seed 000's 1:1 check: the distance of each executed cable position from the planned path
/// (the polyline through `planned`), max and RMS, mm. `None` without executed positions or
/// with fewer than two planned ones.
#[must_use]
pub fn deviation_mm(planned: &[[f64; 3]], executed: &[[f64; 3]]) -> Option<(f64, f64)> {
    if planned.len() < 2 || executed.is_empty() {
        return None;
    }
    let v = |a: [f64; 3]| Vector3::new(a[0], a[1], a[2]);
    let mut max: f64 = 0.0;
    let mut sum = 0.0;
    for e in executed {
        let p = v(*e);
        let d = planned
            .windows(2)
            .map(|w| {
                let (a, b) = (v(w[0]), v(w[1]));
                let ab = b - a;
                let t = if ab.norm_squared() > 0.0 {
                    ((p - a).dot(&ab) / ab.norm_squared()).clamp(0.0, 1.0)
                } else {
                    0.0
                };
                (p - (a + ab * t)).norm()
            })
            .fold(f64::INFINITY, f64::min);
        max = max.max(d);
        sum += d * d;
    }
    Some((max * 1000.0, (sum / executed.len() as f64).sqrt() * 1000.0))
}

#[cfg(test)]
mod deviation_tests {
    use super::*;

    #[test]
    fn deviation_is_the_distance_to_the_planned_polyline() {
        let planned = [[0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [1.0, 1.0, 0.0]];
        let (max, rms) = deviation_mm(&planned, &[[0.5, 0.001, 0.0], [1.002, 0.5, 0.0]]).unwrap();
        assert!(
            (max - 2.0).abs() < 1e-9 && (rms - (2.5f64).sqrt()).abs() < 1e-9,
            "{max} {rms}"
        );
        assert_eq!(deviation_mm(&planned, &[]), None);
        let f = flange_pose([0.4, 1.0, 0.01], 0.3);
        let t = tcp_of(&f);
        assert!((t[0] - 0.4).abs() < 1e-12 && (t[2] - 0.01).abs() < 1e-12);
    }
}
