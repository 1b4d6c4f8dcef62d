//! The YuMi world executing hand-built policies: touches, pick and place, blocking,
//! holding at the end, the sound, collisions. Policies are scripted touches
//! ([`TouchScript`]), built from inverse kinematics postures.

use crate::common;

use common::distance;

use sgim::math::{Point3, Real};
use sgim::session::Scenario;
use sgim::world::inverse_kinematics::{IkSettings, solve_tip};
use sgim::world::table_state::TouchEffect;
use sgim::world::touch_script::TouchScript;
use sgim::world::trace::ExecutionTrace;
use sgim::world::{Cancellation, ComplexPolicy, Primitive, World, YumiWorld};

fn world() -> YumiWorld {
    Scenario::embedded_default().build_yumi_world().unwrap()
}

/// A posture with the tip at `height` metres above (or below) the table point `point`,
/// solved from `seed`.
fn posture_at(world: &YumiWorld, point: [Real; 2], height: Real, seed: &[Real]) -> Vec<Real> {
    let [x, y] = world.table().to_robot(point);
    solve_tip(
        world,
        &Point3::new(x, y, world.surface_z() + height),
        seed,
        &IkSettings::default(),
    )
    .unwrap_or_else(|| panic!("no posture reaches {point:?} at {height}"))
}

/// The scripted policy touching `points` in order.
fn touching(world: &YumiWorld, points: &[[Real; 2]]) -> ComplexPolicy {
    TouchScript::through(world, points)
        .unwrap_or_else(|| panic!("{points:?} cannot all be reached"))
}

const OBJECT_1: [Real; 2] = [-0.12, 0.0];
const OBJECT_2: [Real; 2] = [0.12, 0.0];

#[test]
fn the_empty_policy_reaches_nothing_and_is_not_cancelled() {
    let outcome = world().execute(&ComplexPolicy::default());
    assert_eq!(outcome.cancelled, None);
    assert!(outcome.points.iter().all(Option::is_none));
}

#[test]
fn a_primitive_back_to_the_start_posture_touches_nothing() {
    let world = world();
    let stay = world.primitive_to(world.start_posture());
    let (outcome, trace) =
        world.execute_traced(&ComplexPolicy::single(stay), ExecutionTrace::default());
    assert_eq!(outcome.cancelled, None);
    assert!(outcome.points.iter().all(Option::is_none));
    assert_eq!(trace.steps(), 100);
    assert!(trace.primitives[0].touch.is_none());
}

#[test]
fn a_touch_on_the_table_reaches_omega0_near_the_aimed_point_only() {
    let world = world();
    let aim = [0.15, 0.12];
    let (outcome, trace) =
        world.execute_traced(&touching(&world, &[aim]), ExecutionTrace::default());
    assert_eq!(outcome.cancelled, None);
    let touched = outcome.point(0).expect("omega0 reached");
    assert!(distance(touched, &aim) < 0.02, "touched {touched:?}");
    assert!((1..5).all(|space| outcome.point(space).is_none()));
    // The guarded motion stopped the primitive at the crossing point, before the goal.
    let primitive = trace.primitives.last().unwrap();
    assert!(primitive.tip_path.len() < 100);
    let z = primitive.tip_path.last().unwrap().z;
    assert!((z - world.surface_z()).abs() < 1e-4, "{z}");
    assert_eq!(
        primitive.touch.as_ref().unwrap().on_table,
        Some([touched[0], touched[1]])
    );
}

#[test]
fn a_touch_off_the_table_stops_the_arm_but_reaches_nothing() {
    let world = world();
    // Robot frame (0.12, -0.30): 3 cm nearer the robot than the table.
    let off = world.table().to_table(0.12, -0.30);
    let (outcome, trace) =
        world.execute_traced(&touching(&world, &[off]), ExecutionTrace::default());
    assert_eq!(outcome.cancelled, None);
    assert!(outcome.points.iter().all(Option::is_none));
    let touching = trace.primitives.last().unwrap();
    let touch = touching.touch.as_ref().expect("the surface was touched");
    assert!(touch.at.x < 0.15, "touched at {:?}", touch.at);
    assert_eq!(touch.on_table, None);
}

#[test]
fn pick_then_place_moves_object_one_to_the_place_touched() {
    let world = world();
    let target = [0.05, 0.15];
    let outcome = world.execute(&touching(&world, &[OBJECT_1, target]));
    assert_eq!(outcome.cancelled, None);
    let placed = outcome.point(1).expect("object 1 moved");
    assert!(distance(placed, &target) < 0.02, "placed at {placed:?}");
    assert_eq!(
        outcome.point(0),
        Some(placed),
        "the place is the last touch"
    );
    assert!(outcome.point(2).is_none() && outcome.point(3).is_none() && outcome.point(4).is_none());
}

#[test]
fn an_object_still_held_at_the_end_goes_back_unmoved() {
    let world = world();
    let (outcome, trace) =
        world.execute_traced(&touching(&world, &[OBJECT_2]), ExecutionTrace::default());
    assert!(trace.picked(), "the touch picked object 2 up");
    assert_eq!(outcome.cancelled, None);
    assert!(outcome.point(0).is_some());
    assert!(outcome.point(2).is_none(), "object 2 went back unmoved");
}

#[test]
fn touching_the_other_object_while_holding_one_blocks_the_table() {
    let world = world();
    let policy = touching(&world, &[OBJECT_1, OBJECT_2]);
    let blocking = policy.len() - 1;
    let outcome = world.execute(&policy);
    assert_eq!(
        outcome.cancelled,
        Some(Cancellation::TableBlocked {
            primitive: blocking
        })
    );
    assert!(outcome.points.iter().all(Option::is_none));
}

#[test]
fn moving_both_objects_reaches_all_five_spaces_with_the_table_sound() {
    let world = world();
    let (first_place, second_place) = ([-0.20, 0.12], [0.10, -0.10]);
    let policy = touching(&world, &[OBJECT_1, first_place, OBJECT_2, second_place]);
    let outcome = world.execute(&policy);
    assert_eq!(outcome.cancelled, None);
    let first = outcome.point(1).expect("object 1 moved").to_vec();
    let second = outcome.point(2).expect("object 2 moved").to_vec();
    assert!(distance(&first, &first_place) < 0.02 && distance(&second, &second_place) < 0.02);
    assert_eq!(
        outcome.point(3).unwrap(),
        [first.clone(), second.clone()].concat().as_slice()
    );
    let sound = world
        .table()
        .sound([first[0], first[1]], [second[0], second[1]]);
    assert_eq!(outcome.point(4).unwrap(), sound.as_slice());
}

#[test]
fn an_obstacle_above_the_aimed_point_cancels_the_policy_as_a_collision() {
    // A box 12 to 20 cm above the surface over robot (0.45, -0.30).
    let text = "(world: Yumi(obstacles: [(centre: (0.45, -0.30, 0.06), half_extents: (0.05, 0.05, 0.04))]))";
    let scenario = Scenario::from_ron(text, "obstacle.ron", std::path::Path::new(".")).unwrap();
    let world = scenario.build_yumi_world().unwrap();
    let aim = world.table().to_table(0.45, -0.30);
    let outcome = world.execute(&touching(&world, &[aim]));
    match outcome.cancelled {
        Some(Cancellation::Collision { with, .. }) => {
            assert_eq!(with, "obstacle 1");
        }
        other => panic!("expected a collision, got {other:?}"),
    }
    assert!(outcome.points.iter().all(Option::is_none));
}

#[test]
fn a_tap_is_one_contact_and_brings_the_arm_back_to_where_its_primitive_started() {
    let world = world();
    let script = TouchScript::new(&world).unwrap();
    let down = posture_at(&world, [0.05, 0.1], -0.02, script.posture());
    let mut policy = script.into_policy();
    let tap = policy.len();
    policy.push(&world.primitive_to(&down).0).unwrap();
    policy.push(&world.primitive_to(&down).0).unwrap();
    let (outcome, trace) = world.execute_traced(&policy, ExecutionTrace::with_postures());
    assert_eq!(outcome.cancelled, None);
    for index in [tap, tap + 1] {
        let record = &trace.primitives[index];
        let touch = record.touch.as_ref().expect("each primitive taps");
        // The recorded point is on the surface and is where the tip is.
        assert!(
            (touch.at.z - world.surface_z()).abs() < 1e-4,
            "{}",
            touch.at.z
        );
        let tip = record.tip_path.last().unwrap();
        assert!((tip - touch.at).norm() < 1e-4, "{tip} vs {}", touch.at);
        // The first step of a DMP never moves: it starts exactly where the arm stands.
        let stood = if index == tap {
            trace.primitives[tap - 1].postures.last().unwrap()
        } else {
            // The first tap retraced its path: back where it started.
            &trace.primitives[tap].postures[0]
        };
        assert_eq!(&record.postures[0], stood, "primitive {index}");
    }
    // The second tap is its own approach from above, not a press continued.
    assert!(trace.primitives[tap + 1].tip_path.len() > 2);
}

#[test]
fn a_primitive_that_never_reaches_the_surface_leaves_the_arm_where_it_ends() {
    let world = world();
    let script = TouchScript::new(&world).unwrap();
    let high = posture_at(&world, [0.1, 0.1], 0.12, script.posture());
    let mut policy = script.into_policy();
    policy.push(&world.primitive_to(&high).0).unwrap();
    policy.push(&world.primitive_to(&high).0).unwrap();
    let (outcome, trace) = world.execute_traced(&policy, ExecutionTrace::with_postures());
    assert_eq!(outcome.cancelled, None);
    let n = trace.primitives.len();
    assert!(trace.primitives[n - 2].touch.is_none());
    let ended = trace.primitives[n - 2].postures.last().unwrap();
    assert_eq!(&trace.primitives[n - 1].postures[0], ended);
}

#[test]
fn a_pick_and_a_place_are_separate_primitives() {
    let world = world();
    let policy = touching(&world, &[OBJECT_1]);
    let (_, trace) = world.execute_traced(&policy, ExecutionTrace::default());
    let effects: Vec<_> = trace
        .primitives
        .iter()
        .filter_map(|p| p.touch.as_ref().and_then(|t| t.effect))
        .collect();
    assert_eq!(effects, [TouchEffect::Picked(0)]);
    let policy = touching(&world, &[OBJECT_1, [0.2, 0.1]]);
    let (outcome, trace) = world.execute_traced(&policy, ExecutionTrace::default());
    let effects: Vec<_> = trace
        .primitives
        .iter()
        .filter_map(|p| p.touch.as_ref().and_then(|t| t.effect))
        .collect();
    assert_eq!(effects, [TouchEffect::Picked(0), TouchEffect::Placed(0)]);
    assert!(outcome.points[1].is_some());
}

#[test]
fn a_policy_reports_its_robot_time_within_the_joint_velocity_limits() {
    let world = world();
    // Back to the start posture: no motion, the nominal 1 s.
    let stay = ComplexPolicy::single(world.primitive_to(world.start_posture()));
    assert_eq!(world.execute(&stay).duration_s, Some(1.0));
    // A fast roll of the wrist across its range needs more than the nominal second.
    let mut far = world.start_posture().to_vec();
    far[6] = 3.9;
    let swing = ComplexPolicy::single(world.primitive_to(&far));
    let outcome = world.execute(&swing);
    assert_eq!(outcome.cancelled, None);
    let seconds = outcome.duration_s.unwrap();
    assert!(seconds > 1.0, "{seconds}");
    // Two such primitives take twice as long.
    let twice = ComplexPolicy::from_primitives([
        swing.primitive(0).unwrap(),
        &world.primitive_to(world.start_posture()).0,
    ])
    .unwrap();
    assert!(world.execute(&twice).duration_s.unwrap() > seconds);
}

#[test]
fn a_primitive_of_the_wrong_size_is_refused_not_executed() {
    let outcome = world().execute(&ComplexPolicy::single(Primitive(vec![0.0; 3])));
    assert_eq!(
        outcome.cancelled,
        Some(Cancellation::MalformedPrimitive {
            primitive: 0,
            expected: 14,
            found: 3
        })
    );
}
