//! With its children `urdf_checks.rs`, `urdf_chain.rs` and `urdf_shapes.rs`, the only user
//! of urdf-rs: reads a URDF into an [`ArmModel`], refusing what the simulator cannot drive
//! with a message naming the file and the problem.
//!
//! Collision shapes: boxes, cylinders (as capsules), capsules and spheres as they are;
//! STL and OBJ meshes as their convex hulls (what PyBullet does by default for collision
//! meshes), at most [`crate::world::collision::MAX_HULL_VERTICES`] vertices. Joints:
//! revolute, `continuous` (given the scenario's range) and fixed.
//!
//! Every size is capped before the work that grows with it (issue 21: a 10,000-joint URDF
//! gave no output in 600 s): its elements before parsing
//! ([`crate::world::markup_problem::MAX_XML_ELEMENTS`]), its links and joints
//! ([`MAX_URDF_LINKS`], [`MAX_URDF_JOINTS`]) right after, the chain's moving joints
//! ([`MAX_CHAIN_JOINTS`]) and the simulated links' collision shapes ([`MAX_ARM_SHAPES`],
//! the collision model's set-up is quadratic in them) before any mesh is read.

use std::collections::HashMap;

use nalgebra::Translation3;

use crate::input_file::{MAX_TEXT_BYTES, read_text};
use crate::math::{Isometry3, Point3, Real, UnitQuaternion, Vector3};
use crate::world::arm::ArmModel;
use crate::world::markup_problem::{MAX_XML_DEPTH, MAX_XML_ELEMENTS, MarkupProblem};
use crate::world::mesh_path::{MAX_ROS_PACKAGE_PATHS, MeshSearch};
use crate::world::urdf_error::UrdfError;

/// The embedded default arm: the right arm of an ABB YuMi.
pub const EMBEDDED_YUMI_URDF: &str = include_str!("../../assets/yumi_right_arm.urdf");
/// The name under which the embedded URDF is reported.
pub const EMBEDDED_YUMI_SOURCE: &str = "embedded:assets/yumi_right_arm.urdf";

/// What a scenario says about reading its URDF.
#[derive(Clone, Debug, PartialEq)]
pub struct UrdfOptions {
    /// The link carrying the tool.
    pub tip_link: String,
    /// The tool tip in the tip link's frame, metres.
    pub tip_offset: Vector3,
    /// Folders holding ROS packages, for `package://` mesh names (after the environment's
    /// `ROS_PACKAGE_PATH`).
    pub package_paths: Vec<std::path::PathBuf>,
    /// The range (radians) given to `continuous` joints, which have no limits.
    pub continuous_range: [Real; 2],
}

/// The range of a continuous joint when the scenario names none: one turn.
pub const DEFAULT_CONTINUOUS_RANGE: [Real; 2] = [-std::f64::consts::PI, std::f64::consts::PI];

impl UrdfOptions {
    /// The options of an arm whose tool is at `tip_offset` in `tip_link`, everything else
    /// as defaults.
    pub fn new(tip_link: &str, tip_offset: Vector3) -> Self {
        Self {
            tip_link: tip_link.to_string(),
            tip_offset,
            package_paths: Vec::new(),
            continuous_range: DEFAULT_CONTINUOUS_RANGE,
        }
    }
}

/// Reads a URDF file and builds the arm from its base to `tip_link`.
pub fn arm_from_file(
    path: &std::path::Path,
    tip_link: &str,
    tip_offset: Vector3,
) -> Result<ArmModel, UrdfError> {
    arm_from_file_with(path, &UrdfOptions::new(tip_link, tip_offset))
}

/// Reads a URDF file and builds the arm as `options` say; mesh files are looked up from
/// the URDF's folder and the package folders.
pub fn arm_from_file_with(
    path: &std::path::Path,
    options: &UrdfOptions,
) -> Result<ArmModel, UrdfError> {
    let file = path.display().to_string();
    let text = read_text(path, MAX_TEXT_BYTES).map_err(|source| UrdfError::Read {
        file: file.clone(),
        source,
    })?;
    let search = MeshSearch::for_urdf(Some(path), &options.package_paths).map_err(|too_many| {
        UrdfError::TooManyRosPackagePaths {
            file: file.clone(),
            count: too_many.count,
            limit: MAX_ROS_PACKAGE_PATHS,
        }
    })?;
    let mut arm = arm_from_text(&text, &file, options, &search)?;
    arm.files.insert(0, path.to_path_buf());
    Ok(arm)
}

/// Builds the arm from URDF text; `file` names it in messages.
pub fn arm_from_str(
    text: &str,
    file: &str,
    tip_link: &str,
    tip_offset: Vector3,
) -> Result<ArmModel, UrdfError> {
    let options = UrdfOptions::new(tip_link, tip_offset);
    let search =
        MeshSearch::for_urdf(None, &[]).map_err(|too_many| UrdfError::TooManyRosPackagePaths {
            file: file.to_string(),
            count: too_many.count,
            limit: MAX_ROS_PACKAGE_PATHS,
        })?;
    arm_from_text(text, file, &options, &search)
}

fn arm_from_text(
    text: &str,
    file: &str,
    options: &UrdfOptions,
    search: &MeshSearch,
) -> Result<ArmModel, UrdfError> {
    let tip_link = options.tip_link.as_str();
    let robot = parse_robot(text, file, tip_link)?;
    let (root, chain) = chain_to_tip(&robot, file, tip_link)?;
    let (joints, mut attachment) = chain_joints(&chain, root, file, options)?;
    if joints.is_empty() {
        return Err(UrdfError::NoJoints {
            file: file.to_string(),
            tip_link: tip_link.to_string(),
        });
    }
    let (tip_frame, tip_fixed) = attachment[tip_link];
    debug_assert_eq!(tip_frame, joints.len());
    let tip_in_last_frame = tip_fixed * Point3::from(options.tip_offset);
    attach_fixed_links(&robot, &mut attachment);
    let mut files = Vec::new();
    let (link_shapes, base_shapes) =
        collision_shapes(&robot, &attachment, file, search, &mut files)?;
    Ok(ArmModel {
        source: file.to_string(),
        files,
        joints,
        tip_link: tip_link.to_string(),
        tip_in_last_frame,
        link_shapes,
        base_shapes,
    })
}

/// Where each link rigidly attached to a chain frame sits: (frame index, offset), frame 0
/// being the base.
type Attachment<'a> = HashMap<&'a str, (usize, Isometry3)>;

/// The URDF read and its numbers checked, with the tip link among its links.
fn parse_robot(text: &str, file: &str, tip_link: &str) -> Result<urdf_rs::Robot, UrdfError> {
    match MarkupProblem::of(text) {
        Some(MarkupProblem::TooDeep(depth)) => {
            return Err(UrdfError::TooDeep {
                file: file.to_string(),
                depth,
                limit: MAX_XML_DEPTH,
            });
        }
        Some(MarkupProblem::TooManyElements(count)) => {
            return Err(UrdfError::TooMany {
                file: file.to_string(),
                what: "elements",
                count,
                limit: MAX_XML_ELEMENTS,
            });
        }
        None => {}
    }
    let robot = urdf_rs::read_from_string(text).map_err(|error| UrdfError::Malformed {
        file: file.to_string(),
        message: error.to_string(),
    })?;
    for (what, count, limit) in [
        ("links", robot.links.len(), MAX_URDF_LINKS),
        ("joints", robot.joints.len(), MAX_URDF_JOINTS),
    ] {
        if count > limit {
            return Err(UrdfError::TooMany {
                file: file.to_string(),
                what,
                count,
                limit,
            });
        }
    }
    if let Some((element, problem)) = structure_problem(&robot).or_else(|| number_problem(&robot)) {
        return Err(UrdfError::BadNumber {
            file: file.to_string(),
            element,
            problem,
        });
    }
    if !robot.links.iter().any(|link| link.name == tip_link) {
        return Err(UrdfError::MissingTipLink {
            file: file.to_string(),
            tip_link: tip_link.to_string(),
            links: robot
                .links
                .iter()
                .map(|l| l.name.as_str())
                .collect::<Vec<_>>()
                .join(", "),
        });
    }
    Ok(robot)
}

/// URDF origin (xyz, fixed-axis rpy) as an isometry: R = Rz(yaw) Ry(pitch) Rx(roll).
fn pose_of(pose: &urdf_rs::Pose) -> Isometry3 {
    let [x, y, z] = pose.xyz.0;
    let [roll, pitch, yaw] = pose.rpy.0;
    Isometry3::from_parts(
        Translation3::new(x, y, z),
        UnitQuaternion::from_euler_angles(roll, pitch, yaw),
    )
}

#[path = "urdf_checks.rs"]
mod checks;
pub use checks::{MAX_ARM_SHAPES, MAX_CHAIN_JOINTS, MAX_URDF_JOINTS, MAX_URDF_LINKS};
use checks::{number_problem, structure_problem};

#[path = "urdf_chain.rs"]
mod chain;
use chain::{attach_fixed_links, chain_joints, chain_to_tip};

#[path = "urdf_shapes.rs"]
mod shapes;
use shapes::collision_shapes;

#[cfg(test)]
mod tests {
    use super::*;
    use crate::world::arm::ShapeGeometry;

    #[test]
    fn embedded_yumi_has_seven_limited_joints_in_chain_order() {
        let arm = crate::world::test_arm::yumi();
        let names: Vec<&str> = arm.joints.iter().map(|j| j.name.as_str()).collect();
        assert_eq!(
            names,
            [
                "yumi_joint_1_r",
                "yumi_joint_2_r",
                "yumi_joint_7_r",
                "yumi_joint_3_r",
                "yumi_joint_4_r",
                "yumi_joint_5_r",
                "yumi_joint_6_r"
            ]
        );
        assert_eq!(arm.joints[4].lower, -5.06145);
        assert_eq!(arm.joints[1].upper, 0.75922);
    }

    #[test]
    fn embedded_yumi_has_shapes_on_every_link_and_a_torso_of_four_boxes() {
        let arm = crate::world::test_arm::yumi();
        // One shape per link, two for link 2 (shoulder and far half) and link 4 (elbow and
        // forearm), the hand's box.
        assert_eq!(arm.link_shapes.len(), 10);
        let frames: Vec<usize> = arm.link_shapes.iter().map(|s| s.frame).collect();
        assert_eq!(frames, [1, 2, 2, 3, 4, 4, 5, 6, 7, 7]);
        let hand = arm
            .link_shapes
            .iter()
            .find(|s| s.link == "yumi_hand_r")
            .expect("hand shape");
        assert_eq!(hand.frame, 7);
        assert_eq!(arm.base_shapes.len(), 4);
        // Link 1's box is its mesh's bounding box.
        let ShapeGeometry::Cuboid { pose, half_extents } = &arm.link_shapes[0].geometry else {
            panic!("link 1 is a box");
        };
        assert!((pose.translation.vector - Vector3::new(0.009, -0.008, 0.0745)).norm() < 1e-12);
        assert!((half_extents - Vector3::new(0.07, 0.07, 0.0745)).norm() < 1e-12);
    }

    #[test]
    #[allow(clippy::approx_constant)] // 3.1416 is the URDF's literal, not pi
    fn joints_carry_their_velocity_limits() {
        let arm = crate::world::test_arm::yumi();
        assert_eq!(arm.joints[0].max_speed, 3.1416);
        assert_eq!(arm.joints[6].max_speed, 6.9813);
    }
}
