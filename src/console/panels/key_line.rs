//! The bottom rows: the message or the line being typed, then the keys.

use ratatui::Frame;
use ratatui::layout::Rect;
use ratatui::style::{Color, Style};
use ratatui::text::{Line, Span};
use ratatui::widgets::{Paragraph, Wrap};

use crate::console::mode::{Confirm, Mode, PathPurpose};
use crate::console::model::{Model, rule_label};
use crate::console::panels::palette::ERROR;

/// The keys of the normal mode, as the bottom row shows them.
pub const KEYS: &str = "space pause  . step  +/- speed  a answer  d decline  t teacher  i/p inject  r requests  s save  S save as  o load  q quit  ? help  : command";

/// The same keys for the reduced layout.
pub const KEYS_SHORT: &str =
    "spc pause . step +- speed a answer d decline i/p inject s save q quit ? help";

/// Rows the message (or the typed line with its error) takes at `width`, wrapped: 1 to
/// [`MESSAGE_ROWS`], so a long error reads whole instead of running off the screen.
pub fn message_rows(model: &Model, width: u16) -> u16 {
    let rows = Paragraph::new(message_line(model))
        .wrap(Wrap { trim: false })
        .line_count(width);
    u16::try_from(rows)
        .unwrap_or(MESSAGE_ROWS)
        .clamp(1, MESSAGE_ROWS)
}

/// The most rows the message takes.
pub const MESSAGE_ROWS: u16 = 3;

/// Draws the message rows into `message` and the key row into `keys`.
pub fn draw(frame: &mut Frame, message: Rect, keys: Rect, model: &Model) {
    frame.render_widget(
        Paragraph::new(message_line(model)).wrap(Wrap { trim: false }),
        message,
    );
    draw_keys(frame, keys, model);
}

/// The message, the line being typed or the question asked.
fn message_line(model: &Model) -> Line<'static> {
    match &model.mode {
        Mode::CommandLine(text, error) => typed(":", text, model.cursor_back, error.as_deref()),
        Mode::Path(purpose, text, error) => {
            let prompt = match purpose {
                PathPurpose::SaveAs => "save as: ",
                PathPurpose::Load => "load: ",
            };
            typed(prompt, text, model.cursor_back, error.as_deref())
        }
        Mode::RuleMenu => Line::from(format!(
            "requests (now {}): a ask me · 1-4 a procedural teacher's rule (its suggestion answers each request) · d decline all · Esc keeps it",
            rule_label(&model.snapshot.rule)
        )),
        Mode::Confirm(Confirm::Quit) => Line::from(format!(
            "quit? the {} episodes not saved yet are saved, evaluated and drawn first: y (or q) quits, n stays",
            model.snapshot.unsaved
        )),
        Mode::Confirm(Confirm::Load(request)) => Line::from(format!(
            "load {}{} and leave this run ({} episodes since its last save; it is saved first)? y / n",
            request.path.display(),
            if request.accept_changed {
                ", accepting its world's changes,"
            } else {
                ""
            },
            model.snapshot.unsaved
        )),
        _ => match &model.message {
            Some((text, true)) => {
                Line::from(Span::styled(text.clone(), Style::default().fg(ERROR)))
            }
            Some((text, false)) => Line::from(text.clone()),
            None => Line::from(""),
        },
    }
}

/// The keys of the mode, on the last row.
fn draw_keys(frame: &mut Frame, keys: Rect, model: &Model) {
    let keys_text = match &model.mode {
        Mode::Form(_) => {
            "click or space: add a point  0-3 tag  arrows crosshair (Shift 5 cm)  Backspace remove  Enter preview, Enter again send  p procedure/pointing  t teacher  Esc close"
        }
        Mode::CommandLine(..) | Mode::Path(..) => {
            "Enter run  Backspace erase  Ctrl-W a word  Ctrl-U the line  Home End arrows move  Esc cancel"
        }
        Mode::Confirm(_) => "y yes  n no",
        Mode::RuleMenu => "a ask me  1-4 a teacher's rule  d decline all  Esc keep",
        Mode::Help => "Esc or ? closes the help",
        Mode::Normal if keys.width < 140 => KEYS_SHORT,
        Mode::Normal => KEYS,
    };
    frame.render_widget(
        Paragraph::new(Line::styled(keys_text, Style::default().fg(Color::Gray))),
        keys,
    );
}

/// A typed line with its cursor: `_` at the end, else the character under it reversed.
fn typed(prompt: &str, text: &str, back: usize, error: Option<&str>) -> Line<'static> {
    let chars: Vec<char> = text.chars().collect();
    let at = chars.len() - back.min(chars.len());
    let before: String = chars[..at].iter().collect();
    let mut spans = vec![Span::raw(format!("{prompt}{before}"))];
    match chars.get(at) {
        Some(under) => {
            spans.push(Span::styled(
                under.to_string(),
                Style::default().add_modifier(ratatui::style::Modifier::REVERSED),
            ));
            spans.push(Span::raw(chars[at + 1..].iter().collect::<String>()));
        }
        None => spans.push(Span::styled("_", Style::default().fg(Color::Gray))),
    }
    if let Some(error) = error {
        spans.push(Span::styled(
            format!("   {error}"),
            Style::default().fg(ERROR),
        ));
    }
    Line::from(spans)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::console::keymap::{NORMAL_KEYS, NormalAction, action_of};
    use crate::console::message::Key;

    /// The bottom row's entries, as (keys, word): `+/- speed` is `+` and `-`.
    fn entries(row: &str) -> Vec<(Vec<Key>, String)> {
        let words: Vec<&str> = row.split_whitespace().collect();
        words
            .chunks(2)
            .map(|pair| {
                let keys = match pair[0] {
                    "space" | "spc" => vec![Key::Char(' ')],
                    "+-" => vec![Key::Char('+'), Key::Char('-')],
                    keys => keys
                        .split('/')
                        .filter_map(|k| k.chars().next())
                        .map(Key::Char)
                        .collect(),
                };
                (keys, pair.get(1).copied().unwrap_or_default().to_string())
            })
            .collect()
    }

    #[test]
    fn every_key_the_bottom_row_names_does_what_it_says() {
        let meaning = |word: &str| -> Vec<NormalAction> {
            match word {
                "pause" => vec![NormalAction::TogglePause],
                "step" => vec![NormalAction::StepOnce],
                "speed" => vec![NormalAction::Faster, NormalAction::Slower],
                "answer" => vec![NormalAction::Answer],
                "decline" => vec![NormalAction::Decline],
                "teacher" => vec![NormalAction::AnswerWithSuggestion],
                "inject" => vec![NormalAction::InjectProcedure, NormalAction::InjectPointing],
                "requests" => vec![NormalAction::CycleRule],
                "save" => vec![NormalAction::Save, NormalAction::SaveAs],
                "load" => vec![NormalAction::Load],
                "quit" => vec![NormalAction::Quit],
                "help" => vec![NormalAction::Help],
                "command" => vec![NormalAction::CommandLine],
                other => panic!("the bottom row says `{other}`, which no test knows"),
            }
        };
        let long = KEYS.replace("save as", "save-as");
        for row in [long.as_str(), KEYS_SHORT] {
            for (keys, word) in entries(row) {
                let word = if word == "save-as" { "save" } else { &word };
                for key in keys {
                    let action = action_of(NORMAL_KEYS, key);
                    assert!(
                        action.is_some_and(|a| meaning(word).contains(&a)),
                        "`{word}` in the bottom row: {key:?} does {action:?}"
                    );
                }
            }
        }
    }
}
