//! Outcome spaces: their names, bounds and the normalisation the learner works in.

use serde::{Deserialize, Serialize};
use smallvec::SmallVec;

use crate::math::{Real, normalised_distance};

/// Coordinates a point keeps inline before it goes to the heap: every space of the worlds
/// has at most 4 (the YuMi's two disks together); a larger one spills to the heap.
const INLINE_DIMS: usize = 8;

/// A point of a space (in its units or mapped to `[0, 1]^n`) on the stack: most are
/// looked up and dropped within one step (a nearest outcome, an index insert), and a
/// heap allocation for each was a fifth of the planar arm's step (issue 20).
/// `.into_vec()` makes the one a point kept needs.
pub type SpacePoint = SmallVec<[Real; INLINE_DIMS]>;

/// One outcome space of a world: a named box `[lower, upper]` of `dims()` dimensions.
///
/// Points are stored in the space's own units (table metres, sound f l b); the learner's
/// indices work on [`OutcomeSpace::normalise`]d points so that the nearest point is the
/// nearest in the normalised distance.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct OutcomeSpace {
    /// Name used in files and on the command line (`omega0` ... `omega4`, `hand`).
    pub name: String,
    /// Lower bound per dimension.
    pub lower: Vec<Real>,
    /// Upper bound per dimension.
    pub upper: Vec<Real>,
}

impl OutcomeSpace {
    /// A space named `name` with the given bounds.
    pub fn new(name: impl Into<String>, lower: Vec<Real>, upper: Vec<Real>) -> Self {
        assert_eq!(lower.len(), upper.len(), "bounds of unequal length");
        Self {
            name: name.into(),
            lower,
            upper,
        }
    }

    /// Number of dimensions.
    pub fn dims(&self) -> usize {
        self.lower.len()
    }

    /// The normalised distance of SPEC 1.4 between two points of this space.
    pub fn distance(&self, a: &[Real], b: &[Real]) -> Real {
        normalised_distance(a, b, &self.lower, &self.upper)
    }

    /// Whether `point` lies inside the bounds (inclusive).
    pub fn contains(&self, point: &[Real]) -> bool {
        point.len() == self.dims()
            && point
                .iter()
                .zip(self.lower.iter().zip(&self.upper))
                .all(|(x, (lo, hi))| *lo <= *x && *x <= *hi)
    }

    /// Maps a point to `[0, 1]^n`.
    pub fn normalise(&self, point: &[Real]) -> SpacePoint {
        point
            .iter()
            .zip(self.lower.iter().zip(&self.upper))
            .map(|(x, (lo, hi))| (x - lo) / (hi - lo))
            .collect()
    }

    /// Maps a point of `[0, 1]^n` back to the space's units.
    pub fn denormalise(&self, unit: &[Real]) -> SpacePoint {
        unit.iter()
            .zip(self.lower.iter().zip(&self.upper))
            .map(|(u, (lo, hi))| lo + u * (hi - lo))
            .collect()
    }
}

/// A point as the output files write it: coordinates separated by single spaces.
pub fn format_point(point: &[Real]) -> String {
    point
        .iter()
        .map(|x| x.to_string())
        .collect::<Vec<_>>()
        .join(" ")
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn normalise_round_trips() {
        let space = OutcomeSpace::new("omega0", vec![-0.3, -0.2], vec![0.3, 0.2]);
        let point = [0.15, -0.05];
        let unit = space.normalise(&point);
        assert!((unit[0] - 0.75).abs() < 1e-15 && (unit[1] - 0.375).abs() < 1e-15);
        let back = space.denormalise(&unit);
        assert!((back[0] - point[0]).abs() < 1e-15 && (back[1] - point[1]).abs() < 1e-15);
        assert!(space.contains(&point));
        assert!(!space.contains(&[0.31, 0.0]));
    }
}
