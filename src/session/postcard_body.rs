//! The binary body of a save (format 3): the evaluation history and the learner state as
//! postcard, the only postcard user. Postcard writes numbers as they are (f64 as 8 bytes)
//! and lengths as varints, so the body is 2.6 times smaller than RON and parses 12 times
//! faster (docs/performance.md).

use serde::{Deserialize, Serialize};

use crate::eval::evaluation::Evaluation;
use crate::learner::LearnerState;

/// The body as written, borrowing from the session.
#[derive(Serialize)]
pub struct SaveBodyRef<'a> {
    /// Every evaluation so far.
    pub evaluations: &'a [Evaluation],
    /// The learner state.
    pub state: &'a LearnerState,
}

/// The body as read.
#[derive(Deserialize)]
pub struct SaveBody {
    /// Every evaluation so far.
    pub evaluations: Vec<Evaluation>,
    /// The learner state.
    pub state: LearnerState,
}

/// Encodes a body; fails only if a value refuses to serialise (a build defect), which the
/// caller reports as a failed save rather than a panic.
pub fn encode(body: &SaveBodyRef<'_>) -> Result<Vec<u8>, String> {
    postcard::to_allocvec(body).map_err(|error| error.to_string())
}

/// Decodes a body that must fill `bytes` exactly: bytes left over mean the body is not
/// the one the header describes.
pub fn decode(bytes: &[u8]) -> Result<SaveBody, String> {
    let (body, rest) =
        postcard::take_from_bytes::<SaveBody>(bytes).map_err(|error| error.to_string())?;
    if rest.is_empty() {
        Ok(body)
    } else {
        Err(format!("{} bytes follow the body", rest.len()))
    }
}
