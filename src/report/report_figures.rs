//! The report's figures, like the paper's: Fig. 4 (global error over episodes per
//! algorithm, the teachers' line), Fig. 5 (per space), Fig. 6 (SGIM-PB's strategies per
//! goal space, and its goal spaces over time), Fig. 7 (policy sizes chosen by L per
//! space); each a mean over seeds with its spread. This file turns runs into series;
//! `headless::figures` draws them.

use std::collections::BTreeMap;
use std::path::Path;

use crate::headless::figures::{
    Band, BandPoint, BandStyle, BarValue, YAxis, band_figure, band_panels_figure,
    grouped_bar_figure,
};
use crate::report::report_error::ReportError;
use crate::report::run_collection::{Arm, RunCollection};
use crate::report::run_record::GOAL_WINDOW;
use crate::report::statistics::Spread;

/// A figure written, for the report's text.
#[derive(Clone, Debug, PartialEq)]
pub struct FigureFile {
    /// Its file name, in the report's folder.
    pub file: String,
    /// What it shows.
    pub caption: String,
}

/// Mean +- standard deviation (the band) of some seeds' values.
fn point(x: f64, values: &[f64]) -> Option<BandPoint> {
    let s = Spread::of(values)?;
    Some(BandPoint {
        x,
        mean: s.mean,
        low: s.mean - s.std,
        high: s.mean + s.std,
    })
}

/// Min..max (the whisker) of some seeds' values around their mean.
fn bar(values: &[f64]) -> BarValue {
    Spread::of(values).map_or(
        BarValue {
            mean: 0.0,
            low: 0.0,
            high: 0.0,
        },
        |s| BarValue {
            mean: s.mean,
            low: s.min,
            high: s.max,
        },
    )
}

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
    Band {
        label: format!("{} ({} seeds)", arm.label, arm.runs.len()),
        points: by_episode
            .iter()
            .filter_map(|(episode, values)| point(*episode as f64, values))
            .collect(),
        style: BandStyle::Normal,
    }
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
    Band {
        label: "teachers (reference)".to_string(),
        points: [0.0, last]
            .iter()
            .filter_map(|x| point(*x, &values))
            .collect(),
        style: BandStyle::Reference,
    }
}

/// Draws every figure the runs allow into `out`.
pub fn draw_figures(runs: &RunCollection, out: &Path) -> Result<Vec<FigureFile>, ReportError> {
    let figure = |r: Result<(), crate::headless::figures::FigureError>| {
        r.map_err(|e| ReportError::Figure(e.to_string()))
    };
    let mut files = Vec::new();
    for mode in runs.modes() {
        let arms: Vec<&Arm> = runs.arms.iter().filter(|a| a.mode == mode).collect();
        let (teachers, learners): (Vec<&Arm>, Vec<&Arm>) =
            arms.iter().partition(|a| a.algorithm == "teachers");
        if learners.is_empty() {
            continue;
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
        let file = format!("fig4_global_{mode}.svg");
        figure(band_figure(
            &out.join(&file),
            &format!("Fig. 4: global error, {mode} evaluation"),
            "episodes",
            "global error (mean +- std over seeds)",
            YAxis::LogError,
            &with_reference(None),
        ))?;
        files.push(FigureFile {
            file,
            caption: format!("Fig. 4, {mode}: global error over episodes"),
        });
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
        let file = format!("fig5_spaces_{mode}.svg");
        figure(band_panels_figure(
            &out.join(&file),
            &format!("Fig. 5: error per outcome space, {mode} evaluation (mean +- std over seeds)"),
            "episodes",
            "error",
            YAxis::LogError,
            &panels,
        ))?;
        files.push(FigureFile {
            file,
            caption: format!("Fig. 5, {mode}: error per outcome space"),
        });
    }
    // Strategies, goal spaces and policy sizes do not depend on the evaluation mode (it
    // does not touch the learner): the first mode's sgim-pb runs.
    let Some(pb) = runs
        .modes()
        .iter()
        .find_map(|mode| runs.arm("sgim-pb", mode))
    else {
        return Ok(files);
    };
    let spaces = pb
        .runs
        .first()
        .map(|r| r.spaces.clone())
        .unwrap_or_default();
    let mut strategies: Vec<String> = Vec::new();
    for choice in pb.runs.iter().flat_map(|r| r.choices.iter()) {
        if !strategies.contains(&choice.strategy) {
            strategies.push(choice.strategy.clone());
        }
    }
    let values: Vec<Vec<BarValue>> = spaces
        .iter()
        .map(|space| {
            strategies
                .iter()
                .map(|strategy| {
                    let shares: Vec<f64> = pb
                        .runs
                        .iter()
                        .map(|run| {
                            let of_space: Vec<_> =
                                run.choices.iter().filter(|c| &c.space == space).collect();
                            let all: usize = of_space.iter().map(|c| c.uniform + c.interest).sum();
                            let this: usize = of_space
                                .iter()
                                .filter(|c| &c.strategy == strategy)
                                .map(|c| c.uniform + c.interest)
                                .sum();
                            this as f64 / all.max(1) as f64
                        })
                        .collect();
                    bar(&shares)
                })
                .collect()
        })
        .collect();
    let file = "fig6_strategies.svg".to_string();
    figure(grouped_bar_figure(
        &out.join(&file),
        &format!("Fig. 6: {}'s strategy per goal space", pb.label),
        &format!(
            "share of the space's episodes (mean, min-max over {} seeds)",
            pb.runs.len()
        ),
        &spaces,
        &strategies,
        &values,
    ))?;
    files.push(FigureFile {
        file,
        caption: "Fig. 6: SGIM-PB's strategies per goal space".to_string(),
    });
    let windows = pb
        .runs
        .iter()
        .filter_map(|r| r.episode_counts.as_ref())
        .map(|c| c.goals.len())
        .max()
        .unwrap_or(0);
    if windows > 0 {
        let bands: Vec<Band> = spaces
            .iter()
            .enumerate()
            .map(|(s, name)| Band {
                label: name.clone(),
                points: (0..windows)
                    .filter_map(|w| {
                        let shares: Vec<f64> = pb
                            .runs
                            .iter()
                            .filter_map(|r| r.episode_counts.as_ref()?.goals.get(w))
                            .map(|goals| {
                                goals[s] as f64 / goals.iter().sum::<usize>().max(1) as f64
                            })
                            .collect();
                        point(((w + 1) * GOAL_WINDOW) as f64, &shares)
                    })
                    .collect(),
                style: BandStyle::Normal,
            })
            .collect();
        let file = "fig6_goal_spaces.svg".to_string();
        figure(band_figure(
            &out.join(&file),
            &format!("Fig. 6: {}'s goal spaces over time", pb.label),
            "episodes",
            &format!("share of each {GOAL_WINDOW} episodes (mean +- std over seeds)"),
            YAxis::Share,
            &bands,
        ))?;
        files.push(FigureFile {
            file,
            caption: "Fig. 6: SGIM-PB's goal spaces over time".to_string(),
        });
    }
    let mut size_spaces: Vec<String> = Vec::new();
    let mut largest = 0;
    for ((space, size), _) in pb.runs.iter().flat_map(|r| r.policy_sizes.iter()) {
        if !size_spaces.contains(space) {
            size_spaces.push(space.clone());
        }
        largest = largest.max(*size);
    }
    size_spaces.sort_by_key(|s| spaces.iter().position(|n| n == s));
    let sizes: Vec<String> = (1..=largest).map(|s| format!("size {s}")).collect();
    let values: Vec<Vec<BarValue>> = size_spaces
        .iter()
        .map(|space| {
            (1..=largest)
                .map(|size| {
                    let shares: Vec<f64> = pb
                        .runs
                        .iter()
                        .map(|r| {
                            r.policy_sizes
                                .get(&(space.clone(), size))
                                .copied()
                                .unwrap_or(0.0)
                        })
                        .collect();
                    bar(&shares)
                })
                .collect()
        })
        .collect();
    let file = "fig7_policy_sizes.svg".to_string();
    figure(grouped_bar_figure(
        &out.join(&file),
        &format!("Fig. 7: policy sizes L chooses, {}", pb.label),
        &format!(
            "share of the space's benchmark points (mean, min-max over {} seeds)",
            pb.runs.len()
        ),
        &size_spaces,
        &sizes,
        &values,
    ))?;
    files.push(FigureFile {
        file,
        caption: "Fig. 7: policy sizes chosen by L per space".to_string(),
    });
    Ok(files)
}
