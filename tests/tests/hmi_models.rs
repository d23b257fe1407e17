//! (Integration tests unwrap freely: a panic is the failure report; each test is one scenario.)
#![allow(clippy::unwrap_used, clippy::too_many_lines)]
//! Robot models' visual meshes on the web page, in a real headless Chromium (Debian's
//! `chromium`, driven by `tests/web/hmi.mjs meshes`): twin-core with the HMI, an edge agent
//! emulating the Franka Panda of `robots/panda` (its visuals are COLLADA files, `Z_UP`, metres)
//! and one emulating a model the test writes (an STL, an OBJ, a COLLADA file in centimetres
//! with `Y_UP`, each with a URDF scale, and a file that is no COLLADA document). The page fetches
//! every one of the Panda's `.dae` files (200, `model/vnd.collada+xml`) and draws every link
//! with a visual from them, with the files' own materials; each drawn link's box in its link
//! frame is the one of the vendor's collision STL of that link (read here), so the unit and
//! the up axis hold; E-STOP pressed on the page colours those meshes too. The test model's
//! boxes are the ones its files, scales and units give; the broken file is logged on the
//! console, its link drawn with nothing, and the view goes on.

use std::collections::{BTreeMap, BTreeSet};
use std::path::Path;
use std::time::Duration;

use twinmesh_tests::{scratch_dir, session, wait_mirrored, Mesh};

/// An axis-aligned box: min and max corners, m.
type Aabb = ([f64; 3], [f64; 3]);

/// The test model's name.
const MIX: &str = "meshmix";

#[tokio::test(flavor = "multi_thread")]
async fn the_page_draws_the_pandas_collada_meshes_and_every_mesh_format() {
    let _serial = twinmesh_tests::serial().await;
    let web = Path::new(env!("CARGO_MANIFEST_DIR")).join("web");
    assert!(
        web.join("node_modules/playwright-core").is_dir(),
        "tests/web needs its npm packages: npm ci --prefix tests/web (.ci/run does it)"
    );
    let robots = twinmesh_tests::workspace_root().join("robots");
    let root = scratch_dir("hmi-models");
    write_mix_model(&root.join(MIX));

    // The twin knows the Panda from its --models; the test's own model it has never seen: it
    // fetches it from the agent, and the page draws both.
    let (robots_arg, root_arg) = (robots.display().to_string(), root.display().to_string());
    let mut mesh = Mesh::twin_with(&["--http", "127.0.0.1:0", "--models", &robots_arg]);
    let http = format!(
        "127.0.0.1:{}",
        mesh.procs[0].logged_port("web HMI at http://127.0.0.1:", Duration::from_secs(30))
    );
    mesh.agent("panda", "p1", &["--models", &robots_arg]);
    mesh.agent(MIX, "m1", &["--models", &root_arg]);
    // The test's process decodes the twin's states of these models too.
    robot_models::register_dirs(&[robots.clone(), root.clone()]).unwrap();
    let s = session(&mesh.endpoint()).await;
    wait_mirrored(&s, &["p1", "m1"], Duration::from_secs(60)).await;

    let shot = Path::new(env!("CARGO_TARGET_TMPDIR")).join("hmi-models.png");
    let url = format!("http://{http}/");
    let shot_arg = shot.to_string_lossy();
    let (report, succeeded) = twinmesh_tests::hmi_mjs(
        &["meshes", url.as_str(), "p1,m1", &shot_arg],
        Duration::from_secs(300),
    )
    .await;
    let mut shown = report.clone();
    if let Some(drawn) = shown
        .get_mut("drawn")
        .and_then(serde_json::Value::as_object_mut)
    {
        // Per-link detail is long: the summary is printed, the assertions name the details.
        for d in drawn.values_mut() {
            if let Some(links) = d.get_mut("links") {
                *links = serde_json::json!(links.as_array().map_or(0, Vec::len));
            }
        }
    }
    println!("{}", serde_json::to_string_pretty(&shown).unwrap());
    assert!(
        succeeded,
        "the browser test failed at `{}`: {}\nconsole errors: {}",
        report["failed"], report["detail"], report["console_errors"]
    );
    assert_eq!(report["console_errors"], serde_json::json!([]));
    assert_eq!(report["foreign_requests"], serde_json::json!([]));
    assert!(
        report["canvas"]["non_background_fraction"]
            .as_f64()
            .unwrap()
            > 0.01
    );
    assert!(shot.is_file(), "the screenshot {}", shot.display());
    println!("screenshot: {}", shot.display());

    // Every mesh the page fetched, by path: (status, media type).
    let mut responses: BTreeMap<String, BTreeSet<(u64, String)>> = BTreeMap::new();
    for r in report["mesh_responses"].as_array().unwrap() {
        responses
            .entry(r["path"].as_str().unwrap().to_owned())
            .or_default()
            .insert((
                r["status"].as_u64().unwrap(),
                r["content_type"].as_str().unwrap().to_owned(),
            ));
    }
    let collada = "model/vnd.collada+xml";

    // ---- The Panda: every link with a visual is drawn from its COLLADA file.
    let panda = robots.join("panda");
    let urdf = std::fs::read_to_string(panda.join("urdf/panda.urdf")).unwrap();
    let visuals = link_visual_meshes(&urdf);
    let dae: BTreeSet<String> = visuals.values().flatten().cloned().collect();
    // The URDF's visuals are the folder's COLLADA files, all of them.
    let on_disk: BTreeSet<String> = std::fs::read_dir(panda.join("meshes/visual"))
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .filter(|n| Path::new(n).extension().is_some_and(|x| x == "dae"))
        .collect();
    assert_eq!(dae, on_disk);
    assert_eq!(dae.len(), 10, "{dae:?}");
    let panda_fetched: BTreeMap<&String, &BTreeSet<(u64, String)>> = responses
        .iter()
        .filter(|(p, _)| p.starts_with("/meshes/panda/"))
        .collect();
    let expected: BTreeSet<String> = dae
        .iter()
        .map(|f| format!("/meshes/panda/meshes/visual/{f}"))
        .collect();
    assert_eq!(
        panda_fetched
            .keys()
            .map(|p| (*p).clone())
            .collect::<BTreeSet<_>>(),
        expected,
        "the page fetches the Panda's visual meshes, each once, and nothing else"
    );
    for (path, answers) in &panda_fetched {
        assert_eq!(
            answers.iter().collect::<Vec<_>>(),
            vec![&(200, collada.to_owned())],
            "{path}"
        );
    }
    let p1 = &report["drawn"]["p1"];
    assert_eq!(p1["kind"], "panda");
    assert_eq!(p1["in_scene"], true);
    let n_visuals: usize = visuals.values().map(Vec::len).sum();
    assert_eq!(n_visuals, 11, "{visuals:?}");
    assert_eq!(
        p1["meshes"],
        serde_json::json!({"requested": n_visuals, "loaded": {"stl": 0, "obj": 0, "collada": n_visuals}, "failed": []})
    );
    let links = drawn_links(p1);
    assert_eq!(
        links.keys().cloned().collect::<BTreeSet<_>>(),
        visuals.keys().cloned().collect::<BTreeSet<_>>(),
        "every link of the URDF is in the view"
    );
    for (name, files) in &visuals {
        let l = &links[name];
        let meshes = l["meshes"].as_u64().unwrap();
        if files.is_empty() {
            assert_eq!(meshes, 0, "{name}: {l}");
            continue;
        }
        // The file's three.js meshes, with the file's own materials (the URDF gives none).
        assert!(meshes >= 1, "{name}: {l}");
        assert_eq!(l["own_materials"].as_u64().unwrap(), meshes, "{name}: {l}");
        assert!(l["triangles"].as_f64().unwrap() > 100.0, "{name}: {l}");
        assert_eq!(l["state_coloured"], 0, "{name}: {l}");
    }
    // Metres and Z_UP honoured: each arm link's drawn box (its frame; no visual origin) is its
    // collision STL's within 1 cm (the collision meshes are the visuals' simplified hulls).
    for n in [
        "link0", "link1", "link2", "link3", "link4", "link5", "link6", "link7", "hand",
    ] {
        let stl =
            stl_bounds(&std::fs::read(panda.join(format!("meshes/collision/{n}.stl"))).unwrap());
        let drawn = aabb(&links[&format!("panda_{n}")]);
        assert!(
            near(&drawn, &stl, 0.01),
            "panda_{n}: drawn {drawn:?}, collision STL {stl:?}"
        );
    }
    // The right finger's visual origin (a half turn about z) mirrors the left one's box.
    let (l, r) = (
        aabb(&links["panda_leftfinger"]),
        aabb(&links["panda_rightfinger"]),
    );
    let mirrored = ([-l.1[0], -l.1[1], l.0[2]], [-l.0[0], -l.0[1], l.1[2]]);
    assert!(near(&r, &mirrored, 1e-4), "{l:?} {r:?}");

    // E-STOP pressed on the page: the Panda's own-material meshes wear the e-stop colour.
    let estopped = drawn_links(&report["estopped"]);
    for (name, files) in &visuals {
        let l = &estopped[name];
        assert_eq!(
            l["state_coloured"], l["meshes"],
            "{name} shows the e-stop on every mesh: {l}"
        );
        assert_eq!(
            l["meshes"].as_u64() > Some(0),
            !files.is_empty(),
            "{name}: {l}"
        );
    }

    // ---- The test model: each format, unit, up axis and scale; the broken file.
    let m1 = &report["drawn"]["m1"];
    assert_eq!(m1["kind"], MIX);
    assert_eq!(
        m1["meshes"],
        serde_json::json!({"requested": 4, "loaded": {"stl": 1, "obj": 1, "collada": 1}, "failed": [format!("{MIX}/meshes/broken.dae")]})
    );
    for (file, media) in [
        ("box.stl", "model/stl"),
        ("box.obj", "model/obj"),
        ("box.dae", collada),
        ("broken.dae", collada),
    ] {
        let path = format!("/meshes/{MIX}/meshes/{file}");
        assert_eq!(
            responses.get(&path).map(|a| a.iter().collect::<Vec<_>>()),
            Some(vec![&(200, media.to_owned())]),
            "{path}"
        );
    }
    let errors = report["mesh_errors"].as_array().unwrap();
    assert_eq!(errors.len(), 1, "{errors:?}");
    assert!(
        errors[0]
            .as_str()
            .unwrap()
            .contains(&format!("{MIX}/meshes/broken.dae")),
        "{errors:?}"
    );
    let links = drawn_links(m1);
    // STL: a 0.1 m cube about its centre, scale 2, at z 0.1 in the link: the link's colour.
    let base = &links["base_link"];
    assert_eq!(
        (base["meshes"].as_u64(), base["own_materials"].as_u64()),
        (Some(1), Some(0))
    );
    assert!(
        near(&aabb(base), &([-0.1, -0.1, 0.0], [0.1, 0.1, 0.2]), 1e-4),
        "{base}"
    );
    // OBJ: the same cube, scale (1, 2, 3), at x 0.3: the link's colour.
    let l1 = &links["link1"];
    assert_eq!(
        (l1["meshes"].as_u64(), l1["own_materials"].as_u64()),
        (Some(1), Some(0))
    );
    assert!(
        near(&aabb(l1), &([0.25, -0.1, -0.15], [0.35, 0.1, 0.15]), 1e-4),
        "{l1}"
    );
    // COLLADA in centimetres, Y_UP: x 0..10, y (up) 0..20, z 0..5 cm is, in the z-up link
    // frame, x 0..0.1, y -0.05..0, z 0..0.2 m; the URDF scale (1, 1, 2) then doubles z. Its
    // own material.
    let l2 = &links["link2"];
    assert_eq!(
        (l2["meshes"].as_u64(), l2["own_materials"].as_u64()),
        (Some(1), Some(1))
    );
    assert!(
        near(&aabb(l2), &([0.0, -0.05, 0.0], [0.1, 0.0, 0.4]), 1e-4),
        "{l2}"
    );
    // Not a COLLADA document: nothing drawn on that link.
    let l3 = &links["link3"];
    assert_eq!(l3["meshes"].as_u64(), Some(0), "{l3}");
    assert!(l3["box"].is_null(), "{l3}");

    drop(mesh);
    let _ = std::fs::remove_dir_all(&root);
}

/// Every `<link>` of `urdf` with the file names of the meshes of its `<visual>` elements
/// (a plain reading of the text, not the project's URDF parser).
fn link_visual_meshes(urdf: &str) -> BTreeMap<String, Vec<String>> {
    let mut out = BTreeMap::new();
    for chunk in urdf.split("<link name=\"").skip(1) {
        let name = chunk.split('"').next().unwrap().to_owned();
        let head = chunk.split('>').next().unwrap();
        let body = if head.ends_with('/') {
            ""
        } else {
            chunk.split("</link>").next().unwrap()
        };
        let files = body
            .split("<visual>")
            .skip(1)
            .filter_map(|v| {
                let v = v.split("</visual>").next()?;
                let f = v.split("filename=\"").nth(1)?.split('"').next()?;
                Some(f.rsplit('/').next()?.to_owned())
            })
            .collect();
        out.insert(name, files);
    }
    out
}

/// The drawn links of a robot's description, by name.
fn drawn_links(d: &serde_json::Value) -> BTreeMap<String, serde_json::Value> {
    d["links"]
        .as_array()
        .unwrap()
        .iter()
        .map(|l| (l["name"].as_str().unwrap().to_owned(), l.clone()))
        .collect()
}

/// A drawn link's box in its frame.
fn aabb(link: &serde_json::Value) -> Aabb {
    let corner = |i: usize| -> [f64; 3] {
        let c = &link["box"][i];
        std::array::from_fn(|k| {
            c[k].as_f64()
                .unwrap_or_else(|| panic!("no box drawn: {link}"))
        })
    };
    (corner(0), corner(1))
}

fn near(a: &Aabb, b: &Aabb, tol: f64) -> bool {
    (0..3).all(|k| (a.0[k] - b.0[k]).abs() <= tol && (a.1[k] - b.1[k]).abs() <= tol)
}

/// The bounds of a binary STL's vertices.
fn stl_bounds(bytes: &[u8]) -> Aabb {
    let n = u32::from_le_bytes(bytes[80..84].try_into().unwrap()) as usize;
    assert_eq!(bytes.len(), 84 + 50 * n, "a binary STL");
    let mut b = ([f64::INFINITY; 3], [f64::NEG_INFINITY; 3]);
    for t in 0..n {
        let tri = &bytes[84 + 50 * t..];
        // The normal, then three vertices.
        for v in 1..4 {
            for k in 0..3 {
                let at = 12 * v + 4 * k;
                let x = f64::from(f32::from_le_bytes(tri[at..at + 4].try_into().unwrap()));
                b.0[k] = b.0[k].min(x);
                b.1[k] = b.1[k].max(x);
            }
        }
    }
    b
}

/// The corners of a cube of edge `e` about the origin, and its faces (outward quads).
fn cube(e: f64) -> ([[f64; 3]; 8], [[usize; 4]; 6]) {
    let h = e / 2.0;
    let v = std::array::from_fn(|i| {
        [
            if i & 1 == 0 { -h } else { h },
            if i & 2 == 0 { -h } else { h },
            if i & 4 == 0 { -h } else { h },
        ]
    });
    let faces = [
        [0, 2, 3, 1],
        [4, 5, 7, 6],
        [0, 1, 5, 4],
        [2, 6, 7, 3],
        [0, 4, 6, 2],
        [1, 3, 7, 5],
    ];
    (v, faces)
}

fn stl_cube(e: f64) -> String {
    use std::fmt::Write as _;
    let (v, faces) = cube(e);
    let mut s = String::from("solid cube\n");
    for f in faces {
        for tri in [[f[0], f[1], f[2]], [f[0], f[2], f[3]]] {
            s.push_str("facet normal 0 0 0\nouter loop\n");
            for i in tri {
                let _ = writeln!(s, "vertex {} {} {}", v[i][0], v[i][1], v[i][2]);
            }
            s.push_str("endloop\nendfacet\n");
        }
    }
    s.push_str("endsolid cube\n");
    s
}

fn obj_cube(e: f64) -> String {
    use std::fmt::Write as _;
    let (v, faces) = cube(e);
    let mut s = String::from("# a cube\no cube\n");
    for p in v {
        let _ = writeln!(s, "v {} {} {}", p[0], p[1], p[2]);
    }
    for f in faces {
        let _ = writeln!(s, "f {} {} {} {}", f[0] + 1, f[1] + 1, f[2] + 1, f[3] + 1);
    }
    s
}

/// A COLLADA box x 0..10, y 0..20, z 0..5 in centimetres, `Y_UP`, with its own blue material.
fn dae_box() -> String {
    let (_, faces) = cube(1.0);
    let size = [10.0, 20.0, 5.0];
    let positions: Vec<String> = (0..8)
        .flat_map(|i: usize| (0..3).map(move |k| if i & (1 << k) == 0 { 0.0 } else { size[k] }))
        .map(|x: f64| x.to_string())
        .collect();
    let indices: Vec<String> = faces
        .iter()
        .flat_map(|f| [f[0], f[1], f[2], f[0], f[2], f[3]])
        .map(|i| i.to_string())
        .collect();
    format!(
        r##"<?xml version="1.0" encoding="utf-8"?>
<COLLADA xmlns="http://www.collada.org/2005/11/COLLADASchema" version="1.4.1">
  <asset><unit name="centimeter" meter="0.01"/><up_axis>Y_UP</up_axis></asset>
  <library_effects><effect id="blue-fx"><profile_COMMON><technique sid="common"><lambert>
    <diffuse><color>0.2 0.5 0.9 1</color></diffuse></lambert></technique></profile_COMMON></effect></library_effects>
  <library_materials><material id="blue" name="blue"><instance_effect url="#blue-fx"/></material></library_materials>
  <library_geometries><geometry id="box" name="box"><mesh>
    <source id="box-pos"><float_array id="box-pos-array" count="24">{}</float_array>
      <technique_common><accessor source="#box-pos-array" count="8" stride="3">
        <param name="X" type="float"/><param name="Y" type="float"/><param name="Z" type="float"/>
      </accessor></technique_common></source>
    <vertices id="box-vtx"><input semantic="POSITION" source="#box-pos"/></vertices>
    <triangles material="blue" count="12"><input semantic="VERTEX" source="#box-vtx" offset="0"/><p>{}</p></triangles>
  </mesh></geometry></library_geometries>
  <library_visual_scenes><visual_scene id="scene"><node id="box-node" name="box">
    <instance_geometry url="#box"><bind_material><technique_common>
      <instance_material symbol="blue" target="#blue"/></technique_common></bind_material></instance_geometry>
  </node></visual_scene></library_visual_scenes>
  <scene><instance_visual_scene url="#scene"/></scene>
</COLLADA>
"##,
        positions.join(" "),
        indices.join(" ")
    )
}

/// The test model's folder: three revolute joints, a visual mesh of each format on its own
/// link (collision primitives), and a `.dae` that is no COLLADA document on the last.
fn write_mix_model(folder: &Path) {
    std::fs::create_dir_all(folder.join("urdf")).unwrap();
    std::fs::create_dir_all(folder.join("meshes")).unwrap();
    std::fs::write(folder.join("meshes/box.stl"), stl_cube(0.1)).unwrap();
    std::fs::write(folder.join("meshes/box.obj"), obj_cube(0.1)).unwrap();
    std::fs::write(folder.join("meshes/box.dae"), dae_box()).unwrap();
    std::fs::write(
        folder.join("meshes/broken.dae"),
        "<?xml version=\"1.0\"?>\n<not-collada/>\n",
    )
    .unwrap();
    let pkg = format!("package://{MIX}_description/meshes");
    let visual = |file: &str, origin: &str, scale: &str| {
        format!("<visual><origin xyz=\"{origin}\"/><geometry><mesh filename=\"{pkg}/{file}\" scale=\"{scale}\"/></geometry></visual>")
    };
    let collision = "<collision><geometry><sphere radius=\"0.05\"/></geometry></collision>";
    // Axes alternating z, y, z.
    let joint = |i: usize, parent: &str, child: &str| {
        let axis = if i.is_multiple_of(2) {
            "0 1 0"
        } else {
            "0 0 1"
        };
        format!("  <joint name=\"j{i}\" type=\"revolute\"><parent link=\"{parent}\"/><child link=\"{child}\"/><origin xyz=\"0 0 0.3\"/><axis xyz=\"{axis}\"/><limit lower=\"-2\" upper=\"2\" velocity=\"1\" effort=\"10\"/></joint>\n")
    };
    let urdf = format!(
        "<robot name=\"{MIX}\">\n  <link name=\"base_link\">{}{collision}</link>\n  <link name=\"link1\">{}{collision}</link>\n  <link name=\"link2\">{}{collision}</link>\n  <link name=\"link3\">{}{collision}</link>\n{}{}{}</robot>\n",
        visual("box.stl", "0 0 0.1", "2 2 2"),
        visual("box.obj", "0.3 0 0", "1 2 3"),
        visual("box.dae", "0 0 0", "1 1 2"),
        visual("broken.dae", "0 0 0", "1 1 1"),
        joint(1, "base_link", "link1"),
        joint(2, "link1", "link2"),
        joint(3, "link2", "link3"),
    );
    std::fs::write(folder.join(format!("urdf/{MIX}.urdf")), urdf).unwrap();
}
