//! What is wrong with a planar arm's settings: each names the field and the range it must
//! lie in, quoting the value given.

use thiserror::Error;

use crate::math::Real;

/// A planar arm setting outside its range.
#[derive(Clone, Debug, PartialEq, Error)]
pub enum PlanarArmError {
    /// No joints, or more than the arm may have.
    #[error("joints = {joints} must lie in 1..={max}")]
    Joints {
        /// The joints given.
        joints: usize,
        /// The most an arm may have.
        max: usize,
    },
    /// A joint limit that is not an angle in (0, pi].
    #[error("joint_limit = {0} must lie in (0, pi] radians")]
    JointLimit(Real),
    /// A ratio of link lengths that is not a positive number.
    #[error("length_ratio = {0} must be finite and positive")]
    LengthRatio(Real),
    /// Execution noise that is not a non-negative number.
    #[error("noise = {0} must be finite and non-negative")]
    Noise(Real),
}
