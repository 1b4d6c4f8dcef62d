//! A learner state as a save holds it: plain data, read before anything is checked or
//! indexed. A [`crate::learner::LearnerState`] is built from it only once the save's
//! checks passed ([`crate::session::save::save_check`]), because building the indices of a
//! memory trusts every outcome (its dimensions, its finite coordinates).

use rand_chacha::ChaCha8Rng;
use serde::{Deserialize, Serialize};

use crate::learner::episode::Episode;
use crate::learner::inbox::Inbox;
use crate::learner::interest::InterestModel;
use crate::learner::inverse_rule::InverseRule;
use crate::learner::learner::LearnerState;
use crate::learner::memory::Memory;
use crate::learner::operator_request::OperatorRequest;
use crate::space::OutcomeSpace;

/// A learner state as plain data: the memory's spaces and episodes, the region trees, the
/// generator and the open request, each as saved.
#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct LearnerRecord {
    /// The memory's spaces and episodes.
    pub memory: MemoryRecord,
    /// The region trees.
    pub interest: InterestModel,
    /// The random generator (opaque: any state is a valid one).
    pub rng: ChaCha8Rng,
    /// The operator request open at the save (the waiting protocol).
    pub pending: Option<OperatorRequest>,
    /// The inbox at the save (empty in saves older than format 4).
    #[serde(default)]
    pub inbox: Inbox,
}

/// A memory as plain data, its indices not built.
#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct MemoryRecord {
    /// The outcome spaces.
    pub spaces: Vec<OutcomeSpace>,
    /// Every episode, in order.
    pub episodes: Vec<Episode>,
}

impl LearnerRecord {
    /// The learner state, its memory indexed episode by episode. Only for a record that
    /// passed the save's checks: indexing trusts the outcomes.
    pub fn into_state(self, rule: InverseRule) -> LearnerState {
        let memory = Memory::with_episodes(self.memory.spaces, rule, self.memory.episodes);
        LearnerState {
            memory,
            interest: self.interest,
            rng: self.rng,
            pending: self.pending,
            inbox: self.inbox,
        }
    }
}
