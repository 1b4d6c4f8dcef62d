//! Checks of a save's memory: its spaces are the world's, and every episode's strategy,
//! goal, procedure, policy and outcome fit them. The memory's nearest-neighbour indices
//! and the regressions index with these values unchecked (a 3-value outcome of a
//! 2-dimensional space once indexed past a key).

use crate::learner::Episode;
use crate::session::save::field_check::FieldCheck;
use crate::session::save::save_check_error::SaveCheckError;
use crate::space::OutcomeSpace;

/// The saved spaces are the world's, in its order, with its bounds.
pub(crate) fn check_spaces(
    check: &FieldCheck<'_>,
    saved: &[OutcomeSpace],
) -> Result<(), SaveCheckError> {
    let world = &check.world.spaces;
    let reason = if saved.len() != world.len() {
        format!("{} spaces where the world has {}", saved.len(), world.len())
    } else if let Some((index, (s, w))) = saved
        .iter()
        .zip(world)
        .enumerate()
        .find(|(_, (s, w))| s != w)
    {
        format!(
            "space {index} is {} {:?} to {:?} where the world's {} is {:?} to {:?}",
            s.name, s.lower, s.upper, w.name, w.lower, w.upper
        )
    } else {
        return Ok(());
    };
    Err(SaveCheckError::Spaces {
        file: check.file.to_string(),
        reason,
    })
}

/// Episode `number` (its place in the memory) fits the world.
pub(crate) fn check_episode(
    check: &FieldCheck<'_>,
    number: usize,
    episode: &Episode,
) -> Result<(), SaveCheckError> {
    let at = format!("state.memory.episodes[{number}]");
    check.strategy(&format!("{at}.strategy"), episode.strategy)?;
    if let Some(goal) = &episode.goal {
        let field = format!("{at}.goal.goal");
        check.space_point(&field, goal.goal.space, &goal.goal.point)?;
    }
    if let Some(procedure) = &episode.procedure {
        for (step, part) in procedure.0.iter().enumerate() {
            let field = format!("{at}.procedure[{step}]");
            check.space_point(&field, part.space, &part.point)?;
        }
    }
    for (index, primitive) in episode.policy.primitives().enumerate() {
        let field = format!("{at}.policy[{index}]");
        check.dimension(&field, check.world.primitive_dims, primitive.len())?;
        check.finite(&field, primitive)?;
    }
    let outcome = &episode.outcome;
    let points = format!("{at}.outcome.points");
    check.dimension(&points, check.world.spaces.len(), outcome.points.len())?;
    for (space, point) in outcome.points.iter().enumerate() {
        if let Some(point) = point {
            check.space_point(&format!("{points}[{space}]"), space, point)?;
        }
    }
    if let Some(seconds) = outcome.duration_s {
        check.finite(&format!("{at}.outcome.duration_s"), &[seconds])?;
    }
    Ok(())
}
