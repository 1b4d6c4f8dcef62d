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
//!
//! Two boxes are tested on all fifteen axes of the separating-axis theorem, so a pair of
//! cuboids reaches parry only when they are within [`MARGIN`] of contact; a capsule and a
//! cuboid are tested, past the boxes, by a lower bound of the distance from the capsule's
//! segment to the cuboid, which leaves for parry only the pairs within a few millimetres. Pairs close to one another at every step (link 2 by the
//! torso, the left arm and the elbow) made parry the largest cost of a step without these
//! (`docs/performance.md`).

use nalgebra::Matrix3;

use crate::math::{Isometry3, Real, Vector3};
use crate::world::arm::ShapeGeometry;
use crate::world::kinematics::ArmPose;

/// Slack of every conservative test, metres (module docs).
pub const MARGIN: Real = 1e-9;

/// A rotation as a matrix.
pub type Rotation = Matrix3<Real>;

/// What an oriented bounding box holds, for the tests past the boxes.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Core {
    /// The box is the shape.
    Cuboid,
    /// A capsule along the box's y axis: its segment is the box's y extent less the radius.
    Capsule {
        /// The capsule's radius.
        radius: Real,
    },
    /// A ball or a mesh's hull: only the box is tested.
    Other,
}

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
    /// What the box holds.
    core: Core,
}

impl BoundingBox {
    /// The box around `geometry` whose centre and axes are `pose` in the shape's frame: the
    /// box itself for a cuboid, and for a capsule (placed along the pose's y axis, parry's
    /// convention) or a ball the box that just contains it; and the ball around the same
    /// centre that contains the shape.
    pub fn new(geometry: &ShapeGeometry, pose: &Isometry3) -> Self {
        let (half_extents, radius, core) = match geometry {
            ShapeGeometry::Cuboid { half_extents, .. } => {
                (*half_extents, half_extents.norm(), Core::Cuboid)
            }
            ShapeGeometry::Capsule { a, b, radius } => {
                let reach = (b - a).norm() / 2.0 + radius;
                (
                    Vector3::new(*radius, reach, *radius),
                    reach,
                    Core::Capsule { radius: *radius },
                )
            }
            ShapeGeometry::Ball { radius, .. } => (Vector3::repeat(*radius), *radius, Core::Other),
            ShapeGeometry::Hull { points } => {
                // The hull's box in the frame, around the pose's centre (which
                // `collision::local_shape` puts at the box's centre).
                let centre = pose.translation.vector;
                let (half, radius) = points.iter().fold(
                    (Vector3::zeros(), 0.0),
                    |(half, radius): (Vector3, Real), p| {
                        let offset = p.coords - centre;
                        (half.sup(&offset.abs()), radius.max(offset.norm()))
                    },
                );
                (half, radius, Core::Other)
            }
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
            core,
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
            core: self.core,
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

/// An oriented box in the base frame, and what it holds.
#[derive(Clone, Copy, Debug)]
pub struct PlacedBox {
    centre: Vector3,
    /// Its axes, as columns.
    rotation: Rotation,
    half_extents: Vector3,
    core: Core,
}

impl PlacedBox {
    /// Whether the two shapes are more than [`MARGIN`] apart by a test that needs no
    /// parry: a capsule's segment against a cuboid grown by the radius (the tighter and
    /// cheaper test, so first), then the boxes on every separating axis (module docs).
    /// `false` means "maybe in contact".
    pub fn apart(&self, other: &PlacedBox) -> bool {
        let segment = match (self.core, other.core) {
            (Core::Capsule { radius }, Core::Cuboid) => other.segment_apart(self, radius),
            (Core::Cuboid, Core::Capsule { radius }) => self.segment_apart(other, radius),
            _ => false,
        };
        segment || self.boxes_apart(other)
    }

    /// The separating-axis test of the two boxes: the six face axes, then the nine edge
    /// axes.
    fn boxes_apart(&self, other: &PlacedBox) -> bool {
        // The other box's axes and centre in this box's frame.
        let axes = self.rotation.transpose() * other.rotation;
        let offset = self.rotation.transpose() * (other.centre - self.centre);
        let spread = axes.abs();
        let other_reach = spread * other.half_extents;
        let own_reach = spread.transpose() * self.half_extents;
        let offset_in_other = axes.transpose() * offset;
        let faces = (0..3).any(|i| {
            offset[i].abs() > self.half_extents[i] + other_reach[i] + MARGIN
                || offset_in_other[i].abs() > other.half_extents[i] + own_reach[i] + MARGIN
        });
        faces || self.edges_apart(&axes, &spread, &offset, other)
    }

    /// The nine axes `a_i x b_j` of the separating-axis test, with `axes`, `spread` and
    /// `offset` as in [`PlacedBox::apart`]. An axis is not normalised, and its length is at
    /// most 1, so a gap of more than [`MARGIN`] along it is more than that along the unit
    /// axis; a near-zero axis (parallel edges) never separates.
    fn edges_apart(
        &self,
        axes: &Rotation,
        spread: &Rotation,
        offset: &Vector3,
        other: &PlacedBox,
    ) -> bool {
        let (a, b) = (&self.half_extents, &other.half_extents);
        (0..3).any(|i| {
            let (i1, i2) = ((i + 1) % 3, (i + 2) % 3);
            (0..3).any(|j| {
                let (j1, j2) = ((j + 1) % 3, (j + 2) % 3);
                let distance = (offset[i2] * axes[(i1, j)] - offset[i1] * axes[(i2, j)]).abs();
                let own = a[i1] * spread[(i2, j)] + a[i2] * spread[(i1, j)];
                let theirs = b[j1] * spread[(i, j2)] + b[j2] * spread[(i, j1)];
                distance > own + theirs + MARGIN
            })
        })
    }

    /// Whether the capsule `capsule` (radius `radius`) is more than [`MARGIN`] from this
    /// cuboid: its segment's distance to the cuboid, bounded below, exceeds the radius.
    ///
    /// Along the segment, `f(t)` = the distance from its point at `t` to the cuboid is
    /// convex (the distance to a convex set is), so on each half of the segment `f` lies
    /// above the tangents at the half's two ends, and the lowest point of the higher of
    /// the two tangents bounds `f` below there. Three points on the segment: clamping
    /// each into the cuboid gives `f` and its slope.
    fn segment_apart(&self, capsule: &PlacedBox, radius: Real) -> bool {
        let half_length = capsule.half_extents.y - radius;
        let axis = capsule.rotation.column(1) * half_length;
        let start = self.rotation.transpose() * (capsule.centre - axis - self.centre);
        let span = self.rotation.transpose() * (axis * 2.0);
        let clearance = radius + MARGIN;
        // Distance and its slope along the segment at `t` (a point inside: distance 0).
        let at = |t: Real| -> (Real, Real) {
            let point = start + span * t;
            let gap = point - point.sup(&-self.half_extents).inf(&self.half_extents);
            let distance = gap.norm();
            if distance == 0.0 {
                (0.0, 0.0)
            } else {
                (distance, gap.dot(&span) / distance)
            }
        };
        let ends = [at(0.0), at(0.5), at(1.0)];
        if ends.iter().any(|&(distance, _)| distance <= clearance) {
            return false;
        }
        ends.windows(2).zip([0.0, 0.5]).all(|(pair, from)| {
            let ((f_a, g_a), (f_b, g_b)) = (pair[0], pair[1]);
            let lowest = if g_a >= 0.0 {
                f_a
            } else if g_b <= 0.0 {
                f_b
            } else {
                // The tangents meet inside the half: there the higher one is lowest.
                let meet = (f_b - f_a + g_a * from - g_b * (from + 0.5)) / (g_a - g_b);
                f_a + g_a * (meet.clamp(from, from + 0.5) - from)
            };
            lowest > clearance
        })
    }
}

/// Every frame's rotation as a matrix, once per step, into `rotations`.
pub fn frame_rotations(pose: &ArmPose, rotations: &mut Vec<Rotation>) {
    rotations.resize(pose.frames.len(), Rotation::identity());
    for (rotation, frame) in rotations.iter_mut().zip(&pose.frames) {
        *rotation = frame.rotation.to_rotation_matrix().into_inner();
    }
}

/// Axis-aligned world bounds of a shape attached to a frame at `frame`; exact in z for
/// capsules, balls, boxes and hulls (the lowest point, corner or vertex).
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
        ShapeGeometry::Hull { points } => points.iter().fold(
            (
                Vector3::repeat(Real::INFINITY),
                Vector3::repeat(Real::NEG_INFINITY),
            ),
            |(lower, upper), p| {
                let q = (frame * p).coords;
                (lower.inf(&q), upper.sup(&q))
            },
        ),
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
