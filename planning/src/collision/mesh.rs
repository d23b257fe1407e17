//! A URDF collision mesh read into triangles: STL (binary and ASCII), Wavefront OBJ and
//! COLLADA, all through `mesh-loader` (COLLADA's `<unit meter>` and node transforms applied;
//! its `up_axis` is not, as ROS's own tools do not), scaled by the URDF's `scale`.
//!
//! The collision world models a mesh as the convex hull of its vertices
//! ([`super::ShapeSource::Mesh`]); the triangles are kept to measure what the hull adds, to
//! keep the inner spheres inside the vendor's solid and to sample its surface.

use std::path::Path;

use nalgebra::{Point3, Vector3};
use parry3d_f64::query::PointQuery;
use parry3d_f64::shape::TriMesh;

/// A collision mesh's triangles in its collision element's frame (scaled), m.
#[derive(Debug, Clone)]
pub struct MeshSurface {
    /// The file as the URDF names it.
    pub file: String,
    /// Vertices, m.
    pub vertices: Vec<Point3<f64>>,
    /// Triangles: indices into `vertices`.
    pub triangles: Vec<[u32; 3]>,
    /// The triangles with a bounding volume hierarchy, for distances (`None` without
    /// triangles: a mesh of points only).
    tri: Option<TriMesh>,
    /// The triangles close a solid ([`MeshSurface::is_closed`]).
    closed: bool,
}

impl MeshSurface {
    /// Reads `bytes` of the mesh file `file` (its format from its extension, else its first
    /// bytes), every vertex scaled per axis by `scale`.
    ///
    /// # Errors
    /// The bytes are not a mesh of a known format, or hold no vertex.
    pub fn read(file: &str, bytes: &[u8], scale: [f64; 3]) -> Result<Self, String> {
        let loader = mesh_loader::Loader::default();
        // A file next to the mesh (an OBJ's material library) is never read: no I/O here.
        let scene = loader
            .load_from_slice_with_reader(bytes, Path::new(file), |p: &Path| {
                Err(std::io::Error::new(
                    std::io::ErrorKind::NotFound,
                    format!("{} is not read", p.display()),
                ))
            })
            .map_err(|e| format!("not a readable STL, OBJ or COLLADA mesh: {e}"))?;
        let mut vertices = Vec::new();
        let mut triangles = Vec::new();
        for m in &scene.meshes {
            let base = u32::try_from(vertices.len()).map_err(|_| "too many vertices".to_owned())?;
            vertices.extend(m.vertices.iter().map(|v| {
                Point3::new(
                    f64::from(v[0]) * scale[0],
                    f64::from(v[1]) * scale[1],
                    f64::from(v[2]) * scale[2],
                )
            }));
            let n = m.vertices.len();
            triangles.extend(
                m.faces
                    .iter()
                    .filter(|f| f.iter().all(|&i| (i as usize) < n))
                    .map(|f| [f[0] + base, f[1] + base, f[2] + base]),
            );
        }
        if vertices.is_empty() {
            return Err("the mesh has no vertex".to_owned());
        }
        let tri = if triangles.is_empty() {
            None
        } else {
            TriMesh::new(vertices.clone(), triangles.clone()).ok()
        };
        let closed = closes_a_solid(&vertices, &triangles);
        Ok(Self {
            file: file.to_owned(),
            vertices,
            triangles,
            tri,
            closed,
        })
    }

    fn corners(&self, t: &[u32; 3]) -> [Point3<f64>; 3] {
        t.map(|i| self.vertices[i as usize])
    }

    /// The distance from `p` to the nearest triangle, m (to the nearest vertex for a mesh of
    /// points only).
    #[must_use]
    pub fn distance_to_surface(&self, p: &Point3<f64>) -> f64 {
        match &self.tri {
            Some(t) => (t.project_local_point(p, false).point - p).norm(),
            None => self
                .vertices
                .iter()
                .map(|v| (v - p).norm())
                .fold(f64::INFINITY, f64::min),
        }
    }

    /// The generalised winding number of the triangles about `p` (the solid angles they
    /// subtend over 4π, Van Oosterom and Strackee's formula): ±1 inside a closed mesh (the sign
    /// is its orientation), 0 outside, in between near the holes of an open one.
    #[must_use]
    pub fn winding_number(&self, p: &Point3<f64>) -> f64 {
        let mut total = 0.0;
        for t in &self.triangles {
            let [a, b, c] = self.corners(t).map(|v| v - p);
            let (la, lb, lc) = (a.norm(), b.norm(), c.norm());
            let num = a.dot(&b.cross(&c));
            let den = la * lb * lc + a.dot(&b) * lc + b.dot(&c) * la + c.dot(&a) * lb;
            total += 2.0 * num.atan2(den);
        }
        total / (4.0 * std::f64::consts::PI)
    }

    /// True when `p` is inside the solid the triangles bound: winding number over ½ in
    /// magnitude (robust to small holes and doubled faces; false without triangles).
    #[must_use]
    pub fn contains(&self, p: &Point3<f64>) -> bool {
        self.winding_number(p).abs() > 0.5
    }

    /// True when the triangles close a solid: once vertices within 1 µm are merged, every
    /// edge is shared by exactly two triangles.
    #[must_use]
    pub fn is_closed(&self) -> bool {
        self.closed
    }

    /// Points on the triangles no further than `spacing` from any point of them (each
    /// triangle's vertices and a barycentric grid whose cells' edges are at most `spacing`).
    #[must_use]
    pub fn samples(&self, spacing: f64) -> Vec<Point3<f64>> {
        let mut out = self.vertices.clone();
        for t in &self.triangles {
            out.extend(triangle_samples(&self.corners(t), spacing));
        }
        out
    }
}

/// Every edge shared by exactly two triangles, vertices within 1 µm merged.
fn closes_a_solid(vertices: &[Point3<f64>], triangles: &[[u32; 3]]) -> bool {
    use std::collections::HashMap;
    let key = |p: &Point3<f64>| [p.x, p.y, p.z].map(|v| (v * 1e6).round() as i64);
    let mut ids: HashMap<[i64; 3], usize> = HashMap::new();
    let merged: Vec<usize> = vertices
        .iter()
        .map(|v| {
            let n = ids.len();
            *ids.entry(key(v)).or_insert(n)
        })
        .collect();
    let mut edges: HashMap<(usize, usize), u32> = HashMap::new();
    for t in triangles {
        let v = t.map(|i| merged[i as usize]);
        if v[0] == v[1] || v[1] == v[2] || v[2] == v[0] {
            continue;
        }
        for k in 0..3 {
            let (a, b) = (v[k], v[(k + 1) % 3]);
            *edges.entry((a.min(b), a.max(b))).or_insert(0) += 1;
        }
    }
    !edges.is_empty() && edges.values().all(|&n| n == 2)
}

/// Points of the triangle `t` such that every point of it is within `spacing` of one: its
/// edges every `0.7·spacing` (corners included) and the nodes of a square grid of that step
/// in its plane that fall inside it. A point of the triangle is within `0.5·spacing` of a
/// grid node; when that node is outside, the point is as near an edge, whose samples are
/// within `0.35·spacing` along it: `0.61·spacing` at most. The count grows with the area, not
/// with the longest edge (a mesh's long slivers stay cheap).
#[must_use]
pub fn triangle_samples(t: &[Point3<f64>; 3], spacing: f64) -> Vec<Point3<f64>> {
    let g = 0.7 * spacing.max(1e-6);
    let [a, b, c] = *t;
    let mut out = Vec::new();
    for (p, q) in [(a, b), (b, c), (c, a)] {
        let n = ((q - p).norm() / g).ceil().max(1.0) as usize;
        out.extend((0..n).map(|i| p + (q - p) * (i as f64 / n as f64)));
    }
    let (e1, e2) = (b - a, c - a);
    let normal = e1.cross(&e2);
    if normal.norm() <= 1e-15 || e1.norm() <= 1e-12 {
        // Degenerate: the edges are the triangle.
        return out;
    }
    let u: Vector3<f64> = e1.normalize();
    let v: Vector3<f64> = normal.cross(&e1).normalize();
    let (bx, cx, cy) = (e1.dot(&u), e2.dot(&u), e2.dot(&v));
    // Barycentric coordinates of (x, y) in the plane's frame: a at the origin, b at (bx, 0).
    let det = bx * cy;
    let inside = |x: f64, y: f64| {
        let l2 = y / cy;
        let l1 = (x * cy - y * cx) / det;
        l1 >= 0.0 && l2 >= 0.0 && l1 + l2 <= 1.0
    };
    let (x0, x1) = (0f64.min(cx), bx.max(cx));
    let (y0, y1) = (0f64.min(cy), 0f64.max(cy));
    let nx = ((x1 - x0) / g).floor() as usize;
    let ny = ((y1 - y0) / g).floor() as usize;
    for i in 0..=nx {
        for j in 0..=ny {
            let (x, y) = (x0 + i as f64 * g, y0 + j as f64 * g);
            if inside(x, y) {
                out.push(a + u * x + v * y);
            }
        }
    }
    out
}

#[cfg(test)]
pub(crate) mod tests {
    use super::*;

    /// A closed unit cube about the origin as ASCII STL, OBJ (naming a material library that
    /// is never read) and COLLADA text (in millimetres).
    pub(crate) fn cube_files() -> Vec<(&'static str, String)> {
        use std::fmt::Write as _;
        let v: Vec<[f64; 3]> = (0..8)
            .map(|m| {
                [
                    if m & 1 == 0 { -0.5 } else { 0.5 },
                    if m & 2 == 0 { -0.5 } else { 0.5 },
                    if m & 4 == 0 { -0.5 } else { 0.5 },
                ]
            })
            .collect();
        // Outward faces, two triangles each.
        let quads = [
            [0, 2, 3, 1],
            [4, 5, 7, 6],
            [0, 1, 5, 4],
            [2, 6, 7, 3],
            [0, 4, 6, 2],
            [1, 3, 7, 5],
        ];
        let tris: Vec<[usize; 3]> = quads
            .iter()
            .flat_map(|q| [[q[0], q[1], q[2]], [q[0], q[2], q[3]]])
            .collect();
        let mut stl = String::from("solid cube\n");
        for t in &tris {
            stl.push_str("facet normal 0 0 0\nouter loop\n");
            for &i in t {
                let _ = writeln!(stl, "vertex {} {} {}", v[i][0], v[i][1], v[i][2]);
            }
            stl.push_str("endloop\nendfacet\n");
        }
        stl.push_str("endsolid cube\n");
        let mut obj = String::from("mtllib cube.mtl\n");
        for p in &v {
            let _ = writeln!(obj, "v {} {} {}", p[0], p[1], p[2]);
        }
        for t in &tris {
            let _ = writeln!(obj, "f {} {} {}", t[0] + 1, t[1] + 1, t[2] + 1);
        }
        vec![
            ("cube.stl", stl),
            ("cube.obj", obj),
            ("cube.dae", collada(&v, &tris, 0.001)),
        ]
    }

    /// A COLLADA document of one triangle mesh; its unit (`meter`) multiplies the positions,
    /// so positions are written in that unit.
    pub(crate) fn collada(v: &[[f64; 3]], tris: &[[usize; 3]], meter: f64) -> String {
        let pos: Vec<String> = v
            .iter()
            .flat_map(|p| p.iter().map(|x| format!("{}", x / meter)))
            .collect();
        let idx: Vec<String> = tris.iter().flatten().map(ToString::to_string).collect();
        format!(
            r##"<?xml version="1.0" encoding="utf-8"?>
<COLLADA xmlns="http://www.collada.org/2005/11/COLLADASchema" version="1.4.1">
  <asset><unit name="millimetre" meter="{meter}"/><up_axis>Z_UP</up_axis></asset>
  <library_geometries>
    <geometry id="m" name="m"><mesh>
      <source id="m-pos"><float_array id="m-pos-a" count="{np}">{pos}</float_array>
        <technique_common><accessor source="#m-pos-a" count="{nv}" stride="3">
          <param name="X" type="float"/><param name="Y" type="float"/><param name="Z" type="float"/>
        </accessor></technique_common></source>
      <vertices id="m-v"><input semantic="POSITION" source="#m-pos"/></vertices>
      <triangles count="{nt}"><input semantic="VERTEX" source="#m-v" offset="0"/><p>{idx}</p></triangles>
    </mesh></geometry>
  </library_geometries>
  <library_visual_scenes><visual_scene id="s"><node id="n">
    <instance_geometry url="#m"/>
  </node></visual_scene></library_visual_scenes>
  <scene><instance_visual_scene url="#s"/></scene>
</COLLADA>
"##,
            np = pos.len(),
            pos = pos.join(" "),
            nv = v.len(),
            nt = tris.len(),
            idx = idx.join(" "),
        )
    }

    #[test]
    fn ascii_stl_obj_and_collada_read_as_the_same_closed_solid_scaled() {
        for (name, text) in cube_files() {
            let m = MeshSurface::read(name, text.as_bytes(), [0.2, 0.1, 0.4]).unwrap();
            assert_eq!(m.triangles.len(), 12, "{name}");
            let (mut lo, mut hi) = (m.vertices[0], m.vertices[0]);
            for p in &m.vertices {
                lo = lo.inf(p);
                hi = hi.sup(p);
            }
            let size = hi - lo;
            for (got, want) in size.iter().zip([0.2, 0.1, 0.4]) {
                assert!((got - want).abs() < 1e-6, "{name}: size {size:?}");
            }
            assert!(m.is_closed(), "{name}");
            assert!(m.contains(&Point3::new(0.09, 0.04, 0.19)), "{name}");
            assert!(!m.contains(&Point3::new(0.11, 0.0, 0.0)), "{name}");
            let w = m.winding_number(&Point3::origin());
            assert!((w.abs() - 1.0).abs() < 1e-9, "{name}: winding {w}");
            let d = m.distance_to_surface(&Point3::new(0.0, 0.0, 0.0));
            assert!((d - 0.05).abs() < 1e-6, "{name}: {d}");
            for p in m.samples(0.01) {
                assert!(m.distance_to_surface(&p) < 1e-9, "{name}");
            }
        }
    }

    #[test]
    fn an_open_mesh_is_not_closed_and_garbage_is_refused() {
        let (_, stl) = &cube_files()[0];
        let first_facets: String =
            stl.lines().take(1 + 7 * 11).collect::<Vec<_>>().join("\n") + "\nendsolid cube\n";
        let m = MeshSurface::read("open.stl", first_facets.as_bytes(), [1.0; 3]).unwrap();
        assert_eq!(m.triangles.len(), 11);
        assert!(!m.is_closed());
        assert!(MeshSurface::read("x.stl", b"solid nothing", [1.0; 3]).is_err());
        assert!(MeshSurface::read("x.bin", b"\x00\x01garbage", [1.0; 3]).is_err());
    }

    #[test]
    fn triangle_samples_are_dense() {
        let t = [
            Point3::new(0.0, 0.0, 0.0),
            Point3::new(0.1, 0.0, 0.0),
            Point3::new(0.0, 0.03, 0.0),
        ];
        let s = triangle_samples(&t, 0.01);
        // About one per 49 mm² of its 1500 mm², and its 23.4 cm of edges every 7 mm.
        assert!(s.len() > 40 && s.len() < 90, "{}", s.len());
        // Every point of the triangle is within the spacing of a sample (0.61 of it, stated).
        for i in 0..=50 {
            for j in 0..=50 - i {
                let p = t[0]
                    + (t[1] - t[0]) * (f64::from(i) / 50.0)
                    + (t[2] - t[0]) * (f64::from(j) / 50.0);
                let d = s
                    .iter()
                    .map(|q| (q - p).norm())
                    .fold(f64::INFINITY, f64::min);
                assert!(d <= 0.0061, "{d}");
            }
        }
    }
}
