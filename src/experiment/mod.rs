//! `sgim experiment`: every algorithm x seed of a comparison as an independent headless
//! run, in parallel on the machine's cores, resumable, sliceable into shards for a
//! scheduler, or printed as a plan of `sgim run` commands.
//!
//! May import: `headless` (a planned run is a headless run), `run` and everything below.
//! Never `report`, which reads what experiments leave.

pub mod experiment_error;
pub mod experiment_plan;
pub mod experiment_record;
pub mod experiment_runner;
pub mod plan_request;
pub mod planned_run;
pub mod planned_run_error;
pub mod shard;
pub mod shard_error;

pub use experiment_error::ExperimentError;
pub use experiment_plan::ExperimentPlan;
pub use experiment_record::{ExperimentLog, ExperimentRecord, RunOutcome, RunResult, RunTally};
pub use experiment_runner::run_experiment;
pub use plan_request::{BranchRequest, PlanRequest};
pub use planned_run::{PlannedRun, RunSource};
pub use shard::Shard;
