//! The SVG figures of a headless run (SPEC section 5): evaluation error over episodes,
//! strategy choices per goal space, and policy sizes per space.
//!
//! This file is the only place in the crate where `plotters` may be used: every other
//! module hands plain data to the functions here. Only the SVG backend is enabled, which
//! writes text as SVG `<text>` elements and needs no font files.
//!
//! No function here panics: each returns a [`FigureError`] naming the file. Empty inputs
//! still give a valid SVG with the title and a "no data" note.

use std::ops::Range;
use std::path::{Path, PathBuf};

use plotters::coord::Shift;
use plotters::coord::ranged1d::{DefaultFormatting, KeyPointHint};
use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, Pos, VPos};

/// Width of every figure, in pixels.
pub const FIGURE_WIDTH: u32 = 960;
/// Height of every figure, in pixels.
pub const FIGURE_HEIGHT: u32 = 600;

/// Lowest value on the log axis of the evaluation figure; smaller errors are clamped to it.
pub const EVAL_Y_MIN: f64 = 1e-3;
/// Where the log axis starts: a hair below [`EVAL_Y_MIN`], so that its tick is drawn.
const EVAL_AXIS_MIN: f64 = 0.99e-3;
/// Line width of a space's evaluation error.
const SPACE_LINE_WIDTH: u32 = 2;
/// Line width of the global evaluation error.
const GLOBAL_LINE_WIDTH: u32 = 4;
/// Highest value on the log axis of the evaluation figure (an unreached space scores 5).
pub const EVAL_Y_MAX: f64 = 10.0;

/// Title of [`evaluation_figure`].
pub const EVALUATION_TITLE: &str = "Evaluation error over episodes";
/// Title of [`strategy_figure`].
pub const STRATEGY_TITLE: &str = "Strategy choices per goal space";
/// Title of [`policy_size_figure`].
pub const POLICY_SIZE_TITLE: &str = "Policy sizes chosen by L per space";
/// The note drawn on a figure that has nothing to show.
pub const NO_DATA: &str = "no data";

/// The fixed palette (Tableau 10), used in order and then again.
const PALETTE: [RGBColor; 10] = [
    RGBColor(31, 119, 180),
    RGBColor(255, 127, 14),
    RGBColor(44, 160, 44),
    RGBColor(214, 39, 40),
    RGBColor(148, 103, 189),
    RGBColor(140, 86, 75),
    RGBColor(227, 119, 194),
    RGBColor(127, 127, 127),
    RGBColor(188, 189, 34),
    RGBColor(23, 190, 207),
];

/// The palette colour of series `i`.
fn colour(i: usize) -> RGBColor {
    PALETTE[i % PALETTE.len()]
}

/// Why a figure could not be made.
#[derive(Debug, thiserror::Error)]
pub enum FigureError {
    /// Plotters failed while laying out or drawing the figure.
    #[error("figure {}: drawing failed: {message}", path.display())]
    Draw {
        /// The figure's file.
        path: PathBuf,
        /// Plotters' error, as text.
        message: String,
    },
    /// The SVG could not be written to its file.
    #[error("figure {}: cannot write the file: {message}", path.display())]
    Write {
        /// The figure's file.
        path: PathBuf,
        /// The underlying error, as text.
        message: String,
    },
}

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

/// Turns any plotters error into a [`FigureError::Draw`] naming `path`.
fn draw_err<E: std::fmt::Display>(path: &Path) -> impl Fn(E) -> FigureError + '_ {
    move |e| FigureError::Draw {
        path: path.to_path_buf(),
        message: e.to_string(),
    }
}

/// The name of space `i`, or a stand-in when `names` is too short.
fn name_of(names: &[String], i: usize, stand_in: &str) -> String {
    names
        .get(i)
        .cloned()
        .unwrap_or_else(|| format!("{stand_in}{i}"))
}

/// Formats a log-axis tick without float noise: `0.001`, `0.5`, `10`.
fn log_tick(v: f64) -> String {
    let s = format!("{v:.3}");
    let s = s.trim_end_matches('0').trim_end_matches('.');
    s.to_string()
}

/// Formats a count tick, or nothing for a tick between whole numbers.
fn whole_tick(v: f64) -> String {
    if (v - v.round()).abs() < 1e-9 {
        format!("{v:.0}")
    } else {
        String::new()
    }
}

/// Clamps an error onto the log axis; `None` for NaN (the point is left out).
fn clamp_error(v: f64) -> Option<f64> {
    if v.is_nan() {
        None
    } else {
        Some(v.clamp(EVAL_Y_MIN, EVAL_Y_MAX))
    }
}

/// How a legend entry is marked.
#[derive(Clone, Copy)]
enum Mark {
    /// A line of this colour and width, as in a line chart.
    Line(RGBColor, u32),
    /// A filled square, as in a bar chart.
    Bar(RGBColor),
}

/// Height of one legend row, in pixels.
const LEGEND_ROW: i32 = 20;

/// The width of a legend panel that holds `entries`.
fn legend_width(entries: &[(String, Mark)]) -> u32 {
    let longest = entries
        .iter()
        .map(|(l, _)| l.chars().count())
        .max()
        .unwrap_or(0);
    let longest = u32::try_from(longest).unwrap_or(u32::MAX);
    longest.saturating_mul(7).saturating_add(70).clamp(120, 360)
}

/// Draws the title, then splits the rest into the plot (returned) and, right of it, a
/// boxed legend of `entries`.
fn frame<'a>(
    path: &Path,
    root: &DrawingArea<SVGBackend<'a>, Shift>,
    title: &str,
    entries: &[(String, Mark)],
) -> Result<DrawingArea<SVGBackend<'a>, Shift>, FigureError> {
    let body = root
        .titled(title, ("sans-serif", 28))
        .map_err(draw_err(path))?;
    let (w, _) = body.dim_in_pixel();
    let legend_w = legend_width(entries).min(w / 2);
    let (plot, legend) = body.split_horizontally(w - legend_w);
    if entries.is_empty() {
        return Ok(plot);
    }
    let top = 20;
    let rows = i32::try_from(entries.len()).unwrap_or(i32::MAX / LEGEND_ROW);
    let right = i32::try_from(legend_w).unwrap_or(i32::MAX) - 20;
    legend
        .draw(&Rectangle::new(
            [(0, top), (right, top + 10 + rows * LEGEND_ROW)],
            BLACK.stroke_width(1),
        ))
        .map_err(draw_err(path))?;
    let font = ("sans-serif", 13)
        .into_font()
        .color(&BLACK)
        .pos(Pos::new(HPos::Left, VPos::Center));
    for (i, (label, mark)) in entries.iter().enumerate() {
        let y = top + 5 + LEGEND_ROW / 2 + i as i32 * LEGEND_ROW;
        match *mark {
            Mark::Line(c, width) => legend.draw(&PathElement::new(
                vec![(8, y), (32, y)],
                c.stroke_width(width),
            )),
            Mark::Bar(c) => legend.draw(&Rectangle::new([(13, y - 6), (27, y + 6)], c.filled())),
        }
        .map_err(draw_err(path))?;
        legend
            .draw(&Text::new(label.clone(), (40, y), font.clone()))
            .map_err(draw_err(path))?;
    }
    Ok(plot)
}

/// Opens the SVG file, draws `body` on a white page and writes the file.
fn render<F>(path: &Path, body: F) -> Result<(), FigureError>
where
    F: FnOnce(&DrawingArea<SVGBackend<'_>, Shift>) -> Result<(), FigureError>,
{
    let root = SVGBackend::new(path, (FIGURE_WIDTH, FIGURE_HEIGHT)).into_drawing_area();
    root.fill(&WHITE).map_err(draw_err(path))?;
    body(&root)?;
    root.present().map_err(|e| FigureError::Write {
        path: path.to_path_buf(),
        message: e.to_string(),
    })
}

/// Draws a figure with nothing to show: the title, the "no data" note and the names of
/// the spaces it would have shown.
fn draw_no_data(
    path: &Path,
    root: &DrawingArea<SVGBackend<'_>, Shift>,
    title: &str,
    space_names: &[String],
) -> Result<(), FigureError> {
    let (w, h) = root.dim_in_pixel();
    let (cx, cy) = (w as i32 / 2, h as i32 / 2);
    let centred = |size: u32| {
        ("sans-serif", size)
            .into_font()
            .color(&BLACK)
            .pos(Pos::new(HPos::Center, VPos::Center))
    };
    root.draw(&Text::new(title.to_string(), (cx, 40), centred(28)))
        .map_err(draw_err(path))?;
    root.draw(&Text::new(NO_DATA, (cx, cy), centred(24)))
        .map_err(draw_err(path))?;
    if !space_names.is_empty() {
        let spaces = format!("spaces: {}", space_names.join(", "));
        root.draw(&Text::new(spaces, (cx, cy + 40), centred(16)))
            .map_err(draw_err(path))?;
    }
    Ok(())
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
            return draw_no_data(path, root, EVALUATION_TITLE, space_names);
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

/// A horizontal axis of `groups` unit-wide groups of bars, from 0 to `groups`, whose only
/// ticks are the groups' centres (labelled by [`group_label`]).
struct GroupAxis {
    groups: usize,
}

impl Ranged for GroupAxis {
    type FormatOption = DefaultFormatting;
    type ValueType = f64;

    fn map(&self, value: &f64, limit: (i32, i32)) -> i32 {
        let share = value / self.groups.max(1) as f64;
        limit.0 + (share * f64::from(limit.1 - limit.0)).round() as i32
    }

    fn key_points<Hint: KeyPointHint>(&self, hint: Hint) -> Vec<f64> {
        if hint.weight().allow_light_points() {
            Vec::new()
        } else {
            (0..self.groups).map(|g| g as f64 + 0.5).collect()
        }
    }

    fn range(&self) -> Range<f64> {
        0.0..self.groups.max(1) as f64
    }
}

/// The label of the group whose centre is at `x`, or nothing between groups.
fn group_label(labels: &[String], x: f64) -> String {
    let g = (x - 0.5).round();
    if g >= 0.0 && (x - 0.5 - g).abs() < 1e-6 {
        labels.get(g as usize).cloned().unwrap_or_default()
    } else {
        String::new()
    }
}

/// The horizontal extent of bar `bar` of `bars` in group `group`.
fn bar_span(group: usize, bar: usize, bars: usize) -> (f64, f64) {
    let width = 0.8 / bars.max(1) as f64;
    let x0 = group as f64 + 0.1 + bar as f64 * width;
    (x0, x0 + width)
}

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
            return draw_no_data(path, root, STRATEGY_TITLE, space_names);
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

/// Policy sizes chosen by L per space: `(space, size, share)` triples; x = policy size
/// (one group of bars per size), one bar (and legend entry) per space, y = share in
/// [0, 1] (clamped; NaN shares are left out, duplicate triples add up, a space index past
/// `space_names` gets a stand-in name). No triples give the "no data" figure.
pub fn policy_size_figure(
    path: &Path,
    space_names: &[String],
    shares: &[(usize, usize, f64)],
) -> Result<(), FigureError> {
    let shares: Vec<(usize, usize, f64)> = shares
        .iter()
        .copied()
        .filter(|(_, _, v)| !v.is_nan())
        .collect();
    let mut sizes: Vec<usize> = shares.iter().map(|&(_, size, _)| size).collect();
    sizes.sort_unstable();
    sizes.dedup();
    // The named spaces and any other space a triple names, in index order.
    let mut spaces: Vec<usize> = (0..space_names.len())
        .chain(shares.iter().map(|&(s, _, _)| s))
        .collect();
    spaces.sort_unstable();
    spaces.dedup();
    let labels: Vec<String> = sizes.iter().map(usize::to_string).collect();
    let entries: Vec<(String, Mark)> = spaces
        .iter()
        .enumerate()
        .map(|(i, &s)| (name_of(space_names, s, "space"), Mark::Bar(colour(i))))
        .collect();
    let share = |s: usize, size: usize| -> Option<f64> {
        let mut found = None;
        for &(sp, sz, v) in &shares {
            if sp == s && sz == size {
                found = Some(found.unwrap_or(0.0) + v);
            }
        }
        found.map(|v: f64| v.clamp(0.0, 1.0))
    };

    render(path, |root| {
        if sizes.is_empty() {
            return draw_no_data(path, root, POLICY_SIZE_TITLE, space_names);
        }
        let plot = frame(path, root, POLICY_SIZE_TITLE, &entries)?;
        let groups = sizes.len();
        let mut chart = ChartBuilder::on(&plot)
            .margin(20)
            .x_label_area_size(50)
            .y_label_area_size(70)
            .build_cartesian_2d(GroupAxis { groups }, 0.0..1.0)
            .map_err(draw_err(path))?;
        chart
            .configure_mesh()
            .disable_x_mesh()
            .x_desc("policy size (primitives)")
            .y_desc("share of the space's episodes")
            .x_label_formatter(&|x| group_label(&labels, *x))
            .y_label_formatter(&|y| format!("{y:.1}"))
            .draw()
            .map_err(draw_err(path))?;
        for (i, &s) in spaces.iter().enumerate() {
            let c = colour(i);
            let bars = sizes.iter().enumerate().filter_map(|(g, &size)| {
                let v = share(s, size)?;
                let (x0, x1) = bar_span(g, i, spaces.len());
                Some(Rectangle::new([(x0, 0.0), (x1, v)], c.filled()))
            });
            chart.draw_series(bars).map_err(draw_err(path))?;
        }
        Ok(())
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    fn names(prefix: &str, n: usize) -> Vec<String> {
        (0..n).map(|i| format!("{prefix}{i}")).collect()
    }

    /// Reads the figure and checks it is an SVG with `title` and every name in it.
    fn check_svg(path: &Path, title: &str, names: &[String]) -> String {
        let text = std::fs::read_to_string(path).expect("figure written");
        assert!(
            text.starts_with("<svg"),
            "not an SVG: {}",
            &text[..text.len().min(80)]
        );
        assert!(text.trim_end().ends_with("</svg>"));
        assert!(text.contains(title), "title {title:?} missing");
        for n in names {
            assert!(text.contains(n.as_str()), "name {n:?} missing");
        }
        text
    }

    fn missing_folder_error(result: Result<(), FigureError>, path: &Path) {
        let err = result.expect_err("a missing folder must fail");
        assert!(matches!(err, FigureError::Write { .. }));
        let message = err.to_string();
        assert!(message.contains(&path.display().to_string()), "{message}");
    }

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

    #[test]
    fn figures_policy_size_writes_svg() {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("policy_sizes.svg");
        let spaces = names("omega", 5);
        let mut shares = Vec::new();
        for s in 0..5 {
            shares.push((s, 1, 0.5));
            shares.push((s, 2 + s % 2, 0.3));
            shares.push((s, 4, 0.2));
        }
        shares.push((0, 7, f64::NAN));
        shares.push((1, 9, 1.5));
        shares.push((usize::MAX, 2, 0.5));
        policy_size_figure(&path, &spaces, &shares).unwrap();
        let text = check_svg(&path, POLICY_SIZE_TITLE, &spaces);
        assert!(text.contains(&format!("space{}", usize::MAX)));
        assert!(!text.contains(NO_DATA));
        assert!(text.contains("\n9\n</text>"), "size 9 label missing");
    }

    #[test]
    fn figures_policy_size_empty() {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("policy_sizes.svg");
        let spaces = names("omega", 5);
        policy_size_figure(&path, &spaces, &[]).unwrap();
        let text = check_svg(&path, POLICY_SIZE_TITLE, &spaces);
        assert!(text.contains(NO_DATA));
    }

    #[test]
    fn figures_policy_size_missing_folder() {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("absent").join("policy_sizes.svg");
        missing_folder_error(
            policy_size_figure(&path, &names("hand", 1), &[(0, 1, 1.0)]),
            &path,
        );
    }

    #[test]
    fn figures_log_ticks_are_clean() {
        assert_eq!(log_tick(0.001), "0.001");
        assert_eq!(log_tick(0.5000000001), "0.5");
        assert_eq!(log_tick(10.0), "10");
        assert_eq!(whole_tick(3.0000000001), "3");
        assert_eq!(whole_tick(0.5), "");
        assert_eq!(group_label(&names("a", 2), 1.5), "a1");
        assert_eq!(group_label(&names("a", 2), 1.0), "");
        assert_eq!(group_label(&names("a", 2), 7.5), "");
    }
}
