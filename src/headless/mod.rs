//! Commands that run without the console and print to standard output.

pub mod check;

pub use check::{CheckReport, check};
