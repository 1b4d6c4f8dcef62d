//! Runs an experiment's runs, `jobs` at a time on threads of this process, the longest
//! first; a run its folder holds complete is not run again, and a run that fails is
//! reported while the others go on. One progress bar counts the episodes of all.

use std::panic::{AssertUnwindSafe, catch_unwind};
use std::sync::Mutex;
use std::sync::atomic::{AtomicUsize, Ordering};
use std::time::Instant;

use indicatif::{ProgressBar, ProgressStyle};

use crate::experiment::experiment_record::{ExperimentRecord, RunOutcome, RunResult};
use crate::experiment::planned_run::{PlannedRun, RunSource, SUMMARY_FILE};
use crate::experiment::planned_run_error::PlannedRunError;
use crate::headless::run::run_observed;
use crate::learner::Algorithm;
use crate::run::prepared_run::{NewRun, prepare_new};
use crate::run::resume_run::{ResumeRun, prepare_resume};
use crate::session::{OperatorScript, Scenario, SessionEvent};
use crate::warning::error_chain;

/// Runs `runs` (one slice of an experiment) `jobs` at a time; `shard` is only recorded.
/// With `progress`, a bar on standard error shows the runs done, the episodes per second
/// over all runs and the time left.
pub fn run_experiment(
    runs: &[PlannedRun],
    jobs: usize,
    shard: Option<String>,
    progress: bool,
) -> ExperimentRecord {
    let started = Instant::now();
    let (done, mut pending): (Vec<&PlannedRun>, Vec<&PlannedRun>) =
        runs.iter().partition(|run| run.is_complete());
    pending.sort_by(|a, b| b.cost().total_cmp(&a.cost()));
    let mut results: Vec<RunResult> = done
        .iter()
        .map(|run| RunResult {
            id: run.id.clone(),
            outcome: RunOutcome::Skipped,
            seconds: 0.0,
        })
        .collect();
    let counted: u64 = pending
        .iter()
        .filter(|run| counts_episodes(run))
        .map(|run| run.episodes as u64)
        .sum();
    let bar = progress_bar(progress, counted);
    let finished = AtomicUsize::new(0);
    let failed = AtomicUsize::new(0);
    let total = runs.len();
    let say_runs = |finished: usize, failed: usize| {
        let failures = if failed > 0 {
            format!(", {failed} failed")
        } else {
            String::new()
        };
        bar.set_message(format!(
            "runs {}/{total} done{failures}",
            finished + done.len()
        ));
    };
    say_runs(0, 0);
    let next = AtomicUsize::new(0);
    let ran = Mutex::new(Vec::new());
    std::thread::scope(|scope| {
        for _ in 0..jobs.max(1).min(pending.len().max(1)) {
            scope.spawn(|| {
                while let Some(run) = pending.get(next.fetch_add(1, Ordering::Relaxed)) {
                    let result = execute_caught(run, &bar);
                    if let RunOutcome::Failed { message } = &result.outcome {
                        failed.fetch_add(1, Ordering::Relaxed);
                        bar.suspend(|| {
                            crate::warning::warn(format_args!(
                                "sgim: run {} failed: {message}",
                                run.id
                            ));
                        });
                    }
                    let count = finished.fetch_add(1, Ordering::Relaxed) + 1;
                    say_runs(count, failed.load(Ordering::Relaxed));
                    if let Ok(mut ran) = ran.lock() {
                        ran.push(result);
                    }
                }
            });
        }
    });
    bar.finish_and_clear();
    results.extend(ran.into_inner().unwrap_or_default());
    ExperimentRecord {
        shard,
        jobs,
        wall_seconds: started.elapsed().as_secs_f64(),
        runs: results,
    }
}

/// The "teachers" reference replays its demonstrations whatever its budget says, so its
/// episodes are not counted towards the bar's length, nor added to its position.
fn counts_episodes(run: &PlannedRun) -> bool {
    run.algorithm != Algorithm::Teachers
}

/// One run, a panic in it caught and reported as its failure.
fn execute_caught(run: &PlannedRun, bar: &ProgressBar) -> RunResult {
    let started = Instant::now();
    let outcome = match catch_unwind(AssertUnwindSafe(|| execute(run, bar))) {
        Ok(Ok(episodes)) => RunOutcome::Ran { episodes },
        Ok(Err(failure)) => RunOutcome::Failed {
            message: error_chain(&failure),
        },
        Err(panic) => RunOutcome::Failed {
            message: format!(
                "it panicked: {}",
                panic
                    .downcast_ref::<&str>()
                    .map(|s| s.to_string())
                    .or_else(|| panic.downcast_ref::<String>().cloned())
                    .unwrap_or_default()
            ),
        },
    };
    RunResult {
        id: run.id.clone(),
        outcome,
        seconds: started.elapsed().as_secs_f64(),
    }
}

/// Makes one run into its folder, as the `sgim` command of its plan line would.
fn execute(run: &PlannedRun, bar: &ProgressBar) -> Result<usize, PlannedRunError> {
    // A summary left by an earlier, different run of this name would make the folder
    // look complete should this one be interrupted.
    remove_if_there(&run.folder.join(SUMMARY_FILE))?;
    let prepared = match &run.source {
        RunSource::Scenario {
            path,
            changes,
            operator,
        } => {
            let mut scenario = match path {
                Some(path) => Scenario::from_file(path)?,
                None => Scenario::embedded_default(),
            };
            changes.apply(&mut scenario)?;
            let script = match operator {
                Some(path) => Some(OperatorScript::from_file(path)?),
                None => None,
            };
            // A script implies the operator strategies, as `sgim run --operator` gives.
            if script.is_some() {
                scenario.learner.operator = true;
            }
            prepare_new(NewRun {
                scenario,
                scenario_path: path.as_deref(),
                operator: script.zip(operator.as_deref()),
                out: Some(run.folder.clone()),
                save: Some(run.save.clone()),
                save_every: Some(0),
                live: false,
                // The experiment decides which of its runs are complete; the others start again.
                overwrite: true,
            })
        }
        RunSource::Branch {
            from,
            operator,
            more,
            ..
        } => {
            // A branch's new save must not exist: one left by an interrupted attempt is
            // this run's own, and it starts again.
            remove_if_there(&run.save)?;
            let script = match operator {
                Some(path) => Some(OperatorScript::from_file(path)?),
                None => None,
            };
            prepare_resume(ResumeRun {
                branch: Some(run.save.clone()),
                more: *more,
                out: Some(run.folder.clone()),
                save_every: Some(0),
                operator: script.zip(operator.as_deref()),
                seed: Some(run.seed),
                ..ResumeRun::of(from)
            })
        }
    }?;
    let counted = counts_episodes(run);
    let (_, summary) = run_observed(
        prepared.session,
        prepared.settings,
        Some(prepared.writer),
        |event| match event {
            SessionEvent::Episode(_) if counted => bar.inc(1),
            SessionEvent::Error(message) => bar.suspend(|| {
                crate::warning::warn(format_args!("sgim: run {}: {message}", run.id));
            }),
            _ => {}
        },
    )?;
    Ok(summary.episodes)
}

fn remove_if_there(path: &std::path::Path) -> Result<(), PlannedRunError> {
    match std::fs::remove_file(path) {
        Err(source) if source.kind() != std::io::ErrorKind::NotFound => {
            Err(PlannedRunError::Remove {
                path: path.to_path_buf(),
                source,
            })
        }
        _ => Ok(()),
    }
}

fn progress_bar(show: bool, episodes: u64) -> ProgressBar {
    if !show {
        return ProgressBar::hidden();
    }
    let bar = ProgressBar::new(episodes);
    if let Ok(style) = ProgressStyle::with_template(
        "{elapsed_precise} [{bar:40}] {pos}/{len} episodes, {per_sec}, eta {eta} {msg}",
    ) {
        bar.set_style(style.progress_chars("=> "));
    }
    bar
}
