//! Refines a touching primitive so that mimicry's noise keeps its touch near the target: the
//! margin SPEC 2.4 asks of demonstrations (their noisy repetitions must still reach their
//! teacher's space most of the time).
//!
//! Mimicry adds N(0, sigma^2) to every normalised parameter (sigma the scenario's
//! `learner.mimicry_noise`, 0.01 by default); at 0.02 that moves a touch on the YuMi by
//! several centimetres (joint 1's goal alone by 0.059 rad), so the primitive the search
//! finds for a point, exact without noise, picks its object in a minority of repetitions.
//! The refinement is a (1 + lambda) evolution strategy on the expected distance from the
//! noisy touches to the target, over [`NOISE_DRAWS`] fixed noise vectors (common random
//! numbers, so that the cost is deterministic), each distance capped at [`CAP`] and a
//! repetition that does not touch or is cancelled counted as [`CAP`]. The noise-free
//! touch must stay within the aim's tolerance.
//!
//! A tap returns the arm to where its primitive started (SPEC 1.3), and every primitive of a
//! demonstration taps, so every primitive of a demonstration starts from the start
//! posture: its touch does not depend on the primitives before it, and each noisy copy is
//! executed alone.

use rand_chacha::ChaCha8Rng;
use rand_distr::{Distribution, StandardNormal};

use crate::math::Real;
use crate::teacher::touch_search::{SearchSettings, distance, evolve, touch_of};
use crate::world::table::TablePoint;
use crate::world::{ComplexPolicy, Primitive, YumiWorld};

/// How hard a refinement searches: noise vectors the cost is averaged over, and
/// candidates evaluated (each costs `draws + 1` executions).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RefineBudget {
    /// Noise vectors.
    pub draws: usize,
    pub candidates: usize,
}

/// The budget of a place or a single touch, where a few centimetres off still counts.
pub const TOUCH_BUDGET: RefineBudget = RefineBudget {
    draws: 16,
    candidates: 400,
};
/// The budget of a pick, which must land within R of the object: the two picks (one per
/// object) serve every demonstration, so they get a much larger search.
pub const PICK_BUDGET: RefineBudget = RefineBudget {
    draws: 24,
    candidates: 1500,
};
/// Largest distance (metres) a noisy touch counts for: beyond it, a miss is a miss.
pub const CAP: Real = 0.08;
/// How far (metres) a place or a single touch may land from its target and still count:
/// the places keep 9 cm from the other object and 2.5 cm from the edges.
pub const TOUCH_WITHIN: Real = 0.05;
/// Offspring per generation.
const OFFSPRING: usize = 6;
/// Initial mutation step, normalised units.
const INITIAL_STEP: Real = 0.05;
/// Largest mutation step, normalised units.
const MAX_STEP: Real = 0.3;
/// Step at which the refinement ends.
const SMALLEST_STEP: Real = 1e-3;
/// Penalty for a candidate whose noise-free touch leaves the aim's tolerance.
const OFF_TARGET: Real = 1.0;

/// What a refinement aims at: the target, how far the noise-free touch may be from it
/// (`tolerance`), how far a noisy touch may land and still count (`within`), and the
/// noise the touch must survive (mimicry's sigma, normalised units).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct NoisyAim {
    pub target: TablePoint,
    pub tolerance: Real,
    pub within: Real,
    pub noise: Real,
}

/// The refined primitive and its cost: the share of noisy touches farther than `within`
/// plus their mean capped distance over [`CAP`] (lower is better).
#[derive(Clone, Debug, PartialEq)]
pub struct Refined {
    pub primitive: Primitive,
    pub cost: Real,
}

/// Refines `primitive` (which touches within `aim.tolerance` of `aim.target` from the
/// start posture) to bring its noisy touches nearer the target (module docs).
pub fn refine(
    world: &YumiWorld,
    primitive: &Primitive,
    aim: &NoisyAim,
    budget: RefineBudget,
    rng: &mut ChaCha8Rng,
) -> Refined {
    let NoisyAim {
        target,
        tolerance,
        within,
        noise: sigma,
    } = *aim;
    // N(0, s^2) as s times a standard normal: `Normal::new(0, s)`'s draws to the bit.
    let mut noise = || -> Real {
        let z: Real = StandardNormal.sample(rng);
        sigma * z
    };
    let draws: Vec<Vec<Real>> = (0..budget.draws)
        .map(|_| (0..primitive.0.len()).map(|_| noise()).collect())
        .collect();
    let mut cost = |parameters: &[Real]| -> Real {
        // The distance of a copy's touch, `None` when it does not touch the table or is
        // cancelled.
        let touched = |values: Vec<Real>| {
            touch_of(world, &ComplexPolicy::single(Primitive(values)))
                .map(|point| distance(point, target))
        };
        let nominal = touched(parameters.to_vec());
        let penalty = if nominal.is_some_and(|d| d <= tolerance) {
            0.0
        } else {
            OFF_TARGET
        };
        let (mut total, mut missed) = (0.0, 0);
        for draw in &draws {
            let distance = touched(
                parameters
                    .iter()
                    .zip(draw)
                    .map(|(x, n)| (x + n).clamp(-1.0, 1.0))
                    .collect(),
            );
            total += distance.map_or(CAP, |d| d.min(CAP));
            missed += usize::from(distance.is_none_or(|d| d > within));
        }
        let count = draws.len().max(1) as Real;
        penalty + missed as Real / count + total / count / CAP
    };
    // One start, no restart: the search ends when its step collapses.
    let settings = SearchSettings {
        evaluations: budget.candidates,
        offspring: OFFSPRING,
        initial_step: INITIAL_STEP,
        smallest_step: SMALLEST_STEP,
        good_enough: Real::NEG_INFINITY,
        random_seeds: 0,
        max_step: MAX_STEP,
        restart: false,
    };
    let (cost, parameters, _) = evolve(&mut cost, vec![primitive.clone()], &settings, rng);
    Refined {
        primitive: Primitive(parameters),
        cost,
    }
}
