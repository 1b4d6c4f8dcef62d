//! The procedural teachers' answer to a goal, made buildable (SPEC 3, "the inbox"): a
//! procedure can only be adapted to spaces the learner has reached, and early in a run it
//! has reached few (a random primitive touches the table in about 0.05% of cases). So a
//! step in a space not reached yet is replaced by what that space's own teacher gives for
//! it: an object's target (Omega1, Omega2) by touching the object and then the target
//! (Omega0), a placement (Omega3) by the two objects' targets, a sound (Omega4) by teacher
//! 4's placement; touches (Omega0) are the bottom. The spaces of a step always fall, so the
//! decomposition ends.

use crate::goal::Goal;
use crate::procedure::{Procedure, ProcedureStep};
use crate::teacher::procedural_teacher::ProceduralTeacher;

/// The touch space, the bottom of the hierarchy.
const TOUCHES: usize = 0;

/// The teachers' procedure for `goal` with every step in a space `reached` holds, or `None`
/// when not even touches are reached (then only a pointing can answer). `teachers` are the
/// four procedural teachers in order: teacher N serves space N; a touch goal is itself.
pub fn decomposed_suggestion(
    teachers: &[ProceduralTeacher],
    goal: &Goal,
    reached: impl Fn(usize) -> bool,
) -> Option<Procedure> {
    let first = teacher_steps(teachers, goal)?;
    let mut steps = Vec::new();
    // Depth-first, in order: each step either stays or becomes its teacher's steps.
    let mut pending: Vec<ProcedureStep> = first.into_iter().rev().collect();
    while let Some(step) = pending.pop() {
        if reached(step.space) {
            steps.push(step);
            continue;
        }
        if step.space == TOUCHES {
            return None;
        }
        let goal = Goal {
            space: step.space,
            point: step.point,
        };
        let below = teacher_steps(teachers, &goal)?;
        // A teacher answers its own space with steps of lower spaces; were it not so, the
        // step could not be decomposed.
        if below.iter().any(|s| s.space >= goal.space) {
            return None;
        }
        pending.extend(below.into_iter().rev());
    }
    Some(Procedure(steps))
}

/// What the goal's own teacher answers (a touch goal is a one-step procedure).
fn teacher_steps(teachers: &[ProceduralTeacher], goal: &Goal) -> Option<Vec<ProcedureStep>> {
    if goal.space == TOUCHES {
        return Some(vec![ProcedureStep {
            space: TOUCHES,
            point: goal.point.clone(),
        }]);
    }
    let teacher = teachers.get(goal.space - 1)?;
    Some(teacher.procedure(goal).0)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::world::table::Table;

    fn teachers() -> Vec<ProceduralTeacher> {
        ProceduralTeacher::all(&Table::default())
    }

    #[test]
    fn with_only_touches_reached_a_sound_becomes_four_touches_in_order() {
        let teachers = teachers();
        let table = Table::default();
        let goal = Goal {
            space: 4,
            point: vec![0.3, 0.4, 0.5],
        };
        let procedure = decomposed_suggestion(&teachers, &goal, |space| space == 0).unwrap();
        assert_eq!(procedure.spaces(), vec![0, 0, 0, 0]);
        // Object 1's start, its target, object 2's start, its target: teacher 4's placement.
        let (one, two) = teachers[3].placement_for_sound([0.3, 0.4, 0.5]);
        let points: Vec<Vec<f64>> = procedure.0.iter().map(|s| s.point.clone()).collect();
        assert_eq!(
            points,
            vec![
                table.object_starts[0].to_vec(),
                one.to_vec(),
                table.object_starts[1].to_vec(),
                two.to_vec()
            ]
        );
    }

    #[test]
    fn steps_in_reached_spaces_stay_as_the_teacher_gave_them() {
        let teachers = teachers();
        let goal = Goal {
            space: 3,
            point: vec![0.1, 0.05, -0.1, 0.0],
        };
        let whole = teachers[2].procedure(&goal);
        let all = decomposed_suggestion(&teachers, &goal, |_| true).unwrap();
        assert_eq!(all, whole);
        // Omega1 reached, Omega2 not: the second step becomes two touches.
        let part = decomposed_suggestion(&teachers, &goal, |space| space <= 1).unwrap();
        assert_eq!(part.spaces(), vec![1, 0, 0]);
        assert_eq!(part.0[0], whole.0[0]);
    }

    #[test]
    fn nothing_reached_builds_no_procedure() {
        let goal = Goal {
            space: 1,
            point: vec![0.1, 0.05],
        };
        assert_eq!(decomposed_suggestion(&teachers(), &goal, |_| false), None);
        let touch = Goal {
            space: 0,
            point: vec![0.1, 0.05],
        };
        assert_eq!(decomposed_suggestion(&teachers(), &touch, |_| false), None);
        assert_eq!(
            decomposed_suggestion(&teachers(), &touch, |s| s == 0)
                .unwrap()
                .spaces(),
            vec![0]
        );
    }
}
