//! The sizes and numbers of a URDF checked before any work grows with them (a child of
//! `urdf.rs`, the only user of urdf-rs; issue 21).

use urdf_rs::Geometry;

use crate::math::{Real, Vector3};

/// Most links a URDF may have: a whole humanoid with its hands has about a hundred.
pub const MAX_URDF_LINKS: usize = 1_000;
/// Most joints a URDF may have (a tree of [`MAX_URDF_LINKS`] links has one fewer).
pub const MAX_URDF_JOINTS: usize = 1_000;
/// Most moving joints in the chain to the tip: an arm has six or seven (the planar arm's
/// cap is the same).
pub const MAX_CHAIN_JOINTS: usize = 32;
/// Most collision shapes on the simulated links (moving and base): the embedded YuMi has
/// 14, the UR5 example 7. The collision model's set-up tests every pair in 10,000
/// postures, so its cost grows with the square of this.
pub const MAX_ARM_SHAPES: usize = 64;

/// The first link named twice, or link that is the child of two joints: a tree needs one
/// name per link and one parent each, and the chain found would depend on which one the
/// search met first (issue 21).
pub(super) fn structure_problem(robot: &urdf_rs::Robot) -> Option<(String, String)> {
    let mut names = std::collections::BTreeSet::new();
    for link in &robot.links {
        if !names.insert(link.name.as_str()) {
            return Some((
                format!("link `{}`", link.name),
                "is named twice; every link needs a name of its own".to_string(),
            ));
        }
    }
    let mut parents: std::collections::BTreeMap<&str, &str> = std::collections::BTreeMap::new();
    for joint in &robot.joints {
        if let Some(first) = parents.insert(joint.child.link.as_str(), joint.name.as_str()) {
            return Some((
                format!("link `{}`", joint.child.link),
                format!(
                    "is the child of two joints, `{first}` and `{}`; a link has one parent",
                    joint.name
                ),
            ));
        }
    }
    None
}

/// The first number of the description that cannot be used: origins, axes and limits not
/// finite or beyond [`crate::range::MAX_MAGNITUDE`], a zero axis, and shape sizes that
/// are not positive.
pub(super) fn number_problem(robot: &urdf_rs::Robot) -> Option<(String, String)> {
    let finite = |values: &[Real]| values.iter().all(|v| crate::range::bounded(*v));
    let origin = |pose: &urdf_rs::Pose| finite(&pose.xyz.0) && finite(&pose.rpy.0);
    for joint in &robot.joints {
        let name = |what: &str| format!("joint `{}` {what}", joint.name);
        if !origin(&joint.origin) {
            return Some((
                name("origin"),
                format!(
                    "xyz {:?} rpy {:?} must be numbers between -{m} and {m}",
                    joint.origin.xyz.0,
                    joint.origin.rpy.0,
                    m = crate::range::MAX_MAGNITUDE
                ),
            ));
        }
        let axis = joint.axis.xyz.0;
        if !finite(&axis) || Vector3::from(axis).norm() < 1e-9 {
            return Some((
                name("axis"),
                format!("{axis:?} must be a finite, non-zero direction"),
            ));
        }
        let limit = &joint.limit;
        if limit.velocity.is_nan() || limit.velocity < 0.0 {
            return Some((
                name("limit velocity"),
                format!("{} must be a number of at least 0", limit.velocity),
            ));
        }
    }
    for link in &robot.links {
        for collision in &link.collision {
            let name = |what: &str| format!("link `{}` collision {what}", link.name);
            if !origin(&collision.origin) {
                return Some((
                    name("origin"),
                    format!(
                        "xyz {:?} rpy {:?} must be numbers between -{m} and {m}",
                        collision.origin.xyz.0,
                        collision.origin.rpy.0,
                        m = crate::range::MAX_MAGNITUDE
                    ),
                ));
            }
            let positive = |v: Real| crate::range::bounded(v) && v > 0.0;
            let problem = match &collision.geometry {
                Geometry::Box { size } if !size.0.iter().all(|&v| positive(v)) => Some(format!(
                    "box size {:?} must be three numbers greater than 0",
                    size.0
                )),
                Geometry::Cylinder { radius, length } | Geometry::Capsule { radius, length }
                    if !(positive(*radius) && crate::range::bounded(*length) && *length >= 0.0) =>
                {
                    Some(format!(
                        "radius {radius} and length {length} must be a number greater than 0 and one of at least 0"
                    ))
                }
                Geometry::Sphere { radius } if !positive(*radius) => {
                    Some(format!("sphere radius {radius} must be greater than 0"))
                }
                _ => None,
            };
            if let Some(problem) = problem {
                return Some((name("geometry"), problem));
            }
        }
    }
    None
}
