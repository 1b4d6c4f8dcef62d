//! One primitive that touches a chosen table point, found by IK-seeded optimisation in the
//! simulator.
//!
//! A primitive whose DMPs go straight (zero weights) to an inverse-kinematics posture below
//! the target rarely touches the target: the joint-space line sweeps the tip down early,
//! near the robot. In a DMP each joint's first acceleration is (g - x0)(K + w),
//! so the weights set which joints lead and which lag, and with the goals they shape the
//! path. The search therefore optimises all 14 normalised parameters in the simulator:
//!
//! 1. Seeds: zero-weight primitives to IK postures 1 to 6 cm below the target and 2 and
//!    5 cm above it, solved from the posture the prefix ends in, from the start posture and
//!    from a posture 8 cm above the target; then [`SearchSettings::random_seeds`] copies
//!    of them with uniformly random weights. The random weights matter most: without them
//!    about a quarter of the searches for object 1 stall 2 to 5 cm from it.
//! 2. A (1 + lambda) evolution strategy with a multiplicative step-size rule starts from the
//!    cheapest seed and restarts from the next one when its step collapses. Its cost
//!    ([`touch_cost`]) is tiered: the distance from the touch to the target for a primitive
//!    that touches; 1 and more for one that does not touch (so seeds above the target are
//!    lowered onto it); 10 more for a cancelled policy.
//!
//! A CMA-ES was tried in place of the (1 + lambda) strategy and stalled more often on this
//! cost, whose touch point jumps where the path first grazes the surface. Every primitive
//! is evaluated by executing the whole prefix before it (about 25 microseconds a
//! primitive), so what is optimised is exactly what the world executes. The random numbers
//! come from the caller's seeded generator: the search is deterministic.

use rand::Rng;
use rand_chacha::ChaCha8Rng;

use crate::math::{Point3, Real};
use crate::world::inverse_kinematics::{IkSettings, solve_tip};
use crate::world::table::TablePoint;
use crate::world::trace::ExecutionTrace;
use crate::world::{ComplexPolicy, Primitive, YumiWorld};

/// Cost added when the policy is cancelled (collision or blocked table).
const CANCELLED: Real = 10.0;
/// Cost of a primitive that does not touch the surface (plus how far it stays from the
/// target).
const NO_TOUCH: Real = 1.0;
/// Depths below the surface (metres) of the IK seeds' goal postures; the negative ones,
/// heights above it, seed primitives that lift off without touching.
const SEED_DEPTHS: [Real; 5] = [0.01, 0.03, 0.06, -0.02, -0.05];
/// Height (metres) of the posture above the target that also seeds the IK.
const ABOVE: Real = 0.08;
/// Largest mutation step, normalised units.
const MAX_STEP: Real = 0.5;

/// Budget and steps of the evolution strategy.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SearchSettings {
    /// Most primitives evaluated per search.
    pub evaluations: usize,
    /// Offspring per generation.
    pub offspring: usize,
    /// Initial mutation step, normalised units.
    pub initial_step: Real,
    /// Step below which the search restarts from the next seed.
    pub smallest_step: Real,
    /// Distance to the target (metres) at which the search stops early.
    pub good_enough: Real,
    /// Extra seeds: IK seeds with uniformly random weights.
    pub random_seeds: usize,
    /// Largest mutation step, normalised units.
    pub max_step: Real,
    /// Whether a collapsed step restarts from the next seed (else the search ends).
    pub restart: bool,
}

impl Default for SearchSettings {
    fn default() -> Self {
        Self {
            evaluations: 20_000,
            offspring: 10,
            initial_step: 0.2,
            smallest_step: 2e-3,
            good_enough: 0.002,
            random_seeds: 300,
            max_step: MAX_STEP,
            restart: true,
        }
    }
}

/// A primitive found by the search and where it touches.
#[derive(Clone, Debug, PartialEq)]
pub struct Touch {
    pub primitive: Primitive,
    /// Where it touches the table, table coordinates.
    pub reached: TablePoint,
    /// Distance from the target, metres.
    pub error: Real,
    /// Primitives evaluated by the search.
    pub evaluations: usize,
}

/// Searches a primitive that, executed after `prefix`, touches the table within
/// `tolerance` metres of `target` without cancelling the policy; `None` if the budget runs
/// out first.
pub fn touch_primitive(
    world: &YumiWorld,
    prefix: &ComplexPolicy,
    target: TablePoint,
    tolerance: Real,
    settings: &SearchSettings,
    rng: &mut ChaCha8Rng,
) -> Option<Touch> {
    search_touch(world, prefix, target, settings, rng).filter(|t| t.error <= tolerance)
}

/// The best primitive the search finds after `prefix` for `target`, however far from it,
/// if it touches the table without cancelling the policy.
pub fn search_touch(
    world: &YumiWorld,
    prefix: &ComplexPolicy,
    target: TablePoint,
    settings: &SearchSettings,
    rng: &mut ChaCha8Rng,
) -> Option<Touch> {
    let from = end_posture(world, prefix);
    let mut seeds = seed_primitives(world, &from, target);
    if seeds.is_empty() {
        return None;
    }
    add_random_weights(&mut seeds, settings.random_seeds, rng);
    // The seeds come from the world's `primitive_to`, as the prefix's primitives did: a
    // prefix of another size makes no policy, and no touch.
    let mut policy = prefix.clone();
    policy.push(&seeds[0].0).ok()?;
    let mut cost = |parameters: &[Real]| {
        if let Some(last) = policy.last_primitive_mut() {
            last.copy_from_slice(parameters);
        }
        touch_cost(world, &policy, target)
    };
    let (_, best, evaluations) = evolve(&mut cost, seeds, settings, rng);
    let mut policy = prefix.clone();
    policy.push(&best).ok()?;
    let reached = touch_of(world, &policy)?;
    Some(Touch {
        primitive: Primitive(best),
        reached,
        error: distance(reached, target),
        evaluations,
    })
}

/// The (1 + lambda) evolution strategy: starts from the cheapest seed, grows the step by
/// 1.5 after a generation that improved on the parent and shrinks it by 0.85 otherwise,
/// and restarts from the next seed in cost order when the step collapses (or ends, without
/// [`SearchSettings::restart`]). Returns the best cost and parameters found and the
/// evaluations spent.
pub fn evolve(
    cost: &mut impl FnMut(&[Real]) -> Real,
    seeds: Vec<Primitive>,
    settings: &SearchSettings,
    rng: &mut ChaCha8Rng,
) -> (Real, Vec<Real>, usize) {
    let mut ranked: Vec<(Real, Vec<Real>)> = seeds
        .into_iter()
        .map(|seed| (cost(&seed.0), seed.0))
        .collect();
    ranked.sort_by(|a, b| a.0.total_cmp(&b.0));
    let mut spent = ranked.len();
    let (mut best, mut parent) = (ranked[0].clone(), ranked[0].clone());
    let (mut next_seed, mut step) = (1, settings.initial_step);
    let mut child = vec![0.0; parent.1.len()];
    while spent < settings.evaluations && best.0 > settings.good_enough {
        let mut generation: Option<(Real, Vec<Real>)> = None;
        for _ in 0..settings.offspring {
            for (value, base) in child.iter_mut().zip(&parent.1) {
                *value = (base + step * gaussian(rng)).clamp(-1.0, 1.0);
            }
            let value = cost(&child);
            if generation.as_ref().is_none_or(|g| value < g.0) {
                generation = Some((value, child.clone()));
            }
        }
        spent += settings.offspring;
        match generation {
            Some(better) if better.0 < parent.0 => {
                parent = better;
                step = (step * 1.5).min(settings.max_step);
            }
            _ => step *= 0.85,
        }
        if parent.0 < best.0 {
            best = parent.clone();
        }
        if step < settings.smallest_step {
            if !settings.restart {
                break;
            }
            parent = ranked[next_seed % ranked.len()].clone();
            next_seed += 1;
            step = settings.initial_step;
        }
    }
    (best.0, best.1, spent)
}

/// The table point where the last primitive of `policy` touches, if the policy is not
/// cancelled and that primitive touches the table.
pub fn touch_of(world: &YumiWorld, policy: &ComplexPolicy) -> Option<TablePoint> {
    let (outcome, trace) = world.execute_traced(policy, ExecutionTrace::default());
    if outcome.cancelled.is_some() || trace.primitives.len() != policy.len() {
        return None;
    }
    trace.primitives.last()?.touch.as_ref()?.on_table
}

/// The cost the search minimises for `policy`'s last primitive, in tiers (lower is
/// better): the distance from its touch point to `target` (below 1) for a primitive that
/// touches; 1 plus the lowest tip height above the surface and the horizontal distance
/// from there to the target for one that does not; 10 more for a cancelled policy.
pub fn touch_cost(world: &YumiWorld, policy: &ComplexPolicy, target: TablePoint) -> Real {
    let (outcome, trace) = world.execute_traced(policy, ExecutionTrace::default());
    let penalty = if outcome.cancelled.is_some() {
        CANCELLED
    } else {
        0.0
    };
    let Some(record) = trace.primitives.get(policy.len() - 1) else {
        return 2.0 * CANCELLED;
    };
    match &record.touch {
        Some(touch) => {
            let point = world.table().to_table(touch.at.x, touch.at.y);
            penalty + distance(point, target)
        }
        None => {
            let lowest = record
                .tip_path
                .iter()
                .min_by(|a, b| a.z.total_cmp(&b.z))
                .copied()
                .unwrap_or(Point3::origin());
            let point = world.table().to_table(lowest.x, lowest.y);
            let height = (lowest.z - world.surface_z()).max(0.0);
            penalty + NO_TOUCH + height + distance(point, target)
        }
    }
}

/// The posture the arm is in after `prefix` (the start posture for an empty prefix).
pub fn end_posture(world: &YumiWorld, prefix: &ComplexPolicy) -> Vec<Real> {
    if prefix.is_empty() {
        return world.start_posture().to_vec();
    }
    let (_, trace) = world.execute_traced(prefix, ExecutionTrace::with_postures());
    trace
        .primitives
        .last()
        .and_then(|p| p.postures.last().cloned())
        .unwrap_or_else(|| world.start_posture().to_vec())
}

/// Zero-weight primitives to IK postures below `target`, solved from `from`, from the
/// start posture and from a posture above the target.
fn seed_primitives(world: &YumiWorld, from: &[Real], target: TablePoint) -> Vec<Primitive> {
    let [x, y] = world.table().to_robot(target);
    let surface = world.surface_z();
    let settings = IkSettings::default();
    let mut starts = vec![from.to_vec(), world.start_posture().to_vec()];
    if let Some(above) = solve_tip(world, &Point3::new(x, y, surface + ABOVE), from, &settings) {
        starts.push(above);
    }
    let mut seeds = Vec::new();
    for depth in SEED_DEPTHS {
        for start in &starts {
            if let Some(posture) =
                solve_tip(world, &Point3::new(x, y, surface - depth), start, &settings)
            {
                seeds.push(world.primitive_to(&posture));
            }
        }
    }
    seeds
}

/// Adds `count` copies of the IK seeds (in turn) with uniformly random weights.
fn add_random_weights(seeds: &mut Vec<Primitive>, count: usize, rng: &mut ChaCha8Rng) {
    let ik = seeds.len();
    for k in 0..count {
        let mut seed = seeds[k % ik].clone();
        for weight in seed.0.iter_mut().skip(1).step_by(2) {
            *weight = rng.random_range(-1.0..=1.0);
        }
        seeds.push(seed);
    }
}

/// Euclidean distance between two table points.
pub fn distance(a: TablePoint, b: TablePoint) -> Real {
    (a[0] - b[0]).hypot(a[1] - b[1])
}

/// A standard normal draw (Box-Muller).
fn gaussian(rng: &mut ChaCha8Rng) -> Real {
    let u: Real = 1.0 - rng.random::<Real>();
    let v: Real = rng.random::<Real>();
    (-2.0 * u.ln()).sqrt() * (std::f64::consts::TAU * v).cos()
}
