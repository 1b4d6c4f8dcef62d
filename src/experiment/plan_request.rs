//! What `sgim experiment` was asked for, before it is planned: the scenarios or the save
//! branched from, the algorithms, seeds, modes and operator arms.

use std::path::PathBuf;

use crate::experiment::experiment_error::ExperimentError;
use crate::learner::Algorithm;
use crate::session::EvaluationMode;

/// What `sgim experiment` was asked for.
#[derive(Clone, Debug, PartialEq)]
pub struct PlanRequest {
    /// Scenario files; the embedded default when empty.
    pub scenarios: Vec<PathBuf>,
    /// The algorithms each scenario runs with; `None`: a named scenario runs its own
    /// algorithm, the embedded default runs the paper's four.
    pub algorithms: Option<Vec<Algorithm>>,
    /// Seeds 0 to `seeds - 1`.
    pub seeds: u64,
    /// The episode budget of every run (each scenario's when `None`).
    pub episodes: Option<usize>,
    /// The evaluation modes, one run each (each scenario's when `None`).
    pub modes: Option<Vec<EvaluationMode>>,
    /// Add the "teachers" reference (the first YuMi scenario's demonstrations replayed),
    /// once per mode.
    pub teachers: bool,
    /// The experiment's folder.
    pub out: PathBuf,
    /// Branch every run from this save instead of starting from scenarios.
    pub from: Option<BranchRequest>,
    /// Operator scripts, one arm each beside the arm "alone" without one, for runs from
    /// scenarios (empty: one arm, no script, and the runs' names have no arm).
    pub operators: Vec<PathBuf>,
}

/// The arms of a "what if" comparison from one saved state.
#[derive(Clone, Debug, PartialEq)]
pub struct BranchRequest {
    /// The save every run continues (only read).
    pub save: PathBuf,
    /// One arm per script; the arm without a script ("alone") is always there.
    pub operators: Vec<PathBuf>,
}

impl PlanRequest {
    /// Every path of the request is text: a plan prints its runs' commands and the record
    /// names their files as text, and a path that is no UTF-8 would be printed with
    /// U+FFFD in place of its bytes, a command that names another file (issue 21). Such a
    /// path is refused, naming its option and its bytes escaped.
    pub(crate) fn check_paths_are_text(&self) -> Result<(), ExperimentError> {
        let mut paths: Vec<(&'static str, &PathBuf)> = vec![("--out", &self.out)];
        paths.extend(self.scenarios.iter().map(|p| ("a scenario", p)));
        paths.extend(self.operators.iter().map(|p| ("--operator", p)));
        if let Some(from) = &self.from {
            paths.push(("--from", &from.save));
            paths.extend(from.operators.iter().map(|p| ("--operator", p)));
        }
        match paths.into_iter().find(|(_, path)| path.to_str().is_none()) {
            Some((option, path)) => Err(ExperimentError::Option {
                option,
                message: format!(
                    "the path {} is not UTF-8 text; the plan and the record name files as text: rename it",
                    path.as_os_str().as_encoded_bytes().escape_ascii()
                ),
            }),
            None => Ok(()),
        }
    }
}
