//! The event log: requests, answers, injections, evaluations, saves, errors, newest last.

use ratatui::Frame;
use ratatui::layout::Rect;
use ratatui::widgets::{Paragraph, Wrap};

use crate::console::model::Model;

/// Draws the last lines of the log that fit into `area`.
pub fn draw(frame: &mut Frame, area: Rect, model: &Model, focused: bool) {
    let block = super::titled("Events", focused);
    let rows = usize::from(block.inner(area).height);
    let start = model.log.len().saturating_sub(rows);
    let text: Vec<ratatui::text::Line> = model
        .log
        .iter()
        .skip(start)
        .map(|line| ratatui::text::Line::from(line.clone()))
        .collect();
    frame.render_widget(
        Paragraph::new(text).block(block).wrap(Wrap { trim: false }),
        area,
    );
}
