//! The collision model's static obstacles: the torso, the left arm mirrored at the start
//! posture, and the scenario's boxes, each with its bounds, its oriented box and its parry
//! shape. A child of `collision.rs`, so that parry stays behind that file.

use parry3d_f64::math::Pose;
use parry3d_f64::shape::Shape;
use serde::{Deserialize, Serialize};

use super::{CollisionSettings, local_shape, parry_shape};
use crate::math::{Isometry3, Point3, Vector3};
use crate::range;
use crate::world::arm::{ArmModel, ShapeGeometry};
use crate::world::kinematics::ArmPose;
use crate::world::shape_bounds::{BoundingBox, PlacedBox, exact_bounds as bounds};

/// A box obstacle a scenario declares, axis-aligned in the base frame.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct BoxObstacle {
    /// Centre (metres, base frame).
    #[serde(deserialize_with = "range::finite_vector")]
    pub centre: Vector3,
    /// Half of each side.
    #[serde(deserialize_with = "range::positive_vector")]
    pub half_extents: Vector3,
}

/// What a static obstacle is, for the pair rules.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(super) enum ObstacleKind {
    Torso,
    LeftArm,
    Scenario,
}

/// A static obstacle: its bounds, the oriented box around it, its parry shape and pose.
pub(super) struct Obstacle {
    pub(super) name: String,
    pub(super) kind: ObstacleKind,
    pub(super) lower: Vector3,
    pub(super) upper: Vector3,
    pub(super) bounding: PlacedBox,
    pub(super) pose: Pose,
    pub(super) shape: Box<dyn Shape>,
}

/// Every static obstacle: the base shapes (the torso), the left arm mirrored at the start
/// posture when the settings want it, and the scenario's boxes.
pub(super) fn gather_obstacles(
    arm: &ArmModel,
    start: &ArmPose,
    settings: &CollisionSettings,
    boxes: &[BoxObstacle],
) -> Vec<Obstacle> {
    let mut obstacles = Vec::new();
    for base in &arm.base_shapes {
        obstacles.push(static_obstacle(
            "torso",
            ObstacleKind::Torso,
            &base.geometry,
            &Isometry3::identity(),
        ));
    }
    if settings.left_arm {
        for shape in &arm.link_shapes {
            let mirrored = mirror(&shape.geometry, &start.frames[shape.frame]);
            obstacles.push(static_obstacle(
                "left arm",
                ObstacleKind::LeftArm,
                &mirrored,
                &Isometry3::identity(),
            ));
        }
    }
    for (index, obstacle) in boxes.iter().enumerate() {
        let geometry = ShapeGeometry::Cuboid {
            pose: Isometry3::translation(obstacle.centre.x, obstacle.centre.y, obstacle.centre.z),
            half_extents: obstacle.half_extents,
        };
        obstacles.push(static_obstacle(
            &format!("obstacle {}", index + 1),
            ObstacleKind::Scenario,
            &geometry,
            &Isometry3::identity(),
        ));
    }
    obstacles
}

/// A static obstacle from a shape attached to `frame`.
fn static_obstacle(
    name: &str,
    kind: ObstacleKind,
    geometry: &ShapeGeometry,
    frame: &Isometry3,
) -> Obstacle {
    let (lower, upper) = bounds(geometry, frame);
    let (pose, shape) = parry_shape(geometry, frame);
    Obstacle {
        name: name.to_string(),
        kind,
        lower,
        upper,
        bounding: placed_static(geometry, frame),
        pose,
        shape,
    }
}

/// The oriented box around a shape attached to `frame`, in the base frame.
pub(super) fn placed_static(geometry: &ShapeGeometry, frame: &Isometry3) -> PlacedBox {
    let (local_pose, _) = local_shape(geometry);
    let bounding = BoundingBox::new(geometry, &local_pose);
    let rotation = frame.rotation.to_rotation_matrix().into_inner();
    bounding.placed(
        &rotation,
        &bounding.centre(&rotation, &frame.translation.vector),
    )
}

/// The mirror image through the base's xz plane (y -> -y) of a shape attached to `frame`,
/// in the base frame. A box's mirrored rotation M R M (M = diag(1, -1, 1)) is a rotation.
pub(super) fn mirror(geometry: &ShapeGeometry, frame: &Isometry3) -> ShapeGeometry {
    let flip = |p: Point3| Point3::new(p.x, -p.y, p.z);
    match geometry {
        ShapeGeometry::Capsule { a, b, radius } => ShapeGeometry::Capsule {
            a: flip(frame * a),
            b: flip(frame * b),
            radius: *radius,
        },
        ShapeGeometry::Ball { centre, radius } => ShapeGeometry::Ball {
            centre: flip(frame * centre),
            radius: *radius,
        },
        ShapeGeometry::Hull { points } => ShapeGeometry::Hull {
            points: points.iter().map(|p| flip(frame * p)).collect(),
        },
        ShapeGeometry::Cuboid { pose, half_extents } => {
            let world = frame * pose;
            let m = nalgebra::Matrix3::from_diagonal(&Vector3::new(1.0, -1.0, 1.0));
            let rotation = m * world.rotation.to_rotation_matrix().into_inner() * m;
            let rotation = nalgebra::Rotation3::from_matrix_unchecked(rotation);
            let centre = flip(Point3::from(world.translation.vector));
            ShapeGeometry::Cuboid {
                pose: Isometry3::from_parts(
                    centre.coords.into(),
                    nalgebra::UnitQuaternion::from_rotation_matrix(&rotation),
                ),
                half_extents: *half_extents,
            }
        }
    }
}
