//! How the event log and the form say what happened: one sentence per session event and per
//! preview, from the event alone and the names of the spaces. What the model does on an
//! event (a message, the form's error) is the model's; the words are here.

use crate::console::panels::point_text;
use crate::learner::Departure;
use crate::session::answer_effect::{AnswerEffect, Novelty};
use crate::session::answer_preview::AnswerPreview;
use crate::session::{DeclinedBy, EpisodeReport, SessionEvent};
use crate::space::OutcomeSpace;

/// The log line of a session event.
pub fn session_line(event: &SessionEvent, spaces: &[OutcomeSpace]) -> String {
    match event {
        SessionEvent::Episode(report) => episode_line(report, spaces),
        SessionEvent::RequestOpened(view) => format!(
            "request at episode {}: {} goal {} in {}",
            view.episode,
            view.strategy_name,
            point_text(&view.request.goal.point),
            view.space_name
        ),
        SessionEvent::RequestFiled(view) => format!(
            "request #{} filed: {} goal {} in {}",
            view.id().unwrap_or_default(),
            view.strategy_name,
            point_text(&view.request.goal.point),
            view.space_name
        ),
        SessionEvent::RequestLeft { id, departure } => departure_line(*id, *departure),
        SessionEvent::Answered { episode } => format!("answered: episode {episode}"),
        SessionEvent::AnswerLanded(effect) => answer_line(effect, spaces),
        SessionEvent::Declined(DeclinedBy::Operator) => "declined".to_string(),
        SessionEvent::Declined(DeclinedBy::Rule) => "declined by the rule".to_string(),
        SessionEvent::Declined(DeclinedBy::Refused) => {
            "the rule's answer was refused; declined".to_string()
        }
        SessionEvent::Injected { episode } => format!("injected: episode {episode}"),
        SessionEvent::Evaluated(evaluation) => format!(
            "evaluated at {}: global error {:.4}",
            evaluation.episode, evaluation.global
        ),
        SessionEvent::Saved(report) => format!(
            "saved {} ({} episodes)",
            report.path.display(),
            report.episodes
        ),
        SessionEvent::RuleChanged => "request rule changed".to_string(),
        SessionEvent::BudgetChanged(budget) => format!("budget now {budget}"),
        SessionEvent::Error(message) => format!("error: {message}"),
        SessionEvent::Finished => "finished".to_string(),
    }
}

/// What an answer's episode did: where it landed against the goal, each space it reached
/// (new to the learner or already known), and its region's interest before and after.
fn answer_line(effect: &AnswerEffect, spaces: &[OutcomeSpace]) -> String {
    let name = |space: usize| spaces.get(space).map_or("?", |s| s.name.as_str());
    let landed = match effect.goal_distance {
        Some(d) => format!("landed {d:.3} from the goal in {}", name(effect.space)),
        None => format!("missed {}", name(effect.space)),
    };
    let reached: Vec<String> = effect
        .reached
        .iter()
        .map(|(space, novelty)| {
            let what = match novelty {
                Novelty::NewSpace => "first time".to_string(),
                Novelty::New(d) => format!("new, {d:.3} from the nearest known"),
                Novelty::Known(_) => "known".to_string(),
            };
            format!("{} ({what})", name(*space))
        })
        .collect();
    let reached = if reached.is_empty() {
        "reached nothing".to_string()
    } else {
        format!("reached {}", reached.join(", "))
    };
    let interest = effect
        .interest
        .map(|(before, after)| format!("; region interest {before:.4} -> {after:.4}"))
        .unwrap_or_default();
    format!(
        "answer's episode {}: {landed}; {reached}{interest}",
        effect.episode
    )
}

/// Why a request left the inbox, as the log says it.
fn departure_line(id: usize, departure: Departure) -> String {
    match departure {
        Departure::Expired => format!("request #{id} expired unanswered"),
        Departure::PushedOut => format!("request #{id} left the full inbox (ranked lowest)"),
        Departure::Replaced(by) => format!("request #{id} replaced by #{by} (same region)"),
        Departure::Answered => format!("request #{id} answered"),
        Departure::Dismissed => format!("request #{id} dismissed"),
    }
}

/// An episode as the log tells it: its strategy, its size, what it reached and how far from
/// its goal.
fn episode_line(report: &EpisodeReport, spaces: &[OutcomeSpace]) -> String {
    let reached: Vec<String> = report
        .outcomes
        .iter()
        .enumerate()
        .filter_map(|(i, point)| {
            let name = spaces.get(i).map_or("?", |s| s.name.as_str());
            point
                .as_ref()
                .map(|point| format!("{name} {}", point_text(point)))
        })
        .collect();
    let distance = report
        .goal_distance
        .map(|d| format!(", {d:.3} from the goal"))
        .unwrap_or_default();
    format!(
        "episode {} ({}, {} primitives): {}{distance}",
        report.number,
        report.strategy_name,
        report.policy_size,
        if reached.is_empty() {
            "nothing reached".to_string()
        } else {
            reached.join(", ")
        }
    )
}

/// The form's line for a preview: the policy's size and, for a procedure, where each step
/// was adapted to.
pub fn preview_line(preview: &AnswerPreview) -> String {
    let steps: Vec<String> = preview
        .steps
        .iter()
        .map(|s| format!("{} (off by {:.3})", point_text(&s.adapted), s.distance))
        .collect();
    let adapted = if steps.is_empty() {
        String::new()
    } else {
        format!("; adapted to {}", steps.join(" | "))
    };
    format!(
        "policy of {} primitives{adapted}; Enter sends",
        preview.policy_size
    )
}
