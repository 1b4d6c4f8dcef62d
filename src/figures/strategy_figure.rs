//! The strategy figure of a run: how many episodes chose each goal space and strategy.

use std::path::Path;

use plotters::prelude::*;

use super::axes::{GroupAxis, bar_span, group_label, whole_tick};
use super::common::{Mark, colour, draw_no_data, frame, name_of, render};
use super::figure_error::{FigureError, draw_err};

/// Title of [`strategy_figure`].
pub const STRATEGY_TITLE: &str = "Strategy choices per goal space";

/// Strategy choices per goal space: `counts[space][strategy]` episodes chose this goal
/// space and strategy; one group of bars per space, one bar (and legend entry) per
/// strategy. Rows or names missing on either side are filled with zeros or stand-in
/// names. All-zero counts give the "no data" figure.
pub fn strategy_figure(
    path: &Path,
    space_names: &[String],
    strategy_names: &[String],
    counts: &[Vec<usize>],
) -> Result<(), FigureError> {
    let n_spaces = counts.len().max(space_names.len());
    let n_strategies = counts
        .iter()
        .map(Vec::len)
        .max()
        .unwrap_or(0)
        .max(strategy_names.len());
    let count = |s: usize, k: usize| counts.get(s).and_then(|r| r.get(k)).copied().unwrap_or(0);
    let max = counts.iter().flatten().copied().max().unwrap_or(0);
    let labels: Vec<String> = (0..n_spaces)
        .map(|s| name_of(space_names, s, "space"))
        .collect();
    let entries: Vec<(String, Mark)> = (0..n_strategies)
        .map(|k| (name_of(strategy_names, k, "strategy"), Mark::Bar(colour(k))))
        .collect();

    render(path, |root| {
        if max == 0 {
            return draw_no_data(path, root, STRATEGY_TITLE, "spaces", space_names);
        }
        let plot = frame(path, root, STRATEGY_TITLE, &entries)?;
        let top = (max as f64 * 1.1).max(1.0);
        let mut chart = ChartBuilder::on(&plot)
            .margin(20)
            .x_label_area_size(50)
            .y_label_area_size(70)
            .build_cartesian_2d(GroupAxis { groups: n_spaces }, 0.0..top)
            .map_err(draw_err(path))?;
        chart
            .configure_mesh()
            .disable_x_mesh()
            .x_desc("goal space")
            .y_desc("episodes")
            .x_label_formatter(&|x| group_label(&labels, *x))
            .y_label_formatter(&|y| whole_tick(*y))
            .draw()
            .map_err(draw_err(path))?;
        for k in 0..n_strategies {
            let c = colour(k);
            let bars = (0..n_spaces).filter(|&s| count(s, k) > 0).map(|s| {
                let (x0, x1) = bar_span(s, k, n_strategies);
                Rectangle::new([(x0, 0.0), (x1, count(s, k) as f64)], c.filled())
            });
            chart.draw_series(bars).map_err(draw_err(path))?;
        }
        Ok(())
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::figures::NO_DATA;
    use crate::figures::test_support::{check_svg, missing_folder_error, names};

    #[test]
    fn figures_strategy_writes_svg() {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("strategies.svg");
        let spaces = names("omega", 5);
        let strategies = vec![
            "autonomous-policy".to_string(),
            "autonomous-procedure".into(),
            "mimic-policy".into(),
        ];
        let counts: Vec<Vec<usize>> = (0..5).map(|s| vec![s * 3, 7, (s + 1) % 2]).collect();
        strategy_figure(&path, &spaces, &strategies, &counts).unwrap();
        let text = check_svg(&path, STRATEGY_TITLE, &spaces);
        for s in &strategies {
            assert!(text.contains(s.as_str()));
        }
        assert!(!text.contains(NO_DATA));
    }

    #[test]
    fn figures_strategy_ragged_counts() {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("strategies.svg");
        let counts = vec![vec![1], vec![0, 2, 3], vec![]];
        strategy_figure(&path, &names("omega", 2), &names("s", 1), &counts).unwrap();
        check_svg(
            &path,
            STRATEGY_TITLE,
            &["omega0".into(), "space2".into(), "strategy2".into()],
        );
    }

    #[test]
    fn figures_strategy_empty() {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("strategies.svg");
        let spaces = names("omega", 5);
        let zeros = vec![vec![0; 3]; 5];
        strategy_figure(&path, &spaces, &names("s", 3), &zeros).unwrap();
        let text = check_svg(&path, STRATEGY_TITLE, &spaces);
        assert!(text.contains(NO_DATA));
        strategy_figure(&path, &[], &[], &[]).unwrap();
        check_svg(&path, STRATEGY_TITLE, &[]);
    }

    #[test]
    fn figures_strategy_missing_folder() {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("absent").join("strategies.svg");
        let counts = vec![vec![1, 2]];
        missing_folder_error(
            strategy_figure(&path, &names("omega", 1), &names("s", 2), &counts),
            &path,
        );
    }
}
