//! Numbers that pass validation must not break later (issue 21, class 5), through the
//! binary: a physical quantity beyond 10^6 in magnitude (a table width, a joint limit in
//! the URDF, an obstacle, a DMP constant) is refused when the scenario or the URDF is
//! read, naming the field, instead of panicking or writing `inf` into the outputs.

use crate::common;

use common::sgim;

use sgim::world::urdf::EMBEDDED_YUMI_URDF;

fn stderr(output: &std::process::Output) -> String {
    String::from_utf8_lossy(&output.stderr).into_owned()
}

#[test]
fn a_huge_physical_quantity_in_a_scenario_is_refused_naming_its_field() {
    let dir = tempfile::tempdir().unwrap();
    for (world, field) in [
        // The example: a table 10^155 wide ran and wrote `inf` into eval.csv.
        (
            "table: (width: 1e155)",
            "1e155 is out of range: expected a number greater than 0 and at most 1000000",
        ),
        (
            "surface_z: -2e6",
            "-2000000 is out of range: expected a number between -1000000 and 1000000",
        ),
        (
            "obstacles: [(centre: (1e300, 0.0, 0.0), half_extents: (0.1, 0.1, 0.1))]",
            "out of range: expected three numbers between -1000000 and 1000000",
        ),
        (
            "dmp: (stiffness: 1e300)",
            "out of range: expected a number greater than 0 and at most 1000000",
        ),
        (
            "start_posture_deg: [0.0, -130.0, -135.0, 30.0, 0.0, 40.0, 1e9]",
            "out of range: expected numbers between -1000000 and 1000000",
        ),
    ] {
        let path = dir.path().join("huge.ron");
        std::fs::write(&path, format!("(world: Arm({world}))")).unwrap();
        let output = sgim(&["check", path.to_str().unwrap()]);
        assert!(!output.status.success(), "{world}");
        let message = stderr(&output);
        assert!(
            message.starts_with(&format!("sgim: {}:", path.display())) && message.contains(field),
            "{world}: {message}"
        );
        assert!(!message.contains("panicked"), "{message}");
    }
}

#[test]
fn joint_limits_of_plus_or_minus_1e308_in_a_urdf_are_refused_naming_the_joint() {
    // The example: limits of +-1.7e308 panicked in collision_pairs.rs (NonFinite).
    let message = check_edited_urdf(|text| {
        text.replacen("lower=\"-2.94", "lower=\"-1.7e308", 1)
            .replacen("upper=\"2.94", "upper=\"1.7e308", 1)
    });
    assert!(
        message.contains("joint `yumi_joint_1_r` lacks limits (lower -")
            && message.contains("both between -1000000 and 1000000 rad"),
        "{message}"
    );
    assert!(!message.contains("panicked"), "{message}");
}

/// `sgim check` of a scenario whose own URDF is the embedded YuMi's edited by `edit`; its
/// standard error.
fn check_edited_urdf(edit: impl Fn(&str) -> String) -> String {
    let dir = tempfile::tempdir().unwrap();
    let urdf = edit(EMBEDDED_YUMI_URDF);
    assert_ne!(urdf, EMBEDDED_YUMI_URDF, "the edit found its place");
    let path = dir.path().join("arm.urdf");
    std::fs::write(&path, urdf).unwrap();
    let scenario = dir.path().join("arm.ron");
    std::fs::write(
        &scenario,
        format!(
            "(world: Arm(urdf: Some({:?}), surface_z: -0.10, left_arm: true))",
            path.display()
        ),
    )
    .unwrap();
    let output = sgim(&["check", scenario.to_str().unwrap()]);
    assert!(!output.status.success());
    stderr(&output)
}

#[test]
fn a_link_named_twice_or_with_two_parent_joints_is_refused_naming_both() {
    // Two links named alike (issue 21, "also"): refused, naming the link.
    let message = check_edited_urdf(|text| {
        text.replacen(
            "<link name=\"yumi_link_3_r\">",
            "<link name=\"yumi_link_2_r\">",
            1,
        )
    });
    assert!(
        message
            .contains("link `yumi_link_2_r`: is named twice; every link needs a name of its own"),
        "{message}"
    );
    // A link that is the child of two joints: refused, naming both joints.
    let message = check_edited_urdf(|text| {
        text.replacen(
            "<parent link=\"yumi_link_2_r\"/><child link=\"yumi_link_3_r\"/>",
            "<parent link=\"yumi_link_2_r\"/><child link=\"yumi_link_2_r\"/>",
            1,
        )
    });
    assert!(
        message.contains("link `yumi_link_2_r`: is the child of two joints, `yumi_joint_2_r` and `yumi_joint_7_r`; a link has one parent"),
        "{message}"
    );
}
