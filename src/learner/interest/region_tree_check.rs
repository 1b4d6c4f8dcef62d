//! What a region tree read from a save must satisfy before it is used: walking it from the
//! root must end at a leaf (children come after their parent, each region has one parent),
//! every index it holds must be in range and every number finite. Each of these, broken by
//! a one-token edit of a save, once made `add` loop for ever or index out of bounds.

use crate::learner::interest::region_tree::{Region, RegionTree, Split};
use crate::math::Real;

/// Why a tree cannot be used: the region at fault and what does not hold.
#[derive(Clone, Debug, PartialEq)]
pub struct TreeFault {
    /// The region's id (its place in the arena, the root 0).
    pub region: usize,
    /// What does not hold, quoting the values.
    pub reason: String,
}

impl RegionTree {
    /// Checks the tree over a `dims`-dimensional space: the invariants `add`, `leaves`
    /// and the choice of goals rely on.
    pub fn check(&self, dims: usize) -> Result<(), TreeFault> {
        if self.regions.is_empty() {
            return fault(0, "the tree has no root region".to_string());
        }
        let mut parents = vec![0usize; self.regions.len()];
        for (id, region) in self.regions.iter().enumerate() {
            check_numbers(id, region, dims)?;
            if let Some(split) = region.split {
                self.check_split(id, region, split, dims, &mut parents)?;
            }
        }
        check_parents(&parents)
    }

    /// A split region holds no points, cuts a dimension of the space at a finite value,
    /// and has two children after it whose bounds are its two parts (each counted as a
    /// child in `parents`).
    fn check_split(
        &self,
        id: usize,
        region: &Region,
        split: Split,
        dims: usize,
        parents: &mut [usize],
    ) -> Result<(), TreeFault> {
        if !region.points.is_empty() {
            return fault(
                id,
                "a split region holds points (only leaves do)".to_string(),
            );
        }
        if split.dim >= dims {
            return fault(
                id,
                format!(
                    "split dimension {} of a {dims}-dimensional space",
                    split.dim
                ),
            );
        }
        // A cut may lie outside its region: outcomes outside their space are kept
        // as they are, and the cut falls between points.
        if !split.cut.is_finite() {
            return fault(id, format!("cut {} is not a finite number", split.cut));
        }
        for child in [split.left, split.right] {
            if child <= id || child >= self.regions.len() {
                return fault(
                    id,
                    format!(
                        "child {child} must come after its parent and before the end ({} regions)",
                        self.regions.len()
                    ),
                );
            }
        }
        if split.left == split.right {
            return fault(id, format!("both children are region {}", split.left));
        }
        let mut expected_left = (region.lower.clone(), region.upper.clone());
        expected_left.1[split.dim] = split.cut;
        let mut expected_right = (region.lower.clone(), region.upper.clone());
        expected_right.0[split.dim] = split.cut;
        for (side, child, (lower, upper)) in [
            ("left", split.left, expected_left),
            ("right", split.right, expected_right),
        ] {
            let Some(bounds) = self.regions.get(child) else {
                return fault(id, format!("no region {child}"));
            };
            if !same(&bounds.lower, &lower) || !same(&bounds.upper, &upper) {
                return fault(
                    child,
                    format!(
                        "the {side} child of region {id} spans {:?} to {:?}, not its part {lower:?} to {upper:?}",
                        bounds.lower, bounds.upper
                    ),
                );
            }
            if let Some(count) = parents.get_mut(child) {
                *count += 1;
            }
        }
        Ok(())
    }
}

fn fault(region: usize, reason: String) -> Result<(), TreeFault> {
    Err(TreeFault { region, reason })
}

/// A region's corners and points have the space's dimensions, and every number in it is
/// finite.
fn check_numbers(id: usize, region: &Region, dims: usize) -> Result<(), TreeFault> {
    for (name, corner) in [("lower", &region.lower), ("upper", &region.upper)] {
        if corner.len() != dims {
            return fault(
                id,
                format!(
                    "{name} has {} values where the space has {dims}",
                    corner.len()
                ),
            );
        }
        if let Some(value) = corner.iter().find(|x| !x.is_finite()) {
            return fault(id, format!("{name} holds {value}, not a finite number"));
        }
    }
    if !region.interest.is_finite() {
        return fault(id, format!("interest {} is not finite", region.interest));
    }
    for (number, point) in region.points.iter().enumerate() {
        if point.unit.len() != dims {
            return fault(
                id,
                format!(
                    "point {number} has {} values where the space has {dims}",
                    point.unit.len()
                ),
            );
        }
        let values = point.unit.iter().chain([&point.progress, &point.interest]);
        if let Some(value) = values.into_iter().find(|x| !x.is_finite()) {
            return fault(
                id,
                format!("point {number} holds {value}, not a finite number"),
            );
        }
    }
    Ok(())
}

/// The root is nobody's child and every other region has exactly one parent.
fn check_parents(parents: &[usize]) -> Result<(), TreeFault> {
    if parents.first().is_some_and(|&count| count > 0) {
        return fault(0, "the root is another region's child".to_string());
    }
    if let Some((id, count)) = parents
        .iter()
        .enumerate()
        .skip(1)
        .find(|(_, count)| **count != 1)
    {
        return fault(id, format!("the region has {count} parents, not one"));
    }
    Ok(())
}

fn same(a: &[Real], b: &[Real]) -> bool {
    a.len() == b.len() && a.iter().zip(b).all(|(x, y)| x == y)
}

#[cfg(test)]
mod tests {
    use crate::learner::interest::region_tree::{InterestPoint, RegionTree};
    use crate::math::Real;

    #[test]
    fn a_grown_tree_passes_even_with_points_outside_its_space() {
        let mut tree = RegionTree::new(2);
        for i in 0..2_000 {
            // x from -0.5 to 1.5: outcomes outside their space have units beyond [0, 1].
            let x = -0.5 + 2.0 * ((i * 37) % 1_000) as Real / 1_000.0;
            let y = ((i * 91) % 1_000) as Real / 1_000.0;
            let progress = if x > 1.0 || y < 0.3 { 1.0 } else { 0.1 };
            tree.add(InterestPoint {
                unit: vec![x, y],
                progress,
                interest: progress,
            });
        }
        assert!(tree.len() > 20, "the tree split: {} regions", tree.len());
        assert_eq!(tree.check(2), Ok(()));
        assert_eq!(tree.check(3).map_err(|f| f.region), Err(0));
    }
}
