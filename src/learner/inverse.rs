//! The inverse model L (SPEC 2.1) and procedure adaptation (SPEC 2.2, the paper's
//! Algorithm 1), on top of the memory.

use crate::learner::memory::Memory;
use crate::learner::procedure::Procedure;
use crate::math::Real;
use crate::world::ComplexPolicy;

/// gamma of the performance d * gamma^n: how much each primitive more costs.
pub const GAMMA: Real = 1.2;
/// The least distance the inverse model's performance counts (normalised units).
///
/// With perf = d * gamma^n, a policy that reached the target exactly (d = 0) is as good as
/// any, whatever its size; procedure adaptation asks L at exactly reached outcomes, so
/// long procedure-built policies would win there and adapted policies grow without bound.
/// Counting distances below 1% of the space as 1% lets gamma^n prefer the shorter of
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
    /// L(w): the entry of lowest performance max(d, 0.01) * gamma^n over the whole memory
    /// (ties: the earlier episode); `None` if the space is empty.
    ///
    /// A departure from SPEC 2.1, which looks among the 10 nearest outcomes only: as the
    /// memory grows dense, the 10 nearest outcomes of a point are mostly those of long
    /// procedure-built policies, which then crowd out short ones a little further away, and
    /// policy sizes ran away (50 primitives on average after 20,000 episodes of SGIM-PB, and
    /// rising). The best entry of each size is its nearest outcome, so the exact minimum
    /// takes one nearest-neighbour query per policy size, smallest first, stopping once
    /// 0.01 * gamma^n cannot beat the best found.
    pub fn inverse(&self, space: usize, point: &[Real]) -> Option<InverseChoice> {
        let spec = &self.spaces()[space];
        let unit = spec.normalise(point);
        let dims = spec.dims() as Real;
        let mut best: Option<InverseChoice> = None;
        for (size, index) in self.indices_by_size(space) {
            let scale = GAMMA.powi(size as i32);
            if best
                .as_ref()
                .is_some_and(|b| b.performance <= PERFORMANCE_FLOOR * scale)
            {
                break;
            }
            let Some(found) = index.nearest_one(&unit) else {
                continue;
            };
            let distance = (found.squared_distance / dims).sqrt();
            let choice = InverseChoice {
                episode: index.entries(found.id)[0],
                performance: distance.max(PERFORMANCE_FLOOR) * scale,
            };
            let better = best.as_ref().is_none_or(|b| {
                choice.performance < b.performance
                    || (choice.performance == b.performance && choice.episode < b.episode)
            });
            if better {
                best = Some(choice);
            }
        }
        best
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
