//! The `sgim` binary: parses the command line and dispatches to the library.

mod cli;

use std::path::Path;
use std::process::ExitCode;

use anyhow::Result;
use clap::Parser;

use cli::{BenchTarget, Cli, Command};
use sgim::bench::bench_world;
use sgim::headless::check;
use sgim::session::Scenario;

fn main() -> ExitCode {
    let cli = Cli::parse();
    match run(cli) {
        Ok(()) => ExitCode::SUCCESS,
        Err(error) => {
            eprintln!("sgim: {error:#}");
            ExitCode::FAILURE
        }
    }
}

fn run(cli: Cli) -> Result<()> {
    match cli.command {
        None => {
            let report = check(&Scenario::embedded_default())?;
            print!("{report}");
        }
        Some(Command::Check { scenario }) => {
            let report = check(&load(scenario.as_deref())?)?;
            print!("{report}");
        }
        Some(Command::Bench { target }) => match target {
            BenchTarget::World {
                scenario,
                primitives,
                seed,
                json,
            } => {
                let world = load(scenario.as_deref())?.build_world()?;
                let report = bench_world(&world, primitives, seed);
                if json {
                    println!("{}", serde_json::to_string(&report)?);
                } else {
                    println!(
                        "sgim bench world: {} random primitives (seed {seed}), one thread",
                        report.primitives
                    );
                    println!(
                        "primitives per second   {:.0}",
                        report.primitives_per_second
                    );
                    println!(
                        "simulation step         {:.1} ns ({} steps)",
                        report.step_ns, report.steps
                    );
                    println!("bare forward kinematics {:.1} ns", report.fk_ns);
                    println!("step / kinematics       {:.2}", report.step_to_fk_ratio);
                    println!("touched the table       {:.1}%", report.touch_share * 100.0);
                    println!("picked an object up     {:.1}%", report.pick_share * 100.0);
                    println!(
                        "collided                {:.1}%",
                        report.collision_share * 100.0
                    );
                }
            }
        },
    }
    Ok(())
}

/// The scenario at `path`, or the embedded default.
fn load(path: Option<&Path>) -> Result<Scenario> {
    Ok(match path {
        Some(path) => Scenario::from_file(path)?,
        None => Scenario::embedded_default(),
    })
}
