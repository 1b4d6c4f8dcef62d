//! The binary parts of a save, the only postcard user: the body of formats 3 to 5 (read
//! only) and the segments of format 6. Postcard writes numbers as they are (f64 as 8
//! bytes) and lengths as varints, so a body is 2.6 times smaller than RON and parses 10
//! times faster (docs/performance.md).
//!
//! Formats 3-5: the state that changes as the learner learns (evaluations, interest trees,
//! generator, pending request, the inbox (format 4 on), the spaces and the number of
//! episodes), then the episodes one after another.
//!
//! Format 6, a segment: what it adds (its first episode's number and its episodes' count,
//! the interest points recorded and the evaluations made since the segment before, the
//! spaces and the trees whole in the base only) and the small state as it now stands
//! (generator, requests, budget, where the outputs stood), then its episodes one after
//! another. Episodes and points never change once made, so an autosave appends only the
//! new ones: its cost, on the learner and on the disk, does not grow with the memory.

use serde::{Deserialize, Serialize};

use crate::eval::evaluation::Evaluation;
use crate::learner::interest::{InterestModel, LoggedPoints};
use crate::learner::{Episode, Inbox, LearnerRecord, MemoryRecord, OperatorRequest};
use crate::session::save::body_error::BodyError;
use crate::session::save::output_marks::OutputMarks;
use crate::space::OutcomeSpace;
use rand_chacha::ChaCha8Rng;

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

/// Decodes a body of format `version` (3 or 4) that must fill `bytes` exactly. The
/// episodes are kept as read: the memory's indices are built once the save is checked.
pub fn decode(bytes: &[u8], version: u32) -> Result<SaveBody, BodyError> {
    let decode_error = |error: postcard::Error| BodyError::Decode(error.to_string());
    let (head, mut rest): (BodyState, &[u8]) = if version >= INBOX_FORMAT_VERSION {
        postcard::take_from_bytes::<BodyState>(bytes).map_err(decode_error)?
    } else {
        let (old, rest) = postcard::take_from_bytes::<BodyStateV3>(bytes).map_err(decode_error)?;
        (BodyState::from(old), rest)
    };
    let episodes = decode_episodes(&mut rest, head.episodes, 0)?;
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

/// Decodes `count` episodes from the start of `rest`, numbered from `first` in errors, and
/// moves `rest` past them.
fn decode_episodes(rest: &mut &[u8], count: u64, first: u64) -> Result<Vec<Episode>, BodyError> {
    // No reservation from the count read: a damaged count must not allocate.
    let mut episodes = Vec::new();
    for number in 0..count {
        if rest.is_empty() {
            return Err(BodyError::Truncated {
                read: number,
                count,
            });
        }
        let (episode, after) =
            postcard::take_from_bytes::<Episode>(rest).map_err(|error| BodyError::Episode {
                number: first + number,
                reason: error.to_string(),
            })?;
        episodes.push(episode);
        *rest = after;
    }
    Ok(episodes)
}

/// What a format-6 segment holds, as written: see the module's note.
#[derive(Serialize)]
struct SegmentRef<'a> {
    first_episode: u64,
    episodes: u64,
    base: Option<BaseRef<'a>>,
    points: &'a LoggedPoints,
    first_evaluation: u64,
    evaluations: &'a [Evaluation],
    rng: &'a ChaCha8Rng,
    pending: &'a Option<OperatorRequest>,
    inbox: &'a Inbox,
    budget: u64,
    outputs: &'a OutputMarks,
}

/// What only the base segment holds, as written.
#[derive(Serialize)]
struct BaseRef<'a> {
    spaces: &'a [OutcomeSpace],
    interest: &'a InterestModel,
}

/// What the base segment holds besides the others' parts: the spaces and the trees whole.
#[derive(Debug, Deserialize)]
pub struct SegmentBase {
    pub spaces: Vec<OutcomeSpace>,
    pub interest: InterestModel,
}

/// What a segment is encoded from.
pub struct SegmentParts<'a> {
    /// The number of its first episode (the episodes of the segments before it).
    pub first_episode: usize,
    /// Its episodes: those since the segment before (all of them in the base).
    pub episodes: &'a [Episode],
    /// The spaces and the trees, in the base only.
    pub base: Option<(&'a [OutcomeSpace], &'a InterestModel)>,
    /// The interest points recorded since the segment before (none in the base).
    pub points: &'a LoggedPoints,
    /// The number of its first evaluation.
    pub first_evaluation: usize,
    /// The evaluations made since the segment before.
    pub evaluations: &'a [Evaluation],
    /// The generator, as it stands.
    pub rng: &'a ChaCha8Rng,
    /// The open request, as it stands.
    pub pending: &'a Option<OperatorRequest>,
    /// The inbox, as it stands.
    pub inbox: &'a Inbox,
    /// The episode budget.
    pub budget: usize,
    /// Where the run's outputs stood.
    pub outputs: &'a OutputMarks,
}

/// A segment as read, not checked: its fields in the order written, then its episodes
/// (decoded after them, one by one).
#[derive(Debug, Deserialize)]
pub struct DecodedSegment {
    pub first_episode: u64,
    /// The episodes the segment holds, as its state part counts them.
    pub episode_count: u64,
    pub base: Option<SegmentBase>,
    pub points: LoggedPoints,
    pub first_evaluation: u64,
    pub evaluations: Vec<Evaluation>,
    pub rng: ChaCha8Rng,
    pub pending: Option<OperatorRequest>,
    pub inbox: Inbox,
    pub budget: u64,
    pub outputs: OutputMarks,
    #[serde(skip)]
    pub episodes: Vec<Episode>,
}

/// Encodes a segment's payload; fails only if a value refuses to serialise (a defect).
pub fn encode_segment(parts: &SegmentParts<'_>) -> Result<Vec<u8>, BodyError> {
    encode_segment_into(parts, Vec::new())
}

/// Encodes a segment's payload into `out`, value by value, and gives `out` back: how a
/// whole save streams into its file instead of a buffer the size of the save (issue 20).
/// An error of `out` comes back as [`BodyError::Encode`] (postcard does not keep it: a
/// writer that must report it keeps it itself, as [`PayloadWriter`] does).
///
/// [`PayloadWriter`]: crate::session::save::payload_writer::PayloadWriter
pub fn encode_segment_into<W: std::io::Write>(
    parts: &SegmentParts<'_>,
    out: W,
) -> Result<W, BodyError> {
    let encode_error = |error: postcard::Error| BodyError::Encode(error.to_string());
    let mut out = postcard::to_io(
        &SegmentRef {
            first_episode: parts.first_episode as u64,
            episodes: parts.episodes.len() as u64,
            base: parts
                .base
                .map(|(spaces, interest)| BaseRef { spaces, interest }),
            points: parts.points,
            first_evaluation: parts.first_evaluation as u64,
            evaluations: parts.evaluations,
            rng: parts.rng,
            pending: parts.pending,
            inbox: parts.inbox,
            budget: parts.budget as u64,
            outputs: parts.outputs,
        },
        out,
    )
    .map_err(encode_error)?;
    for episode in parts.episodes {
        out = postcard::to_io(episode, out).map_err(encode_error)?;
    }
    Ok(out)
}

/// Decodes a segment's payload, which its parts must fill exactly.
pub fn decode_segment(bytes: &[u8]) -> Result<DecodedSegment, BodyError> {
    let (mut segment, mut rest) = postcard::take_from_bytes::<DecodedSegment>(bytes)
        .map_err(|error| BodyError::Decode(error.to_string()))?;
    segment.episodes = decode_episodes(&mut rest, segment.episode_count, segment.first_episode)?;
    if !rest.is_empty() {
        return Err(BodyError::Trailing(rest.len()));
    }
    Ok(segment)
}
