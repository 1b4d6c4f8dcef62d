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
use clap::Parser;

use cli::{BenchTarget, Cli, Command, ConsoleArgs};
use commands::{console, demos, load, print_inspection, resume, run_headless};
use sgim::bench::{bench_learner, bench_save, bench_world};
use sgim::headless::check;

fn main() -> ExitCode {
    let cli = Cli::parse();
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

fn run(cli: Cli) -> Result<ExitCode> {
    match cli.command {
        None => return console(ConsoleArgs::default()),
        Some(Command::Console(args)) => return console(args),
        Some(Command::Check {
            scenario,
            compose,
            place_table,
            json,
        }) => {
            let scenario = load(scenario.as_deref())?;
            if compose {
                commands::compose(&scenario, json)?;
            } else if place_table {
                let report = sgim::headless::place_table(&scenario)?;
                if json {
                    say!("{}", serde_json::to_string(&report)?);
                } else {
                    say_raw!("{report}");
                }
            } else {
                let report = check(&scenario)?;
                say_raw!("{report}");
                for warning in &report.warnings {
                    sgim::warning::warn(format_args!("sgim: {warning}"));
                }
            }
        }
        Some(Command::Run(args)) => run_headless(args)?,
        Some(Command::Experiment(args)) => return commands::experiment(args),
        Some(Command::Report(args)) => commands::report(args)?,
        Some(Command::Resume(args)) => resume(args)?,
        Some(Command::Inspect { save }) => print_inspection(&save)?,
        Some(Command::Demos {
            scenario,
            out,
            seed,
            quick,
        }) => demos(scenario.as_deref(), out, seed, quick)?,
        Some(Command::Bench { target, all }) => match target {
            None => commands::bench_all(all)?,
            Some(BenchTarget::Save { save, json }) => {
                let report = bench_save(&save)?;
                if json {
                    say!("{}", serde_json::to_string(&report)?);
                } else {
                    say_raw!("{report}");
                }
            }
            Some(BenchTarget::Learner {
                scenario,
                episodes,
                segment,
                json,
            }) => {
                let scenario = load(scenario.as_deref())?;
                let episodes = episodes.unwrap_or(scenario.episodes);
                let report = bench_learner(scenario, episodes, segment)?;
                if json {
                    say!("{}", serde_json::to_string(&report)?);
                } else {
                    say!(
                        "sgim bench learner: {} ({}), {} episodes, {} evaluations, one thread",
                        report.scenario,
                        report.algorithm,
                        report.episodes,
                        report.evaluations
                    );
                    say!(
                        "total                   {:.2} s ({:.2} s evaluating)",
                        report.seconds,
                        report.evaluation_seconds
                    );
                    say!(
                        "episodes per second     {:.0} (evaluations included)",
                        report.episodes_per_second
                    );
                    say!(
                        "per episode             {:.2} us (evaluations excluded)",
                        report.us_per_episode
                    );
                    for segment in &report.segments {
                        say!(
                            "  episodes {:>7}..{:<7} {:.2} us each",
                            segment.from,
                            segment.to,
                            segment.us_per_episode
                        );
                    }
                }
            }
            Some(BenchTarget::Console {
                scenario,
                episodes,
                json,
            }) => commands::bench_console(scenario.as_deref(), episodes, json)?,
            Some(BenchTarget::World {
                scenario,
                primitives,
                seed,
                json,
            }) => {
                let world = load(scenario.as_deref())?.build_yumi_world()?;
                let report = bench_world(&world, primitives, seed);
                if json {
                    say!("{}", serde_json::to_string(&report)?);
                } else {
                    say!(
                        "sgim bench world: {} random primitives (seed {seed}), one thread",
                        report.primitives
                    );
                    say!(
                        "primitives per second   {:.0}",
                        report.primitives_per_second
                    );
                    say!(
                        "simulation step         {:.1} ns ({} steps)",
                        report.step_ns,
                        report.steps
                    );
                    say!("bare forward kinematics {:.1} ns", report.fk_ns);
                    say!("step / kinematics       {:.2}", report.step_to_fk_ratio);
                    say!("touched the table       {:.1}%", report.touch_share * 100.0);
                    say!("picked an object up     {:.1}%", report.pick_share * 100.0);
                    say!(
                        "collided                {:.1}%",
                        report.collision_share * 100.0
                    );
                }
            }
        },
    }
    Ok(ExitCode::SUCCESS)
}
