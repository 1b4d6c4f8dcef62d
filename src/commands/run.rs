//! `sgim run` and `sgim resume` (a resume or a branch): the run set up and checked
//! before the first episode, then stepped behind a progress bar.

use crate::cli::{ResumeArgs, RunArgs};
use crate::commands::load;
use anyhow::Result;
use sgim::eval::evaluation::error_text;
use sgim::headless::run as headless_run;
use sgim::learner::Algorithm;
use sgim::run::prepared_run::{
    NewRun, PreparedRun, ResumeRun, Resumed, prepare_new, prepare_resume,
};
use sgim::session::save::SAVE_FORMAT_VERSION;
use sgim::session::{EvaluationMode, OperatorScript, ScenarioChanges};
use std::path::Path;

/// `sgim run`: patches the scenario with the arguments, checks everything (scenario,
/// benchmark, output folder) before the first episode, then runs.
pub(crate) fn run_headless(args: RunArgs) -> Result<()> {
    let mut scenario = load(args.scenario.as_deref())?;
    ScenarioChanges {
        algorithm: args.algorithm,
        episodes: args.episodes,
        seed: args.seed,
        eval_every: args.eval_every.map(|every| every as usize),
        eval_mode: args.eval_mode.map(EvaluationMode::from),
        benchmark: args.benchmark.clone(),
    }
    .apply(&mut scenario)?;
    let operator = match &args.operator {
        Some(path) => {
            scenario.learner.operator = true;
            Some(OperatorScript::from_file(path)?)
        }
        None => None,
    };
    let operator_path = args.operator.clone();
    let prepared = prepare_new(NewRun {
        scenario,
        scenario_path: args.scenario.as_deref(),
        operator: operator.zip(operator_path.as_deref()),
        out: args.out,
        save: args.save,
        save_every: args.save_every,
        live: false,
        overwrite: args.overwrite,
    })?;
    if let (Some(asked), Algorithm::Teachers) =
        (args.episodes, prepared.session.scenario().algorithm)
        && asked != prepared.session.budget()
    {
        sgim::warning::warn(format_args!(
            "sgim: the teachers reference replays its {} demonstrations once, whatever --episodes says ({asked} ignored)",
            prepared.session.budget()
        ));
    }
    let out = prepared.settings.out.clone();
    let (_, summary) = headless_run::run(
        prepared.session,
        prepared.settings,
        true,
        Some(prepared.writer),
    )?;
    say!(
        "{} episodes of {} ({}) in {:.1} s ({:.0} episodes/s learning, {:.1} s saving); outputs in {}",
        summary.episodes,
        summary.scenario,
        summary.algorithm,
        summary.seconds,
        summary.episodes_per_second,
        summary.save_seconds,
        out.display()
    );
    for (name, error) in &summary.final_errors {
        say!("final error {name:<8} {}", error_text(*error));
    }
    Ok(())
}

/// `sgim resume`: continues a save into its run folder (or another), or with `--save NEW`
/// branches it into a new save and folder. In its own folder the CSVs are cut back to where
/// the save recorded them and continued; elsewhere, or when they are gone or shorter, they
/// are written anew from the save's history. A format-2 save is converted at once (a
/// branch leaves it as it is and writes NEW in format 3).
pub(crate) fn resume(args: ResumeArgs) -> Result<()> {
    let save_path = args.save.as_path();
    let operator = match &args.operator {
        Some(path) => Some(OperatorScript::from_file(path)?),
        None => None,
    };
    let PreparedRun {
        session,
        settings,
        writer,
        resumed,
    } = prepare_resume(ResumeRun {
        branch: args.branch.clone(),
        more: args.episodes,
        out: args.out.clone(),
        save_every: args.save_every,
        operator: operator.zip(args.operator.as_deref()),
        seed: args.seed,
        accept_changed: args.accept_changed,
        ..ResumeRun::of(save_path)
    })?;
    let resumed = resumed.unwrap_or_default();
    warn_resumed(args.operator.as_deref(), &resumed, save_path);
    if resumed.format_version < SAVE_FORMAT_VERSION && resumed.branch.is_none() {
        say!(
            "{}: converted from format {} to format {SAVE_FORMAT_VERSION}",
            save_path.display(),
            resumed.format_version
        );
    }
    let out = settings.out.clone();
    let (_, summary) = headless_run::run(session, settings, true, Some(writer))?;
    let (how, into) = match &resumed.branch {
        Some(branch) => ("branched", format!(" into {}", branch.save.display())),
        None => ("resumed", String::new()),
    };
    say!(
        "{how} {} at episode {}{into}: now {} episodes in {:.1} s; outputs in {}{}",
        save_path.display(),
        resumed.episodes,
        summary.episodes,
        summary.seconds,
        out.display(),
        if resumed.continued {
            " (appended)"
        } else {
            " (written anew from the save)"
        }
    );
    Ok(())
}

/// The warnings of a resume: the files of the world changed since the save (accepted), a
/// cut last segment set aside (an autosave interrupted), and the script's timed actions
/// skipped, being before the save.
pub(crate) fn warn_resumed(script: Option<&Path>, resumed: &Resumed, save: &Path) {
    for change in &resumed.changed_sources {
        sgim::warning::warn(format_args!(
            "sgim: {}: carrying on in a changed world (--accept-changed): {change}",
            save.display()
        ));
    }
    if let Some(torn) = &resumed.torn {
        sgim::warning::warn(format_args!(
            "sgim: {}: {torn}; resuming from the segment before it, at episode {}",
            save.display(),
            resumed.episodes
        ));
    }
    if let (Some(script), skipped @ 1..) = (script, resumed.skipped_actions) {
        sgim::warning::warn(format_args!(
            "sgim: {}: {skipped} timed action{} before episode {} (where {} stops) skipped",
            script.display(),
            if skipped == 1 { "" } else { "s" },
            resumed.episodes,
            save.display()
        ));
    }
}
