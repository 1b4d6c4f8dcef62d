//! Why the YuMi world cannot be built from its settings.

use crate::math::Real;
use thiserror::Error;

/// A world that cannot be built from its settings.
#[derive(Debug, Error, PartialEq)]
pub enum WorldError {
    /// The start posture does not have one angle per joint.
    #[error(
        "start_posture_deg has {found} angles but the arm `{source_name}` has {expected} joints"
    )]
    StartPostureLength {
        /// The URDF.
        source_name: String,
        /// Joints of the arm.
        expected: usize,
        /// Angles given.
        found: usize,
    },
    /// A start angle lies outside its joint's limits.
    #[error(
        "start_posture: {joint} = {degrees:.2} degrees lies outside its limits [{lower:.2}, {upper:.2}] degrees"
    )]
    StartPostureOutOfLimits {
        joint: String,
        /// The angle given.
        degrees: Real,
        /// Lower limit, degrees.
        lower: Real,
        /// Upper limit, degrees.
        upper: Real,
    },
    /// The start posture already collides.
    #[error(
        "start_posture_deg: link {link} collides with the {with}; every policy would be cancelled"
    )]
    StartPostureCollides {
        link: String,
        /// What it hits.
        with: String,
    },
    /// The start posture has the tip on or below the surface.
    #[error(
        "start_posture_deg: the tool tip is at z = {z:.4} m, on or below the work surface (surface_z = {surface_z} m)"
    )]
    StartTipOnSurface {
        /// Tip height.
        z: Real,
        /// The surface's height.
        surface_z: Real,
    },
}
