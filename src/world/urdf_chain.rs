//! The arm's chain in a URDF (a child of `urdf.rs`): the joints from the single root down
//! to the tip link, its moving joints with their limits, and where every link rigidly
//! attached to a chain frame sits.

use std::collections::HashMap;

use nalgebra::Unit;
use urdf_rs::JointType;

use super::{Attachment, MAX_CHAIN_JOINTS, UrdfOptions, pose_of};
use crate::math::{Isometry3, Real, Vector3};
use crate::world::arm::ArmJoint;
use crate::world::urdf_error::UrdfError;

/// The single root link and the joints from it down to the tip, in order; a second root,
/// a cycle or a dangling parent is refused.
pub(super) fn chain_to_tip<'a>(
    robot: &'a urdf_rs::Robot,
    file: &str,
    tip_link: &'a str,
) -> Result<(&'a str, Vec<&'a urdf_rs::Joint>), UrdfError> {
    let joint_of_child: HashMap<&str, &urdf_rs::Joint> = robot
        .joints
        .iter()
        .map(|joint| (joint.child.link.as_str(), joint))
        .collect();
    let roots: Vec<&str> = robot
        .links
        .iter()
        .map(|l| l.name.as_str())
        .filter(|name| !joint_of_child.contains_key(name))
        .collect();
    let [root] = roots[..] else {
        let found = if roots.is_empty() {
            "none".to_string()
        } else {
            roots.join(", ")
        };
        return Err(UrdfError::Roots {
            file: file.to_string(),
            found,
        });
    };
    let broken = || UrdfError::ChainBroken {
        file: file.to_string(),
        root: root.to_string(),
        tip_link: tip_link.to_string(),
    };
    // Walk from the tip up to the base; a cycle or a dangling parent breaks the chain.
    let mut chain: Vec<&urdf_rs::Joint> = Vec::new();
    let mut link = tip_link;
    while link != root {
        let Some(joint) = joint_of_child.get(link) else {
            return Err(broken());
        };
        if chain.len() > robot.joints.len() {
            return Err(broken());
        }
        chain.push(joint);
        link = joint.parent.link.as_str();
    }
    chain.reverse();
    Ok((root, chain))
}

/// The moving joints of the chain, and where each of its links sits (a fixed joint
/// attaches its child to the frame before it).
pub(super) fn chain_joints<'a>(
    chain: &[&'a urdf_rs::Joint],
    root: &'a str,
    file: &str,
    options: &UrdfOptions,
) -> Result<(Vec<ArmJoint>, Attachment<'a>), UrdfError> {
    let mut attachment: Attachment<'a> = HashMap::new();
    attachment.insert(root, (0, Isometry3::identity()));
    let mut joints = Vec::new();
    for joint in chain {
        let (frame, offset) = attachment[joint.parent.link.as_str()];
        let origin = offset * pose_of(&joint.origin);
        if joints.len() == MAX_CHAIN_JOINTS && joint.joint_type != JointType::Fixed {
            let count = chain
                .iter()
                .filter(|j| j.joint_type != JointType::Fixed)
                .count();
            return Err(UrdfError::TooManyJoints {
                file: file.to_string(),
                tip_link: options.tip_link.clone(),
                count,
                limit: MAX_CHAIN_JOINTS,
            });
        }
        match &joint.joint_type {
            JointType::Fixed => {
                attachment.insert(joint.child.link.as_str(), (frame, origin));
            }
            JointType::Revolute | JointType::Continuous => {
                joints.push(moving_joint(joint, origin, file, options)?);
                attachment.insert(
                    joint.child.link.as_str(),
                    (joints.len(), Isometry3::identity()),
                );
            }
            other => {
                return Err(UrdfError::UnsupportedJoint {
                    file: file.to_string(),
                    joint: joint.name.clone(),
                    kind: other.clone(),
                });
            }
        }
    }
    Ok((joints, attachment))
}

/// A revolute or continuous joint of the chain, at `origin` in its parent's frame; its
/// limits must be usable (a continuous joint has none: it gets the scenario's range).
fn moving_joint(
    joint: &urdf_rs::Joint,
    origin: Isometry3,
    file: &str,
    options: &UrdfOptions,
) -> Result<ArmJoint, UrdfError> {
    let limit = &joint.limit;
    let (lower, upper) = if joint.joint_type == JointType::Continuous {
        (options.continuous_range[0], options.continuous_range[1])
    } else {
        (limit.lower, limit.upper)
    };
    // Bounded, not only finite: a range of +-1.7e308 overflows when a posture is drawn in
    // it (issue 21).
    if !(crate::range::bounded(lower) && crate::range::bounded(upper) && lower < upper) {
        return Err(UrdfError::MissingLimits {
            file: file.to_string(),
            joint: joint.name.clone(),
            lower,
            upper,
        });
    }
    let axis = Vector3::from(joint.axis.xyz.0);
    Ok(ArmJoint {
        name: joint.name.clone(),
        child_link: joint.child.link.clone(),
        origin,
        axis: Unit::new_normalize(axis),
        lower,
        upper,
        max_speed: if limit.velocity > 0.0 && limit.velocity.is_finite() {
            limit.velocity
        } else {
            Real::INFINITY
        },
    })
}

/// Links hanging off the chain by fixed joints (the hand) move with their chain frame;
/// links behind other moving joints (fingers, the other arm) are not simulated.
pub(super) fn attach_fixed_links<'a>(robot: &'a urdf_rs::Robot, attachment: &mut Attachment<'a>) {
    let mut grew = true;
    while grew {
        grew = false;
        for joint in &robot.joints {
            let child = joint.child.link.as_str();
            if joint.joint_type != JointType::Fixed || attachment.contains_key(child) {
                continue;
            }
            if let Some(&(frame, offset)) = attachment.get(joint.parent.link.as_str()) {
                attachment.insert(child, (frame, offset * pose_of(&joint.origin)));
                grew = true;
            }
        }
    }
}
