//! Tests of `scenario.rs`.

use std::path::PathBuf;

use super::*;

/// The defaults in code as the embedded scenario writes them out (the surface and the
/// left arm, optional so that an own URDF gets its own defaults, written as the
/// YuMi's).
fn written_defaults() -> WorldSettings {
    WorldSettings::Arm(Box::new(YumiSettings {
        surface_z: Some(crate::session::yumi_settings::DEFAULT_SURFACE_Z),
        left_arm: Some(true),
        ..YumiSettings::default()
    }))
}

#[test]
fn the_embedded_default_is_the_specified_world() {
    let scenario = Scenario::embedded_default();
    assert_eq!(scenario.world, written_defaults());
    assert_eq!(scenario.name, "yumi_sgim_pb");
    let WorldSettings::Arm(settings) = &scenario.world else {
        panic!("a YuMi world");
    };
    let defaults = YumiSettings::default();
    assert_eq!(
        (settings.surface_height(), settings.mirrored_arm()),
        (defaults.surface_height(), defaults.mirrored_arm())
    );
}

#[test]
fn a_patch_changes_only_what_it_names() {
    let text = "(name: \"small\", world: Yumi(table: (width: 0.5)))";
    let scenario = Scenario::from_ron(text, "patch.ron", Path::new(".")).unwrap();
    let WorldSettings::Arm(settings) = scenario.world else {
        panic!("a YuMi world");
    };
    assert_eq!(settings.table.width, 0.5);
    assert_eq!(settings.table.depth, 0.4);
    assert_eq!(
        settings.start_posture_deg,
        YumiSettings::default().start_posture_deg
    );
}

#[test]
fn an_unknown_field_is_refused_with_its_line_and_column() {
    let text = "(\n  name: \"x\",\n  world: Yumi(tabel: (width: 0.5)),\n)";
    let error = Scenario::from_ron(text, "bad.ron", Path::new(".")).unwrap_err();
    let message = error.to_string();
    assert!(message.starts_with("bad.ron:3:"), "{message}");
    assert!(message.contains("tabel"), "{message}");
}

#[test]
fn a_negative_width_is_refused_with_its_position() {
    let text = "(world: Yumi(table: (width: -0.5)))";
    let message = Scenario::from_ron(text, "neg.ron", Path::new("."))
        .unwrap_err()
        .to_string();
    assert!(message.starts_with("neg.ron:1:"), "{message}");
    assert!(message.contains("-0.5 is out of range"), "{message}");
}

#[test]
fn an_object_off_the_table_is_refused_naming_the_field_and_its_line() {
    let text =
        "(\n world: Yumi(\n  table: (\n   object_starts: ((0.5, 0.0), (0.12, 0.0)),\n  ),\n ),\n)";
    let message = Scenario::from_ron(text, "off.ron", Path::new("."))
        .unwrap_err()
        .to_string();
    assert!(
        message.starts_with("off.ron:4:4: world.table.object_starts"),
        "{message}"
    );
    assert!(message.contains("(0.5, 0) lies off the table"), "{message}");
}

#[test]
fn the_inverse_rule_defaults_to_the_whole_memory_and_reads_both_values() {
    use crate::learner::InverseRule;
    let read = |text: &str| Scenario::from_ron(text, "rule.ron", Path::new(".")).unwrap();
    assert_eq!(read("()").learner.inverse, InverseRule::WholeMemory);
    assert_eq!(
        Scenario::embedded_default().learner.inverse,
        InverseRule::WholeMemory
    );
    assert_eq!(
        read("(learner: (inverse: Nearest(k: 10)))").learner.inverse,
        InverseRule::Nearest { k: 10 }
    );
    let whole = read("(learner: (inverse: WholeMemory))");
    assert_eq!(whole.learner.inverse, InverseRule::WholeMemory);
    let three = read("(learner: (inverse: Nearest(k: 3)))");
    assert_eq!(three.learner.inverse, InverseRule::Nearest { k: 3 });
    assert_eq!(
        three.learner.max_random_primitives, 4,
        "the rest stays default"
    );
}

#[test]
fn an_unknown_inverse_rule_is_refused_with_its_position() {
    let text = "(\n  learner: (\n    inverse: Closest,\n  ),\n)";
    let message = Scenario::from_ron(text, "rule.ron", Path::new("."))
        .unwrap_err()
        .to_string();
    assert!(message.starts_with("rule.ron:3:"), "{message}");
    assert!(message.contains("Closest"), "{message}");
    let text = "(learner: (inverse: Nearest(k: 3, far: 2)))";
    let message = Scenario::from_ron(text, "rule.ron", Path::new("."))
        .unwrap_err()
        .to_string();
    assert!(message.starts_with("rule.ron:1:"), "{message}");
    assert!(message.contains("far"), "{message}");
}

#[test]
fn relative_urdf_and_demos_paths_are_taken_from_the_scenarios_folder() {
    let text = "(world: Yumi(urdf: Some(\"arm.urdf\"), demos: Some(\"demos\")))";
    let scenario = Scenario::from_ron(text, "s.ron", Path::new("lab/arm")).unwrap();
    let WorldSettings::Arm(settings) = scenario.world else {
        panic!("a YuMi world");
    };
    assert_eq!(settings.urdf, Some(PathBuf::from("lab/arm/arm.urdf")));
    assert_eq!(settings.demos, Some(PathBuf::from("lab/arm/demos")));
    let absolute = "(world: Yumi(demos: Some(\"/data/demos\")))";
    let scenario = Scenario::from_ron(absolute, "s.ron", Path::new("lab")).unwrap();
    let WorldSettings::Arm(settings) = scenario.world else {
        panic!("a YuMi world");
    };
    assert_eq!(settings.demos, Some(PathBuf::from("/data/demos")));
    assert_eq!(Scenario::embedded_default().world, written_defaults());
}

#[test]
fn an_episode_count_above_the_bound_is_refused_with_its_position() {
    use crate::range::MAX_EPISODES;
    let read = |text: &str| Scenario::from_ron(text, "runs.ron", Path::new("."));
    assert_eq!(read("(episodes: 0)").unwrap().episodes, 0);
    let most = format!("(episodes: {MAX_EPISODES})");
    assert_eq!(read(&most).unwrap().episodes, MAX_EPISODES);
    let message = read(&format!("(episodes: {})", MAX_EPISODES + 1))
        .unwrap_err()
        .to_string();
    assert!(message.starts_with("runs.ron:1:"), "{message}");
    assert!(
        message.contains("100000001 is out of range: expected at most 100000000 episodes"),
        "{message}"
    );
}

#[test]
fn locate_follows_the_dotted_path() {
    let text = "(centre: 1, world: Yumi(table: (centre: (0.3, 0.1))))";
    assert_eq!(locate(text, "world.table.centre"), Some((1, 33)));
    assert_eq!(locate(text, "world.dmp"), None);
}
