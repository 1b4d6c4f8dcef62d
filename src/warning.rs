//! Warnings that never stop a run: on standard error, where a closed or full standard
//! error (`sgim run ... 2>&-`, a pipe whose reader left) loses the line, where `eprintln!`
//! would panic and kill the run before its save; or, while the console owns the terminal,
//! into its log file, so that nothing is written over the screen.

use std::fs::File;
use std::io::Write;
use std::sync::Mutex;

/// Where warnings go instead of standard error, while set.
static LOG_FILE: Mutex<Option<File>> = Mutex::new(None);

/// Sends warnings to `file` (the console's log) until [`log_to_stderr`].
pub fn log_to_file(file: File) {
    if let Ok(mut slot) = LOG_FILE.lock() {
        *slot = Some(file);
    }
}

/// Sends warnings to standard error again.
pub fn log_to_stderr() {
    if let Ok(mut slot) = LOG_FILE.lock() {
        *slot = None;
    }
}

/// Writes `line` and a newline to the log file while one is set, else to standard error,
/// dropping any write error.
pub fn warn(line: impl std::fmt::Display) {
    if let Ok(mut slot) = LOG_FILE.lock()
        && let Some(file) = slot.as_mut()
    {
        let _ = writeln!(file, "{line}");
        return;
    }
    let _ = writeln!(std::io::stderr(), "{line}");
}

/// An error and its causes, each said once: our typed errors already quote their source
/// in their own message, so a cause whose text is already there is not repeated.
pub fn error_chain(error: &(dyn std::error::Error + 'static)) -> String {
    let mut text = String::new();
    let mut cause = Some(error);
    while let Some(error) = cause {
        let part = error.to_string();
        if !text.contains(&part) {
            if !text.is_empty() {
                text.push_str(": ");
            }
            text.push_str(&part);
        }
        cause = error.source();
    }
    text
}
