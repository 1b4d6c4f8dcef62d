//! The embedded YuMi arm and its start posture, for the world's unit tests.

use crate::math::{Real, Vector3};
use crate::world::arm::ArmModel;
use crate::world::urdf::{EMBEDDED_YUMI_SOURCE, EMBEDDED_YUMI_URDF, arm_from_str};

/// The embedded arm with the default tip.
pub fn yumi() -> ArmModel {
    arm_from_str(
        EMBEDDED_YUMI_URDF,
        EMBEDDED_YUMI_SOURCE,
        "yumi_link_7_r",
        Vector3::new(0.0, 0.0, 0.143),
    )
    .expect("the embedded URDF loads")
}

/// The start posture of SPEC 1.1, radians.
pub fn start_posture() -> Vec<Real> {
    [0.0, -130.0, -135.0, 30.0, 0.0, 40.0, 0.0]
        .iter()
        .map(|d: &Real| d.to_radians())
        .collect()
}
