//! The event log: requests, answers, injections, evaluations, saves, errors, newest last.
//! Long lines wrap, so what fits is counted in wrapped rows (ratatui's own count of a
//! wrapped paragraph), from the newest line back: the newest entry always shows.

use ratatui::Frame;
use ratatui::layout::Rect;
use ratatui::text::Line;
use ratatui::widgets::{Paragraph, Wrap};

use crate::console::model::Model;

/// Draws the newest lines of the log that fit into `area`, wrapped.
pub fn draw(frame: &mut Frame, area: Rect, model: &Model, focused: bool) {
    let title = match (model.log_scroll, focused) {
        (0, true) => "Events · Up/PageUp scroll back".to_string(),
        (0, false) => "Events".to_string(),
        (back, _) => format!("Events · {back} back · End: newest"),
    };
    let block = super::titled(&title, focused);
    let inner = block.inner(area);
    let rows = usize::from(inner.height);
    let wrap = Wrap { trim: false };
    let mut shown: Vec<Line> = Vec::new();
    let mut used = 0;
    for line in model.log.iter().rev().skip(model.log_scroll) {
        if used >= rows {
            break;
        }
        let line = Line::from(line.clone());
        used += Paragraph::new(line.clone())
            .wrap(wrap)
            .line_count(inner.width)
            .max(1);
        shown.push(line);
    }
    shown.reverse();
    // The oldest line shown may not fit whole: its first rows are scrolled away.
    let overflow = u16::try_from(used.saturating_sub(rows)).unwrap_or(u16::MAX);
    frame.render_widget(
        Paragraph::new(shown)
            .block(block)
            .wrap(wrap)
            .scroll((overflow, 0)),
        area,
    );
}
