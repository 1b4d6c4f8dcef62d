//! Grouped bars with whiskers for the experiment report (the paper's Fig. 6 and 7): for
//! each group one bar per category, its height the mean over seeds and its whisker the
//! spread.

use std::path::Path;

use plotters::prelude::*;

use super::axes::{GroupAxis, bar_span, group_label, short_tick};
use super::band::ordered_spread;
use super::common::{Mark, distinct_colour, draw_no_data, frame, name_of, render};
use super::figure_error::{FigureError, draw_err};

/// Colour of the whiskers.
const WHISKER: RGBColor = RGBColor(40, 40, 40);
/// Share of a bar's width that a whisker's caps span.
const CAP_SHARE: f64 = 0.3;

/// One bar: the mean over seeds (its height) and the spread (its whisker, e.g. mean ±
/// std or min..max). A single seed gives `low == high == mean` and no whisker.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct BarValue {
    /// The mean over seeds.
    pub mean: f64,
    /// The bottom of the whisker.
    pub low: f64,
    /// The top of the whisker.
    pub high: f64,
}

impl BarValue {
    /// A bar without spread (one seed).
    pub fn single(value: f64) -> Self {
        Self {
            mean: value,
            low: value,
            high: value,
        }
    }

    /// The bar ready to draw, or `None` when its mean is NaN or infinite: the spread is
    /// ordered and holds the mean, and nothing is below 0 (the bars stand on 0).
    fn placed(self) -> Option<BarValue> {
        if !self.mean.is_finite() {
            return None;
        }
        let (low, high) = ordered_spread(self.mean, self.low, self.high);
        Some(BarValue {
            mean: self.mean.max(0.0),
            low: low.max(0.0),
            high: high.max(0.0),
        })
    }
}

/// The top of the vertical axis for whiskers up to `highest`: shares get 0..1 or less in
/// steps of 0.1, anything larger (counts) a tenth more than the highest whisker.
fn axis_top(highest: f64) -> f64 {
    if highest <= 0.0 {
        1.0
    } else if highest <= 1.0 {
        ((highest * 1.05 * 10.0).ceil() / 10.0).clamp(0.1, 1.0)
    } else {
        highest * 1.1
    }
}

/// Grouped bars: for each group (e.g. goal space) one bar per category (e.g. strategy, or
/// policy size), `values[group][category]`, its height the mean and a whisker from low to
/// high. Fig. 6 is groups = goal spaces, categories = strategies; Fig. 7 is groups =
/// spaces, categories = policy sizes. Groups label the horizontal axis, categories the
/// legend right of the chart; names missing on either side get stand-ins (`group3`,
/// `category2`), missing values no bar. NaN or infinite means are left out, NaN or
/// infinite spread ends fall back to the mean, a reversed spread is swapped, negative
/// values are drawn at 0. The vertical axis runs from 0 to 1 (or less, for small shares;
/// more, when values are counts). No finite mean gives the "no data" figure.
pub fn grouped_bar_figure(
    path: &Path,
    title: &str,
    y_label: &str,
    groups: &[String],
    categories: &[String],
    values: &[Vec<BarValue>],
) -> Result<(), FigureError> {
    let n_groups = values.len().max(groups.len());
    let n_categories = values
        .iter()
        .map(Vec::len)
        .max()
        .unwrap_or(0)
        .max(categories.len());
    let placed: Vec<Vec<Option<BarValue>>> = values
        .iter()
        .map(|row| row.iter().map(|v| v.placed()).collect())
        .collect();
    let value = |g: usize, c: usize| placed.get(g).and_then(|row| row.get(c).copied()).flatten();
    let highest = placed
        .iter()
        .flatten()
        .flatten()
        .map(|v| v.high)
        .fold(None, |top: Option<f64>, h| {
            Some(top.map_or(h, |t| t.max(h)))
        });
    let group_names: Vec<String> = (0..n_groups).map(|g| name_of(groups, g, "group")).collect();
    let entries: Vec<(String, Mark)> = (0..n_categories)
        .map(|c| {
            (
                name_of(categories, c, "category"),
                Mark::Bar(distinct_colour(c, n_categories)),
            )
        })
        .collect();

    render(path, |root| {
        let Some(highest) = highest else {
            return draw_no_data(path, root, title, "groups", &group_names);
        };
        let plot = frame(path, root, title, &entries)?;
        let mut chart = ChartBuilder::on(&plot)
            .margin(20)
            .x_label_area_size(50)
            .y_label_area_size(70)
            .build_cartesian_2d(GroupAxis { groups: n_groups }, 0.0..axis_top(highest))
            .map_err(draw_err(path))?;
        chart
            .configure_mesh()
            .disable_x_mesh()
            .y_desc(y_label)
            .x_label_formatter(&|x| group_label(&group_names, *x))
            .y_label_formatter(&|y| short_tick(*y))
            .draw()
            .map_err(draw_err(path))?;
        for c in 0..n_categories {
            let fill = distinct_colour(c, n_categories).filled();
            let bars = (0..n_groups).filter_map(|g| {
                let v = value(g, c).filter(|v| v.mean > 0.0)?;
                let (x0, x1) = bar_span(g, c, n_categories);
                Some(Rectangle::new([(x0, 0.0), (x1, v.mean)], fill))
            });
            chart.draw_series(bars).map_err(draw_err(path))?;
        }
        // Whiskers after every bar, so that no neighbour's bar hides one.
        let whiskers = (0..n_groups).flat_map(|g| (0..n_categories).map(move |c| (g, c)));
        let whiskers = whiskers.filter_map(|(g, c)| {
            let v = value(g, c).filter(|v| v.high > v.low)?;
            let (x0, x1) = bar_span(g, c, n_categories);
            let (mid, half) = ((x0 + x1) / 2.0, (x1 - x0) * CAP_SHARE / 2.0);
            let stroke = WHISKER.stroke_width(1);
            Some([
                PathElement::new(vec![(mid, v.low), (mid, v.high)], stroke),
                PathElement::new(vec![(mid - half, v.low), (mid + half, v.low)], stroke),
                PathElement::new(vec![(mid - half, v.high), (mid + half, v.high)], stroke),
            ])
        });
        chart
            .draw_series(whiskers.flatten())
            .map_err(draw_err(path))?;
        Ok(())
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::figures::NO_DATA;
    use crate::figures::test_support::{check_svg, missing_folder_error, names};

    fn bar(mean: f64, low: f64, high: f64) -> BarValue {
        BarValue { mean, low, high }
    }

    #[test]
    fn figures_grouped_bar_writes_svg() {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("strategies.svg");
        let spaces = names("omega", 5);
        let strategies = vec![
            "autonomous-policy".to_string(),
            "autonomous-procedure".into(),
            "mimic ProceduralTeacher3".into(),
        ];
        let values: Vec<Vec<BarValue>> = (0..5)
            .map(|g| {
                let base = 0.02 * f64::from(g);
                vec![
                    bar(base + 0.05, base + 0.03, base + 0.07),
                    BarValue::single(base + 0.1),
                    bar(0.01, 0.0, 0.02),
                ]
            })
            .collect();
        let title = "Choices of strategy and goal space";
        grouped_bar_figure(
            &path,
            title,
            "share of episodes",
            &spaces,
            &strategies,
            &values,
        )
        .unwrap();
        let mut expected = spaces.clone();
        expected.extend(strategies);
        expected.push("share of episodes".into());
        let text = check_svg(&path, title, &expected);
        assert!(!text.contains(NO_DATA));
    }

    #[test]
    fn figures_grouped_bar_bad_values_and_ragged_rows() {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("sizes.svg");
        let values = vec![
            vec![bar(0.0, 0.0, 0.0), bar(-0.5, -1.0, 0.2), bar(0.6, 0.9, 0.3)],
            vec![bar(f64::NAN, 0.1, 0.2), bar(f64::INFINITY, 0.0, 1.0)],
            vec![bar(0.4, f64::NAN, f64::NEG_INFINITY), bar(3.0, 2.0, 4.0)],
            vec![],
        ];
        let sizes = vec!["1".to_string(), "2".into()];
        grouped_bar_figure(
            &path,
            "Policy sizes",
            "share",
            &names("omega", 2),
            &sizes,
            &values,
        )
        .unwrap();
        let expected = ["omega0", "group2", "group3", "category2"].map(String::from);
        check_svg(&path, "Policy sizes", &expected);
    }

    #[test]
    fn figures_grouped_bar_empty() {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("empty.svg");
        let spaces = names("omega", 3);
        grouped_bar_figure(&path, "Nothing", "share", &spaces, &names("s", 2), &[]).unwrap();
        let text = check_svg(&path, "Nothing", &spaces);
        assert!(text.contains(NO_DATA));
        let nan = vec![vec![BarValue::single(f64::NAN)]];
        grouped_bar_figure(&path, "Nothing", "share", &[], &[], &nan).unwrap();
        assert!(check_svg(&path, "Nothing", &[]).contains(NO_DATA));
    }

    #[test]
    fn figures_grouped_bar_missing_folder() {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("absent").join("bars.svg");
        let values = vec![vec![BarValue::single(0.5)]];
        let result = grouped_bar_figure(&path, "t", "share", &names("g", 1), &[], &values);
        missing_folder_error(result, &path);
    }

    #[test]
    fn figures_grouped_bar_axis_fits_the_whiskers() {
        assert_eq!(axis_top(0.0), 1.0);
        assert!((axis_top(0.25) - 0.3).abs() < 1e-12);
        assert!((axis_top(0.001) - 0.1).abs() < 1e-12);
        assert_eq!(axis_top(0.99), 1.0);
        assert!((axis_top(40.0) - 44.0).abs() < 1e-9);
        assert_eq!(bar(0.6, 0.9, 0.3).placed(), Some(bar(0.6, 0.3, 0.9)));
        assert_eq!(bar(-0.5, -1.0, 0.2).placed(), Some(bar(0.0, 0.0, 0.2)));
        assert_eq!(BarValue::single(f64::INFINITY).placed(), None);
    }
}
