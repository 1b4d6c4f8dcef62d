//! What an operator's answer would do, without executing it: a static check that needs no
//! memory (space names, number of values, bounds, on the table), for the console's instant
//! messages, and a preview (each step's point adapted to the nearest reached outcome, the
//! policy's size, the first pointed point the arm cannot reach).

use crate::learner::{AnswerError, Learner, OperatorAnswer, ProcedureStep};
use crate::math::Real;
use crate::session::operator_action::ScriptAnswer;
use crate::session::operator_script::to_answer;
use crate::session::script_answer_error::ScriptAnswerError;
use crate::space::OutcomeSpace;
use crate::world::table::Table;
use crate::world::touch_script::TouchScript;
use crate::world::{AnyWorld, World};

/// One step of a previewed procedure.
#[derive(Clone, Debug, PartialEq)]
pub struct PreviewStep {
    /// The step's space.
    pub space: usize,
    /// The point asked for.
    pub asked: Vec<Real>,
    /// The nearest outcome reached in its space, which the adapted policy aims at.
    pub adapted: Vec<Real>,
    /// Normalised distance between the two.
    pub distance: Real,
}

/// What an answer would execute.
#[derive(Clone, Debug, PartialEq)]
pub struct AnswerPreview {
    /// A procedure's steps as adapted (empty for a pointing).
    pub steps: Vec<PreviewStep>,
    /// Primitives of the policy that would run.
    pub policy_size: usize,
}

/// Checks what can be checked without the memory or the arm: a procedure's space names,
/// number of values and bounds; a pointing's points on the table. The first problem found.
pub fn validate(
    answer: &ScriptAnswer,
    spaces: &[OutcomeSpace],
    table: Option<&Table>,
) -> Result<(), ScriptAnswerError> {
    match answer {
        ScriptAnswer::Decline => Ok(()),
        ScriptAnswer::Procedure(steps) if steps.is_empty() => Err(AnswerError::Empty.into()),
        ScriptAnswer::Procedure(steps) => {
            for (i, (name, point)) in steps.iter().enumerate() {
                let step = i + 1;
                let spec = spaces.iter().find(|s| s.name == *name).ok_or_else(|| {
                    ScriptAnswerError::UnknownSpaceName {
                        step,
                        name: name.clone(),
                    }
                })?;
                if point.len() != spec.dims() {
                    return Err(ScriptAnswerError::Learner(AnswerError::WrongArity {
                        step,
                        space: spec.name.clone(),
                        expected: spec.dims(),
                        found: point.len(),
                    }));
                }
                if !point.iter().all(|v| v.is_finite()) || !spec.contains(point) {
                    return Err(ScriptAnswerError::Learner(AnswerError::OutOfBounds {
                        step,
                        space: spec.name.clone(),
                        point: point.clone(),
                    }));
                }
            }
            Ok(())
        }
        ScriptAnswer::Pointing(points) if points.is_empty() => Err(AnswerError::Empty.into()),
        ScriptAnswer::Pointing(points) => {
            let table = table.ok_or(ScriptAnswerError::NeedsTable)?;
            match points
                .iter()
                .enumerate()
                .find(|(_, p)| !p.iter().all(|v| v.is_finite()) || !table.contains(**p))
            {
                Some((i, at)) => Err(ScriptAnswerError::OffTable {
                    point: i + 1,
                    at: *at,
                }),
                None => Ok(()),
            }
        }
    }
}

/// Previews `answer` against the learner's memory: the static checks, then every step's
/// space reached, the adapted points and the policy size; for a pointing, the inverse
/// kinematics of every point (an unreachable one is named).
pub fn preview(
    answer: &ScriptAnswer,
    learner: &Learner,
    world: &AnyWorld,
) -> Result<AnswerPreview, ScriptAnswerError> {
    validate(answer, world.spaces(), world.yumi().map(|y| y.table()))?;
    if let ScriptAnswer::Pointing(points) = answer
        && let Some(yumi) = world.yumi()
        && TouchScript::through(yumi, points).is_none()
    {
        // The first point whose prefix the arm cannot touch.
        let point = (1..=points.len())
            .find(|&k| TouchScript::through(yumi, &points[..k]).is_none())
            .unwrap_or(points.len());
        return Err(ScriptAnswerError::UnreachablePoint {
            point,
            at: points[point - 1],
        });
    }
    match to_answer(answer, world)? {
        OperatorAnswer::Procedure(procedure) => {
            learner.check_procedure(world, &procedure)?;
            let memory = learner.memory();
            let steps = procedure
                .0
                .iter()
                .filter_map(|ProcedureStep { space, point }| {
                    let (adapted, distance) = memory.nearest_outcome(*space, point)?;
                    Some(PreviewStep {
                        space: *space,
                        asked: point.clone(),
                        adapted: adapted.into_vec(),
                        distance,
                    })
                })
                .collect();
            let policy_size = memory.adapt(&procedure).map_or(0, |p| p.len());
            Ok(AnswerPreview { steps, policy_size })
        }
        OperatorAnswer::Policy(policy) => Ok(AnswerPreview {
            steps: Vec::new(),
            policy_size: policy.len(),
        }),
        OperatorAnswer::Decline => Ok(AnswerPreview {
            steps: Vec::new(),
            policy_size: 0,
        }),
    }
}
