//! sgim: Socially Guided Intrinsic Motivation with Procedure Babbling (SGIM-PB) on a
//! simulated ABB YuMi arm and an interactive table.
//!
//! The core (world, learner, teachers, evaluation, session) knows nothing of the terminal;
//! the `tui` feature adds the console on top of it.

pub mod bench;
#[cfg(feature = "tui")]
pub mod console;
pub mod eval;
pub mod experiment;
pub mod figures;
pub mod goal;
pub mod headless;
pub mod input_file;
pub mod learner;
pub mod math;
pub mod procedure;
pub mod range;
pub mod report;
pub mod run;
pub mod session;
pub mod space;
pub mod teacher;
pub mod warning;
pub mod world;
