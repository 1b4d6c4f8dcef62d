//! Inverse kinematics for touching the table: damped least squares on the tip position,
//! with a soft wish for the tool to point down so that the hand stays above the surface.
//! The reachability check uses it now; demonstrations and the operator's pointing build
//! their policies on it.

use nalgebra::{DMatrix, DVector};

use crate::math::{Point3, Real, Vector3};
use crate::world::YumiWorld;
use crate::world::kinematics::{ArmPose, forward_kinematics};

/// Settings of the solver; the defaults reach sub-millimetre tip errors in a few dozen
/// iterations from the start posture.
#[derive(Clone, Copy, Debug)]
pub struct IkSettings {
    /// Iterations per seed.
    pub iterations: usize,
    /// Damping of the least squares (radians per metre of error, squared inside).
    pub damping: Real,
    /// Weight of the tool-down wish against the position error.
    pub orientation_weight: Real,
    /// Largest joint change per iteration, radians.
    pub max_step: Real,
    /// Tip error accepted, metres.
    pub tolerance: Real,
}

impl Default for IkSettings {
    fn default() -> Self {
        Self {
            iterations: 150,
            damping: 0.05,
            orientation_weight: 0.3,
            max_step: 0.3,
            tolerance: 5e-4,
        }
    }
}

impl IkSettings {
    /// The same solver with the tool-down wish almost off ([`TILTED_ORIENTATION_WEIGHT`]):
    /// the second try for points beside the torso, where the forearm cannot come down
    /// upright, and at the far side of the table.
    pub fn tilted(self) -> Self {
        Self {
            orientation_weight: TILTED_ORIENTATION_WEIGHT,
            ..self
        }
    }
}

/// The weight of the tool-down wish in the tilted try.
pub const TILTED_ORIENTATION_WEIGHT: Real = 0.02;

/// Finds a posture with the tip at `target`, starting from `seed`; `None` if the solver did
/// not converge within the tolerance. The posture respects the joint limits; collisions are
/// the caller's to check.
pub fn solve_tip(
    world: &YumiWorld,
    target: &Point3,
    seed: &[Real],
    settings: &IkSettings,
) -> Option<Vec<Real>> {
    let arm = world.arm();
    let dof = arm.dof();
    let mut posture = seed.to_vec();
    arm.clamp_posture(&mut posture);
    let mut pose = ArmPose::new(dof);
    let down = Vector3::new(0.0, 0.0, -1.0);
    let mut jacobian = DMatrix::<Real>::zeros(6, dof);
    let mut error = DVector::<Real>::zeros(6);
    for _ in 0..settings.iterations {
        forward_kinematics(arm, &posture, &mut pose);
        let flange = pose.flange().translation.vector;
        let tool = (pose.tip.coords - flange).normalize();
        let position_error = target - pose.tip;
        if position_error.norm() < settings.tolerance * 0.2 {
            break;
        }
        let tool_error = (down - tool) * settings.orientation_weight;
        for row in 0..3 {
            error[row] = position_error[row];
            error[row + 3] = tool_error[row];
        }
        for (k, joint) in arm.joints.iter().enumerate() {
            let frame = &pose.frames[k + 1];
            let axis = frame.rotation * joint.axis.into_inner();
            let linear = axis.cross(&(pose.tip.coords - frame.translation.vector));
            let tool_rate = axis.cross(&tool) * settings.orientation_weight;
            for row in 0..3 {
                jacobian[(row, k)] = linear[row];
                jacobian[(row + 3, k)] = tool_rate[row];
            }
        }
        let gram = &jacobian * jacobian.transpose()
            + DMatrix::<Real>::identity(6, 6) * settings.damping * settings.damping;
        let solved = gram.cholesky()?.solve(&error);
        let mut step = jacobian.transpose() * solved;
        let largest = step.amax();
        if largest > settings.max_step {
            step *= settings.max_step / largest;
        }
        for (angle, delta) in posture.iter_mut().zip(step.iter()) {
            *angle += delta;
        }
        arm.clamp_posture(&mut posture);
    }
    forward_kinematics(arm, &posture, &mut pose);
    ((target - pose.tip).norm() <= settings.tolerance).then_some(posture)
}

/// A collision-free posture with the tip at `target` (on the surface, for a touch), trying each
/// seed in turn.
pub fn touch_posture(
    world: &YumiWorld,
    target: &Point3,
    seeds: &[Vec<Real>],
    settings: &IkSettings,
) -> Option<Vec<Real>> {
    let mut pose = ArmPose::new(world.arm().dof());
    seeds.iter().find_map(|seed| {
        let posture = solve_tip(world, target, seed, settings)?;
        forward_kinematics(world.arm(), &posture, &mut pose);
        world
            .collisions()
            .first_contact(&pose)
            .is_none()
            .then_some(posture)
    })
}
