//! The SVG figures of a headless run (SPEC section 5): evaluation error over episodes,
//! strategy choices per goal space, and policy sizes per space; and those of the
//! experiment report, drawn as mean and spread over seeds (the paper's Fig. 4 to 7):
//! band charts alone or in panels, and grouped bars with whiskers.
//!
//! This folder is the only place in the crate where `plotters` may be used: every other
//! module hands plain data to the functions here. Only the SVG backend is enabled, which
//! writes text as SVG `<text>` elements and needs no font files.
//!
//! No function here panics: each returns a [`FigureError`] naming the file. Empty inputs
//! still give a valid SVG with the title and a "no data" note.
//!
//! May import: nothing of the crate (a leaf: it takes plain numbers and names). Used by
//! `run` (a run's figures) and `report` (the experiment's).

mod axes;
mod band;
mod band_chart;
mod band_figure;
mod common;
mod evaluation_figure;
mod figure_error;
mod grouped_bar_figure;
mod policy_size_figure;
mod series_colours;
mod strategy_figure;
#[cfg(test)]
mod test_support;

pub use axes::{EVAL_Y_MAX, EVAL_Y_MIN};
pub use band::{Band, BandPoint, BandStyle, YAxis};
pub use band_figure::{PANELS_HEIGHT, PANELS_WIDTH, band_figure, band_panels_figure};
pub use common::{FIGURE_HEIGHT, FIGURE_WIDTH, NO_DATA};
pub use evaluation_figure::{EVALUATION_TITLE, EvaluationRow, evaluation_figure};
pub use figure_error::FigureError;
pub use grouped_bar_figure::{BarValue, grouped_bar_figure};
pub use policy_size_figure::{POLICY_SIZE_TITLE, policy_size_figure};
pub use strategy_figure::{STRATEGY_TITLE, strategy_figure};
