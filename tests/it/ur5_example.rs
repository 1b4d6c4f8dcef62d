//! The shipped UR5 example (`scenarios/ur5_example.ron`): its meshes are the ones the test
//! helper writes, and the scenario loads and runs from a fresh clone.
//!
//! To write the meshes again: `SGIM_WRITE_UR5_MESHES=assets/ur5_example/meshes cargo test
//! --release --test ur5_example` (the only test that writes outside a temporary folder,
//! and only when asked).

use crate::common;

use common::mesh_fixtures::{UR5_BASE, UR5_BOXES, write_ur5_meshes};
use common::sgim;

#[test]
fn the_committed_meshes_are_the_helpers_boxes() {
    if let Some(folder) = std::env::var_os("SGIM_WRITE_UR5_MESHES") {
        write_ur5_meshes(std::path::Path::new(&folder));
    }
    let dir = tempfile::tempdir().unwrap();
    write_ur5_meshes(dir.path());
    let committed =
        std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("assets/ur5_example/meshes");
    let files = UR5_BOXES.iter().map(|(file, _)| *file).chain([UR5_BASE.0]);
    for file in files {
        let expected = std::fs::read(dir.path().join(file)).unwrap();
        let found = std::fs::read(committed.join(file))
            .unwrap_or_else(|e| panic!("{}: {e}", committed.join(file).display()));
        assert_eq!(found, expected, "{file} differs from the helper's box");
    }
}

#[test]
fn the_example_scenario_passes_its_check() {
    let output = sgim(&["check", "scenarios/ur5_example.ron"]);
    let text = String::from_utf8_lossy(&output.stdout);
    assert!(
        output.status.success(),
        "{}\n{text}",
        String::from_utf8_lossy(&output.stderr)
    );
    assert!(text.contains("6 joints"), "{text}");
}
