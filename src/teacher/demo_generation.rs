//! Generation of the policy teachers' demonstration sets (SPEC 2.4), by IK-seeded
//! optimisation in the simulator.
//!
//! A demonstration is a list of aims (table points with an accepted distance, see
//! [`super::demo_targets`]): one touch for PolicyTeacher0, pick and place for
//! PolicyTeacher1 and 2, pick, place, pick, place for PolicyTeacher34. Its policy is built
//! primitive by primitive: primitive k is searched by
//! [`super::touch_search::search_touch`] with primitives 0..k fixed, so that its touch is
//! exactly the one the world executes (every primitive taps, so each starts from the start
//! posture). Inverse kinematics alone is not enough: a zero-weight primitive from the
//! start posture touches early, near the robot, so the DMP goals and weights are optimised
//! in the simulator.
//!
//! A primitive is accepted when its touch lies within the aim's tolerance (2 cm of an
//! object's centre for a pick, 1 cm of the target for a touch or a place); each search
//! stops early at a tenth of it, and an aim gets [`ATTEMPTS`] searches. The accepted
//! primitive is then refined against mimicry's noise ([`super::robust_touch`]); a pick is
//! refined from [`PICK_STARTS`] searches and the most robust kept. Found touches are
//! cached by aim, so the two picks serve every demonstration.
//!
//! Each teacher tries an ordered list of candidate demonstrations, longer than it needs,
//! and keeps the first that can be built, reach all the teacher's spaces, and reach them
//! in at least [`MIMICRY_MARGIN`] of [`MARGIN_REPETITIONS`] noisy repetitions; when too
//! few pass, the most robust of the others make up the count. Every candidate draws from
//! its own generator, seeded from the seed, the teacher and the candidate's index: a seed
//! gives the same sets on every run. `sgim demos` prints each teacher's measured share.

use std::collections::HashMap;
use std::path::Path;

use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;

use crate::math::Real;
pub use crate::teacher::demo_targets::Aim;
use crate::teacher::demo_targets::{double_moves, moves, single_touches};
use crate::teacher::generation_budget::GenerationBudget;
pub use crate::teacher::generation_budget::{ATTEMPTS, MARGIN_REPETITIONS, PICK_STARTS};
pub use crate::teacher::generation_report::{Failure, GenerationReport};
pub use crate::teacher::policy_teacher::{POLICY_TEACHERS, TeacherEntry};
use crate::teacher::robust_touch::{NoisyAim, TOUCH_WITHIN, refine};
use crate::teacher::touch_search::{Touch, distance, search_touch, touch_of};
use crate::teacher::{Demo, DemoSet};
use crate::world::yumi_world::YUMI_SPACE_NAMES;
use crate::world::{ComplexPolicy, World, YumiWorld};

/// The share of noisy repetitions that must reach every space of its teacher for a
/// demonstration to be kept; above the 70% the teacher must reach overall, since the
/// figure is measured on 50 repetitions only (the share `sgim demos` reports is measured
/// again on [`super::mimicry_measure::MIMICRY_REPETITIONS`], with other draws).
pub const MIMICRY_MARGIN: Real = 0.8;
/// Share of an aim's tolerance at which its search stops early.
const GOOD_ENOUGH: Real = 0.1;

/// The share of `repetitions` noisy repetitions of `policy` (mimicry's N(0, noise^2) in
/// normalised units, SPEC 2.3) that reach every space of `wanted`.
pub fn mimicry_share(
    world: &YumiWorld,
    policy: &ComplexPolicy,
    wanted: &[usize],
    (noise, repetitions): (Real, usize),
    rng: &mut ChaCha8Rng,
) -> Real {
    let reached = (0..repetitions)
        .filter(|_| {
            let outcome = world.execute(&policy.perturbed(noise, rng));
            wanted.iter().all(|&s| outcome.points[s].is_some())
        })
        .count();
    reached as Real / repetitions.max(1) as Real
}

/// The four policy teachers' sets, in [`POLICY_TEACHERS`] order, generated from `seed`
/// with the full budget.
pub fn generate_demo_sets(world: &YumiWorld, seed: u64) -> Vec<DemoSet> {
    generate_demo_sets_reported(world, seed, &GenerationBudget::full()).0
}

/// The four sets generated from `seed` under `budget`, with the report of how it went.
pub fn generate_demo_sets_reported(
    world: &YumiWorld,
    seed: u64,
    budget: &GenerationBudget,
) -> (Vec<DemoSet>, GenerationReport) {
    let table = world.table();
    let mut report = GenerationReport::default();
    let candidates: [Vec<Vec<Aim>>; 4] = [
        single_touches(table),
        moves(table, 0),
        moves(table, 1),
        double_moves(world, budget.counts[3] * budget.candidates_per_demo),
    ];
    let mut cache = TouchCache::new();
    let sets = POLICY_TEACHERS
        .iter()
        .zip(candidates)
        .enumerate()
        .map(|(index, (entry, candidates))| {
            let (name, file, spaces, _) = *entry;
            let entry = (name, file, spaces, budget.counts[index]);
            let tag = seed ^ ((index as u64 + 1) << 48);
            let demos = fill(
                world,
                &entry,
                &candidates,
                tag,
                budget,
                &mut report,
                &mut cache,
            );
            DemoSet {
                teacher: name.to_string(),
                spaces: spaces.iter().map(|s| s.to_string()).collect(),
                demos,
            }
        })
        .collect();
    (sets, report)
}

/// Writes each set as pretty RON to its [`POLICY_TEACHERS`] file name in `folder`
/// (created if needed); a set of another teacher goes to `<teacher>.ron`.
pub fn write_demo_sets(sets: &[DemoSet], folder: &Path) -> std::io::Result<()> {
    std::fs::create_dir_all(folder)?;
    for set in sets {
        let file = POLICY_TEACHERS
            .iter()
            .find(|t| t.0 == set.teacher)
            .map(|t| t.1.to_string())
            .unwrap_or_else(|| format!("{}.ron", set.teacher));
        let text = ron::ser::to_string_pretty(set, ron::ser::PrettyConfig::default())
            .map_err(std::io::Error::other)?;
        std::fs::write(folder.join(file), text)?;
    }
    Ok(())
}

/// Builds the policy making `aims` in order, primitive by primitive, with the full
/// budget; on failure, the index of the aim not reached and the best distance found for
/// it. The accepted distances and the evaluations are added to `report`.
pub fn demo_policy(
    world: &YumiWorld,
    aims: &[Aim],
    rng: &mut ChaCha8Rng,
    report: &mut GenerationReport,
    cache: &mut TouchCache,
) -> Result<ComplexPolicy, (usize, Option<Real>)> {
    demo_policy_within(world, aims, &GenerationBudget::full(), rng, report, cache)
}

/// [`demo_policy`] under `budget`.
pub fn demo_policy_within(
    world: &YumiWorld,
    aims: &[Aim],
    budget: &GenerationBudget,
    rng: &mut ChaCha8Rng,
    report: &mut GenerationReport,
    cache: &mut TouchCache,
) -> Result<ComplexPolicy, (usize, Option<Real>)> {
    let mut policy = ComplexPolicy::default();
    let mut errors = Vec::with_capacity(aims.len());
    for (step, aim) in aims.iter().enumerate() {
        let touch = aimed_touch(world, &policy, aim, budget, rng, report, cache)
            .map_err(|best| (step, best))?;
        errors.push((aim.is_pick(), touch.error));
        // Found after `policy` by the search, so of its size: never refused.
        policy
            .push(&touch.primitive.0)
            .map_err(|_| (step, Some(touch.error)))?;
    }
    for (pick, error) in errors {
        if pick {
            report.pick_errors.push(error);
        } else {
            report.touch_errors.push(error);
        }
    }
    Ok(policy)
}

/// Touches already found and refined, by aim: every primitive of a demonstration starts
/// from the start posture (each taps), so an aim's primitive serves every demonstration
/// that has it (the picks of an object's start, above all).
pub type TouchCache = HashMap<[u64; 3], Touch>;

/// Up to [`ATTEMPTS`] searches for a primitive after `prefix` touching within the aim's
/// tolerance, then refined against mimicry's noise ([`super::robust_touch`]); on failure,
/// the best distance found, if some search touched the table.
fn aimed_touch(
    world: &YumiWorld,
    prefix: &ComplexPolicy,
    aim: &Aim,
    budget: &GenerationBudget,
    rng: &mut ChaCha8Rng,
    report: &mut GenerationReport,
    cache: &mut TouchCache,
) -> Result<Touch, Option<Real>> {
    let key = [
        aim.target[0].to_bits(),
        aim.target[1].to_bits(),
        aim.tolerance.to_bits(),
    ];
    if let Some(touch) = cache.get(&key) {
        return Ok(touch.clone());
    }
    let settings = budget.search_settings(aim.tolerance * GOOD_ENOUGH);
    // A pick is refined from several searches' solutions and the most robust is kept (it
    // serves every demonstration of its object); a place or a touch from the first.
    let (starts, refine_budget, within) = if aim.is_pick() {
        (
            budget.pick_starts,
            budget.pick_refine,
            world.table().object_radius,
        )
    } else {
        (1, budget.touch_refine, TOUCH_WITHIN)
    };
    let mut best: Option<Real> = None;
    let mut kept: Option<(Real, Touch)> = None;
    let mut refined_starts = 0;
    for _ in 0..budget.attempts * starts {
        if refined_starts == starts {
            break;
        }
        let found = search_touch(world, prefix, aim.target, &settings, rng);
        report.evaluations += found.as_ref().map_or(0, |t| t.evaluations);
        match found {
            Some(touch) if touch.error <= aim.tolerance => {
                let noisy = NoisyAim {
                    target: aim.target,
                    tolerance: aim.tolerance,
                    within,
                    noise: budget.mimicry_noise,
                };
                let refined = refine(world, &touch.primitive, &noisy, refine_budget, rng);
                let mut policy = prefix.clone();
                // A refined primitive keeps its size: the push is never refused.
                let reached = policy
                    .push(&refined.primitive.0)
                    .ok()
                    .and_then(|()| touch_of(world, &policy));
                let candidate = match reached {
                    Some(reached) if distance(reached, aim.target) <= aim.tolerance => Touch {
                        primitive: refined.primitive,
                        reached,
                        error: distance(reached, aim.target),
                        evaluations: touch.evaluations,
                    },
                    _ => touch,
                };
                refined_starts += 1;
                if kept.as_ref().is_none_or(|k| refined.cost < k.0) {
                    kept = Some((refined.cost, candidate));
                }
            }
            Some(touch) => best = Some(best.map_or(touch.error, |b| b.min(touch.error))),
            None => {}
        }
    }
    match kept {
        Some((_, touch)) => {
            cache.insert(key, touch.clone());
            Ok(touch)
        }
        None => Err(best),
    }
}

/// The first `count` candidates that can be built, reach every space of `spaces` and keep
/// reaching them under mimicry's noise at least [`MIMICRY_MARGIN`] of the time; when too
/// few do, the best of the others by that share make up the count.
fn fill(
    world: &YumiWorld,
    &(teacher, _, spaces, count): &TeacherEntry,
    candidates: &[Vec<Aim>],
    tag: u64,
    budget: &GenerationBudget,
    report: &mut GenerationReport,
    cache: &mut TouchCache,
) -> Vec<Demo> {
    let wanted: Vec<usize> = spaces
        .iter()
        .filter_map(|s| YUMI_SPACE_NAMES.iter().position(|n| n == s))
        .collect();
    // Each built demonstration with its mimicry share and the accuracy of its touches.
    let mut demos: Vec<(Demo, Real, GenerationReport)> = Vec::with_capacity(count);
    let mut spares: Vec<(Demo, Real, GenerationReport)> = Vec::new();
    for (index, aims) in candidates.iter().enumerate() {
        if demos.len() == count {
            break;
        }
        let mut rng = ChaCha8Rng::seed_from_u64(tag.wrapping_add(index as u64));
        let mut trial = GenerationReport::default();
        let built = demo_policy_within(world, aims, budget, &mut rng, &mut trial, cache).and_then(
            |policy| {
                let outcome = world.execute(&policy).points;
                if wanted.iter().all(|&s| outcome[s].is_some()) {
                    Ok(Demo { policy, outcome })
                } else {
                    Err((aims.len(), None))
                }
            },
        );
        report.evaluations += trial.evaluations;
        match built {
            Ok(demo) => {
                let share = mimicry_share(
                    world,
                    &demo.policy,
                    &wanted,
                    (budget.mimicry_noise, budget.margin_repetitions),
                    &mut rng,
                );
                if share >= MIMICRY_MARGIN {
                    demos.push((demo, share, trial));
                } else {
                    spares.push((demo, share, trial));
                }
            }
            Err((step, best)) => report.failed.push(Failure {
                teacher: teacher.to_string(),
                aims: aims.clone(),
                step,
                best,
            }),
        }
    }
    let below = count.saturating_sub(demos.len()).min(spares.len());
    spares.sort_by(|a, b| b.1.total_cmp(&a.1));
    demos.extend(spares.into_iter().take(below));
    if demos.len() < count {
        report
            .missing
            .push((teacher.to_string(), count - demos.len()));
    }
    let share = demos.iter().map(|d| d.1).sum::<Real>() / demos.len().max(1) as Real;
    report.mimicry.push((teacher.to_string(), share, below));
    demos
        .into_iter()
        .map(|(demo, _, trial)| {
            report.touch_errors.extend(trial.touch_errors);
            report.pick_errors.extend(trial.pick_errors);
            demo
        })
        .collect()
}
