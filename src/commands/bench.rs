//! `sgim bench`: every benchmark, or one, as a table or JSON.

use crate::commands::load;
use anyhow::Result;
use std::path::Path;

use crate::cli::AllBenchArgs;
use crate::cli::BenchTarget;
use sgim::bench::{MAX_REPEATS, bench_learner_repeated, bench_save, bench_world};

/// Refuses sizes beyond what any benchmark needs before one starts (issue 21: work that
/// grows without bound): episodes beyond [`sgim::range::MAX_EPISODES`], primitives beyond
/// [`sgim::bench::world_bench::MAX_PRIMITIVES`].
fn check_sizes(episodes: Option<usize>, primitives: Option<usize>) -> Result<()> {
    if let Some(episodes) = episodes.filter(|&e| e > sgim::range::MAX_EPISODES) {
        anyhow::bail!(
            "--episodes {episodes}: a run may have at most {} episodes",
            sgim::range::MAX_EPISODES
        );
    }
    let most = sgim::bench::world_bench::MAX_PRIMITIVES;
    if let Some(primitives) = primitives.filter(|&p| p > most) {
        anyhow::bail!(
            "--primitives {primitives}: the world benchmark keeps every posture it visits, so it runs at most {most}"
        );
    }
    Ok(())
}

/// Refuses a `--repeat` of none or beyond [`MAX_REPEATS`].
fn check_repeats(repeat: usize) -> Result<()> {
    if !(1..=MAX_REPEATS).contains(&repeat) {
        anyhow::bail!("--repeat {repeat}: the learner benchmark runs 1 to {MAX_REPEATS} times");
    }
    Ok(())
}

/// `sgim bench [TARGET]`: every benchmark without a target, else that one.
pub(crate) fn bench(target: Option<BenchTarget>, all: AllBenchArgs) -> Result<()> {
    match &target {
        None => check_sizes(all.episodes, Some(all.primitives))?,
        Some(BenchTarget::Learner {
            episodes, repeat, ..
        }) => {
            check_sizes(*episodes, None)?;
            check_repeats(*repeat)?;
        }
        Some(BenchTarget::Console { episodes, .. }) => check_sizes(Some(*episodes), None)?,
        Some(BenchTarget::World { primitives, .. }) => check_sizes(None, Some(*primitives))?,
        Some(BenchTarget::Save { .. }) => {}
    }
    match target {
        None => bench_all(all),
        Some(BenchTarget::Save { save, json }) => {
            let report = bench_save(&save)?;
            if json {
                say!("{}", serde_json::to_string(&report)?);
            } else {
                say_raw!("{report}");
            }
            Ok(())
        }
        Some(BenchTarget::Learner {
            scenario,
            episodes,
            segment,
            repeat,
            json,
        }) => bench_learner_command(scenario.as_deref(), episodes, segment, repeat, json),
        Some(BenchTarget::Console {
            scenario,
            episodes,
            json,
        }) => bench_console(scenario.as_deref(), episodes, json),
        Some(BenchTarget::World {
            scenario,
            primitives,
            seed,
            json,
        }) => bench_world_command(scenario.as_deref(), primitives, seed, json),
    }
}

/// `sgim bench learner`.
fn bench_learner_command(
    scenario: Option<&Path>,
    episodes: Option<usize>,
    segment: usize,
    repeat: usize,
    json: bool,
) -> Result<()> {
    let scenario = super::load(scenario)?;
    let episodes = episodes.unwrap_or(scenario.episodes);
    let repeated = bench_learner_repeated(&scenario, episodes, segment, repeat)?;
    if json {
        say!("{}", serde_json::to_string(&repeated)?);
        return Ok(());
    }
    let report = &repeated.median;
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
    if repeated.runs_us_per_episode.len() > 1 {
        let runs: Vec<String> = repeated
            .runs_us_per_episode
            .iter()
            .map(|us| format!("{us:.2}"))
            .collect();
        say!(
            "runs                    {} us per episode (the median run above; least {:.2})",
            runs.join(" "),
            repeated.min_us_per_episode
        );
    }
    Ok(())
}

/// `sgim bench world`.
fn bench_world_command(
    scenario: Option<&Path>,
    primitives: usize,
    seed: u64,
    json: bool,
) -> Result<()> {
    let world = super::load(scenario)?.build_yumi_world()?;
    let report = bench_world(&world, primitives, seed);
    if json {
        say!("{}", serde_json::to_string(&report)?);
        return Ok(());
    }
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
    Ok(())
}

/// `sgim bench` without a target: every benchmark, each announced on standard error as it
/// starts (the whole takes minutes at the default sizes), then the table or the JSON.
fn bench_all(args: AllBenchArgs) -> Result<()> {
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
fn bench_console(scenario: Option<&Path>, episodes: usize, json: bool) -> Result<()> {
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
        if let (Some(without), Some(ratio)) = (
            report.console_without_operator_episodes_per_second,
            report.operator_pace_ratio,
        ) {
            say!("without the operator     {without:.0} episodes/s (with / without {ratio:.3})");
        }
        if let (Some(filed), Some(expired)) = (report.requests_filed, report.requests_expired) {
            say!(
                "requests filed / expired {filed} / {expired}, inbox mean {:.2}",
                report.inbox_mean.unwrap_or(0.0)
            );
        }
    }
    Ok(())
}

/// `sgim bench console` without the console.
#[cfg(not(feature = "tui"))]
fn bench_console(_: Option<&Path>, _: usize, _: bool) -> Result<()> {
    Err(anyhow::anyhow!(
        "this sgim was built without the console (the `tui` feature)"
    ))
}
