//! Warnings on standard error that never stop a run: a closed or full standard error
//! (`sgim run ... 2>&-`, a pipe whose reader left) loses the line, where `eprintln!`
//! would panic and kill the run before its save.

use std::io::Write;

/// Writes `line` and a newline to standard error, dropping any write error.
pub fn warn(line: impl std::fmt::Display) {
    let _ = writeln!(std::io::stderr(), "{line}");
}
