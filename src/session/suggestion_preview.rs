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

    /// The kind of answer it is, as the inbox names it.
    pub fn kind_name(&self) -> &'static str {
        match self.answer {
            ScriptAnswer::Pointing(_) => "pointing",
            // Previews are of procedures and pointings only.
            ScriptAnswer::Procedure(_) | ScriptAnswer::Decline => "procedure",
        }
    }

    /// How far it lands from the goal; infinitely far when it reaches nothing there.
    fn landing_or_far(&self) -> Real {
        self.landing.unwrap_or(Real::INFINITY)
    }
}

/// Of a request's two previews (procedure, pointing), the one a person reading the inbox
/// would send, which is also what the stand-in operator sends (SPEC 3): the buildable one
/// landing nearer the goal; on a tie (both missing the goal's space, say) the kind the
/// request preferred. `None` when neither can be built. The one rule for the inbox's
/// column, the form `t` fills and the `Top` answer rule.
pub fn nearer_preview(
    (procedure, pointing): &(SuggestionPreview, SuggestionPreview),
    prefers_pointing: bool,
) -> Option<&SuggestionPreview> {
    match (procedure.buildable(), pointing.buildable()) {
        (false, false) => None,
        (true, false) => Some(procedure),
        (false, true) => Some(pointing),
        (true, true) => Some(
            match procedure
                .landing_or_far()
                .total_cmp(&pointing.landing_or_far())
            {
                std::cmp::Ordering::Less => procedure,
                std::cmp::Ordering::Greater => pointing,
                std::cmp::Ordering::Equal if prefers_pointing => pointing,
                std::cmp::Ordering::Equal => procedure,
            },
        ),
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

#[cfg(test)]
mod tests {
    use super::*;

    fn preview(answer: ScriptAnswer, built: bool, landing: Option<Real>) -> SuggestionPreview {
        SuggestionPreview {
            answer,
            policy_size: built.then_some(2),
            problem: (!built).then(|| "not built".to_string()),
            landing,
        }
    }

    fn pair(
        procedure: (bool, Option<Real>),
        pointing: (bool, Option<Real>),
    ) -> (SuggestionPreview, SuggestionPreview) {
        (
            preview(ScriptAnswer::Procedure(vec![]), procedure.0, procedure.1),
            preview(ScriptAnswer::Pointing(vec![]), pointing.0, pointing.1),
        )
    }

    fn chosen(previews: &(SuggestionPreview, SuggestionPreview), pointing: bool) -> Option<&str> {
        nearer_preview(previews, pointing).map(SuggestionPreview::kind_name)
    }

    #[test]
    fn the_nearer_buildable_kind_is_sent() {
        let previews = pair((true, Some(0.3)), (true, Some(0.01)));
        assert_eq!(chosen(&previews, false), Some("pointing"));
        let previews = pair((true, Some(0.01)), (true, Some(0.3)));
        assert_eq!(chosen(&previews, true), Some("procedure"));
        // A preview that reaches nothing in the goal's space loses to one that does.
        let previews = pair((true, None), (true, Some(2.0)));
        assert_eq!(chosen(&previews, false), Some("pointing"));
    }

    #[test]
    fn what_cannot_be_built_is_never_sent() {
        let previews = pair((false, None), (true, Some(0.9)));
        assert_eq!(chosen(&previews, false), Some("pointing"));
        let previews = pair((true, Some(0.9)), (false, None));
        assert_eq!(chosen(&previews, true), Some("procedure"));
        assert_eq!(chosen(&pair((false, None), (false, None)), true), None);
    }

    #[test]
    fn a_tie_goes_to_the_kind_the_request_preferred() {
        let previews = pair((true, None), (true, None));
        assert_eq!(chosen(&previews, true), Some("pointing"));
        assert_eq!(chosen(&previews, false), Some("procedure"));
        let previews = pair((true, Some(0.2)), (true, Some(0.2)));
        assert_eq!(chosen(&previews, true), Some("pointing"));
    }
}
