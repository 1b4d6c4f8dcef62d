//! The inverse model L (SPEC 2.1) and procedure adaptation (SPEC 2.2, the paper's
//! Algorithm 1), on top of the memory. L compares the whole memory by default, or the k
//! nearest entries ([`InverseRule`]); both count distances below 1% as 1%.

use smallvec::SmallVec;

use crate::learner::inverse_rule::InverseRule;
use crate::learner::memory::Memory;
use crate::math::Real;
use crate::procedure::Procedure;
use crate::world::ComplexPolicy;

/// gamma of the performance d * gamma^n: how much each primitive more costs. It belongs to
/// L only: the interest model measures progress on the plain distance (SPEC 2.5).
pub const GAMMA: Real = 1.2;
/// The least distance the inverse model's performance counts (normalised units); L only.
///
/// With perf = d * gamma^n, a policy that reached the target exactly (d = 0) is as good as
/// any, whatever its size. Procedure adaptation asks L at exactly reached outcomes, and
/// repeated demonstrations and adapted procedures reach the same points again and again,
/// so among the nearest entries the exact ones would always win, the longest
/// procedure-built policy as readily as a single primitive 1 mm away, and adapted
/// policies would grow without bound. Counting distances below 1% of the space as 1% lets
/// gamma^n prefer the shorter of near-equal policies, as the paper intends.
pub const PERFORMANCE_FLOOR: Real = 0.01;

/// What L chose for a target.
#[derive(Clone, Debug, PartialEq)]
pub struct InverseChoice {
    /// The episode whose policy is chosen.
    pub episode: usize,
    /// Its performance max(d(w, w_e), 0.01) * gamma^n_e for the target.
    pub performance: Real,
}

impl InverseChoice {
    /// Whether this choice beats `other`: lower performance, then the earlier episode.
    fn beats(&self, other: &InverseChoice) -> bool {
        self.performance < other.performance
            || (self.performance == other.performance && self.episode < other.episode)
    }
}

/// The performance of an entry at normalised distance `distance` with `size` primitives.
fn performance(distance: Real, size: usize) -> Real {
    distance.max(PERFORMANCE_FLOOR) * GAMMA.powi(size as i32)
}

impl Memory {
    /// L(w) under the memory's rule ([`Memory::inverse_rule`]): the entry of lowest
    /// performance max(d, 0.01) * gamma^n (ties: the earlier episode) among the k nearest
    /// entries or the whole memory; `None` if the space is empty.
    pub fn inverse(&self, space: usize, point: &[Real]) -> Option<InverseChoice> {
        match self.inverse_rule() {
            InverseRule::Nearest { k } => self.inverse_among_nearest(space, point, k),
            InverseRule::WholeMemory => self.inverse_over_whole_memory(space, point),
        }
    }

    /// SPEC 2.1: the lowest performance among the entries whose outcomes are the `k`
    /// nearest to w. Distinct outcomes are taken nearest first until they hold `k` entries
    /// (an outcome reached by several episodes counts once per episode); every entry of a
    /// distinct outcome is at the same distance, so its best is its shortest policy.
    fn inverse_among_nearest(
        &self,
        space: usize,
        point: &[Real],
        k: usize,
    ) -> Option<InverseChoice> {
        let spec = &self.spaces()[space];
        let unit = spec.normalise(point);
        let dims = spec.dims() as Real;
        let index = self.outcome_index(space);
        let mut best: Option<InverseChoice> = None;
        let mut counted = 0;
        // k distinct outcomes hold at least k entries, so the walk ends among them.
        for found in index.nearest(&unit, k.max(1)) {
            let (size, episode) = self.shortest_entry(space, found.id);
            let choice = InverseChoice {
                episode,
                performance: performance((found.squared_distance / dims).sqrt(), size),
            };
            if best.as_ref().is_none_or(|b| choice.beats(b)) {
                best = Some(choice);
            }
            counted += index.entries(found.id).len();
            if counted >= k {
                break;
            }
        }
        best
    }

    /// The exact minimum over the whole memory. The best entry of each policy size is its
    /// nearest outcome, so this takes one nearest-neighbour query per size, smallest first,
    /// stopping once 0.01 * gamma^n cannot beat the best found.
    fn inverse_over_whole_memory(&self, space: usize, point: &[Real]) -> Option<InverseChoice> {
        let spec = &self.spaces()[space];
        let unit = spec.normalise(point);
        let dims = spec.dims() as Real;
        let mut best: Option<InverseChoice> = None;
        for (size, index) in self.indices_by_size(space) {
            if best
                .as_ref()
                .is_some_and(|b| b.performance <= performance(0.0, size))
            {
                break;
            }
            let Some(found) = index.nearest_one(&unit) else {
                continue;
            };
            let choice = InverseChoice {
                episode: index.entries(found.id)[0],
                performance: performance((found.squared_distance / dims).sqrt(), size),
            };
            if best.as_ref().is_none_or(|b| choice.beats(b)) {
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

    /// Algorithm 1: each step's outcome is replaced by the nearest reached outcome of its
    /// space, and the policy is the concatenation of L at those outcomes. `None` if a step's
    /// space was never reached.
    pub fn adapt(&self, procedure: &Procedure) -> Option<ComplexPolicy> {
        let mut policies: SmallVec<[&ComplexPolicy; 4]> = SmallVec::new();
        for step in &procedure.0 {
            let (known, _) = self.nearest_outcome(step.space, &step.point)?;
            policies.push(self.inverse_policy(step.space, &known)?);
        }
        // The memory's policies all have the world's primitive size (a save's are checked).
        ComplexPolicy::from_primitives(policies.into_iter().flat_map(ComplexPolicy::primitives))
            .ok()
    }
}

#[cfg(test)]
#[path = "inverse_tests.rs"]
mod tests;
