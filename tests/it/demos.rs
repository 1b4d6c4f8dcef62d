//! The committed demonstration sets of the policy teachers (`assets/demos/`, SPEC 2.4):
//! their sizes, that every demonstration still reaches exactly the outcome it records, and
//! that its touches pick and place as its teacher means. Also the generation itself on one
//! demonstration: accurate and deterministic.

use crate::common;

use common::distance;

use std::path::PathBuf;

use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;
use sgim::math::Real;
use sgim::session::Scenario;
use sgim::teacher::DemoSet;
use sgim::teacher::demo_generation::{
    Aim, GenerationReport, POLICY_TEACHERS, demo_policy, write_demo_sets,
};
use sgim::world::table_state::TouchEffect;
use sgim::world::trace::ExecutionTrace;
use sgim::world::yumi_world::YUMI_SPACE_NAMES;
use sgim::world::{World, YumiWorld};

fn world() -> YumiWorld {
    Scenario::embedded_default().build_yumi_world().unwrap()
}

fn demo_folder() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("assets/demos")
}

fn load(file: &str) -> DemoSet {
    let path = demo_folder().join(file);
    let text = std::fs::read_to_string(&path)
        .unwrap_or_else(|e| panic!("cannot read {}: {e}", path.display()));
    ron::from_str(&text).unwrap_or_else(|e| panic!("{}: {e}", path.display()))
}

/// Teacher, file, spaces, demonstrations and primitives per demonstration.
const EXPECTED: [(&str, &str, &[&str], usize, usize); 4] = [
    ("PolicyTeacher0", "policy_teacher_0.ron", &["omega0"], 11, 1),
    ("PolicyTeacher1", "policy_teacher_1.ron", &["omega1"], 10, 2),
    ("PolicyTeacher2", "policy_teacher_2.ron", &["omega2"], 8, 2),
    (
        "PolicyTeacher34",
        "policy_teacher_34.ron",
        &["omega3", "omega4"],
        73,
        4,
    ),
];

/// The touch effects each teacher's demonstrations make, in order.
fn expected_effects(teacher: &str) -> Vec<TouchEffect> {
    use TouchEffect::*;
    match teacher {
        "PolicyTeacher0" => vec![Touched],
        "PolicyTeacher1" => vec![Picked(0), Placed(0)],
        "PolicyTeacher2" => vec![Picked(1), Placed(1)],
        _ => vec![Picked(0), Placed(0), Picked(1), Placed(1)],
    }
}

#[test]
fn the_generation_writes_the_files_the_tests_read() {
    for ((name, file, spaces, count), expected) in POLICY_TEACHERS.iter().zip(EXPECTED) {
        assert_eq!(
            (*name, *file, *spaces, *count),
            (expected.0, expected.1, expected.2, expected.3)
        );
    }
}

#[test]
fn every_set_has_its_teacher_spaces_and_sizes() {
    for (teacher, file, spaces, count, primitives) in EXPECTED {
        let set = load(file);
        assert_eq!(set.teacher, teacher, "{file}");
        assert_eq!(set.spaces, spaces, "{file}");
        assert_eq!(set.demos.len(), count, "{file}");
        for (index, demo) in set.demos.iter().enumerate() {
            assert_eq!(demo.policy.len(), primitives, "{file} demo {index}");
            assert_eq!(demo.policy.width(), 14);
            assert_eq!(demo.outcome.len(), YUMI_SPACE_NAMES.len());
        }
    }
}

#[test]
fn every_demonstration_reaches_exactly_its_recorded_outcome_and_its_spaces() {
    let world = world();
    for (teacher, file, spaces, _, _) in EXPECTED {
        let set = load(file);
        let wanted: Vec<usize> = spaces
            .iter()
            .map(|s| YUMI_SPACE_NAMES.iter().position(|n| n == s).unwrap())
            .collect();
        for (index, demo) in set.demos.iter().enumerate() {
            let outcome = world.execute(&demo.policy);
            assert_eq!(outcome.cancelled, None, "{teacher} demo {index}");
            assert!(
                outcome.points == demo.outcome,
                "{teacher} demo {index}: outcome changed"
            );
            for &space in &wanted {
                assert!(
                    demo.outcome[space].is_some(),
                    "{teacher} demo {index} misses {}",
                    YUMI_SPACE_NAMES[space]
                );
            }
        }
    }
}

#[test]
fn every_primitive_touches_the_table_and_picks_and_places_in_order() {
    let world = world();
    for (teacher, file, _, _, _) in EXPECTED {
        let expected = expected_effects(teacher);
        for (index, demo) in load(file).demos.iter().enumerate() {
            let (_, trace) = world.execute_traced(&demo.policy, ExecutionTrace::default());
            let effects: Vec<Option<TouchEffect>> = trace
                .primitives
                .iter()
                .map(|p| p.touch.as_ref().and_then(|t| t.effect))
                .collect();
            let expected: Vec<Option<TouchEffect>> = expected.iter().copied().map(Some).collect();
            assert_eq!(effects, expected, "{teacher} demo {index}");
        }
    }
}

#[test]
fn the_single_touches_are_spread_over_the_table() {
    let set = load("policy_teacher_0.ron");
    let points: Vec<&Vec<Real>> = set
        .demos
        .iter()
        .map(|d| d.outcome[0].as_ref().unwrap())
        .collect();
    for (i, a) in points.iter().enumerate() {
        for b in &points[i + 1..] {
            // Candidates are kept by their mimicry margin first, so two may come from the
            // spares near the centre; none coincide.
            assert!(distance(a, b) > 0.06, "{a:?} and {b:?} are close");
        }
    }
    let spread = |k: usize| {
        let values = points.iter().map(|p| p[k]);
        values.clone().fold(Real::MIN, Real::max) - values.fold(Real::MAX, Real::min)
    };
    assert!(
        spread(0) > 0.4 && spread(1) > 0.2,
        "x {} y {}",
        spread(0),
        spread(1)
    );
}

#[test]
fn the_sounds_of_policy_teacher_34_cover_each_dimension() {
    let set = load("policy_teacher_34.ron");
    let sounds: Vec<&Vec<Real>> = set
        .demos
        .iter()
        .map(|d| d.outcome[4].as_ref().unwrap())
        .collect();
    // Bounds of omega4: f and l in [-1, 1], b in [0.05, 1].
    for (k, least) in [(0, 1.2), (1, 1.2), (2, 0.8)] {
        let values = sounds.iter().map(|s| s[k]);
        let span = values.clone().fold(Real::MIN, Real::max) - values.fold(Real::MAX, Real::min);
        assert!(span > least, "sound dimension {k} spans only {span}");
    }
}

#[test]
fn a_pick_and_place_is_generated_accurately_and_deterministically() {
    let world = world();
    let aims = [Aim::pick([0.12, 0.0]), Aim::touch([0.2, 0.12])];
    let build = || {
        let mut rng = ChaCha8Rng::seed_from_u64(7);
        let mut report = GenerationReport::default();
        let policy = demo_policy(
            &world,
            &aims,
            &mut rng,
            &mut report,
            &mut Default::default(),
        )
        .expect("generated");
        (policy, report)
    };
    let (policy, report) = build();
    assert_eq!(policy.len(), 2);
    let outcome = world.execute(&policy);
    let placed = outcome.point(2).expect("object 2 moved");
    assert!(
        distance(placed, &aims[1].target) <= aims[1].tolerance,
        "placed at {placed:?}"
    );
    assert_eq!(report.pick_errors.len(), 1);
    assert_eq!(report.touch_errors.len(), 1);
    assert_eq!(build().0, policy, "the same seed gives the same policy");
}

#[test]
fn written_sets_read_back_equal() {
    let folder = tempfile::tempdir().unwrap();
    let sets: Vec<DemoSet> = EXPECTED.iter().map(|e| load(e.1)).collect();
    write_demo_sets(&sets, folder.path()).unwrap();
    for (set, expected) in sets.iter().zip(EXPECTED) {
        let text = std::fs::read_to_string(folder.path().join(expected.1)).unwrap();
        let back: DemoSet = ron::from_str(&text).unwrap();
        assert!(back == *set, "{} changed through RON", expected.1);
    }
}

#[test]
fn a_policy_teacher_one_demo_then_a_policy_teacher_two_demo_moves_both_objects() {
    // Learned skills compose (SPEC 1.3): each demo starts from the start posture and each
    // tap brings the arm back to where its primitive started, so the second demo runs as
    // it was learned, with the table as the first left it.
    let world = world();
    let first = load("policy_teacher_1.ron");
    let second = load("policy_teacher_2.ron");
    // The pair whose places lie farthest apart (a place within R of the other object's
    // place blocks the table, whatever the rule).
    let place = |demo: &sgim::teacher::Demo, space: usize| demo.outcome[space].clone().unwrap();
    let apart =
        |x: usize, y: usize| distance(&place(&first.demos[x], 1), &place(&second.demos[y], 2));
    let (a, b) = (0..first.demos.len())
        .flat_map(|a| (0..second.demos.len()).map(move |b| (a, b)))
        .max_by(|&(a, b), &(c, d)| apart(a, b).total_cmp(&apart(c, d)))
        .unwrap();
    let policy = sgim::world::ComplexPolicy::from_primitives(
        first.demos[a]
            .policy
            .primitives()
            .chain(second.demos[b].policy.primitives()),
    )
    .unwrap();
    let outcome = world.execute(&policy);
    assert_eq!(outcome.cancelled, None);
    assert_eq!(outcome.point(1), first.demos[a].outcome[1].as_deref());
    assert_eq!(outcome.point(2), second.demos[b].outcome[2].as_deref());
    assert!(outcome.point(3).is_some() && outcome.point(4).is_some());
    // Over every pair in both orders (`sgim check --compose`), at least 70% compose.
    let found = sgim::teacher::composition::composition(&world, &first, &second);
    assert_eq!(found.pairs, 160);
    assert!(found.compose_share >= 0.7, "{found:?}");
}
