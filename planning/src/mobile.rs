//! The jackal on its floor: a 2-D planner around circular obstacles and a pure-pursuit path
//! tracker that turns the path into velocity commands for the differential drive.
//!
//! Planner: A* on an 8-connected grid over the floor, obstacles inflated by the robot radius
//! plus a margin, then line-of-sight shortcutting, so the path is a few straight segments
//! tangent-close to the obstacles. Tracker: pure pursuit with a look-ahead distance, a cruise
//! speed, slowing down for curvature and at the goal; its twists are limited to the drive's
//! wheel speeds.

use std::cmp::Ordering;
use std::collections::BinaryHeap;

use kinematics::diff_drive::{wrap_angle, DiffDrive};
use protocol::messages::telemetry::{Pose2D, Twist};

use crate::scene::{Placed, ShapeDoc};

/// The parameter `t` in `[0, 1]` of the point of segment `a`-`b` closest to `p`, and the
/// distance from `p` to it.
#[must_use]
pub fn closest_on_segment(p: (f64, f64), a: (f64, f64), b: (f64, f64)) -> (f64, f64) {
    let (dx, dy) = (b.0 - a.0, b.1 - a.1);
    let len2 = dx * dx + dy * dy;
    let t = if len2 > 0.0 {
        (((p.0 - a.0) * dx + (p.1 - a.1) * dy) / len2).clamp(0.0, 1.0)
    } else {
        0.0
    };
    (t, (a.0 + t * dx - p.0).hypot(a.1 + t * dy - p.1))
}

/// A circular obstacle on the floor.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Disc {
    /// Centre x, m.
    pub x: f64,
    /// Centre y, m.
    pub y: f64,
    /// Radius, m.
    pub radius_m: f64,
}

/// The floor: its extent and the obstacles standing on it.
#[derive(Debug, Clone, PartialEq)]
pub struct Floor {
    /// Size along x and y from the origin, m.
    pub size_m: (f64, f64),
    /// Obstacles.
    pub discs: Vec<Disc>,
}

impl Floor {
    /// The floor of a scene: the extent of its `floor` box, and its cylinders as discs.
    #[must_use]
    pub fn from_scene(scene: &[Placed]) -> Self {
        let mut size = (10.0, 10.0);
        let mut discs = Vec::new();
        for p in scene {
            let c = p.pose.translation.vector;
            match &p.shape {
                ShapeDoc::Box { size_m } if p.name == "floor" => {
                    size = (c.x + size_m[0] / 2.0, c.y + size_m[1] / 2.0);
                }
                ShapeDoc::Cylinder { radius_m, .. } => discs.push(Disc {
                    x: c.x,
                    y: c.y,
                    radius_m: *radius_m,
                }),
                _ => {}
            }
        }
        Self {
            size_m: size,
            discs,
        }
    }

    /// Distance from a point to the nearest obstacle surface (negative inside).
    #[must_use]
    pub fn clearance(&self, x: f64, y: f64) -> f64 {
        self.discs
            .iter()
            .map(|d| (x - d.x).hypot(y - d.y) - d.radius_m)
            .fold(f64::INFINITY, f64::min)
    }

    fn segment_clear(&self, a: (f64, f64), b: (f64, f64), inflation: f64) -> bool {
        self.discs
            .iter()
            .all(|d| closest_on_segment((d.x, d.y), a, b).1 > d.radius_m + inflation)
    }
}

/// Why no floor path exists.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum MobileError {
    /// Start or goal too close to an obstacle or off the floor.
    #[error("{which} ({x:.2}, {y:.2}) is blocked (off the floor or within {inflation:.2} m of an obstacle)")]
    Blocked {
        /// `start` or `goal`.
        which: &'static str,
        /// x.
        x: f64,
        /// y.
        y: f64,
        /// Inflation used.
        inflation: f64,
    },
    /// No path on the grid.
    #[error("no path on the floor between start and goal")]
    NoPath,
}

#[derive(Clone, Copy, PartialEq)]
struct Open(f64, usize);
impl Eq for Open {}
impl PartialOrd for Open {
    fn partial_cmp(&self, o: &Self) -> Option<Ordering> {
        Some(self.cmp(o))
    }
}
impl Ord for Open {
    fn cmp(&self, o: &Self) -> Ordering {
        o.0.total_cmp(&self.0)
    }
}

/// A* on a `cell_m` grid from `start` to `goal`, obstacles inflated by `inflation` (robot radius
/// plus margin), then shortcut by line of sight. Returns the waypoints.
pub fn plan_floor(
    floor: &Floor,
    start: (f64, f64),
    goal: (f64, f64),
    inflation: f64,
    cell_m: f64,
) -> Result<Vec<(f64, f64)>, MobileError> {
    let nx = (floor.size_m.0 / cell_m).ceil() as usize + 1;
    let ny = (floor.size_m.1 / cell_m).ceil() as usize + 1;
    let free = |x: f64, y: f64| {
        x >= inflation
            && y >= inflation
            && x <= floor.size_m.0 - inflation
            && y <= floor.size_m.1 - inflation
            && floor.clearance(x, y) > inflation
    };
    for (which, p) in [("start", start), ("goal", goal)] {
        if !free(p.0, p.1) {
            return Err(MobileError::Blocked {
                which,
                x: p.0,
                y: p.1,
                inflation,
            });
        }
    }
    let cell = |p: (f64, f64)| {
        ((p.0 / cell_m).round() as usize).min(nx - 1)
            + nx * ((p.1 / cell_m).round() as usize).min(ny - 1)
    };
    let pos = |i: usize| ((i % nx) as f64 * cell_m, (i / nx) as f64 * cell_m);
    let (s, g) = (cell(start), cell(goal));
    let h = |i: usize| {
        let (x, y) = pos(i);
        (x - goal.0).hypot(y - goal.1)
    };
    let mut cost = vec![f64::INFINITY; nx * ny];
    let mut came = vec![usize::MAX; nx * ny];
    let mut open = BinaryHeap::new();
    cost[s] = 0.0;
    open.push(Open(h(s), s));
    while let Some(Open(_, i)) = open.pop() {
        if i == g {
            break;
        }
        let (ix, iy) = ((i % nx) as i64, (i / nx) as i64);
        for (dx, dy) in [
            (-1, 0),
            (1, 0),
            (0, -1),
            (0, 1),
            (-1, -1),
            (-1, 1),
            (1, -1),
            (1, 1),
        ] {
            let (jx, jy) = (ix + dx, iy + dy);
            if jx < 0 || jy < 0 || jx >= nx as i64 || jy >= ny as i64 {
                continue;
            }
            let j = jx as usize + nx * jy as usize;
            let (x, y) = pos(j);
            if !free(x, y) {
                continue;
            }
            let c = cost[i]
                + cell_m
                    * if dx != 0 && dy != 0 {
                        std::f64::consts::SQRT_2
                    } else {
                        1.0
                    };
            if c < cost[j] {
                cost[j] = c;
                came[j] = i;
                open.push(Open(c + h(j), j));
            }
        }
    }
    if cost[g].is_infinite() {
        return Err(MobileError::NoPath);
    }
    let mut cells = vec![g];
    while *cells.last().unwrap_or(&s) != s {
        cells.push(came[*cells.last().unwrap_or(&s)]);
    }
    cells.reverse();
    let mut raw: Vec<(f64, f64)> = cells.iter().map(|&i| pos(i)).collect();
    raw[0] = start;
    if let Some(last) = raw.last_mut() {
        *last = goal;
    }
    // Line-of-sight shortcutting.
    let mut out = vec![raw[0]];
    let mut i = 0;
    while i < raw.len() - 1 {
        let mut j = raw.len() - 1;
        while j > i + 1 && !floor.segment_clear(raw[i], raw[j], inflation) {
            j -= 1;
        }
        out.push(raw[j]);
        i = j;
    }
    Ok(out)
}

/// Yaw rate of a pure-pursuit tracker that turns on the spot towards its target, rad/s.
pub const TURN_IN_PLACE_RAD_S: f64 = 1.0;

/// Pure-pursuit path tracker.
#[derive(Debug, Clone, PartialEq)]
pub struct PurePursuit {
    /// Look-ahead distance, m.
    pub lookahead_m: f64,
    /// Cruise speed, m/s.
    pub speed_m_s: f64,
    /// Distance to the goal at which the tracker stops, m.
    pub goal_tolerance_m: f64,
    /// The drive whose wheel limits bound the twist.
    pub drive: DiffDrive,
}

impl PurePursuit {
    /// The twist towards the look-ahead point of `path` from `pose`; `None` once at the goal.
    #[must_use]
    pub fn command(&self, path: &[(f64, f64)], pose: Pose2D) -> Option<Twist> {
        let goal = *path.last()?;
        let to_goal = (goal.0 - pose.x).hypot(goal.1 - pose.y);
        if to_goal < self.goal_tolerance_m {
            return None;
        }
        // The look-ahead point: the first path point at least `lookahead_m` away along the
        // path after the closest point.
        let mut best = (0, f64::INFINITY, 0.0);
        for k in 0..path.len() - 1 {
            let (t, d) = closest_on_segment((pose.x, pose.y), path[k], path[k + 1]);
            if d < best.1 {
                best = (k, d, t);
            }
        }
        let (mut k, _, mut t) = best;
        let mut remaining = self.lookahead_m;
        let target = loop {
            let (a, b) = (path[k], path[k + 1]);
            let seg = (b.0 - a.0).hypot(b.1 - a.1);
            let left = seg * (1.0 - t);
            if left >= remaining || k + 2 >= path.len() {
                let s = if seg > 0.0 {
                    (t + remaining / seg).min(1.0)
                } else {
                    1.0
                };
                break (a.0 + s * (b.0 - a.0), a.1 + s * (b.1 - a.1));
            }
            remaining -= left;
            k += 1;
            t = 0.0;
        };
        // Curvature of the arc through the target: kappa = 2 sin(alpha) / L.
        let (dx, dy) = (target.0 - pose.x, target.1 - pose.y);
        let l = dx.hypot(dy).max(1e-6);
        let alpha = dy.atan2(dx) - pose.heading;
        let kappa = 2.0 * alpha.sin() / l;
        let alpha = wrap_angle(alpha);
        if alpha.cos() < 0.3 {
            // Facing away from the target (more than about 70 degrees): turn on the spot
            // towards it first.
            let (wl, wr, _) = self.drive.inverse_limited(Twist {
                linear: 0.0,
                angular: alpha.signum() * TURN_IN_PLACE_RAD_S,
            });
            return Some(self.drive.forward(wl, wr));
        }
        let mut v = self.speed_m_s.min(to_goal).max(0.05);
        v /= 1.0 + 0.5 * kappa.abs();
        let (wl, wr, _) = self.drive.inverse_limited(Twist {
            linear: v,
            angular: v * kappa,
        });
        Some(self.drive.forward(wl, wr))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::scene::default_placed;
    use kinematics::diff_drive::integrate;
    use protocol::RobotKind;

    fn floor() -> Floor {
        Floor::from_scene(&default_placed(RobotKind::Jackal).unwrap())
    }

    #[test]
    fn plans_from_a_to_b_around_both_cylinders_and_tracks_it() {
        let f = floor();
        assert_eq!(f.discs.len(), 2);
        let radius = RobotKind::Jackal
            .description()
            .mobile_base
            .as_ref()
            .unwrap()
            .body_radius_m;
        let path = plan_floor(&f, (1.0, 1.0), (8.0, 8.0), radius + 0.05, 0.05).unwrap();
        assert_eq!(path.first(), Some(&(1.0, 1.0)));
        assert_eq!(path.last(), Some(&(8.0, 8.0)));
        assert!(path.len() >= 3, "the straight line is blocked: {path:?}");
        for w in path.windows(2) {
            assert!(f.segment_clear(w[0], w[1], radius), "{w:?}");
        }
        // Track it with the differential-drive kinematics at 50 Hz.
        let tracker = PurePursuit {
            lookahead_m: 0.5,
            speed_m_s: 0.5,
            goal_tolerance_m: 0.05,
            drive: DiffDrive::jackal(),
        };
        let mut pose = Pose2D {
            x: 1.0,
            y: 1.0,
            heading: std::f64::consts::FRAC_PI_4,
        };
        let (mut steps, mut min_clear, mut max_dev) = (0u32, f64::INFINITY, 0.0f64);
        while let Some(tw) = tracker.command(&path, pose) {
            pose = integrate(pose, tw, 0.02);
            min_clear = min_clear.min(f.clearance(pose.x, pose.y));
            let dev = path
                .windows(2)
                .map(|w| closest_on_segment((pose.x, pose.y), w[0], w[1]).1)
                .fold(f64::INFINITY, f64::min);
            max_dev = max_dev.max(dev);
            steps += 1;
            assert!(steps < 50 * 120, "did not reach B in 120 s");
        }
        eprintln!(
            "A->B: {} waypoints {path:?}; tracked in {:.1} s, max lateral deviation {max_dev:.3} m, min clearance {min_clear:.3} m",
            path.len(),
            f64::from(steps) * 0.02
        );
        assert!((pose.x - 8.0).hypot(pose.y - 8.0) < 0.05);
        assert!(
            min_clear > radius,
            "came within {min_clear:.3} m of a cylinder"
        );
        assert!(max_dev < 0.3, "lateral deviation {max_dev:.3} m");
    }

    #[test]
    fn blocked_ends_are_typed() {
        let f = floor();
        let err = plan_floor(&f, (3.5, 3.8), (8.0, 8.0), 0.39, 0.05).unwrap_err();
        assert!(matches!(err, MobileError::Blocked { which: "start", .. }));
    }
}
