//! The handlers of the commands that do more than call one library function: `run`,
//! `resume`, `inspect`, `demos`, and the checks they make before any work.

use sgim::eval::evaluation::error_text;
use std::path::{Path, PathBuf};

use anyhow::{Context, Result};

use crate::cli::{AllBenchArgs, ExperimentArgs, ExperimentEvalMode, ResumeArgs, RunArgs};
use sgim::experiment::{BranchRequest, ExperimentPlan, PlanRequest, run_experiment};
use sgim::headless::prepared_run::{
    NewRun, PreparedRun, ResumeRun, Resumed, prepare_new, prepare_resume,
};
use sgim::headless::run as headless_run;
use sgim::report::{ExperimentReport, Findings};
use sgim::session::WorldSettings;
use sgim::session::save::SAVE_FORMAT_VERSION;
use sgim::session::{EvaluationMode, OperatorScript, Scenario, ScenarioChanges, inspect};
use sgim::teacher::demo_generation::{
    MIMICRY_MARGIN, generate_demo_sets_reported, write_demo_sets,
};
use sgim::teacher::generation_budget::GenerationBudget;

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
    })?;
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
        ..ResumeRun::of(save_path)
    })?;
    let resumed = resumed.unwrap_or_default();
    warn_skipped(args.operator.as_deref(), &resumed, save_path);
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

/// `sgim experiment`: plans the runs and prints them (`--plan`) or runs them; exits 1
/// when a run failed (the others ran).
pub(crate) fn experiment(args: ExperimentArgs) -> Result<std::process::ExitCode> {
    let plan = ExperimentPlan::new(&PlanRequest {
        scenarios: args.scenarios,
        algorithms: args.algorithms,
        seeds: args.seeds,
        episodes: args.episodes,
        modes: args.eval_mode.map(ExperimentEvalMode::modes),
        teachers: !args.no_teachers,
        out: args.out.clone(),
        from: args.from.map(|save| BranchRequest {
            save,
            operators: args.operator,
        }),
    })?;
    let runs = plan.slice(args.shard);
    std::fs::create_dir_all(&args.out)
        .with_context(|| format!("cannot make the experiment's folder {}", args.out.display()))?;
    if args.plan {
        for run in runs.iter().filter(|run| !run.is_complete()) {
            say!("{}", run.command_line());
        }
        return Ok(std::process::ExitCode::SUCCESS);
    }
    let jobs = args.jobs.map_or_else(
        || std::thread::available_parallelism().map_or(1, usize::from),
        |jobs| jobs as usize,
    );
    let record = run_experiment(&runs, jobs, args.shard.map(|s| s.to_string()), true);
    let path = record.write(&args.out, args.shard)?;
    let tally = record.tally();
    say!(
        "{} runs{}: {} ran, {} already complete, {} failed; {:.1} s wall, {:.1} s of runs, {jobs} at a time",
        record.runs.len(),
        args.shard
            .map(|s| format!(" (shard {s})"))
            .unwrap_or_default(),
        tally.ran,
        tally.skipped,
        tally.failed,
        record.wall_seconds,
        record.run_seconds(),
    );
    say!(
        "record in {}; draw it with `sgim report {}`",
        path.display(),
        args.out.display()
    );
    Ok(if tally.failed > 0 {
        std::process::ExitCode::FAILURE
    } else {
        std::process::ExitCode::SUCCESS
    })
}

/// One warning for the script's timed actions that a resume skips, being before the save.
fn warn_skipped(script: Option<&Path>, resumed: &Resumed, save: &Path) {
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

/// `sgim demos`: generates and writes the four demonstration sets for the scenario's arm
/// (the embedded YuMi without one), with their accuracy.
pub(crate) fn demos(
    scenario: Option<&Path>,
    out: Option<PathBuf>,
    seed: u64,
    quick: bool,
) -> Result<()> {
    let loaded = load(scenario)?;
    let world = loaded.build_yumi_world()?;
    let out = demos_folder(scenario, &loaded, out)?;
    let budget = if quick {
        GenerationBudget::quick()
    } else {
        GenerationBudget::full()
    };
    let started = std::time::Instant::now();
    let (sets, report) = generate_demo_sets_reported(&world, seed, &budget);
    let seconds = started.elapsed().as_secs_f64();
    let out = out.as_path();
    write_demo_sets(&sets, out)
        .map_err(|e| anyhow::anyhow!("{}: cannot write the demonstrations: {e}", out.display()))?;
    for set in &sets {
        say!("{}: {} demonstrations", set.teacher, set.demos.len());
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
    say!("touches and places: {}", stats(&report.touch_errors));
    say!(
        "picks (to the object's centre): {}",
        stats(&report.pick_errors)
    );
    for (teacher, share, below) in &report.mimicry {
        say!(
            "{teacher}: noisy repetitions (mimicry, N(0, 0.02^2)) reach its spaces {:.1}% of the time ({below} demonstrations below the {:.0}% margin)",
            share * 100.0,
            MIMICRY_MARGIN * 100.0
        );
    }
    for (teacher, short) in &report.missing {
        say!("warning: {teacher} is {short} demonstrations short");
    }
    say!(
        "scenario {}, seed {seed}{}, {seconds:.1} s, written to {}",
        loaded.source,
        if quick { ", quick budget" } else { "" },
        out.display()
    );
    if let Some(empty) = sets.iter().find(|s| s.demos.is_empty()) {
        anyhow::bail!(
            "{}: {} has no demonstration: the arm cannot make its touches on this table; try `sgim check --place-table`",
            out.display(),
            empty.teacher
        );
    }
    Ok(())
}

/// Where `sgim demos` writes: `--out`, else the scenario's `world.demos`, else (the
/// embedded YuMi only) `assets/demos`. A scenario's sets never go to `assets/demos`
/// unasked: those are the embedded YuMi's.
fn demos_folder(path: Option<&Path>, scenario: &Scenario, out: Option<PathBuf>) -> Result<PathBuf> {
    if let Some(out) = out {
        return Ok(out);
    }
    let Some(path) = path else {
        return Ok(PathBuf::from("assets/demos"));
    };
    match &scenario.world {
        WorldSettings::Arm(settings) => settings.demos.clone().ok_or_else(|| {
            anyhow::anyhow!(
                "{}: names no world.demos folder; give --out DIR (and set `demos: Some(\"DIR\")` in the scenario's world to use the sets)",
                path.display()
            )
        }),
        WorldSettings::PlanarArm(_) => {
            anyhow::bail!("{}: the planar arm has no policy teachers", path.display())
        }
    }
}

/// `sgim check --compose`: the share of PolicyTeacher1 x PolicyTeacher2 demonstration
/// pairs (both orders) that move both objects, on the scenario's world with the embedded
/// demonstrations.
pub(crate) fn compose(scenario: &Scenario, json: bool) -> Result<()> {
    let world = scenario.build_yumi_world()?;
    let sets = sgim::teacher::embedded_demo_sets().map_err(|e| anyhow::anyhow!(e))?;
    let set = |name: &str| {
        sets.iter()
            .find(|s| s.teacher == name)
            .ok_or_else(|| anyhow::anyhow!("the embedded demonstrations lack {name}"))
    };
    let found = sgim::teacher::composition::composition(
        &world,
        set("PolicyTeacher1")?,
        set("PolicyTeacher2")?,
    );
    if json {
        say!("{}", serde_json::to_string(&found)?);
    } else {
        say!("{found}");
    }
    Ok(())
}

/// `sgim inspect`.
pub(crate) fn print_inspection(path: &Path) -> Result<()> {
    let summary = inspect(path)?;
    say!(
        "save {} (format {}): scenario {} ({}), seed {}",
        path.display(),
        summary.format_version,
        summary.scenario,
        summary.algorithm,
        summary.seed
    );
    say!(
        "episodes: {} of a budget of {}",
        summary.episodes,
        summary.budget
    );
    say!(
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
        .map(|(k, v)| format!("{k} {}", error_text(*v)))
        .collect();
    say!(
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
    say!("strategies: {}", counts.join(", "));
    if summary.pending_request {
        say!("an operator request is waiting for an answer");
    }
    if let Some(folder) = &summary.run_folder {
        say!("run folder: {}", folder.display());
    }
    Ok(())
}

/// The scenario at `path`, or the embedded default.
pub(crate) fn load(path: Option<&Path>) -> Result<Scenario> {
    Ok(match path {
        Some(path) => Scenario::from_file(path)?,
        None => Scenario::embedded_default(),
    })
}

/// `sgim` and `sgim console`: opens the console on a new session of the scenario (the
/// embedded default without one) or on a save. Without a terminal on standard output it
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
    use sgim::session::Driver;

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
            let mut scenario = load(args.scenario.as_deref())?;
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
        })
        .map_err(|e| e.to_string())?;
        Driver::new(prepared.session, prepared.settings, Some(prepared.writer))
            .map_err(|e| e.to_string())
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

/// `sgim bench` without a target: every benchmark, each announced on standard error as it
/// starts (the whole takes minutes at the default sizes), then the table or the JSON.
pub(crate) fn bench_all(args: AllBenchArgs) -> Result<()> {
    let scenario = load(args.scenario.as_deref())?;
    let sizes = sgim::bench::BenchSizes {
        episodes: args.episodes,
        primitives: args.primitives,
        world_seed: args.seed,
        segment: args.segment,
    };
    let report = sgim::bench::bench_all(scenario, &sizes, |benchmark| {
        sgim::warning::warn(format_args!("sgim bench: {benchmark}..."));
    })?;
    if args.json {
        say!("{}", serde_json::to_string(&report)?);
    } else {
        say_raw!("{report}");
    }
    Ok(())
}

/// `sgim bench console`.
#[cfg(feature = "tui")]
pub(crate) fn bench_console(scenario: Option<&Path>, episodes: usize, json: bool) -> Result<()> {
    let report = sgim::bench::console_bench::bench_console(load(scenario)?, episodes)?;
    if json {
        say!("{}", serde_json::to_string(&report)?);
    } else {
        say!(
            "sgim bench console: {}, {} episodes each way, 160 x 50 frames at 30/s",
            report.scenario,
            report.episodes
        );
        say!(
            "headless episodes/s      {:.0}",
            report.headless_episodes_per_second
        );
        say!(
            "console episodes/s       {:.0}",
            report.console_episodes_per_second
        );
        say!("ratio                    {:.3}", report.ratio);
        say!(
            "frame ms p50 / p99       {:.2} / {:.2} ({} frames)",
            report.frame_ms_p50,
            report.frame_ms_p99,
            report.frames
        );
        say!(
            "key to frame ms p99      {:.1} ({} keys)",
            report.key_to_frame_ms_p99,
            report.keys
        );
    }
    Ok(())
}

/// `sgim bench console` without the console.
#[cfg(not(feature = "tui"))]
pub(crate) fn bench_console(_: Option<&Path>, _: usize, _: bool) -> Result<()> {
    Err(anyhow::anyhow!(
        "this sgim was built without the console (the `tui` feature)"
    ))
}

/// `sgim report`: gathers the runs, writes the report and its figures, and prints where
/// and how each claim fares.
pub(crate) fn report(args: crate::cli::ReportArgs) -> Result<()> {
    let findings = match &args.findings {
        Some(path) => Findings::read(path)?,
        None => Findings::default(),
    };
    let report = ExperimentReport::build(&args.folders)?;
    for folder in &report.runs.unfinished {
        sgim::warning::warn(format_args!(
            "sgim: {}: left out, unfinished (no summary.json)",
            folder.display()
        ));
    }
    let files = report.write(&args.out, &findings)?;
    let runs: usize = report.runs.arms.iter().map(|a| a.runs.len()).sum();
    say!(
        "{runs} runs in {} arms; {} files in {}",
        report.runs.arms.len(),
        files.len(),
        args.out.display()
    );
    for claim in &report.claims {
        say!("claim {}: {}", claim.number, claim.verdict);
    }
    Ok(())
}
