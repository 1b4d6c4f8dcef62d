//! Benchmarks read from CSV files (SPEC 2.7), the only user of the `csv` crate for reading.
//!
//! A researcher may evaluate on points of their own choosing. The format is the one the
//! other outputs use: a header `space,x0,x1,...` with as many `x` columns as the largest
//! space needs, then one row per point: the space by name, then its coordinates in the
//! space's own units; rows of smaller spaces leave the extra columns empty (or omit them).
//! Every refusal names the file and the 1-based line, so a hand-written file can be fixed.

use std::path::Path;

use crate::eval::benchmark::{Benchmark, BenchmarkPoint};
use crate::eval::benchmark_error::BenchmarkError;
use crate::input_file::{MAX_TEXT_BYTES, open_regular};
use crate::math::Real;
use crate::space::OutcomeSpace;

/// Most points a benchmark file may hold: every evaluation visits each (nn) or samples
/// among them (exec), so its cost grows with them; ten times the built-in 18,800, where a
/// 64 MiB file could hold some three million (issue 21).
pub const MAX_BENCHMARK_POINTS: usize = 200_000;

impl Benchmark {
    /// Reads a benchmark of `spaces` from the CSV file at `path`. Fields are trimmed and
    /// blank lines skipped; every value must be a finite number inside its space's bounds.
    pub fn from_csv(
        path: impl AsRef<Path>,
        spaces: &[OutcomeSpace],
    ) -> Result<Self, BenchmarkError> {
        let path = path.as_ref();
        let file = path.display().to_string();
        let opened = open_regular(path, MAX_TEXT_BYTES).map_err(|source| BenchmarkError::Read {
            file: file.clone(),
            source,
        })?;
        let mut reader = csv::ReaderBuilder::new()
            .has_headers(false)
            .flexible(true)
            .trim(csv::Trim::All)
            .from_reader(std::io::BufReader::new(opened));
        let mut records = reader.records();
        let header = match records.next() {
            None => return Err(BenchmarkError::Empty { file }),
            Some(record) => record.map_err(|error| read_error(&file, error))?,
        };
        check_header(&file, &header)?;
        let mut points = Vec::new();
        for record in records {
            let record = record.map_err(|error| read_error(&file, error))?;
            let line = record.position().map_or(0, |position| position.line());
            if points.len() == MAX_BENCHMARK_POINTS {
                return Err(BenchmarkError::TooManyPoints {
                    file,
                    line,
                    limit: MAX_BENCHMARK_POINTS,
                });
            }
            points.push(parse_row(&file, line, &record, spaces)?);
        }
        if points.is_empty() {
            return Err(BenchmarkError::NoRows { file });
        }
        Ok(Self { points })
    }
}

/// The name of value column `index`.
fn column_name(index: usize) -> String {
    format!("x{index}")
}

/// Turns a reader error into the benchmark error that names the file and the line.
fn read_error(file: &str, error: csv::Error) -> BenchmarkError {
    let line = error.position().map_or(1, |position| position.line());
    let message = error.to_string();
    match error.into_kind() {
        csv::ErrorKind::Io(source) => BenchmarkError::Read {
            file: file.to_string(),
            source,
        },
        _ => BenchmarkError::Csv {
            file: file.to_string(),
            line,
            message,
        },
    }
}

/// The header must be `space` then `x0`, `x1`, ... in order.
fn check_header(file: &str, header: &csv::StringRecord) -> Result<(), BenchmarkError> {
    let refuse = |message: String| BenchmarkError::Header {
        file: file.to_string(),
        message,
    };
    match header.get(0) {
        Some("space") => {}
        first => {
            return Err(refuse(format!(
                "the first column is `{}`, not `space`",
                first.unwrap_or_default()
            )));
        }
    }
    for (index, name) in header.iter().skip(1).enumerate() {
        if name != column_name(index) {
            return Err(refuse(format!(
                "column {} is `{name}` where `{}` was expected",
                index + 2,
                column_name(index)
            )));
        }
    }
    Ok(())
}

/// One row: a known space, as many numbers as it has dimensions, inside its bounds.
fn parse_row(
    file: &str,
    line: u64,
    record: &csv::StringRecord,
    spaces: &[OutcomeSpace],
) -> Result<BenchmarkPoint, BenchmarkError> {
    let name = record.get(0).unwrap_or_default();
    let Some(index) = spaces.iter().position(|space| space.name == name) else {
        let known: Vec<&str> = spaces.iter().map(|space| space.name.as_str()).collect();
        return Err(BenchmarkError::UnknownSpace {
            file: file.to_string(),
            line,
            name: name.to_string(),
            known: known.join(", "),
        });
    };
    let space = &spaces[index];
    let mut fields: Vec<&str> = record.iter().skip(1).collect();
    while fields.last().is_some_and(|field| field.is_empty()) {
        fields.pop();
    }
    if fields.len() != space.dims() {
        return Err(BenchmarkError::WrongArity {
            file: file.to_string(),
            line,
            space: space.name.clone(),
            expected: space.dims(),
            found: fields.len(),
        });
    }
    let mut point = Vec::with_capacity(fields.len());
    for (dim, field) in fields.iter().enumerate() {
        let value = match field.parse::<Real>() {
            Ok(value) if value.is_finite() => value,
            _ => {
                return Err(BenchmarkError::NotANumber {
                    file: file.to_string(),
                    line,
                    column: column_name(dim),
                    value: field.to_string(),
                });
            }
        };
        let (lower, upper) = (space.lower[dim], space.upper[dim]);
        if !(lower <= value && value <= upper) {
            return Err(BenchmarkError::OutOfBounds {
                file: file.to_string(),
                line,
                space: space.name.clone(),
                column: column_name(dim),
                value,
                lower,
                upper,
            });
        }
        point.push(value);
    }
    Ok(BenchmarkPoint {
        space: index,
        point,
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::world::table::Table;
    use crate::world::yumi_world::yumi_spaces;

    /// Reads a fixture of `tests/fixtures/benchmarks/` against the YuMi spaces.
    fn read(name: &str) -> Result<Benchmark, BenchmarkError> {
        let path = Path::new(env!("CARGO_MANIFEST_DIR"))
            .join("tests/fixtures/benchmarks")
            .join(name);
        Benchmark::from_csv(path, &yumi_spaces(&Table::default()))
    }

    /// The message of a refused fixture, checked to name the file and the line.
    fn refusal(name: &str, line: u64) -> String {
        let message = read(name).unwrap_err().to_string();
        let position = format!("{name}:{line}: ");
        assert!(
            message.contains(&position),
            "{message:?} lacks {position:?}"
        );
        message
    }

    #[test]
    fn good_file_is_read_in_own_units() {
        let benchmark = read("good.csv").unwrap();
        let expected = vec![
            (0, vec![0.1, -0.05]),
            (1, vec![-0.2, 0.15]),
            (2, vec![0.0, 0.0]),
            (3, vec![0.1, 0.1, -0.1, -0.1]),
            (4, vec![0.5, -0.5, 0.05]),
            (4, vec![-1.0, 1.0, 1.0]),
        ];
        let found: Vec<(usize, Vec<Real>)> = benchmark
            .points
            .iter()
            .map(|p| (p.space, p.point.clone()))
            .collect();
        assert_eq!(found, expected);
        assert_eq!(benchmark.counts_per_space(5), vec![1, 1, 1, 1, 2]);
    }

    #[test]
    fn unknown_space_is_refused_with_the_known_names() {
        let message = refusal("unknown_space.csv", 3);
        assert!(message.contains("unknown space `omega7`"), "{message}");
        assert!(
            message.contains("omega0, omega1, omega2, omega3, omega4"),
            "{message}"
        );
    }

    #[test]
    fn wrong_arity_is_refused() {
        let message = refusal("wrong_arity.csv", 2);
        assert!(
            message.contains("space omega3 takes 4 values, this row has 3"),
            "{message}"
        );
    }

    #[test]
    fn not_a_number_is_refused() {
        let message = refusal("not_a_number.csv", 4);
        assert!(
            message.contains("column x1: `abc` is not a number"),
            "{message}"
        );
    }

    #[test]
    fn out_of_bounds_is_refused() {
        let message = refusal("out_of_bounds.csv", 3);
        assert!(
            message.contains(
                "column x2: 1.5 is outside space omega4, whose bounds there are [0.05, 1]"
            ),
            "{message}"
        );
    }

    #[test]
    fn empty_file_is_refused() {
        let message = refusal("empty.csv", 1);
        assert!(message.contains("the file is empty"), "{message}");
    }

    #[test]
    fn missing_header_no_rows_and_missing_file_are_refused() {
        let dir = tempfile::tempdir().unwrap();
        let spaces = yumi_spaces(&Table::default());
        let write = |name: &str, text: &str| {
            let path = dir.path().join(name);
            std::fs::write(&path, text).unwrap();
            path
        };
        let no_header = write("no_header.csv", "omega0,0.1,0.1\n");
        let message = Benchmark::from_csv(&no_header, &spaces)
            .unwrap_err()
            .to_string();
        assert!(
            message.contains("no_header.csv:1: the first column is `omega0`"),
            "{message}"
        );
        let bad_column = write("bad_column.csv", "space,x0,y1\nomega0,0.1,0.1\n");
        let message = Benchmark::from_csv(&bad_column, &spaces)
            .unwrap_err()
            .to_string();
        assert!(
            message.contains("bad_column.csv:1: column 3 is `y1`"),
            "{message}"
        );
        let header_only = write("header_only.csv", "space,x0,x1\n");
        let message = Benchmark::from_csv(&header_only, &spaces)
            .unwrap_err()
            .to_string();
        assert!(message.contains("header_only.csv:2: the header is followed by no point"));
        let missing = dir.path().join("missing.csv");
        let error = Benchmark::from_csv(&missing, &spaces).unwrap_err();
        assert!(matches!(error, BenchmarkError::Read { .. }));
        assert!(
            error
                .to_string()
                .contains("missing.csv: cannot read the benchmark")
        );
    }

    #[test]
    fn nan_and_infinity_are_not_numbers() {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("nan.csv");
        std::fs::write(&path, "space,x0,x1\nomega0,NaN,0.0\n").unwrap();
        let error = Benchmark::from_csv(&path, &yumi_spaces(&Table::default())).unwrap_err();
        assert!(
            matches!(error, BenchmarkError::NotANumber { line: 2, .. }),
            "{error}"
        );
        std::fs::write(&path, "space,x0,x1\nomega0,0.0,inf\n").unwrap();
        let error = Benchmark::from_csv(&path, &yumi_spaces(&Table::default())).unwrap_err();
        assert!(
            matches!(error, BenchmarkError::NotANumber { line: 2, .. }),
            "{error}"
        );
    }

    #[test]
    fn a_benchmark_beyond_the_points_bound_is_refused_at_the_first_point_beyond() {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("many.csv");
        let mut text = String::from("space,x0,x1\n");
        text.push_str(&"omega0,0.0,0.0\n".repeat(MAX_BENCHMARK_POINTS));
        std::fs::write(&path, &text).unwrap();
        let spaces = yumi_spaces(&Table::default());
        assert_eq!(
            Benchmark::from_csv(&path, &spaces).unwrap().len(),
            MAX_BENCHMARK_POINTS
        );
        text.push_str("omega0,0.0,0.0\n");
        std::fs::write(&path, &text).unwrap();
        let message = Benchmark::from_csv(&path, &spaces).unwrap_err().to_string();
        assert!(
            message.contains("many.csv:200002: more than 200000 points"),
            "{message}"
        );
    }
}
