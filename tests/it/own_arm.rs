//! Bring your own arm (issue 8): URDFs whose collision shapes are STL (binary and ASCII) and
//! OBJ meshes found through `package://` names, relative paths and `file://` URLs,
//! `continuous` joints, and every refusal with its message once. The fixtures are written
//! by the tests into temporary folders.

use crate::common;

use std::path::{Path, PathBuf};

use common::mesh_fixtures::{write_box_ascii_stl, write_box_obj, write_box_stl};
use sgim::math::Vector3;
use sgim::session::Scenario;
use sgim::teacher::embedded_demo_sets;
use sgim::world::arm::ShapeGeometry;
use sgim::world::urdf::EMBEDDED_YUMI_URDF;
use sgim::world::{World, YumiWorld};

/// The embedded YuMi with every box written as a mesh of the unit cube scaled to the box's
/// size: binary STL, ASCII STL and OBJ in turn, each third named by `package://`, by a
/// relative path or by a `file://` URL. Returns the URDF's path; the package folder is
/// `folder/packages`.
fn mesh_yumi(folder: &Path) -> PathBuf {
    let meshes = folder.join("packages/yumi_meshes/collision");
    std::fs::create_dir_all(&meshes).unwrap();
    let unit = Vector3::repeat(0.5);
    write_box_stl(&meshes.join("cube.stl"), unit);
    write_box_ascii_stl(&meshes.join("cube_ascii.stl"), unit);
    write_box_obj(&meshes.join("cube.obj"), unit);
    let mut text = String::new();
    let mut rest = EMBEDDED_YUMI_URDF;
    let mut count = 0;
    while let Some(start) = rest.find("<box size=\"") {
        let end = start + rest[start..].find("/>").unwrap() + 2;
        let size = &rest[start + "<box size=\"".len()..end - 3];
        let file = ["cube.stl", "cube_ascii.stl", "cube.obj"][count % 3];
        let name = match count % 3 {
            0 => format!("package://yumi_meshes/collision/{file}"),
            1 => format!("packages/yumi_meshes/collision/{file}"),
            _ => format!("file://{}", meshes.join(file).display()),
        };
        text.push_str(&rest[..start]);
        text.push_str(&format!("<mesh filename=\"{name}\" scale=\"{size}\"/>"));
        rest = &rest[end..];
        count += 1;
    }
    text.push_str(rest);
    assert_eq!(count, 12, "every box of the YuMi became a mesh");
    let urdf = folder.join("yumi_meshes.urdf");
    std::fs::write(&urdf, text).unwrap();
    urdf
}

/// A scenario in `folder` on the URDF `urdf`, with `extra` settings of the world.
/// A scenario of the YuMi as a URDF of the test's own: the YuMi's surface height and left
/// arm are asked for, since an own URDF starts without them (issue 21).
fn scenario_file(folder: &Path, urdf: &Path, extra: &str) -> PathBuf {
    let path = folder.join("arm.ron");
    std::fs::write(
        &path,
        format!(
            "(name: \"own_arm\", episodes: 300, world: Arm(urdf: Some({:?}), surface_z: -0.10, left_arm: true, {extra}))",
            urdf.display()
        ),
    )
    .unwrap();
    path
}

fn world_of(scenario: &Path) -> YumiWorld {
    Scenario::from_file(scenario)
        .unwrap()
        .build_yumi_world()
        .unwrap_or_else(|e| panic!("{e}"))
}

#[test]
fn the_yumi_as_meshes_is_the_yumi_as_boxes() {
    let dir = tempfile::tempdir().unwrap();
    let urdf = mesh_yumi(dir.path());
    let meshes = world_of(&scenario_file(
        dir.path(),
        &urdf,
        "package_paths: [\"packages\"]",
    ));
    let hulls = meshes
        .arm()
        .link_shapes
        .iter()
        .chain(&meshes.arm().base_shapes)
        .filter(|s| matches!(s.geometry, ShapeGeometry::Hull { .. }))
        .count();
    assert_eq!(hulls, 12);
    // A box's hull is the box: every demonstration reaches exactly what it reaches on the
    // embedded YuMi, picks, places, sounds and collisions alike.
    let boxes = Scenario::embedded_default().build_yumi_world().unwrap();
    let mut compared = 0;
    for set in embedded_demo_sets().unwrap() {
        for demo in set.demos.iter().take(6) {
            assert_eq!(
                meshes.execute(&demo.policy),
                boxes.execute(&demo.policy),
                "{}",
                set.teacher
            );
            compared += 1;
        }
    }
    assert_eq!(compared, 24);
    assert_eq!(
        meshes.collisions().tested_pairs(),
        boxes.collisions().tested_pairs()
    );
}

#[test]
fn package_names_resolve_through_ros_package_path_in_the_binary() {
    let dir = tempfile::tempdir().unwrap();
    let urdf = mesh_yumi(dir.path());
    let scenario = scenario_file(dir.path(), &urdf, "");
    let run = |ros: Option<&Path>| {
        let mut command = common::command();
        command
            .arg("check")
            .arg(&scenario)
            .env_remove("ROS_PACKAGE_PATH");
        if let Some(path) = ros {
            command.env("ROS_PACKAGE_PATH", path);
        }
        command.output().unwrap()
    };
    let found = run(Some(&dir.path().join("packages")));
    assert!(
        found.status.success(),
        "{}",
        String::from_utf8_lossy(&found.stderr)
    );
    let missing = run(None);
    assert!(!missing.status.success());
    let message = String::from_utf8_lossy(&missing.stderr);
    assert!(
        message.contains(
            "link `yumi_body`: mesh `package://yumi_meshes/collision/cube.stl` not found"
        ),
        "{message}"
    );
    assert!(message.contains("ROS_PACKAGE_PATH"), "{message}");
    assert_eq!(message.matches("not found").count(), 1, "{message}");
}

#[test]
fn continuous_joints_take_the_scenarios_range() {
    let dir = tempfile::tempdir().unwrap();
    let urdf = mesh_yumi(dir.path());
    let text = std::fs::read_to_string(&urdf).unwrap().replace(
        "<joint name=\"yumi_joint_6_r\" type=\"revolute\">",
        "<joint name=\"yumi_joint_6_r\" type=\"continuous\">",
    );
    std::fs::write(&urdf, text).unwrap();
    let world = world_of(&scenario_file(
        dir.path(),
        &urdf,
        "package_paths: [\"packages\"], continuous_range_deg: (-90.0, 270.0)",
    ));
    let joint = world.arm().joints.last().unwrap();
    assert_eq!(joint.name, "yumi_joint_6_r");
    assert_eq!(
        (joint.lower, joint.upper),
        ((-90.0f64).to_radians(), 270.0f64.to_radians())
    );
}

/// The scenario check's message for the mesh URDF after `edit`.
fn refusal(edit: impl Fn(String) -> String) -> String {
    refusal_with(edit, &[])
}

/// [`refusal`] with extra files written beside the meshes.
fn refusal_with(edit: impl Fn(String) -> String, files: &[(&str, &[u8])]) -> String {
    refusal_in(edit, |collision| {
        for (name, bytes) in files {
            std::fs::write(collision.join(name), bytes).unwrap();
        }
    })
}

/// [`refusal`] after `prepare` has made what it wants in the meshes' folder.
fn refusal_in(edit: impl Fn(String) -> String, prepare: impl FnOnce(&Path)) -> String {
    let dir = tempfile::tempdir().unwrap();
    let urdf = mesh_yumi(dir.path());
    prepare(&dir.path().join("packages/yumi_meshes/collision"));
    let text = edit(std::fs::read_to_string(&urdf).unwrap());
    std::fs::write(&urdf, text).unwrap();
    let scenario = scenario_file(dir.path(), &urdf, "package_paths: [\"packages\"]");
    let output = common::command()
        .arg("check")
        .arg(&scenario)
        .env_remove("ROS_PACKAGE_PATH")
        .output()
        .unwrap();
    assert!(!output.status.success());
    let message = String::from_utf8_lossy(&output.stderr).to_string();
    assert!(message.contains("arm.ron: world.urdf: "), "{message}");
    assert!(message.contains("yumi_meshes.urdf: "), "{message}");
    message
}

#[test]
fn a_collada_mesh_is_refused_with_the_advice_to_convert_it() {
    let message = refusal(|t| t.replacen("cube.stl", "link.dae", 1));
    assert!(
        message.contains("link `yumi_body`: mesh `package://yumi_meshes/collision/link.dae` is a .dae file; collision meshes must be STL or OBJ (convert it"),
        "{message}"
    );
}

#[test]
fn a_missing_mesh_file_is_refused_naming_the_path_tried() {
    let message = refusal(|t| t.replacen("cube_ascii.stl", "gone.stl", 1));
    assert!(
        message.contains("mesh `packages/yumi_meshes/collision/gone.stl` not found (tried "),
        "{message}"
    );
    assert!(message.contains("read from the URDF's folder"), "{message}");
    assert_eq!(
        message.matches("gone.stl").count(),
        2,
        "the name and the path tried: {message}"
    );
}

#[test]
fn a_non_finite_or_zero_scale_is_refused() {
    for scale in ["nan 1 1", "1 0 1", "inf 1 1"] {
        let message = refusal(|t| {
            let start = t.find("scale=\"").unwrap() + "scale=\"".len();
            let end = start + t[start..].find('"').unwrap();
            format!("{}{scale}{}", &t[..start], &t[end..])
        });
        assert!(
            message.contains("link `yumi_body`: mesh scale"),
            "{message}"
        );
        assert!(
            message.contains("must be three finite, non-zero numbers"),
            "{message}"
        );
    }
}

#[test]
fn a_flat_mesh_is_refused_as_enclosing_no_volume() {
    let message = refusal(|t| {
        let start = t.find("scale=\"").unwrap() + "scale=\"".len();
        let end = start + t[start..].find('"').unwrap();
        // Scaled flat along z by a tiny factor: the hull has (almost) no volume.
        format!("{}1 1 1e-9{}", &t[..start], &t[end..])
    });
    assert!(message.contains("enclose no volume"), "{message}");
}

#[test]
fn an_unreadable_mesh_is_refused_with_the_readers_reason() {
    let message = refusal_with(
        |t| t.replacen("cube.stl\"", "broken.stl\"", 1),
        &[(
            "broken.stl",
            b"solid nothing\n  facet normal 0 0 0\n    outer loop\n",
        )],
    );
    assert!(
        message.contains("collision/broken.stl`: not a readable STL"),
        "{message}"
    );
    let message = refusal_with(
        |t| t.replacen("cube.obj\"", "broken.obj\"", 1),
        &[("broken.obj", b"v 1 2\nf 1 2 3 4 5\n")],
    );
    assert!(message.contains("collision/broken.obj`: "), "{message}");
}

#[test]
fn a_fifo_named_as_a_mesh_is_said_to_be_a_fifo_not_missing() {
    let message = refusal_in(
        |t| t.replacen("cube.stl\"", "pipe.stl\"", 1),
        |collision| {
            let made = std::process::Command::new("mkfifo")
                .arg(collision.join("pipe.stl"))
                .status()
                .unwrap();
            assert!(made.success());
        },
    );
    assert!(message.contains("not a regular file (a FIFO)"), "{message}");
    assert!(!message.contains("not found"), "{message}");
}

/// Runs `scenario` headless for `episodes` episodes into a temporary folder and returns,
/// per outcome space, how many episodes reached it.
fn reached_per_space(scenario: &Path, episodes: usize) -> Vec<usize> {
    let run = common::RunFolder::new();
    let out = &run.out;
    common::ok(
        run.run_command([
            scenario.to_str().unwrap(),
            "--episodes",
            &episodes.to_string(),
        ])
        .env_remove("ROS_PACKAGE_PATH")
        .output()
        .unwrap(),
    );
    let text = std::fs::read_to_string(out.join("episodes.csv")).unwrap();
    let mut lines = text.lines();
    let header: Vec<&str> = lines.next().unwrap().split(',').collect();
    let first = header.iter().position(|c| *c == "omega0").unwrap();
    let mut reached = vec![0; header.len() - first];
    for line in lines {
        // The goal and procedure columns hold no commas (points are space separated).
        let fields: Vec<&str> = line.split(',').collect();
        assert_eq!(fields.len(), header.len(), "{line}");
        for (count, field) in reached.iter_mut().zip(&fields[first..]) {
            *count += usize::from(!field.is_empty());
        }
    }
    reached
}

#[test]
fn a_seven_joint_arm_of_meshes_touches_and_moves_an_object_in_a_short_sgim_pb_run() {
    let dir = tempfile::tempdir().unwrap();
    let urdf = mesh_yumi(dir.path());
    // The same arm as the embedded YuMi, so the committed demonstrations serve it.
    let demos = Path::new(env!("CARGO_MANIFEST_DIR")).join("assets/demos");
    let scenario = scenario_file(
        dir.path(),
        &urdf,
        &format!(
            "package_paths: [\"packages\"], demos: Some({:?})",
            demos.display()
        ),
    );
    let reached = reached_per_space(&scenario, 300);
    assert!(reached[0] > 0, "omega0 reached: {reached:?}");
    assert!(reached[1] + reached[2] > 0, "an object moved: {reached:?}");
}

#[test]
fn the_six_joint_ur5_example_touches_and_moves_an_object_in_a_short_sgim_pb_run() {
    let scenario = Path::new(env!("CARGO_MANIFEST_DIR")).join("scenarios/ur5_example.ron");
    let reached = reached_per_space(&scenario, 300);
    assert!(reached[0] > 0, "omega0 reached: {reached:?}");
    assert!(reached[1] + reached[2] > 0, "an object moved: {reached:?}");
}

/// A UR5 scenario naming only its URDF, tip and start (issue 21, class 8), with `extra`
/// world fields.
fn ur5_scenario(dir: &std::path::Path, extra: &str) -> std::path::PathBuf {
    let root = env!("CARGO_MANIFEST_DIR");
    let path = dir.join("ur5.ron");
    std::fs::write(
        &path,
        format!(
            "(name: \"ur5_defaults\", algorithm: \"random-policy\", episodes: 50, world: Arm(urdf: Some(\"{root}/assets/ur5_example/ur5.urdf\"), package_paths: [\"{root}/assets\"], tip_link: \"tool0\", tip_offset: (0.0, 0.0, 0.10), start_posture_deg: [0.0, -90.0, 90.0, -90.0, -90.0, 0.0], table: (centre: (0.45, 0.10)){extra}))"
        ),
    )
    .unwrap();
    path
}

#[test]
fn an_own_urdf_starts_without_the_yumis_obstacles_and_check_says_what_is_on() {
    let dir = tempfile::tempdir().unwrap();
    // The example: a UR5 with the defaults was refused at its start posture by the
    // YuMi's left arm.
    let path = ur5_scenario(dir.path(), "");
    let output = common::sgim(&["check", path.to_str().unwrap()]);
    let text = String::from_utf8_lossy(&output.stdout);
    assert!(
        output.status.success(),
        "{}",
        String::from_utf8_lossy(&output.stderr)
    );
    assert!(
        text.contains("obstacles on: work surface at z = 0 m (the default for an arm of its own URDF); mirrored left arm off (the default for an arm of its own URDF); 0 boxes of the scenario"),
        "{text}"
    );
    let runs = common::RunFolder::new();
    common::ok(runs.run([path.to_str().unwrap()]));
    // A variant: the left arm asked for explicitly is still there (and refuses this start).
    let asked = ur5_scenario(dir.path(), ", left_arm: true");
    let output = common::sgim(&["check", asked.to_str().unwrap()]);
    assert!(!output.status.success());
    assert!(
        String::from_utf8_lossy(&output.stderr).contains("collides with the left arm"),
        "{}",
        String::from_utf8_lossy(&output.stderr)
    );
    // And the embedded YuMi keeps its own.
    let output = common::ok(common::sgim(&["check"]));
    assert!(
        String::from_utf8_lossy(&output.stdout).contains("mirrored left arm on"),
        "{}",
        String::from_utf8_lossy(&output.stdout)
    );
}
