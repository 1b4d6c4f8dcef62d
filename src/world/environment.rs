//! The world as the learner sees it: outcome spaces, a primitive size, and execution.

use crate::space::OutcomeSpace;
use crate::world::{ComplexPolicy, Outcome};

/// A world the learner can act in. The learner is generic over it, so the YuMi table and
/// the planar arm share every strategy, teacher and evaluation.
///
/// `execute` must be deterministic: the same policy gives the same outcome, bit for bit.
pub trait World {
    /// The outcome spaces, in the order of [`Outcome::points`].
    fn spaces(&self) -> &[OutcomeSpace];
    /// Number of normalised parameters of one primitive.
    fn primitive_dims(&self) -> usize;
    /// Executes a complex policy from the reset state and reports what it reached.
    fn execute(&self, policy: &ComplexPolicy) -> Outcome;
}
