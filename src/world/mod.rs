//! The embedded world: the YuMi arm driven by DMPs, its collisions, and the interactive
//! table with its two disks and its sound.
//!
//! May import: `space`, `range` and the leaves (`math`, `warning`, `input_file`). Never
//! `teacher`, `learner` or above: the world executes policies and knows nothing of who
//! chose them.

pub mod any_world;
pub mod arm;
pub mod collision;
pub mod dmp;
pub mod environment;
pub mod inverse_kinematics;
pub mod kinematics;
pub mod markup_problem;
pub mod mesh_error;
pub mod mesh_path;
pub mod noise_key;
pub mod obj_mesh;
pub mod outcome;
pub mod placement_search;
pub mod planar_arm;
pub mod planar_arm_error;
pub mod policy;
mod policy_serde;
pub mod primitive;
pub mod ragged_policy;
pub mod reachability;
pub mod shape_bounds;
pub mod stl_mesh;
pub mod table;
pub mod table_state;
#[cfg(test)]
pub(crate) mod test_arm;
pub mod touch_script;
pub mod trace;
pub mod urdf;
pub mod urdf_error;
pub mod world_error;
pub mod yumi_world;

pub use any_world::AnyWorld;
pub use environment::World;
pub use noise_key::{episode_noise_key, evaluation_noise_key};
pub use outcome::{Cancellation, Outcome};
pub use policy::ComplexPolicy;
pub use primitive::Primitive;
pub use ragged_policy::RaggedPolicy;
pub use yumi_world::YumiWorld;
