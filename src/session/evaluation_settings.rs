//! How a scenario's evaluations are made (SPEC 2.7): how often, by the nearest reached
//! outcome or by re-execution, and against which benchmark.

use std::path::PathBuf;

use serde::{Deserialize, Serialize};

use crate::session::unknown_evaluation_mode_error::UnknownEvaluationModeError;

/// How evaluations are made (SPEC 2.7); written `"nn"` or `"exec"`.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(try_from = "String", into = "String")]
pub enum EvaluationMode {
    /// The nearest reached outcome to each benchmark point.
    Nn,
    /// Re-executing L(point) for a sample of points.
    Exec,
}

impl TryFrom<String> for EvaluationMode {
    type Error = UnknownEvaluationModeError;

    fn try_from(name: String) -> Result<Self, Self::Error> {
        match name.as_str() {
            "nn" => Ok(Self::Nn),
            "exec" => Ok(Self::Exec),
            _ => Err(UnknownEvaluationModeError(name)),
        }
    }
}

impl From<EvaluationMode> for String {
    fn from(mode: EvaluationMode) -> String {
        match mode {
            EvaluationMode::Nn => "nn",
            EvaluationMode::Exec => "exec",
        }
        .to_string()
    }
}

/// Evaluation settings.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct EvaluationSettings {
    /// Episodes between evaluations (and one at episode 0).
    pub every: usize,
    /// Nearest-neighbour or execution.
    pub mode: EvaluationMode,
    /// Benchmark points per space re-executed in `exec` mode.
    #[serde(deserialize_with = "crate::range::sample_size")]
    pub exec_sample: usize,
    /// A CSV benchmark (relative to the scenario's folder) instead of the built-in grids.
    pub benchmark: Option<PathBuf>,
}

impl Default for EvaluationSettings {
    fn default() -> Self {
        Self {
            every: 1_000,
            mode: EvaluationMode::Nn,
            exec_sample: 200,
            benchmark: None,
        }
    }
}
