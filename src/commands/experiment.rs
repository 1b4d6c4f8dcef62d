//! `sgim experiment` and `sgim report`.

use crate::cli::{ExperimentArgs, ExperimentEvalMode};
use anyhow::{Context, Result};
use sgim::experiment::{BranchRequest, ExperimentPlan, PlanRequest, run_experiment};
use sgim::report::{ExperimentReport, Findings};
use sgim::run::folder_lock::{FolderLock, LockKind};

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
        operators: if args.from.is_none() {
            args.operator.clone()
        } else {
            Vec::new()
        },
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
    // Held until the record is written: a second whole experiment in the folder (or a
    // whole one and a shard) is refused at once; shards share it.
    let kind = if args.shard.is_some() {
        LockKind::Shared
    } else {
        LockKind::Exclusive
    };
    let _lock = FolderLock::take(&args.out, kind, "this experiment")?;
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
