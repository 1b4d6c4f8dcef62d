//! The report's figures, like the paper's: Fig. 4 (global error over episodes per
//! algorithm, the teachers' line) and Fig. 5 (per space) in `error_figures.rs`, Fig. 6
//! (SGIM-PB's strategies per goal space, and its goal spaces over time) and Fig. 7
//! (policy sizes chosen by L per space) in `choice_figures.rs`; each a mean over seeds
//! with its spread. These files turn runs into series; `figures` draws them.

use std::path::Path;

use crate::figures::{BandPoint, BarValue, FigureError};
use crate::report::choice_figures::draw_choice_figures;
use crate::report::error_figures::draw_error_figures;
use crate::report::report_error::ReportError;
use crate::report::run_collection::RunCollection;
use crate::report::statistics::Spread;

/// A figure written, for the report's text.
#[derive(Clone, Debug, PartialEq)]
pub struct FigureFile {
    /// Its file name, in the report's folder.
    pub file: String,
    /// What it shows.
    pub caption: String,
}

/// Draws every figure the runs allow into `out`.
pub fn draw_figures(runs: &RunCollection, out: &Path) -> Result<Vec<FigureFile>, ReportError> {
    let mut files = Vec::new();
    for mode in runs.modes() {
        files.extend(draw_error_figures(runs, &mode, out)?);
    }
    // Strategies, goal spaces and policy sizes do not depend on the evaluation mode (it
    // does not touch the learner): the first mode's sgim-pb runs.
    if let Some(pb) = runs
        .modes()
        .iter()
        .find_map(|mode| runs.arm("sgim-pb", mode))
    {
        files.extend(draw_choice_figures(pb, out)?);
    }
    Ok(files)
}

/// A drawing error, as the report's.
pub(crate) fn drawn(result: Result<(), FigureError>) -> Result<(), ReportError> {
    result.map_err(|e| ReportError::Figure(e.to_string()))
}

/// Mean +- standard deviation (the band) of some seeds' values.
pub(crate) fn band_point(x: f64, values: &[f64]) -> Option<BandPoint> {
    let s = Spread::of(values)?;
    Some(BandPoint {
        x,
        mean: s.mean,
        low: s.mean - s.std,
        high: s.mean + s.std,
    })
}

/// Min..max (the whisker) of some seeds' values around their mean.
pub(crate) fn bar(values: &[f64]) -> BarValue {
    Spread::of(values).map_or(BarValue::single(0.0), |s| BarValue {
        mean: s.mean,
        low: s.min,
        high: s.max,
    })
}
