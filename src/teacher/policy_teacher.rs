//! Policy teachers (SPEC 2.4): each holds a fixed demonstration set and answers a goal with
//! the demonstration whose outcome in the goal's space is nearest.

use rand::Rng;

use crate::goal::Goal;
use crate::math::Real;
use crate::space::OutcomeSpace;
use crate::teacher::demo_set::{Demo, DemoSet};

/// A policy teacher's name, its file under `assets/demos/`, its spaces and its number of
/// demonstrations.
pub type TeacherEntry = (&'static str, &'static str, &'static [&'static str], usize);

/// The four policy teachers of SPEC 2.4.
pub const POLICY_TEACHERS: [TeacherEntry; 4] = [
    ("PolicyTeacher0", "policy_teacher_0.ron", &["omega0"], 11),
    ("PolicyTeacher1", "policy_teacher_1.ron", &["omega1"], 10),
    ("PolicyTeacher2", "policy_teacher_2.ron", &["omega2"], 8),
    (
        "PolicyTeacher34",
        "policy_teacher_34.ron",
        &["omega3", "omega4"],
        73,
    ),
];

/// Mimicry's noise when a scenario does not say (SPEC 2.3), normalised units: the
/// teachers' layer holds it, the learner's settings default to it.
pub const DEFAULT_MIMICRY_NOISE: Real = 0.01;

/// A policy teacher.
#[derive(Clone, Debug, PartialEq)]
pub struct PolicyTeacher {
    /// Its name, e.g. `PolicyTeacher0`.
    pub name: String,
    /// Its demonstrations.
    pub demos: Vec<Demo>,
}

impl PolicyTeacher {
    /// The teacher of a demonstration set.
    pub fn new(set: DemoSet) -> Self {
        Self {
            name: set.teacher,
            demos: set.demos,
        }
    }

    /// The demonstration for `goal`: the one whose outcome in the goal's space is nearest
    /// (the first among equals), or, if none reaches that space, one drawn uniformly.
    pub fn demonstrate<R: Rng>(&self, goal: &Goal, spaces: &[OutcomeSpace], rng: &mut R) -> &Demo {
        let space = &spaces[goal.space];
        let nearest = self
            .demos
            .iter()
            .filter_map(|demo| {
                let point = demo.outcome.get(goal.space)?.as_ref()?;
                Some((space.distance(point, &goal.point), demo))
            })
            .min_by(|a, b| a.0.total_cmp(&b.0));
        match nearest {
            Some((_, demo)) => demo,
            None => &self.demos[rng.random_range(0..self.demos.len())],
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::goal::Goal;
    use crate::world::ComplexPolicy;
    use rand::SeedableRng;
    use rand_chacha::ChaCha8Rng;

    fn demo(touch: Option<[f64; 2]>) -> Demo {
        Demo {
            policy: ComplexPolicy::default(),
            outcome: vec![touch.map(|p| p.to_vec()), None],
        }
    }

    fn spaces() -> Vec<OutcomeSpace> {
        vec![
            OutcomeSpace::new("omega0", vec![-0.3, -0.2], vec![0.3, 0.2]),
            OutcomeSpace::new("omega1", vec![-0.3, -0.2], vec![0.3, 0.2]),
        ]
    }

    #[test]
    fn the_nearest_demonstration_in_the_goal_space_is_given() {
        let teacher = PolicyTeacher {
            name: "t".into(),
            demos: vec![demo(Some([0.2, 0.1])), demo(None), demo(Some([-0.2, 0.0]))],
        };
        let goal = Goal {
            space: 0,
            point: vec![-0.1, 0.0],
        };
        let mut rng = ChaCha8Rng::seed_from_u64(0);
        let given = teacher.demonstrate(&goal, &spaces(), &mut rng);
        assert_eq!(given.outcome[0], Some(vec![-0.2, 0.0]));
    }

    #[test]
    fn a_goal_in_a_space_no_demonstration_reaches_gets_a_uniform_one() {
        let teacher = PolicyTeacher {
            name: "t".into(),
            demos: vec![demo(Some([0.2, 0.1])), demo(Some([-0.2, 0.0]))],
        };
        let goal = Goal {
            space: 1,
            point: vec![0.0, 0.0],
        };
        let mut rng = ChaCha8Rng::seed_from_u64(3);
        let mut seen = [false; 2];
        for _ in 0..50 {
            let given = teacher.demonstrate(&goal, &spaces(), &mut rng);
            seen[usize::from(given.outcome[0] == Some(vec![-0.2, 0.0]))] = true;
        }
        assert_eq!(seen, [true, true]);
    }
}
