//! Fetches the web page's front-end packages (three.js, uPlot) from the npm registry, at the
//! versions `web/package-lock.json` pins, into `OUT_DIR/web/node_modules`; `src/hmi/assets.rs`
//! embeds the files it serves from there, so the binary serves the page offline.

use std::path::{Path, PathBuf};
use std::process::Command;

/// The files of the packages that the page loads (relative to `node_modules`).
const FILES: &[&str] = &[
    "three/build/three.module.js",
    "three/build/three.core.js",
    "three/examples/jsm/controls/OrbitControls.js",
    "three/examples/jsm/loaders/STLLoader.js",
    "uplot/dist/uPlot.esm.js",
    "uplot/dist/uPlot.min.css",
];

fn main() {
    let manifest = PathBuf::from(std::env::var_os("CARGO_MANIFEST_DIR").expect("cargo sets it"));
    let out = PathBuf::from(std::env::var_os("OUT_DIR").expect("cargo sets it")).join("web");
    let web = manifest.join("web");
    for f in ["package.json", "package-lock.json"] {
        println!("cargo:rerun-if-changed=web/{f}");
    }
    let lock =
        std::fs::read(web.join("package-lock.json")).expect("twin-core/web/package-lock.json");
    let stamp = out.join(".installed-lock");
    let installed = std::fs::read(&stamp).ok();
    if installed.as_deref() != Some(lock.as_slice()) || !all_present(&out) {
        std::fs::create_dir_all(&out).expect("creating OUT_DIR/web");
        for f in ["package.json", "package-lock.json"] {
            std::fs::copy(web.join(f), out.join(f)).expect("copying the npm manifest");
        }
        let status = Command::new("npm")
            .args([
                "ci",
                "--ignore-scripts",
                "--no-audit",
                "--no-fund",
                "--loglevel=error",
            ])
            .current_dir(&out)
            .status();
        match status {
            Ok(s) if s.success() => {}
            Ok(s) => panic!(
                "`npm ci` for twin-core's web page failed ({s}): it fetches three and uplot from the npm registry (twin-core/web/package-lock.json); check the network or the npm configuration"
            ),
            Err(e) => panic!(
                "twin-core's web page needs Node.js' npm at build time to fetch its front-end packages (three, uplot) from the npm registry: running `npm` failed: {e}; install Node.js and npm (Debian: apt-get install nodejs npm)"
            ),
        }
        assert!(
            all_present(&out),
            "`npm ci` ran but a file the page needs is missing under {}",
            out.display()
        );
        std::fs::write(&stamp, &lock).expect("writing the install stamp");
    }
}

fn all_present(out: &Path) -> bool {
    FILES
        .iter()
        .all(|f| out.join("node_modules").join(f).is_file())
}
