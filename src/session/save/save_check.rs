//! A save is checked against its world before anything is built from it (issue 7: loaded
//! data checked, never trusted). Its text parsing and checksums say the file is what was
//! written; these checks say that what was written can be used: every outcome, goal,
//! procedure step and primitive has the world's dimensions and finite values, every space
//! and teacher index is in range, the region trees are the algorithm's and walk to a leaf,
//! the evaluations and the open request fit the memory, the budget is one a run may have.
//! The memory's indices, the region trees and the strategies index with these values
//! unchecked, so each check closes a panic or a hang that a one-token edit of a save once
//! caused. The checks live by part, in `memory_check.rs`, `interest_check.rs` and
//! `history_check.rs`, made of the field checks of `field_check.rs`.

use crate::session::save::field_check::FieldCheck;
use crate::session::save::history_check::{
    check_budget, check_evaluation, check_inbox, check_pending,
};
use crate::session::save::interest_check::check_interest;
use crate::session::save::memory_check::{check_episode, check_spaces};
use crate::session::save::save_check_error::SaveCheckError;
use crate::session::save::save_record::SaveRecord;
use crate::session::save::save_world::SaveWorld;
use crate::session::scenario::Scenario;

pub use crate::session::save::field_check::MAX_UNIT;

/// Re-runs the checks a scenario file passes on the scenario a save holds.
pub fn check_settings(scenario: &Scenario, file: &str) -> Result<(), SaveCheckError> {
    match scenario.problem() {
        Some(problem) => Err(SaveCheckError::Settings {
            file: file.to_string(),
            field: problem.field,
            message: problem.message,
        }),
        None => Ok(()),
    }
}

/// Checks a save's state, evaluations and budget against the world of its scenario.
pub fn check_save(
    record: &SaveRecord,
    world: &SaveWorld,
    file: &str,
) -> Result<(), SaveCheckError> {
    let check = FieldCheck { file, world };
    check_spaces(&check, &record.state.memory.spaces)?;
    // The trees first: an edited algorithm shows there as itself, in the episodes only as
    // a strategy out of place.
    check_interest(&check, record)?;
    for (number, episode) in record.state.memory.episodes.iter().enumerate() {
        check_episode(&check, number, episode)?;
    }
    if let Some(request) = &record.state.pending {
        check_pending(&check, request)?;
    }
    check_inbox(&check, record)?;
    let episodes = record.state.memory.episodes.len();
    let mut previous = 0;
    for (index, evaluation) in record.evaluations.iter().enumerate() {
        check_evaluation(&check, index, evaluation, episodes, previous)?;
        previous = evaluation.episode;
    }
    check_budget(&check, record.budget)
}
