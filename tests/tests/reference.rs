//! (Integration tests unwrap freely: a panic is the failure report.)
#![allow(clippy::unwrap_used)]
//! The user guide's generated reference pages are current: the key space and the documents
//! from the protocol's catalogue, the command lines from clap, the mapping and blueprint file
//! formats from their parsers' structs. A stale page fails the test;
//! `TWINMESH_REFRESH_DOCS=1 cargo test -p twinmesh-tests --test reference` rewrites them.

use twinmesh_tests::reference::{
    blueprint_pages, cli_pages, document_pages, keys_page, mapping_pages, model_pages, Page,
};
use twinmesh_tests::workspace_root;

#[test]
fn the_generated_reference_pages_are_current() {
    let mut pages: Vec<Page> = vec![keys_page()];
    pages.extend(document_pages());
    pages.extend(cli_pages().unwrap());
    pages.extend(mapping_pages());
    pages.extend(blueprint_pages());
    pages.extend(model_pages());
    let refresh = std::env::var_os("TWINMESH_REFRESH_DOCS").is_some();
    let mut stale = Vec::new();
    for p in &pages {
        let path = workspace_root().join(&p.path);
        let now = std::fs::read_to_string(&path).unwrap_or_default();
        if now == p.text {
            continue;
        }
        if refresh {
            std::fs::create_dir_all(path.parent().unwrap()).unwrap();
            std::fs::write(&path, &p.text).unwrap();
            println!("rewrote {}", p.path.display());
        } else {
            stale.push(p.path.display().to_string());
        }
    }
    // A schema file of a document that no longer exists is stale too.
    let schemas = workspace_root().join("docs/src/reference/schemas");
    for entry in std::fs::read_dir(&schemas).into_iter().flatten() {
        let path = entry.unwrap().path();
        let rel = path.strip_prefix(workspace_root()).unwrap().to_path_buf();
        if !pages.iter().any(|p| p.path == rel) {
            if refresh {
                std::fs::remove_file(&path).unwrap();
            } else {
                stale.push(format!("{} (no such document)", rel.display()));
            }
        }
    }
    assert!(
        stale.is_empty(),
        "stale generated pages (TWINMESH_REFRESH_DOCS=1 cargo test -p twinmesh-tests --test \
         reference rewrites them): {stale:?}"
    );
}
