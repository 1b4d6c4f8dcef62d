//! The arm as the simulator needs it: a serial chain of revolute joints, its collision
//! shapes, and the tool tip. Built from a URDF by [`crate::world::urdf`].

use nalgebra::Unit;

use crate::math::{Isometry3, Point3, Real, Vector3};

/// One moving joint of the chain.
#[derive(Clone, Debug)]
pub struct ArmJoint {
    /// The URDF joint name.
    pub name: String,
    /// The name of the link the joint moves.
    pub child_link: String,
    /// Transform from the previous moving frame to this joint's frame at angle 0 (any fixed
    /// joints between the two are folded in).
    pub origin: Isometry3,
    /// Rotation axis in the joint frame.
    pub axis: Unit<Vector3>,
    /// Lower limit (radians).
    pub lower: Real,
    /// Upper limit (radians).
    pub upper: Real,
    /// Largest speed (radians per second), the URDF's `<limit velocity>`; infinite when
    /// the URDF gives none (0 or absent). Sets the robot time of a primitive (SPEC 1.3).
    pub max_speed: Real,
}

/// The geometry of one collision shape, in the frame it is attached to.
#[derive(Clone, Debug, PartialEq)]
pub enum ShapeGeometry {
    /// A segment swept by a ball (URDF cylinders are read as capsules of the same radius and
    /// axis length: slightly larger at the ends, never smaller).
    Capsule {
        /// One end of the segment.
        a: Point3,
        /// The other end.
        b: Point3,
        radius: Real,
    },
    /// A box.
    Cuboid {
        /// Pose of the box centre.
        pose: Isometry3,
        /// Half of each side.
        half_extents: Vector3,
    },
    /// A ball.
    Ball { centre: Point3, radius: Real },
    /// The convex hull of a collision mesh: its vertices (every one on the hull).
    Hull {
        /// The hull's vertices.
        points: Vec<Point3>,
    },
}

/// A collision shape attached to one of the chain's frames.
#[derive(Clone, Debug)]
pub struct LinkShape {
    /// The URDF link it belongs to.
    pub link: String,
    /// The frame it moves with: 0 is the base, `k` the frame after the `k`-th moving joint.
    pub frame: usize,
    /// Its geometry in that frame.
    pub geometry: ShapeGeometry,
}

/// A serial arm: moving joints from the base to the tip link, shapes, and the tool tip.
#[derive(Clone, Debug)]
pub struct ArmModel {
    /// Where the model came from (a file path, or `embedded:` and the asset name).
    pub source: String,
    /// The files it was read from, in the order read, each once: the URDF, then the mesh
    /// files its collision shapes name (none for the embedded YuMi). A save records their
    /// digests, so that a resume can tell the arm it would build is not the one saved.
    pub files: Vec<std::path::PathBuf>,
    /// The moving joints in chain order.
    pub joints: Vec<ArmJoint>,
    /// The name of the link carrying the tool.
    pub tip_link: String,
    /// The tool tip in the last moving frame (the tip link's fixed offset and the scenario's
    /// tip offset composed).
    pub tip_in_last_frame: Point3,
    /// Shapes attached to moving frames (frame >= 1).
    pub link_shapes: Vec<LinkShape>,
    /// Shapes fixed to the base (the torso).
    pub base_shapes: Vec<LinkShape>,
}

impl ArmModel {
    /// Number of moving joints.
    pub fn dof(&self) -> usize {
        self.joints.len()
    }

    /// Clamps each angle of `posture` to its joint's limits.
    pub fn clamp_posture(&self, posture: &mut [Real]) {
        for (angle, joint) in posture.iter_mut().zip(&self.joints) {
            *angle = angle.clamp(joint.lower, joint.upper);
        }
    }

    /// The joint whose limits `angle` violates, if any (first one).
    pub fn first_out_of_limits(&self, posture: &[Real]) -> Option<usize> {
        posture
            .iter()
            .zip(&self.joints)
            .position(|(angle, joint)| *angle < joint.lower || *angle > joint.upper)
    }
}
