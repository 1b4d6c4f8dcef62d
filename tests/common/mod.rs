//! Helpers shared by the integration tests.
#![allow(dead_code)]

pub mod mesh_fixtures;

use std::process::{Command, Output};

use sgim::math::Real;

/// Runs the `sgim` binary from the repository root.
pub fn sgim(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_sgim"))
        .args(args)
        .current_dir(env!("CARGO_MANIFEST_DIR"))
        .output()
        .expect("sgim runs")
}

/// Plain Euclidean distance.
pub fn distance(a: &[Real], b: &[Real]) -> Real {
    a.iter()
        .zip(b)
        .map(|(x, y)| (x - y).powi(2))
        .sum::<Real>()
        .sqrt()
}
