//! Which pairs the collision model tests (module docs of [`super`]): the rules at the start
//! posture, then MoveIt's "never in contact" pruning over uniform postures. A child of
//! `collision.rs`, so that parry stays behind that one file.

use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;

use super::{
    Contact, MovingShape, NEVER_SAMPLES, NEVER_SEED, Obstacle, ObstacleKind, SHOULDER_FRAMES,
    StartContact, bounds, boxes_overlap, hits_each_other, hits_obstacle,
};
use crate::world::arm::ArmModel;
use crate::world::kinematics::{ArmPose, forward_kinematics};

/// Fills each shape's candidate obstacles and arm pairs from the start posture `start`:
/// neighbouring frames never; a pair in contact at the start never (own pairs, and the
/// shoulder's against the torso and the left arm); any other start contact is an error.
pub(super) fn start_pairs(
    start: &ArmPose,
    shapes: &mut [MovingShape],
    obstacles: &[Obstacle],
) -> Result<(), StartContact> {
    for a in 0..shapes.len() {
        let frame_a = &start.frames[shapes[a].frame];
        for (o, obstacle) in obstacles.iter().enumerate() {
            let touching = hits_obstacle(&shapes[a], frame_a, obstacle);
            let allowed =
                shapes[a].frame <= SHOULDER_FRAMES && obstacle.kind != ObstacleKind::Scenario;
            match (touching, allowed) {
                (false, _) => shapes[a].obstacles.push(o),
                (true, true) => {}
                (true, false) => {
                    return Err(StartContact(Contact {
                        link: shapes[a].link.clone(),
                        with: obstacle.name.clone(),
                    }));
                }
            }
        }
        for b in a + 1..shapes.len() {
            if shapes[b].frame.abs_diff(shapes[a].frame) < 2 {
                continue;
            }
            let frame_b = &start.frames[shapes[b].frame];
            if !hits_each_other(&shapes[a], frame_a, &shapes[b], frame_b) {
                shapes[a].others.push(b);
            }
        }
    }
    Ok(())
}

/// Drops the candidate pairs (other than scenario obstacles) that are in contact in none of
/// [`NEVER_SAMPLES`] uniform postures (module docs).
pub(super) fn prune_never_in_contact(
    arm: &ArmModel,
    shapes: &mut [MovingShape],
    obstacles: &[Obstacle],
) {
    let mut rng = ChaCha8Rng::seed_from_u64(NEVER_SEED);
    let mut pose = ArmPose::new(arm.dof());
    let mut posture = vec![0.0; arm.dof()];
    let mut obstacle_hits: Vec<Vec<bool>> = shapes
        .iter()
        .map(|s| vec![false; s.obstacles.len()])
        .collect();
    let mut other_hits: Vec<Vec<bool>> =
        shapes.iter().map(|s| vec![false; s.others.len()]).collect();
    for _ in 0..NEVER_SAMPLES {
        for (angle, joint) in posture.iter_mut().zip(&arm.joints) {
            *angle = rng.random_range(joint.lower..=joint.upper);
        }
        forward_kinematics(arm, &posture, &mut pose);
        for (a, shape) in shapes.iter().enumerate() {
            let frame = &pose.frames[shape.frame];
            let (lower, upper) = bounds(&shape.geometry, frame);
            for (k, &o) in shape.obstacles.iter().enumerate() {
                let obstacle = &obstacles[o];
                if !obstacle_hits[a][k]
                    && boxes_overlap(&lower, &upper, &obstacle.lower, &obstacle.upper)
                    && hits_obstacle(shape, frame, obstacle)
                {
                    obstacle_hits[a][k] = true;
                }
            }
            for (k, &b) in shape.others.iter().enumerate() {
                let other = &shapes[b];
                let other_frame = &pose.frames[other.frame];
                let (other_lower, other_upper) = bounds(&other.geometry, other_frame);
                if !other_hits[a][k]
                    && boxes_overlap(&lower, &upper, &other_lower, &other_upper)
                    && hits_each_other(shape, frame, other, other_frame)
                {
                    other_hits[a][k] = true;
                }
            }
        }
    }
    for (a, shape) in shapes.iter_mut().enumerate() {
        let mut k = 0;
        shape.obstacles.retain(|&o| {
            let keep = obstacle_hits[a][k] || obstacles[o].kind == ObstacleKind::Scenario;
            k += 1;
            keep
        });
        let mut k = 0;
        shape.others.retain(|_| {
            let keep = other_hits[a][k];
            k += 1;
            keep
        });
    }
}
