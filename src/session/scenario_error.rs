//! Why a scenario is refused, always naming the file and, where it can, the line and
//! column.

use thiserror::Error;

use crate::world::urdf_error::UrdfError;
use crate::world::world_error::WorldError;

impl ScenarioError {
    /// Reads a RON file's text, naming it if it cannot: `(file name, text)`.
    pub fn read(path: &std::path::Path) -> Result<(String, String), Self> {
        let file = path.display().to_string();
        match crate::input_file::read_text(path, crate::input_file::MAX_TEXT_BYTES) {
            Ok(text) => Ok((file, text)),
            Err(source) => Err(Self::Read { file, source }),
        }
    }

    /// A RON reader's error in `file`, with its position.
    pub fn parse(file: &str, error: ron::error::SpannedError) -> Self {
        Self::Parse {
            file: file.to_string(),
            line: error.span.start.line,
            column: error.span.start.col,
            message: error.code.to_string(),
        }
    }
}

/// A scenario that cannot be used.
#[derive(Debug, Error)]
pub enum ScenarioError {
    /// The file could not be read.
    #[error("{file}: cannot read the scenario: {source}")]
    Read {
        file: String,
        source: std::io::Error,
    },
    /// RON syntax, an unknown field, or an out-of-range value.
    #[error("{file}:{line}:{column}: {message}")]
    Parse {
        file: String,
        /// 1-based line.
        line: usize,
        /// 1-based column.
        column: usize,
        /// The reader's message.
        message: String,
    },
    /// Values that are each in range but do not fit together.
    #[error("{file}{position}: {field}: {message}", position = position.map(|(l, c)| format!(":{l}:{c}")).unwrap_or_default())]
    Invalid {
        file: String,
        /// Line and column of the field, when it is written in the file.
        position: Option<(usize, usize)>,
        /// Dotted path of the field.
        field: String,
        /// What is wrong.
        message: String,
    },
    /// The scenario's URDF cannot be used (the URDF error names the URDF file).
    #[error("{file}: world.urdf: {source}")]
    Urdf {
        /// The scenario file.
        file: String,
        /// What is wrong with the URDF (boxed: its messages carry several paths).
        source: Box<UrdfError>,
    },
    /// The arm, the start posture and the obstacles do not make a usable world.
    #[error("{file}: world.{source}")]
    World {
        /// The scenario file.
        file: String,
        /// What is wrong.
        source: WorldError,
    },
    /// The scenario's benchmark file cannot be used (its error names the file and line).
    #[error("{file}: evaluation.benchmark: {source}")]
    Benchmark {
        /// The scenario file.
        file: String,
        /// What is wrong with the benchmark.
        source: Box<crate::eval::benchmark_error::BenchmarkError>,
    },
}
