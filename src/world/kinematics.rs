//! Forward kinematics on nalgebra: the pose of every moving frame and the tool tip.

use crate::math::{Isometry3, Point3, Real, UnitQuaternion};
use crate::world::arm::ArmModel;

/// The poses of an arm at one posture: the base frame, one frame per moving joint, and the
/// tool tip, all in the base frame. Reused between steps so that the hot loop allocates
/// nothing.
#[derive(Clone, Debug)]
pub struct ArmPose {
    /// `frames[0]` is the base; `frames[k]` the frame moved by the `k`-th joint.
    pub frames: Vec<Isometry3>,
    /// The tool tip.
    pub tip: Point3,
}

impl ArmPose {
    /// A pose buffer for an arm of `dof` joints.
    pub fn new(dof: usize) -> Self {
        Self {
            frames: vec![Isometry3::identity(); dof + 1],
            tip: Point3::origin(),
        }
    }

    /// The pose of the last moving frame (the flange).
    pub fn flange(&self) -> Isometry3 {
        // `new` makes `dof + 1` frames, so the last is there; the base stands in otherwise.
        self.frames
            .last()
            .copied()
            .unwrap_or_else(Isometry3::identity)
    }
}

/// Computes every frame and the tip of `arm` at `posture` (radians, chain order) into `pose`.
pub fn forward_kinematics(arm: &ArmModel, posture: &[Real], pose: &mut ArmPose) {
    debug_assert_eq!(posture.len(), arm.dof());
    for (k, (joint, angle)) in arm.joints.iter().zip(posture).enumerate() {
        let rotation = UnitQuaternion::from_axis_angle(&joint.axis, *angle);
        let local =
            Isometry3::from_parts(joint.origin.translation, joint.origin.rotation * rotation);
        pose.frames[k + 1] = pose.frames[k] * local;
    }
    pose.tip = pose.flange() * arm.tip_in_last_frame;
}

/// The pose of `arm` at `posture`, freshly allocated (for callers outside the hot loop).
pub fn pose_at(arm: &ArmModel, posture: &[Real]) -> ArmPose {
    let mut pose = ArmPose::new(arm.dof());
    forward_kinematics(arm, posture, &mut pose);
    pose
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::world::test_arm::{start_posture, yumi};

    fn assert_within_mm(actual: &Point3, expected: [Real; 3]) {
        let error = (actual - Point3::from(expected)).norm();
        assert!(error < 1e-3, "{actual:?} is {error} m from {expected:?}");
    }

    #[test]
    fn start_posture_flange_and_tip_match_the_kinematic_figures() {
        let pose = pose_at(&yumi(), &start_posture());
        assert_within_mm(
            &Point3::from(pose.flange().translation.vector),
            [-0.0159, -0.1840, 0.2001],
        );
        assert_within_mm(&pose.tip, [0.1081, -0.1513, 0.1367]);
    }

    #[test]
    fn all_zero_flange_matches_the_kinematic_figures() {
        let pose = pose_at(&yumi(), &[0.0; 7]);
        assert_within_mm(
            &Point3::from(pose.flange().translation.vector),
            [0.5645, 0.0015, 0.4184],
        );
    }
}
