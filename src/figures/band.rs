//! The data of a band chart: series of means over seeds with their spread, and the
//! cleaning that puts them on an axis (NaN and infinite values left out, a reversed
//! spread put right, values clamped to the axis).

use super::axes::{EVAL_Y_MAX, EVAL_Y_MIN};

/// One point of a band: the mean over seeds at `x` and its spread (e.g. mean ± std, or
/// min..max). A single seed gives `low == high == mean`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct BandPoint {
    /// Where the point is on the horizontal axis (e.g. episodes done).
    pub x: f64,
    /// The mean over seeds, drawn as the line.
    pub mean: f64,
    /// The bottom of the spread, drawn as the lower edge of the filled band.
    pub low: f64,
    /// The top of the spread, drawn as the upper edge of the filled band.
    pub high: f64,
}

impl BandPoint {
    /// A point without spread (one seed): `low == high == mean == value`.
    pub fn single(x: f64, value: f64) -> Self {
        Self {
            x,
            mean: value,
            low: value,
            high: value,
        }
    }
}

/// How a series is drawn.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum BandStyle {
    /// A line in the next palette colour, with its band in the same colour.
    #[default]
    Normal,
    /// A thick dashed black line, as the paper's "Teachers" threshold in Fig. 4.
    Reference,
}

/// One series of a band chart: its legend label, its points in `x` order and its style.
#[derive(Debug, Clone, PartialEq)]
pub struct Band {
    /// The legend label; series with the same label in several panels share one entry
    /// and one colour.
    pub label: String,
    /// The points; they are drawn in `x` order whatever order they come in.
    pub points: Vec<BandPoint>,
    /// Normal (palette colour) or reference (dashed black).
    pub style: BandStyle,
}

impl Band {
    /// A normal series.
    pub fn new(label: impl Into<String>, points: Vec<BandPoint>) -> Self {
        Self {
            label: label.into(),
            points,
            style: BandStyle::Normal,
        }
    }

    /// A reference series (dashed black).
    pub fn reference(label: impl Into<String>, points: Vec<BandPoint>) -> Self {
        Self {
            label: label.into(),
            points,
            style: BandStyle::Reference,
        }
    }
}

/// The vertical axis of a band chart.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum YAxis {
    /// Evaluation errors on a log axis from [`EVAL_Y_MIN`] to [`EVAL_Y_MAX`]; values
    /// outside (zero and negative ones too) are clamped onto it.
    LogError,
    /// Shares on a linear axis from 0 to 1; values outside are clamped onto it.
    Share,
}

impl YAxis {
    /// Puts a value on the axis: `None` for NaN or infinite values, else clamped into
    /// the axis' range.
    pub(super) fn place(self, v: f64) -> Option<f64> {
        if !v.is_finite() {
            return None;
        }
        Some(match self {
            YAxis::LogError => v.clamp(EVAL_Y_MIN, EVAL_Y_MAX),
            YAxis::Share => v.clamp(0.0, 1.0),
        })
    }
}

/// Orders a spread and widens it to hold the mean: a NaN or infinite end falls back to
/// the mean, `low > high` is swapped.
pub(super) fn ordered_spread(mean: f64, low: f64, high: f64) -> (f64, f64) {
    let low = if low.is_finite() { low } else { mean };
    let high = if high.is_finite() { high } else { mean };
    let (low, high) = if low <= high {
        (low, high)
    } else {
        (high, low)
    };
    (low.min(mean), high.max(mean))
}

/// The points of a series that can be drawn on `axis`, in `x` order: a point whose `x`
/// or mean is NaN or infinite is left out; its spread is ordered ([`ordered_spread`]) and
/// every value clamped onto the axis.
pub(super) fn place_points(points: &[BandPoint], axis: YAxis) -> Vec<BandPoint> {
    let mut placed: Vec<BandPoint> = points
        .iter()
        .filter(|p| p.x.is_finite())
        .filter_map(|p| {
            let mean = axis.place(p.mean)?;
            let (low, high) = ordered_spread(p.mean, p.low, p.high);
            Some(BandPoint {
                x: p.x,
                mean,
                low: axis.place(low).unwrap_or(mean),
                high: axis.place(high).unwrap_or(mean),
            })
        })
        .collect();
    placed.sort_by(|a, b| a.x.total_cmp(&b.x));
    placed
}

#[cfg(test)]
mod tests {
    use super::*;

    fn point(x: f64, mean: f64, low: f64, high: f64) -> BandPoint {
        BandPoint { x, mean, low, high }
    }

    #[test]
    fn figures_band_points_leave_out_nan_and_infinite() {
        let points = [
            point(f64::NAN, 0.5, 0.4, 0.6),
            point(f64::INFINITY, 0.5, 0.4, 0.6),
            point(1.0, f64::NAN, 0.4, 0.6),
            point(2.0, f64::NEG_INFINITY, 0.4, 0.6),
            point(3.0, 0.5, f64::NAN, f64::INFINITY),
        ];
        let placed = place_points(&points, YAxis::Share);
        assert_eq!(placed, vec![BandPoint::single(3.0, 0.5)]);
    }

    #[test]
    fn figures_band_points_order_and_clamp() {
        let points = [
            point(5.0, 0.5, 0.9, 0.1),
            point(1.0, 0.5, 0.6, 0.7),
            point(3.0, 2.0, -1.0, 3.0),
        ];
        let placed = place_points(&points, YAxis::Share);
        assert_eq!(
            placed,
            vec![
                point(1.0, 0.5, 0.5, 0.7),
                point(3.0, 1.0, 0.0, 1.0),
                point(5.0, 0.5, 0.1, 0.9),
            ]
        );
        let log = place_points(&[point(0.0, 0.0, -2.0, 1e6)], YAxis::LogError);
        assert_eq!(log, vec![point(0.0, EVAL_Y_MIN, EVAL_Y_MIN, EVAL_Y_MAX)]);
    }
}
