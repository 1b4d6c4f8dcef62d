//! Why a URDF cannot be made into the arm: each message names the file, the link or joint,
//! and what to change.

use crate::math::Real;
use thiserror::Error;
use urdf_rs::JointType;

/// A URDF that cannot be used, with the file it came from.
#[derive(Debug, Error)]
pub enum UrdfError {
    /// The file could not be read.
    #[error("{file}: cannot read the URDF: {source}")]
    Read {
        file: String,
        source: std::io::Error,
    },
    /// The XML is not a URDF urdf-rs can read.
    #[error("{file}: not a readable URDF: {message}")]
    Malformed {
        file: String,
        /// The parser's message.
        message: String,
    },
    /// The named tip link is not in the file.
    #[error("{file}: no link named `{tip_link}` (the scenario's tip link); links are: {links}")]
    MissingTipLink {
        file: String,
        /// The link asked for.
        tip_link: String,
        /// The links present.
        links: String,
    },
    /// The joint chain does not connect the base to the tip link.
    #[error(
        "{file}: the joint chain from the base link `{root}` does not reach the tip link `{tip_link}`"
    )]
    ChainBroken {
        file: String,
        /// The base link found.
        root: String,
        tip_link: String,
    },
    /// Not exactly one root link.
    #[error("{file}: expected one base link (a link no joint moves), found {found}")]
    Roots {
        file: String,
        /// The roots found, comma separated (or `none`).
        found: String,
    },
    /// A moving joint of the chain lacks usable limits.
    #[error(
        "{file}: joint `{joint}` lacks limits (lower {lower}, upper {upper}); give it <limit lower=\"..\" upper=\"..\"/> with lower < upper, both between -1000000 and 1000000 rad"
    )]
    MissingLimits {
        file: String,
        joint: String,
        /// Its lower limit as read.
        lower: Real,
        /// Its upper limit as read.
        upper: Real,
    },
    /// A joint of the chain is neither revolute, continuous nor fixed.
    #[error(
        "{file}: joint `{joint}` is {kind:?}; the chain to the tip may hold revolute, continuous and fixed joints only"
    )]
    UnsupportedJoint {
        file: String,
        joint: String,
        /// Its type.
        kind: JointType,
    },
    /// A mesh file that is not where the URDF says.
    #[error("{file}: link `{link}`: mesh `{mesh}` not found (tried {tried}); {hint}")]
    MeshNotFound {
        file: String,
        link: String,
        /// The file name as the URDF gives it.
        mesh: String,
        /// The paths tried, comma separated (`nothing` when none could be formed).
        tried: String,
        /// How to fix it.
        hint: String,
    },
    /// A mesh format the simulator does not read.
    #[error(
        "{file}: link `{link}`: mesh `{mesh}` is {format}; collision meshes must be STL or OBJ{advice}"
    )]
    MeshFormat {
        file: String,
        link: String,
        /// The mesh file name.
        mesh: String,
        /// What it is (its extension).
        format: String,
        /// What to do (converting a Collada file, for one).
        advice: String,
    },
    /// A mesh file that cannot be read, or whose vertices make no solid.
    #[error("{file}: link `{link}`: mesh `{mesh}`: {reason}")]
    MeshUnusable {
        file: String,
        link: String,
        /// The mesh file (as resolved).
        mesh: String,
        reason: String,
    },
    /// A mesh scale that is not three finite non-zero numbers.
    #[error("{file}: link `{link}`: mesh scale {scale:?} must be three finite, non-zero numbers")]
    MeshScale {
        file: String,
        link: String,
        /// The scale as read.
        scale: [Real; 3],
    },
    /// A number that must be finite is not, or a size that must be positive is not.
    #[error("{file}: {element}: {problem}")]
    BadNumber {
        file: String,
        /// The joint or link and the attribute, e.g. `joint `j1` origin`.
        element: String,
        /// What is wrong, quoting the value.
        problem: String,
    },
    /// Elements nested deeper than any robot description needs (the reader would exhaust
    /// its stack).
    #[error("{file}: elements nested {depth} deep; a URDF needs at most {limit}")]
    TooDeep {
        file: String,
        /// The depth found (counting stops just past the limit).
        depth: usize,
        /// The deepest nesting read.
        limit: usize,
    },
    /// More links or joints than any robot description has (the checks that follow grow
    /// with them; issue 21).
    #[error(
        "{file}: {count} {what}; a URDF may have at most {limit} (far more than any robot description)"
    )]
    TooMany {
        file: String,
        /// `links` or `joints`.
        what: &'static str,
        /// How many the file has.
        count: usize,
        /// The most read.
        limit: usize,
    },
    /// More moving joints in the chain to the tip than the simulator drives.
    #[error(
        "{file}: the chain to `{tip_link}` has {count} moving joints; at most {limit} are simulated"
    )]
    TooManyJoints {
        file: String,
        tip_link: String,
        /// The chain's revolute and continuous joints.
        count: usize,
        /// The most simulated.
        limit: usize,
    },
    /// More collision shapes on the simulated links than the collision model tests (its
    /// set-up tests every pair of them in 10,000 postures).
    #[error(
        "{file}: the simulated links have {count} collision shapes; at most {limit} are tested (merge some, or leave the links off the chain)"
    )]
    TooManyShapes {
        file: String,
        /// Collision elements of the links that move with the chain or stand at its base.
        count: usize,
        /// The most tested.
        limit: usize,
    },
    /// The environment's `ROS_PACKAGE_PATH` lists more folders than a mesh search takes.
    #[error(
        "{file}: ROS_PACKAGE_PATH lists {count} folders; at most {limit} are searched for package:// meshes (shorten it, or name the folders in the scenario's `world.package_paths`)"
    )]
    TooManyRosPackagePaths {
        file: String,
        /// The folders it lists.
        count: usize,
        /// The most searched.
        limit: usize,
    },
    /// The chain to the tip has no moving joint.
    #[error("{file}: the chain to `{tip_link}` has no revolute joint")]
    NoJoints { file: String, tip_link: String },
}
