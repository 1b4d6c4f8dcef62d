//! What a save is encoded from: the parts of a session (or of a save read as plain data)
//! that a whole save or an appended segment takes, borrowed.

use std::path::Path;

use crate::eval::evaluation::Evaluation;
use crate::learner::interest::{InterestModel, LoggedPoints};
use crate::learner::{Episode, Inbox, OperatorRequest};
use crate::session::save::output_marks::OutputMarks;
use crate::session::save::postcard_body::SegmentParts;
use crate::session::save::source_change::SourceChange;
use crate::session::save::source_digest::SourceDigest;
use crate::session::scenario::Scenario;
use crate::session::session::Session;
use crate::space::OutcomeSpace;
use rand_chacha::ChaCha8Rng;

/// What a save is encoded from.
pub(super) struct SaveParts<'a> {
    pub(super) scenario: &'a Scenario,
    pub(super) budget: usize,
    pub(super) evaluations: &'a [Evaluation],
    pub(super) episodes: &'a [Episode],
    pub(super) spaces: &'a [OutcomeSpace],
    pub(super) interest: &'a InterestModel,
    pub(super) rng: &'a ChaCha8Rng,
    pub(super) pending: &'a Option<OperatorRequest>,
    pub(super) inbox: &'a Inbox,
    pub(super) run_folder: Option<&'a Path>,
    pub(super) outputs: &'a OutputMarks,
    pub(super) sources: Option<&'a [SourceDigest]>,
    pub(super) accepted_changes: &'a [SourceChange],
}

impl<'a> SaveParts<'a> {
    /// The parts of `session`'s save.
    pub(super) fn of_session(
        session: &'a Session,
        run_folder: Option<&'a Path>,
        outputs: &'a OutputMarks,
    ) -> Self {
        let learner = &session.learner().state;
        Self {
            scenario: session.scenario(),
            budget: session.budget(),
            evaluations: session.evaluations(),
            episodes: learner.memory.episodes(),
            spaces: learner.memory.spaces(),
            interest: &learner.interest,
            rng: &learner.rng,
            pending: &learner.pending,
            inbox: &learner.inbox,
            run_folder,
            outputs,
            sources: Some(session.sources()),
            accepted_changes: session.accepted_changes(),
        }
    }

    /// The segment holding the episodes and evaluations from the given numbers on.
    pub(super) fn segment<'b>(
        &'b self,
        first_episode: usize,
        first_evaluation: usize,
        base: Option<(&'b [OutcomeSpace], &'b InterestModel)>,
        points: &'b LoggedPoints,
    ) -> SegmentParts<'b> {
        SegmentParts {
            first_episode,
            episodes: &self.episodes[first_episode..],
            base,
            points,
            first_evaluation,
            evaluations: &self.evaluations[first_evaluation..],
            rng: self.rng,
            pending: self.pending,
            inbox: self.inbox,
            budget: self.budget,
            outputs: self.outputs,
        }
    }
}
