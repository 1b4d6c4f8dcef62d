//! Band figures for the experiment report (the paper's Fig. 4 and 5): means over seeds
//! as lines, their spread as translucent bands, in one chart or in a grid of panels with
//! a shared legend.

use std::path::Path;

use super::band::{Band, YAxis};
use super::band_chart::{AxisLabels, ChartLayout, DrawnBand, draw_band_chart, x_range};
use super::common::{NO_DATA, draw_no_data, draw_note, frame, render, render_sized};
use super::figure_error::{FigureError, draw_err};
use super::series_colours::SeriesColours;

/// Width of a [`band_panels_figure`], in pixels.
pub const PANELS_WIDTH: u32 = 1440;
/// Height of a [`band_panels_figure`], in pixels.
pub const PANELS_HEIGHT: u32 = 900;

/// The layout of the one chart of a [`band_figure`].
const FIGURE_LAYOUT: ChartLayout = ChartLayout {
    margin: 20,
    x_label_area: 50,
    y_label_area: 70,
    x_ticks: 10,
};

/// The layout of each panel of a [`band_panels_figure`].
const PANEL_LAYOUT: ChartLayout = ChartLayout {
    margin: 12,
    x_label_area: 45,
    y_label_area: 65,
    x_ticks: 5,
};

/// Font size of a panel's title.
const PANEL_TITLE_SIZE: u32 = 18;

/// Whether any series has a point to draw.
fn has_points(series: &[DrawnBand]) -> bool {
    series.iter().any(|s| !s.points.is_empty())
}

/// Lines of means with a translucent band (opacity 0.2, the series' colour) between low
/// and high, on `axis`: the log error axis (values clamped to [`super::EVAL_Y_MIN`]..
/// [`super::EVAL_Y_MAX`]) or the share axis (clamped to 0..1). The legend, one entry per
/// distinct label, stands right of the chart; a [`super::BandStyle::Reference`] series is
/// dashed black. NaN or infinite values are left out, a reversed spread is swapped, a
/// series of one point is a dot (with a whisker when it has a spread). Nothing to draw
/// gives the "no data" figure.
pub fn band_figure(
    path: &Path,
    title: &str,
    x_label: &str,
    y_label: &str,
    axis: YAxis,
    series: &[Band],
) -> Result<(), FigureError> {
    let colours = SeriesColours::of(series);
    let drawn = colours.drawn(series, axis);
    let labels = AxisLabels {
        x: x_label,
        y: y_label,
    };
    render(path, |root| {
        if !has_points(&drawn) {
            return draw_no_data(path, root, title, "series", &colours.labels());
        }
        let plot = frame(path, root, title, &colours.legend())?;
        let range = x_range(&drawn);
        draw_band_chart(path, &plot, axis, range, labels, FIGURE_LAYOUT, &drawn)
    })
}

/// The rows and columns of a grid of `n` panels: as square as can be, filled row by row.
fn grid(n: usize) -> (usize, usize) {
    let mut cols = 1;
    while cols * cols < n {
        cols += 1;
    }
    (n.div_ceil(cols).max(1), cols)
}

/// Several band charts in one [`PANELS_WIDTH`] x [`PANELS_HEIGHT`] SVG (the paper's
/// Fig. 5: one panel per outcome space, one [`Band`] per algorithm): a grid of panels,
/// each `(panel title, series)` with its own title, all on the same axes (the x range
/// holds every panel's points), and one legend right of the grid where a label keeps its
/// colour in every panel. Each panel is drawn as in [`band_figure`]; a panel with nothing
/// to draw shows its title and "no data", and when no panel has anything the whole
/// figure is the "no data" figure.
pub fn band_panels_figure(
    path: &Path,
    title: &str,
    x_label: &str,
    y_label: &str,
    axis: YAxis,
    panels: &[(String, Vec<Band>)],
) -> Result<(), FigureError> {
    let colours = SeriesColours::of(panels.iter().flat_map(|(_, series)| series));
    let drawn: Vec<(&str, Vec<DrawnBand>)> = panels
        .iter()
        .map(|(name, series)| (name.as_str(), colours.drawn(series, axis)))
        .collect();
    let names: Vec<String> = panels.iter().map(|(name, _)| name.clone()).collect();
    let labels = AxisLabels {
        x: x_label,
        y: y_label,
    };
    render_sized(path, (PANELS_WIDTH, PANELS_HEIGHT), |root| {
        if !drawn.iter().any(|(_, series)| has_points(series)) {
            return draw_no_data(path, root, title, "panels", &names);
        }
        let body = frame(path, root, title, &colours.legend())?;
        let range = x_range(drawn.iter().flat_map(|(_, series)| series));
        let areas = body.split_evenly(grid(drawn.len()));
        for (area, (name, series)) in areas.iter().zip(&drawn) {
            let inner = area
                .titled(name, ("sans-serif", PANEL_TITLE_SIZE))
                .map_err(draw_err(path))?;
            if has_points(series) {
                let range = range.clone();
                draw_band_chart(path, &inner, axis, range, labels, PANEL_LAYOUT, series)?;
            } else {
                draw_note(path, &inner, NO_DATA)?;
            }
        }
        Ok(())
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::figures::band::BandPoint;
    use crate::figures::test_support::{check_svg, missing_folder_error, names};

    /// A falling error curve with a spread that grows with `seed_gap`.
    fn curve(label: &str, scale: f64, seed_gap: f64) -> Band {
        let points = (0..8)
            .map(|i| {
                let mean = scale / (f64::from(i) + 1.0);
                BandPoint {
                    x: f64::from(i) * 500.0,
                    mean,
                    low: mean * (1.0 - seed_gap),
                    high: mean * (1.0 + seed_gap),
                }
            })
            .collect();
        Band::new(label, points)
    }

    fn algorithms() -> Vec<Band> {
        vec![
            curve("RandomPolicy", 5.0, 0.0),
            curve("SGIM-ACTS", 1.0, 0.2),
            curve("SGIM-PB", 0.8, 0.3),
            Band::reference(
                "Teachers",
                vec![BandPoint::single(0.0, 0.2), BandPoint::single(3500.0, 0.2)],
            ),
        ]
    }

    fn labels(series: &[Band]) -> Vec<String> {
        series.iter().map(|s| s.label.clone()).collect()
    }

    #[test]
    fn figures_band_writes_svg() {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("global.svg");
        let series = algorithms();
        let title = "Global evaluation over episodes";
        band_figure(&path, title, "episode", "error", YAxis::LogError, &series).unwrap();
        let text = check_svg(&path, title, &labels(&series));
        assert!(!text.contains(NO_DATA));
        assert!(text.contains("episode") && text.contains("error"));
        assert!(text.contains("opacity=\"0.2"), "no translucent band");
    }

    #[test]
    fn figures_band_share_axis_and_bad_values() {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("share.svg");
        let bad = |x: f64, v: f64| BandPoint {
            x,
            mean: v,
            low: v + 0.3,
            high: v - 0.3,
        };
        let series = vec![
            Band::new(
                "odd",
                vec![
                    bad(0.0, 0.0),
                    bad(1.0, -1.0),
                    bad(2.0, f64::NAN),
                    bad(f64::INFINITY, 0.5),
                    bad(3.0, f64::INFINITY),
                    bad(4.0, 7.0),
                ],
            ),
            Band::new("one seed, one point", vec![BandPoint::single(2.0, 0.4)]),
            Band::new("one point with spread", vec![bad(2.5, 0.5)]),
            Band::new("nothing", vec![BandPoint::single(f64::NAN, f64::NAN)]),
        ];
        band_figure(&path, "Shares", "episode", "share", YAxis::Share, &series).unwrap();
        let text = check_svg(&path, "Shares", &labels(&series));
        assert!(!text.contains(NO_DATA));
        let log = dir.path().join("log.svg");
        band_figure(&log, "Errors", "episode", "error", YAxis::LogError, &series).unwrap();
        check_svg(&log, "Errors", &labels(&series));
    }

    #[test]
    fn figures_band_empty() {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("empty.svg");
        band_figure(&path, "Nothing yet", "x", "y", YAxis::LogError, &[]).unwrap();
        let text = check_svg(&path, "Nothing yet", &[]);
        assert!(text.contains(NO_DATA));
        let only_nan = vec![Band::new("SGIM-PB", vec![BandPoint::single(1.0, f64::NAN)])];
        band_figure(&path, "Nothing yet", "x", "y", YAxis::Share, &only_nan).unwrap();
        let text = check_svg(&path, "Nothing yet", &labels(&only_nan));
        assert!(text.contains(NO_DATA));
    }

    #[test]
    fn figures_band_missing_folder() {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("absent").join("global.svg");
        let result = band_figure(&path, "t", "x", "y", YAxis::LogError, &algorithms());
        missing_folder_error(result, &path);
    }

    fn panels() -> Vec<(String, Vec<Band>)> {
        names("omega", 5)
            .into_iter()
            .enumerate()
            .map(|(i, name)| {
                let mut series = algorithms();
                if i == 4 {
                    series.push(curve("SAGG-RIAC", 5.0, 0.1));
                }
                (name, series)
            })
            .collect()
    }

    #[test]
    fn figures_band_panels_writes_svg() {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("per_space.svg");
        let mut panels = panels();
        panels.push(("omega5".into(), vec![Band::new("SGIM-PB", vec![])]));
        let title = "Evaluation per outcome space";
        band_panels_figure(&path, title, "episode", "error", YAxis::LogError, &panels).unwrap();
        let mut expected = names("omega", 6);
        expected.extend(labels(&algorithms()));
        expected.push("SAGG-RIAC".into());
        let text = check_svg(&path, title, &expected);
        assert!(text.contains(NO_DATA), "the empty panel says so");
        assert!(text.contains(&format!("width=\"{PANELS_WIDTH}\"")));
        let legend_entries = text.matches(">\nSGIM-PB\n</text>").count();
        assert_eq!(legend_entries, 1, "one shared legend entry per label");
    }

    #[test]
    fn figures_band_panels_empty() {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("per_space.svg");
        band_panels_figure(&path, "Per space", "x", "y", YAxis::Share, &[]).unwrap();
        assert!(check_svg(&path, "Per space", &[]).contains(NO_DATA));
        let hollow = vec![("omega0".to_string(), Vec::new())];
        band_panels_figure(&path, "Per space", "x", "y", YAxis::Share, &hollow).unwrap();
        let text = check_svg(&path, "Per space", &names("omega", 1));
        assert!(text.contains(NO_DATA));
    }

    #[test]
    fn figures_band_panels_missing_folder() {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("absent").join("per_space.svg");
        let result = band_panels_figure(&path, "t", "x", "y", YAxis::LogError, &panels());
        missing_folder_error(result, &path);
    }

    #[test]
    fn figures_band_panel_grid_is_square_enough() {
        assert_eq!(grid(0), (1, 1));
        assert_eq!(grid(1), (1, 1));
        assert_eq!(grid(2), (1, 2));
        assert_eq!(grid(4), (2, 2));
        assert_eq!(grid(5), (2, 3));
        assert_eq!(grid(7), (3, 3));
    }
}
