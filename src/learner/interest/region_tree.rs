//! A region tree over one outcome space for one strategy (SPEC 2.5): regions keep the
//! points where progress was measured, split where progress differs most, and report their
//! interest as a trimmed mean of their recent interest values.
//!
//! The tree also keeps its leaves of positive interest ranked (an ordered set, updated in
//! O(log n) as a point changes one leaf's interest or a split replaces a leaf by two), so
//! that the choice of every episode reads the best leaves without a scan of all of them,
//! whose number grows with the run (issue 20).

use std::cmp::Ordering;
use std::collections::BTreeSet;

use serde::{Deserialize, Serialize};

use crate::learner::interest::region::SPLIT_ABOVE;
pub use crate::learner::interest::region::{InterestPoint, Region, Split};
use crate::math::Real;

/// Cuts tried per dimension.
pub const CUTS_PER_DIMENSION: usize = 20;
/// Newest points per side the split quality is measured on.
pub const NEWEST_PER_SIDE: usize = 10;

/// The tree: regions in an arena, the root first, and its leaves of positive interest
/// ranked.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(from = "StoredRegionTree")]
pub struct RegionTree {
    regions: Vec<Region>,
    /// The leaves of positive interest, best first (derived from `regions`, not saved).
    #[serde(skip)]
    ranked: BTreeSet<Ranked>,
}

/// The tree as a save holds it (its regions; the ranking is derived).
#[derive(Deserialize)]
struct StoredRegionTree {
    regions: Vec<Region>,
}

impl From<StoredRegionTree> for RegionTree {
    fn from(stored: StoredRegionTree) -> Self {
        let ranked = stored
            .regions
            .iter()
            .enumerate()
            .filter(|(_, r)| r.split.is_none())
            .filter_map(|(id, r)| Ranked::of(id, r))
            .collect();
        Self {
            regions: stored.regions,
            ranked,
        }
    }
}

/// A leaf in the ranking: by interest descending, then by id (the choice's order).
#[derive(Clone, Copy, Debug)]
struct Ranked {
    interest: Real,
    region: usize,
}

impl Ranked {
    /// The entry of leaf `region`, if its interest is positive.
    fn of(region: usize, leaf: &Region) -> Option<Self> {
        (leaf.interest > 0.0).then_some(Self {
            interest: leaf.interest,
            region,
        })
    }
}

impl Ord for Ranked {
    fn cmp(&self, other: &Self) -> Ordering {
        other
            .interest
            .total_cmp(&self.interest)
            .then(self.region.cmp(&other.region))
    }
}

impl PartialOrd for Ranked {
    fn partial_cmp(&self, other: &Self) -> Option<Ordering> {
        Some(self.cmp(other))
    }
}

impl PartialEq for Ranked {
    fn eq(&self, other: &Self) -> bool {
        self.cmp(other) == Ordering::Equal
    }
}

impl Eq for Ranked {}

impl RegionTree {
    /// A tree over `[0, 1]^dims` with one empty region.
    pub fn new(dims: usize) -> Self {
        Self {
            regions: vec![Region::leaf(vec![0.0; dims], vec![1.0; dims], Vec::new())],
            ranked: BTreeSet::new(),
        }
    }

    /// Adds a point to the leaf that contains it, splitting the leaf when it grows past 50.
    pub fn add(&mut self, point: InterestPoint) {
        let id = self.leaf_at(&point.unit);
        self.unrank(id);
        let region = &mut self.regions[id];
        region.points.push(point);
        region.interest = region.trimmed_interest();
        if region.points.len() >= region.retry_at {
            self.split(id);
        }
        match self.regions[id].split {
            Some(split) => {
                self.rank(split.left);
                self.rank(split.right);
            }
            None => self.rank(id),
        }
    }

    /// The leaves of highest positive interest, at most `count`, best first (the lower id
    /// first among equals): `(id, interest)`.
    pub fn top(&self, count: usize) -> impl Iterator<Item = (usize, Real)> + '_ {
        self.ranked
            .iter()
            .take(count)
            .map(|r| (r.region, r.interest))
    }

    fn unrank(&mut self, id: usize) {
        if let Some(entry) = Ranked::of(id, &self.regions[id]) {
            self.ranked.remove(&entry);
        }
    }

    fn rank(&mut self, id: usize) {
        if let Some(entry) = Ranked::of(id, &self.regions[id]) {
            self.ranked.insert(entry);
        }
    }

    /// The id of the leaf that contains the normalised point `unit`.
    pub fn leaf_at(&self, unit: &[Real]) -> usize {
        let mut id = 0;
        while let Some(split) = self.regions[id].split {
            id = if unit.get(split.dim).is_some_and(|v| *v < split.cut) {
                split.left
            } else {
                split.right
            };
        }
        id
    }

    /// The leaves with their ids.
    pub fn leaves(&self) -> impl Iterator<Item = (usize, &Region)> {
        self.regions
            .iter()
            .enumerate()
            .filter(|(_, r)| r.split.is_none())
    }

    /// A region by id.
    pub fn region(&self, id: usize) -> &Region {
        &self.regions[id]
    }

    /// The dimensions of the space the tree covers.
    pub fn dims(&self) -> usize {
        self.regions.first().map_or(0, |root| root.lower.len())
    }

    /// Number of regions (split ones included).
    pub fn len(&self) -> usize {
        self.regions.len()
    }

    /// Whether the tree has only its root and no point.
    pub fn is_empty(&self) -> bool {
        self.regions.len() == 1 && self.regions[0].points.is_empty()
    }

    fn split(&mut self, id: usize) {
        let Some((dim, cut)) = best_cut(&self.regions[id].points) else {
            let region = &mut self.regions[id];
            region.retry_at = region.points.len() + SPLIT_ABOVE;
            return;
        };
        let region = &mut self.regions[id];
        let points = std::mem::take(&mut region.points);
        let (below, above): (Vec<_>, Vec<_>) = points.into_iter().partition(|p| p.unit[dim] < cut);
        let mut left_upper = region.upper.clone();
        left_upper[dim] = cut;
        let mut right_lower = region.lower.clone();
        right_lower[dim] = cut;
        let left = Region::leaf(region.lower.clone(), left_upper, below);
        let right = Region::leaf(right_lower, region.upper.clone(), above);
        let left_id = self.regions.len();
        self.regions.push(left);
        self.regions.push(right);
        self.regions[id].split = Some(Split {
            dim,
            cut,
            left: left_id,
            right: left_id + 1,
        });
    }
}

/// The cut maximising (p_left - p_right)^2 * |left| * |right|, with p the mean progress of
/// the 10 newest points of each side, over 20 quantile cuts per dimension. `None` when no
/// cut leaves points on both sides.
fn best_cut(points: &[InterestPoint]) -> Option<(usize, Real)> {
    let dims = points.first()?.unit.len();
    let mut best: Option<(Real, usize, Real)> = None;
    for dim in 0..dims {
        let mut values: Vec<Real> = points.iter().map(|p| p.unit[dim]).collect();
        values.sort_by(Real::total_cmp);
        for q in 1..=CUTS_PER_DIMENSION {
            let cut = values[q * values.len() / (CUTS_PER_DIMENSION + 1)];
            if cut <= values[0] {
                continue;
            }
            let (mut left, mut right) = (Side::default(), Side::default());
            for point in points.iter().rev() {
                let side = if point.unit[dim] < cut {
                    &mut left
                } else {
                    &mut right
                };
                side.count += 1;
                if side.newest < NEWEST_PER_SIDE {
                    side.newest += 1;
                    side.progress += point.progress;
                }
            }
            if left.count == 0 || right.count == 0 {
                continue;
            }
            let gap = left.mean() - right.mean();
            let quality = gap * gap * left.count as Real * right.count as Real;
            if best.is_none_or(|(q, _, _)| quality > q) {
                best = Some((quality, dim, cut));
            }
        }
    }
    best.map(|(_, dim, cut)| (dim, cut))
}

#[derive(Default)]
struct Side {
    count: usize,
    newest: usize,
    progress: Real,
}

impl Side {
    fn mean(&self) -> Real {
        self.progress / self.newest.max(1) as Real
    }
}

#[path = "region_tree_check.rs"]
mod check;
pub use check::TreeFault;

#[cfg(test)]
mod tests {
    use super::*;

    fn point(x: Real, y: Real, progress: Real) -> InterestPoint {
        InterestPoint {
            unit: vec![x, y],
            progress,
            interest: progress,
        }
    }

    #[test]
    fn interest_is_the_trimmed_mean_of_the_last_ten_values() {
        let mut tree = RegionTree::new(2);
        for i in 0..12 {
            tree.add(point(0.5, 0.5, i as Real));
        }
        // Last ten: 2..=11; drop 2, 3 and 10, 11: mean of 4..=9 = 6.5.
        assert_eq!(tree.region(0).interest(), 6.5);
        let mut short = RegionTree::new(2);
        for value in [1.0, 2.0, 6.0] {
            short.add(point(0.5, 0.5, value));
        }
        assert_eq!(short.region(0).interest(), 3.0);
    }

    #[test]
    fn a_region_splits_above_fifty_points_where_progress_differs() {
        let mut tree = RegionTree::new(2);
        for i in 0..51 {
            let x = (i as Real + 0.5) / 51.0;
            let progress = if x < 0.3 { 1.0 } else { 0.0 };
            tree.add(point(x, (i % 7) as Real / 7.0, progress));
        }
        assert_eq!(tree.len(), 3, "the root split in two");
        let leaves: Vec<&Region> = tree.leaves().map(|(_, r)| r).collect();
        let (left, right) = (leaves[0], leaves[1]);
        assert_eq!(left.upper[0], right.lower[0]);
        assert!(
            (left.upper[0] - 0.3).abs() < 0.03,
            "cut at {}",
            left.upper[0]
        );
        assert_eq!(left.points.len() + right.points.len(), 51);
        assert!(left.interest() > right.interest());
    }

    #[test]
    fn identical_points_never_split_and_do_not_retry_every_time() {
        let mut tree = RegionTree::new(2);
        for _ in 0..500 {
            tree.add(point(0.2, 0.2, 0.1));
        }
        assert_eq!(tree.len(), 1);
        assert_eq!(tree.region(0).points.len(), 500);
    }

    /// The leaves of positive interest by a full sort, as the choice ranked them before
    /// the tree kept its ranking.
    fn sorted_leaves(tree: &RegionTree) -> Vec<(usize, Real)> {
        let mut leaves: Vec<(usize, Real)> = tree
            .leaves()
            .map(|(r, region)| (r, region.interest()))
            .filter(|(_, interest)| *interest > 0.0)
            .collect();
        leaves.sort_by(|a, b| b.1.total_cmp(&a.1).then(a.0.cmp(&b.0)));
        leaves.truncate(10);
        leaves
    }

    proptest::proptest! {
        #![proptest_config(proptest::prelude::ProptestConfig::with_cases(64))]
        #[test]
        fn the_kept_ranking_equals_a_full_sort_after_every_point(
            points in proptest::collection::vec(
                (0.0..1.0f64, 0.0..1.0f64, -1.0..1.0f64, 0..4u8), 1..400),
        ) {
            let mut tree = RegionTree::new(2);
            for (x, y, progress, kind) in points {
                // Some exact repeats and zero progress, as episodes give them.
                let progress = match kind { 0 => 0.0, 1 => progress.abs(), _ => progress };
                let (x, y) = if kind == 3 { (0.25, 0.75) } else { (x, y) };
                tree.add(point(x, y, progress));
                let kept: Vec<(usize, Real)> = tree.top(10).collect();
                proptest::prop_assert_eq!(kept, sorted_leaves(&tree));
            }
            let text = ron::to_string(&tree).unwrap();
            let read: RegionTree = ron::from_str(&text).unwrap();
            proptest::prop_assert_eq!(&read, &tree);
        }
    }

    #[test]
    fn new_points_go_to_the_leaf_that_contains_them() {
        let mut tree = RegionTree::new(2);
        for i in 0..51 {
            let x = (i as Real + 0.5) / 51.0;
            tree.add(point(x, 0.5, if x < 0.5 { 1.0 } else { 0.0 }));
        }
        let before: Vec<usize> = tree.leaves().map(|(_, r)| r.points.len()).collect();
        tree.add(point(0.01, 0.5, 1.0));
        let after: Vec<usize> = tree.leaves().map(|(_, r)| r.points.len()).collect();
        assert_eq!(after[0], before[0] + 1);
        assert_eq!(after[1], before[1]);
    }
}
