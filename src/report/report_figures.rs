//! The report's figures, like the paper's: Fig. 4 (global error over episodes per
//! algorithm, the teachers' line) and Fig. 5 (per space) in `error_figures.rs`, Fig. 6
//! (SGIM-PB's strategies per goal space, and its goal spaces over time) and Fig. 7
//! (policy sizes chosen by L per space) in `choice_figures.rs`; each a mean over seeds
//! with its spread. These files turn runs into series; `figures` draws them.

use std::path::Path;

use crate::report::choice_figures::draw_choice_figures;
use crate::report::error_figures::draw_error_figures;
use crate::report::figure_file::FigureFile;
use crate::report::report_error::ReportError;
use crate::report::run_collection::RunCollection;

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
