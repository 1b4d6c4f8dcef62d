//! Random scenarios within the documented ranges (issue 21, class 5): whatever a scenario
//! the checks accept, a run of it reaches only finite outcomes, and its evaluations hold
//! no infinity (a space's error is NaN only where its benchmark has no point, as
//! documented, never the global one). Drawn: the table, its disks, the DMP's constants and
//! steps, the tip offset, the surface, up to three box obstacles and the start posture.
//! A scenario refused (by its checks, or by the world at the start posture) is fine for
//! the property, but the draws are made so that most run, and the test counts them.

use std::cell::RefCell;
use std::collections::BTreeMap;
use std::path::Path;

use proptest::prelude::*;
use proptest::test_runner::{Config, RngAlgorithm, TestRng, TestRunner};

use sgim::math::Vector3;
use sgim::session::{Scenario, Session, SessionStep, WorldSettings};
use sgim::world::collision::BoxObstacle;
use sgim::world::urdf::{EMBEDDED_YUMI_SOURCE, EMBEDDED_YUMI_URDF, arm_from_str};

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

/// A value across the whole of `magnitude` one time in five, else `usual`: for the
/// settings that, far out, refuse the start posture (a surface above the arm, a tool tip
/// a kilometre below it), so that most cases still run.
fn mostly(usual: impl Strategy<Value = f64>) -> impl Strategy<Value = f64> {
    prop_oneof![4 => usual, 1 => magnitude()]
}

/// A surface at or below the YuMi's feet (-0.10 m), down to -10^6 m.
fn below_the_feet() -> impl Strategy<Value = f64> {
    prop_oneof![
        -0.3..-0.1f64,
        (-6.0..6.0f64).prop_map(|e| -(10f64.powf(e).max(0.1))),
    ]
}

/// A radius small against most tables.
fn radius() -> impl Strategy<Value = f64> {
    (-6.0..-1.0f64).prop_map(|e| 10f64.powf(e))
}

/// The DMP's steps per primitive, 1 to 10,000 (log-uniform).
fn steps() -> impl Strategy<Value = usize> {
    (0.0..4.0f64).prop_map(|e| (10f64.powf(e).round() as usize).clamp(1, 10_000))
}

/// A box obstacle: anywhere within the range, of any size, or (one in three) near the
/// arm's workspace (in front of its base, above the YuMi's feet), where it may block a
/// movement, or touch the start posture and be refused.
fn obstacle() -> impl Strategy<Value = BoxObstacle> {
    // Sides up to 10^6 m one time in five, else at most a metre (a large box anywhere
    // near holds the arm).
    let side = prop_oneof![4 => (-6.0..0.0f64).prop_map(|e| 10f64.powf(e)), 1 => positive()];
    let anywhere = (
        proptest::collection::vec(magnitude(), 3),
        proptest::collection::vec(side, 3),
    );
    let near = (
        (0.2..0.7f64, -0.6..0.2f64, -0.1..0.4f64),
        proptest::collection::vec((-3.0..-1.0f64).prop_map(|e| 10f64.powf(e)), 3),
    )
        .prop_map(|((x, y, z), halves)| (vec![x, y, z], halves));
    prop_oneof![2 => anywhere, 1 => near].prop_map(|(centre, halves)| BoxObstacle {
        centre: Vector3::new(centre[0], centre[1], centre[2]),
        half_extents: Vector3::new(halves[0], halves[1], halves[2]),
    })
}

/// The start posture: quick's own (two cases in three), or drawn within the joints'
/// limits as shares of them (about two in five of those touch the torso or the left arm).
fn start_posture() -> impl Strategy<Value = Option<Vec<f64>>> {
    prop_oneof![
        2 => Just(None),
        1 => proptest::collection::vec(0.0..1.0f64, 7).prop_map(Some),
    ]
}

/// What one case draws.
#[derive(Clone, Debug)]
struct Draw {
    numbers: Vec<f64>,
    steps: usize,
    obstacles: Vec<BoxObstacle>,
    posture_shares: Option<Vec<f64>>,
}

fn draws() -> impl Strategy<Value = Draw> {
    (
        (
            proptest::collection::vec(magnitude(), 2),
            proptest::collection::vec(positive(), 2),
            radius(),
            proptest::collection::vec(-0.45..0.45f64, 4),
            proptest::collection::vec(positive(), 5),
            proptest::collection::vec(mostly(-0.2..0.2f64), 3),
            mostly(below_the_feet()),
        ),
        steps(),
        proptest::collection::vec(obstacle(), 0..=3),
        start_posture(),
    )
        .prop_map(
            |((place, sizes, radius, starts, dmp, tip, surface), steps, obstacles, posture)| Draw {
                numbers: [place, sizes, vec![radius], starts, dmp, tip, vec![surface]].concat(),
                steps,
                obstacles,
                posture_shares: posture,
            },
        )
}

/// The embedded YuMi's joint limits, degrees.
fn joint_limits() -> Vec<(f64, f64)> {
    let arm = arm_from_str(
        EMBEDDED_YUMI_URDF,
        EMBEDDED_YUMI_SOURCE,
        "yumi_link_7_r",
        Vector3::zeros(),
    )
    .unwrap();
    arm.joints
        .iter()
        .map(|j| (j.lower.to_degrees(), j.upper.to_degrees()))
        .collect()
}

/// The quick scenario with the drawn settings: text as a person would write it, so the
/// scenario's own checks apply.
fn scenario_text(draw: &Draw, limits: &[(f64, f64)]) -> Option<String> {
    let values = &draw.numbers;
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
    settings.dmp.steps = draw.steps;
    settings.tip_offset = [values[14], values[15], values[16]];
    settings.surface_z = Some(values[17]);
    settings.obstacles.clone_from(&draw.obstacles);
    if let Some(shares) = &draw.posture_shares {
        settings.start_posture_deg = shares
            .iter()
            .zip(limits)
            .map(|(share, (lower, upper))| lower + share * (upper - lower))
            .collect();
    }
    ron::Options::default()
        .with_default_extension(ron::extensions::Extensions::UNWRAP_VARIANT_NEWTYPES)
        .to_string(&scenario)
        .ok()
}

/// The episodes a case runs: 40 at quick's 100 steps a primitive and fewer, fewer for
/// longer primitives (2 at 10,000), so that a case costs about the same whatever its
/// steps.
fn budget(steps: usize) -> usize {
    (4_000 / steps).clamp(2, 40)
}

/// Runs one drawn scenario and checks its numbers: `Ok(Err(why))` when it is refused.
fn run_case(draw: &Draw, limits: &[(f64, f64)]) -> Result<Result<(), String>, TestCaseError> {
    let Some(text) = scenario_text(draw, limits) else {
        return Ok(Err("not written".to_string()));
    };
    let scenario = match Scenario::from_ron(&text, "drawn.ron", Path::new(".")) {
        Ok(scenario) => scenario,
        Err(error) => return Ok(Err(error.to_string())),
    };
    let mut session = match Session::new(scenario) {
        Ok(session) => session,
        Err(error) => return Ok(Err(error.to_string())),
    };
    session.set_budget(budget(draw.steps));
    while !matches!(
        session.step(),
        SessionStep::Finished | SessionStep::AwaitingOperator(_)
    ) {}
    for episode in session.learner().memory().episodes() {
        for point in episode.outcome.points.iter().flatten() {
            prop_assert!(point.iter().all(|v| v.is_finite()), "{draw:?}: {point:?}");
        }
    }
    for evaluation in session.evaluations() {
        prop_assert!(evaluation.global.is_finite(), "{draw:?}: {evaluation:?}");
        prop_assert!(
            evaluation.per_space.iter().all(|e| !e.is_infinite()),
            "{draw:?}: {evaluation:?}"
        );
    }
    Ok(Ok(()))
}

/// The kind of a refusal, for the tally: its message without numbers, up to its reason.
fn kind(message: &str) -> String {
    let mut kind = String::new();
    for c in message.chars().take_while(|c| !matches!(c, ';' | '(')) {
        if !(c.is_ascii_digit() || c == '.' || c == '-') {
            kind.push(c);
        } else if !kind.ends_with('#') {
            kind.push('#');
        }
    }
    kind.trim().to_string()
}

#[test]
fn an_accepted_scenario_runs_to_finite_outputs() {
    let limits = joint_limits();
    let cases = cases();
    let config = Config {
        cases,
        failure_persistence: None,
        ..Config::default()
    };
    let mut runner =
        TestRunner::new_with_rng(config, TestRng::from_seed(RngAlgorithm::ChaCha, &[21; 32]));
    let ran = RefCell::new(0u32);
    let refusals = RefCell::new(BTreeMap::<String, u32>::new());
    let result = runner.run(&draws(), |draw| {
        match run_case(&draw, &limits)? {
            Ok(()) => *ran.borrow_mut() += 1,
            Err(message) => *refusals.borrow_mut().entry(kind(&message)).or_default() += 1,
        }
        Ok(())
    });
    if let Err(failure) = result {
        panic!("{failure}");
    }
    let ran = ran.into_inner();
    eprintln!(
        "finite outputs: {ran} of {cases} cases ran; refused: {:#?}",
        refusals.borrow()
    );
    assert!(
        ran * 2 > cases,
        "only {ran} of {cases} cases ran; refused: {:?}",
        refusals.borrow()
    );
}
