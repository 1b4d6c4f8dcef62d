//! `sgim demos`: the policy teachers' demonstration sets generated and measured.

use crate::commands::load;
use anyhow::Result;
use sgim::session::Scenario;
use sgim::session::WorldSettings;
use sgim::teacher::demo_generation::{
    MIMICRY_MARGIN, generate_demo_sets_reported, write_demo_sets,
};
use sgim::teacher::generation_budget::GenerationBudget;
use std::path::{Path, PathBuf};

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
