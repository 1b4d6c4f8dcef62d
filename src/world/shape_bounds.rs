//! Closed-form bounds of the collision shapes on nalgebra values, in front of parry's
//! exact tests in [`crate::world::collision`].
//!
//! Two kinds. The exact axis-aligned bounds ([`exact_bounds`]) are what the surface test and
//! every pair test have always used: the surface test is their lowest z, and a pair reaches
//! parry only when they overlap. The conservative ones ([`BoundingBox`], [`PlacedBox`]) are
//! a ball and an oriented box around each shape, placed at every step from one rotation matrix per
//! frame ([`frame_rotations`]) rather than a quaternion composed and converted per shape;
//! they only ever reject: a test on them answers "apart" only when the two shapes are more
//! than [`MARGIN`] apart in exact arithmetic. That is far beyond the rounding of these sums
//! (about 1e-16 m on an arm a metre long) and parry's own tolerance (GJK reports contact
//! within about 2e-14 m, the box SAT at separation 0), so a pair they reject is one the
//! exact bounds or parry would have found apart too: skipping it changes no result, and a
//! pair they do not reject goes through the exact bounds and parry as before.

use nalgebra::Matrix3;

use crate::math::{Isometry3, Real, Vector3};
use crate::world::arm::ShapeGeometry;
use crate::world::kinematics::ArmPose;

/// Slack of every conservative test, metres (module docs).
pub const MARGIN: Real = 1e-9;

/// A rotation as a matrix.
pub type Rotation = Matrix3<Real>;

/// An oriented box and a ball that contain a shape, in the frame the shape is attached to.
#[derive(Clone, Debug)]
pub struct BoundingBox {
    /// The centre of both.
    centre: Vector3,
    /// `None` when the box is aligned with its frame (every box of the embedded YuMi).
    rotation: Option<Rotation>,
    half_extents: Vector3,
    /// Half extents along the frame's axes of the box: `|rotation| half_extents`.
    frame_half_extents: Vector3,
    /// The ball's radius.
    radius: Real,
}

impl BoundingBox {
    /// The box around `geometry` whose centre and axes are `pose` in the shape's frame: the
    /// box itself for a cuboid, and for a capsule (placed along the pose's y axis, parry's
    /// convention) or a ball the box that just contains it; and the ball around the same
    /// centre that contains the shape.
    pub fn new(geometry: &ShapeGeometry, pose: &Isometry3) -> Self {
        let (half_extents, radius) = match geometry {
            ShapeGeometry::Cuboid { half_extents, .. } => (*half_extents, half_extents.norm()),
            ShapeGeometry::Capsule { a, b, radius } => {
                let reach = (b - a).norm() / 2.0 + radius;
                (Vector3::new(*radius, reach, *radius), reach)
            }
            ShapeGeometry::Ball { radius, .. } => (Vector3::repeat(*radius), *radius),
        };
        let rotation = (pose.rotation != nalgebra::UnitQuaternion::identity())
            .then(|| pose.rotation.to_rotation_matrix().into_inner());
        let frame_half_extents = match &rotation {
            Some(rotation) => rotation.abs() * half_extents,
            None => half_extents,
        };
        Self {
            centre: pose.translation.vector,
            rotation,
            half_extents,
            frame_half_extents,
            radius,
        }
    }

    /// The radius of the ball around [`BoundingBox::centre`] that contains the shape.
    #[inline]
    pub fn radius(&self) -> Real {
        self.radius
    }

    /// The centre in the base frame when the frame has rotation `rotation` and origin
    /// `origin`.
    #[inline]
    pub fn centre(&self, rotation: &Rotation, origin: &Vector3) -> Vector3 {
        rotation * self.centre + origin
    }

    /// Axis-aligned bounds around the box, with [`MARGIN`] to spare on every side, when the
    /// frame has rotation `rotation` and the centre is at `centre` (base frame).
    #[inline]
    pub fn bounds(&self, rotation: &Rotation, centre: &Vector3) -> (Vector3, Vector3) {
        let extent = rotation.abs() * self.frame_half_extents + Vector3::repeat(MARGIN);
        (centre - extent, centre + extent)
    }

    /// The box in the base frame when the frame has rotation `rotation` and the centre is
    /// at `centre` (base frame).
    #[inline]
    pub fn placed(&self, rotation: &Rotation, centre: &Vector3) -> PlacedBox {
        PlacedBox {
            centre: *centre,
            rotation: match &self.rotation {
                Some(local) => rotation * local,
                None => *rotation,
            },
            half_extents: self.half_extents,
        }
    }
}

/// Whether a ball is more than [`MARGIN`] outside the axis-aligned box `[lower, upper]`
/// along one of its axes.
#[inline]
pub fn ball_outside(centre: &Vector3, radius: Real, lower: &Vector3, upper: &Vector3) -> bool {
    let reach = radius + MARGIN;
    (0..3).any(|i| centre[i] - reach > upper[i] || centre[i] + reach < lower[i])
}

/// Whether two balls are more than [`MARGIN`] apart.
#[inline]
pub fn balls_apart(centre_a: &Vector3, radius_a: Real, centre_b: &Vector3, radius_b: Real) -> bool {
    let reach = radius_a + radius_b + MARGIN;
    (centre_b - centre_a).norm_squared() > reach * reach
}

/// An oriented box in the base frame.
#[derive(Clone, Copy, Debug)]
pub struct PlacedBox {
    centre: Vector3,
    /// Its axes, as columns.
    rotation: Rotation,
    half_extents: Vector3,
}

impl PlacedBox {
    /// Whether the two boxes are more than [`MARGIN`] apart along a face normal of either:
    /// the face axes of the separating-axis test, enough to skip most pairs whose
    /// bounds overlap; the exact test (edge axes, capsules) stays parry's.
    pub fn apart(&self, other: &PlacedBox) -> bool {
        // The other box's axes and centre in this box's frame.
        let axes = self.rotation.transpose() * other.rotation;
        let offset = self.rotation.transpose() * (other.centre - self.centre);
        let spread = axes.abs();
        let other_reach = spread * other.half_extents;
        let own_reach = spread.transpose() * self.half_extents;
        let offset_in_other = axes.transpose() * offset;
        (0..3).any(|i| {
            offset[i].abs() > self.half_extents[i] + other_reach[i] + MARGIN
                || offset_in_other[i].abs() > other.half_extents[i] + own_reach[i] + MARGIN
        })
    }
}

/// Every frame's rotation as a matrix, once per step, into `rotations`.
pub fn frame_rotations(pose: &ArmPose, rotations: &mut Vec<Rotation>) {
    rotations.clear();
    rotations.extend(
        pose.frames
            .iter()
            .map(|frame| frame.rotation.to_rotation_matrix().into_inner()),
    );
}

/// Axis-aligned world bounds of a shape attached to a frame at `frame`; exact in z for
/// capsules, balls and boxes (the lowest point, or corner).
pub fn exact_bounds(geometry: &ShapeGeometry, frame: &Isometry3) -> (Vector3, Vector3) {
    match geometry {
        ShapeGeometry::Capsule { a, b, radius } => {
            let a = (frame * a).coords;
            let b = (frame * b).coords;
            let r = Vector3::repeat(*radius);
            (a.inf(&b) - r, a.sup(&b) + r)
        }
        ShapeGeometry::Cuboid { pose, half_extents } => {
            let world = frame * pose;
            let rotation = world.rotation.to_rotation_matrix();
            let extent = rotation.matrix().abs() * half_extents;
            let centre = world.translation.vector;
            (centre - extent, centre + extent)
        }
        ShapeGeometry::Ball { centre, radius } => {
            let c = (frame * centre).coords;
            let r = Vector3::repeat(*radius);
            (c - r, c + r)
        }
    }
}

/// Whether two axis-aligned boxes overlap (touching counts).
pub fn boxes_overlap(
    lower_a: &Vector3,
    upper_a: &Vector3,
    lower_b: &Vector3,
    upper_b: &Vector3,
) -> bool {
    (0..3).all(|i| lower_a[i] <= upper_b[i] && upper_a[i] >= lower_b[i])
}
