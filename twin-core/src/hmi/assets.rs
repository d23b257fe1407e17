//! The page's files, embedded at compile time: ours from `twin-core/web/`, the npm packages'
//! from the copy `build.rs` installed (`OUT_DIR/web/node_modules`).

/// One embedded file: URL path, content type, bytes.
pub type Asset = (&'static str, &'static str, &'static [u8]);

macro_rules! npm {
    ($path:literal) => {
        include_bytes!(concat!(env!("OUT_DIR"), "/web/node_modules/", $path))
    };
}

const JS: &str = "text/javascript; charset=utf-8";

/// Every file the page loads.
pub const ASSETS: &[Asset] = &[
    (
        "/",
        "text/html; charset=utf-8",
        include_bytes!("../../web/index.html"),
    ),
    ("/app.js", JS, include_bytes!("../../web/app.js")),
    ("/charts.js", JS, include_bytes!("../../web/charts.js")),
    ("/view3d.js", JS, include_bytes!("../../web/view3d.js")),
    (
        "/style.css",
        "text/css; charset=utf-8",
        include_bytes!("../../web/style.css"),
    ),
    (
        "/vendor/three/three.module.js",
        JS,
        npm!("three/build/three.module.js"),
    ),
    (
        "/vendor/three/three.core.js",
        JS,
        npm!("three/build/three.core.js"),
    ),
    (
        "/vendor/three/addons/controls/OrbitControls.js",
        JS,
        npm!("three/examples/jsm/controls/OrbitControls.js"),
    ),
    (
        "/vendor/three/addons/loaders/STLLoader.js",
        JS,
        npm!("three/examples/jsm/loaders/STLLoader.js"),
    ),
    (
        "/vendor/uplot/uPlot.esm.js",
        JS,
        npm!("uplot/dist/uPlot.esm.js"),
    ),
    (
        "/vendor/uplot/uPlot.min.css",
        "text/css; charset=utf-8",
        npm!("uplot/dist/uPlot.min.css"),
    ),
];

/// The embedded file at `path`.
#[must_use]
pub fn find(path: &str) -> Option<&'static Asset> {
    ASSETS.iter().find(|(p, _, _)| *p == path)
}
