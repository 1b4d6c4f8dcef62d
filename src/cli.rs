//! The command line (clap): what `sgim` can be asked to do.

use std::path::PathBuf;

use clap::{Parser, Subcommand};

/// sgim: a simulated YuMi arm that learns to act on an interactive table from its own
/// curiosity and from teachers (SGIM-PB).
#[derive(Debug, Parser)]
#[command(name = "sgim", version, about, long_about = None)]
pub struct Cli {
    /// What to do; without a command, sgim checks the embedded default scenario.
    #[command(subcommand)]
    pub command: Option<Command>,
}

/// The subcommands.
#[derive(Debug, Subcommand)]
pub enum Command {
    /// Validate a scenario and print the world's facts and its table reachability.
    Check {
        /// Scenario file (RON); the embedded default when omitted.
        scenario: Option<PathBuf>,
    },
    /// Measure the speed of a part of sgim.
    Bench {
        /// What to measure.
        #[command(subcommand)]
        target: BenchTarget,
    },
}

/// What `sgim bench` measures.
#[derive(Debug, Subcommand)]
pub enum BenchTarget {
    /// Execute seeded random primitives from the start posture: primitives per second, the
    /// cost of a simulation step against bare forward kinematics, and what they did.
    World {
        /// Scenario file (RON); the embedded default when omitted.
        #[arg(long)]
        scenario: Option<PathBuf>,
        /// Number of random primitives.
        #[arg(long, default_value_t = 20_000)]
        primitives: usize,
        /// Seed of the random primitives.
        #[arg(long, default_value_t = 1)]
        seed: u64,
        /// Print one JSON object instead of text.
        #[arg(long)]
        json: bool,
    },
}
