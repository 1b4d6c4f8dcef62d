//! The procedural teacher's answer to a request in both kinds, previewed (SPEC 3): the
//! procedure decomposed down to spaces already reached and adapted to the known outcomes,
//! and the pointing of the teacher's touch points; each executed in the world (which is
//! deterministic) to say how far from the goal its outcome would land. Early in a run few
//! touches are known, so an adapted procedure lands far off while a pointing lands where
//! it is aimed: the person sees which of the two is worth sending.

use crate::goal::Goal;
use crate::learner::{Learner, OperatorRequest};
use crate::math::Real;
use crate::procedure::Procedure;
use crate::session::operator_action::ScriptAnswer;
use crate::teacher::ProceduralTeacher;
use crate::teacher::decomposed_suggestion::decomposed_suggestion;
use crate::world::touch_script::TouchScript;
use crate::world::{AnyWorld, ComplexPolicy, World};

/// One kind of the teacher's answer and what it would do if sent now.
#[derive(Clone, Debug, PartialEq)]
pub struct SuggestionPreview {
    /// The answer, as the form and scripts give it.
    pub answer: ScriptAnswer,
    /// Primitives of the policy it makes; `None` when it cannot be built now.
    pub policy_size: Option<usize>,
    /// Why it cannot be built now, if so.
    pub problem: Option<String>,
    /// The normalised distance from the goal to the outcome it reaches in the goal's
    /// space; `None` when it cannot be built or reaches nothing there.
    pub landing: Option<Real>,
}

impl SuggestionPreview {
    /// Whether it can be sent as it is.
    pub fn buildable(&self) -> bool {
        self.policy_size.is_some()
    }
}

/// The teacher's answer to `request` in both kinds, previewed: (procedure, pointing).
/// `None` for both outside the YuMi world, which has no table and no teachers.
pub fn suggestion_previews(
    request: &OperatorRequest,
    learner: &Learner,
    world: &AnyWorld,
) -> Option<(SuggestionPreview, SuggestionPreview)> {
    let yumi = world.yumi()?;
    let teachers = ProceduralTeacher::all(yumi.table());
    let memory = learner.memory();
    let goal = &request.goal;
    let names: Vec<String> = world.spaces().iter().map(|s| s.name.clone()).collect();
    let named = |procedure: &Procedure| {
        ScriptAnswer::Procedure(
            procedure
                .0
                .iter()
                .map(|step| (names[step.space].clone(), step.point.clone()))
                .collect(),
        )
    };
    let procedure = match decomposed_suggestion(&teachers, goal, |space| memory.reached(space)) {
        Some(procedure) => match memory.adapt(&procedure) {
            Some(policy) => built(named(&procedure), &policy, world, goal.space, &goal.point),
            None => unbuilt(
                named(&procedure),
                "it cannot be adapted to the outcomes known",
            ),
        },
        None => {
            let whole = decomposed_suggestion(&teachers, goal, |_| true).unwrap_or_default();
            unbuilt(
                named(&whole),
                "nothing is reached yet to build it from: a pointing can answer",
            )
        }
    };
    let points = touch_points(&teachers, goal);
    let pointing = match TouchScript::through(yumi, &points) {
        Some(policy) => built(
            ScriptAnswer::Pointing(points),
            &policy,
            world,
            goal.space,
            &goal.point,
        ),
        None => unbuilt(
            ScriptAnswer::Pointing(points),
            "the arm cannot reach every touch point",
        ),
    };
    Some((procedure, pointing))
}

/// The touch points of the teacher's answer: a touch is itself, an object's target is a
/// touch on the object's start then one on the target.
pub fn touch_points(teachers: &[ProceduralTeacher], goal: &Goal) -> Vec<[Real; 2]> {
    let touches = decomposed_suggestion(teachers, goal, |space| space == 0).unwrap_or_default();
    touches
        .0
        .iter()
        .filter_map(|step| match step.point.as_slice() {
            [x, y] => Some([*x, *y]),
            _ => None,
        })
        .collect()
}

fn built(
    answer: ScriptAnswer,
    policy: &ComplexPolicy,
    world: &AnyWorld,
    space: usize,
    goal: &[Real],
) -> SuggestionPreview {
    let outcome = world.execute(policy);
    let landing = outcome
        .point(space)
        .map(|reached| world.spaces()[space].distance(reached, goal));
    SuggestionPreview {
        answer,
        policy_size: Some(policy.len()),
        problem: None,
        landing,
    }
}

fn unbuilt(answer: ScriptAnswer, problem: &str) -> SuggestionPreview {
    SuggestionPreview {
        answer,
        policy_size: None,
        problem: Some(problem.to_string()),
        landing: None,
    }
}
