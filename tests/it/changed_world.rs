//! A resumed world that changed (issue 21, class 7): a save records the length and CRC-32
//! of every file its world, teachers and benchmark were read from, and a resume refuses a
//! file edited, replaced or gone since, naming it and writing nothing, unless told
//! `--accept-changed` (then it warns, `summary.json` lists the changes, the next save
//! records the files as they are and carries the changes to every later summary). Every
//! test runs the binary in a temporary folder.

use crate::common;

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

use common::mesh_fixtures::write_box_stl;
use common::{RunFolder, ok, sgim_with};
use sgim::math::Vector3;
use sgim::teacher::demo_generation::write_demo_sets;
use sgim::teacher::{DemoFolder, embedded_demo_sets};
use sgim::world::urdf::EMBEDDED_YUMI_URDF;

/// The hand's box in the embedded YuMi, which the test's URDF makes a mesh.
const HAND_BOX: &str = "<box size=\"0.084 0.07 0.094\"/>";

/// A world of the test's own in `folder`: the YuMi as a URDF whose hand is the mesh
/// `hand.stl` (a unit cube scaled to the hand's box), and a benchmark CSV. Returns the
/// URDF, the mesh and the benchmark.
fn own_world(folder: &Path) -> (PathBuf, PathBuf, PathBuf) {
    let mesh = folder.join("hand.stl");
    write_box_stl(&mesh, Vector3::repeat(0.5));
    let urdf = folder.join("arm.urdf");
    assert!(EMBEDDED_YUMI_URDF.contains(HAND_BOX));
    let text = EMBEDDED_YUMI_URDF.replace(
        HAND_BOX,
        "<mesh filename=\"hand.stl\" scale=\"0.084 0.07 0.094\"/>",
    );
    std::fs::write(&urdf, text).unwrap();
    let benchmark = folder.join("benchmark.csv");
    std::fs::write(
        &benchmark,
        "space,x0,x1,x2,x3\nomega0,0.1,-0.05,,\nomega1,-0.2,0.15,,\nomega4,0.5,-0.5,0.05,\n",
    )
    .unwrap();
    (urdf, mesh, benchmark)
}

/// A run of 20 episodes on the world of `own_world`, saved; returns the run and its files.
fn saved_run() -> (RunFolder, PathBuf, PathBuf, PathBuf) {
    let run = RunFolder::new();
    let (urdf, mesh, benchmark) = own_world(run.dir.path());
    let scenario = run.dir.path().join("arm.ron");
    std::fs::write(
        &scenario,
        format!(
            "(name: \"changed_world\", algorithm: \"random-policy\", episodes: 20, world: Arm(urdf: Some({:?}), surface_z: -0.10, left_arm: true), evaluation: (every: 10, benchmark: Some({:?})))",
            urdf.display(),
            benchmark.display()
        ),
    )
    .unwrap();
    ok(run.run([scenario.as_os_str()]));
    (run, urdf, mesh, benchmark)
}

/// Every file of the run (the save and the run folder's files) and its bytes.
fn snapshot(run: &RunFolder) -> BTreeMap<PathBuf, Vec<u8>> {
    let mut files = BTreeMap::new();
    files.insert(run.save.clone(), std::fs::read(&run.save).unwrap());
    for entry in std::fs::read_dir(&run.out).unwrap() {
        let path = entry.unwrap().path();
        if path.is_file() {
            files.insert(path.clone(), std::fs::read(&path).unwrap());
        }
    }
    files
}

/// `sgim resume SAVE --episodes 10 EXTRA`.
fn resume(run: &RunFolder, extra: &[&str]) -> std::process::Output {
    let mut args = vec![
        "resume".to_string(),
        run.save.display().to_string(),
        "--episodes".to_string(),
        "10".to_string(),
    ];
    args.extend(extra.iter().map(ToString::to_string));
    sgim_with(args)
}

/// Resumes `run` expecting a refusal naming `file` and saying `what`; nothing written.
fn assert_resume_refused(run: &RunFolder, file: &Path, what: &str) {
    let before = snapshot(run);
    let output = resume(run, &[]);
    assert!(!output.status.success(), "the resume was not refused");
    let message = String::from_utf8_lossy(&output.stderr);
    assert!(
        message.contains(&format!("{}: {what}", file.display())),
        "expected `{}: {what}` in: {message}",
        file.display()
    );
    assert!(message.contains("--accept-changed"), "{message}");
    assert!(!message.contains("panicked"), "{message}");
    assert_eq!(snapshot(run), before, "a refused resume wrote something");
}

fn summary(run: &RunFolder) -> serde_json::Value {
    serde_json::from_slice(&std::fs::read(run.out.join("summary.json")).unwrap()).unwrap()
}

#[test]
fn an_edited_urdf_is_refused_naming_it_unless_accepted() {
    let (run, urdf, _, _) = saved_run();
    // The example: the hand's mesh made larger in the URDF between the save and the
    // resume (the world it builds differs).
    let text = std::fs::read_to_string(&urdf).unwrap();
    std::fs::write(
        &urdf,
        text.replace("scale=\"0.084 0.07 0.094\"", "scale=\"0.084 0.07 0.124\""),
    )
    .unwrap();
    assert_resume_refused(&run, &urdf, "changed since the save");

    // Told to accept it, the resume carries on, says so and records it.
    let output = ok(resume(&run, &["--accept-changed"]));
    let warning = String::from_utf8_lossy(&output.stderr);
    assert!(
        warning.contains("carrying on in a changed world")
            && warning.contains(&urdf.display().to_string()),
        "{warning}"
    );
    let accepted = summary(&run)["accepted_changes"].clone();
    let accepted = accepted.as_array().expect("accepted_changes listed");
    assert_eq!(accepted.len(), 1, "{accepted:?}");
    assert_eq!(accepted[0]["file"], urdf.display().to_string());
    assert_ne!(accepted[0]["was"], accepted[0]["now"]);
    assert_eq!(
        accepted[0]["now"]["bytes"],
        std::fs::metadata(&urdf).unwrap().len()
    );

    // The save now records the URDF as it is: the next resume needs no flag, and its
    // summary still says that the run's world changed.
    let output = ok(resume(&run, &[]));
    assert!(
        !String::from_utf8_lossy(&output.stderr).contains("changed world"),
        "{}",
        String::from_utf8_lossy(&output.stderr)
    );
    assert_eq!(summary(&run)["accepted_changes"].as_array(), Some(accepted));
}

/// The bug: the change accepted at one resume was in that resume's `summary.json` only;
/// the next plain resume rewrote the summary without it, and the record that the run's
/// world changed was lost. The save carries it, so every later summary lists every change
/// accepted in the run's history, oldest first.
#[test]
fn accepted_changes_are_still_listed_after_later_plain_resumes() {
    let (run, urdf, _, benchmark) = saved_run();
    let text = std::fs::read_to_string(&urdf).unwrap();
    std::fs::write(&urdf, text.replace("0.084 0.07 0.094", "0.084 0.07 0.124")).unwrap();
    ok(resume(&run, &["--accept-changed"]));
    let first = summary(&run)["accepted_changes"].clone();
    assert_eq!(first.as_array().map(Vec::len), Some(1), "{first}");
    let head = String::from_utf8_lossy(&std::fs::read(&run.save).unwrap()).into_owned();
    assert!(head.contains("accepted_changes"), "{head}");

    ok(resume(&run, &[]));
    assert_eq!(summary(&run)["accepted_changes"], first);
    assert_eq!(summary(&run)["episodes"], 40);

    // A second change, accepted at a later resume, comes after the first.
    let text = std::fs::read_to_string(&benchmark).unwrap();
    std::fs::write(&benchmark, text.replace("omega0,0.1,", "omega0,0.3,")).unwrap();
    ok(resume(&run, &["--accept-changed"]));
    ok(resume(&run, &[]));
    let both = summary(&run)["accepted_changes"].clone();
    let both = both.as_array().expect("accepted_changes listed");
    assert_eq!(both.len(), 2, "{both:?}");
    assert_eq!(both[0], first[0]);
    assert_eq!(both[1]["file"], benchmark.display().to_string());
    assert_eq!(summary(&run)["episodes"], 60);

    // A branch continues the same history, so it lists them too.
    let branch = run.dir.path().join("branch.save");
    let branch_out = run.dir.path().join("branch");
    ok(resume(
        &run,
        &[
            "--save",
            branch.to_str().unwrap(),
            "--out",
            branch_out.to_str().unwrap(),
        ],
    ));
    let branch_summary: serde_json::Value =
        serde_json::from_slice(&std::fs::read(branch_out.join("summary.json")).unwrap()).unwrap();
    assert_eq!(branch_summary["accepted_changes"].as_array(), Some(both));
}

#[test]
fn a_replaced_benchmark_is_refused_naming_it() {
    let (run, _, _, benchmark) = saved_run();
    // Another benchmark of the same length put in its place: only the checksum tells.
    let text = std::fs::read_to_string(&benchmark).unwrap();
    let replaced = text.replace("omega0,0.1,-0.05", "omega0,0.2,-0.05");
    assert_eq!(replaced.len(), text.len());
    std::fs::write(&benchmark, replaced).unwrap();
    let said = format!(
        "changed since the save (same length, {} bytes, but its CRC-32 was",
        text.len()
    );
    assert_resume_refused(&run, &benchmark, &said);
}

#[test]
fn an_edited_mesh_is_refused_naming_it() {
    let (run, _, mesh, _) = saved_run();
    write_box_stl(&mesh, Vector3::new(0.5, 0.5, 0.6));
    assert_resume_refused(&run, &mesh, "changed since the save");
    // `sgim inspect` reports it and does not refuse.
    let output = ok(sgim_with(["inspect".as_ref(), run.save.as_os_str()]));
    let text = String::from_utf8_lossy(&output.stdout);
    assert!(
        text.contains(&format!("{}: changed since the save", mesh.display())),
        "{text}"
    );
}

#[test]
fn a_deleted_mesh_is_refused_as_gone() {
    let (run, _, mesh, _) = saved_run();
    std::fs::remove_file(&mesh).unwrap();
    assert_resume_refused(&run, &mesh, "gone since the save (684 bytes");
}

#[test]
fn unchanged_files_resume_as_before() {
    let (run, urdf, mesh, benchmark) = saved_run();
    let head = String::from_utf8_lossy(&std::fs::read(&run.save).unwrap()).into_owned();
    for file in [&urdf, &mesh, &benchmark] {
        assert!(
            head.contains(&format!("path: {:?}", file.display().to_string())),
            "{} not in the head: {head}",
            file.display()
        );
    }
    let output = ok(resume(&run, &[]));
    let stderr = String::from_utf8_lossy(&output.stderr);
    assert!(!stderr.contains("changed"), "{stderr}");
    assert_eq!(summary(&run)["episodes"], 30);
    assert!(summary(&run).get("accepted_changes").is_none());
}

#[test]
fn a_changed_demonstration_set_is_refused_naming_it() {
    let run = RunFolder::new();
    let demos = run.dir.path().join("demos");
    write_demo_sets(&embedded_demo_sets().unwrap(), &demos).unwrap();
    let scenario = run.dir.path().join("demos.ron");
    std::fs::write(
        &scenario,
        format!(
            "(name: \"changed_demos\", algorithm: \"sgim-pb\", episodes: 20, world: Arm(demos: Some({:?})), evaluation: (every: 10))",
            demos.display()
        ),
    )
    .unwrap();
    ok(run.run([scenario.as_os_str()]));
    // Another teacher's demonstrations written over the first one's file.
    let files = DemoFolder::new(&demos).files();
    std::fs::copy(&files[1], &files[0]).unwrap();
    assert_resume_refused(&run, &files[0], "changed since the save");
}
