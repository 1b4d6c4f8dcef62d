//! What a run is, whoever drives it: the driver that steps a session to its budget and
//! applies the operator's actions between episodes (one for headless runs, the console's
//! worker and the benchmarks), the operator's journal, the run's outputs (the CSV writers,
//! `summary.json`, the strategy choices and the figures drawn at the end) and the set-up of
//! a new, resumed or branched run.
//!
//! May import: `session` (and its `save/`), `eval` and everything below, and `figures`.
//! Never a front end (`headless`, `console`, `bench`, `experiment`, `report`): they all
//! stand on this folder, and nothing here prints or reads the terminal.

pub mod action_error;
pub mod branch;
pub mod branch_error;
pub mod driver;
pub mod existing_run;
pub mod folder_lock;
pub mod journal;
pub mod output_error;
pub mod path_collision;
pub mod prepare_error;
pub mod prepared_run;
pub mod request_tally;
pub mod resume_run;
pub mod run_outputs;
pub mod run_provenance;
pub mod run_summary;
pub mod strategy_choices;

pub use action_error::ActionError;
pub use branch::Branch;
pub use branch_error::BranchError;
pub use driver::{Driver, DriverSettings, Progress};
pub use path_collision::PathCollision;
pub use run_provenance::{BranchOrigin, RunProvenance};
