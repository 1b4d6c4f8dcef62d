//! Broken URDFs and scenarios are refused with a message naming the file (as the caller gave
//! its path) and the problem: the joint or link, the line and column, or the range broken.
//! One test per fixture under `tests/fixtures/`.

use std::path::{Path, PathBuf};

use sgim::math::Vector3;
use sgim::session::{Scenario, ScenarioError};
use sgim::world::World;
use sgim::world::urdf::{arm_from_file, arm_from_str};
use sgim::world::urdf_error::UrdfError;

/// The YuMi tool tip offset (SPEC 1.1).
fn yumi_tip() -> Vector3 {
    Vector3::new(0.0, 0.0, 0.143)
}

/// A URDF fixture, relative to the package root (the test's working directory).
fn urdf_fixture(name: &str) -> PathBuf {
    Path::new("tests/fixtures/urdf").join(name)
}

/// A scenario fixture, relative to the package root.
fn scenario_fixture(name: &str) -> PathBuf {
    Path::new("tests/fixtures/scenarios").join(name)
}

/// Loads a URDF fixture with the YuMi tip link, expecting a refusal; returns it and its
/// message.
fn refused_urdf(name: &str) -> (UrdfError, String) {
    let path = urdf_fixture(name);
    let error = arm_from_file(&path, "yumi_link_7_r", yumi_tip())
        .expect_err(&format!("{} should be refused", path.display()));
    let message = error.to_string();
    let file = path.display().to_string();
    assert!(
        message.starts_with(&format!("{file}: ")),
        "the message should start with the file `{file}`: {message}"
    );
    (error, message)
}

/// Reads a scenario fixture, expecting the file itself to be refused.
fn refused_scenario(name: &str) -> (ScenarioError, String) {
    let path = scenario_fixture(name);
    let error =
        Scenario::from_file(&path).expect_err(&format!("{} should be refused", path.display()));
    let message = error.to_string();
    (error, message)
}

/// Reads a scenario fixture that parses, expecting building its world to fail.
fn unbuildable_scenario(name: &str) -> (ScenarioError, String) {
    let path = scenario_fixture(name);
    let scenario = Scenario::from_file(&path)
        .unwrap_or_else(|e| panic!("{} should parse: {e}", path.display()));
    let error = match scenario.build_yumi_world() {
        Ok(_) => panic!("{}: the world should not build", path.display()),
        Err(error) => error,
    };
    let message = error.to_string();
    (error, message)
}

fn assert_contains(message: &str, part: &str) {
    assert!(message.contains(part), "expected `{part}` in: {message}");
}

// ---- URDFs -------------------------------------------------------------------------------

#[test]
fn a_revolute_joint_without_limit_is_refused_naming_the_joint() {
    let (error, message) = refused_urdf("missing_limits.urdf");
    assert!(
        matches!(error, UrdfError::MissingLimits { .. }),
        "{error:?}"
    );
    assert_contains(&message, "joint `yumi_joint_4_r` lacks limits");
    assert_contains(&message, "<limit lower=");
}

#[test]
fn truncated_xml_is_refused_as_not_a_readable_urdf() {
    let (error, message) = refused_urdf("malformed.urdf");
    assert!(matches!(error, UrdfError::Malformed { .. }), "{error:?}");
    assert_contains(&message, "not a readable URDF");
}

#[test]
fn a_tip_link_not_connected_to_the_base_is_refused_as_a_broken_chain() {
    let (error, message) = refused_urdf("broken_chain.urdf");
    assert!(matches!(error, UrdfError::ChainBroken { .. }), "{error:?}");
    assert_contains(&message, "base link `yumi_body`");
    assert_contains(&message, "does not reach the tip link `yumi_link_7_r`");
}

#[test]
fn a_mesh_that_cannot_be_found_is_refused_naming_the_link_and_the_fix() {
    let (error, message) = refused_urdf("mesh_collision.urdf");
    assert!(matches!(error, UrdfError::MeshNotFound { .. }), "{error:?}");
    assert_contains(
        &message,
        "link `yumi_link_5_r`: mesh `package://yumi/meshes/link_5.stl` not found",
    );
    assert_contains(&message, "world.package_paths");
    assert_eq!(message.matches("not found").count(), 1, "{message}");
}

#[test]
fn a_continuous_joint_in_the_chain_gets_one_turn_of_range() {
    let path = urdf_fixture("continuous_joint.urdf");
    let arm = arm_from_file(&path, "yumi_link_7_r", yumi_tip()).expect("a continuous joint loads");
    let joint = arm
        .joints
        .iter()
        .find(|j| j.name == "yumi_joint_6_r")
        .expect("joint 6");
    assert_eq!(
        (joint.lower, joint.upper),
        (-std::f64::consts::PI, std::f64::consts::PI)
    );
}

#[test]
fn a_prismatic_joint_in_the_chain_is_refused_naming_the_joint() {
    let (error, message) = refused_urdf("prismatic_joint.urdf");
    assert!(
        matches!(error, UrdfError::UnsupportedJoint { .. }),
        "{error:?}"
    );
    assert_contains(&message, "joint `yumi_joint_6_r` is Prismatic");
    assert_contains(&message, "revolute, continuous and fixed joints only");
}

#[test]
fn a_missing_urdf_file_is_refused_naming_the_path() {
    let path = urdf_fixture("no_such_file.urdf");
    let error = arm_from_file(&path, "yumi_link_7_r", yumi_tip()).unwrap_err();
    assert!(matches!(error, UrdfError::Read { .. }), "{error:?}");
    let message = error.to_string();
    assert!(
        message.starts_with("tests/fixtures/urdf/no_such_file.urdf: cannot read the URDF"),
        "{message}"
    );
}

#[test]
fn a_valid_two_joint_arm_with_a_bare_base_loads() {
    let path = urdf_fixture("tiny_arm.urdf");
    let arm = arm_from_file(&path, "tool", Vector3::zeros()).expect("tiny_arm.urdf loads");
    assert_eq!(arm.source, path.display().to_string());
    assert_eq!(arm.dof(), 2);
    let names: Vec<&str> = arm.joints.iter().map(|j| j.name.as_str()).collect();
    assert_eq!(names, ["shoulder", "elbow"]);
    assert_eq!((arm.joints[0].lower, arm.joints[0].upper), (-1.5, 1.5));
    assert_eq!((arm.joints[1].lower, arm.joints[1].upper), (-2.0, 2.0));
    assert_eq!(arm.tip_link, "tool");
    assert!(
        arm.base_shapes.is_empty(),
        "the base has no collision shape"
    );
    let links: Vec<(&str, usize)> = arm
        .link_shapes
        .iter()
        .map(|s| (s.link.as_str(), s.frame))
        .collect();
    assert_eq!(links, [("upper", 1), ("fore", 2), ("tool", 2)]);
    // The tool link hangs 0.15 m off the elbow frame by a fixed joint.
    let tip = arm.tip_in_last_frame;
    assert!(
        (tip - sgim::math::Point3::new(0.15, 0.0, 0.0)).norm() < 1e-12,
        "{tip}"
    );
}

#[test]
fn a_tiny_arm_scenario_builds_a_world_with_four_primitive_parameters() {
    // The tiny arm reaches out 0.35 m at height 0.3 m at posture (0, 0).
    let text = r#"(
        name: "tiny",
        world: Yumi(
            urdf: Some("tiny_arm.urdf"),
            tip_link: "tool",
            tip_offset: (0.0, 0.0, 0.0),
            start_posture_deg: [0.0, 0.0],
        ),
    )"#;
    let scenario = Scenario::from_ron(text, "tiny.ron", Path::new("tests/fixtures/urdf"))
        .expect("the tiny scenario parses");
    let world = scenario.build_yumi_world().expect("the tiny world builds");
    assert_eq!(world.primitive_dims(), 4);
    assert_eq!(world.spaces().len(), 5);
}

#[test]
fn an_unknown_tip_link_in_a_urdf_is_refused_listing_the_links() {
    let path = urdf_fixture("tiny_arm.urdf");
    let error = arm_from_file(&path, "hand", Vector3::zeros()).unwrap_err();
    let message = error.to_string();
    assert!(
        matches!(error, UrdfError::MissingTipLink { .. }),
        "{error:?}"
    );
    assert!(
        message.starts_with("tests/fixtures/urdf/tiny_arm.urdf: no link named `hand`"),
        "{message}"
    );
    assert_contains(&message, "links are: base, upper, fore, tool");
}

#[test]
fn urdf_text_errors_name_the_file_given_to_arm_from_str() {
    let error = arm_from_str("<robot", "inline.urdf", "tool", Vector3::zeros()).unwrap_err();
    let message = error.to_string();
    assert!(
        message.starts_with("inline.urdf: not a readable URDF"),
        "{message}"
    );
}

// ---- Scenarios that do not parse -----------------------------------------------------------

#[test]
fn a_misspelt_field_is_refused_with_its_line_column_and_name() {
    let (error, message) = refused_scenario("unknown_field.ron");
    assert!(
        matches!(error, ScenarioError::Parse { line: 4, .. }),
        "{error:?}"
    );
    assert!(
        message.starts_with("tests/fixtures/scenarios/unknown_field.ron:4:17: "),
        "{message}"
    );
    assert_contains(&message, "Unexpected field named `tabel`");
}

#[test]
fn a_negative_table_width_is_refused_as_out_of_range_at_its_line() {
    let (error, message) = refused_scenario("negative_width.ron");
    assert!(
        matches!(error, ScenarioError::Parse { line: 6, .. }),
        "{error:?}"
    );
    assert!(
        message.starts_with("tests/fixtures/scenarios/negative_width.ron:6:20: "),
        "{message}"
    );
    assert_contains(&message, "-0.5 is out of range");
}

#[test]
fn an_object_starting_off_the_table_is_refused_naming_the_field_and_its_position() {
    let (error, message) = refused_scenario("object_off_table.ron");
    assert!(matches!(error, ScenarioError::Invalid { .. }), "{error:?}");
    assert!(
        message.starts_with(
            "tests/fixtures/scenarios/object_off_table.ron:6:13: world.table.object_starts"
        ),
        "{message}"
    );
    assert_contains(&message, "object_starts[0] = (0.5, 0) lies off the table");
}

#[test]
fn a_missing_paren_is_refused_at_the_end_of_the_file_with_its_line_and_column() {
    let (error, message) = refused_scenario("syntax_error.ron");
    // Three parens open and two close: after line 8's `)` (which closes `Yumi(`), the
    // reader is still inside the scenario's outer paren and finds the end of the file.
    assert!(
        matches!(
            error,
            ScenarioError::Parse {
                line: 8,
                column: 2,
                ..
            }
        ),
        "{error:?}"
    );
    assert!(
        message.starts_with("tests/fixtures/scenarios/syntax_error.ron:8:2: "),
        "{message}"
    );
}

#[test]
fn zero_dmp_steps_are_refused_as_out_of_range_at_their_line() {
    let (error, message) = refused_scenario("zero_steps.ron");
    assert!(
        matches!(error, ScenarioError::Parse { line: 6, .. }),
        "{error:?}"
    );
    assert!(
        message.starts_with("tests/fixtures/scenarios/zero_steps.ron:6:20: "),
        "{message}"
    );
    assert_contains(
        &message,
        ": 0 is out of range: expected between 1 and 10000 steps",
    );
}

#[test]
fn an_inverse_model_of_zero_nearest_entries_is_refused_at_its_line() {
    let (error, message) = refused_scenario("inverse_k_zero.ron");
    assert!(matches!(error, ScenarioError::Invalid { .. }), "{error:?}");
    assert!(
        message
            .starts_with("tests/fixtures/scenarios/inverse_k_zero.ron:5:26: learner.inverse.k: "),
        "{message}"
    );
    assert_contains(&message, "Nearest(k: 0) is out of range");
    assert_contains(&message, "Nearest(k: 10) or WholeMemory (the default)");
}

#[test]
fn a_missing_scenario_file_is_refused_naming_the_path() {
    let (error, message) = refused_scenario("no_such_scenario.ron");
    assert!(matches!(error, ScenarioError::Read { .. }), "{error:?}");
    assert!(
        message
            .starts_with("tests/fixtures/scenarios/no_such_scenario.ron: cannot read the scenario"),
        "{message}"
    );
}

// ---- Scenarios that parse but do not build -----------------------------------------------

#[test]
fn a_scenario_naming_a_missing_urdf_is_refused_with_the_resolved_path() {
    let (error, message) = unbuildable_scenario("missing_urdf.ron");
    assert!(
        matches!(&error, ScenarioError::Urdf { source, .. } if matches!(**source, UrdfError::Read { .. })),
        "{error:?}"
    );
    // The relative path is taken from the scenario's folder.
    assert!(
        message.starts_with(
            "tests/fixtures/scenarios/missing_urdf.ron: world.urdf: \
             tests/fixtures/scenarios/does_not_exist.urdf: cannot read the URDF"
        ),
        "{message}"
    );
}

#[test]
fn a_scenario_urdf_path_resolves_against_the_scenario_folder() {
    let (error, message) = unbuildable_scenario("urdf_missing_limits.ron");
    assert!(
        matches!(&error, ScenarioError::Urdf { source, .. } if matches!(**source, UrdfError::MissingLimits { .. })),
        "{error:?}"
    );
    assert!(
        message.starts_with(
            "tests/fixtures/scenarios/urdf_missing_limits.ron: world.urdf: \
             tests/fixtures/scenarios/../urdf/missing_limits.urdf: "
        ),
        "{message}"
    );
    assert_contains(&message, "joint `yumi_joint_4_r` lacks limits");
}

#[test]
fn an_unknown_tip_link_is_refused_naming_it_and_the_embedded_urdf() {
    let (error, message) = unbuildable_scenario("bad_tip_link.ron");
    assert!(
        matches!(&error, ScenarioError::Urdf { source, .. } if matches!(**source, UrdfError::MissingTipLink { .. })),
        "{error:?}"
    );
    assert!(
        message.starts_with(
            "tests/fixtures/scenarios/bad_tip_link.ron: world.urdf: \
             embedded:assets/yumi_right_arm.urdf: no link named `no_such_link`"
        ),
        "{message}"
    );
    assert_contains(&message, "yumi_link_7_r");
}

#[test]
fn a_start_angle_outside_its_limits_is_refused_naming_the_joint_and_limits() {
    let (error, message) = unbuildable_scenario("start_posture_out_of_limits.ron");
    assert!(matches!(error, ScenarioError::World { .. }), "{error:?}");
    assert_contains(&message, "yumi_joint_2_r = -150.00 degrees");
    assert_contains(&message, "outside its limits [-143.50, 43.50] degrees");
}

#[test]
fn a_start_posture_of_the_wrong_length_is_refused_with_both_counts() {
    let (error, message) = unbuildable_scenario("start_posture_wrong_length.ron");
    assert!(matches!(error, ScenarioError::World { .. }), "{error:?}");
    assert_contains(&message, "start_posture_deg has 6 angles");
    assert_contains(&message, "embedded:assets/yumi_right_arm.urdf");
    assert_contains(&message, "has 7 joints");
}

#[test]
fn an_obstacle_around_the_start_hand_is_refused_as_a_start_collision() {
    let (error, message) = unbuildable_scenario("colliding_obstacle.ron");
    assert!(matches!(error, ScenarioError::World { .. }), "{error:?}");
    assert_contains(&message, "start_posture_deg: link ");
    assert_contains(&message, "collides with the obstacle 1");
    assert_contains(&message, "every policy would be cancelled");
}

#[test]
fn errors_found_building_the_world_name_the_scenario_file() {
    for name in [
        "bad_tip_link.ron",
        "start_posture_out_of_limits.ron",
        "start_posture_wrong_length.ron",
        "colliding_obstacle.ron",
    ] {
        let (_, message) = unbuildable_scenario(name);
        let file = scenario_fixture(name).display().to_string();
        assert_contains(&message, &file);
    }
}
