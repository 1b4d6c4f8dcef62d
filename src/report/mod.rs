//! `sgim report`: merges run folders gathered from anywhere into the paper's figures and
//! a Markdown report with the final errors, the timing and the paper's claims checked.
//!
//! May import: every layer (the top of the library): `experiment` for its records, `run`
//! for the run summaries, `figures` to draw.

pub mod choice_claims;
pub mod choice_figures;
pub mod claim_check;
pub mod claim_support;
pub mod claims;
pub mod error_claims;
pub mod error_figures;
pub mod experiment_report;
pub mod figure_file;
pub mod findings;
pub mod findings_error;
pub mod report_error;
pub mod report_figures;
pub mod run_collection;
pub mod run_record;
pub mod statistics;
pub mod teaching_table;
pub mod variant_table;

pub use claim_check::{ClaimCheck, ClaimPart, Verdict};
pub use experiment_report::{ExperimentReport, REPORT_FILE};
pub use findings::Findings;
pub use report_error::ReportError;
pub use run_collection::{Arm, RunCollection};
pub use run_record::RunRecord;
