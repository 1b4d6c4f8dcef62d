//! `sgim` and `sgim console`: the console, on a new session or a save.

use crate::commands::load;
use crate::commands::run::warn_skipped;
use anyhow::Result;
use sgim::run::prepared_run::{NewRun, ResumeRun, prepare_new, prepare_resume};
use sgim::session::OperatorScript;

/// `sgim` and `sgim console`: opens the console on a new session of the scenario (the
/// embedded operator scenario without one) or on a save. Without a terminal on standard output it
/// says so and points to `sgim run` (exit code 2).
pub(crate) fn console(args: crate::cli::ConsoleArgs) -> Result<std::process::ExitCode> {
    use std::io::IsTerminal;
    if !std::io::stdout().is_terminal() {
        sgim::warning::warn(
            "sgim: the console needs a terminal, and standard output is not one; run headless with `sgim run [SCENARIO]` (see `sgim run --help`)",
        );
        return Ok(std::process::ExitCode::from(2));
    }
    open_console(args)
}

#[cfg(feature = "tui")]
fn open_console(args: crate::cli::ConsoleArgs) -> Result<std::process::ExitCode> {
    use sgim::console::{ConsoleExit, Loader, Worker};
    use sgim::run::Driver;

    let operator = match &args.operator {
        Some(path) => Some(OperatorScript::from_file(path)?),
        None => None,
    };
    let prepared = match &args.resume {
        Some(save) => {
            let prepared = prepare_resume(ResumeRun {
                out: args.out.clone(),
                operator: operator.zip(args.operator.as_deref()),
                live: true,
                ..ResumeRun::of(save)
            })?;
            if let Some(resumed) = &prepared.resumed {
                warn_skipped(args.operator.as_deref(), resumed, save);
            }
            prepared
        }
        None => {
            // Without a scenario the console opens on the embedded operator scenario: a
            // console is for teaching (`sgim run` keeps the paper's default).
            let mut scenario = match args.scenario.as_deref() {
                Some(_) => load(args.scenario.as_deref())?,
                None => sgim::session::Scenario::embedded_operator()?,
            };
            if operator.is_some() {
                scenario.learner.operator = true;
            }
            prepare_new(NewRun {
                scenario,
                scenario_path: args.scenario.as_deref(),
                operator: operator.zip(args.operator.as_deref()),
                out: args.out.clone(),
                save: args.save.clone(),
                save_every: None,
                live: true,
            })?
        }
    };
    let out = prepared.settings.out.clone();
    let save_path = prepared.writer.path().to_path_buf();
    let driver = Driver::new(prepared.session, prepared.settings, Some(prepared.writer))?;
    let loader: Loader = Box::new(|path| {
        let prepared = prepare_resume(ResumeRun {
            live: true,
            ..ResumeRun::of(path)
        })?;
        Ok(Driver::new(
            prepared.session,
            prepared.settings,
            Some(prepared.writer),
        )?)
    });
    // Nothing may write over the screen: warnings go to the run folder's log.
    let log = out.join("console.log");
    let file = std::fs::File::create(&log)
        .map_err(|e| anyhow::anyhow!("{}: cannot create the console's log: {e}", log.display()))?;
    sgim::warning::log_to_file(file);
    let exit = sgim::console::run(Worker::new(driver, loader), args.ascii);
    sgim::warning::log_to_stderr();
    match exit? {
        ConsoleExit::Quit(closing) => {
            let closing = closing.unwrap_or_else(|| format!("outputs in {}", out.display()));
            say!("console closed; {closing}");
            Ok(std::process::ExitCode::SUCCESS)
        }
        ConsoleExit::WorkerPanicked(message) => Err(anyhow::anyhow!(
            "the learner's thread stopped ({message}); the last save, {}, is kept",
            save_path.display()
        )),
    }
}

#[cfg(not(feature = "tui"))]
fn open_console(_: crate::cli::ConsoleArgs) -> Result<std::process::ExitCode> {
    Err(anyhow::anyhow!(
        "this sgim was built without the console (the `tui` feature); run headless with `sgim run`"
    ))
}
