//! With its children (`collision_parry.rs`, `collision_obstacles.rs`, `collision_pairs.rs`,
//! `collision_scratch.rs`), the only user of parry: the arm's shapes against the work
//! surface, the torso, the left arm, the scenario's box obstacles and one another (SPEC
//! 1.3).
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
use parry3d_f64::shape::Shape;

use crate::math::{Isometry3, Real, Vector3};
use crate::world::arm::{ArmModel, ShapeGeometry};
use crate::world::kinematics::{ArmPose, pose_at};
use crate::world::shape_bounds::{
    BoundingBox, MARGIN, PlacedBox, ball_outside, boxes_overlap, exact_bounds as bounds,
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
use parry_shapes::{intersects, local_shape, parry_shape, to_pose};

#[path = "collision_pairs.rs"]
mod pairs;

#[path = "collision_obstacles.rs"]
mod obstacles;
pub use obstacles::BoxObstacle;
use obstacles::{Obstacle, ObstacleKind, gather_obstacles};

#[path = "collision_scratch.rs"]
mod scratch;
pub use scratch::CollisionScratch;

#[cfg(test)]
#[path = "collision_tests.rs"]
mod tests;
