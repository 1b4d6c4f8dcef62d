//! The binary body of a save (formats 3 and 4), the only postcard user. Postcard writes numbers as
//! they are (f64 as 8 bytes) and lengths as varints, so the body is 2.6 times smaller than
//! RON and parses 10 times faster (docs/performance.md).
//!
//! Layout: the state that changes as the learner learns (evaluations, interest trees,
//! generator, pending request, the inbox (format 4 on), the spaces and the number of
//! episodes), then the episodes
//! one after another. Episodes never change once remembered, so a run keeps them encoded
//! between saves ([`EncodedEpisodes`]) and each autosave encodes only the new ones: its
//! cost on the learner no longer grows with the memory.

use serde::{Deserialize, Serialize};

use crate::eval::evaluation::Evaluation;
use crate::learner::interest::InterestModel;
use crate::learner::{Episode, Inbox, LearnerRecord, MemoryRecord, OperatorRequest};
use crate::session::save::body_error::BodyError;
use crate::space::OutcomeSpace;
use rand_chacha::ChaCha8Rng;

/// Everything of the body but the episodes, as written.
#[derive(Serialize)]
struct BodyStateRef<'a> {
    evaluations: &'a [Evaluation],
    spaces: &'a [OutcomeSpace],
    interest: &'a InterestModel,
    rng: &'a ChaCha8Rng,
    pending: &'a Option<OperatorRequest>,
    inbox: &'a Inbox,
    episodes: u64,
}

/// Everything of the body but the episodes, as read (format 4).
#[derive(Deserialize)]
struct BodyState {
    evaluations: Vec<Evaluation>,
    spaces: Vec<OutcomeSpace>,
    interest: InterestModel,
    rng: ChaCha8Rng,
    pending: Option<OperatorRequest>,
    inbox: Inbox,
    episodes: u64,
}

/// The same in format 3, which had no inbox (postcard is not self-describing: each
/// format has its own layout).
#[derive(Deserialize)]
struct BodyStateV3 {
    evaluations: Vec<Evaluation>,
    spaces: Vec<OutcomeSpace>,
    interest: InterestModel,
    rng: ChaCha8Rng,
    pending: Option<OperatorRequest>,
    episodes: u64,
}

impl From<BodyStateV3> for BodyState {
    fn from(old: BodyStateV3) -> Self {
        Self {
            evaluations: old.evaluations,
            spaces: old.spaces,
            interest: old.interest,
            rng: old.rng,
            pending: old.pending,
            inbox: Inbox::default(),
            episodes: old.episodes,
        }
    }
}

/// The first format with an inbox in its body.
pub const INBOX_FORMAT_VERSION: u32 = 4;

/// A body as read, not checked yet.
pub struct SaveBody {
    /// Every evaluation so far.
    pub evaluations: Vec<Evaluation>,
    /// The learner state as plain data (its memory not indexed).
    pub state: LearnerRecord,
}

/// The episodes of one memory, encoded one after another, kept from save to save.
#[derive(Debug, Default)]
pub struct EncodedEpisodes {
    count: usize,
    bytes: Vec<u8>,
}

impl EncodedEpisodes {
    /// Encodes the episodes not encoded yet. Meant for one growing memory; one with fewer
    /// episodes than encoded is another memory, and is encoded anew.
    pub fn extend(&mut self, episodes: &[Episode]) -> Result<(), BodyError> {
        if episodes.len() < self.count {
            self.count = 0;
            self.bytes.clear();
        }
        for episode in &episodes[self.count..] {
            self.bytes = postcard::to_extend(episode, std::mem::take(&mut self.bytes))
                .map_err(|error| BodyError::Encode(error.to_string()))?;
        }
        self.count = episodes.len();
        Ok(())
    }

    /// The encoded episodes.
    pub fn bytes(&self) -> &[u8] {
        &self.bytes
    }
}

/// What the body's state part holds besides the evaluations.
pub struct StateParts<'a> {
    /// The memory's spaces.
    pub spaces: &'a [OutcomeSpace],
    /// The region trees.
    pub interest: &'a InterestModel,
    /// The generator.
    pub rng: &'a ChaCha8Rng,
    /// The open request.
    pub pending: &'a Option<OperatorRequest>,
    /// The inbox.
    pub inbox: &'a Inbox,
}

/// Encodes the body's state part (all but the episodes, which `episodes` holds encoded);
/// fails only if a value refuses to serialise (a defect), reported instead of a panic.
pub fn encode_state(
    evaluations: &[Evaluation],
    state: StateParts<'_>,
    episodes: &EncodedEpisodes,
) -> Result<Vec<u8>, BodyError> {
    postcard::to_allocvec(&BodyStateRef {
        evaluations,
        spaces: state.spaces,
        interest: state.interest,
        rng: state.rng,
        pending: state.pending,
        inbox: state.inbox,
        episodes: episodes.count as u64,
    })
    .map_err(|error| BodyError::Encode(error.to_string()))
}

/// Decodes a body of format `version` (3 or 4) that must fill `bytes` exactly. The
/// episodes are kept as read: the memory's indices are built once the save is checked.
pub fn decode(bytes: &[u8], version: u32) -> Result<SaveBody, BodyError> {
    let decode_error = |error: postcard::Error| BodyError::Decode(error.to_string());
    let (head, mut rest) = if version >= INBOX_FORMAT_VERSION {
        postcard::take_from_bytes::<BodyState>(bytes).map_err(decode_error)?
    } else {
        let (old, rest) = postcard::take_from_bytes::<BodyStateV3>(bytes).map_err(decode_error)?;
        (BodyState::from(old), rest)
    };
    // No reservation from the count read: a damaged count must not allocate.
    let mut episodes = Vec::new();
    for number in 0..head.episodes {
        if rest.is_empty() {
            return Err(BodyError::Truncated {
                read: number,
                count: head.episodes,
            });
        }
        let (episode, after) =
            postcard::take_from_bytes::<Episode>(rest).map_err(|error| BodyError::Episode {
                number,
                reason: error.to_string(),
            })?;
        episodes.push(episode);
        rest = after;
    }
    if !rest.is_empty() {
        return Err(BodyError::Trailing(rest.len()));
    }
    Ok(SaveBody {
        evaluations: head.evaluations,
        state: LearnerRecord {
            memory: MemoryRecord {
                spaces: head.spaces,
                episodes,
            },
            interest: head.interest,
            rng: head.rng,
            pending: head.pending,
            inbox: head.inbox,
        },
    })
}
