//! Whether learned skills compose (SPEC 1.3): every PolicyTeacher1 demonstration followed
//! by every PolicyTeacher2 demonstration, in both orders, executed as one policy; the
//! share that moves both objects (`sgim check --compose`).

use serde::Serialize;

use crate::math::Real;
use crate::teacher::DemoSet;
use crate::world::{ComplexPolicy, World, YumiWorld};

/// The space reached when both objects were moved (Omega3).
const BOTH_MOVED: usize = 3;

/// How the pairs of single-object demonstrations went.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Composition {
    /// Pairs executed (both orders counted).
    pub pairs: usize,
    /// Pairs that moved both objects.
    pub both_moved: usize,
    /// `both_moved / pairs`.
    pub compose_share: Real,
}

impl std::fmt::Display for Composition {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(
            f,
            "composition: {} of {} PolicyTeacher1 x PolicyTeacher2 demonstration pairs (both orders) move both objects ({:.1}%)",
            self.both_moved,
            self.pairs,
            self.compose_share * 100.0
        )
    }
}

/// Executes every pair of a demonstration of `first` and one of `second`, in both orders.
pub fn composition(world: &YumiWorld, first: &DemoSet, second: &DemoSet) -> Composition {
    let mut pairs = 0;
    let mut both_moved = 0;
    for a in &first.demos {
        for b in &second.demos {
            for (x, y) in [(&a.policy, &b.policy), (&b.policy, &a.policy)] {
                // Two demonstrations of different primitive sizes make no policy, and
                // count as a pair that did not move both objects.
                let policy = ComplexPolicy::from_primitives(x.primitives().chain(y.primitives()));
                pairs += 1;
                if policy.is_ok_and(|p| world.execute(&p).points[BOTH_MOVED].is_some()) {
                    both_moved += 1;
                }
            }
        }
    }
    Composition {
        pairs,
        both_moved,
        compose_share: both_moved as Real / pairs.max(1) as Real,
    }
}
