//! Policies as the learner sees them: primitives of normalised parameters, and their
//! sequences.

use rand::Rng;
use rand_distr::{Distribution, Normal};
use serde::{Deserialize, Serialize};

use crate::math::Real;

/// One primitive policy: its parameters normalised to `[-1, 1]`.
///
/// For the YuMi world a primitive holds, per joint in chain order, the DMP goal then the
/// DMP weight (`[g1, w1, g2, w2, ...]`, 14 values); the world maps them to radians and to
/// `[-K, K]` (SPEC 1.2).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Primitive(pub Vec<Real>);

/// A complex policy: any number of primitives executed one after the other.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct ComplexPolicy(pub Vec<Primitive>);

impl ComplexPolicy {
    /// Number of primitives (`n` in the performance `d * gamma^n`).
    pub fn len(&self) -> usize {
        self.0.len()
    }

    /// Whether the policy holds no primitive.
    pub fn is_empty(&self) -> bool {
        self.0.is_empty()
    }

    /// The primitives in order.
    pub fn primitives(&self) -> &[Primitive] {
        &self.0
    }

    /// The policy with every parameter plus N(0, sigma^2), clipped to `[-1, 1]`: how
    /// mimicry repeats a demonstration (SPEC 2.3) and how local exploration perturbs one.
    /// A non-positive or non-finite `sigma` leaves the policy as it is.
    pub fn perturbed<R: Rng>(&self, sigma: Real, rng: &mut R) -> ComplexPolicy {
        let Ok(noise) = Normal::new(0.0, sigma) else {
            return self.clone();
        };
        ComplexPolicy(
            self.0
                .iter()
                .map(|p| {
                    Primitive(
                        p.0.iter()
                            .map(|x| (x + noise.sample(rng)).clamp(-1.0, 1.0))
                            .collect(),
                    )
                })
                .collect(),
        )
    }
}
