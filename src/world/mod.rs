//! The embedded world: the YuMi arm driven by DMPs, its collisions, and the interactive
//! table with its two disks and its sound.

pub mod arm;
pub mod dmp;
pub mod environment;
pub mod kinematics;
pub mod outcome;
pub mod policy;
pub mod urdf;

pub use environment::World;
pub use outcome::{Cancellation, Outcome};
pub use policy::{ComplexPolicy, Primitive};
