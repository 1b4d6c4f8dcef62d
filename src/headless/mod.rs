//! Commands that run without the console and print to standard output.

pub mod branch;
pub mod check;
pub mod figures;
pub mod output_error;
pub mod path_collision;
pub mod prepared_run;
pub mod resume_run;
pub mod run;
pub mod run_outputs;
pub mod run_summary;
pub mod strategy_choices;
pub mod table_placement_report;

pub use branch::{Branch, BranchError};
pub use check::{CheckReport, check};
pub use path_collision::PathCollision;
pub use table_placement_report::{TablePlacementReport, place_table};
