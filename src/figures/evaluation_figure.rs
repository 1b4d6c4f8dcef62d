//! The evaluation figure of a run: the error of each space and the global error over
//! episodes, on a log axis.

use std::path::Path;

use plotters::prelude::*;

use super::axes::{EVAL_AXIS_MIN, EVAL_Y_MAX, clamp_error, log_tick};
use super::common::{Mark, colour, draw_no_data, frame, name_of, render};
use super::figure_error::{FigureError, draw_err};

/// Title of [`evaluation_figure`].
pub const EVALUATION_TITLE: &str = "Evaluation error over episodes";
/// Line width of a space's evaluation error.
const SPACE_LINE_WIDTH: u32 = 2;
/// Line width of the global evaluation error.
const GLOBAL_LINE_WIDTH: u32 = 4;

/// One evaluation: the global error and the error of each space, in `space_names` order.
#[derive(Debug, Clone, PartialEq)]
pub struct EvaluationRow {
    /// Episodes done when the evaluation ran.
    pub episode: usize,
    /// Mean normalised distance over every space's test goals.
    pub global: f64,
    /// Mean normalised distance of each space (5 where unreached).
    pub per_space: Vec<f64>,
}

/// Evaluation error over episodes: the global error (thick, black) and one line per
/// space, on a log axis from 0.001 to 10 (smaller values are clamped to 0.001, NaN points
/// are left out). Rows are drawn in episode order.
pub fn evaluation_figure(
    path: &Path,
    space_names: &[String],
    rows: &[EvaluationRow],
) -> Result<(), FigureError> {
    let mut rows: Vec<&EvaluationRow> = rows.iter().collect();
    rows.sort_by_key(|r| r.episode);
    let n_spaces = rows
        .iter()
        .map(|r| r.per_space.len())
        .max()
        .unwrap_or(0)
        .max(space_names.len());
    let global: Vec<(usize, f64)> = rows
        .iter()
        .filter_map(|r| clamp_error(r.global).map(|v| (r.episode, v)))
        .collect();
    let per_space: Vec<Vec<(usize, f64)>> = (0..n_spaces)
        .map(|s| {
            rows.iter()
                .filter_map(|r| {
                    let v = clamp_error(*r.per_space.get(s)?)?;
                    Some((r.episode, v))
                })
                .collect()
        })
        .collect();
    let has_data = !global.is_empty() || per_space.iter().any(|p| !p.is_empty());
    let mut entries: Vec<(String, Mark)> = (0..n_spaces)
        .map(|s| {
            let mark = Mark::Line(colour(s), SPACE_LINE_WIDTH);
            (name_of(space_names, s, "space"), mark)
        })
        .collect();
    entries.push(("global".to_string(), Mark::Line(BLACK, GLOBAL_LINE_WIDTH)));

    render(path, |root| {
        if !has_data {
            return draw_no_data(path, root, EVALUATION_TITLE, "spaces", space_names);
        }
        let plot = frame(path, root, EVALUATION_TITLE, &entries)?;
        let first = rows.first().map_or(0, |r| r.episode);
        let last = rows.last().map_or(0, |r| r.episode);
        let last = if last > first { last } else { first + 1 };
        let mut chart = ChartBuilder::on(&plot)
            .margin(20)
            .x_label_area_size(50)
            .y_label_area_size(70)
            .build_cartesian_2d(first..last, (EVAL_AXIS_MIN..EVAL_Y_MAX).log_scale())
            .map_err(draw_err(path))?;
        chart
            .configure_mesh()
            .x_desc("episode")
            .y_desc("error (mean normalised distance, log scale)")
            .y_label_formatter(&|v| log_tick(*v))
            .draw()
            .map_err(draw_err(path))?;
        for (s, points) in per_space.iter().enumerate() {
            let style = colour(s).stroke_width(SPACE_LINE_WIDTH);
            chart
                .draw_series(LineSeries::new(points.iter().copied(), style))
                .map_err(draw_err(path))?;
        }
        let style = BLACK.stroke_width(GLOBAL_LINE_WIDTH);
        chart
            .draw_series(LineSeries::new(global.iter().copied(), style))
            .map_err(draw_err(path))?;
        Ok(())
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::figures::NO_DATA;
    use crate::figures::test_support::{check_svg, missing_folder_error, names};

    fn eval_rows() -> Vec<EvaluationRow> {
        (0..6)
            .map(|i| EvaluationRow {
                episode: i * 100,
                global: 5.0 / (i as f64 + 1.0),
                per_space: vec![5.0, 0.5 / (i as f64 + 1.0), 1e-5, f64::NAN, 3.0],
            })
            .collect()
    }

    #[test]
    fn figures_evaluation_writes_svg() {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("eval.svg");
        let spaces = names("omega", 5);
        evaluation_figure(&path, &spaces, &eval_rows()).unwrap();
        let text = check_svg(&path, EVALUATION_TITLE, &spaces);
        assert!(text.contains("global"));
        assert!(!text.contains(NO_DATA));
    }

    #[test]
    fn figures_evaluation_single_row_and_short_names() {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("eval.svg");
        let rows = vec![EvaluationRow {
            episode: 0,
            global: 5.0,
            per_space: vec![5.0, 5.0],
        }];
        let spaces = names("hand", 1);
        evaluation_figure(&path, &spaces, &rows).unwrap();
        check_svg(&path, EVALUATION_TITLE, &["hand0".into(), "space1".into()]);
    }

    #[test]
    fn figures_evaluation_empty() {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("eval.svg");
        let spaces = names("omega", 5);
        evaluation_figure(&path, &spaces, &[]).unwrap();
        let text = check_svg(&path, EVALUATION_TITLE, &spaces);
        assert!(text.contains(NO_DATA));
        evaluation_figure(&path, &[], &[]).unwrap();
        check_svg(&path, EVALUATION_TITLE, &[]);
    }

    #[test]
    fn figures_evaluation_missing_folder() {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("absent").join("eval.svg");
        missing_folder_error(
            evaluation_figure(&path, &names("omega", 5), &eval_rows()),
            &path,
        );
    }
}
