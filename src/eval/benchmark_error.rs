//! Why a benchmark cannot be built or read. A benchmark read from a file is refused with a
//! message that names the file and the 1-based line and says how to fix the problem, so a
//! researcher can repair a hand-written CSV without reading the code.

use thiserror::Error;

/// A benchmark that cannot be built (grid shapes that do not fit the spaces) or read (a
/// CSV file that is not a benchmark of these spaces).
#[derive(Debug, Error)]
pub enum BenchmarkError {
    /// Grid shapes given for a different number of spaces than the world has.
    #[error("{shapes} grid shapes given for {spaces} outcome spaces; give one shape per space")]
    ShapeCount {
        /// Number of outcome spaces.
        spaces: usize,
        /// Number of shapes given.
        shapes: usize,
    },
    /// A grid shape whose length is neither 0 nor the space's number of dimensions.
    #[error(
        "the grid for space {space} has {found} counts, but {space} has {dims} dimensions; \
         give one count per dimension, or none for no point"
    )]
    ShapeDims {
        /// Name of the space.
        space: String,
        /// Its dimensions.
        dims: usize,
        /// Counts given.
        found: usize,
    },
    /// The file could not be opened or read.
    #[error("{file}: cannot read the benchmark: {source}")]
    Read {
        file: String,
        source: std::io::Error,
    },
    /// The CSV reader refused the file (for example text that is not UTF-8).
    #[error("{file}:{line}: not a CSV benchmark: {message}")]
    Csv {
        file: String,
        /// 1-based line.
        line: u64,
        /// The reader's message.
        message: String,
    },
    /// The file holds nothing, not even a header.
    #[error("{file}:1: the file is empty; a benchmark starts with the header `space,x0,x1,...`")]
    Empty { file: String },
    /// The first line is not the header `space,x0,x1,...`.
    #[error("{file}:1: {message}; a benchmark starts with the header `space,x0,x1,...`")]
    Header {
        file: String,
        /// What is wrong with it.
        message: String,
    },
    /// A header and no point.
    #[error("{file}:2: the header is followed by no point; add one row per point")]
    NoRows { file: String },
    /// More points than a benchmark may have: every evaluation visits each one.
    #[error(
        "{file}:{line}: more than {limit} points; a benchmark may have at most {limit} (the built-in one has 18,800)"
    )]
    TooManyPoints {
        file: String,
        /// 1-based line of the first point beyond the bound.
        line: u64,
        /// [`crate::eval::benchmark_csv::MAX_BENCHMARK_POINTS`].
        limit: usize,
    },
    /// A row names a space the world does not have.
    #[error("{file}:{line}: unknown space `{name}`; the spaces are {known}")]
    UnknownSpace {
        file: String,
        /// 1-based line.
        line: u64,
        /// The name as written.
        name: String,
        /// The known names, comma separated.
        known: String,
    },
    /// A row with more or fewer values than its space has dimensions.
    #[error(
        "{file}:{line}: space {space} takes {expected} values, this row has {found}; \
         leave only the extra columns empty"
    )]
    WrongArity {
        file: String,
        /// 1-based line.
        line: u64,
        /// Name of the space.
        space: String,
        /// Dimensions of the space.
        expected: usize,
        /// Values found.
        found: usize,
    },
    /// A value that is not a finite number.
    #[error("{file}:{line}: column {column}: `{value}` is not a number")]
    NotANumber {
        file: String,
        /// 1-based line.
        line: u64,
        /// Name of the column (`x0`, `x1`, ...).
        column: String,
        /// The text as written.
        value: String,
    },
    /// A point outside its space's bounds.
    #[error(
        "{file}:{line}: column {column}: {value} is outside space {space}, \
         whose bounds there are [{lower}, {upper}]"
    )]
    OutOfBounds {
        file: String,
        /// 1-based line.
        line: u64,
        /// Name of the space.
        space: String,
        /// Name of the column (`x0`, `x1`, ...).
        column: String,
        value: f64,
        /// Lower bound of that dimension.
        lower: f64,
        /// Upper bound of that dimension.
        upper: f64,
    },
}
