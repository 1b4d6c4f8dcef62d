//! One band chart drawn on a part of the page: for each series a translucent band from
//! low to high behind a line of means, on the log error axis or the share axis. Used by
//! the one-chart and the panel figures alike.

use std::ops::Range;
use std::path::Path;

use plotters::coord::ranged1d::ValueFormatter;
use plotters::coord::types::RangedCoordf64;
use plotters::prelude::*;

use super::axes::{EVAL_AXIS_MIN, EVAL_Y_MAX, log_tick, short_tick};
use super::band::{BandPoint, YAxis};
use super::common::{Area, Mark};
use super::figure_error::{FigureError, draw_err};

/// Opacity of the band between low and high, in the series' colour.
const BAND_OPACITY: f64 = 0.2;
/// Line width of a normal series.
const NORMAL_WIDTH: u32 = 2;
/// Line width of a reference series.
const REFERENCE_WIDTH: u32 = 3;
/// Dash and gap length of a reference series, in pixels.
const DASH: (i32, i32) = (10, 6);
/// Radius of the dot that marks a series of one point, in pixels.
const DOT_RADIUS: i32 = 4;

/// A series ready to draw: its colour, whether it is a reference and its placed points
/// (finite, in `x` order, clamped onto the axis).
pub(super) struct DrawnBand {
    /// The line's and the band's colour.
    pub(super) colour: RGBColor,
    /// A reference series is dashed and thicker.
    pub(super) reference: bool,
    /// The points, as [`super::band::place_points`] leaves them.
    pub(super) points: Vec<BandPoint>,
}

/// The line width of a series.
fn line_width(reference: bool) -> u32 {
    if reference {
        REFERENCE_WIDTH
    } else {
        NORMAL_WIDTH
    }
}

/// The legend mark of a series of this colour: a line over a translucent box, dashed for
/// a reference.
pub(super) fn band_mark(colour: RGBColor, reference: bool) -> Mark {
    Mark::Band {
        colour,
        width: line_width(reference),
        dashed: reference,
    }
}

/// Sizes of a chart's margins and label areas, in pixels.
#[derive(Clone, Copy)]
pub(super) struct ChartLayout {
    /// Space around the chart.
    pub(super) margin: u32,
    /// Height of the area under the chart for the x ticks and label.
    pub(super) x_label_area: u32,
    /// Width of the area left of the chart for the y ticks and label.
    pub(super) y_label_area: u32,
    /// About how many x ticks to draw.
    pub(super) x_ticks: usize,
}

/// The axis descriptions of a chart.
#[derive(Clone, Copy)]
pub(super) struct AxisLabels<'a> {
    /// Under the horizontal axis.
    pub(super) x: &'a str,
    /// Beside the vertical axis.
    pub(super) y: &'a str,
}

/// The horizontal range that holds every point of `series`, at least one unit wide
/// (`0..1` when there is no point at all).
pub(super) fn x_range<'a>(series: impl IntoIterator<Item = &'a DrawnBand>) -> Range<f64> {
    let mut range: Option<(f64, f64)> = None;
    for p in series.into_iter().flat_map(|s| &s.points) {
        range = Some(range.map_or((p.x, p.x), |(lo, hi)| (lo.min(p.x), hi.max(p.x))));
    }
    let (lo, hi) = range.unwrap_or((0.0, 1.0));
    if hi > lo { lo..hi } else { lo..lo + 1.0 }
}

/// Draws the axes and `series` on `area`, over `x_range` and the range of `axis`.
pub(super) fn draw_band_chart(
    path: &Path,
    area: &Area<'_>,
    axis: YAxis,
    x_range: Range<f64>,
    labels: AxisLabels<'_>,
    layout: ChartLayout,
    series: &[DrawnBand],
) -> Result<(), FigureError> {
    let mut builder = ChartBuilder::on(area);
    builder
        .margin(layout.margin)
        .x_label_area_size(layout.x_label_area)
        .y_label_area_size(layout.y_label_area);
    match axis {
        YAxis::LogError => {
            let y = (EVAL_AXIS_MIN..EVAL_Y_MAX).log_scale();
            let chart = builder
                .build_cartesian_2d(x_range, y)
                .map_err(draw_err(path))?;
            draw_on(path, chart, labels, layout, &|v| log_tick(*v), series)
        }
        YAxis::Share => {
            let chart = builder
                .build_cartesian_2d(x_range, 0.0..1.0)
                .map_err(draw_err(path))?;
            draw_on(path, chart, labels, layout, &|v| short_tick(*v), series)
        }
    }
}

/// The chart of [`draw_band_chart`] once its vertical axis is chosen.
fn draw_on<Y>(
    path: &Path,
    mut chart: ChartContext<'_, SVGBackend<'_>, Cartesian2d<RangedCoordf64, Y>>,
    labels: AxisLabels<'_>,
    layout: ChartLayout,
    y_tick: &dyn Fn(&f64) -> String,
    series: &[DrawnBand],
) -> Result<(), FigureError>
where
    Y: Ranged<ValueType = f64> + ValueFormatter<f64>,
{
    chart
        .configure_mesh()
        .x_desc(labels.x)
        .y_desc(labels.y)
        .x_labels(layout.x_ticks)
        .x_label_formatter(&|x| short_tick(*x))
        .y_label_formatter(y_tick)
        .draw()
        .map_err(draw_err(path))?;
    // Bands first, so that no band hides another series' line; references on top.
    for s in series {
        let spread = s.points.iter().any(|p| p.high > p.low);
        if s.points.len() < 2 || !spread {
            continue;
        }
        let outline: Vec<(f64, f64)> = s
            .points
            .iter()
            .map(|p| (p.x, p.low))
            .chain(s.points.iter().rev().map(|p| (p.x, p.high)))
            .collect();
        let fill = s.colour.mix(BAND_OPACITY).filled();
        chart
            .draw_series(std::iter::once(Polygon::new(outline, fill)))
            .map_err(draw_err(path))?;
    }
    let normal_first = series.iter().filter(|s| !s.reference);
    for s in normal_first.chain(series.iter().filter(|s| s.reference)) {
        draw_line(path, &mut chart, s)?;
    }
    Ok(())
}

/// Draws the line of means of `s`, or, for a single point, a dot with its whisker.
fn draw_line<Y>(
    path: &Path,
    chart: &mut ChartContext<'_, SVGBackend<'_>, Cartesian2d<RangedCoordf64, Y>>,
    s: &DrawnBand,
) -> Result<(), FigureError>
where
    Y: Ranged<ValueType = f64> + ValueFormatter<f64>,
{
    let stroke = s.colour.stroke_width(line_width(s.reference));
    if let [p] = s.points.as_slice() {
        if p.high > p.low {
            let whisker = PathElement::new(vec![(p.x, p.low), (p.x, p.high)], stroke);
            chart
                .draw_series(std::iter::once(whisker))
                .map_err(draw_err(path))?;
        }
        let dot = Circle::new((p.x, p.mean), DOT_RADIUS, s.colour.filled());
        chart
            .draw_series(std::iter::once(dot))
            .map_err(draw_err(path))?;
        return Ok(());
    }
    let means: Vec<(f64, f64)> = s.points.iter().map(|p| (p.x, p.mean)).collect();
    if s.reference {
        chart
            .draw_series(DashedLineSeries::new(means, DASH.0, DASH.1, stroke))
            .map_err(draw_err(path))?;
    } else {
        chart
            .draw_series(LineSeries::new(means, stroke))
            .map_err(draw_err(path))?;
    }
    Ok(())
}
