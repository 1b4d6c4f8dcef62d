//! The one error of the figures: whatever fails, the message names the figure's file.

use std::path::{Path, PathBuf};

/// Why a figure could not be made.
#[derive(Debug, thiserror::Error)]
pub enum FigureError {
    /// Plotters failed while laying out or drawing the figure.
    #[error("figure {}: drawing failed: {message}", path.display())]
    Draw {
        /// The figure's file.
        path: PathBuf,
        /// Plotters' error, as text.
        message: String,
    },
    /// The SVG could not be written to its file.
    #[error("figure {}: cannot write the file: {message}", path.display())]
    Write {
        /// The figure's file.
        path: PathBuf,
        /// The underlying error, as text.
        message: String,
    },
}

/// Turns any plotters error into a [`FigureError::Draw`] naming `path`.
pub(super) fn draw_err<E: std::fmt::Display>(path: &Path) -> impl Fn(E) -> FigureError + '_ {
    move |e| FigureError::Draw {
        path: path.to_path_buf(),
        message: e.to_string(),
    }
}

/// Turns an error met while writing the file into a [`FigureError::Write`] naming `path`.
pub(super) fn write_err<E: std::fmt::Display>(path: &Path) -> impl Fn(E) -> FigureError + '_ {
    move |e| FigureError::Write {
        path: path.to_path_buf(),
        message: e.to_string(),
    }
}
