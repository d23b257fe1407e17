//! A segment's cable on the bench, in 2-D (seen from above): straight runs tangent to circles
//! around the pillars (radius = pillar + clearance + half the cable), arcs around them.
//! A connector is a circle of radius 0, so every run is the tangent of two directed circles.

use super::blueprint::{Blueprint, BlueprintError, Segment, WRAP_TOLERANCE_DEG};

/// A directed circle: centre, radius (0 for a point), +1 counter-clockwise or -1 clockwise.
#[derive(Debug, Clone, Copy, PartialEq)]
struct Circle {
    c: [f64; 2],
    r: f64,
    s: f64,
}

/// A piece of the cable's path.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Piece {
    /// A straight run from `a` to `b`.
    Line {
        /// Start.
        a: [f64; 2],
        /// End.
        b: [f64; 2],
    },
    /// An arc around the pillar of route entry `wrap`: centre, radius, start angle (rad from
    /// +x), signed sweep (rad; positive counter-clockwise).
    Arc {
        /// Index in the segment's route.
        wrap: usize,
        /// Centre.
        c: [f64; 2],
        /// Radius.
        r: f64,
        /// Start angle.
        from: f64,
        /// Signed sweep.
        sweep: f64,
    },
}

impl Piece {
    /// Length, m.
    #[must_use]
    pub fn length(&self) -> f64 {
        match *self {
            Self::Line { a, b } => dist(a, b),
            Self::Arc { r, sweep, .. } => r * sweep.abs(),
        }
    }

    /// The point and the cable's direction (rad from +x) at `t` in 0..=1.
    #[must_use]
    pub fn at(&self, t: f64) -> ([f64; 2], f64) {
        match *self {
            Self::Line { a, b } => (
                [a[0] + (b[0] - a[0]) * t, a[1] + (b[1] - a[1]) * t],
                (b[1] - a[1]).atan2(b[0] - a[0]),
            ),
            Self::Arc {
                c, r, from, sweep, ..
            } => {
                let phi = from + sweep * t;
                (
                    [c[0] + r * phi.cos(), c[1] + r * phi.sin()],
                    phi + sweep.signum() * std::f64::consts::FRAC_PI_2,
                )
            }
        }
    }

    /// Distance from `p` to the piece, m.
    #[must_use]
    pub fn distance(&self, p: [f64; 2]) -> f64 {
        match *self {
            Self::Line { a, b } => {
                let (dx, dy) = (b[0] - a[0], b[1] - a[1]);
                let l2 = dx * dx + dy * dy;
                let t = if l2 > 0.0 {
                    (((p[0] - a[0]) * dx + (p[1] - a[1]) * dy) / l2).clamp(0.0, 1.0)
                } else {
                    0.0
                };
                dist(p, [a[0] + dx * t, a[1] + dy * t])
            }
            Self::Arc {
                c, r, from, sweep, ..
            } => {
                let ang = (p[1] - c[1]).atan2(p[0] - c[0]);
                let rel = wrap_2pi((ang - from) * sweep.signum());
                if rel <= sweep.abs() {
                    (dist(p, c) - r).abs()
                } else {
                    dist(p, self.at(0.0).0).min(dist(p, self.at(1.0).0))
                }
            }
        }
    }
}

/// A segment's cable path on the bench.
#[derive(Debug, Clone, PartialEq)]
pub struct Route {
    /// The pieces, start connector to end connector.
    pub pieces: Vec<Piece>,
    /// The turn around each pillar of the route, degrees (the geometry's, next to the
    /// declared `wrap_deg`).
    pub wraps_deg: Vec<f64>,
}

impl Route {
    /// Total length, m.
    #[must_use]
    pub fn length(&self) -> f64 {
        self.pieces.iter().map(Piece::length).sum()
    }
}

fn dist(a: [f64; 2], b: [f64; 2]) -> f64 {
    (a[0] - b[0]).hypot(a[1] - b[1])
}

fn wrap_2pi(a: f64) -> f64 {
    a.rem_euclid(std::f64::consts::TAU)
}

/// The direction of the tangent run from `a` to `b` (rad), and its tangent points.
fn tangent(a: Circle, b: Circle) -> Option<(f64, [f64; 2], [f64; 2])> {
    let d = [b.c[0] - a.c[0], b.c[1] - a.c[1]];
    let len = d[0].hypot(d[1]);
    let k = b.s * b.r - a.s * a.r;
    if len <= k.abs() + 1e-9 {
        return None;
    }
    let angle = d[1].atan2(d[0]) + (-k / len).asin();
    let perp = [-angle.sin(), angle.cos()];
    let point = |c: Circle| [c.c[0] - c.s * c.r * perp[0], c.c[1] - c.s * c.r * perp[1]];
    Some((angle, point(a), point(b)))
}

/// The cable path of segment `seg` of `bp`, checked: every run must exist (no connector or
/// pillar inside another's circle), each turn must agree with its declared `wrap_deg`, the
/// cable keeps its clearance from every other pillar and stays on the bench.
///
/// # Errors
/// What is impossible, naming the segment and the route entry.
pub fn route(bp: &Blueprint, seg: &Segment) -> Result<Route, BlueprintError> {
    route_with(bp, seg, true)
}

/// [`route`], optionally without comparing the turns with the declared wraps.
pub(crate) fn route_with(
    bp: &Blueprint,
    seg: &Segment,
    check_wraps: bool,
) -> Result<Route, BlueprintError> {
    let cable_r = seg.cable_diameter_mm / 2000.0;
    let at = |f: String| format!("segment {}: {f}", seg.id);
    let mut circles = vec![Circle {
        c: seg.start.position_m,
        r: 0.0,
        s: 1.0,
    }];
    let mut names = vec![format!("connector {}", seg.start.connector)];
    for (w, p) in &seg.route {
        let pillar = &bp.pillars[*p];
        circles.push(Circle {
            c: pillar.position_m,
            r: pillar.radius_m + seg.clearance_m + cable_r,
            s: w.side.turn(),
        });
        names.push(format!("pillar {}", pillar.id));
    }
    circles.push(Circle {
        c: seg.end.position_m,
        r: 0.0,
        s: 1.0,
    });
    names.push(format!("connector {}", seg.end.connector));
    let mut runs = Vec::new();
    for i in 0..circles.len() - 1 {
        let t = tangent(circles[i], circles[i + 1]).ok_or_else(|| {
            let field = if i == 0 { "route[0].pillar".to_owned() } else { format!("route[{}].pillar", i - 1) };
            BlueprintError::new(
                at(field),
                format!(
                    "no cable run from {} to {} with these sides: one lies within the other's wrap circle ({:.1} mm apart)",
                    names[i],
                    names[i + 1],
                    dist(circles[i].c, circles[i + 1].c) * 1000.0
                ),
            )
        })?;
        runs.push(t);
    }
    let mut pieces = Vec::new();
    let mut wraps_deg = Vec::new();
    for (i, run) in runs.iter().enumerate() {
        pieces.push(Piece::Line { a: run.1, b: run.2 });
        if let Some(next) = runs.get(i + 1) {
            let c = circles[i + 1];
            let turn = wrap_2pi(c.s * (next.0 - run.0));
            let from = (run.2[1] - c.c[1]).atan2(run.2[0] - c.c[0]);
            wraps_deg.push(turn.to_degrees());
            let declared = seg.route[i].0.wrap_deg;
            if check_wraps && (turn.to_degrees() - declared).abs() > WRAP_TOLERANCE_DEG {
                return Err(BlueprintError::new(
                    at(format!("route[{i}].wrap_deg")),
                    format!(
                        "{declared} degrees is impossible here: from {} to {} the cable turns {:.0} degrees around {}",
                        names[i],
                        names[i + 2],
                        turn.to_degrees(),
                        names[i + 1]
                    ),
                ));
            }
            pieces.push(Piece::Arc {
                wrap: i,
                c: c.c,
                r: c.r,
                from,
                sweep: c.s * turn,
            });
        }
    }
    pieces.retain(|p| p.length() > 1e-9);
    check_pieces(bp, seg, &pieces)?;
    Ok(Route { pieces, wraps_deg })
}

/// Clearance from every pillar the cable does not wrap there, and the bench's edges.
fn check_pieces(bp: &Blueprint, seg: &Segment, pieces: &[Piece]) -> Result<(), BlueprintError> {
    let cable_r = seg.cable_diameter_mm / 2000.0;
    let at = |f: String| format!("segment {}: {f}", seg.id);
    for (k, piece) in pieces.iter().enumerate() {
        let own = match piece {
            Piece::Arc { wrap, .. } => Some(seg.route[*wrap].1),
            Piece::Line { .. } => None,
        };
        for (j, p) in bp.pillars.iter().enumerate() {
            let need = p.radius_m + cable_r + seg.clearance_m;
            let d = piece.distance(p.position_m);
            let wrapped =
                own == Some(j) || seg.route.iter().any(|(_, q)| *q == j) && d > need - 1e-6;
            if !wrapped && d < need - 1e-6 {
                let field = route_field(pieces, k);
                return Err(BlueprintError::new(
                    at(field),
                    format!(
                        "the cable passes {:.1} mm from pillar {}'s surface; the clearance is {:.1} mm",
                        (d - p.radius_m - cable_r) * 1000.0,
                        p.id,
                        seg.clearance_m * 1000.0
                    ),
                ));
            }
        }
        for t in 0..=16 {
            let (q, _) = piece.at(f64::from(t) / 16.0);
            if !bp.bench.contains(q) {
                return Err(BlueprintError::new(
                    at(route_field(pieces, k)),
                    format!("the cable leaves the bench at ({:.3}, {:.3}) m", q[0], q[1]),
                ));
            }
        }
    }
    Ok(())
}

/// The route entry a piece belongs to, for errors: `route[i]` of an arc or of the run that
/// leads to it, `end` for the last run.
fn route_field(pieces: &[Piece], k: usize) -> String {
    pieces[k..]
        .iter()
        .find_map(|p| match p {
            Piece::Arc { wrap, .. } => Some(format!("route[{wrap}]")),
            Piece::Line { .. } => None,
        })
        .unwrap_or_else(|| "end".to_owned())
}

#[cfg(test)]
mod tests {
    use super::super::blueprint::{parse, tests::SMALL};
    use super::*;

    #[test]
    fn runs_are_tangent_and_turns_match_the_geometry() {
        let bp = parse(SMALL).unwrap();
        let r = route(&bp, &bp.segments[0]).unwrap();
        assert_eq!(r.wraps_deg.len(), 2);
        // Pieces join up: each ends where the next begins, in the same direction.
        for w in r.pieces.windows(2) {
            let (p, a) = w[0].at(1.0);
            let (q, b) = w[1].at(0.0);
            assert!(dist(p, q) < 1e-9, "{w:?}");
            let da = (a - b).rem_euclid(std::f64::consts::TAU);
            assert!(
                !(1e-6..=std::f64::consts::TAU - 1e-6).contains(&da),
                "{a} {b}"
            );
        }
        let (start, _) = r.pieces[0].at(0.0);
        assert!(dist(start, [0.40, 0.50]) < 1e-12);
        // Arcs keep the radius from their pillar; the wrapped pillar is on the declared side.
        let Piece::Arc {
            c, r: rad, sweep, ..
        } = r.pieces[1]
        else {
            panic!("{:?}", r.pieces);
        };
        assert!((c[1] - 0.8).abs() < 1e-12 && (rad - 0.0218).abs() < 1e-9);
        assert!(sweep < 0.0, "A4 on the right: clockwise");
        assert!((r.wraps_deg[0] - 187.2).abs() < 0.1, "{:?}", r.wraps_deg);
        assert!(r.length() > 0.5);
    }

    #[test]
    fn impossible_routes_name_the_entry() {
        let first = "side = \"right\", wrap_deg = 180.0";
        let bp = parse(&SMALL.replace(first, "side = \"right\", wrap_deg = 90.0")).unwrap();
        let e = route(&bp, &bp.segments[0]).unwrap_err();
        assert_eq!(e.place, "segment W1: route[0].wrap_deg", "{e}");
        assert!(e.message.contains("turns 187 degrees"), "{e}");
        // The end connector within A3's wrap circle.
        let bp = parse(&SMALL.replace("[0.50, 0.70]", "[0.455, 0.61]")).unwrap();
        let e = route(&bp, &bp.segments[0]).unwrap_err();
        assert!(e.message.contains("within"), "{e}");
        // The start connector next to A2: the first run grazes it.
        let bp = parse(&SMALL.replace("[0.40, 0.50]", "[0.44, 0.36]")).unwrap();
        let e = route_with(&bp, &bp.segments[0], false).unwrap_err();
        assert!(e.message.contains("pillar A2's surface"), "{e}");
    }
}
