//! The evaluation over episodes: the global error and one line per space, named in a
//! legend, on a log scale (the errors span 5 to 0.01) or a linear one (`l`; `Chart` has no
//! log axis, so log10 of the errors is drawn, with labels of the errors themselves).

use ratatui::Frame;
use ratatui::layout::{Constraint, Rect};
use ratatui::style::Style;
use ratatui::symbols::Marker;
use ratatui::widgets::{Axis, Chart, Dataset, GraphType, LegendPosition, Paragraph};

use crate::console::model::Model;
use crate::console::panels::palette::SERIES;

/// The smallest error drawn on the log scale.
const LOG_FLOOR: f64 = 1e-4;

/// Draws the chart into `area`.
pub fn draw(frame: &mut Frame, area: Rect, model: &Model, focused: bool) {
    let s = &model.snapshot;
    let scale = if model.log_scale { "log" } else { "linear" };
    let block = super::titled(&format!("Errors · {scale} (l)"), focused);
    if s.errors.is_empty() {
        frame.render_widget(Paragraph::new("no evaluation yet").block(block), area);
        return;
    }
    let value = |e: f64| {
        if model.log_scale {
            e.max(LOG_FLOOR).log10()
        } else {
            e
        }
    };
    let mut names = vec!["global".to_string()];
    names.extend(s.spaces.iter().map(|sp| sp.name.clone()));
    let series: Vec<Vec<(f64, f64)>> = (0..names.len())
        .map(|k| {
            s.errors
                .iter()
                .filter_map(|e| {
                    let error = if k == 0 {
                        e.global
                    } else {
                        *e.per_space.get(k - 1)?
                    };
                    error.is_finite().then(|| (e.episode as f64, value(error)))
                })
                .collect()
        })
        .collect();
    let datasets = series
        .iter()
        .zip(&names)
        .enumerate()
        .map(|(k, (points, name))| {
            Dataset::default()
                .name(name.clone())
                .marker(Marker::Braille)
                .graph_type(GraphType::Line)
                .style(Style::default().fg(SERIES[k % SERIES.len()]))
                .data(points)
        })
        .collect::<Vec<_>>();
    // The axis spans the episodes run so far, so a single evaluation (at episode 0) is not
    // drawn on an axis of "0 ... 1".
    let last = s
        .errors
        .last()
        .map_or(0, |e| e.episode)
        .max(s.episodes)
        .max(1) as f64;
    let (y_bounds, y_labels) = y_axis(model);
    let chart = Chart::new(datasets)
        .block(block)
        .x_axis(
            Axis::default()
                .bounds([0.0, last])
                .labels(vec!["0".to_string(), format!("{}", last as u64)]),
        )
        .y_axis(Axis::default().bounds(y_bounds).labels(y_labels))
        .legend_position(Some(LegendPosition::TopRight))
        // The legend shows whenever the chart has room for it at all.
        .hidden_legend_constraints((Constraint::Ratio(1, 2), Constraint::Ratio(3, 4)));
    frame.render_widget(chart, area);
}

/// The y axis's bounds and labels: decades from the smallest error to the largest on the
/// log scale, 0 to the largest on the linear one.
fn y_axis(model: &Model) -> ([f64; 2], Vec<String>) {
    let s = &model.snapshot;
    let top = s
        .errors
        .iter()
        .flat_map(|e| std::iter::once(e.global).chain(e.per_space.iter().copied()))
        .filter(|e| e.is_finite())
        .fold(0.0_f64, f64::max)
        .max(1e-3);
    let bottom = s
        .errors
        .iter()
        .flat_map(|e| std::iter::once(e.global).chain(e.per_space.iter().copied()))
        .filter(|e| e.is_finite() && *e > 0.0)
        .fold(top, f64::min)
        .max(LOG_FLOOR);
    if model.log_scale {
        let low = bottom.log10().floor();
        let high = top.log10().ceil().max(low + 1.0);
        let labels = (low as i32..=high as i32)
            .map(|p| format!("1e{p}"))
            .collect::<Vec<_>>();
        ([low, high], labels)
    } else {
        (
            [0.0, top * 1.05],
            vec![
                "0".to_string(),
                format!("{:.2}", top / 2.0),
                format!("{top:.2}"),
            ],
        )
    }
}
