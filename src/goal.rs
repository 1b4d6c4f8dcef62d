//! A goal: an outcome aimed at, a point of one outcome space. Below the learner and the
//! teachers alike (the teachers answer goals, the learner chooses them), so neither
//! module depends on the other for it.

use serde::{Deserialize, Serialize};

use crate::math::Real;

/// An outcome aimed at: a point of one space, in the space's own units.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Goal {
    /// Index of the outcome space.
    pub space: usize,
    pub point: Vec<Real>,
}
