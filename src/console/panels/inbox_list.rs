//! The inbox's list (SPEC 3): one line per open request, best ranked first (by its
//! region's interest, shown with why it was asked below the list for the chosen one): its
//! rank, number, space and goal, where the teacher's suggestion would land (the nearer of
//! the two kinds) and its age; the chosen one highlighted.

use ratatui::Frame;
use ratatui::layout::Rect;
use ratatui::style::{Color, Modifier, Style};
use ratatui::text::Line;
use ratatui::widgets::Paragraph;

use crate::console::model::Model;
use crate::console::panels::palette::WAITING;
use crate::learner::Strategy;
use crate::session::RequestView;
use crate::session::suggestion_preview::nearer_preview;

/// Draws the list into `area`, one request a row (as many as fit).
pub fn draw(frame: &mut Frame, area: Rect, model: &Model) {
    let chosen = model.chosen_request().and_then(RequestView::id);
    let episodes = model.snapshot.episodes;
    let lines: Vec<Line> = model
        .snapshot
        .inbox
        .iter()
        .take(usize::from(area.height))
        .enumerate()
        .map(|(rank, request)| {
            let text = row_text(rank + 1, request, episodes);
            if request.id().is_some() && request.id() == chosen {
                Line::styled(
                    format!("> {text}"),
                    Style::default()
                        .fg(Color::Black)
                        .bg(WAITING)
                        .add_modifier(Modifier::BOLD),
                )
            } else {
                Line::raw(format!("  {text}"))
            }
        })
        .collect();
    frame.render_widget(Paragraph::new(lines), area);
}

/// One request's row.
pub fn row_text(rank: usize, request: &RequestView, episodes: usize) -> String {
    let Some(filed) = &request.filed else {
        return format!("{rank}. {}", request.space_name);
    };
    let goal: Vec<String> = request
        .request
        .goal
        .point
        .iter()
        .map(|v| format!("{v:.2}"))
        .collect();
    format!(
        "{rank}. #{} {} ({}) · {} · {} ep",
        filed.id,
        request.space_name,
        goal.join(", "),
        landing_text(request),
        episodes.saturating_sub(filed.filed_at)
    )
}

/// Where the suggestion lands, the nearer kind named; or that it cannot be built.
fn landing_text(request: &RequestView) -> String {
    let Some(previews) = &request.previews else {
        return if request.answerable {
            "answerable".to_string()
        } else {
            "not answerable yet".to_string()
        };
    };
    let prefers_pointing = request.request.strategy == Strategy::OperatorPolicy;
    let best = nearer_preview(previews, prefers_pointing).map(|p| (p.kind_name(), p.landing));
    match best {
        Some((name, Some(d))) => format!("{name} lands {d:.3}"),
        Some((name, None)) => format!("{name} misses the space"),
        None => "cannot be built yet".to_string(),
    }
}
