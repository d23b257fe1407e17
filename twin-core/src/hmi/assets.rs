//! The page's files, embedded at compile time: ours from `twin-core/web/`, the front-end
//! packages' (three.js with its STL, OBJ and COLLADA loaders, uPlot) from their copies vendored
//! in `twin-core/web/vendor/` (pinned by `web/package-lock.json`, refreshed and checked against
//! the npm registry by `web/vendor.sh`): the build needs neither Node.js nor the network.

/// One embedded file: URL path, content type, bytes.
pub type Asset = (&'static str, &'static str, &'static [u8]);

macro_rules! npm {
    ($path:literal) => {
        include_bytes!(concat!("../../web/vendor/", $path))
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
        "/vendor/three/addons/loaders/OBJLoader.js",
        JS,
        npm!("three/examples/jsm/loaders/OBJLoader.js"),
    ),
    (
        "/vendor/three/addons/loaders/ColladaLoader.js",
        JS,
        npm!("three/examples/jsm/loaders/ColladaLoader.js"),
    ),
    (
        "/vendor/three/addons/loaders/collada/ColladaParser.js",
        JS,
        npm!("three/examples/jsm/loaders/collada/ColladaParser.js"),
    ),
    (
        "/vendor/three/addons/loaders/collada/ColladaComposer.js",
        JS,
        npm!("three/examples/jsm/loaders/collada/ColladaComposer.js"),
    ),
    (
        "/vendor/three/addons/loaders/TGALoader.js",
        JS,
        npm!("three/examples/jsm/loaders/TGALoader.js"),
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

#[cfg(test)]
mod tests {
    use sha2::{Digest, Sha256};

    /// The vendored files are npm's, byte for byte: `web/vendor/SHA256SUMS` (written by
    /// `web/vendor.sh` from the registry's packages) holds for every one of them.
    #[test]
    fn the_vendored_packages_match_their_checksums() {
        let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("web/vendor");
        let sums = std::fs::read_to_string(dir.join("SHA256SUMS")).unwrap_or_default();
        let mut checked = 0;
        for line in sums.lines() {
            let (hash, file) = line.split_once("  ").unwrap_or((line, ""));
            let bytes = std::fs::read(dir.join(file)).unwrap_or_default();
            let got = super::super::auth::hex(&Sha256::digest(&bytes));
            assert_eq!(
                got, hash,
                "web/vendor/{file} differs from the vendored package"
            );
            checked += 1;
        }
        // Every embedded vendor file and both licences.
        let embedded = super::ASSETS
            .iter()
            .filter(|a| a.0.starts_with("/vendor/"))
            .count();
        assert_eq!(checked, embedded + 2, "{sums}");
    }
}
