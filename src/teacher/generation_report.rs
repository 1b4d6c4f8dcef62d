//! What a generation of demonstration sets reports (`sgim demos` prints it): the accuracy
//! of every kept touch, the candidates given up, and each teacher's mimicry share.

use crate::math::Real;
use crate::teacher::demo_targets::Aim;

/// A candidate demonstration that could not be built.
#[derive(Clone, Debug, PartialEq)]
pub struct Failure {
    pub teacher: String,
    /// The candidate's aims.
    pub aims: Vec<Aim>,
    /// The aim no primitive reached (`aims.len()` if all were reached but the outcome
    /// missed a space).
    pub step: usize,
    /// The best distance the searches reached for that aim, if they touched the table.
    pub best: Option<Real>,
}

/// How the generation went: the distance from target to touch of every accepted touch, and
/// the candidates that could not be built.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct GenerationReport {
    /// Distances (metres) of the single touches and the places to their targets.
    pub touch_errors: Vec<Real>,
    /// Distances (metres) of the picks to the object's centre.
    pub pick_errors: Vec<Real>,
    /// Candidates given up.
    pub failed: Vec<Failure>,
    /// Demonstrations each teacher is short of its count, if any.
    pub missing: Vec<(String, usize)>,
    /// Primitives evaluated by the searches that ended touching the table.
    pub evaluations: usize,
    /// Per teacher, the share of noisy repetitions of its kept demonstrations that reach
    /// all its spaces, and how many demonstrations were kept below [`MIMICRY_MARGIN`](super::demo_generation::MIMICRY_MARGIN)
    /// (for want of better candidates).
    pub mimicry: Vec<(String, Real, usize)>,
}
