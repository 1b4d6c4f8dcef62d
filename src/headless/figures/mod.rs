//! The SVG figures of a headless run (SPEC section 5): evaluation error over episodes,
//! strategy choices per goal space, and policy sizes per space.
//!
//! This folder is the only place in the crate where `plotters` may be used: every other
//! module hands plain data to the functions here. Only the SVG backend is enabled, which
//! writes text as SVG `<text>` elements and needs no font files.
//!
//! No function here panics: each returns a [`FigureError`] naming the file. Empty inputs
//! still give a valid SVG with the title and a "no data" note.

mod axes;
mod common;
mod evaluation_figure;
mod figure_error;
mod policy_size_figure;
mod strategy_figure;
#[cfg(test)]
mod test_support;

pub use axes::{EVAL_Y_MAX, EVAL_Y_MIN};
pub use common::{FIGURE_HEIGHT, FIGURE_WIDTH, NO_DATA};
pub use evaluation_figure::{EVALUATION_TITLE, EvaluationRow, evaluation_figure};
pub use figure_error::FigureError;
pub use policy_size_figure::{POLICY_SIZE_TITLE, policy_size_figure};
pub use strategy_figure::{STRATEGY_TITLE, strategy_figure};
