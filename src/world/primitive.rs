//! One primitive policy held on its own: what a search refines and what a world builds from a
//! posture, before it joins a [`ComplexPolicy`](crate::world::ComplexPolicy) (which keeps
//! its primitives flat and lends them out as slices).

use crate::math::Real;

/// One primitive policy: its parameters normalised to `[-1, 1]`.
///
/// For the YuMi world a primitive holds, per joint in chain order, the DMP goal then the
/// DMP weight (`[g1, w1, g2, w2, ...]`, 14 values); the world maps them to radians and to
/// `[-K, K]` (SPEC 1.2).
#[derive(Clone, Debug, PartialEq)]
pub struct Primitive(pub Vec<Real>);

impl AsRef<[Real]> for Primitive {
    fn as_ref(&self) -> &[Real] {
        &self.0
    }
}
