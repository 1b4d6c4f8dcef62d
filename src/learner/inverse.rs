//! The inverse model L (SPEC 2.1) and procedure adaptation (SPEC 2.2, the paper's
//! Algorithm 1), on top of the memory.

use crate::learner::memory::Memory;
use crate::learner::procedure::Procedure;
use crate::math::Real;
use crate::world::ComplexPolicy;

/// gamma of the performance d * gamma^n: how much each primitive more costs.
pub const GAMMA: Real = 1.2;
/// Nearest outcomes the inverse model compares.
pub const INVERSE_NEIGHBOURS: usize = 10;
/// The least distance the inverse model's performance counts (normalised units).
///
/// A departure from SPEC 2.1, where perf = d * gamma^n: procedure adaptation asks L at an
/// outcome that was reached exactly, where d = 0 makes every policy size equally good, so
/// the first (often the longest, procedure-built) entry there wins and adapted policies grow
/// without bound (hundreds of primitives per episode after 20,000 episodes of SGIM-PB).
/// Counting distances below 1% of the space as 1% lets gamma^n choose the shorter of
/// near-equal policies, as the paper intends.
pub const PERFORMANCE_FLOOR: Real = 0.01;

/// What L chose for a target.
#[derive(Clone, Debug, PartialEq)]
pub struct InverseChoice {
    /// The episode whose policy is chosen.
    pub episode: usize,
    /// Its performance d(w, w_e) * gamma^n_e for the target.
    pub performance: Real,
}

impl Memory {
    /// L(w): among the 10 nearest outcomes to `point` in `space`, the entry of lowest
    /// performance max(d, 0.01) * gamma^n (ties: the earlier episode). `None` if the space
    /// is empty.
    pub fn inverse(&self, space: usize, point: &[Real]) -> Option<InverseChoice> {
        let spec = &self.spaces()[space];
        let unit = spec.normalise(point);
        let dims = spec.dims() as Real;
        self.index(space)
            .nearest(&unit, INVERSE_NEIGHBOURS)
            .into_iter()
            .map(|found| {
                let episode = self.shortest_entry(space, found.id);
                let size = self.episodes()[episode].policy.len() as i32;
                let distance = (found.squared_distance / dims).sqrt();
                InverseChoice {
                    episode,
                    performance: distance.max(PERFORMANCE_FLOOR) * GAMMA.powi(size),
                }
            })
            .min_by(|a, b| {
                a.performance
                    .total_cmp(&b.performance)
                    .then(a.episode.cmp(&b.episode))
            })
    }

    /// The policy L(w), if the space was reached.
    pub fn inverse_policy(&self, space: usize, point: &[Real]) -> Option<&ComplexPolicy> {
        self.inverse(space, point)
            .map(|choice| &self.episodes()[choice.episode].policy)
    }

    /// The best achievable performance for a target (the inverse model's), or `None`.
    pub fn best_performance(&self, space: usize, point: &[Real]) -> Option<Real> {
        self.inverse(space, point).map(|choice| choice.performance)
    }

    /// Algorithm 1: each step's outcome is replaced by the nearest reached outcome of its
    /// space, and the policy is the concatenation of L at those outcomes. `None` if a step's
    /// space was never reached.
    pub fn adapt(&self, procedure: &Procedure) -> Option<ComplexPolicy> {
        let mut primitives = Vec::new();
        for step in &procedure.0 {
            let (known, _) = self.nearest_outcome(step.space, &step.point)?;
            let policy = self.inverse_policy(step.space, &known)?;
            primitives.extend(policy.primitives().iter().cloned());
        }
        Some(ComplexPolicy(primitives))
    }
}
