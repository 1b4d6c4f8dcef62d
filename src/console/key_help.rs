//! The help screen's key lines, written from the key tables of `keymap.rs`: each entry's
//! label is the first key bound to each of its actions, so the help names the keys that
//! do what it says.

use crate::console::keymap::{NORMAL_KEYS, NormalAction};
use crate::console::message::Key;

/// One entry of the help: actions that share a line of explanation.
#[derive(Clone, Copy, Debug)]
pub struct HelpEntry {
    /// The actions, whose first keys make the entry's label.
    pub actions: &'static [NormalAction],
    /// What they do.
    pub text: &'static str,
}

const fn entry(actions: &'static [NormalAction], text: &'static str) -> HelpEntry {
    HelpEntry { actions, text }
}

/// The help's key lines: one or two entries a line.
pub const NORMAL_HELP: &[&[HelpEntry]] = &[
    &[
        entry(&[NormalAction::TogglePause], "pause / resume"),
        entry(&[NormalAction::StepOnce], "one episode, then pause"),
    ],
    &[entry(
        &[NormalAction::Faster, NormalAction::Slower],
        "speed steps (1/s ... 1000/s, max)",
    )],
    &[entry(
        &[NormalAction::PreviousRequest, NormalAction::NextRequest],
        "choose a request of the inbox (or click it)",
    )],
    &[
        entry(&[NormalAction::Answer], "answer the chosen request"),
        entry(
            &[NormalAction::Decline],
            "dismiss / decline it (Ctrl-D too)",
        ),
    ],
    &[entry(
        &[NormalAction::AnswerWithSuggestion],
        "the form filled with the teacher's suggestion (the kind landing nearer)",
    )],
    &[
        entry(&[NormalAction::InjectProcedure], "inject a procedure"),
        entry(&[NormalAction::InjectPointing], "inject a pointing policy"),
    ],
    &[entry(
        &[NormalAction::CycleRule],
        "requests menu: a ask me, 1-4 a teacher's rule, d decline all",
    )],
    &[
        entry(&[NormalAction::Save], "save"),
        entry(&[NormalAction::SaveAs], "save as"),
    ],
    &[entry(
        &[NormalAction::Load],
        "load a save (asks before leaving unsaved episodes)",
    )],
    &[entry(
        &[NormalAction::Quit],
        "quit, saving first (asks if unsaved: q q); q again: at once",
    )],
    &[
        entry(&[NormalAction::NextPanel], "next panel"),
        entry(
            &[
                NormalAction::ShowSpace(0),
                NormalAction::ShowSpace(1),
                NormalAction::ShowSpace(2),
                NormalAction::ShowSpace(3),
                NormalAction::ShowSpace(4),
            ],
            "space of the interest map",
        ),
    ],
    &[entry(
        &[NormalAction::PreviousStrategy, NormalAction::NextStrategy],
        "strategy of the interest map (best over strategies first)",
    )],
    &[
        entry(
            &[
                NormalAction::PreviousDimensions,
                NormalAction::NextDimensions,
            ],
            "the two dimensions drawn",
        ),
        entry(&[NormalAction::ToggleLogScale], "log scale of the errors"),
    ],
    &[
        entry(&[NormalAction::Help], "this help"),
        entry(&[NormalAction::CommandLine], "command line"),
    ],
];

/// Actions bound to a key that the help leaves out, each an alias of a listed one: Shift-Tab
/// goes back through the panels Tab goes forward through, Esc clears the message.
pub const UNLISTED: [NormalAction; 2] = [NormalAction::PreviousPanel, NormalAction::ClearMessage];

fn arrow_name(dx: i8, dy: i8) -> &'static str {
    match (dx, dy) {
        (0, 1) => "Up",
        (0, _) => "Down",
        (-1, _) => "Left",
        _ => "Right",
    }
}

/// A key as the help names it.
pub fn key_label(key: Key) -> String {
    match key {
        Key::Char(' ') => "space".to_string(),
        Key::Char(c) => c.to_string(),
        Key::Enter => "Enter".to_string(),
        Key::Esc => "Esc".to_string(),
        Key::Backspace => "Backspace".to_string(),
        Key::Tab => "Tab".to_string(),
        Key::BackTab => "Shift-Tab".to_string(),
        Key::Up => "Up".to_string(),
        Key::Down => "Down".to_string(),
        Key::Left => "Left".to_string(),
        Key::Right => "Right".to_string(),
        Key::CtrlC => "Ctrl-C".to_string(),
        Key::CtrlD => "Ctrl-D".to_string(),
        Key::CtrlU => "Ctrl-U".to_string(),
        Key::PageUp => "PageUp".to_string(),
        Key::PageDown => "PageDown".to_string(),
        Key::Home => "Home".to_string(),
        Key::End => "End".to_string(),
        Key::ShiftArrow(dx, dy) => format!("Shift-{}", arrow_name(dx, dy)),
        Key::CtrlW => "Ctrl-W".to_string(),
    }
}

/// The label of an entry: the first key of each of its actions, joined by spaces, or as a
/// range (`1-5`) when they are more than two characters in a row.
pub fn entry_label(entry: &HelpEntry) -> String {
    let keys: Vec<Key> = entry
        .actions
        .iter()
        .filter_map(|action| {
            NORMAL_KEYS
                .iter()
                .find(|b| b.action == *action)
                .map(|b| b.key)
        })
        .collect();
    let chars: Vec<char> = keys
        .iter()
        .filter_map(|k| match k {
            Key::Char(c) => Some(*c),
            _ => None,
        })
        .collect();
    let consecutive = chars.len() == keys.len()
        && chars.len() > 2
        && chars.windows(2).all(|w| w[1] as u32 == w[0] as u32 + 1);
    match (consecutive, chars.first(), chars.last()) {
        (true, Some(first), Some(last)) => format!("{first}-{last}"),
        _ => keys
            .iter()
            .map(|k| key_label(*k))
            .collect::<Vec<_>>()
            .join(" "),
    }
}

/// The help's key lines, as the help screen shows them: each label in a column of 8, the
/// first entry's text in one of 26, the second's label in one of 4.
pub fn help_lines() -> Vec<String> {
    NORMAL_HELP
        .iter()
        .map(|line| match line {
            [only] => format!("{:<8}{}", entry_label(only), only.text),
            [first, second, ..] => format!(
                "{:<8}{:<26}{:<4}{}",
                entry_label(first),
                first.text,
                entry_label(second),
                second.text
            ),
            [] => String::new(),
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::console::keymap::action_of;

    #[test]
    fn every_bound_action_is_in_the_help_or_named_as_an_alias() {
        let listed: Vec<NormalAction> = NORMAL_HELP
            .iter()
            .flat_map(|line| line.iter())
            .flat_map(|entry| entry.actions.iter().copied())
            .collect();
        for binding in NORMAL_KEYS {
            assert!(
                listed.contains(&binding.action) || UNLISTED.contains(&binding.action),
                "{:?} ({}) is bound but not in the help",
                binding.action,
                key_label(binding.key)
            );
        }
        for action in &listed {
            assert!(
                NORMAL_KEYS.iter().any(|b| b.action == *action),
                "the help lists {action:?}, which no key does"
            );
        }
    }

    #[test]
    fn each_help_label_names_keys_that_do_what_its_entry_says() {
        for entry in NORMAL_HELP.iter().flat_map(|line| line.iter()) {
            let label = entry_label(entry);
            let keys: Vec<Key> = if let Some((first, last)) = label.split_once('-')
                && first.len() == 1
                && last.len() == 1
            {
                let (a, b) = (first.chars().next().unwrap(), last.chars().next().unwrap());
                (a..=b).map(Key::Char).collect()
            } else {
                label
                    .split(' ')
                    .map(|word| match word {
                        "space" => Key::Char(' '),
                        "Tab" => Key::Tab,
                        "Up" => Key::Up,
                        "Down" => Key::Down,
                        one => Key::Char(one.chars().next().unwrap()),
                    })
                    .collect()
            };
            for key in keys {
                let action = action_of(NORMAL_KEYS, key);
                assert!(
                    action.is_some_and(|a| entry.actions.contains(&a)),
                    "help `{label}` ({}): {} does {action:?}",
                    entry.text,
                    key_label(key)
                );
            }
        }
    }
}
