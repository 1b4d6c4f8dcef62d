//! `sgim run` and `sgim resume`: steps a session's [`Driver`] to its budget, with a
//! progress bar on standard error (hidden when it is not a terminal), and reports there
//! what the operator's script could not do. Everything else (outputs, saves, the operator
//! protocol) is the driver's, shared with the console and the benchmarks.

use indicatif::{ProgressBar, ProgressStyle};

use crate::run::driver::{Driver, DriverSettings, Progress};
use crate::run::output_error::OutputError;
use crate::run::run_summary::RunSummary;
use crate::session::{SaveWriter, Session, SessionEvent};

/// Runs `session` to its budget (or the script's `Stop`) under `settings`, saving through
/// `save` when given; returns the session as it ended and the run's summary.
pub fn run(
    session: Session,
    settings: DriverSettings,
    progress: bool,
    save: Option<SaveWriter>,
) -> Result<(Session, RunSummary), OutputError> {
    let bar = progress_bar(progress, session.budget(), session.learner().memory().len());
    let ended = run_observed(session, settings, save, |event| match event {
        SessionEvent::Episode(_) => bar.inc(1),
        SessionEvent::Evaluated(evaluation) => {
            bar.set_message(format!("error {:.4}", evaluation.global));
        }
        SessionEvent::BudgetChanged(budget) => bar.set_length(*budget as u64),
        SessionEvent::Error(message) => bar.suspend(|| {
            crate::warning::warn(format_args!("sgim: {message}"));
        }),
        _ => {}
    });
    bar.finish_and_clear();
    ended
}

/// As [`run`], without a progress bar: every event goes to `observe` (an experiment counts
/// the episodes of all its runs this way); the script's refusals are still said once on
/// standard error.
pub fn run_observed(
    session: Session,
    settings: DriverSettings,
    save: Option<SaveWriter>,
    mut observe: impl FnMut(&SessionEvent),
) -> Result<(Session, RunSummary), OutputError> {
    let mut driver = Driver::new(session, settings, save)?;
    let mut events = Vec::new();
    loop {
        let step = driver.step(&mut events)?;
        for event in events.drain(..) {
            observe(&event);
        }
        // Without a person, `Waiting` cannot happen (an `Ask` rule declines); were it to,
        // stopping is better than spinning.
        if step != Progress::Ran {
            break;
        }
    }
    let left = driver.unapplied();
    if let Some(first) = left.first() {
        crate::warning::warn(format_args!(
            "sgim: operator script: {} action{} from episode {} on not applied: the run ended at episode {}",
            left.len(),
            if left.len() == 1 { "" } else { "s" },
            first.episode,
            driver.episodes()
        ));
    }
    let refused = driver.refused();
    if refused > 1 {
        crate::warning::warn(format_args!(
            "sgim: operator: {refused} answers were refused and declined in all"
        ));
    }
    driver.finish()
}

fn progress_bar(show: bool, budget: usize, done: usize) -> ProgressBar {
    if !show {
        return ProgressBar::hidden();
    }
    let bar = ProgressBar::new(budget as u64);
    if let Ok(style) = ProgressStyle::with_template(
        "{elapsed_precise} [{bar:40}] {pos}/{len} episodes, {per_sec}, eta {eta} {msg}",
    ) {
        bar.set_style(style.progress_chars("=> "));
    }
    bar.set_position(done as u64);
    bar
}
