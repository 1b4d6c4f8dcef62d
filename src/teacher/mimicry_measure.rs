//! Mimicry measured (SPEC 2.4): the share of noisy repetitions of a teacher's
//! demonstrations that still reach every one of its spaces. A demonstration is only useful
//! if its repetition under the scenario's noise reaches its space most of the time: at
//! least [`MIMICRY_FLOOR`] for every teacher, over at least [`MIMICRY_REPETITIONS`]
//! repetitions of every demonstration (selection on fewer overstates the share: the
//! generation's own 50-repetition margin is not this figure).
//!
//! Each demonstration draws its noise from its own generator, seeded from the seed, the
//! teacher and the demonstration, so the figure does not depend on how the work is shared
//! between threads. At noise 0 a repetition is the demonstration itself (the YuMi world is
//! deterministic), so it is executed once.

use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;
use serde::Serialize;

use crate::math::Real;
use crate::teacher::demo_generation::mimicry_share;
use crate::teacher::demo_set::DemoSet;
use crate::world::{World, YumiWorld};

/// Noisy repetitions of every demonstration a measurement makes (SPEC 2.4's "at least
/// 400").
pub const MIMICRY_REPETITIONS: usize = 400;
/// The share every teacher must reach (SPEC 2.4).
pub const MIMICRY_FLOOR: Real = 0.7;
/// The noises `sgim check --mimicry` measures besides the scenario's: the paper's literal
/// repetition, a quieter one, the default and the old 0.02.
pub const CHECKED_NOISES: [Real; 4] = [0.0, 0.005, 0.01, 0.02];

/// One teacher's share at one noise.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct TeacherMimicry {
    /// The teacher, e.g. `PolicyTeacher34`.
    pub teacher: String,
    /// The share of all its repetitions that reach every one of its spaces.
    pub share: Real,
    /// The lowest share of one of its demonstrations.
    pub weakest: Real,
    /// Its demonstrations.
    pub demos: usize,
    /// Repetitions of each (1 at noise 0).
    pub repetitions: usize,
}

impl TeacherMimicry {
    /// Whether the teacher reaches [`MIMICRY_FLOOR`].
    pub fn enough(&self) -> bool {
        self.share >= MIMICRY_FLOOR
    }
}

/// Each set's share over `repetitions` noisy repetitions (N(0, noise^2) on every
/// normalised parameter) of every one of its demonstrations, in the sets' order, the work
/// shared among up to `threads` threads. A set's spaces are found by name among the
/// world's; a set naming none of them reaches nothing.
pub fn measure_mimicry(
    world: &YumiWorld,
    sets: &[DemoSet],
    noise: Real,
    repetitions: usize,
    (seed, threads): (u64, usize),
) -> Vec<TeacherMimicry> {
    let repetitions = if noise == 0.0 { 1 } else { repetitions.max(1) };
    // One job per demonstration: (set, demonstration, its spaces).
    let jobs: Vec<(usize, usize, Vec<usize>)> = sets
        .iter()
        .enumerate()
        .flat_map(|(s, set)| {
            let wanted = wanted_spaces(world, set);
            (0..set.demos.len()).map(move |d| (s, d, wanted.clone()))
        })
        .collect();
    let threads = threads.clamp(1, jobs.len().max(1));
    // Dealt round-robin, not in blocks: PolicyTeacher34's long demonstrations come last
    // and would all fall to one thread.
    let shares: Vec<Real> = std::thread::scope(|scope| {
        let handles: Vec<_> = (0..threads)
            .map(|t| {
                let jobs = &jobs;
                scope.spawn(move || {
                    jobs.iter()
                        .skip(t)
                        .step_by(threads)
                        .map(|(s, d, wanted)| {
                            let tag = ((*s as u64) << 32) | *d as u64;
                            let mut rng = ChaCha8Rng::seed_from_u64(seed ^ tag);
                            let policy = &sets[*s].demos[*d].policy;
                            if wanted.is_empty() {
                                return 0.0;
                            }
                            mimicry_share(world, policy, wanted, (noise, repetitions), &mut rng)
                        })
                        .collect::<Vec<Real>>()
                })
            })
            .collect();
        let parts: Vec<Vec<Real>> = handles
            .into_iter()
            // A measuring thread that panicked is a defect: said, not counted as misses.
            .map(|h| {
                h.join()
                    .unwrap_or_else(|panic| std::panic::resume_unwind(panic))
            })
            .collect();
        (0..jobs.len())
            .map(|j| parts[j % threads].get(j / threads).copied().unwrap_or(0.0))
            .collect()
    });
    let mut next = shares.iter();
    sets.iter()
        .map(|set| {
            let own: Vec<Real> = next.by_ref().take(set.demos.len()).copied().collect();
            TeacherMimicry {
                teacher: set.teacher.clone(),
                share: own.iter().sum::<Real>() / own.len().max(1) as Real,
                weakest: own.iter().copied().fold(Real::INFINITY, Real::min).min(1.0),
                demos: own.len(),
                repetitions,
            }
        })
        .collect()
}

/// The world's indices of the set's spaces.
fn wanted_spaces(world: &YumiWorld, set: &DemoSet) -> Vec<usize> {
    set.spaces
        .iter()
        .filter_map(|name| world.spaces().iter().position(|s| &s.name == name))
        .collect()
}
