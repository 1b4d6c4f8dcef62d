//! Evaluation of a learner (SPEC 2.7): the benchmark points, the error of the memory on them
//! (by nearest reached outcome, or by re-executing the inverse model), and the sizes of the
//! policies the inverse model chooses.
//!
//! May import: `learner`, `teacher`, `world` and below. Never `session` or above: a
//! benchmark is judged by the learner's memory and the world, whoever runs it.

pub mod benchmark;
pub mod benchmark_csv;
pub mod benchmark_error;
pub mod evaluation;
pub mod policy_sizes;

pub use benchmark::{Benchmark, BenchmarkPoint};
pub use benchmark_error::BenchmarkError;
pub use evaluation::{Evaluation, UNREACHED_ERROR, evaluate_execution, evaluate_nearest};
pub use policy_sizes::{PolicySizeShare, policy_size_shares};
