//! The runs of an experiment: scenarios x algorithms x seeds x evaluation modes, plus the
//! "teachers" reference, each with its folder and save in the experiment's folder.

use std::collections::BTreeSet;
use std::path::PathBuf;

use crate::experiment::experiment_error::ExperimentError;
use crate::experiment::plan_request::{BranchRequest, PlanRequest};
use crate::experiment::planned_run::{PlannedRun, RunSource};
use crate::experiment::shard::Shard;
use crate::learner::Algorithm;
use crate::session::{EvaluationMode, Scenario, ScenarioChanges, WorldSettings};

/// The algorithms compared when none are named: the paper's four (section IV).
pub const PAPER_ALGORITHMS: [Algorithm; 4] = [
    Algorithm::RandomPolicy,
    Algorithm::SaggRiac,
    Algorithm::SgimActs,
    Algorithm::SgimPb,
];

/// Most seeds an experiment may ask for: a comparison over seeds needs tens, and a plan of
/// 2^64 - 1 seeds ran out of memory (issue 21).
pub const MAX_SEEDS: u64 = 10_000;
/// Most runs in one plan (scenarios x algorithms x operator arms x seeds x modes, the
/// teachers reference included): counted before any run is planned, so a plan is never
/// built only to be refused (a million seeds took 71 s and 3.1 GB).
pub const MAX_RUNS: u64 = 100_000;

/// The runs, in plan order: scenario, then algorithm, then seed, then mode, the teachers
/// reference last.
#[derive(Clone, Debug, PartialEq)]
pub struct ExperimentPlan {
    /// Every run.
    pub runs: Vec<PlannedRun>,
}

impl ExperimentPlan {
    /// Plans `request`, reading every scenario and checking each run's changes first, so
    /// a bad scenario or an algorithm its world cannot run stops the experiment before its
    /// first episode.
    pub fn new(request: &PlanRequest) -> Result<Self, ExperimentError> {
        if request.seeds == 0 {
            return Err(ExperimentError::Option {
                option: "--seeds",
                message: "0 seeds: give 1 or more".to_string(),
            });
        }
        if request.seeds > MAX_SEEDS {
            return Err(ExperimentError::Option {
                option: "--seeds",
                message: format!(
                    "{} seeds: an experiment may have at most {MAX_SEEDS}",
                    request.seeds
                ),
            });
        }
        request.check_paths_are_text()?;
        if let Some(from) = &request.from {
            return Self::branches(request, from);
        }
        if request.algorithms.as_ref().is_some_and(Vec::is_empty) {
            return Err(ExperimentError::Empty {
                why: "--algorithms names none".to_string(),
            });
        }
        let sources: Vec<(Option<PathBuf>, Scenario)> = if request.scenarios.is_empty() {
            vec![(None, Scenario::embedded_default())]
        } else {
            request
                .scenarios
                .iter()
                .map(|path| Ok((Some(path.clone()), Scenario::from_file(path)?)))
                .collect::<Result<_, ExperimentError>>()?
        };
        // A broken script stops the experiment before its first run.
        for script in &request.operators {
            crate::session::OperatorScript::from_file(script)?;
        }
        let arms: Vec<Option<PathBuf>> = if request.operators.is_empty() {
            vec![None]
        } else {
            std::iter::once(None)
                .chain(request.operators.iter().cloned().map(Some))
                .collect()
        };
        runs_within(run_count(request, &sources, arms.len()))?;
        let runs = scenario_runs(request, &sources, &arms)?;
        Self::checked(runs)
    }

    /// Refuses two runs in one folder.
    fn checked(runs: Vec<PlannedRun>) -> Result<Self, ExperimentError> {
        let mut folders = BTreeSet::new();
        for run in &runs {
            if !folders.insert(run.folder.clone()) {
                return Err(ExperimentError::SameFolder {
                    folder: run.folder.clone(),
                });
            }
        }
        Ok(Self { runs })
    }

    /// Every arm (no script, then each script) x seed as a branch of one save: each run
    /// continues the saved learner with a fresh generator seeded with its seed, so the arms
    /// of one seed differ only by their teaching.
    fn branches(request: &PlanRequest, from: &BranchRequest) -> Result<Self, ExperimentError> {
        if !request.scenarios.is_empty() || request.algorithms.is_some() {
            return Err(ExperimentError::Option {
                option: "--from",
                message: "a branch continues its save's scenario and algorithm: give no SCENARIO and no --algorithms".to_string(),
            });
        }
        if request.modes.is_some() {
            return Err(ExperimentError::Option {
                option: "--eval-mode",
                message:
                    "a branch keeps its save's evaluation mode: leave --eval-mode out with --from"
                        .to_string(),
            });
        }
        let header = crate::session::read_header(&from.save)?;
        // A broken script stops the experiment before its first run, not each of its arm's.
        for script in &from.operators {
            crate::session::OperatorScript::from_file(script)?;
        }
        let episodes = match request.episodes {
            Some(more) => header.episodes.saturating_add(more),
            None => header.budget,
        };
        check_episodes(episodes)?;
        let arm_count = 1 + from.operators.len() as u64;
        runs_within(arm_count.saturating_mul(request.seeds))?;
        let stem = |path: &std::path::Path| stem_or(path, "branch");
        let arms = std::iter::once(None).chain(from.operators.iter().cloned().map(Some));
        let mode = header.scenario.evaluation.mode;
        let mut runs = Vec::new();
        for operator in arms {
            let arm = operator
                .as_deref()
                .map_or_else(|| "alone".to_string(), stem);
            for seed in 0..request.seeds {
                let id = format!("{}-{arm}-{seed}-{}", stem(&from.save), String::from(mode));
                runs.push(PlannedRun {
                    folder: request.out.join(&id),
                    save: request.out.join(format!("{id}.save")),
                    id,
                    source: RunSource::Branch {
                        from: from.save.clone(),
                        saved: header.episodes,
                        operator: operator.clone(),
                        more: request.episodes,
                    },
                    algorithm: header.scenario.algorithm,
                    seed,
                    mode,
                    episodes,
                });
            }
        }
        Self::checked(runs)
    }

    /// The runs of one slice (every run without a shard), in plan order.
    pub fn slice(&self, shard: Option<Shard>) -> Vec<PlannedRun> {
        self.runs
            .iter()
            .enumerate()
            .filter(|(position, _)| shard.is_none_or(|s| s.holds(*position)))
            .map(|(_, run)| run.clone())
            .collect()
    }
}

/// The runs of fresh starts from `sources`, in plan order: scenario, algorithm, operator
/// arm, seed, mode; the teachers reference last when asked for and not among them.
fn scenario_runs(
    request: &PlanRequest,
    sources: &[(Option<PathBuf>, Scenario)],
    arms: &[Option<PathBuf>],
) -> Result<Vec<PlannedRun>, ExperimentError> {
    let mut runs = Vec::new();
    let mut teachers_source = None;
    for (path, scenario) in sources {
        let algorithms = algorithms_of(request, path, scenario);
        let modes = request
            .modes
            .clone()
            .unwrap_or_else(|| vec![scenario.evaluation.mode]);
        if teachers_source.is_none() && matches!(scenario.world, WorldSettings::Arm(_)) {
            teachers_source = Some((path.clone(), scenario.clone(), modes.clone()));
        }
        for algorithm in algorithms {
            // The reference's demonstrations are seed-independent: one run per mode.
            let seeds = if algorithm == Algorithm::Teachers {
                1
            } else {
                request.seeds
            };
            // The reference replays demonstrations: no operator arm for it.
            let arms = if algorithm == Algorithm::Teachers {
                &arms[..1]
            } else {
                arms
            };
            for arm in arms {
                for seed in 0..seeds {
                    for &mode in &modes {
                        let what = (algorithm, seed, mode, arm.as_deref());
                        runs.push(plan_run(request, path, scenario, what)?);
                    }
                }
            }
        }
    }
    let has_teachers = runs.iter().any(|r| r.algorithm == Algorithm::Teachers);
    if request.teachers
        && !has_teachers
        && let Some((path, scenario, modes)) = teachers_source
    {
        for mode in modes {
            let what = (Algorithm::Teachers, 0, mode, None);
            runs.push(plan_run(request, &path, &scenario, what)?);
        }
    }
    Ok(runs)
}

/// The algorithms a scenario runs with: those named, else the paper's four for the
/// embedded default and a named scenario's own.
fn algorithms_of(
    request: &PlanRequest,
    path: &Option<PathBuf>,
    scenario: &Scenario,
) -> Vec<Algorithm> {
    match (&request.algorithms, path) {
        (Some(algorithms), _) => algorithms.clone(),
        (None, None) => PAPER_ALGORITHMS.to_vec(),
        (None, Some(_)) => vec![scenario.algorithm],
    }
}

/// The runs [`scenario_runs`] makes, counted before any is planned (the teachers reference
/// once per mode, on one seed and no operator arm; counted once more when an algorithm
/// list names it too), in saturating arithmetic.
fn run_count(request: &PlanRequest, sources: &[(Option<PathBuf>, Scenario)], arms: usize) -> u64 {
    let mut total: u64 = 0;
    for (path, scenario) in sources {
        let algorithms = algorithms_of(request, path, scenario);
        let modes = request.modes.as_ref().map_or(1, Vec::len) as u64;
        for algorithm in algorithms {
            let per_mode = if algorithm == Algorithm::Teachers {
                1
            } else {
                (arms as u64).saturating_mul(request.seeds)
            };
            total = total.saturating_add(per_mode.saturating_mul(modes));
        }
    }
    if request.teachers {
        total = total.saturating_add(request.modes.as_ref().map_or(1, Vec::len) as u64);
    }
    total
}

/// Refuses `runs` above [`MAX_RUNS`], naming `--seeds`, which multiplies the others.
fn runs_within(runs: u64) -> Result<(), ExperimentError> {
    if runs > MAX_RUNS {
        return Err(ExperimentError::Option {
            option: "--seeds",
            message: format!(
                "the plan would have {runs} runs (scenarios x algorithms x operator arms x seeds x modes); an experiment may have at most {MAX_RUNS}: give fewer seeds or split it"
            ),
        });
    }
    Ok(())
}

/// Refuses a run longer than any run may be, before the experiment starts.
fn check_episodes(episodes: usize) -> Result<(), ExperimentError> {
    if episodes > crate::range::MAX_EPISODES {
        return Err(ExperimentError::Option {
            option: "--episodes",
            message: format!(
                "{episodes} episodes: a run may have at most {}",
                crate::range::MAX_EPISODES
            ),
        });
    }
    Ok(())
}

/// A file's stem, for a run's name; `fallback` for a path without one.
fn stem_or(path: &std::path::Path, fallback: &str) -> String {
    path.file_stem().map_or_else(
        || fallback.to_string(),
        |s| s.to_string_lossy().into_owned(),
    )
}

/// One run, its scenario checked with its changes made: `what` is its algorithm, seed,
/// evaluation mode and operator script (its arm).
fn plan_run(
    request: &PlanRequest,
    path: &Option<PathBuf>,
    scenario: &Scenario,
    what: (Algorithm, u64, EvaluationMode, Option<&std::path::Path>),
) -> Result<PlannedRun, ExperimentError> {
    let (algorithm, seed, mode, operator) = what;
    let changes = ScenarioChanges {
        algorithm: Some(algorithm),
        seed: Some(seed),
        episodes: Some(request.episodes.unwrap_or(scenario.episodes)),
        eval_mode: Some(mode),
        ..ScenarioChanges::default()
    };
    let mut changed = scenario.clone();
    changes.apply(&mut changed)?;
    check_episodes(changed.episodes)?;
    // With scripts, each run's name says its arm ("alone" without one); without, the
    // names stay those of every earlier experiment.
    let arm = match (operator, request.operators.is_empty()) {
        (_, true) => String::new(),
        (None, false) => "-alone".to_string(),
        (Some(script), false) => format!("-{}", stem_or(script, "script")),
    };
    let id = format!(
        "{}-{}{arm}-{seed}-{}",
        scenario.name,
        algorithm.name(),
        String::from(mode)
    );
    Ok(PlannedRun {
        folder: request.out.join(&id),
        save: request.out.join(format!("{id}.save")),
        id,
        source: RunSource::Scenario {
            path: path.clone(),
            changes,
            operator: operator.map(std::path::Path::to_path_buf),
        },
        algorithm,
        seed,
        mode,
        episodes: changed.episodes,
    })
}

#[cfg(test)]
#[path = "experiment_plan_tests.rs"]
mod tests;
