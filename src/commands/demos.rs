//! `sgim demos`: the policy teachers' demonstration sets generated and measured.

use crate::commands::load;
use anyhow::Result;
use sgim::session::Scenario;
use sgim::session::WorldSettings;
use sgim::teacher::DemoSet;
use sgim::teacher::demo_generation::{
    MIMICRY_MARGIN, generate_demo_sets_reported, write_demo_sets,
};
use sgim::teacher::generation_budget::GenerationBudget;
use sgim::teacher::generation_report::GenerationReport;
use sgim::teacher::mimicry_measure::{
    MIMICRY_FLOOR, MIMICRY_REPETITIONS, TeacherMimicry, measure_mimicry,
};
use std::path::{Path, PathBuf};

/// How `sgim demos` works: the budget, and whether sets below the mimicry floor are
/// written anyway.
#[derive(Clone, Copy, Debug)]
pub(crate) struct DemosMode {
    pub(crate) quick: bool,
    pub(crate) accept_below: bool,
}

/// `sgim demos`: generates the four demonstration sets for the scenario's arm (the
/// embedded YuMi without one) at the scenario's mimicry noise, measures each teacher's
/// share over [`MIMICRY_REPETITIONS`] noisy repetitions of every demonstration, and writes
/// them when every teacher reaches [`MIMICRY_FLOOR`] (or when told to anyway).
pub(crate) fn demos(
    scenario: Option<&Path>,
    out: Option<PathBuf>,
    seed: u64,
    mode: DemosMode,
) -> Result<()> {
    let loaded = load(scenario)?;
    let world = loaded.build_yumi_world()?;
    let out = demos_folder(scenario, &loaded, out)?;
    let noise = loaded.learner.mimicry_noise;
    let budget = if mode.quick {
        GenerationBudget::quick()
    } else {
        GenerationBudget::full()
    }
    .at_noise(noise);
    let started = std::time::Instant::now();
    let (sets, report) = generate_demo_sets_reported(&world, seed, &budget);
    let threads = std::thread::available_parallelism().map_or(1, usize::from);
    // Other draws than the selection's: the share reported is not the one selected on.
    let measured = measure_mimicry(
        &world,
        &sets,
        noise,
        MIMICRY_REPETITIONS,
        (seed ^ MEASURE_TAG, threads),
    );
    let seconds = started.elapsed().as_secs_f64();
    let out = out.as_path();
    say_generation(&sets, &report, &measured, noise);
    if let Some(empty) = sets.iter().find(|s| s.demos.is_empty()) {
        anyhow::bail!(
            "{}: {} has no demonstration (nothing written): the arm cannot make its touches on this table; try `sgim check --place-table`",
            out.display(),
            empty.teacher
        );
    }
    check_floor(&measured, noise, mode.accept_below, out)?;
    write_demo_sets(&sets, out)
        .map_err(|e| anyhow::anyhow!("{}: cannot write the demonstrations: {e}", out.display()))?;
    say!(
        "scenario {}, seed {seed}{}, {seconds:.1} s, written to {}",
        loaded.source,
        if mode.quick { ", quick budget" } else { "" },
        out.display()
    );
    Ok(())
}

/// Prints what the generation made: the sets' sizes, the touches' accuracy and each
/// teacher's measured mimicry share.
fn say_generation(
    sets: &[DemoSet],
    report: &GenerationReport,
    measured: &[TeacherMimicry],
    noise: f64,
) {
    for set in sets {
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
    for ((teacher, _, below), share) in report.mimicry.iter().zip(measured) {
        say!(
            "{teacher}: {} noisy repetitions of each demonstration (mimicry, N(0, {noise}^2)) reach its spaces {:.1}% of the time (weakest demonstration {:.1}%; {below} kept below the {:.0}% selection margin)",
            share.repetitions,
            share.share * 100.0,
            share.weakest * 100.0,
            MIMICRY_MARGIN * 100.0
        );
    }
    for (teacher, short) in &report.missing {
        say!("warning: {teacher} is {short} demonstrations short");
    }
}

/// Refuses sets with a teacher below [`MIMICRY_FLOOR`] (naming them), unless
/// `accept_below`, which writes them with a warning.
fn check_floor(
    measured: &[TeacherMimicry],
    noise: f64,
    accept_below: bool,
    out: &Path,
) -> Result<()> {
    let below: Vec<String> = measured
        .iter()
        .filter(|t| !t.enough())
        .map(|t| format!("{} ({:.1}%)", t.teacher, t.share * 100.0))
        .collect();
    if !below.is_empty() && !accept_below {
        anyhow::bail!(
            "{}: not written: at mimicry noise {noise}, {} reach their spaces in less than {:.0}% of repetitions (SPEC 2.4); lower `learner.mimicry_noise`, try another --seed, or give --accept-below to write them anyway",
            out.display(),
            below.join(", "),
            MIMICRY_FLOOR * 100.0
        );
    }
    if !below.is_empty() {
        sgim::warning::warn(format_args!(
            "sgim: written below the {:.0}% floor (--accept-below): {}",
            MIMICRY_FLOOR * 100.0,
            below.join(", ")
        ));
    }
    Ok(())
}

/// Keeps the measurement's noise draws apart from the generation's (same seed).
const MEASURE_TAG: u64 = 0x6d69_6d69_6372_7900;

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
