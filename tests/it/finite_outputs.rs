//! Random scenarios within the documented ranges (issue 21, class 5): whatever a scenario
//! the checks accept, a run of it reaches only finite outcomes, and its evaluations hold
//! no infinity (a space's error is NaN only where its benchmark has no point, as
//! documented, never the global one).

use std::path::Path;

use proptest::prelude::*;

use sgim::session::{Scenario, Session, SessionStep, WorldSettings};

/// Cases in `cargo test` (`SGIM_PROPERTY_CASES` for a longer run).
fn cases() -> u32 {
    std::env::var("SGIM_PROPERTY_CASES")
        .ok()
        .and_then(|c| c.parse().ok())
        .unwrap_or(96)
}

fn magnitude() -> impl Strategy<Value = f64> {
    prop_oneof![
        -2.0..2.0f64,
        (-6.0..6.0f64).prop_map(|e| 10f64.powf(e)),
        (-6.0..6.0f64).prop_map(|e| -(10f64.powf(e))),
    ]
}

fn positive() -> impl Strategy<Value = f64> {
    prop_oneof![0.01..2.0f64, (-6.0..6.0f64).prop_map(|e| 10f64.powf(e))]
}

/// A radius small against most tables.
fn radius() -> impl Strategy<Value = f64> {
    (-6.0..-1.0f64).prop_map(|e| 10f64.powf(e))
}

/// The quick scenario with its table, objects and DMP constants drawn: text as a person
/// would write it, so the scenario's own checks apply.
fn scenario_text(values: &[f64]) -> Option<String> {
    let mut scenario = Scenario::from_file(Path::new(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/scenarios/quick.ron"
    )))
    .unwrap();
    let WorldSettings::Arm(settings) = &mut scenario.world else {
        return None;
    };
    settings.table.centre = [values[0], values[1]];
    settings.table.width = values[2];
    settings.table.depth = values[3];
    settings.table.object_radius = values[4];
    // The starts as shares of the table (a start off the table is refused, and would leave
    // nothing to test).
    let (width, depth) = (values[2], values[3]);
    settings.table.object_starts = [
        [values[5] * width, values[6] * depth],
        [values[7] * width, values[8] * depth],
    ];
    settings.dmp.stiffness = values[9];
    settings.dmp.damping = values[10];
    settings.dmp.tau = values[11];
    settings.dmp.dt = values[12];
    settings.dmp.alpha_s = values[13];
    settings.tip_offset = [values[14], values[15], values[16]];
    settings.surface_z = Some(values[17]);
    ron::Options::default()
        .with_default_extension(ron::extensions::Extensions::UNWRAP_VARIANT_NEWTYPES)
        .to_string(&scenario)
        .ok()
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(cases()))]

    #[test]
    fn an_accepted_scenario_runs_to_finite_outputs(
        place in proptest::collection::vec(magnitude(), 2),
        sizes in proptest::collection::vec(positive(), 2),
        radius in radius(),
        starts in proptest::collection::vec(-0.45..0.45f64, 4),
        dmp in proptest::collection::vec(positive(), 5),
        tip in proptest::collection::vec(magnitude(), 3),
        surface in magnitude(),
    ) {
        let values: Vec<f64> = [place, sizes, vec![radius], starts, dmp, tip, vec![surface]].concat();
        let Some(text) = scenario_text(&values) else {
            return Ok(());
        };
        // Refused by the checks (or the world) is fine: the property is about the others.
        let scenario = match Scenario::from_ron(&text, "drawn.ron", Path::new(".")) {
            Ok(scenario) => scenario,
            Err(_) => return Ok(()),
        };
        let mut session = match Session::new(scenario) {
            Ok(session) => session,
            Err(_) => return Ok(()),
        };
        session.set_budget(40);
        while !matches!(session.step(), SessionStep::Finished | SessionStep::AwaitingOperator(_)) {}
        for episode in session.learner().memory().episodes() {
            for point in episode.outcome.points.iter().flatten() {
                prop_assert!(point.iter().all(|v| v.is_finite()), "{values:?}: {point:?}");
            }
        }
        for evaluation in session.evaluations() {
            prop_assert!(evaluation.global.is_finite(), "{values:?}: {evaluation:?}");
            prop_assert!(
                evaluation.per_space.iter().all(|e| !e.is_infinite()),
                "{values:?}: {evaluation:?}"
            );
        }
    }
}
