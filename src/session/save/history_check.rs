//! Checks of what a save holds beside the learner's memory: the open operator request and
//! the inbox's requests are ones this learner could have made, the evaluations are of this memory, in order, with a
//! finite error per evaluated space, and the budget is one a run may be asked for.

use crate::eval::evaluation::Evaluation;
use crate::learner::{OperatorRequest, Strategy};
use crate::math::Real;
use crate::range::MAX_EPISODES;
use crate::session::save::field_check::FieldCheck;
use crate::session::save::save_check_error::SaveCheckError;
use crate::session::save::save_record::SaveRecord;

/// The open request is an operator strategy's that this scenario asks, for a goal of one
/// of its spaces.
pub(crate) fn check_pending(
    check: &FieldCheck<'_>,
    request: &OperatorRequest,
) -> Result<(), SaveCheckError> {
    let world = check.world;
    let operator = matches!(
        request.strategy,
        Strategy::OperatorPolicy | Strategy::OperatorProcedure
    );
    if !operator || !world.strategies.contains(&request.strategy) {
        return Err(SaveCheckError::Pending {
            file: check.file.to_string(),
            reason: format!(
                "a request of {:?}, which {} does not ask here (operator strategies: {})",
                request.strategy,
                world.algorithm.name(),
                if world.strategies.contains(&Strategy::OperatorPolicy) {
                    "on"
                } else {
                    "off"
                }
            ),
        });
    }
    check.space_point(
        "state.pending.goal",
        request.goal.space,
        &request.goal.point,
    )
}

/// The inbox is one this scenario's learner could have filed: each request passes the open
/// request's checks, was filed at an episode of this memory, and the inbox keeps its rules
/// (numbers, ranks, size).
pub(crate) fn check_inbox(
    check: &FieldCheck<'_>,
    record: &SaveRecord,
) -> Result<(), SaveCheckError> {
    let inbox = &record.state.inbox;
    let fault = |reason: String| {
        Err(SaveCheckError::Inbox {
            file: check.file.to_string(),
            reason,
        })
    };
    if let Some(reason) = inbox.problem(record.scenario.operator.inbox) {
        return fault(reason);
    }
    let episodes = record.state.memory.episodes.len();
    for filed in inbox.requests() {
        if filed.filed_at > episodes {
            return fault(format!(
                "request {}: filed at episode {}, after the {episodes} the memory holds",
                filed.id, filed.filed_at
            ));
        }
        check_pending(check, &filed.request)?;
    }
    Ok(())
}

/// Evaluation `index` was made at an episode of this memory (`episodes` long), not before
/// the one before it (made at `previous`), with one finite error per evaluated space.
pub(crate) fn check_evaluation(
    check: &FieldCheck<'_>,
    index: usize,
    evaluation: &Evaluation,
    episodes: usize,
    previous: usize,
) -> Result<(), SaveCheckError> {
    let fault = |reason: String| {
        Err(SaveCheckError::Evaluation {
            file: check.file.to_string(),
            index,
            reason,
        })
    };
    if evaluation.episode > episodes {
        return fault(format!(
            "made at episode {} of a memory of {episodes}",
            evaluation.episode
        ));
    }
    if evaluation.episode < previous {
        return fault(format!(
            "made at episode {}, before the one before it ({previous})",
            evaluation.episode
        ));
    }
    let field = format!("evaluations[{index}]");
    let spaces = check.world.spaces.len();
    check.dimension(
        &format!("{field}.per_space"),
        spaces,
        evaluation.per_space.len(),
    )?;
    check.dimension(
        &format!("{field}.per_space_raw"),
        spaces,
        evaluation.per_space_raw.len(),
    )?;
    check.finite(&format!("{field}.global"), &[evaluation.global])?;
    // A space's error is NaN when the benchmark has no point of it (not evaluated,
    // `eval::evaluation::NOT_EVALUATED`); an infinite error is never made.
    let evaluated =
        |values: &[Real]| -> Vec<Real> { values.iter().copied().filter(|v| !v.is_nan()).collect() };
    check.finite(
        &format!("{field}.per_space"),
        &evaluated(&evaluation.per_space),
    )?;
    check.finite(
        &format!("{field}.per_space_raw"),
        &evaluated(&evaluation.per_space_raw),
    )
}

/// The budget is at most [`MAX_EPISODES`]: a resume without `--episodes` runs to it, and
/// a save edited to 2^64 - 1 ran for ever. A budget below the episodes saved is not a
/// fault: a run whose operator script injects at its last episode writes more episodes
/// than its budget (a run of budget 10 injecting twice at episode 10 saves 12), and such a
/// save resumes finished, as the run that wrote it ended.
pub(crate) fn check_budget(check: &FieldCheck<'_>, budget: usize) -> Result<(), SaveCheckError> {
    if budget <= MAX_EPISODES {
        return Ok(());
    }
    Err(SaveCheckError::Budget {
        file: check.file.to_string(),
        budget,
        most: MAX_EPISODES,
    })
}
