//! `sgim run`: steps a session to its budget, writing the outputs of SPEC 5 as it goes,
//! with a progress bar on standard error (hidden when it is not a terminal), and saving
//! through one [`SaveWriter`] that holds the save's lock for the whole run. Each save
//! records where the growing CSVs stood, so a crash between two saves leaves CSVs that a
//! resume cuts back to the save.

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};
use std::time::Instant;

use indicatif::{ProgressBar, ProgressStyle};
use serde::Serialize;

use crate::eval::policy_sizes::policy_size_shares;
use crate::headless::figures::{
    EvaluationRow, evaluation_figure, policy_size_figure, strategy_figure,
};
use crate::headless::run_outputs::{
    OutputError, OutputStart, RunOutputs, write_policy_sizes, write_summary,
};
use crate::headless::strategy_choices::StrategyChoices;
use crate::learner::OperatorAnswer;
use crate::math::Real;
use crate::session::operator_script::to_answer;
use crate::session::{
    EncodedSave, OperatorScript, SaveWriter, ScriptAction, Session, SessionEvent,
};
use crate::world::{AnyWorld, World};

/// Where and how a run writes.
#[derive(Clone, Debug)]
pub struct RunSettings {
    /// The run's folder.
    pub out: PathBuf,
    /// Start the CSV files anew (with the session's history) or continue them from a
    /// save's marks (a resumed run in its own folder).
    pub start: OutputStart,
    /// Show a progress bar (when standard error is a terminal).
    pub progress: bool,
    /// The operator's script; without one, requests are declined.
    pub operator: Option<OperatorScript>,
    /// Save every how many episodes (0: only at the end), when the run has a save.
    pub save_every: usize,
    /// Save before the first episode, so the save matches this run's outputs from the
    /// start (a new run over an older save of the same name).
    pub save_at_start: bool,
}

/// The table's geometry, for `summary.json`.
#[derive(Clone, Debug, Serialize)]
pub struct TableGeometry {
    /// Width, metres.
    pub table_width: Real,
    /// Depth, metres.
    pub table_depth: Real,
    /// Object radius, metres.
    pub object_radius: Real,
}

/// `summary.json`.
#[derive(Clone, Debug, Serialize)]
pub struct RunSummary {
    /// Scenario name.
    pub scenario: String,
    /// Algorithm name.
    pub algorithm: String,
    /// Seed.
    pub seed: u64,
    /// Episodes in the memory at the end.
    pub episodes: usize,
    /// Wall-clock seconds of this process's part of the run, evaluations and saves included.
    pub seconds: Real,
    /// Of which writing saves.
    pub save_seconds: Real,
    /// Episodes run by this process per second of learning (evaluations included, saves
    /// excluded: they are the save benchmark's figure).
    pub episodes_per_second: Real,
    /// Final errors: `global` and one per space.
    pub final_errors: BTreeMap<String, Real>,
    /// Per goal space, per strategy: the share of the space's interest-driven draws
    /// (`strategy_choices.csv` has the counts); empty for a space with none.
    pub interest_shares: BTreeMap<String, BTreeMap<String, Real>>,
    /// The world's name.
    pub world: String,
    /// The table's geometry (the YuMi world only).
    pub geometry: Option<TableGeometry>,
}

/// Runs `session` to its budget. The operator's part is the script's: its actions at their
/// episodes, its rule for requests; without a script every request is declined. A scripted
/// answer the learner refuses is reported on standard error and declined, so the run goes on.
/// With a `save` writer, the run saves every `save_every` episodes and at the end.
pub fn run(
    session: &mut Session,
    settings: &RunSettings,
    mut save: Option<&mut SaveWriter>,
) -> Result<RunSummary, OutputError> {
    let mut script = settings.operator.clone().unwrap_or_default();
    let mut acted_at = None;
    let mut refused = 0usize;
    let mut save_seconds = 0.0;
    let spaces = session.world().spaces().to_vec();
    let mut outputs = RunOutputs::open(&settings.out, &spaces, &settings.start)?;
    let start_episodes = session.learner().memory().len();
    if settings.start == OutputStart::Fresh {
        // A fresh folder gets the whole history (a replayed reference, a resumed run).
        for number in 0..start_episodes {
            let episode = &session.learner().memory().episodes()[number];
            outputs.episode(session.learner(), number, episode)?;
        }
        for evaluation in session.evaluations() {
            outputs.evaluation(evaluation)?;
        }
    }
    let started = Instant::now();
    if settings.save_at_start
        && let Some(writer) = save.as_deref_mut()
    {
        save_seconds += write_save(writer, session, &mut outputs, &settings.out, false)?;
    }
    let bar = progress_bar(settings.progress, session.budget(), start_episodes);
    'run: loop {
        let done = session.learner().memory().len();
        if acted_at != Some(done) {
            acted_at = Some(done);
            let actions: Vec<ScriptAction> = script.actions_at(done).cloned().collect();
            for action in actions {
                match action {
                    ScriptAction::Stop => break 'run,
                    ScriptAction::Inject(answer) => {
                        let injected =
                            to_answer(&answer, session.world()).and_then(|a| session.inject(a));
                        match injected {
                            Ok(number) => {
                                let episode = &session.learner().memory().episodes()[number];
                                outputs.episode(session.learner(), number, episode)?;
                            }
                            Err(error) => crate::warning::warn(format_args!(
                                "sgim: operator script, episode {done}: injection refused: {error}"
                            )),
                        }
                    }
                }
            }
        }
        match session.step() {
            SessionEvent::Episode(number) => {
                let episode = &session.learner().memory().episodes()[number];
                outputs.episode(session.learner(), number, episode)?;
                bar.inc(1);
                let every = settings.save_every;
                if every > 0
                    && (number + 1) % every == 0
                    && let Some(writer) = save.as_deref_mut()
                {
                    save_seconds += write_save(writer, session, &mut outputs, &settings.out, true)?;
                }
            }
            SessionEvent::Evaluation(evaluation) => {
                outputs.evaluation(&evaluation)?;
                outputs.flush()?;
                bar.set_message(format!("error {:.4}", evaluation.global));
            }
            SessionEvent::AwaitingOperator(request) => {
                let answered = script
                    .answer(&request, session.world())
                    .and_then(|answer| session.answer(answer));
                match answered {
                    Ok(Some(number)) => {
                        let episode = &session.learner().memory().episodes()[number];
                        outputs.episode(session.learner(), number, episode)?;
                        bar.inc(1);
                    }
                    Ok(None) => {}
                    Err(error) => {
                        if refused == 0 {
                            crate::warning::warn(format_args!(
                                "sgim: operator script: answer refused ({error}); declining"
                            ));
                        }
                        refused += 1;
                        // Declining an open request cannot be refused; if it were, the
                        // next step would ask again and the script decline again.
                        let _ = session.answer(OperatorAnswer::Decline);
                    }
                }
            }
            SessionEvent::Finished => break,
        }
    }
    if refused > 1 {
        crate::warning::warn(format_args!(
            "sgim: operator script: {refused} answers were refused and declined in all"
        ));
    }
    // A run stopped early (by the script) still ends on an evaluation.
    let done = session.learner().memory().len();
    if session.evaluations().last().map(|e| e.episode) != Some(done) {
        let evaluation = session.evaluate();
        outputs.evaluation(&evaluation)?;
        session.push_evaluation(evaluation);
    }
    outputs.flush()?;
    if let Some(writer) = save {
        save_seconds += write_save(writer, session, &mut outputs, &settings.out, false)?;
    }
    let seconds = started.elapsed().as_secs_f64();
    bar.finish_and_clear();
    finish(
        session,
        outputs.folder(),
        start_episodes,
        (seconds, save_seconds),
    )
}

/// Writes a save of `session` recording where the outputs stand, `behind` (an autosave:
/// encoded here, written on the writer's thread) or at once; returns the seconds the run
/// waited for it.
fn write_save(
    writer: &mut SaveWriter,
    session: &Session,
    outputs: &mut RunOutputs,
    out: &Path,
    behind: bool,
) -> Result<Real, OutputError> {
    let saving = Instant::now();
    let marks = outputs.marks()?;
    let file = writer.path().display().to_string();
    let episodes = writer.take_episodes()?;
    let save = EncodedSave::of(session, Some(out), &marks, &file, episodes)?;
    if behind {
        writer.write_behind(save)?;
    } else {
        writer.write_encoded(save)?;
    }
    Ok(saving.elapsed().as_secs_f64())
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

/// Writes the end-of-run files and returns the summary.
fn finish(
    session: &Session,
    folder: &Path,
    start_episodes: usize,
    (seconds, save_seconds): (Real, Real),
) -> Result<RunSummary, OutputError> {
    let world = session.world();
    let spaces = world.spaces();
    let memory = session.learner().memory();
    let names: Vec<String> = spaces.iter().map(|s| s.name.clone()).collect();
    let size_spaces: Vec<usize> = match world {
        AnyWorld::Yumi(_) => vec![0, 1, 4],
        AnyWorld::PlanarArm(_) => vec![0],
    };
    let shares = policy_size_shares(memory, session.benchmark(), &size_spaces);
    write_policy_sizes(folder, spaces, &shares)?;

    let rows: Vec<EvaluationRow> = session
        .evaluations()
        .iter()
        .map(|e| EvaluationRow {
            episode: e.episode,
            global: e.global,
            per_space: e.per_space.clone(),
        })
        .collect();
    let figure = |r: Result<(), _>| {
        r.map_err(|e: crate::headless::figures::FigureError| OutputError::Figure(e.to_string()))
    };
    figure(evaluation_figure(
        &folder.join("evaluation.svg"),
        &names,
        &rows,
    ))?;
    let choices = StrategyChoices::of(session.learner());
    choices.write_csv(folder)?;
    figure(strategy_figure(
        &folder.join("strategies.svg"),
        &names,
        &choices.strategies,
        &choices.totals(),
    ))?;
    let triples: Vec<(usize, usize, Real)> =
        shares.iter().map(|s| (s.space, s.size, s.share)).collect();
    figure(policy_size_figure(
        &folder.join("policy_sizes.svg"),
        &names,
        &triples,
    ))?;

    let mut final_errors = BTreeMap::new();
    if let Some(last) = session.evaluations().last() {
        final_errors.insert("global".to_string(), last.global);
        for (name, error) in names.iter().zip(&last.per_space) {
            final_errors.insert(name.clone(), *error);
        }
    }
    let run_here = memory.len() - start_episodes;
    let summary = RunSummary {
        scenario: session.scenario().name.clone(),
        algorithm: session.scenario().algorithm.name().to_string(),
        seed: session.scenario().seed,
        episodes: memory.len(),
        seconds,
        save_seconds,
        episodes_per_second: run_here as Real / (seconds - save_seconds).max(1e-9),
        final_errors,
        interest_shares: choices.interest_shares(),
        world: world.name().to_string(),
        geometry: world.yumi().map(|yumi| TableGeometry {
            table_width: yumi.table().width,
            table_depth: yumi.table().depth,
            object_radius: yumi.table().object_radius,
        }),
    };
    write_summary(folder, &summary)?;
    Ok(summary)
}
