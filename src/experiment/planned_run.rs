//! One run of an experiment: where it comes from, where it writes, the `sgim run` command
//! that makes it on another machine, and whether a folder already holds it complete.

use std::path::PathBuf;

use crate::learner::Algorithm;
use crate::run::BranchOrigin;
use crate::run::run_summary::RunSummary;
use crate::session::{EvaluationMode, ScenarioChanges};

/// The name of a run's summary, written last: a run whose summary reads back with the
/// planned algorithm, seed, mode and episodes is complete.
pub const SUMMARY_FILE: &str = "summary.json";

/// What a run starts from.
#[derive(Clone, Debug, PartialEq)]
pub enum RunSource {
    /// A scenario (its file, or the embedded default) with the command line's changes.
    Scenario {
        /// The file; the embedded default when `None`.
        path: Option<PathBuf>,
        /// The algorithm, seed, episodes and evaluation mode of this run.
        changes: ScenarioChanges,
        /// The operator script of this arm, if any.
        operator: Option<PathBuf>,
    },
    /// A branch of a save (`sgim resume SAVE --save NEW --seed S`), for "what if"
    /// comparisons: every arm continues the same saved state.
    Branch {
        /// The save branched from (only read).
        from: PathBuf,
        /// Its episodes.
        saved: usize,
        /// The operator script of this arm, if any.
        operator: Option<PathBuf>,
        /// Episodes past the save (to the saved budget when `None`).
        more: Option<usize>,
    },
}

/// One run of an experiment.
#[derive(Clone, Debug, PartialEq)]
pub struct PlannedRun {
    /// Its name, and the name of its folder in the experiment's folder.
    pub id: String,
    /// What it starts from.
    pub source: RunSource,
    pub algorithm: Algorithm,
    pub seed: u64,
    /// Its evaluation mode.
    pub mode: EvaluationMode,
    /// The episodes it runs to, a branch's saved ones included (the "teachers" reference
    /// replays its demonstrations whatever this says).
    pub episodes: usize,
    /// Its run folder.
    pub folder: PathBuf,
    /// Its save, beside the folder (written at the start and at the end only).
    pub save: PathBuf,
}

impl PlannedRun {
    /// The arguments of the `sgim` command that makes this run (without the program).
    pub fn arguments(&self) -> Vec<String> {
        let mut args = Vec::new();
        match &self.source {
            RunSource::Scenario {
                path,
                changes,
                operator,
            } => {
                args.push("run".to_string());
                if let Some(path) = path {
                    args.push(path.display().to_string());
                }
                if let Some(operator) = operator {
                    args.extend(["--operator".to_string(), operator.display().to_string()]);
                }
                if let Some(algorithm) = changes.algorithm {
                    args.extend(["--algorithm".to_string(), algorithm.name().to_string()]);
                }
                if let Some(seed) = changes.seed {
                    args.extend(["--seed".to_string(), seed.to_string()]);
                }
                if let Some(episodes) = changes.episodes {
                    args.extend(["--episodes".to_string(), episodes.to_string()]);
                }
                if let Some(mode) = changes.eval_mode {
                    args.extend(["--eval-mode".to_string(), String::from(mode)]);
                }
            }
            RunSource::Branch {
                from,
                operator,
                more,
                ..
            } => {
                args.extend(["resume".to_string(), from.display().to_string()]);
                if let Some(operator) = operator {
                    args.extend(["--operator".to_string(), operator.display().to_string()]);
                }
                args.extend(["--seed".to_string(), self.seed.to_string()]);
                if let Some(more) = more {
                    args.extend(["--episodes".to_string(), more.to_string()]);
                }
            }
        }
        args.extend([
            "--out".to_string(),
            self.folder.display().to_string(),
            "--save".to_string(),
            self.save.display().to_string(),
            "--save-every".to_string(),
            "0".to_string(),
        ]);
        args
    }

    /// The command as one shell line, quoted where a path needs it.
    pub fn command_line(&self) -> String {
        let mut words = vec!["sgim".to_string()];
        words.extend(self.arguments());
        shlex::try_join(words.iter().map(String::as_str)).unwrap_or_else(|_| {
            // Only a NUL byte cannot be quoted, and paths from the command line hold none.
            words.join(" ")
        })
    }

    /// Whether its folder holds it complete (its summary says so).
    pub fn is_complete(&self) -> bool {
        // A summary that is no regular file (a FIFO would hang the experiment) is no
        // complete run.
        let Ok(text) = crate::input_file::read_text(
            &self.folder.join(SUMMARY_FILE),
            crate::input_file::MAX_TEXT_BYTES,
        ) else {
            return false;
        };
        let Ok(summary) = serde_json::from_str::<RunSummary>(&text) else {
            return false;
        };
        let same_source = match &self.source {
            RunSource::Scenario { operator, .. } => {
                summary.seed == self.seed
                    && summary.provenance.branched_from.is_none()
                    && summary.provenance.operator_script
                        == operator.as_ref().map(|p| p.display().to_string())
            }
            RunSource::Branch {
                from,
                saved,
                operator,
                ..
            } => {
                summary.provenance.branched_from
                    == Some(BranchOrigin {
                        save: from.display().to_string(),
                        episodes: *saved,
                        seed: Some(self.seed),
                    })
                    && summary.provenance.operator_script
                        == operator.as_ref().map(|p| p.display().to_string())
            }
        };
        same_source
            && summary.algorithm == self.algorithm.name()
            && summary.eval_mode == String::from(self.mode)
            && (self.algorithm == Algorithm::Teachers || summary.episodes == self.episodes)
    }

    /// A rough cost, to start the longest runs first so the last ones to finish are short
    /// (measured on the embedded YuMi, 25,000 episodes: sgim-pb 8.5 s, sgim-acts 6.7 s,
    /// sagg-riac 1.7 s, random-policy 1.4 s; nn evaluations are cheap, exec ones
    /// re-execute 200 points per space).
    pub fn cost(&self) -> f64 {
        let per_episode = match self.algorithm {
            Algorithm::SgimPb => 4.0,
            Algorithm::SgimActs => 3.2,
            Algorithm::SaggRiac => 0.8,
            Algorithm::RandomPolicy | Algorithm::GoalBabbling => 0.7,
            Algorithm::Teachers => 0.0,
        };
        let mode = match self.mode {
            EvaluationMode::Nn => 1.0,
            EvaluationMode::Exec => 1.3,
        };
        per_episode * mode * self.episodes as f64
    }
}
