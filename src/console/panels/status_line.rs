//! The status line: scenario, algorithm, seed, what the learner is doing, episodes and
//! speed, time left, the last save, the request mode and countdown.

use ratatui::Frame;
use ratatui::layout::Rect;
use ratatui::style::{Color, Modifier, Style};
use ratatui::text::{Line, Span};
use ratatui::widgets::Paragraph;

use crate::console::model::{Model, rule_label};
use crate::console::panels::palette::WAITING;
use crate::console::snapshot::RunState;
use crate::learner::Strategy;

/// Draws the status line into `area` (one row).
pub fn draw(frame: &mut Frame, area: Rect, model: &Model) {
    let s = &model.snapshot;
    let state_style = match s.state {
        RunState::Waiting => Style::default().fg(Color::Black).bg(WAITING),
        RunState::Paused => Style::default().fg(Color::Black).bg(Color::Gray),
        RunState::Finished => Style::default().fg(Color::Black).bg(Color::Green),
        RunState::Evaluating => Style::default().fg(Color::Black).bg(Color::Cyan),
        RunState::Running => Style::default().fg(Color::Black).bg(Color::LightGreen),
    }
    .add_modifier(Modifier::BOLD);
    let speed = s
        .speed
        .or(model.speed)
        .map(|v| format!(" x {v}"))
        .unwrap_or_default();
    let done = s.episodes.min(s.budget);
    let bar_width = 10usize;
    let filled = (done * bar_width).checked_div(s.budget).unwrap_or(0);
    let bar = format!("[{}{}]", "#".repeat(filled), "-".repeat(bar_width - filled));
    let eta =
        if s.episodes_per_second > 0.0 && s.budget > s.episodes && s.state == RunState::Running {
            let seconds = ((s.budget - s.episodes) as f64 / s.episodes_per_second) as u64;
            format!(" | ETA {}:{:02}", seconds / 60, seconds % 60)
        } else {
            String::new()
        };
    let saved = match s.saved_ago_s {
        Some(ago) => format!(" | saved {} ago", duration(ago)),
        None => " | not saved yet".to_string(),
    };
    let countdown = match (model.countdown.left(), &s.request) {
        (Some(left), Some(_)) => format!(
            " {:.0}s{}",
            left.max(0.0),
            if model.typing() { " (paused)" } else { "" }
        ),
        _ => String::new(),
    };
    let inbox = if s.request.is_none() && s.strategy_ids.contains(&Strategy::OperatorPolicy) {
        format!(" | inbox {}", s.inbox.len())
    } else {
        String::new()
    };
    let line = Line::from(vec![
        Span::styled(
            format!(" {} · {} · seed {} ", s.scenario, s.algorithm, s.seed),
            Style::default().add_modifier(Modifier::BOLD),
        ),
        Span::raw("| "),
        Span::styled(format!(" {}{speed} ", s.state.label()), state_style),
        Span::raw(format!(
            " | ep {}/{} {bar} | {:.0} ep/s{eta}{saved}{inbox} | requests: {}{countdown}",
            group(s.episodes),
            group(s.budget),
            s.episodes_per_second,
            rule_label(&s.rule)
        )),
    ]);
    frame.render_widget(Paragraph::new(line), area);
}

/// 12345 as "12,345".
pub fn group(n: usize) -> String {
    let digits = n.to_string();
    let mut out = String::new();
    for (i, c) in digits.chars().enumerate() {
        if i > 0 && (digits.len() - i).is_multiple_of(3) {
            out.push(',');
        }
        out.push(c);
    }
    out
}

fn duration(seconds: f64) -> String {
    let s = seconds.max(0.0) as u64;
    if s < 60 {
        format!("{s}s")
    } else {
        format!("{}:{:02}", s / 60, s % 60)
    }
}
