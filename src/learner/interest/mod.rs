//! The interest model: where progress is being made, per space and strategy.

pub mod interest_model;
pub mod region_tree;

pub use interest_model::{Choice, ChoiceMode, InterestModel};
pub use region_tree::{InterestPoint, Region, RegionTree, TreeFault};
