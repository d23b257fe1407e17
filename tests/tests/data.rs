//! The robot data files stay consistent.

#[test]
fn committed_urdf_files_are_what_the_generator_writes() {
    let script =
        std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../protocol/robots/gen_urdf.py");
    let out = std::process::Command::new("python3")
        .arg(&script)
        .arg("--check")
        .output()
        .expect("python3 is needed by the tests (.ci/run installs it)");
    assert!(
        out.status.success(),
        "{}{}",
        String::from_utf8_lossy(&out.stdout),
        String::from_utf8_lossy(&out.stderr)
    );
}
