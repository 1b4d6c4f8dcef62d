//! Benchmarks run by `sgim bench ...`: fixed seeded workloads whose figures go into
//! `docs/performance.md`.
//!
//! May import: every layer below it, the console included (its benchmark drives the real UI
//! loop on a test backend). Never `experiment` or `report`.

pub mod all_bench;
pub mod all_bench_error;
pub mod bench_figure;
#[cfg(feature = "tui")]
pub mod console_bench;
pub mod console_bench_error;
pub mod learner_bench;
pub mod save_bench;
pub mod world_bench;

pub use all_bench::{AllBenchReport, BenchSizes, bench_all};
pub use bench_figure::BenchFigure;
pub use learner_bench::{
    LearnerBenchReport, MAX_REPEATS, RepeatedLearnerBench, bench_learner, bench_learner_repeated,
};
pub use save_bench::{SaveBenchReport, bench_save};
pub use world_bench::{WorldBenchReport, bench_world};
