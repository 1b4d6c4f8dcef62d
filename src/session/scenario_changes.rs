//! What the command line may change in a scenario (`sgim run`'s options, and each run of
//! `sgim experiment`): one place, so that an experiment's run and the `sgim run` command
//! its `--plan` prints for it make the same scenario.

use std::path::PathBuf;

use crate::learner::Algorithm;
use crate::session::{EvaluationMode, Scenario, ScenarioError};

/// Changes to a scenario; `None` keeps the scenario's value.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct ScenarioChanges {
    pub algorithm: Option<Algorithm>,
    /// The episode budget (`--episodes`).
    pub episodes: Option<usize>,
    /// The learner's seed (`--seed`).
    pub seed: Option<u64>,
    /// Episodes between evaluations (`--eval-every`).
    pub eval_every: Option<usize>,
    /// The evaluation mode (`--eval-mode`).
    pub eval_mode: Option<EvaluationMode>,
    /// A benchmark CSV (`--benchmark`).
    pub benchmark: Option<PathBuf>,
}

impl ScenarioChanges {
    /// Applies the changes, then checks the scenario again as a file is checked: an
    /// algorithm the world cannot run, or an evaluation every 0 episodes, is refused with
    /// the scenario's file and the option's field named.
    pub fn apply(&self, scenario: &mut Scenario) -> Result<(), ScenarioError> {
        if let Some(algorithm) = self.algorithm {
            scenario.algorithm = algorithm;
        }
        if let Some(episodes) = self.episodes {
            scenario.episodes = episodes;
        }
        if let Some(seed) = self.seed {
            scenario.seed = seed;
        }
        if let Some(every) = self.eval_every {
            scenario.evaluation.every = every;
        }
        if let Some(mode) = self.eval_mode {
            scenario.evaluation.mode = mode;
        }
        if let Some(benchmark) = &self.benchmark {
            scenario.evaluation.benchmark = Some(benchmark.clone());
        }
        match scenario.problem() {
            Some(problem) => Err(ScenarioError::Invalid {
                file: format!("{} (as changed on the command line)", scenario.source),
                position: None,
                field: problem.field,
                message: problem.message,
            }),
            None => Ok(()),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn changes_apply_and_unchanged_fields_stay() {
        let mut scenario = Scenario::embedded_default();
        let before = scenario.clone();
        ScenarioChanges {
            algorithm: Some(Algorithm::SaggRiac),
            seed: Some(7),
            eval_mode: Some(EvaluationMode::Exec),
            ..ScenarioChanges::default()
        }
        .apply(&mut scenario)
        .unwrap();
        assert_eq!(scenario.algorithm, Algorithm::SaggRiac);
        assert_eq!(scenario.seed, 7);
        assert_eq!(scenario.evaluation.mode, EvaluationMode::Exec);
        assert_eq!(scenario.episodes, before.episodes);
        assert_eq!(scenario.world, before.world);
    }

    #[test]
    fn an_algorithm_the_world_cannot_run_is_refused_naming_the_field() {
        let mut scenario = Scenario::from_file(std::path::Path::new(concat!(
            env!("CARGO_MANIFEST_DIR"),
            "/scenarios/planar_arm.ron"
        )))
        .unwrap();
        let error = ScenarioChanges {
            algorithm: Some(Algorithm::SgimPb),
            ..ScenarioChanges::default()
        }
        .apply(&mut scenario)
        .unwrap_err()
        .to_string();
        assert!(
            error.contains("planar_arm.ron (as changed on the command line)"),
            "{error}"
        );
        assert!(
            error.contains("algorithm: sgim-pb needs the YuMi world"),
            "{error}"
        );
    }

    #[test]
    fn an_evaluation_every_zero_episodes_is_refused() {
        let mut scenario = Scenario::embedded_default();
        let error = ScenarioChanges {
            eval_every: Some(0),
            ..ScenarioChanges::default()
        }
        .apply(&mut scenario)
        .unwrap_err()
        .to_string();
        assert!(error.contains("evaluation.every"), "{error}");
    }
}
