//! Benchmarks run by `sgim bench ...`: fixed seeded workloads whose figures go into
//! `docs/performance.md`.

pub mod world_bench;

pub use world_bench::{WorldBenchReport, bench_world};
