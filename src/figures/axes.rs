//! Axes shared by the figures: the log axis of evaluation errors, tick labels without
//! float noise, and the horizontal axis of grouped bars.

use std::ops::Range;

use plotters::coord::ranged1d::{DefaultFormatting, KeyPointHint};
use plotters::prelude::*;

/// Lowest value on the log axis of the evaluation figure; smaller errors are clamped to it.
pub const EVAL_Y_MIN: f64 = 1e-3;
/// Where the log axis starts: a hair below [`EVAL_Y_MIN`], so that its tick is drawn.
pub(super) const EVAL_AXIS_MIN: f64 = 0.99e-3;
/// Highest value on the log axis of the evaluation figure (an unreached space scores 5).
pub const EVAL_Y_MAX: f64 = 10.0;

/// Formats a log-axis tick without float noise: `0.001`, `0.5`, `10`.
pub(super) fn log_tick(v: f64) -> String {
    let s = format!("{v:.3}");
    let s = s.trim_end_matches('0').trim_end_matches('.');
    s.to_string()
}

/// Formats a linear-axis tick without float noise (`0.25`, `5000`), never as `-0`.
pub(super) fn short_tick(v: f64) -> String {
    let s = log_tick(v);
    if s == "-0" { "0".to_string() } else { s }
}

/// Formats a count tick, or nothing for a tick between whole numbers.
pub(super) fn whole_tick(v: f64) -> String {
    if (v - v.round()).abs() < 1e-9 {
        format!("{v:.0}")
    } else {
        String::new()
    }
}

/// Clamps an error onto the log axis; `None` for NaN (the point is left out).
pub(super) fn clamp_error(v: f64) -> Option<f64> {
    if v.is_nan() {
        None
    } else {
        Some(v.clamp(EVAL_Y_MIN, EVAL_Y_MAX))
    }
}

/// A horizontal axis of `groups` unit-wide groups of bars, from 0 to `groups`, whose only
/// ticks are the groups' centres (labelled by [`group_label`]).
pub(super) struct GroupAxis {
    /// How many groups the axis holds.
    pub(super) groups: usize,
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
pub(super) fn group_label(labels: &[String], x: f64) -> String {
    let g = (x - 0.5).round();
    if g >= 0.0 && (x - 0.5 - g).abs() < 1e-6 {
        labels.get(g as usize).cloned().unwrap_or_default()
    } else {
        String::new()
    }
}

/// The horizontal extent of bar `bar` of `bars` in group `group`.
pub(super) fn bar_span(group: usize, bar: usize, bars: usize) -> (f64, f64) {
    let width = 0.8 / bars.max(1) as f64;
    let x0 = group as f64 + 0.1 + bar as f64 * width;
    (x0, x0 + width)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::figures::test_support::names;

    #[test]
    fn figures_log_ticks_are_clean() {
        assert_eq!(log_tick(0.001), "0.001");
        assert_eq!(log_tick(0.5000000001), "0.5");
        assert_eq!(log_tick(10.0), "10");
        assert_eq!(whole_tick(3.0000000001), "3");
        assert_eq!(short_tick(0.30000000000000004), "0.3");
        assert_eq!(short_tick(25000.0), "25000");
        assert_eq!(short_tick(-0.0001), "0");
        assert_eq!(whole_tick(0.5), "");
        assert_eq!(group_label(&names("a", 2), 1.5), "a1");
        assert_eq!(group_label(&names("a", 2), 1.0), "");
        assert_eq!(group_label(&names("a", 2), 7.5), "");
    }
}
