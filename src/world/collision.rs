//! With its child `collision_parry.rs`, the only user of parry: the arm's shapes against
//! the work surface, the torso, the left arm, the scenario's box obstacles and one another
//! (SPEC 1.3).
//!
//! The work surface is the plane `z = surface_z` and every shape is tested first against
//! axis-aligned bounds, in closed form on nalgebra values; parry's exact intersection test
//! runs only when two shapes' bounds overlap, so the common case (the arm well clear of
//! everything) costs a few comparisons per shape.
//!
//! Which pairs are tested follows the convention of MoveIt's setup assistant (its SRDF
//! "adjacent" and "default" disabled pairs): two shapes of neighbouring frames in the chain
//! are never tested (they share a joint); a pair already in contact at the start posture
//! is never tested when it is one of the arm's own pairs, or a shape of the first two
//! moving frames (the shoulder, which turns on the torso) against the torso or the left
//! arm. Any other contact at the start posture is an error of the scenario
//! ([`CollisionModel::new`] reports it), so no pair is silently dropped. Then, as MoveIt's
//! "never in collision" pairs, a pair of the arm's own shapes, or of a shape and the torso
//! or the left arm, that is in contact in none of [`NEVER_SAMPLES`] postures drawn
//! uniformly within the joint limits (a fixed seed) is not tested: the joint limits keep
//! those shapes apart. On the embedded YuMi this drops the pairs that sit close by
//! construction and were tested at every step without ever touching (link 1 and link 3
//! around the short link 2, the far half of link 2 and the elbow, the forearm and link 6),
//! which made a simulation step 7.3 times the cost of the kinematics (4.6 without them,
//! `docs/performance.md`). Scenario obstacles
//! are always tested.
//!
//! In front of the exact bounds and parry, each step places an oriented box around every
//! shape from one rotation matrix per frame, and tests on those boxes skip the shapes
//! far from the surface and the pairs far apart ([`crate::world::shape_bounds`]); they
//! only reject pairs the exact tests would find apart, so every result is the same.

use parry3d_f64::math::Pose;
use parry3d_f64::shape::{Cuboid, Shape};

use serde::{Deserialize, Serialize};

use crate::math::{Isometry3, Point3, Real, Vector3};
use crate::range;
use crate::world::arm::{ArmModel, ShapeGeometry};
use crate::world::kinematics::{ArmPose, pose_at};
use crate::world::shape_bounds::{
    BoundingBox, MARGIN, PlacedBox, Rotation, ball_outside, boxes_overlap, exact_bounds as bounds,
    frame_rotations,
};

/// Frames up to this index (links 1 and 2) sit on the shoulder: their shapes in contact with
/// the torso or the left arm at the start posture are not tested against them.
pub const SHOULDER_FRAMES: usize = 2;
/// Postures sampled to find the pairs that are never in contact (module docs); MoveIt's
/// setup assistant samples as many by default.
pub const NEVER_SAMPLES: usize = 10_000;
/// Seed of that sample, fixed so that every build of a world tests the same pairs.
const NEVER_SEED: u64 = 0x5eed_c011;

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
    /// `work surface`, `torso`, `left arm`, `obstacle N` (1-based, in the scenario's order)
    /// or the name of another link of the arm.
    pub with: String,
}

/// What the arm can hit besides the surface and the scenario's boxes.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct CollisionSettings {
    /// Height of the work surface in the base frame, metres.
    pub surface_z: Real,
    /// Whether the arm's mirror image through the base's xz plane, standing at the start
    /// posture, is an obstacle (the YuMi's left arm).
    pub left_arm: bool,
}

/// What a static obstacle is, for the pair rules.
#[derive(Clone, Copy, Debug, PartialEq)]
enum ObstacleKind {
    Torso,
    LeftArm,
    Scenario,
}

/// A static obstacle: its bounds, the oriented box around it, its parry shape and pose.
struct Obstacle {
    name: String,
    kind: ObstacleKind,
    lower: Vector3,
    upper: Vector3,
    bounding: PlacedBox,
    pose: Pose,
    shape: Box<dyn Shape>,
}

/// A moving shape of the arm, its parry shape built once in its frame, and the obstacles
/// and shapes it is tested against.
struct MovingShape {
    link: String,
    frame: usize,
    geometry: ShapeGeometry,
    /// The parry shape and its pose in the frame: each step only composes the frame's pose.
    local_pose: Isometry3,
    shape: Box<dyn Shape>,
    /// The oriented box around the shape, in the frame.
    bounding: BoundingBox,
    obstacles: Vec<usize>,
    /// The union of the bounds of the obstacles in `obstacles`: a shape outside it skips
    /// them all.
    obstacles_lower: Vector3,
    obstacles_upper: Vector3,
    others: Vec<usize>,
}

impl MovingShape {
    /// The shape's parry pose when its frame is at `frame`.
    fn pose(&self, frame: &Isometry3) -> Pose {
        to_pose(&(frame * self.local_pose))
    }
}

/// Buffers of [`CollisionModel::first_contact_in`], kept by the caller between steps.
#[derive(Clone, Debug, Default)]
pub struct CollisionScratch {
    /// Each frame's rotation matrix at this step.
    rotations: Vec<Rotation>,
    /// Each shape's bounding centre at this step.
    centres: Vec<Vector3>,
    /// Each shape's exact bounds at this step, when a test has needed them.
    exact: ExactBounds,
}

/// Each shape's exact bounds, computed when a test first needs them, and the step they
/// were computed at (`bounds[i]` holds this step's bounds when `stamps[i] == step`). A
/// field of its own, so that the step's rotations can be read while it is filled.
#[derive(Clone, Debug, Default)]
struct ExactBounds {
    bounds: Vec<(Vector3, Vector3)>,
    stamps: Vec<u64>,
    step: u64,
}

impl ExactBounds {
    /// A new step for `shapes` shapes: every bound computed before is stale.
    fn next_step(&mut self, shapes: usize) {
        // Stamps start at 0 and steps count from 1, so no stale bounds are ever used.
        self.step += 1;
        self.bounds
            .resize(shapes, (Vector3::zeros(), Vector3::zeros()));
        self.stamps.resize(shapes, 0);
    }

    /// The exact bounds of `shape` (the `index`-th) with its frame at `frame`, computed once
    /// per step.
    fn get(&mut self, index: usize, shape: &MovingShape, frame: &Isometry3) -> (Vector3, Vector3) {
        if self.stamps[index] != self.step {
            self.bounds[index] = bounds(&shape.geometry, frame);
            self.stamps[index] = self.step;
        }
        self.bounds[index]
    }
}

/// A contact at the start posture that no rule allows: the scenario cannot be run.
#[derive(Clone, Debug, PartialEq)]
pub struct StartContact(pub Contact);

/// The arm's collision shapes and the world's obstacles, ready to test postures against.
pub struct CollisionModel {
    surface_z: Real,
    shapes: Vec<MovingShape>,
    obstacles: Vec<Obstacle>,
    /// The tested pairs of the arm's own shapes, in the order of each shape's `others`,
    /// with the square of the distance between their bounding centres beyond which they
    /// are apart (the radii and [`MARGIN`]).
    self_pairs: Vec<(usize, usize, Real)>,
}

/// Every static obstacle: the base shapes (the torso), the left arm mirrored at the start
/// posture when the settings want it, and the scenario's boxes.
fn gather_obstacles(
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
        obstacles.push(Obstacle {
            name: format!("obstacle {}", index + 1),
            kind: ObstacleKind::Scenario,
            lower: obstacle.centre - obstacle.half_extents,
            upper: obstacle.centre + obstacle.half_extents,
            bounding: placed_static(&geometry, &Isometry3::identity()),
            pose: Pose::from_translation(to_vector(&obstacle.centre)),
            shape: Box::new(Cuboid::new(to_vector(&obstacle.half_extents))),
        });
    }
    obstacles
}

impl CollisionModel {
    /// Gathers the arm's shapes, its base shapes (the torso), the left arm and the
    /// scenario's boxes, and decides which pairs to test from the start posture (module
    /// docs); a contact at the start posture that no rule allows is returned as an error.
    pub fn new(
        arm: &ArmModel,
        start_posture: &[Real],
        settings: &CollisionSettings,
        boxes: &[BoxObstacle],
    ) -> Result<Self, StartContact> {
        let start = pose_at(arm, start_posture);
        let obstacles = gather_obstacles(arm, &start, settings, boxes);
        let mut shapes: Vec<MovingShape> = arm
            .link_shapes
            .iter()
            .map(|s| {
                let (local_pose, shape) = local_shape(&s.geometry);
                MovingShape {
                    link: s.link.clone(),
                    frame: s.frame,
                    geometry: s.geometry.clone(),
                    bounding: BoundingBox::new(&s.geometry, &local_pose),
                    local_pose,
                    shape,
                    obstacles: Vec::new(),
                    obstacles_lower: Vector3::zeros(),
                    obstacles_upper: Vector3::zeros(),
                    others: Vec::new(),
                }
            })
            .collect();
        pairs::start_pairs(&start, &mut shapes, &obstacles)?;
        pairs::prune_never_in_contact(arm, &mut shapes, &obstacles);
        for shape in &mut shapes {
            shape.obstacles_lower = Vector3::repeat(Real::INFINITY);
            shape.obstacles_upper = Vector3::repeat(Real::NEG_INFINITY);
            for &o in &shape.obstacles {
                shape.obstacles_lower = shape.obstacles_lower.inf(&obstacles[o].lower);
                shape.obstacles_upper = shape.obstacles_upper.sup(&obstacles[o].upper);
            }
        }
        let self_pairs = shapes
            .iter()
            .enumerate()
            .flat_map(|(a, shape)| {
                let shapes = &shapes;
                shape.others.iter().map(move |&b| {
                    let reach = shape.bounding.radius() + shapes[b].bounding.radius() + MARGIN;
                    (a, b, reach * reach)
                })
            })
            .collect();
        Ok(Self {
            surface_z: settings.surface_z,
            shapes,
            obstacles,
            self_pairs,
        })
    }

    /// The height of the work surface, metres.
    pub fn surface_z(&self) -> Real {
        self.surface_z
    }

    /// Pairs of the arm's own shapes that are tested.
    pub fn self_pairs(&self) -> usize {
        self.self_pairs.len()
    }

    /// Every tested pair, as (link, what it is tested against), for `sgim check` and tests.
    pub fn tested_pairs(&self) -> Vec<(String, String)> {
        let mut pairs = Vec::new();
        for shape in &self.shapes {
            for &o in &shape.obstacles {
                pairs.push((shape.link.clone(), self.obstacles[o].name.clone()));
            }
            for &b in &shape.others {
                pairs.push((shape.link.clone(), self.shapes[b].link.clone()));
            }
        }
        pairs
    }

    /// Pairs of an arm shape and a static obstacle that are tested.
    pub fn obstacle_pairs(&self) -> usize {
        self.shapes.iter().map(|s| s.obstacles.len()).sum()
    }

    /// Static obstacles: the torso's boxes, the left arm's shapes, the scenario's boxes.
    pub fn obstacle_count(&self) -> usize {
        self.obstacles.len()
    }

    /// The first contact of the arm at `pose`, or `None` when it is clear of everything.
    pub fn first_contact(&self, pose: &ArmPose) -> Option<Contact> {
        self.first_contact_in(pose, &mut CollisionScratch::default())
    }

    /// [`CollisionModel::first_contact`] with the caller's buffers, so that the hot loop
    /// allocates nothing.
    pub fn first_contact_in(
        &self,
        pose: &ArmPose,
        scratch: &mut CollisionScratch,
    ) -> Option<Contact> {
        frame_rotations(pose, &mut scratch.rotations);
        scratch.exact.next_step(self.shapes.len());
        scratch.centres.resize(self.shapes.len(), Vector3::zeros());
        // Each test runs on the bounding ball and box first (module docs), then on the exact
        // bounds and in parry as it always did.
        for (index, (shape, kept)) in self.shapes.iter().zip(&mut scratch.centres).enumerate() {
            let frame = &pose.frames[shape.frame];
            let rotation = &scratch.rotations[shape.frame];
            let bounding = &shape.bounding;
            let centre = bounding.centre(rotation, &frame.translation.vector);
            *kept = centre;
            // The exact bounds are exact in z for capsules, balls and boxes.
            if centre.z - bounding.radius() - MARGIN < self.surface_z
                && scratch.exact.get(index, shape, frame).0.z < self.surface_z
            {
                return Some(Contact {
                    link: shape.link.clone(),
                    with: "work surface".to_string(),
                });
            }
            if ball_outside(
                &centre,
                bounding.radius(),
                &shape.obstacles_lower,
                &shape.obstacles_upper,
            ) {
                continue;
            }
            let (lower, upper) = bounding.bounds(rotation, &centre);
            let mut placed: Option<PlacedBox> = None;
            for &o in &shape.obstacles {
                let obstacle = &self.obstacles[o];
                if boxes_overlap(&lower, &upper, &obstacle.lower, &obstacle.upper)
                    && !placed
                        .get_or_insert_with(|| bounding.placed(rotation, &centre))
                        .apart(&obstacle.bounding)
                    && {
                        let (lower, upper) = scratch.exact.get(index, shape, frame);
                        boxes_overlap(&lower, &upper, &obstacle.lower, &obstacle.upper)
                    }
                    && hits_obstacle(shape, frame, obstacle)
                {
                    return Some(Contact {
                        link: shape.link.clone(),
                        with: obstacle.name.clone(),
                    });
                }
            }
        }
        self.first_self_contact(pose, scratch)
    }

    /// The first contact between two of the arm's own shapes, once `scratch` holds this
    /// pose's rotations and bounding centres.
    fn first_self_contact(
        &self,
        pose: &ArmPose,
        scratch: &mut CollisionScratch,
    ) -> Option<Contact> {
        for &(a, b, reach_squared) in &self.self_pairs {
            let (centre_a, centre_b) = (scratch.centres[a], scratch.centres[b]);
            if (centre_b - centre_a).norm_squared() > reach_squared {
                continue;
            }
            let (shape, other) = (&self.shapes[a], &self.shapes[b]);
            let placed_a = shape
                .bounding
                .placed(&scratch.rotations[shape.frame], &centre_a);
            let placed_b = other
                .bounding
                .placed(&scratch.rotations[other.frame], &centre_b);
            if placed_a.apart(&placed_b) {
                continue;
            }
            let (frame_a, frame_b) = (&pose.frames[shape.frame], &pose.frames[other.frame]);
            let (exact_lower_a, exact_upper_a) = scratch.exact.get(a, shape, frame_a);
            let (exact_lower_b, exact_upper_b) = scratch.exact.get(b, other, frame_b);
            if boxes_overlap(
                &exact_lower_a,
                &exact_upper_a,
                &exact_lower_b,
                &exact_upper_b,
            ) && hits_each_other(shape, frame_a, other, frame_b)
            {
                return Some(Contact {
                    link: shape.link.clone(),
                    with: other.link.clone(),
                });
            }
        }
        None
    }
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
fn placed_static(geometry: &ShapeGeometry, frame: &Isometry3) -> PlacedBox {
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
fn mirror(geometry: &ShapeGeometry, frame: &Isometry3) -> ShapeGeometry {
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

/// Whether a moving shape whose frame is at `frame` intersects a static obstacle.
fn hits_obstacle(shape: &MovingShape, frame: &Isometry3, obstacle: &Obstacle) -> bool {
    intersects(
        &shape.pose(frame),
        shape.shape.as_ref(),
        &obstacle.pose,
        obstacle.shape.as_ref(),
    )
}

/// Whether two moving shapes intersect.
fn hits_each_other(
    a: &MovingShape,
    frame_a: &Isometry3,
    b: &MovingShape,
    frame_b: &Isometry3,
) -> bool {
    intersects(
        &a.pose(frame_a),
        a.shape.as_ref(),
        &b.pose(frame_b),
        b.shape.as_ref(),
    )
}

#[path = "collision_parry.rs"]
mod parry_shapes;
pub use parry_shapes::{MAX_FULL_HULL_INPUT, MAX_HULL_VERTICES, convex_hull};
use parry_shapes::{intersects, local_shape, parry_shape, to_pose, to_vector};

#[path = "collision_pairs.rs"]
mod pairs;

#[cfg(test)]
#[path = "collision_tests.rs"]
mod tests;
