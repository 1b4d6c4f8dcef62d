//! How hard `sgim demos` searches: the full budget that made the committed sets, and a
//! quick one for tests and first trials on a new arm.
//!
//! The full budget takes minutes on the YuMi (about 380 s for seed 0) because the two
//! picks are refined from eight searches each against 24 noise draws, and every kept
//! demonstration is repeated 50 times under mimicry's noise (the scenario's, which the
//! budget carries). The quick budget keeps the
//! same steps (search, refinement, margin check) with much less of each and a few
//! demonstrations per teacher, so that a scenario's sets are made in seconds: enough for
//! a learner to run with, not for an experiment.

use crate::math::Real;
use crate::teacher::policy_teacher::{DEFAULT_MIMICRY_NOISE, POLICY_TEACHERS};
use crate::teacher::robust_touch::{PICK_BUDGET, RefineBudget, TOUCH_BUDGET};
use crate::teacher::touch_search::SearchSettings;

/// Noisy repetitions each built demonstration is tried with (SPEC 2.4's margin).
pub const MARGIN_REPETITIONS: usize = 50;
/// Searches whose solutions are refined for a pick, the most robust kept.
pub const PICK_STARTS: usize = 8;
/// Searches tried per aim before its candidate is given up.
pub const ATTEMPTS: usize = 3;

/// The budget of a generation (see the module docs).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct GenerationBudget {
    /// Demonstrations per teacher, in `POLICY_TEACHERS` order (0, 1, 2, 34).
    pub counts: [usize; 4],
    /// Candidates PolicyTeacher34 prepares per demonstration it needs.
    pub candidates_per_demo: usize,
    /// Searches whose solutions are refined for a pick, the most robust kept.
    pub pick_starts: usize,
    /// Searches tried per aim (per pick start) before its candidate is given up.
    pub attempts: usize,
    /// Most primitives one touch search evaluates.
    pub search_evaluations: usize,
    /// Seeds with random weights each touch search adds to its IK seeds.
    pub random_seeds: usize,
    /// Refinement of a pick against mimicry's noise.
    pub pick_refine: RefineBudget,
    /// Refinement of a place or a single touch.
    pub touch_refine: RefineBudget,
    /// Noisy repetitions each built demonstration is tried with (SPEC 2.4's margin).
    pub margin_repetitions: usize,
    /// The mimicry noise (normalised sigma) the touches are refined against and the
    /// demonstrations selected under: the scenario's `learner.mimicry_noise`
    /// ([`Self::at_noise`]).
    pub mimicry_noise: Real,
}

impl GenerationBudget {
    /// The budget of the committed sets (`assets/demos/`, SPEC 2.4's counts).
    pub fn full() -> Self {
        let search = SearchSettings::default();
        Self {
            counts: POLICY_TEACHERS.map(|t| t.3),
            candidates_per_demo: 3,
            pick_starts: PICK_STARTS,
            attempts: ATTEMPTS,
            search_evaluations: search.evaluations,
            random_seeds: search.random_seeds,
            pick_refine: PICK_BUDGET,
            touch_refine: TOUCH_BUDGET,
            margin_repetitions: MARGIN_REPETITIONS,
            mimicry_noise: DEFAULT_MIMICRY_NOISE,
        }
    }

    /// This budget making demonstrations for mimicry at `noise`.
    pub fn at_noise(self, noise: Real) -> Self {
        Self {
            mimicry_noise: noise,
            ..self
        }
    }

    /// `sgim demos --quick`: 3, 2, 2 and 2 demonstrations, one search of at most 3,000
    /// primitives per pick, short refinements, 20 noisy repetitions per demonstration.
    pub fn quick() -> Self {
        Self {
            counts: [3, 2, 2, 2],
            candidates_per_demo: 3,
            pick_starts: 1,
            attempts: 2,
            search_evaluations: 3_000,
            random_seeds: 30,
            pick_refine: RefineBudget {
                draws: 8,
                candidates: 120,
            },
            touch_refine: RefineBudget {
                draws: 4,
                candidates: 40,
            },
            margin_repetitions: 20,
            mimicry_noise: DEFAULT_MIMICRY_NOISE,
        }
    }

    /// The touch search's settings under this budget, stopping early at `good_enough`
    /// metres from the target.
    pub fn search_settings(&self, good_enough: crate::math::Real) -> SearchSettings {
        SearchSettings {
            evaluations: self.search_evaluations,
            random_seeds: self.random_seeds,
            good_enough,
            ..SearchSettings::default()
        }
    }
}

impl Default for GenerationBudget {
    fn default() -> Self {
        Self::full()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_full_budget_is_the_one_of_the_committed_sets() {
        let full = GenerationBudget::full();
        assert_eq!(full.counts, [11, 10, 8, 73]);
        assert_eq!(
            (full.pick_refine, full.touch_refine),
            (PICK_BUDGET, TOUCH_BUDGET)
        );
        assert_eq!(full.search_settings(0.002), SearchSettings::default());
    }

    #[test]
    fn the_quick_budget_is_smaller_in_every_part() {
        let (full, quick) = (GenerationBudget::full(), GenerationBudget::quick());
        assert!(quick.counts.iter().zip(full.counts).all(|(q, f)| *q < f));
        assert!(quick.pick_starts < full.pick_starts);
        assert!(quick.search_evaluations < full.search_evaluations);
        assert!(quick.pick_refine.candidates < full.pick_refine.candidates);
        assert!(quick.touch_refine.candidates < full.touch_refine.candidates);
        assert!(quick.margin_repetitions < full.margin_repetitions);
    }
}
