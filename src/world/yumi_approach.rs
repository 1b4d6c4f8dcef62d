//! One primitive of a YuMi execution: its DMPs integrated step by step until it ends,
//! collides or reaches the surface, the crossing bisected (SPEC 1.3). A child of
//! `yumi_world.rs`.

use super::{CROSSING_ITERATIONS, CROSSING_TOLERANCE, Scratch, YumiWorld};
use crate::math::{Point3, Real};
use crate::world::collision::Contact;
use crate::world::kinematics::forward_kinematics;
use crate::world::trace::PrimitiveTrace;

/// How one primitive's approach ended.
pub(super) struct Approach {
    /// Where the tip reached the surface, if it did without colliding (base frame).
    pub(super) touch: Option<Point3>,
    /// What it hit, if it collided.
    pub(super) contact: Option<Contact>,
    /// Robot time of the primitive, seconds (SPEC 1.3).
    pub(super) duration: Real,
}

impl YumiWorld {
    /// Integrates one primitive from `from` until it ends, collides or reaches the surface
    /// (the crossing found by bisection, SPEC 1.3). The posture it ends in (when it does not
    /// touch) is left in `scratch.end`.
    pub(super) fn approach(
        &self,
        from: &[Real],
        primitive: &[Real],
        scratch: &mut Scratch,
        mut record: Option<&mut PrimitiveTrace>,
        keep_postures: bool,
    ) -> Approach {
        self.dmp_parameters_into(primitive, &mut scratch.goal, &mut scratch.weight);
        // Taken out of `scratch` for the loop (an empty rollout allocates nothing), so that
        // the crossing's bisection can borrow the rest.
        let mut rollout = std::mem::take(&mut scratch.rollout);
        rollout.restart(from, &scratch.goal, &scratch.weight);
        let surface = self.collisions.surface_z();
        scratch.previous.copy_from_slice(from);
        scratch.largest_step.clear();
        scratch.largest_step.resize(from.len(), 0.0);
        let mut steps_taken = 0.0;
        let mut touch = None;
        let mut contact = None;
        for _ in 0..self.dmp.steps {
            rollout.step(&self.lower, &self.upper);
            let next = rollout.position();
            forward_kinematics(&self.arm, next, &mut scratch.pose);
            for ((largest, angle), previous) in scratch
                .largest_step
                .iter_mut()
                .zip(next)
                .zip(&scratch.previous)
            {
                *largest = largest.max((angle - previous).abs());
            }
            let mut fraction = 1.0;
            let reached_surface = scratch.pose.tip.z <= surface;
            if reached_surface {
                // Every primitive starts above the surface (the start posture is, a tap
                // returns to where its primitive started, and a primitive that does not
                // touch stayed above): the crossing lies within this step.
                fraction = self.crossing(next, scratch);
                touch = Some(Point3::new(scratch.pose.tip.x, scratch.pose.tip.y, surface));
            }
            steps_taken += fraction;
            if let Some(record) = record.as_deref_mut() {
                record.tip_path.push(scratch.pose.tip);
                if keep_postures {
                    let angles = if reached_surface {
                        &scratch.crossing[..]
                    } else {
                        next
                    };
                    record.postures.push(angles.to_vec());
                }
            }
            if let Some(found) = self
                .collisions
                .first_contact_in(&scratch.pose, &mut scratch.collision)
            {
                contact = Some(found);
                touch = None;
                break;
            }
            if reached_surface {
                break;
            }
            scratch.previous.copy_from_slice(next);
        }
        scratch.end.copy_from_slice(rollout.position());
        scratch.rollout = rollout;
        // Robot time: the simulated path, slowed (tau stretched) until the fastest joint
        // keeps within its velocity limit; a tap follows the same path back.
        // Each joint's fastest step, divided once: division by a positive number is
        // monotonic, so this is the largest of the per-step speeds, to the bit.
        let fastest =
            self.arm.joints.iter().zip(&scratch.largest_step).fold(
                0.0,
                |fastest: Real, (joint, largest)| {
                    fastest.max(largest / self.dmp.dt / joint.max_speed)
                },
            );
        let stretch = fastest.max(1.0);
        let taps = if touch.is_some() { 2.0 } else { 1.0 };
        Approach {
            touch,
            contact,
            duration: stretch * steps_taken * self.dmp.dt * taps,
        }
    }

    /// Bisects the joint-space step from `scratch.previous` (tip above the surface) to
    /// `next` (tip on or below it) for the posture whose tip is on the surface within
    /// [`CROSSING_TOLERANCE`] (on or just below it); leaves that posture in
    /// `scratch.crossing` and its pose in `scratch.pose`, and returns the share of the step
    /// taken.
    fn crossing(&self, next: &[Real], scratch: &mut Scratch) -> Real {
        let surface = self.collisions.surface_z();
        let (mut above, mut below) = (0.0, 1.0);
        // The tip's height at the `below` end, which is the end kept.
        let mut below_z = scratch.pose.tip.z;
        scratch.crossing.copy_from_slice(next);
        for _ in 0..CROSSING_ITERATIONS {
            if below_z >= surface - CROSSING_TOLERANCE {
                break;
            }
            let middle = 0.5 * (above + below);
            for (angle, (a, b)) in scratch
                .crossing
                .iter_mut()
                .zip(scratch.previous.iter().zip(next))
            {
                *angle = a + (b - a) * middle;
            }
            forward_kinematics(&self.arm, &scratch.crossing, &mut scratch.pose);
            if scratch.pose.tip.z > surface {
                above = middle;
            } else {
                below = middle;
                below_z = scratch.pose.tip.z;
            }
        }
        // Leave the pose at the accepted (on or below) end of the interval.
        for (angle, (a, b)) in scratch
            .crossing
            .iter_mut()
            .zip(scratch.previous.iter().zip(next))
        {
            *angle = a + (b - a) * below;
        }
        forward_kinematics(&self.arm, &scratch.crossing, &mut scratch.pose);
        below
    }
}
