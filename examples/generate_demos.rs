//! Generates the four policy teachers' demonstration sets (SPEC 2.4) and writes them as
//! RON files: `cargo run --release --example generate_demos [FOLDER] [SEED]`, by default
//! into `assets/demos/` with seed 0 (the committed sets).

use std::path::PathBuf;
use std::time::Instant;

use sgim::session::Scenario;
use sgim::teacher::demo_generation::{generate_demo_sets, write_demo_sets};

fn main() -> anyhow::Result<()> {
    let mut args = std::env::args().skip(1);
    let folder = args
        .next()
        .map(PathBuf::from)
        .unwrap_or_else(|| PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("assets/demos"));
    let seed: u64 = args.next().map(|s| s.parse()).transpose()?.unwrap_or(0);
    let world = Scenario::embedded_default().build_yumi_world()?;
    let started = Instant::now();
    let sets = generate_demo_sets(&world, seed);
    let elapsed = started.elapsed().as_secs_f64();
    write_demo_sets(&sets, &folder)?;
    for set in &sets {
        println!("{}: {} demonstrations", set.teacher, set.demos.len());
    }
    println!(
        "generated with seed {seed} in {elapsed:.1} s, written to {}",
        folder.display()
    );
    Ok(())
}
