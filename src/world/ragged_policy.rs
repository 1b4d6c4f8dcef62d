//! A policy whose primitives would not all have the same number of parameters: a
//! [`ComplexPolicy`](crate::world::ComplexPolicy) cannot hold one (its parameters are one
//! flat list cut in equal parts), so building or reading one is refused with this error.

use thiserror::Error;

/// A primitive whose size differs from the policy's other primitives.
#[derive(Clone, Debug, PartialEq, Eq, Error)]
#[error(
    "primitive {primitive} of a policy holds {found} values where the primitives before it \
     hold {expected}: every primitive of a policy has the same number of parameters"
)]
pub struct RaggedPolicy {
    /// Position of the primitive in the policy, from 0.
    pub primitive: usize,
    /// Values of each primitive before it.
    pub expected: usize,
    /// Values it holds.
    pub found: usize,
}
