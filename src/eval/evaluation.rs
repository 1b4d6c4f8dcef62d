//! How well the learner covers the benchmark (SPEC 2.7), in two modes.
//!
//! The nearest-outcome mode is the paper's: the error of a benchmark point is the normalised
//! distance (SPEC 1.4) to the nearest outcome the learner has reached in its space. It is
//! cheap (no simulation) and run every evaluation period. The execution mode is stricter: it
//! re-executes the inverse model's policy for a seeded sample of points and measures what
//! the world actually reaches, so it also catches policies that do not repeat their outcome
//! (in a noisy world each re-execution draws fresh noise).
//!
//! A space never reached gives every one of its points the error [`UNREACHED_ERROR`], far
//! above any distance between points inside a space (at most 1), so that reaching a space at
//! all shows as the large drop it is in the paper's curves.

use rand::SeedableRng;
use rand::seq::index;
use rand_chacha::ChaCha8Rng;
use serde::{Deserialize, Serialize};

use crate::eval::benchmark::Benchmark;
use crate::learner::memory::Memory;
use crate::math::Real;
use crate::world::{World, evaluation_noise_key};

/// The error of a benchmark point whose space was never reached (or, in the execution mode,
/// not reached by the executed policy), in both the normalised and the raw means.
pub const UNREACHED_ERROR: Real = 5.0;

/// The error of a space the benchmark has no point of: not evaluated (NaN, so that no
/// mean or figure can take it for a perfect 0).
pub const NOT_EVALUATED: Real = Real::NAN;

/// An error as the CSVs write it: empty when not evaluated.
pub fn error_field(error: Real) -> String {
    if error.is_nan() {
        String::new()
    } else {
        error.to_string()
    }
}

/// An error as a person reads it: four decimals, or `n/a` when not evaluated.
pub fn error_text(error: Real) -> String {
    if error.is_nan() {
        "n/a".to_string()
    } else {
        format!("{error:.4}")
    }
}

/// One evaluation of the learner on a benchmark.
///
/// Means are over the benchmark points that belong to the memory's spaces (see
/// [`crate::eval::BenchmarkPoint::fits`]); a space with no such point gets 0.0 rather than
/// NaN, and so does `global` for an empty benchmark, so every value can be written and
/// plotted. Compare a space's mean only with the counts of
/// [`Benchmark::counts_per_space`] in mind.
#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct Evaluation {
    /// The number of episodes the learner had run when evaluated.
    pub episode: usize,
    /// Mean normalised error over all benchmark points.
    pub global: Real,
    /// Mean normalised error per space, in the memory's order of spaces.
    pub per_space: Vec<Real>,
    /// The same means as plain Euclidean distances in each space's own units.
    pub per_space_raw: Vec<Real>,
}

/// Exact equality, number by number to the bit, so that two evaluations of a space that
/// was not evaluated (NaN) are equal, as determinism checks need.
impl PartialEq for Evaluation {
    fn eq(&self, other: &Self) -> bool {
        let same = |a: &[Real], b: &[Real]| {
            a.len() == b.len() && a.iter().zip(b).all(|(x, y)| x.to_bits() == y.to_bits())
        };
        self.episode == other.episode
            && self.global.to_bits() == other.global.to_bits()
            && same(&self.per_space, &other.per_space)
            && same(&self.per_space_raw, &other.per_space_raw)
    }
}

/// Evaluates `memory` on `benchmark` by nearest reached outcome (the paper's mode):
/// a point's error is the normalised distance to the nearest outcome reached in its space,
/// or [`UNREACHED_ERROR`] if the space was never reached.
pub fn evaluate_nearest(memory: &Memory, benchmark: &Benchmark, episode: usize) -> Evaluation {
    let spaces = memory.spaces();
    let mut totals = ErrorTotals::new(spaces.len());
    for point in benchmark.points.iter().filter(|point| point.fits(spaces)) {
        match memory.nearest_outcome(point.space, &point.point) {
            Some((outcome, distance)) => {
                totals.add(point.space, distance, euclidean(&point.point, &outcome));
            }
            None => totals.add(point.space, UNREACHED_ERROR, UNREACHED_ERROR),
        }
    }
    totals.finish(episode)
}

/// Evaluates `memory` by execution (the stricter mode): for up to `sample` benchmark points
/// per space, drawn without replacement by a ChaCha8 generator seeded with `seed` (all of
/// a space's points if it has no more than `sample`), executes the inverse model's policy
/// L(point) in `world` and measures the normalised distance between the point and what the
/// policy reaches in the point's space. The error is [`UNREACHED_ERROR`] when the space was
/// never reached in memory, when the policy was cancelled, or when it does not reach the
/// space. Each execution draws fresh noise, keyed by `seed`, `episode` and the point's index
/// in the benchmark ([`evaluation_noise_key`]), so a noisy world does not replay the noise
/// its remembered outcome had. The same memory, benchmark, sample, seed and episode give the
/// same evaluation.
pub fn evaluate_execution<W: World>(
    memory: &Memory,
    world: &W,
    benchmark: &Benchmark,
    sample: usize,
    seed: u64,
    episode: usize,
) -> Evaluation {
    let spaces = memory.spaces();
    let mut by_space: Vec<Vec<usize>> = vec![Vec::new(); spaces.len()];
    for (number, point) in benchmark.points.iter().enumerate() {
        if point.fits(spaces) {
            by_space[point.space].push(number);
        }
    }
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    let mut totals = ErrorTotals::new(spaces.len());
    for (space, numbers) in by_space.iter().enumerate() {
        let chosen: Vec<usize> = if numbers.len() <= sample {
            numbers.clone()
        } else {
            let mut picks = index::sample(&mut rng, numbers.len(), sample).into_vec();
            picks.sort_unstable();
            picks.into_iter().map(|pick| numbers[pick]).collect()
        };
        for number in chosen {
            let target = &benchmark.points[number].point;
            let reached = memory.inverse_policy(space, target).and_then(|policy| {
                let noise_key = evaluation_noise_key(seed, episode, number);
                let outcome = world.execute_keyed(policy, noise_key);
                if outcome.cancelled.is_some() {
                    return None;
                }
                outcome
                    .point(space)
                    .filter(|reached| reached.len() == target.len())
                    .map(<[Real]>::to_vec)
            });
            match reached {
                Some(reached) => totals.add(
                    space,
                    spaces[space].distance(target, &reached),
                    euclidean(target, &reached),
                ),
                None => totals.add(space, UNREACHED_ERROR, UNREACHED_ERROR),
            }
        }
    }
    totals.finish(episode)
}

/// Plain Euclidean distance in a space's own units.
fn euclidean(a: &[Real], b: &[Real]) -> Real {
    a.iter()
        .zip(b)
        .map(|(x, y)| (x - y) * (x - y))
        .sum::<Real>()
        .sqrt()
}

/// Sums of errors per space, turned into means at the end.
struct ErrorTotals {
    normalised: Vec<Real>,
    raw: Vec<Real>,
    counts: Vec<usize>,
}

impl ErrorTotals {
    fn new(spaces: usize) -> Self {
        Self {
            normalised: vec![0.0; spaces],
            raw: vec![0.0; spaces],
            counts: vec![0; spaces],
        }
    }

    fn add(&mut self, space: usize, normalised: Real, raw: Real) {
        self.normalised[space] += normalised;
        self.raw[space] += raw;
        self.counts[space] += 1;
    }

    fn finish(self, episode: usize) -> Evaluation {
        // A space without benchmark points is not evaluated: NaN, written empty in the
        // CSVs and "n/a" on screen, never an error of 0.
        let mean = |sum: Real, count: usize| {
            if count == 0 {
                NOT_EVALUATED
            } else {
                sum / count as Real
            }
        };
        let total_count: usize = self.counts.iter().sum();
        let global = mean(self.normalised.iter().sum(), total_count);
        Evaluation {
            episode,
            global,
            per_space: self
                .normalised
                .iter()
                .zip(&self.counts)
                .map(|(sum, count)| mean(*sum, *count))
                .collect(),
            per_space_raw: self
                .raw
                .iter()
                .zip(&self.counts)
                .map(|(sum, count)| mean(*sum, *count))
                .collect(),
        }
    }
}

#[cfg(test)]
#[path = "evaluation_tests.rs"]
mod tests;
