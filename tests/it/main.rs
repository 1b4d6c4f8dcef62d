//! The integration tests, one binary (one link of the library instead of one per file):
//! each module drives the binary or the library the way a user does, in temporary
//! folders. `common` is the only place that runs the binary.
#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic)] // tests assert with them

mod appending_saves;
mod bounded_numbers;
mod branch;
mod broken_corpus;
mod broken_inputs;
mod broken_saves;
mod changed_world;
mod cli;
mod common;
mod console_terminal;
mod console_worker;
mod demos;
mod existing_runs;
mod experiment;
mod finite_outputs;
mod folder_locks;
mod fuzz_loaders;
mod inbox;
mod interest_on_competence;
mod invalid_saves;
mod layers;
mod mimicry;
mod own_arm;
mod own_files;
mod partial_benchmark;
mod relative_world_paths;
mod report_claims;
mod report_inputs;
mod run;
mod save_resume;
mod save_safety;
mod save_targets;
mod scenario_demos;
mod script_actions;
mod table_placement;
mod teachers_in_the_world;
mod teaching;
mod terminal;
mod ur5_example;
mod work_bounds;
mod world_execution;
mod world_properties;
