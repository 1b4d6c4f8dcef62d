//! Generates the policy teachers' demonstration sets and writes them under `assets/demos/`
//! (or the folder given as the first argument), with seed 0 or the second argument.

use std::path::PathBuf;
use std::time::Instant;

use sgim::session::Scenario;
use sgim::teacher::demo_generation::{generate_demo_sets_reported, write_demo_sets};

fn main() -> anyhow::Result<()> {
    let mut args = std::env::args().skip(1);
    let folder = args
        .next()
        .map(PathBuf::from)
        .unwrap_or_else(|| PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("assets/demos"));
    let seed: u64 = args.next().map(|s| s.parse()).transpose()?.unwrap_or(0);
    let world = Scenario::embedded_default().build_yumi_world()?;
    let started = Instant::now();
    let (sets, report) = generate_demo_sets_reported(&world, seed);
    let elapsed = started.elapsed();
    write_demo_sets(&sets, &folder)?;
    for set in &sets {
        println!("{}: {} demos", set.teacher, set.demos.len());
    }
    let stats = |e: &[f64]| {
        let mean = e.iter().sum::<f64>() / e.len().max(1) as f64;
        let max = e.iter().cloned().fold(0.0, f64::max);
        (e.len(), mean, max)
    };
    println!("touches/places {:?}", stats(&report.touch_errors));
    println!("picks {:?}", stats(&report.pick_errors));
    println!("failed {}", report.failed.len());
    for f in report.failed.iter().take(40) {
        println!("  {} step {} best {:?} aim {:?}", f.teacher, f.step, f.best, f.aims[f.step.min(f.aims.len() - 1)].target);
    }
    println!("missing {:?}", report.missing);
    println!("evaluations {}", report.evaluations);
    println!("generated in {:.1} s, written to {}", elapsed.as_secs_f64(), folder.display());
    Ok(())
}
