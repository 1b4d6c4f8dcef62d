//! Why a session cannot be built or continued.

use thiserror::Error;

use crate::eval::benchmark_error::BenchmarkError;
use crate::session::scenario_error::ScenarioError;
use crate::teacher::DemoFolderError;
use crate::teacher::embedded_demo_error::EmbeddedDemoError;

/// A session that cannot be set up.
#[derive(Debug, Error)]
pub enum SessionError {
    /// The scenario or its world.
    #[error(transparent)]
    Scenario(#[from] ScenarioError),
    /// The benchmark file.
    #[error(transparent)]
    Benchmark(#[from] BenchmarkError),
    /// The embedded demonstrations (a build defect).
    #[error("the embedded demonstrations cannot be read: {0}")]
    Demonstrations(EmbeddedDemoError),
    /// The demonstrations hold no set for a policy teacher the algorithm needs.
    #[error("the embedded demonstrations cannot be read: no set for {0}")]
    MissingDemoSet(String),
    /// The scenario's demonstration folder (`world.demos`) cannot be used.
    #[error("{file}: world.demos: {problem}")]
    DemoFolder {
        /// The scenario file.
        file: String,
        /// What is wrong with the folder or one of its files (not a `source`, so that a
        /// chain of errors prints it once).
        problem: DemoFolderError,
    },
    /// The algorithm needs policy-teacher demonstrations, the scenario names its own arm
    /// and no demonstration folder: the embedded sets were made for the embedded YuMi.
    #[error(
        "{file}: world.demos: {algorithm} needs policy-teacher demonstrations made for this scenario's arm (world.urdf {urdf}); generate them with `sgim demos --scenario {file} --out DIR` and set `demos: Some(\"DIR\")` in the scenario's world"
    )]
    DemosNeeded {
        /// The scenario file.
        file: String,
        /// The algorithm's name.
        algorithm: String,
        /// The scenario's URDF.
        urdf: String,
    },
    /// A file the session was just built from cannot be read again for its digest (it
    /// went in between).
    #[error("{file}: cannot read it again to record its digest in the save")]
    SourceDigest {
        /// The file.
        file: String,
        source: std::io::Error,
    },
}
