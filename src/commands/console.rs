//! `sgim` and `sgim console`: the console, on a new session or a save.

use anyhow::Result;
#[cfg(feature = "tui")]
use {
    crate::cli::ConsoleArgs,
    crate::commands::existing_prompt::{ExistingChoice, ask_about},
    crate::commands::load,
    crate::commands::run::warn_resumed,
    sgim::run::existing_run::ExistingRun,
    sgim::run::prepare_error::PrepareError,
    sgim::run::prepared_run::{
        NewRun, PreparedRun, ResumeRun, default_out, default_save, prepare_new, prepare_resume,
    },
    sgim::session::OperatorScript,
    std::path::PathBuf,
};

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
fn open_console(args: ConsoleArgs) -> Result<std::process::ExitCode> {
    use sgim::console::{ConsoleExit, Loader, Worker};
    use sgim::run::Driver;

    let options = &args.options;
    let operator = match &options.operator {
        Some(path) => Some(OperatorScript::from_file(path)?),
        None => None,
    };
    let prepared = match &options.resume {
        Some(save) => {
            let prepared = prepare_resume(ResumeRun {
                out: options.out.clone(),
                operator: operator.zip(options.operator.as_deref()),
                live: true,
                accept_changed: options.accept_changed,
                ..ResumeRun::of(save)
            })?;
            if let Some(resumed) = &prepared.resumed {
                warn_resumed(options.operator.as_deref(), resumed, save);
            }
            prepared
        }
        None => match new_session(&args, operator)? {
            Some(prepared) => prepared,
            None => {
                say!("nothing was changed");
                return Ok(std::process::ExitCode::SUCCESS);
            }
        },
    };
    let out = prepared.settings.out.clone();
    let save_path = prepared.writer.path().to_path_buf();
    let driver = Driver::new(prepared.session, prepared.settings, Some(prepared.writer))?;
    let loader: Loader = Box::new(|request| {
        let prepared = prepare_resume(ResumeRun {
            live: true,
            accept_changed: request.accept_changed,
            ..ResumeRun::of(&request.path)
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
    let exit = sgim::console::run(Worker::new(driver, loader), options.ascii);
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

/// A new session of the scenario (the embedded operator scenario without one: a console is
/// for teaching; `sgim run` keeps the paper's default). When its save or run folder holds a
/// run already, the person is asked first (resume it, a new one beside it, or overwrite
/// it); `None` when they chose to change nothing.
#[cfg(feature = "tui")]
fn new_session(
    args: &ConsoleArgs,
    operator: Option<OperatorScript>,
) -> Result<Option<PreparedRun>> {
    let mut scenario = match args.scenario.as_deref() {
        Some(_) => load(args.scenario.as_deref())?,
        None => sgim::session::Scenario::embedded_operator()?,
    };
    if operator.is_some() {
        scenario.learner.operator = true;
    }
    let options = &args.options;
    let new_run = |save: Option<PathBuf>, out: Option<PathBuf>, overwrite: bool| NewRun {
        scenario: scenario.clone(),
        scenario_path: args.scenario.as_deref(),
        operator: operator.clone().zip(options.operator.as_deref()),
        out,
        save,
        save_every: None,
        live: true,
        overwrite,
    };
    let existing = match prepare_new(new_run(options.save.clone(), options.out.clone(), false)) {
        Err(PrepareError::WouldReplace(existing)) => existing,
        prepared => return Ok(Some(prepared?)),
    };
    let save = args
        .options
        .save
        .clone()
        .unwrap_or_else(|| default_save(&scenario));
    let out = args
        .options
        .out
        .clone()
        .unwrap_or_else(|| default_out(&scenario));
    let beside = ExistingRun::beside(&save, &out);
    let choice = ask_about(
        &existing,
        &beside,
        &mut std::io::stdin().lock(),
        &mut std::io::stdout(),
    )?;
    Ok(Some(match choice {
        ExistingChoice::Resume => prepare_resume(ResumeRun {
            operator: operator.clone().zip(options.operator.as_deref()),
            live: true,
            ..ResumeRun::of(&save)
        })?,
        ExistingChoice::Beside => prepare_new(new_run(Some(beside.0), Some(beside.1), false))?,
        ExistingChoice::Overwrite => prepare_new(new_run(Some(save), Some(out), true))?,
        ExistingChoice::Quit => return Ok(None),
    }))
}
