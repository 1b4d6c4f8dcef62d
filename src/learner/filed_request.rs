//! A request in the inbox (SPEC 3): what the learner asked, when, and the region that
//! ranks it.

use serde::{Deserialize, Serialize};

use crate::learner::operator_request::OperatorRequest;
use crate::learner::strategy::Strategy;
use crate::math::Real;

/// A request the learner filed and the operator may answer.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct FiledRequest {
    /// Its number in the run, from 1: what scripts, journals and the console name it by.
    pub id: usize,
    /// The goal, its space, the kind preferred and how it was drawn.
    pub request: OperatorRequest,
    /// Episodes in the memory when it was filed (the episode that ran for it at once has
    /// this number).
    pub filed_at: usize,
    /// The autonomous strategy that episode ran with: the one of higher interest in the
    /// goal's region.
    pub ran_as: Strategy,
    /// The goal in normalised coordinates of its space.
    pub unit: Vec<Real>,
    /// The interest of that region when the request was filed: its rank in the inbox.
    pub interest: Real,
    /// That region, in normalised coordinates of the goal's space: a later request whose
    /// goal falls in it (or whose region holds this goal) is for the same region.
    pub lower: Vec<Real>,
    /// Upper corner of the region.
    pub upper: Vec<Real>,
}

impl FiledRequest {
    /// Whether the normalised point lies in the request's region.
    pub fn region_holds(&self, unit: &[Real]) -> bool {
        unit.len() == self.lower.len()
            && unit
                .iter()
                .zip(self.lower.iter().zip(&self.upper))
                .all(|(v, (lo, hi))| (*lo..=*hi).contains(v))
    }
}
