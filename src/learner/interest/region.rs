//! One region of a region tree (SPEC 2.5): a box of the normalised outcome space, a leaf
//! holding the points where progress was measured, or a node split in two; its interest
//! the trimmed mean of its recent interest values.

use serde::{Deserialize, Serialize};
use smallvec::SmallVec;

use crate::math::Real;

/// Points a region holds before it splits.
pub const SPLIT_ABOVE: usize = 50;
/// Interest values a region's interest is the trimmed mean of.
pub const RECENT_INTERESTS: usize = 10;

/// Progress measured at a point (normalised coordinates), and the interest p / K.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct InterestPoint {
    /// The point, in `[0, 1]^n`.
    pub unit: Vec<Real>,
    /// The progress p.
    pub progress: Real,
    /// The interest p / K(strategy).
    pub interest: Real,
}

/// One region: a box of the normalised space, a leaf holding points or a split node.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Region {
    /// Lower corner, normalised.
    pub lower: Vec<Real>,
    /// Upper corner, normalised.
    pub upper: Vec<Real>,
    /// Points, oldest first (leaves only).
    pub points: Vec<InterestPoint>,
    /// How the region was split, if it was.
    pub split: Option<Split>,
    /// When the points could not be split, the count at which to try again.
    pub(super) retry_at: usize,
    /// The interest, kept current as points arrive (the choice reads every leaf's at every
    /// episode).
    pub(super) interest: Real,
}

impl Region {
    pub(super) fn leaf(lower: Vec<Real>, upper: Vec<Real>, points: Vec<InterestPoint>) -> Self {
        Self {
            lower,
            upper,
            points,
            split: None,
            retry_at: SPLIT_ABOVE + 1,
            interest: 0.0,
        }
        .with_interest()
    }

    fn with_interest(mut self) -> Self {
        self.interest = self.trimmed_interest();
        self
    }

    /// The region's interest: the mean of its last 10 interest values, dropping the two
    /// highest and two lowest when there are more than 5.
    pub fn interest(&self) -> Real {
        self.interest
    }

    pub(super) fn trimmed_interest(&self) -> Real {
        let start = self.points.len().saturating_sub(RECENT_INTERESTS);
        // On the stack: this runs at every point added (issue 20's lean loop).
        let mut recent: SmallVec<[Real; RECENT_INTERESTS]> =
            self.points[start..].iter().map(|p| p.interest).collect();
        if recent.is_empty() {
            return 0.0;
        }
        recent.sort_by(Real::total_cmp);
        let kept = if recent.len() > 5 {
            &recent[2..recent.len() - 2]
        } else {
            &recent[..]
        };
        kept.iter().sum::<Real>() / kept.len() as Real
    }

    /// The point of highest progress (the latest among equals), if any.
    pub fn best_point(&self) -> Option<&InterestPoint> {
        self.points
            .iter()
            .rev()
            .max_by(|a, b| a.progress.total_cmp(&b.progress))
    }
}

/// A split: points with `unit[dim] < cut` go to `left`, the others to `right`.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Split {
    /// The dimension cut.
    pub dim: usize,
    /// The cut value.
    pub cut: Real,
    /// Region id below the cut.
    pub left: usize,
    /// Region id at or above the cut.
    pub right: usize,
}
