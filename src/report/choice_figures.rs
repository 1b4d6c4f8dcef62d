//! Figs. 6 and 7 of the report, from SGIM-PB's runs: its strategy per goal space and its
//! goal spaces over time (Fig. 6), and the policy sizes L chooses per space (Fig. 7).

use std::path::Path;

use crate::figures::{Band, BarValue, YAxis, band_figure, grouped_bar_figure};
use crate::report::figure_file::{FigureFile, band_point, bar, drawn};
use crate::report::report_error::ReportError;
use crate::report::run_collection::Arm;
use crate::report::run_record::{GOAL_WINDOW, RunRecord};

/// Per group, per category: the seeds' `share(run, group, category)`, as a bar.
fn bars(
    arm: &Arm,
    groups: &[String],
    categories: &[String],
    share: impl Fn(&RunRecord, &str, &str) -> f64,
) -> Vec<Vec<BarValue>> {
    groups
        .iter()
        .map(|group| {
            categories
                .iter()
                .map(|category| {
                    let shares: Vec<f64> =
                        arm.runs.iter().map(|r| share(r, group, category)).collect();
                    bar(&shares)
                })
                .collect()
        })
        .collect()
}

/// The share of a run's episodes aiming at `space` that used `strategy`.
fn strategy_share(run: &RunRecord, space: &str, strategy: &str) -> f64 {
    let of_space = run.choices.iter().filter(|c| c.space == space);
    let all: usize = of_space.clone().map(|c| c.uniform + c.interest).sum();
    let this: usize = of_space
        .filter(|c| c.strategy == strategy)
        .map(|c| c.uniform + c.interest)
        .sum();
    this as f64 / all.max(1) as f64
}

/// Figs. 6 and 7 for `pb`, an SGIM-PB arm.
pub fn draw_choice_figures(pb: &Arm, out: &Path) -> Result<Vec<FigureFile>, ReportError> {
    let seeds = pb.runs.len();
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
    let mut files = Vec::new();
    let file = "fig6_strategies.svg".to_string();
    drawn(grouped_bar_figure(
        &out.join(&file),
        &format!("Fig. 6: {}'s strategy per goal space", pb.label),
        &format!("share of the space's episodes (mean, min-max over {seeds} seeds)"),
        &spaces,
        &strategies,
        &bars(pb, &spaces, &strategies, strategy_share),
    ))?;
    files.push(FigureFile {
        file,
        caption: "Fig. 6: SGIM-PB's strategies per goal space".to_string(),
    });
    if let Some(file) = goal_spaces_figure(pb, &spaces, out)? {
        files.push(file);
    }
    let mut size_spaces: Vec<String> = Vec::new();
    let mut largest = 0;
    for (space, size) in pb.runs.iter().flat_map(|r| r.policy_sizes.keys()) {
        if !size_spaces.contains(space) {
            size_spaces.push(space.clone());
        }
        largest = largest.max(*size);
    }
    size_spaces.sort_by_key(|s| spaces.iter().position(|n| n == s));
    let sizes: Vec<String> = (1..=largest).map(|s| format!("size {s}")).collect();
    let file = "fig7_policy_sizes.svg".to_string();
    drawn(grouped_bar_figure(
        &out.join(&file),
        &format!("Fig. 7: policy sizes L chooses, {}", pb.label),
        &format!("share of the space's benchmark points (mean, min-max over {seeds} seeds)"),
        &size_spaces,
        &sizes,
        &bars(pb, &size_spaces, &sizes, |run, space, size| {
            let size = size.trim_start_matches("size ").parse().unwrap_or(0);
            run.policy_sizes
                .get(&(space.to_string(), size))
                .copied()
                .unwrap_or(0.0)
        }),
    ))?;
    files.push(FigureFile {
        file,
        caption: "Fig. 7: policy sizes chosen by L per space".to_string(),
    });
    Ok(files)
}

/// Fig. 6, right: the share of each window of episodes aiming at each space (only when
/// the runs kept `episodes.csv`).
fn goal_spaces_figure(
    pb: &Arm,
    spaces: &[String],
    out: &Path,
) -> Result<Option<FigureFile>, ReportError> {
    let windows = pb
        .runs
        .iter()
        .filter_map(|r| r.episode_counts.as_ref())
        .map(|c| c.goals.len())
        .max()
        .unwrap_or(0);
    if windows == 0 {
        return Ok(None);
    }
    let bands: Vec<Band> = spaces
        .iter()
        .enumerate()
        .map(|(s, name)| {
            let points = (0..windows)
                .filter_map(|w| {
                    let shares: Vec<f64> = pb
                        .runs
                        .iter()
                        .filter_map(|r| r.episode_counts.as_ref()?.goals.get(w))
                        .map(|goals| goals[s] as f64 / goals.iter().sum::<usize>().max(1) as f64)
                        .collect();
                    band_point(((w + 1) * GOAL_WINDOW) as f64, &shares)
                })
                .collect();
            Band::new(name.clone(), points)
        })
        .collect();
    let file = "fig6_goal_spaces.svg".to_string();
    drawn(band_figure(
        &out.join(&file),
        &format!("Fig. 6: {}'s goal spaces over time", pb.label),
        "episodes",
        &format!("share of each {GOAL_WINDOW} episodes (mean +- std over seeds)"),
        YAxis::Share,
        &bands,
    ))?;
    Ok(Some(FigureFile {
        file,
        caption: "Fig. 6: SGIM-PB's goal spaces over time".to_string(),
    }))
}
