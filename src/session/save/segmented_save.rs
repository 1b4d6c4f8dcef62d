//! Reading a format-6 save: its head, then its segments in order. The base gives the
//! whole state; each later segment adds its episodes and evaluations, adds its interest
//! points to the trees in their order (which makes the trees the run had: a tree is a
//! function of its points in order) and replaces the small state. Segments must follow on
//! from each other (their first episode and evaluation), so a segment taken out or put
//! twice is refused. A cut last segment is the end of an append that did not finish: the
//! save is what the segments before it hold, and the record says so.

use std::io::{BufRead, Read};

use crate::learner::{LearnerRecord, MemoryRecord};
use crate::session::save::postcard_body::{DecodedSegment, decode_segment};
use crate::session::save::save_check_error::SaveCheckError;
use crate::session::save::save_error::SaveError;
use crate::session::save::save_frame::{SEGMENTS_SEPARATOR, split_head};
use crate::session::save::save_head::SaveHead;
use crate::session::save::save_record::{SaveRecord, SegmentLayout};
use crate::session::save::segment_frame::{FRAME_BYTES, SegmentReader};

/// The most bytes a format-6 head may have (a scenario's RON and the files it names): far
/// above any real one, and a bound on what is read looking for its separator line.
const MAX_HEAD_BYTES: u64 = 64 << 20;

/// The save a format-6 file of `length` bytes holds, read from `source` at its first byte,
/// one segment at a time; not checked against its world (its trees are checked before
/// points are added to them).
pub fn read_segmented(
    mut source: impl BufRead,
    length: u64,
    file: &str,
) -> Result<SaveRecord, SaveError> {
    let damaged = |reason: String| SaveError::Damaged {
        file: file.to_string(),
        reason,
    };
    let head_bytes = read_head(&mut source, file)?;
    let (head, _): (SaveHead, _) = split_head(&head_bytes, SEGMENTS_SEPARATOR, file)?;
    let head_length = head_bytes.len() as u64;
    drop(head_bytes);
    let mut reader = SegmentReader::new(source, length.saturating_sub(head_length));
    let Some(base) = reader.next_payload().map_err(damaged)? else {
        return Err(damaged("no segment follows the head".to_string()));
    };
    let base_bytes = head_length + (FRAME_BYTES + base.len()) as u64;
    let base = decode(&base, 0).map_err(damaged)?;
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
        torn: None,
        layout: None,
        sources: head.sources,
        accepted_changes: head.accepted_changes,
    };
    let mut complete = base_bytes;
    let mut number = 1;
    while let Some(payload) = reader.next_payload().map_err(damaged)? {
        complete += (FRAME_BYTES + payload.len()) as u64;
        let segment = decode(&payload, number).map_err(damaged)?;
        drop(payload);
        add_segment(&mut record, segment)
            .map_err(|reason| damaged(format!("segment {number}: {reason}")))?;
        number += 1;
    }
    record.torn = reader.torn().cloned();
    record.layout = Some(SegmentLayout {
        length: complete,
        base_bytes,
        file_bytes: length,
    });
    Ok(record)
}

/// The head's bytes, through its separator line: read a line at a time, at most
/// [`MAX_HEAD_BYTES`] of them.
fn read_head(source: &mut impl BufRead, file: &str) -> Result<Vec<u8>, SaveError> {
    let mut head = Vec::new();
    let mut bounded = source.take(MAX_HEAD_BYTES);
    loop {
        let start = head.len();
        let read = bounded
            .read_until(b'\n', &mut head)
            .map_err(|source| SaveError::Read {
                file: file.to_string(),
                source,
            })?;
        if head[start..].starts_with(SEGMENTS_SEPARATOR.as_bytes()) || read == 0 {
            // At the separator line, or at the end (which `split_head` reports).
            return Ok(head);
        }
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
