//! The `sgim` binary: parses the command line and dispatches to the library.

/// A line on standard output; a closed pipe (`sgim ... | head`) is not an error worth a
/// panic, so write errors are dropped.
macro_rules! say {
    ($($arg:tt)*) => {{
        use std::io::Write as _;
        let _ = writeln!(std::io::stdout(), $($arg)*);
    }};
}

/// Text on standard output, as [`say!`] without the newline.
macro_rules! say_raw {
    ($($arg:tt)*) => {{
        use std::io::Write as _;
        let _ = write!(std::io::stdout(), $($arg)*);
    }};
}

mod cli;
mod commands;

use std::process::ExitCode;

use anyhow::Result;

use cli::{Cli, Command, ConsoleArgs};

fn main() -> ExitCode {
    let cli = cli::parse();
    match run(cli) {
        Ok(code) => code,
        Err(error) => {
            sgim::warning::warn(format_args!(
                "sgim: {}",
                sgim::warning::error_chain(error.as_ref())
            ));
            ExitCode::FAILURE
        }
    }
}

/// One handler per command; each prints its own output.
fn run(cli: Cli) -> Result<ExitCode> {
    match cli.command {
        None => {
            return commands::console::console(ConsoleArgs {
                scenario: None,
                options: cli.console,
            });
        }
        Some(Command::Console(args)) => return commands::console::console(args),
        Some(Command::Check {
            scenario,
            compose,
            place_table,
            mimicry,
            json,
        }) => commands::check::check(
            scenario.as_deref(),
            commands::check::CheckMode::of(compose, place_table, mimicry),
            json,
        )?,
        Some(Command::Run(args)) => commands::run::run_headless(args)?,
        Some(Command::Experiment(args)) => return commands::experiment::experiment(args),
        Some(Command::Report(args)) => commands::experiment::report(args)?,
        Some(Command::Resume(args)) => commands::run::resume(args)?,
        Some(Command::Inspect { save }) => commands::inspect::print_inspection(&save)?,
        Some(Command::Demos {
            scenario,
            out,
            seed,
            quick,
            accept_below,
        }) => commands::demos::demos(
            scenario.as_deref(),
            out,
            seed,
            commands::demos::DemosMode {
                quick,
                accept_below,
            },
        )?,
        Some(Command::Bench { target, all }) => commands::bench::bench(target, all)?,
        Some(Command::CliReference) => print!("{}", cli::reference()),
    }
    Ok(ExitCode::SUCCESS)
}
