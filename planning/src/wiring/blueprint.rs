//! The harness blueprint (TOML): the workbench and its guiding pillars, and the wire segments
//! to lay, each from a start connector around an ordered list of pillars to an end connector.
//!
//! ```toml
//! name = "harness-a"
//!
//! [bench]                        # the workbench's top, in the robot's world frame
//! origin_m = [0.35, 0.0]         # x, y of its corner
//! size_m = [0.5, 4.4]            # extent along x and y
//! top_z_m = -0.05                # height of its surface
//!
//! [[pillar_grid]]                # pillars `<row><column>`: rows A, B, .. along x, columns 1, 2, .. along y
//! origin_m = [0.45, 0.2]         # x, y of pillar A1
//! step_m = [0.1, 0.2]
//! count = [3, 21]                # rows, columns
//! radius_mm = 6.0
//! height_mm = 80.0
//!
//! [[pillar]]                     # or one pillar
//! id = "X1"
//! position_m = [0.5, 4.3]
//! radius_mm = 6.0
//! height_mm = 80.0
//!
//! [[segment]]
//! id = "W1"
//! cable_diameter_mm = 1.6
//! height_mm = 60.0               # the cable's height above the bench top while it is laid
//! clearance_mm = 15.0            # gap between a pillar's surface and the cable (room for the gripper)
//! speed_mm_s = 50.0              # laying speed (default 50)
//! start = { connector = "J1", position_m = [0.40, 0.30], angle_deg = 90.0 }
//! end = { connector = "J2", position_m = [0.40, 1.30], angle_deg = 90.0 }
//! route = [
//!   { pillar = "A3", side = "left", wrap_deg = 90.0 },   # the pillar on the cable's left
//! ]
//! ```
//!
//! A connector's `angle_deg` is the direction (from +x, counter-clockwise seen from above) in
//! which the cable leaves or enters it: the gripper's orientation at pick-up and placement.
//! `wrap_deg` is how far the cable turns around the pillar; it must agree (within
//! [`WRAP_TOLERANCE_DEG`]) with the turn the route's geometry gives. Every error names the
//! segment and the field.

use std::collections::HashMap;

use serde::Deserialize;

/// Declared and geometric wrap angles may differ by this much, degrees.
pub const WRAP_TOLERANCE_DEG: f64 = 20.0;

/// A blueprint that cannot be laid: where and why.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
#[error("{place}: {message}")]
pub struct BlueprintError {
    /// `segment W1: route[2].pillar`, `pillar_grid[0].count`, or `segment W1 (line 23)` for a
    /// file that does not parse.
    pub place: String,
    /// What is wrong.
    pub message: String,
}

impl BlueprintError {
    pub(crate) fn new(place: impl Into<String>, message: impl Into<String>) -> Self {
        Self {
            place: place.into(),
            message: message.into(),
        }
    }
}

/// Which side of the cable a pillar is on, looking along the cable.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Deserialize, schemars::JsonSchema)]
#[serde(rename_all = "lowercase")]
pub enum Side {
    /// The pillar is on the cable's left: the cable turns left, counter-clockwise around it
    /// (seen from above).
    Left,
    /// On its right: the cable turns clockwise.
    Right,
}

impl Side {
    /// +1 counter-clockwise, -1 clockwise (seen from above).
    #[must_use]
    pub fn turn(self) -> f64 {
        match self {
            Self::Left => 1.0,
            Self::Right => -1.0,
        }
    }
}

/// The workbench top.
#[derive(Debug, Clone, Copy, PartialEq, Deserialize, schemars::JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct Bench {
    /// Corner, x and y, m.
    pub origin_m: [f64; 2],
    /// Extent along x and y, m.
    pub size_m: [f64; 2],
    /// Height of the top, m.
    pub top_z_m: f64,
}

impl Bench {
    /// Whether (x, y) is on the bench top.
    #[must_use]
    pub fn contains(&self, p: [f64; 2]) -> bool {
        (0..2).all(|i| {
            p[i] >= self.origin_m[i] - 1e-9 && p[i] <= self.origin_m[i] + self.size_m[i] + 1e-9
        })
    }
}

/// A `[[pillar_grid]]`: pillars named `<row><column>`, rows `A`, `B`, .. along x and
/// columns `1`, `2`, .. along y.
#[derive(Debug, Deserialize, schemars::JsonSchema)]
#[serde(deny_unknown_fields)]
struct RawGrid {
    /// Position of pillar `A1`, x and y, m.
    origin_m: [f64; 2],
    /// Spacing between rows (x) and between columns (y), m.
    step_m: [f64; 2],
    /// Rows and columns (rows past `Z` are `AA`, `AB`, ..).
    count: [usize; 2],
    /// Every pillar's radius, mm.
    radius_mm: f64,
    /// Every pillar's height above the bench top, mm.
    height_mm: f64,
}

/// A single `[[pillar]]`.
#[derive(Debug, Deserialize, schemars::JsonSchema)]
#[serde(deny_unknown_fields)]
struct RawPillar {
    /// Its id (unique on the bench, grid pillars included).
    id: String,
    /// Axis position, x and y, m.
    position_m: [f64; 2],
    /// Radius, mm.
    radius_mm: f64,
    /// Height above the bench top, mm.
    height_mm: f64,
}

/// A connector end of a segment.
#[derive(Debug, Clone, PartialEq, Deserialize, schemars::JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct Connector {
    /// Its name.
    pub connector: String,
    /// Position on the bench, x and y, m.
    pub position_m: [f64; 2],
    /// Direction of the cable at the connector, degrees from +x, counter-clockwise.
    pub angle_deg: f64,
}

/// One pillar of a segment's route.
#[derive(Debug, Clone, PartialEq, Deserialize, schemars::JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct Wrap {
    /// Pillar id.
    pub pillar: String,
    /// Which side of the cable it is on.
    pub side: Side,
    /// How far the cable turns around it, degrees.
    pub wrap_deg: f64,
}

/// A `[[segment]]`: one wire, laid in the file's order.
#[derive(Debug, Deserialize, schemars::JsonSchema)]
#[serde(deny_unknown_fields)]
struct RawSegment {
    /// Its id (unique), named by every error about it.
    id: String,
    /// The cable's diameter, mm: the gripper's clamping opening comes from it.
    cable_diameter_mm: f64,
    /// The cable's height above the bench top while it is laid, mm.
    height_mm: f64,
    /// Gap between a pillar's surface and the cable, mm (room for the gripper); no other
    /// pillar may come this close to the cable.
    clearance_mm: f64,
    /// Laying speed, mm/s. Default 50.
    #[serde(default)]
    speed_mm_s: Option<f64>,
    /// Where the cable starts.
    start: Connector,
    /// Where it ends.
    end: Connector,
    /// The pillars it goes around, in order (may be empty: a straight run).
    #[serde(default)]
    route: Vec<Wrap>,
}

// The user guide's reference page (`docs/src/reference/blueprint.md`) is generated from these
// structs' fields and doc comments (`file_schema`).
/// A blueprint file (TOML): the bench, its pillars and the segments to lay.
#[derive(Debug, Deserialize, schemars::JsonSchema)]
#[serde(deny_unknown_fields)]
struct RawFile {
    /// The blueprint's name (reports and progress carry it).
    name: String,
    /// The workbench's top, in the robot's world frame.
    bench: Bench,
    /// Grids of pillars.
    #[serde(default)]
    pillar_grid: Vec<RawGrid>,
    /// Single pillars.
    #[serde(default)]
    pillar: Vec<RawPillar>,
    /// The wire segments, in laying order.
    #[serde(default)]
    segment: Vec<RawSegment>,
}

/// The JSON Schema of a blueprint file's fields, as the parser takes them (the user guide's
/// reference page is generated from it).
#[must_use]
pub fn file_schema() -> schemars::Schema {
    schemars::schema_for!(RawFile)
}

/// A guiding pillar (a vertical cylinder standing on the bench).
#[derive(Debug, Clone, PartialEq)]
pub struct Pillar {
    /// Id.
    pub id: String,
    /// Axis position, x and y, m.
    pub position_m: [f64; 2],
    /// Radius, m.
    pub radius_m: f64,
    /// Height above the bench top, m.
    pub height_m: f64,
}

/// A wire segment, checked.
#[derive(Debug, Clone, PartialEq)]
pub struct Segment {
    /// Id.
    pub id: String,
    /// Cable diameter, mm.
    pub cable_diameter_mm: f64,
    /// Cable height above the bench top while laid, m.
    pub height_m: f64,
    /// Gap between a pillar's surface and the cable, m.
    pub clearance_m: f64,
    /// Laying speed, m/s.
    pub speed_m_s: f64,
    /// Start connector.
    pub start: Connector,
    /// End connector.
    pub end: Connector,
    /// The pillars in order, with the index of each in [`Blueprint::pillars`].
    pub route: Vec<(Wrap, usize)>,
}

/// A checked blueprint.
#[derive(Debug, Clone, PartialEq)]
pub struct Blueprint {
    /// Name.
    pub name: String,
    /// The bench.
    pub bench: Bench,
    /// Every pillar.
    pub pillars: Vec<Pillar>,
    /// The segments, in laying order.
    pub segments: Vec<Segment>,
}

/// Thickness given to the bench's box in collision scenes, m.
pub const BENCH_THICKNESS_M: f64 = 0.05;

impl Blueprint {
    /// The bench and its pillars as scene objects (for the collision world): the bench a box
    /// under its top, each pillar a cylinder standing on it, named `pillar-<id>`.
    #[must_use]
    pub fn scene(&self) -> Vec<crate::scene::Placed> {
        use crate::scene::{Placed, ShapeDoc};
        let b = &self.bench;
        let mut out = vec![Placed {
            name: "bench".into(),
            shape: ShapeDoc::Box {
                size_m: [b.size_m[0], b.size_m[1], BENCH_THICKNESS_M],
            },
            pose: nalgebra::Isometry3::translation(
                b.origin_m[0] + b.size_m[0] / 2.0,
                b.origin_m[1] + b.size_m[1] / 2.0,
                b.top_z_m - BENCH_THICKNESS_M / 2.0,
            ),
        }];
        for p in &self.pillars {
            out.push(Placed {
                name: format!("pillar-{}", p.id),
                shape: ShapeDoc::Cylinder {
                    radius_m: p.radius_m,
                    length_m: p.height_m,
                },
                pose: nalgebra::Isometry3::translation(
                    p.position_m[0],
                    p.position_m[1],
                    b.top_z_m + p.height_m / 2.0,
                ),
            });
        }
        out
    }
}

fn row_name(i: usize) -> String {
    let mut s = String::new();
    let mut n = i;
    loop {
        s.insert(0, char::from(b'A' + (n % 26) as u8));
        if n < 26 {
            break;
        }
        n = n / 26 - 1;
    }
    s
}

/// The pillars of the grids and the single ones, checked.
fn pillars(raw: &RawFile) -> Result<Vec<Pillar>, BlueprintError> {
    let mut pillars = Vec::new();
    for (g, grid) in raw.pillar_grid.iter().enumerate() {
        let at = |f: &str| format!("pillar_grid[{g}].{f}");
        finite(&at("origin_m"), &grid.origin_m)?;
        finite(&at("step_m"), &grid.step_m)?;
        positive(&at("radius_mm"), grid.radius_mm)?;
        positive(&at("height_mm"), grid.height_mm)?;
        if grid.count[0] == 0 || grid.count[1] == 0 || grid.count[0] > 26 * 27 {
            return Err(BlueprintError::new(
                at("count"),
                "rows and columns must be at least 1 (at most 702 rows)",
            ));
        }
        for r in 0..grid.count[0] {
            for c in 0..grid.count[1] {
                pillars.push(Pillar {
                    id: format!("{}{}", row_name(r), c + 1),
                    position_m: [
                        grid.origin_m[0] + grid.step_m[0] * r as f64,
                        grid.origin_m[1] + grid.step_m[1] * c as f64,
                    ],
                    radius_m: grid.radius_mm / 1000.0,
                    height_m: grid.height_mm / 1000.0,
                });
            }
        }
    }
    for (i, p) in raw.pillar.iter().enumerate() {
        let at = |f: &str| format!("pillar[{i}].{f}");
        finite(&at("position_m"), &p.position_m)?;
        positive(&at("radius_mm"), p.radius_mm)?;
        positive(&at("height_mm"), p.height_mm)?;
        pillars.push(Pillar {
            id: p.id.clone(),
            position_m: p.position_m,
            radius_m: p.radius_mm / 1000.0,
            height_m: p.height_mm / 1000.0,
        });
    }
    Ok(pillars)
}
/// Segment `k`, checked.
fn segment(
    k: usize,
    s: RawSegment,
    bench: &Bench,
    index: &HashMap<&str, usize>,
) -> Result<Segment, BlueprintError> {
    let name = if s.id.is_empty() {
        format!("segment[{k}]")
    } else {
        format!("segment {}", s.id)
    };
    let at = |f: &str| format!("{name}: {f}");
    positive(&at("cable_diameter_mm"), s.cable_diameter_mm)?;
    positive(&at("height_mm"), s.height_mm)?;
    positive(&at("clearance_mm"), s.clearance_mm)?;
    let speed = s.speed_mm_s.unwrap_or(50.0);
    positive(&at("speed_mm_s"), speed)?;
    for (end, c) in [("start", &s.start), ("end", &s.end)] {
        finite(&at(&format!("{end}.position_m")), &c.position_m)?;
        finite(&at(&format!("{end}.angle_deg")), &[c.angle_deg])?;
        if !bench.contains(c.position_m) {
            return Err(BlueprintError::new(
                at(&format!("{end}.position_m")),
                format!(
                    "connector {} at ({:.3}, {:.3}) m is off the bench",
                    c.connector, c.position_m[0], c.position_m[1]
                ),
            ));
        }
    }
    let mut route = Vec::new();
    for (i, w) in s.route.into_iter().enumerate() {
        let Some(&p) = index.get(w.pillar.as_str()) else {
            return Err(BlueprintError::new(
                at(&format!("route[{i}].pillar")),
                format!("no pillar `{}` on the bench", w.pillar),
            ));
        };
        if !(w.wrap_deg.is_finite() && w.wrap_deg > 0.0 && w.wrap_deg < 360.0) {
            return Err(BlueprintError::new(
                at(&format!("route[{i}].wrap_deg")),
                format!(
                    "{} is not a wrap: it must be in (0, 360) degrees",
                    w.wrap_deg
                ),
            ));
        }
        if route.last().is_some_and(|(_, q): &(Wrap, usize)| *q == p) {
            return Err(BlueprintError::new(
                at(&format!("route[{i}].pillar")),
                format!(
                    "`{}` follows itself: give one wrap with the whole angle",
                    w.pillar
                ),
            ));
        }
        route.push((w, p));
    }
    Ok(Segment {
        id: s.id,
        cable_diameter_mm: s.cable_diameter_mm,
        height_m: s.height_mm / 1000.0,
        clearance_m: s.clearance_mm / 1000.0,
        speed_m_s: speed / 1000.0,
        start: s.start,
        end: s.end,
        route,
    })
}

/// `segment W1 (line 23)` for a line inside a segment's table (`segment[2] (line 23)` above
/// its id), `line 7` elsewhere.
fn place_of_line(text: &str, line: usize) -> String {
    let p = protocol::toml_text::place(text, line);
    match (p.table, p.id) {
        (Some(("segment", _)), Some(id)) => format!("segment {id} (line {line})"),
        (Some(("segment", n)), None) => format!("segment[{n}] (line {line})"),
        _ => format!("line {line}"),
    }
}

fn positive(place: &str, v: f64) -> Result<(), BlueprintError> {
    if v.is_finite() && v > 0.0 {
        Ok(())
    } else {
        Err(BlueprintError::new(
            place,
            format!("{v} must be a positive number"),
        ))
    }
}

fn finite(place: &str, v: &[f64]) -> Result<(), BlueprintError> {
    if v.iter().all(|x| x.is_finite()) {
        Ok(())
    } else {
        Err(BlueprintError::new(place, "must be finite numbers"))
    }
}

/// Parses a blueprint and checks what can be checked without geometry: ids, dimensions,
/// pillars named by the routes, everything on the bench. The route geometry (wraps,
/// clearances) and the robot's reach are checked by [`super::route`] and [`super::path`].
///
/// # Errors
/// The first problem, with the segment (or table) and the field.
pub fn parse(text: &str) -> Result<Blueprint, BlueprintError> {
    let raw: RawFile = toml::from_str(text).map_err(|e| {
        let line = e
            .span()
            .map_or(1, |s| protocol::toml_text::line_of(text, s.start));
        BlueprintError::new(place_of_line(text, line), e.message().to_owned())
    })?;
    let bench = raw.bench;
    finite("bench.origin_m", &bench.origin_m)?;
    finite("bench.top_z_m", &[bench.top_z_m])?;
    for v in bench.size_m {
        positive("bench.size_m", v)?;
    }
    let pillars = pillars(&raw)?;
    let mut index: HashMap<&str, usize> = HashMap::new();
    for (i, p) in pillars.iter().enumerate() {
        if index.insert(p.id.as_str(), i).is_some() {
            return Err(BlueprintError::new(
                format!("pillar {}", p.id),
                "the id is given twice (a grid names its pillars A1, A2, .., B1, ..)",
            ));
        }
        if !bench.contains(p.position_m) {
            return Err(BlueprintError::new(
                format!("pillar {}", p.id),
                format!(
                    "at ({:.3}, {:.3}) m it is off the bench",
                    p.position_m[0], p.position_m[1]
                ),
            ));
        }
    }
    if raw.segment.is_empty() {
        return Err(BlueprintError::new(
            "segment",
            "the blueprint has no segment",
        ));
    }
    let mut segments = Vec::new();
    let mut seen = HashMap::new();
    for (k, s) in raw.segment.into_iter().enumerate() {
        if seen.insert(s.id.clone(), k).is_some() {
            return Err(BlueprintError::new(
                format!("segment {}: id", s.id),
                "the id is given twice",
            ));
        }
        segments.push(segment(k, s, &bench, &index)?);
    }
    Ok(Blueprint {
        name: raw.name,
        bench,
        pillars,
        segments,
    })
}

#[cfg(test)]
pub(crate) mod tests {
    use super::*;

    pub(crate) const SMALL: &str = r#"name = "t"
[bench]
origin_m = [0.35, 0.0]
size_m = [0.5, 4.4]
top_z_m = -0.05

[[pillar_grid]]
origin_m = [0.45, 0.2]
step_m = [0.1, 0.2]
count = [3, 21]
radius_mm = 6.0
height_mm = 80.0

[[segment]]
id = "W1"
cable_diameter_mm = 1.6
height_mm = 60.0
clearance_mm = 15.0
start = { connector = "J1", position_m = [0.40, 0.50], angle_deg = 90.0 }
end = { connector = "J2", position_m = [0.50, 0.70], angle_deg = -90.0 }
route = [
  { pillar = "A4", side = "right", wrap_deg = 180.0 },
  { pillar = "A3", side = "left", wrap_deg = 180.0 },
]
"#;

    fn err(text: &str) -> BlueprintError {
        parse(text).unwrap_err()
    }

    #[test]
    fn a_grid_names_its_pillars_and_routes_find_them() {
        let b = parse(SMALL).unwrap();
        assert_eq!(b.pillars.len(), 63);
        assert_eq!(b.pillars[0].id, "A1");
        assert_eq!(b.pillars[21].id, "B1");
        let a4 = &b.pillars[b.segments[0].route[0].1];
        assert_eq!(a4.id, "A4");
        assert!((a4.position_m[1] - 0.8).abs() < 1e-12);
        assert!((b.segments[0].speed_m_s - 0.05).abs() < 1e-12);
        assert_eq!(row_name(0), "A");
        assert_eq!(row_name(26), "AA");
    }

    #[test]
    fn errors_name_the_segment_and_the_field() {
        let e = err(&SMALL.replace("pillar = \"A3\"", "pillar = \"Q9\""));
        assert_eq!(e.place, "segment W1: route[1].pillar", "{e}");
        assert!(e.message.contains("Q9"), "{e}");
        let e = err(&SMALL.replace(
            "wrap_deg = 180.0 },\n  { pillar = \"A3\"",
            "wrap_deg = 400.0 },\n  { pillar = \"A3\"",
        ));
        assert_eq!(e.place, "segment W1: route[0].wrap_deg", "{e}");
        let e = err(&SMALL.replace("[0.50, 0.70]", "[0.50, 5.10]"));
        assert_eq!(e.place, "segment W1: end.position_m", "{e}");
        assert!(e.message.contains("off the bench"), "{e}");
        let e = err(&SMALL.replace("cable_diameter_mm = 1.6", "cable_diameter_mm = -1"));
        assert_eq!(e.place, "segment W1: cable_diameter_mm", "{e}");
        let e = err(&SMALL.replace("side = \"left\"", "side = \"under\""));
        assert_eq!(e.place, "segment W1 (line 23)", "{e}");
        let e = err(&SMALL.replace("count = [3, 21]", "count = [0, 21]"));
        assert_eq!(e.place, "pillar_grid[0].count", "{e}");
        let e = err(&SMALL.replace("pillar = \"A4\"", "pillar = \"A3\""));
        assert!(e.message.contains("follows itself"), "{e}");
        let e = err(&SMALL.replace("height_mm = 60.0", "height_mm = 60.0\ncolour = \"red\""));
        assert!(e.place.starts_with("segment W1 (line"), "{e}");
        assert!(e.message.contains("colour"), "{e}");
    }
}
