//! Why a typed command line is refused; the message says what to type instead.

use thiserror::Error;

/// A command line that cannot be read.
#[derive(Clone, Debug, PartialEq, Eq, Error)]
pub enum CommandLineError {
    /// Nothing typed.
    #[error("type a command: inject, answer, decline, rule, save, load, budget, speed, quit")]
    Empty,
    /// An unknown command.
    #[error("no command `{0}`: inject, answer, decline, rule, save, load, budget, speed, quit")]
    Unknown(String),
    /// A word where something else was expected.
    #[error("{command}: {message}")]
    Bad {
        command: String,
        /// What is wrong.
        message: String,
    },
}
