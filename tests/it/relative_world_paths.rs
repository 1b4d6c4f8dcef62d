//! A scenario named by a relative path, whose world names its demonstration folder
//! (`world.demos`) and package folders (`world.package_paths`) relative to it: the save
//! must name them so that a resume from another working folder builds the same world.
//! The head's scenario had them as the run resolved them, relative to the run's working
//! folder (only the URDF and the benchmark were made absolute), so a resume from
//! elsewhere refused a demonstration folder that "does not exist" or a mesh not found.
//! Every test runs the binary in a temporary folder, from two working folders in it.

use crate::common;

use std::path::Path;
use std::process::Output;

use common::mesh_fixtures::write_box_stl;
use common::ok;
use sgim::math::Vector3;
use sgim::teacher::demo_generation::write_demo_sets;
use sgim::teacher::{DemoFolder, embedded_demo_sets};
use sgim::world::urdf::EMBEDDED_YUMI_URDF;

/// `sgim ARGS` run from the folder `cwd` (no ROS packages from the environment).
fn sgim_in(cwd: &Path, args: &[&str]) -> Output {
    common::command()
        .current_dir(cwd)
        .env_remove("ROS_PACKAGE_PATH")
        .args(args)
        .output()
        .expect("sgim runs")
}

/// A temporary folder holding `lab/s.ron` (with `world`) and an empty `elsewhere/`;
/// `lab/s.ron` run from the temporary folder for 20 episodes into `lab/run.save`.
fn run_from_above(world: &str, algorithm: &str, lab: impl FnOnce(&Path)) -> tempfile::TempDir {
    let dir = tempfile::tempdir().unwrap();
    let lab_dir = dir.path().join("lab");
    std::fs::create_dir_all(&lab_dir).unwrap();
    std::fs::create_dir_all(dir.path().join("elsewhere")).unwrap();
    lab(&lab_dir);
    std::fs::write(
        lab_dir.join("s.ron"),
        format!(
            "(name: \"relative\", algorithm: \"{algorithm}\", episodes: 20, world: Arm({world}), evaluation: (every: 10))"
        ),
    )
    .unwrap();
    ok(sgim_in(
        dir.path(),
        &[
            "run",
            "lab/s.ron",
            "--out",
            "lab/run",
            "--save",
            "lab/run.save",
        ],
    ));
    dir
}

/// Resumes `../lab/run.save` for 10 episodes from `elsewhere/`.
fn resume_from_elsewhere(dir: &Path) -> Output {
    sgim_in(
        &dir.join("elsewhere"),
        &["resume", "../lab/run.save", "--episodes", "10"],
    )
}

/// The save's head as text (up to its first segment).
fn head(dir: &Path) -> String {
    let bytes = std::fs::read(dir.join("lab/run.save")).unwrap();
    let text = String::from_utf8_lossy(&bytes);
    text.split("\n// sgim save segments follow")
        .next()
        .unwrap()
        .to_string()
}

fn episodes(dir: &Path) -> serde_json::Value {
    let summary: serde_json::Value =
        serde_json::from_slice(&std::fs::read(dir.join("lab/run/summary.json")).unwrap()).unwrap();
    summary["episodes"].clone()
}

#[test]
fn a_relative_demonstration_folder_resumes_from_another_working_folder() {
    let dir = run_from_above("demos: Some(\"demos\")", "sgim-pb", |lab| {
        write_demo_sets(&embedded_demo_sets().unwrap(), &lab.join("demos")).unwrap();
    });
    let demos = dir.path().join("lab/demos");
    let head = head(dir.path());
    assert!(
        head.contains(&format!("demos: Some({:?})", demos.display().to_string())),
        "{head}"
    );

    let output = ok(resume_from_elsewhere(dir.path()));
    assert!(
        !String::from_utf8_lossy(&output.stderr).contains("changed"),
        "{}",
        String::from_utf8_lossy(&output.stderr)
    );
    assert_eq!(episodes(dir.path()), 30);

    // The digests are checked from there too: another teacher's set over the first's.
    let files = DemoFolder::new(&demos).files();
    std::fs::copy(&files[1], &files[0]).unwrap();
    let output = resume_from_elsewhere(dir.path());
    assert!(!output.status.success());
    let message = String::from_utf8_lossy(&output.stderr);
    assert!(
        message.contains(&format!("{}: changed since the save", files[0].display())),
        "{message}"
    );
    assert_eq!(episodes(dir.path()), 30, "a refused resume wrote");
}

#[test]
fn a_relative_package_folder_resumes_from_another_working_folder() {
    let hand = "<box size=\"0.084 0.07 0.094\"/>";
    assert!(EMBEDDED_YUMI_URDF.contains(hand));
    let dir = run_from_above(
        "urdf: Some(\"arm.urdf\"), package_paths: [\"packages\"], surface_z: -0.10, left_arm: true",
        "random-policy",
        |lab| {
            let urdf = EMBEDDED_YUMI_URDF.replace(
                hand,
                "<mesh filename=\"package://hand/hand.stl\" scale=\"0.084 0.07 0.094\"/>",
            );
            std::fs::write(lab.join("arm.urdf"), urdf).unwrap();
            std::fs::create_dir_all(lab.join("packages/hand")).unwrap();
            write_box_stl(&lab.join("packages/hand/hand.stl"), Vector3::repeat(0.5));
        },
    );
    let packages = dir.path().join("lab/packages");
    let head = head(dir.path());
    assert!(
        head.contains(&format!("{:?}", packages.display().to_string())),
        "{head}"
    );

    ok(resume_from_elsewhere(dir.path()));
    assert_eq!(episodes(dir.path()), 30);

    let mesh = packages.join("hand/hand.stl");
    write_box_stl(&mesh, Vector3::new(0.5, 0.5, 0.6));
    let output = resume_from_elsewhere(dir.path());
    assert!(!output.status.success());
    let message = String::from_utf8_lossy(&output.stderr);
    assert!(
        message.contains(&format!("{}: changed since the save", mesh.display())),
        "{message}"
    );
}
