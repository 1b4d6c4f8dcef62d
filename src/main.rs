//! The `sgim` binary: parses the command line and dispatches to the library.

mod cli;

use std::path::{Path, PathBuf};
use std::process::ExitCode;

use anyhow::Result;
use clap::Parser;

use cli::{BenchTarget, Cli, Command, EvalModeArg, RunArgs};
use sgim::bench::{bench_learner, bench_save, bench_world};
use sgim::headless::check;
use sgim::headless::run::{self as headless_run, RunSettings};
use sgim::session::{
    self as session_api, EvaluationMode, OperatorScript, Restored, Scenario, Session, inspect,
};
use sgim::teacher::demo_generation::{generate_demo_sets_reported, write_demo_sets};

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
        None => run_headless(RunArgs::default())?,
        Some(Command::Check { scenario }) => {
            let report = check(&load(scenario.as_deref())?)?;
            print!("{report}");
        }
        Some(Command::Run(args)) => run_headless(args)?,
        Some(Command::Resume {
            save,
            episodes,
            out,
            save_every,
        }) => resume(&save, episodes, out, save_every)?,
        Some(Command::Inspect { save }) => print_inspection(&save)?,
        Some(Command::Demos { out, seed }) => demos(&out, seed)?,
        Some(Command::Bench { target }) => match target {
            BenchTarget::Save { save, json } => {
                let report = bench_save(&save)?;
                if json {
                    println!("{}", serde_json::to_string(&report)?);
                } else {
                    println!(
                        "sgim bench save: {} ({} episodes)",
                        save.display(),
                        report.episodes
                    );
                    println!(
                        "RON      {:>6.1} MB, load {:.2} s, save {:.2} s",
                        report.ron_bytes as f64 / 1e6,
                        report.ron_load_seconds,
                        report.ron_save_seconds
                    );
                    println!(
                        "postcard {:>6.1} MB, load {:.2} s, save {:.2} s",
                        report.binary_bytes as f64 / 1e6,
                        report.binary_load_seconds,
                        report.binary_save_seconds
                    );
                }
            }
            BenchTarget::Learner {
                scenario,
                episodes,
                segment,
                json,
            } => {
                let scenario = load(scenario.as_deref())?;
                let episodes = episodes.unwrap_or(scenario.episodes);
                let report = bench_learner(scenario, episodes, segment)?;
                if json {
                    println!("{}", serde_json::to_string(&report)?);
                } else {
                    println!(
                        "sgim bench learner: {} ({}), {} episodes, {} evaluations, one thread",
                        report.scenario, report.algorithm, report.episodes, report.evaluations
                    );
                    println!(
                        "total                   {:.2} s ({:.2} s evaluating)",
                        report.seconds, report.evaluation_seconds
                    );
                    println!(
                        "episodes per second     {:.0} (evaluations included)",
                        report.episodes_per_second
                    );
                    println!(
                        "per episode             {:.2} us (evaluations excluded)",
                        report.us_per_episode
                    );
                    for segment in &report.segments {
                        println!(
                            "  episodes {:>7}..{:<7} {:.2} us each",
                            segment.from, segment.to, segment.us_per_episode
                        );
                    }
                }
            }
            BenchTarget::World {
                scenario,
                primitives,
                seed,
                json,
            } => {
                let world = load(scenario.as_deref())?.build_yumi_world()?;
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

/// `sgim run`: patches the scenario with the arguments, checks everything (scenario,
/// benchmark, output folder) before the first episode, then runs.
fn run_headless(args: RunArgs) -> Result<()> {
    let mut scenario = load(args.scenario.as_deref())?;
    if let Some(episodes) = args.episodes {
        scenario.episodes = episodes;
    }
    if let Some(seed) = args.seed {
        scenario.seed = seed;
    }
    if let Some(every) = args.eval_every {
        scenario.evaluation.every = every as usize;
    }
    if let Some(mode) = args.eval_mode {
        scenario.evaluation.mode = match mode {
            EvalModeArg::Nn => EvaluationMode::Nn,
            EvalModeArg::Exec => EvaluationMode::Exec,
        };
    }
    if let Some(benchmark) = args.benchmark {
        scenario.evaluation.benchmark = Some(benchmark);
    }
    let operator = match &args.operator {
        Some(path) => {
            scenario.learner.operator = true;
            Some(OperatorScript::from_file(path)?)
        }
        None => None,
    };
    let out = args
        .out
        .unwrap_or_else(|| PathBuf::from(format!("runs/{}-{}", scenario.name, scenario.seed)));
    let save_every = args.save_every.unwrap_or(scenario.autosave_every);
    let save_path = args
        .save
        .unwrap_or_else(|| PathBuf::from(format!("saves/{}-{}.ron", scenario.name, scenario.seed)));
    check_save_folder(&save_path)?;
    let mut session = Session::new(scenario)?;
    let settings = RunSettings {
        out: out.clone(),
        append: false,
        progress: true,
        operator,
        save: Some((save_path, save_every)),
    };
    let summary = headless_run::run(&mut session, &settings)?;
    println!(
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
        println!("final error {name:<8} {error:.4}");
    }
    Ok(())
}

/// Refuses a save path whose folder cannot take it, before any work.
fn check_save_folder(path: &Path) -> Result<()> {
    let folder = match path.parent() {
        Some(parent) if !parent.as_os_str().is_empty() => parent.to_path_buf(),
        _ => PathBuf::from("."),
    };
    std::fs::create_dir_all(&folder)
        .map_err(|e| anyhow::anyhow!("{}: cannot make the save folder: {e}", folder.display()))?;
    if path.is_dir() {
        anyhow::bail!("{}: is a folder; name a save file", path.display());
    }
    let probe = folder.join(format!(".sgim-write-test-{}", std::process::id()));
    std::fs::write(&probe, b"").map_err(|e| {
        anyhow::anyhow!("{}: the save folder is not writable: {e}", folder.display())
    })?;
    let _ = std::fs::remove_file(&probe);
    Ok(())
}

/// `sgim resume`: continues a save into its run folder (or another).
fn resume(
    save_path: &Path,
    episodes: Option<usize>,
    out: Option<PathBuf>,
    save_every: Option<usize>,
) -> Result<()> {
    let Restored {
        mut session,
        run_folder,
    } = session_api::load(save_path)?;
    check_save_folder(save_path)?;
    let done = session.learner().memory().len();
    if let Some(more) = episodes {
        session.set_budget(done + more);
    }
    let scenario = session.scenario();
    let own = run_folder
        .unwrap_or_else(|| PathBuf::from(format!("runs/{}-{}", scenario.name, scenario.seed)));
    let out = out.unwrap_or_else(|| own.clone());
    let append = out == own && out.join("episodes.csv").exists();
    let every = save_every.unwrap_or(scenario.autosave_every);
    let settings = RunSettings {
        out: out.clone(),
        append,
        progress: true,
        operator: None,
        save: Some((save_path.to_path_buf(), every)),
    };
    let summary = headless_run::run(&mut session, &settings)?;
    println!(
        "resumed {} at episode {done}: now {} episodes in {:.1} s; outputs in {}{}",
        save_path.display(),
        summary.episodes,
        summary.seconds,
        out.display(),
        if append { " (appended)" } else { "" }
    );
    Ok(())
}

/// `sgim demos`: generates and writes the four demonstration sets, with their accuracy.
fn demos(out: &Path, seed: u64) -> Result<()> {
    let world = Scenario::embedded_default().build_yumi_world()?;
    let started = std::time::Instant::now();
    let (sets, report) = generate_demo_sets_reported(&world, seed);
    let seconds = started.elapsed().as_secs_f64();
    write_demo_sets(&sets, out)
        .map_err(|e| anyhow::anyhow!("{}: cannot write the demonstrations: {e}", out.display()))?;
    for set in &sets {
        println!("{}: {} demonstrations", set.teacher, set.demos.len());
    }
    let stats = |errors: &[f64]| {
        let mean = errors.iter().sum::<f64>() / errors.len().max(1) as f64;
        let max = errors.iter().cloned().fold(0.0, f64::max);
        format!(
            "mean {:.2} mm, max {:.2} mm over {}",
            mean * 1e3,
            max * 1e3,
            errors.len()
        )
    };
    println!("touches and places: {}", stats(&report.touch_errors));
    println!(
        "picks (to the object's centre): {}",
        stats(&report.pick_errors)
    );
    for (teacher, short) in &report.missing {
        println!("warning: {teacher} is {short} demonstrations short");
    }
    println!("seed {seed}, {seconds:.1} s, written to {}", out.display());
    Ok(())
}

/// `sgim inspect`.
fn print_inspection(path: &Path) -> Result<()> {
    let summary = inspect(path)?;
    println!(
        "save {}: scenario {} ({}), seed {}",
        path.display(),
        summary.scenario,
        summary.algorithm,
        summary.seed
    );
    println!(
        "episodes: {} of a budget of {}",
        summary.episodes, summary.budget
    );
    println!(
        "spaces reached: {}",
        if summary.spaces_reached.is_empty() {
            "none".to_string()
        } else {
            summary.spaces_reached.join(", ")
        }
    );
    let errors: Vec<String> = summary
        .last_errors
        .iter()
        .map(|(k, v)| format!("{k} {v:.4}"))
        .collect();
    println!(
        "last errors: {}",
        if errors.is_empty() {
            "none yet".to_string()
        } else {
            errors.join(", ")
        }
    );
    let counts: Vec<String> = summary
        .strategy_counts
        .iter()
        .map(|(k, v)| format!("{k} {v}"))
        .collect();
    println!("strategies: {}", counts.join(", "));
    if summary.pending_request {
        println!("an operator request is waiting for an answer");
    }
    if let Some(folder) = &summary.run_folder {
        println!("run folder: {}", folder.display());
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
