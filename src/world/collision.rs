//! The only user of parry: the arm's shapes against the work surface, the torso and the
//! scenario's box obstacles.
//!
//! The work surface is the plane z = 0 and every obstacle is tested first against its
//! axis-aligned bounds, both in closed form on nalgebra values; parry's exact
//! intersection test runs only when a shape's bounds overlap an obstacle's, so the common
//! case (the arm well clear of everything) costs a few comparisons per shape.

use parry3d_f64::math::{Pose, Rot3, Vector};
use parry3d_f64::query::intersection_test;
use parry3d_f64::shape::{Ball, Capsule, Cuboid, Shape};

use serde::{Deserialize, Serialize};

use crate::math::{Isometry3, Point3, Vector3};
use crate::range;
use crate::world::arm::{ArmModel, ShapeGeometry};
use crate::world::kinematics::ArmPose;

/// Frames up to this index (links 1 and 2) sit on the torso by construction and are not
/// tested against it.
pub const TORSO_EXEMPT_FRAMES: usize = 2;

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

/// What a shape hit.
#[derive(Clone, Debug, PartialEq)]
pub struct Contact {
    /// The link whose shape collided.
    pub link: String,
    /// `work surface`, `torso` or `obstacle N` (1-based, in the scenario's order).
    pub with: String,
}

/// A static obstacle: its bounds, its parry shape and pose, and which frames it concerns.
struct Obstacle {
    name: String,
    lower: Vector3,
    upper: Vector3,
    pose: Pose,
    shape: Box<dyn Shape>,
    /// Frames at or below this index are not tested against this obstacle.
    exempt_frames: usize,
}

/// The arm's collision shapes and the world's obstacles, ready to test postures against.
pub struct CollisionModel {
    shapes: Vec<(String, usize, ShapeGeometry)>,
    obstacles: Vec<Obstacle>,
}

impl CollisionModel {
    /// Gathers the arm's shapes, its base shapes (the torso) and the scenario's boxes.
    pub fn new(arm: &ArmModel, boxes: &[BoxObstacle]) -> Self {
        let shapes = arm
            .link_shapes
            .iter()
            .map(|s| (s.link.clone(), s.frame, s.geometry.clone()))
            .collect();
        let mut obstacles = Vec::new();
        for base in &arm.base_shapes {
            let (lower, upper) = bounds(&base.geometry, &Isometry3::identity());
            let (pose, shape) = parry_shape(&base.geometry, &Isometry3::identity());
            obstacles.push(Obstacle {
                name: "torso".to_string(),
                lower,
                upper,
                pose,
                shape,
                exempt_frames: TORSO_EXEMPT_FRAMES,
            });
        }
        for (index, obstacle) in boxes.iter().enumerate() {
            obstacles.push(Obstacle {
                name: format!("obstacle {}", index + 1),
                lower: obstacle.centre - obstacle.half_extents,
                upper: obstacle.centre + obstacle.half_extents,
                pose: Pose::from_translation(to_vector(&obstacle.centre)),
                shape: Box::new(Cuboid::new(to_vector(&obstacle.half_extents))),
                exempt_frames: 0,
            });
        }
        Self { shapes, obstacles }
    }

    /// The first contact of the arm at `pose`, or `None` when it is clear of everything.
    pub fn first_contact(&self, pose: &ArmPose) -> Option<Contact> {
        for (link, frame, geometry) in &self.shapes {
            let frame_pose = &pose.frames[*frame];
            let (lower, upper) = bounds(geometry, frame_pose);
            // The bounds are exact in z for capsules, balls and boxes (the lowest corner).
            if lower.z < 0.0 {
                return Some(Contact {
                    link: link.clone(),
                    with: "work surface".to_string(),
                });
            }
            for obstacle in &self.obstacles {
                if *frame <= obstacle.exempt_frames || !overlaps(&lower, &upper, obstacle) {
                    continue;
                }
                let (shape_pose, shape) = parry_shape(geometry, frame_pose);
                let hit = intersection_test(
                    &shape_pose,
                    shape.as_ref(),
                    &obstacle.pose,
                    obstacle.shape.as_ref(),
                )
                .map(|result| result.intersecting)
                // Every pair used here (capsule, box, ball) is supported; an unsupported
                // pair would be a bug, and counting it as a hit keeps the arm safe.
                .unwrap_or(true);
                if hit {
                    return Some(Contact {
                        link: link.clone(),
                        with: obstacle.name.clone(),
                    });
                }
            }
        }
        None
    }
}

/// Axis-aligned world bounds of a shape attached to a frame at `frame`.
fn bounds(geometry: &ShapeGeometry, frame: &Isometry3) -> (Vector3, Vector3) {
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

fn overlaps(lower: &Vector3, upper: &Vector3, obstacle: &Obstacle) -> bool {
    (0..3).all(|i| lower[i] <= obstacle.upper[i] && upper[i] >= obstacle.lower[i])
}

/// The parry shape and pose of a shape attached to `frame`.
fn parry_shape(geometry: &ShapeGeometry, frame: &Isometry3) -> (Pose, Box<dyn Shape>) {
    match geometry {
        ShapeGeometry::Capsule { a, b, radius } => {
            let a = frame * a;
            let b = frame * b;
            (
                Pose::IDENTITY,
                Box::new(Capsule::new(
                    to_vector(&a.coords),
                    to_vector(&b.coords),
                    *radius,
                )),
            )
        }
        ShapeGeometry::Cuboid { pose, half_extents } => {
            let world = frame * pose;
            (
                to_pose(&world),
                Box::new(Cuboid::new(to_vector(half_extents))),
            )
        }
        ShapeGeometry::Ball { centre, radius } => {
            let c: Point3 = frame * centre;
            (
                Pose::from_translation(to_vector(&c.coords)),
                Box::new(Ball::new(*radius)),
            )
        }
    }
}

fn to_vector(v: &Vector3) -> Vector {
    Vector::new(v.x, v.y, v.z)
}

fn to_pose(iso: &Isometry3) -> Pose {
    let q = iso.rotation.quaternion();
    Pose::from_parts(
        to_vector(&iso.translation.vector),
        Rot3::from_xyzw(q.i, q.j, q.k, q.w),
    )
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::world::kinematics::pose_at;
    use crate::world::test_arm::{start_posture as start, yumi};

    #[test]
    fn the_start_posture_is_clear_of_everything() {
        let arm = yumi();
        let model = CollisionModel::new(&arm, &[]);
        assert_eq!(model.first_contact(&pose_at(&arm, &start())), None);
    }

    #[test]
    fn the_torso_of_the_kinematic_figures_would_hold_the_start_posture() {
        // Why the embedded torso is narrower than yumi-kinematics.md's rough box: with
        // y in [-0.2, 0.2] the forearm and hand at the start posture are inside it.
        let arm = yumi();
        let rough = BoxObstacle {
            centre: Vector3::new(-0.113, 0.0, 0.2355),
            half_extents: Vector3::new(0.248, 0.2, 0.2355),
        };
        let mut no_torso = arm.clone();
        no_torso.base_shapes.clear();
        let model = CollisionModel::new(&no_torso, &[rough]);
        let contact = model
            .first_contact(&pose_at(&arm, &start()))
            .expect("a contact");
        assert_eq!(contact.with, "obstacle 1");
    }

    #[test]
    fn an_arm_swung_through_the_plane_collides_with_the_surface() {
        let mut arm = yumi();
        arm.base_shapes.clear();
        let model = CollisionModel::new(&arm, &[]);
        // A posture found by sampling: the forearm swung down through the plane.
        let posture = [2.2, -2.3, -1.1, -1.4, -3.4, 1.2, 0.5];
        let pose = pose_at(&arm, &posture);
        assert!(pose.frames.iter().any(|f| f.translation.vector.z < -0.1));
        let contact = model.first_contact(&pose).expect("a contact");
        assert_eq!(contact.with, "work surface");
    }

    #[test]
    fn a_box_around_the_hand_is_hit_and_one_beside_its_bounds_is_not() {
        let arm = yumi();
        let pose = pose_at(&arm, &start());
        let around = BoxObstacle {
            centre: pose.tip.coords,
            half_extents: Vector3::new(0.01, 0.01, 0.01),
        };
        let hit = CollisionModel::new(&arm, &[around]).first_contact(&pose);
        // The tip itself is no collision shape: a small box at the tip touches only what
        // reaches it; the hand box ends 4.2 cm above the tip.
        assert_eq!(hit, None);
        let flange = pose.flange().translation.vector;
        let on_hand = BoxObstacle {
            centre: flange,
            half_extents: Vector3::new(0.01, 0.01, 0.01),
        };
        let hit = CollisionModel::new(&arm, &[on_hand]).first_contact(&pose);
        assert_eq!(hit.map(|c| c.with), Some("obstacle 1".to_string()));
    }

    #[test]
    fn links_one_and_two_are_not_tested_against_the_torso() {
        let arm = yumi();
        let model = CollisionModel::new(&arm, &[]);
        // The shoulder capsules overlap the torso box at every posture by construction.
        let pose = pose_at(&arm, &[0.0; 7]);
        assert_eq!(model.first_contact(&pose), None);
    }
}
