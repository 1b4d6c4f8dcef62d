//! The operator's panel, beside the errors chart (never over it, nor over the map): the
//! inbox's list, then the chosen request (the goal, why the learner asks, the teacher's
//! suggestion previewed in both kinds; in the waiting protocol the open request and its
//! countdown); with the form open, the steps entered, the tag of the next point, the
//! check's message and the preview. It also shows the injection form.

use ratatui::Frame;
use ratatui::layout::{Constraint, Layout, Rect};
use ratatui::style::{Color, Modifier, Style};
use ratatui::text::{Line, Span};
use ratatui::widgets::{Block, Paragraph, Wrap};

use crate::console::form::{Form, FormKind, FormPurpose};
use crate::console::mode::Mode;
use crate::console::model::Model;
use crate::console::panels::inbox_list;
use crate::console::panels::palette::{ERROR, WAITING};
use crate::console::panels::point_text as format_point;
use crate::learner::Strategy;
use crate::session::suggestion_preview::SuggestionPreview;
use crate::session::{RequestView, ScriptAnswer};
use crate::space::OutcomeSpace;

/// Whether the panel has something to show: the learner asks the operator, or a form is
/// open.
pub fn shown(model: &Model) -> bool {
    let s = &model.snapshot;
    s.request.is_some()
        || s.strategy_ids.contains(&Strategy::OperatorPolicy)
        || matches!(model.mode, Mode::Form(_))
}

/// Rows the inbox's list takes in a panel of `height` rows (inside its border).
fn list_rows(model: &Model, height: u16, compact: bool) -> u16 {
    let open = u16::try_from(model.snapshot.inbox.len()).unwrap_or(u16::MAX);
    let most = if compact { 2 } else { height / 2 };
    open.min(most)
}

/// Draws the panel into `area`; `compact` keeps it to the essentials (the 80 x 24 strip).
/// Returns where the inbox's list went (for clicks), if it was drawn.
pub fn draw(frame: &mut Frame, area: Rect, model: &Model, compact: bool) -> Option<Rect> {
    let s = &model.snapshot;
    let inbox_mode = s.request.is_none() && s.strategy_ids.contains(&Strategy::OperatorPolicy);
    let title = match (&s.request, &model.mode) {
        (_, Mode::Form(form)) if form.purpose == FormPurpose::Inject => " Inject ".to_string(),
        (Some(request), _) => format!(" Request · {} ", request.strategy_name),
        _ if inbox_mode && model.expired > 0 => format!(
            " Inbox · {} open · {} expired unanswered ",
            s.inbox.len(),
            model.expired
        ),
        _ if inbox_mode => format!(" Inbox · {} open ", s.inbox.len()),
        _ => " Request ".to_string(),
    };
    let block = Block::bordered()
        .border_style(Style::default().fg(WAITING))
        .title(title);
    let inner = block.inner(area);
    frame.render_widget(block, area);
    let rows = if inbox_mode {
        list_rows(model, inner.height, compact)
    } else {
        0
    };
    let [list, details] =
        Layout::vertical([Constraint::Length(rows), Constraint::Min(0)]).areas(inner);
    if rows > 0 {
        inbox_list::draw(frame, list, model);
    }
    let chosen = model.chosen_request();
    let mut lines: Vec<Line> = Vec::new();
    if inbox_mode && s.inbox.is_empty() {
        lines.push(Line::styled(
            "no request open: the learner files one when it asks, and keeps learning meanwhile",
            Style::default().fg(Color::Gray),
        ));
    }
    let form_open = matches!(model.mode, Mode::Form(_));
    if let Some(request) = chosen {
        lines.push(goal_line(request, model));
        // An open form needs the room for its steps, its message and its preview: the why
        // and the suggestion give way (the suggestion is one key away, `t`).
        let why = (!form_open).then(|| Line::from(why_text(request)));
        let suggestion = (!form_open).then(|| {
            Line::from(format!(
                "teacher's suggestion (t): {}",
                suggestion_text(request.suggestion.as_ref())
            ))
        });
        let previews = request.previews.as_ref().map(|(procedure, pointing)| {
            Line::from(format!(
                "as a procedure: {} · as a pointing: {} (p switches, t fills)",
                preview_text(procedure),
                preview_text(pointing)
            ))
        });
        if compact {
            // The 80 x 24 strip: what an answer would do first, why it was asked last (cut
            // first when the strip is full).
            lines.extend(previews.into_iter().chain(suggestion).chain(why));
        } else {
            lines.extend(why.into_iter().chain(suggestion).chain(previews));
        }
    }
    match &model.mode {
        Mode::Form(form) => lines.extend(form_lines(form, &s.spaces)),
        _ if s.request.is_some() => {
            lines.push(Line::styled(
                "a answer · t fill with the teacher's suggestion · d decline",
                Style::default().fg(Color::Gray),
            ));
        }
        _ if chosen.is_some() => {
            lines.push(Line::styled(
                "Up/Down choose · a answer · t the suggestion · d dismiss",
                Style::default().fg(Color::Gray),
            ));
        }
        _ => {}
    }
    frame.render_widget(Paragraph::new(lines).wrap(Wrap { trim: true }), details);
    (rows > 0).then_some(list)
}

/// The goal (a sound's three values named) and the time left to answer.
fn goal_line(request: &RequestView, model: &Model) -> Line<'static> {
    let goal = &request.request.goal;
    let sound = if request.space_name == "omega4" {
        let names = ["f", "l", "b"];
        let parts: Vec<String> = goal
            .point
            .iter()
            .zip(names)
            .map(|(v, n)| format!("{n} {v:+.2}"))
            .collect();
        format!(" (sound {})", parts.join(", "))
    } else {
        String::new()
    };
    let countdown = model
        .countdown
        .left()
        .map(|c| {
            format!(
                "   {:.0} s left{}",
                c.max(0.0),
                if model.typing() {
                    ", paused while you type"
                } else {
                    ""
                }
            )
        })
        .unwrap_or_default();
    Line::from(vec![
        Span::styled(
            format!(
                "goal {} in {}{sound}",
                format_point(&goal.point),
                request.space_name
            ),
            Style::default().fg(WAITING).add_modifier(Modifier::BOLD),
        ),
        Span::raw(countdown),
    ])
}

/// Why the learner asks: how the goal was drawn, its region and the nearest reached
/// outcome.
fn why_text(request: &RequestView) -> String {
    let region = request
        .region
        .as_ref()
        .map(|r| {
            let rank = r
                .rank
                .map_or("outside the top 10".to_string(), |k| format!("rank {k}"));
            format!(
                "region {}..{} interest {:.4} {rank}",
                format_point(&r.lower),
                format_point(&r.upper),
                r.interest
            )
        })
        .unwrap_or_else(|| "no region".to_string());
    let nearest = request
        .nearest_distance
        .map_or("nothing reached there yet".to_string(), |d| {
            format!("nearest reached {d:.3} away")
        });
    let ranked = request
        .filed
        .as_ref()
        .map(|f| {
            format!(
                "ranked by interest {:.4} ({} exploration ran it); ",
                f.interest,
                f.ran_as.label(&[])
            )
        })
        .unwrap_or_default();
    format!("why: {ranked}{:?} draw; {region}; {nearest}", request.mode)
}

/// What one kind of the teacher's answer would do: its size and where it lands, or why it
/// cannot be built.
fn preview_text(preview: &SuggestionPreview) -> String {
    match (preview.policy_size, preview.landing, &preview.problem) {
        (Some(size), Some(landing), _) => {
            format!("{size} primitives, lands {landing:.3} from the goal")
        }
        (Some(size), None, _) => format!("{size} primitives, reaches nothing in the goal's space"),
        (None, _, Some(problem)) => format!("cannot be built: {problem}"),
        (None, _, None) => "cannot be built".to_string(),
    }
}

/// The procedural teacher's suggestion: a procedure's steps or a pointing's points.
fn suggestion_text(suggestion: Option<&ScriptAnswer>) -> String {
    match suggestion {
        Some(ScriptAnswer::Procedure(steps)) => steps
            .iter()
            .map(|(n, p)| format!("{n} {}", format_point(p)))
            .collect::<Vec<_>>()
            .join(" | "),
        Some(ScriptAnswer::Pointing(points)) => points
            .iter()
            .map(|p| format_point(p))
            .collect::<Vec<_>>()
            .join(", "),
        _ => "none".to_string(),
    }
}

/// The form: its kind and the next point's tag, the points entered, then the check's
/// message or the preview.
fn form_lines(form: &Form, spaces: &[OutcomeSpace]) -> Vec<Line<'static>> {
    let kind = match form.kind {
        FormKind::Procedure => {
            let tag = spaces.get(form.tag).map_or("?", |sp| sp.name.as_str());
            format!("procedure · next point tagged {tag} (0-3)")
        }
        FormKind::Pointing => "pointing · touch points in order".to_string(),
    };
    let steps: Vec<String> = form
        .steps
        .iter()
        .enumerate()
        .map(|(i, (space, point))| {
            let name = spaces.get(*space).map_or("?", |sp| sp.name.as_str());
            match form.kind {
                FormKind::Procedure => format!("{}. {name} {}", i + 1, format_point(point)),
                FormKind::Pointing => format!("{}. {}", i + 1, format_point(point)),
            }
        })
        .collect();
    let half = form
        .half
        .map(|h| format!(" + first disk {}, click the second", format_point(&h)))
        .unwrap_or_default();
    let mut lines = vec![Line::from(vec![
        Span::styled(
            format!("{kind}: "),
            Style::default().add_modifier(Modifier::BOLD),
        ),
        Span::raw(if steps.is_empty() {
            "no point yet".to_string()
        } else {
            steps.join("  ")
        }),
        Span::raw(half),
    ])];
    if let Some(error) = &form.error {
        lines.push(Line::styled(error.clone(), Style::default().fg(ERROR)));
    } else if let Some(preview) = &form.preview {
        lines.push(Line::styled(
            preview.clone(),
            Style::default().fg(Color::LightGreen),
        ));
    }
    lines
}
