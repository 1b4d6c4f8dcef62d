//! Reading a format-6 save: its head, then its segments in order. The base gives the
//! whole state; each later segment adds its episodes and evaluations, adds its interest
//! points to the trees in their order (which makes the trees the run had: a tree is a
//! function of its points in order) and replaces the small state. Segments must follow on
//! from each other (their first episode and evaluation), so a segment taken out or put
//! twice is refused. A cut last segment is the end of an append that did not finish: the
//! save is what the segments before it hold, and the record says so.

use crate::learner::{LearnerRecord, MemoryRecord};
use crate::session::save::postcard_body::{DecodedSegment, decode_segment};
use crate::session::save::save_check_error::SaveCheckError;
use crate::session::save::save_error::SaveError;
use crate::session::save::save_frame::{SEGMENTS_SEPARATOR, split_head};
use crate::session::save::save_head::SaveHead;
use crate::session::save::save_record::{SaveRecord, SegmentLayout};
use crate::session::save::segment_frame::FRAME_BYTES;
use crate::session::save::segment_frame::segments;

/// The save a format-6 file holds, not checked against its world (its trees are checked
/// before points are added to them).
pub fn read_segmented(bytes: &[u8], file: &str) -> Result<SaveRecord, SaveError> {
    let damaged = |reason: String| SaveError::Damaged {
        file: file.to_string(),
        reason,
    };
    let (head, rest): (SaveHead, _) = split_head(bytes, SEGMENTS_SEPARATOR, file)?;
    let found = segments(rest).map_err(damaged)?;
    let layout = layout_of(bytes.len(), rest.len(), &found.payloads);
    let mut payloads = found.payloads.iter().enumerate();
    let Some((_, base)) = payloads.next() else {
        return Err(damaged("no segment follows the head".to_string()));
    };
    let base = decode(base, 0).map_err(damaged)?;
    if base.first_episode != 0 || base.first_evaluation != 0 {
        return Err(damaged(
            "segment 0 does not start at episode 0 and evaluation 0".to_string(),
        ));
    }
    if base.episodes.len() != head.base_episodes {
        return Err(damaged(format!(
            "the head says {} episodes in the base, segment 0 holds {}",
            head.base_episodes,
            base.episodes.len()
        )));
    }
    let Some(tree_base) = base.base else {
        return Err(damaged(
            "segment 0 has no spaces and trees: it is not a base".to_string(),
        ));
    };
    // Checked now, before points are added to them (`add` would loop on a cycle); the
    // same check as the world's, with the same message.
    for (tree, regions) in tree_base.interest.trees().iter().enumerate() {
        regions
            .check(regions.dims())
            .map_err(|fault| SaveCheckError::RegionTree {
                file: file.to_string(),
                tree,
                region: fault.region,
                reason: fault.reason,
            })?;
    }
    let mut record = SaveRecord {
        format_version: head.format_version,
        scenario: head.scenario,
        budget: base.budget as usize,
        run_folder: head.run_folder,
        outputs: Some(base.outputs),
        evaluations: base.evaluations,
        state: LearnerRecord {
            memory: MemoryRecord {
                spaces: tree_base.spaces,
                episodes: base.episodes,
            },
            interest: tree_base.interest,
            rng: base.rng,
            pending: base.pending,
            inbox: base.inbox,
        },
        torn: found.torn,
        layout: Some(layout),
        sources: head.sources,
        accepted_changes: head.accepted_changes,
    };
    for (number, payload) in payloads {
        let segment = decode(payload, number).map_err(damaged)?;
        add_segment(&mut record, segment)
            .map_err(|reason| damaged(format!("segment {number}: {reason}")))?;
    }
    Ok(record)
}

/// The layout of a file of `file_bytes` whose segments (`rest_bytes` of it, after the
/// head) hold the complete `payloads` (a cut one after them excluded).
fn layout_of(file_bytes: usize, rest_bytes: usize, payloads: &[&[u8]]) -> SegmentLayout {
    let head_bytes = (file_bytes - rest_bytes) as u64;
    let framed = |payload: &&[u8]| (FRAME_BYTES + payload.len()) as u64;
    SegmentLayout {
        length: head_bytes + payloads.iter().map(framed).sum::<u64>(),
        base_bytes: head_bytes + payloads.first().map_or(0, framed),
        file_bytes: file_bytes as u64,
    }
}

fn decode(payload: &[u8], number: usize) -> Result<DecodedSegment, String> {
    decode_segment(payload).map_err(|error| format!("segment {number} does not decode: {error}"))
}

/// Adds a later segment to the record read so far.
fn add_segment(record: &mut SaveRecord, segment: DecodedSegment) -> Result<(), String> {
    let state = &mut record.state;
    let episodes = state.memory.episodes.len() as u64;
    if segment.first_episode != episodes {
        return Err(format!(
            "it starts at episode {}, the segments before it end at {episodes}",
            segment.first_episode
        ));
    }
    let evaluations = record.evaluations.len() as u64;
    if segment.first_evaluation != evaluations {
        return Err(format!(
            "it starts at evaluation {}, the segments before it end at {evaluations}",
            segment.first_evaluation
        ));
    }
    if segment.base.is_some() {
        return Err("a base after the first segment".to_string());
    }
    state
        .interest
        .replay(&segment.points)
        .map_err(|reason| format!("its interest points: {reason}"))?;
    state.memory.episodes.extend(segment.episodes);
    record.evaluations.extend(segment.evaluations);
    state.rng = segment.rng;
    state.pending = segment.pending;
    state.inbox = segment.inbox;
    record.budget = segment.budget as usize;
    record.outputs = Some(segment.outputs);
    Ok(())
}
