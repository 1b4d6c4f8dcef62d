//! The commands that run without the console and print to standard output: a run stepped
//! to its budget behind a progress bar (`sgim run`, `sgim resume` and a branch), the world
//! check (`sgim check`) and the table placement search.
//!
//! May import: `run` and everything below it. Never `console`, `bench`, `experiment` or
//! `report`.

pub mod check;
pub mod mimicry_check;
pub mod run;
pub mod table_placement_report;

pub use check::{CheckReport, check};
pub use mimicry_check::{MimicryCheck, check_mimicry};
pub use table_placement_report::{TablePlacementReport, place_table};
