//! Procedural teachers end to end: their procedures adapted over a memory of known
//! outcomes and executed in the YuMi world do what the teacher meant.

use crate::common;

use common::distance;

use sgim::learner::{Algorithm, Goal, Learner, LearnerSettings, Strategy};
use sgim::math::Real;
use sgim::session::Scenario;
use sgim::teacher::ProceduralTeacher;
use sgim::world::touch_script::TouchScript;
use sgim::world::{World, YumiWorld};

fn world() -> YumiWorld {
    Scenario::embedded_default().build_yumi_world().unwrap()
}

fn empty_learner(world: &YumiWorld) -> Learner {
    Learner::new(
        world,
        Algorithm::SaggRiac,
        LearnerSettings::default(),
        Vec::new(),
        Vec::new(),
        0,
    )
}

/// Remembers the scripted policy touching `points`; false if the script cannot reach them
/// or its episode does not reach `space`.
fn remember(learner: &mut Learner, world: &YumiWorld, points: &[[Real; 2]], space: usize) -> bool {
    let Some(policy) = TouchScript::through(world, points) else {
        return false;
    };
    let number = learner.replay(world, Strategy::PolicyExploration, policy);
    learner.memory().episodes()[number]
        .outcome
        .point(space)
        .is_some()
}

#[test]
fn teacher_one_adapted_over_known_touches_moves_object_one_where_asked() {
    let world = world();
    let mut learner = empty_learner(&world);
    // Known touches on a 5 cm grid, one touch per episode.
    let mut known = 0;
    for i in 0..11 {
        for j in 0..7 {
            let point = [-0.25 + 0.05 * i as Real, -0.15 + 0.05 * j as Real];
            known += usize::from(remember(&mut learner, &world, &[point], 0));
        }
    }
    // Points beside the torso and in the far corners cannot be scripted without a collision.
    assert!(known >= 50, "only {known} of 77 grid points scripted");
    let teacher = &ProceduralTeacher::all(world.table())[0];
    let target = [0.20, 0.10];
    let procedure = teacher.procedure(&Goal {
        space: 1,
        point: target.to_vec(),
    });
    let policy = learner.memory().adapt(&procedure).expect("omega0 is known");
    let outcome = world.execute(&policy);
    assert_eq!(outcome.cancelled, None);
    let moved = outcome.point(1).expect("object 1 moved");
    // Object 1 lands on the known touch nearest to the target (a scripted grid point).
    let (nearest, _) = learner.memory().nearest_outcome(0, &target).unwrap();
    assert!(distance(&nearest, &target) < 0.06, "{nearest:?}");
    assert!(
        distance(moved, &nearest) < 0.005,
        "object 1 at {moved:?}, nearest known touch {nearest:?}"
    );
}

#[test]
fn teacher_four_executed_makes_the_asked_sound_where_positions_are_reachable() {
    let world = world();
    let table = world.table().clone();
    let teacher = &ProceduralTeacher::all(&table)[3];
    let [start1, start2] = table.object_starts;
    // Sounds made by placements on the table (object 1 on the semi-diagonal, object 2 a
    // little away from it), so that teacher 4's rule has reachable positions to find.
    let [hx, hy] = table.half_extents();
    let sounds: Vec<[Real; 3]> = [
        (0.3, 0.12, 2.2),
        (0.5, 0.15, 2.6),
        (0.7, 0.10, 1.9),
        (0.9, 0.14, 2.4),
    ]
    .iter()
    .map(|&(along, r, phi): &(Real, Real, Real)| {
        let first = [hx * (1.0 - along), -hy * (1.0 - along)];
        let second = [first[0] + r * phi.cos(), first[1] + r * phi.sin()];
        table.sound(first, second)
    })
    .collect();
    let mut checked = 0;
    for sound in sounds {
        let mut learner = empty_learner(&world);
        let (first, second) = teacher.placement_for_sound(sound);
        let exact = table.sound(first, second);
        if sound.iter().zip(exact).any(|(a, b)| (a - b).abs() > 1e-9) {
            continue; // the rule had to clamp object 2 onto the table
        }
        // The memory knows how to put each object at its place, where the script reaches.
        if !remember(&mut learner, &world, &[start1, first], 1)
            || !remember(&mut learner, &world, &[start2, second], 2)
        {
            continue;
        }
        checked += 1;
        let procedure = teacher.procedure(&Goal {
            space: 4,
            point: sound.to_vec(),
        });
        assert_eq!(procedure.spaces(), [1, 2]);
        let policy = learner
            .memory()
            .adapt(&procedure)
            .expect("omega1 and omega2 are known");
        let outcome = world.execute(&policy);
        assert_eq!(outcome.cancelled, None, "{sound:?}");
        let made = outcome.point(4).expect("a sound");
        for (asked, got) in sound.iter().zip(made) {
            assert!((asked - got).abs() < 0.05, "asked {sound:?}, made {made:?}");
        }
    }
    assert!(
        checked >= 3,
        "only {checked} sounds had reachable placements"
    );
}
