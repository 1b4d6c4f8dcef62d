//! Teachers: policy teachers with fixed demonstration sets, procedural teachers with the
//! paper's rules, and the operator's requests.

pub mod demo_generation;
pub mod demo_set;

pub use demo_set::{Demo, DemoSet};
