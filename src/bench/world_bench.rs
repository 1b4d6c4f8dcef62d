//! `sgim bench world`: random primitives from the start posture, the cost of a simulation
//! step against bare forward kinematics, and what random primitives do.

use std::time::Instant;

use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use serde::Serialize;

use crate::math::Real;
use crate::world::kinematics::{ArmPose, forward_kinematics};
use crate::world::trace::ExecutionTrace;
use crate::world::{Cancellation, ComplexPolicy, World, YumiWorld};

/// The figures of one world benchmark (the `--json` keys).
#[derive(Clone, Debug, Serialize)]
pub struct WorldBenchReport {
    /// Random one-primitive policies executed.
    pub primitives: usize,
    /// Simulation steps they took in all.
    pub steps: usize,
    /// Primitives executed per second (untraced, one thread).
    pub primitives_per_second: Real,
    /// Nanoseconds per simulation step (DMP, kinematics, touch and collision tests).
    pub step_ns: Real,
    /// Nanoseconds of bare forward kinematics of the same postures.
    pub fk_ns: Real,
    /// `step_ns / fk_ns`. About 2.0-2.5 on the embedded YuMi: issue 20 asked for 1.6, but a
    /// collision test that only looks at each shape once a step, before testing anything
    /// near, already measured 1.43-1.82 (`docs/performance.md`, "The step's floor"), so the
    /// exhaustive test is kept, every outcome unchanged.
    pub step_to_fk_ratio: Real,
    /// Share of primitives that touched the table.
    pub touch_share: Real,
    /// Share that picked an object up.
    pub pick_share: Real,
    /// Share cancelled by a collision.
    pub collision_share: Real,
}

/// Most primitives the benchmark runs: ten times the default. It keeps every posture the
/// primitives visit for the kinematics pass (about 5.6 KB a primitive on the YuMi), so
/// this bounds it near 1.1 GB.
pub const MAX_PRIMITIVES: usize = 200_000;

/// Runs the benchmark on `count` random primitives drawn from `seed`.
pub fn bench_world(world: &YumiWorld, count: usize, seed: u64) -> WorldBenchReport {
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    let dims = world.primitive_dims();
    let policies: Vec<ComplexPolicy> = (0..count)
        .map(|_| ComplexPolicy::from_fn(1, dims, || rng.random_range(-1.0..=1.0)))
        .collect();

    // Untimed pass: what the primitives do, and the postures they visit.
    let mut steps = 0;
    let (mut touched, mut picked, mut collided) = (0, 0, 0);
    let mut postures: Vec<Real> = Vec::new();
    for policy in &policies {
        let (outcome, trace) = world.execute_traced(policy, ExecutionTrace::with_postures());
        steps += trace.steps();
        touched += usize::from(trace.touched_table());
        picked += usize::from(trace.picked());
        collided += usize::from(matches!(
            outcome.cancelled,
            Some(Cancellation::Collision { .. })
        ));
        for primitive in &trace.primitives {
            for posture in &primitive.postures {
                postures.extend_from_slice(posture);
            }
        }
    }

    // Timed: the simulation itself.
    let started = Instant::now();
    let mut reached = 0usize;
    for policy in &policies {
        reached += world.execute(policy).reached_spaces().count();
    }
    let simulation = started.elapsed().as_secs_f64();
    std::hint::black_box(reached);

    // Timed: bare forward kinematics of the same postures.
    let arm = world.arm();
    let mut pose = ArmPose::new(arm.dof());
    let started = Instant::now();
    let mut checksum = 0.0;
    for posture in postures.chunks_exact(arm.dof()) {
        forward_kinematics(arm, std::hint::black_box(posture), &mut pose);
        checksum += pose.tip.z;
    }
    let kinematics = started.elapsed().as_secs_f64();
    std::hint::black_box(checksum);

    let fk_count = postures.len() / arm.dof();
    let step_ns = simulation * 1e9 / steps.max(1) as Real;
    let fk_ns = kinematics * 1e9 / fk_count.max(1) as Real;
    let share = |n: usize| n as Real / count.max(1) as Real;
    WorldBenchReport {
        primitives: count,
        steps,
        primitives_per_second: count as Real / simulation,
        step_ns,
        fk_ns,
        step_to_fk_ratio: step_ns / fk_ns,
        touch_share: share(touched),
        pick_share: share(picked),
        collision_share: share(collided),
    }
}
