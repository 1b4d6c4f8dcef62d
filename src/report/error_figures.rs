//! Figs. 4 and 5 of the report: the error over episodes, globally and per outcome space,
//! one band (mean +- std over seeds) per learner and the teachers' final error as a flat
//! reference line.

use std::collections::BTreeMap;
use std::path::Path;

use crate::figures::{Band, YAxis, band_figure, band_panels_figure};
use crate::report::figure_file::{FigureFile, band_point, drawn};
use crate::report::report_error::ReportError;
use crate::report::run_collection::{Arm, RunCollection};

/// An arm's error of `space` (`None`: global) over episodes, mean over the seeds that
/// evaluated at each episode.
fn error_band(arm: &Arm, space: Option<usize>) -> Band {
    let mut by_episode: BTreeMap<usize, Vec<f64>> = BTreeMap::new();
    for run in &arm.runs {
        for evaluation in &run.evaluations {
            let value = match space {
                None => Some(evaluation.global),
                Some(s) => evaluation.per_space.get(s).copied(),
            };
            if let Some(value) = value {
                by_episode
                    .entry(evaluation.episode)
                    .or_default()
                    .push(value);
            }
        }
    }
    Band::new(
        format!("{} ({} seeds)", arm.label, arm.runs.len()),
        by_episode
            .iter()
            .filter_map(|(episode, values)| band_point(*episode as f64, values))
            .collect(),
    )
}

/// The teachers' final error as a flat line over the learners' episodes.
fn reference_band(teachers: &Arm, space: Option<usize>, last: f64) -> Band {
    let values: Vec<f64> = teachers
        .runs
        .iter()
        .filter_map(|run| {
            let evaluation = run.evaluations.last()?;
            match space {
                None => Some(evaluation.global),
                Some(s) => evaluation.per_space.get(s).copied(),
            }
        })
        .collect();
    Band::reference(
        "teachers (reference)",
        [0.0, last]
            .iter()
            .filter_map(|x| band_point(*x, &values))
            .collect(),
    )
}

/// Figs. 4 and 5 for the arms evaluated in `mode` (none without a learner).
pub fn draw_error_figures(
    runs: &RunCollection,
    mode: &str,
    out: &Path,
) -> Result<Vec<FigureFile>, ReportError> {
    let (teachers, learners): (Vec<&Arm>, Vec<&Arm>) = runs
        .arms
        .iter()
        .filter(|a| a.mode == mode)
        .partition(|a| a.algorithm == "teachers");
    if learners.is_empty() {
        return Ok(Vec::new());
    }
    let last = learners
        .iter()
        .flat_map(|a| a.runs.iter())
        .filter_map(|r| r.evaluations.last())
        .map(|e| e.episode as f64)
        .fold(0.0, f64::max);
    let with_reference = |space: Option<usize>| -> Vec<Band> {
        let mut bands: Vec<Band> = learners.iter().map(|a| error_band(a, space)).collect();
        bands.extend(teachers.iter().map(|t| reference_band(t, space, last)));
        bands
    };
    let global = format!("fig4_global_{mode}.svg");
    drawn(band_figure(
        &out.join(&global),
        &format!("Fig. 4: global error, {mode} evaluation"),
        "episodes",
        "global error (mean +- std over seeds)",
        YAxis::LogError,
        &with_reference(None),
    ))?;
    let spaces = learners
        .iter()
        .flat_map(|a| a.runs.first())
        .map(|r| r.spaces.clone())
        .max_by_key(Vec::len)
        .unwrap_or_default();
    let panels: Vec<(String, Vec<Band>)> = spaces
        .iter()
        .enumerate()
        .map(|(s, name)| (name.clone(), with_reference(Some(s))))
        .collect();
    let per_space = format!("fig5_spaces_{mode}.svg");
    drawn(band_panels_figure(
        &out.join(&per_space),
        &format!("Fig. 5: error per outcome space, {mode} evaluation (mean +- std over seeds)"),
        "episodes",
        "error",
        YAxis::LogError,
        &panels,
    ))?;
    Ok(vec![
        FigureFile {
            file: global,
            caption: format!("Fig. 4, {mode}: global error over episodes"),
        },
        FigureFile {
            file: per_space,
            caption: format!("Fig. 5, {mode}: error per outcome space"),
        },
    ])
}
