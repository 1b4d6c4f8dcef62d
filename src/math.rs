//! Numeric aliases shared by the whole core, and the normalised distance that competence,
//! performance and evaluation all measure with (SPEC 1.4).

/// The scalar type of the core: the simulator and the learner work in `f64` so that a run is
/// reproducible bit for bit across machines with IEEE-754 arithmetic.
pub type Real = f64;
/// A point or vector in the arm's base frame.
pub type Vector3 = nalgebra::Vector3<Real>;
/// A point in the arm's base frame.
pub type Point3 = nalgebra::Point3<Real>;
/// A rigid transform (rotation as a unit quaternion, then translation).
pub type Isometry3 = nalgebra::Isometry3<Real>;
/// A unit quaternion rotation.
pub type UnitQuaternion = nalgebra::UnitQuaternion<Real>;

/// The normalised distance of SPEC 1.4 between `a` and `b` in a box `[lower, upper]`:
/// `||(a - b) / (upper - lower)|| / sqrt(n)`, in `[0, 1]` for points inside the box.
pub fn normalised_distance(a: &[Real], b: &[Real], lower: &[Real], upper: &[Real]) -> Real {
    debug_assert_eq!(a.len(), b.len());
    let sum: Real = a
        .iter()
        .zip(b)
        .zip(lower.iter().zip(upper))
        .map(|((x, y), (lo, hi))| {
            let scaled = (x - y) / (hi - lo);
            scaled * scaled
        })
        .sum();
    (sum / a.len() as Real).sqrt()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn opposite_corners_are_at_distance_one() {
        let d = normalised_distance(&[0.0, -1.0], &[2.0, 1.0], &[0.0, -1.0], &[2.0, 1.0]);
        assert_eq!(d, 1.0);
    }

    #[test]
    fn distance_scales_each_axis_by_its_range() {
        // 0.3 of a 0.6 wide axis and nothing on the other: (0.5^2 / 2)^0.5.
        let d = normalised_distance(&[0.3, 0.0], &[0.0, 0.0], &[-0.3, -0.2], &[0.3, 0.2]);
        assert_eq!(d, (0.25_f64 / 2.0).sqrt());
    }
}
