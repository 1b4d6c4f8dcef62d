//! The world as the learner sees it: outcome spaces, a primitive size, and execution.

use crate::space::OutcomeSpace;
use crate::world::{ComplexPolicy, Outcome};

/// A world the learner can act in. The learner is generic over it, so the YuMi table and
/// the planar arm share every strategy, teacher and evaluation.
///
/// Execution must be deterministic: the same policy and noise key give the same outcome,
/// bit for bit. A world with execution noise (the planar arm) draws it from the key alone,
/// so one policy executed under two keys gets two independent draws; a noiseless world
/// (the YuMi table) ignores the key.
pub trait World {
    /// The outcome spaces, in the order of [`Outcome::points`].
    fn spaces(&self) -> &[OutcomeSpace];
    /// Number of normalised parameters of one primitive.
    fn primitive_dims(&self) -> usize;
    /// Executes a complex policy from the reset state and reports what it reached, for a
    /// caller that has no noise key (a noisy world uses a fixed one).
    fn execute(&self, policy: &ComplexPolicy) -> Outcome;
    /// Executes a complex policy with its noise drawn from `noise_key` (see
    /// [`crate::world::noise_key`] for the keys a run derives from its seed). The default
    /// suits noiseless worlds: it ignores the key and calls [`World::execute`].
    fn execute_keyed(&self, policy: &ComplexPolicy, noise_key: u64) -> Outcome {
        let _ = noise_key;
        self.execute(policy)
    }
}
