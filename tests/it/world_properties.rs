//! Properties of the embedded default world over random complex policies of 1 to 4
//! primitives with parameters in [-1, 1]^14: outcomes lie in their spaces, execution is
//! deterministic to the bit, a cancellation reaches nothing, and the composite spaces
//! (omega3, omega4) are reached exactly when their parts are.
//!
//! Random policies almost never move an object, so the last property is also checked on
//! pick-and-place policies built by inverse kinematics towards random place points.

use crate::common;

use common::distance;

use std::sync::LazyLock;

use proptest::prelude::*;

use sgim::math::Real;
use sgim::session::Scenario;
use sgim::world::touch_script::TouchScript;
use sgim::world::{Cancellation, ComplexPolicy, Outcome, Primitive, World, YumiWorld};

static WORLD: LazyLock<YumiWorld> = LazyLock::new(|| {
    Scenario::embedded_default()
        .build_yumi_world()
        .expect("the embedded default world builds")
});

const CASES: u32 = 64;
const PICK_AND_PLACE_CASES: u32 = 16;

/// A complex policy of 1 to 4 primitives of 14 parameters in [-1, 1].
fn policies() -> impl Strategy<Value = ComplexPolicy> {
    prop::collection::vec(
        prop::collection::vec(-1.0f64..=1.0, 14).prop_map(Primitive),
        1..=4,
    )
    .prop_map(|primitives| ComplexPolicy::from_primitives(primitives).unwrap())
}

const OBJECT_1: [Real; 2] = [-0.12, 0.0];
const OBJECT_2: [Real; 2] = [0.12, 0.0];

/// Place points for object 1 then object 2, on the inner table, such that no touch of the
/// script is within reach of the other object (placing object 1 near object 2's start, or
/// object 2 near object 1's new place, would block the table).
fn place_points() -> impl Strategy<Value = ([Real; 2], [Real; 2])> {
    let point = || (-0.24f64..=0.24, -0.15f64..=0.15).prop_map(|(x, y)| [x, y]);
    (point(), point()).prop_filter("places clear of the other object", |(p1, p2)| {
        distance(p1, &OBJECT_2) > 0.07 && distance(p2, p1) > 0.07
    })
}

/// The bit patterns of every coordinate, `None` kept apart from any point.
fn bits(outcome: &Outcome) -> Vec<Option<Vec<u64>>> {
    outcome
        .points
        .iter()
        .map(|p| p.as_ref().map(|p| p.iter().map(|x| x.to_bits()).collect()))
        .collect()
}

#[test]
fn the_default_world_has_five_spaces_and_fourteen_parameters() {
    let world = &*WORLD;
    assert_eq!(world.primitive_dims(), 14);
    let dims: Vec<usize> = world.spaces().iter().map(|s| s.dims()).collect();
    assert_eq!(dims, [2, 2, 2, 4, 3]);
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(CASES))]

    #[test]
    fn every_reached_point_lies_inside_its_space(policy in policies()) {
        let world = &*WORLD;
        let outcome = world.execute(&policy);
        prop_assert_eq!(outcome.points.len(), world.spaces().len());
        for (space, point) in world.spaces().iter().zip(&outcome.points) {
            if let Some(point) = point {
                prop_assert!(
                    point.iter().all(|x| x.is_finite()),
                    "{}: non-finite point {:?}", space.name, point
                );
                prop_assert!(
                    space.contains(point),
                    "{}: {:?} outside [{:?}, {:?}]", space.name, point, space.lower, space.upper
                );
            }
        }
    }

    #[test]
    fn executing_twice_gives_the_same_outcome_bit_for_bit(policy in policies()) {
        let world = &*WORLD;
        let first = world.execute(&policy);
        let second = world.execute(&policy);
        prop_assert_eq!(bits(&first), bits(&second));
        prop_assert_eq!(&first, &second);
    }

    #[test]
    fn a_cancelled_outcome_reaches_no_space(policy in policies()) {
        let outcome = WORLD.execute(&policy);
        if outcome.cancelled.is_some() {
            prop_assert!(
                outcome.points.iter().all(Option::is_none),
                "cancelled ({:?}) yet reached {:?}", outcome.cancelled, outcome.points
            );
        }
    }

    #[test]
    fn omega3_and_omega4_are_reached_exactly_when_both_objects_moved(policy in policies()) {
        let outcome = WORLD.execute(&policy);
        let reached = |space: usize| outcome.points[space].is_some();
        prop_assert_eq!(reached(3), reached(1) && reached(2), "{:?}", outcome.points);
        prop_assert_eq!(reached(4), reached(3), "{:?}", outcome.points);
        if let (Some(first), Some(second), Some(both)) =
            (&outcome.points[1], &outcome.points[2], &outcome.points[3])
        {
            let joined: Vec<u64> = first.iter().chain(second).map(|x| x.to_bits()).collect();
            let both: Vec<u64> = both.iter().map(|x| x.to_bits()).collect();
            prop_assert_eq!(joined, both);
        }
        // Moving an object takes a touch on the table, so omega0 is reached too.
        if reached(1) || reached(2) {
            prop_assert!(reached(0), "{:?}", outcome.points);
        }
    }

}

proptest! {
    // Few cases: each builds some 30 primitives by inverse kinematics.
    #![proptest_config(ProptestConfig::with_cases(PICK_AND_PLACE_CASES))]

    #[test]
    fn moving_both_objects_reaches_omega3_as_the_two_places_and_omega4_in_bounds(
        (p1, p2) in place_points(),
    ) {
        let world = &*WORLD;
        let Some(policy) = TouchScript::through(world, &[OBJECT_1, p1, OBJECT_2, p2]) else {
            return Err(TestCaseError::reject("no posture reaches a place point"));
        };
        let outcome = world.execute(&policy);
        if let Some(Cancellation::Collision { .. }) = &outcome.cancelled {
            // The script's path hit something: not what this property is about.
            return Err(TestCaseError::reject("the scripted path collides"));
        }
        prop_assert_eq!(&outcome.cancelled, &None);
        let (Some(first), Some(second), Some(both), Some(sound)) = (
            outcome.point(1),
            outcome.point(2),
            outcome.point(3),
            outcome.point(4),
        ) else {
            return Err(TestCaseError::fail(format!("not every space reached: {:?}", outcome.points)));
        };
        prop_assert!(distance(first, &p1) < 0.02, "object 1 at {:?}, aimed {:?}", first, p1);
        prop_assert!(distance(second, &p2) < 0.02, "object 2 at {:?}, aimed {:?}", second, p2);
        prop_assert_eq!(outcome.point(0), Some(second), "the last touch placed object 2");
        let joined: Vec<u64> = first.iter().chain(second).map(|x| x.to_bits()).collect();
        let both_bits: Vec<u64> = both.iter().map(|x| x.to_bits()).collect();
        prop_assert_eq!(joined, both_bits);
        for (space, point) in world.spaces().iter().zip(&outcome.points) {
            let point = point.as_ref().expect("every space reached");
            prop_assert!(space.contains(point), "{}: {:?} outside its bounds", space.name, point);
        }
        prop_assert!(world.spaces()[4].contains(sound));
        prop_assert_eq!(bits(&world.execute(&policy)), bits(&outcome));
    }
}

/// PolicyTeacher0's demonstration primitives: each taps the table from the start posture.
static TOUCHES: LazyLock<Vec<Primitive>> = LazyLock::new(|| {
    let sets = sgim::teacher::embedded_demo_sets().expect("the embedded demonstrations load");
    sets.into_iter()
        .find(|s| s.teacher == "PolicyTeacher0")
        .expect("PolicyTeacher0")
        .demos
        .into_iter()
        .map(|d| Primitive(d.policy.primitive(0).unwrap().to_vec()))
        .collect()
});

/// A demonstration touch with every parameter moved by up to `offsets` (clipped).
fn moved_touch(index: usize, offsets: &[Real]) -> Primitive {
    let touch = &TOUCHES[index % TOUCHES.len()];
    Primitive(
        touch
            .0
            .iter()
            .zip(offsets)
            .map(|(x, d)| (x + d).clamp(-1.0, 1.0))
            .collect(),
    )
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(CASES))]

    /// A tap (SPEC 1.3): the recorded point is on the surface within 0.1 mm and is where
    /// the tip is; the next primitive starts where the tapping one started.
    #[test]
    fn a_tap_is_on_the_surface_where_the_tip_is_and_returns_to_its_start(
        index in 0usize..64,
        offsets in prop::collection::vec(-0.03f64..=0.03, 14),
        next in prop::collection::vec(-1.0f64..=1.0, 14).prop_map(Primitive),
    ) {
        use sgim::world::trace::ExecutionTrace;
        let world = &*WORLD;
        let policy = ComplexPolicy::from_primitives([moved_touch(index, &offsets), next]).unwrap();
        let (_, trace) = world.execute_traced(&policy, ExecutionTrace::with_postures());
        let first = &trace.primitives[0];
        let Some(touch) = first.touch.as_ref() else { return Ok(()) };
        prop_assert!((touch.at.z - world.surface_z()).abs() < 1e-4, "{}", touch.at.z);
        let tip = first.tip_path.last().unwrap();
        prop_assert!((tip - touch.at).norm() < 1e-4, "{} vs {}", tip, touch.at);
        if let Some(second) = trace.primitives.get(1) {
            prop_assert_eq!(&second.postures[0], &world.start_posture().to_vec());
        }
    }

    /// A primitive that never reaches the surface leaves the arm where it ends: the next
    /// primitive starts from its last posture.
    #[test]
    fn a_primitive_above_the_surface_leaves_the_arm_where_it_ends(
        first in prop::collection::vec(-1.0f64..=1.0, 14).prop_map(Primitive),
        index in 0usize..64,
    ) {
        use sgim::world::trace::ExecutionTrace;
        let world = &*WORLD;
        let policy = ComplexPolicy::from_primitives([first, moved_touch(index, &[0.0; 14])]).unwrap();
        let (_, trace) = world.execute_traced(&policy, ExecutionTrace::with_postures());
        prop_assume!(trace.primitives.len() == 2 && trace.primitives[0].touch.is_none());
        prop_assert_eq!(
            &trace.primitives[1].postures[0],
            trace.primitives[0].postures.last().unwrap()
        );
    }
}

#[test]
fn most_moved_demonstration_touches_tap_the_table_so_the_tap_property_is_not_vacuous() {
    use sgim::world::trace::ExecutionTrace;
    let world = &*WORLD;
    let mut tapped = 0;
    let total = 3 * TOUCHES.len();
    for index in 0..total {
        let offsets: Vec<Real> = (0..14)
            .map(|k| 0.02 * (((index * 14 + k) * 7919 % 13) as Real / 6.0 - 1.0))
            .collect();
        let policy = ComplexPolicy::single(moved_touch(index, &offsets));
        let (_, trace) = world.execute_traced(&policy, ExecutionTrace::default());
        tapped += usize::from(trace.primitives[0].touch.is_some());
    }
    assert!(2 * tapped >= total, "{tapped} of {total} tapped");
}
