//! Which key does what, per mode: a key becomes an action of its mode here and nowhere
//! else, and the help screen is written from these tables, so the help and the keys cannot
//! disagree. What an action does is the model's business (`model.rs`, `form_keys.rs`);
//! whether it can be done now (an answer with no request open) is decided there too.

use crate::console::message::Key;

/// What a key does over the panels.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum NormalAction {
    /// Pause, or resume.
    TogglePause,
    /// One episode, then pause.
    StepOnce,
    /// The next speed step up.
    Faster,
    /// The next speed step down.
    Slower,
    /// Open the form for an answer to the open request.
    Answer,
    /// Open the form filled with the procedural teacher's suggestion.
    AnswerWithSuggestion,
    /// Decline the open request (dismiss the chosen one of the inbox).
    Decline,
    /// Choose the next request of the inbox.
    NextRequest,
    /// Choose the previous request of the inbox.
    PreviousRequest,
    /// Open the form for an injected procedure.
    InjectProcedure,
    /// Open the form for an injected pointing.
    InjectPointing,
    /// The next request rule.
    CycleRule,
    /// Save into the run's save (asks for a path when there is none).
    Save,
    /// Save as: ask for a path.
    SaveAs,
    /// Load a save: ask for a path.
    Load,
    /// Quit (asks when episodes are unsaved).
    Quit,
    /// The help screen.
    Help,
    /// The command line.
    CommandLine,
    /// Focus the next panel.
    NextPanel,
    /// Focus the previous panel.
    PreviousPanel,
    /// Show this space (by index) on the interest map.
    ShowSpace(usize),
    /// The interest map's next strategy.
    NextStrategy,
    /// The interest map's previous strategy.
    PreviousStrategy,
    /// The interest map's next pair of dimensions.
    NextDimensions,
    /// The interest map's previous pair of dimensions.
    PreviousDimensions,
    /// The errors chart on a log scale, or back.
    ToggleLogScale,
    /// Clear the message line.
    ClearMessage,
}

/// What a key does in the answer or injection form.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum FormAction {
    /// Close the form (an open request stays open).
    Close,
    /// Decline the request being answered.
    Decline,
    /// Tag the next point with this space (0 to 3).
    Tag(usize),
    /// Switch between procedure and pointing.
    ToggleKind,
    /// Fill the form with the procedural teacher's suggestion.
    Suggestion,
    /// Add the crosshair's point.
    AddPoint,
    /// Remove the last point.
    RemoveLast,
    /// Move the crosshair by (x, y) steps.
    MoveCrosshair(i32, i32),
    /// Preview, or send what was previewed.
    Submit,
}

/// What a key does while a line is typed (the command line, a path).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum LineAction {
    /// Type this character.
    Type(char),
    /// Erase the last character.
    Erase,
    /// Erase the last word (Ctrl-W, as in a shell).
    EraseWord,
    /// Erase the whole line (Ctrl-U).
    Clear,
    /// Move the cursor one character left or right (-1, 1).
    Move(i8),
    /// Move the cursor to the start of the line.
    Home,
    /// Move the cursor to the end of the line.
    End,
    /// Run the line.
    Submit,
    /// Leave the line.
    Cancel,
}

/// The answer to a y / n question.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ConfirmAction {
    /// Yes.
    Yes,
    /// No.
    No,
}

/// A key and what it does.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Binding<A> {
    pub key: Key,
    /// What it does.
    pub action: A,
}

const fn bind<A>(key: Key, action: A) -> Binding<A> {
    Binding { key, action }
}

const fn char_key<A>(c: char, action: A) -> Binding<A> {
    Binding {
        key: Key::Char(c),
        action,
    }
}

/// The keys over the panels. The first key bound to an action is the one the help shows;
/// later ones are aliases (`=` for `+`, Ctrl-D for `d`).
pub const NORMAL_KEYS: &[Binding<NormalAction>] = &[
    char_key(' ', NormalAction::TogglePause),
    char_key('.', NormalAction::StepOnce),
    char_key('+', NormalAction::Faster),
    char_key('=', NormalAction::Faster),
    char_key('-', NormalAction::Slower),
    char_key('a', NormalAction::Answer),
    char_key('t', NormalAction::AnswerWithSuggestion),
    char_key('d', NormalAction::Decline),
    bind(Key::CtrlD, NormalAction::Decline),
    bind(Key::Down, NormalAction::NextRequest),
    bind(Key::Up, NormalAction::PreviousRequest),
    char_key('i', NormalAction::InjectProcedure),
    char_key('p', NormalAction::InjectPointing),
    char_key('r', NormalAction::CycleRule),
    char_key('s', NormalAction::Save),
    char_key('S', NormalAction::SaveAs),
    char_key('o', NormalAction::Load),
    char_key('q', NormalAction::Quit),
    char_key('?', NormalAction::Help),
    char_key(':', NormalAction::CommandLine),
    bind(Key::Tab, NormalAction::NextPanel),
    bind(Key::BackTab, NormalAction::PreviousPanel),
    char_key('1', NormalAction::ShowSpace(0)),
    char_key('2', NormalAction::ShowSpace(1)),
    char_key('3', NormalAction::ShowSpace(2)),
    char_key('4', NormalAction::ShowSpace(3)),
    char_key('5', NormalAction::ShowSpace(4)),
    char_key('[', NormalAction::PreviousStrategy),
    char_key(']', NormalAction::NextStrategy),
    char_key('<', NormalAction::PreviousDimensions),
    char_key('>', NormalAction::NextDimensions),
    char_key('l', NormalAction::ToggleLogScale),
    bind(Key::Esc, NormalAction::ClearMessage),
];

/// The keys of the form. Any other key does nothing there (a `q` does not quit).
pub const FORM_KEYS: &[Binding<FormAction>] = &[
    bind(Key::Esc, FormAction::Close),
    bind(Key::CtrlD, FormAction::Decline),
    char_key('0', FormAction::Tag(0)),
    char_key('1', FormAction::Tag(1)),
    char_key('2', FormAction::Tag(2)),
    char_key('3', FormAction::Tag(3)),
    char_key('p', FormAction::ToggleKind),
    char_key('t', FormAction::Suggestion),
    char_key(' ', FormAction::AddPoint),
    bind(Key::Backspace, FormAction::RemoveLast),
    bind(Key::Up, FormAction::MoveCrosshair(0, 1)),
    bind(Key::Down, FormAction::MoveCrosshair(0, -1)),
    bind(Key::Left, FormAction::MoveCrosshair(-1, 0)),
    bind(Key::Right, FormAction::MoveCrosshair(1, 0)),
    // Shift + arrow: five steps (5 cm).
    bind(Key::ShiftArrow(0, 1), FormAction::MoveCrosshair(0, 5)),
    bind(Key::ShiftArrow(0, -1), FormAction::MoveCrosshair(0, -5)),
    bind(Key::ShiftArrow(-1, 0), FormAction::MoveCrosshair(-5, 0)),
    bind(Key::ShiftArrow(1, 0), FormAction::MoveCrosshair(5, 0)),
    bind(Key::Enter, FormAction::Submit),
];

/// The keys of a y / n question; any other key leaves it asked.
pub const CONFIRM_KEYS: &[Binding<ConfirmAction>] = &[
    char_key('y', ConfirmAction::Yes),
    char_key('Y', ConfirmAction::Yes),
    char_key('n', ConfirmAction::No),
    char_key('N', ConfirmAction::No),
    bind(Key::Esc, ConfirmAction::No),
];

/// The keys that close the help screen.
pub const HELP_CLOSE_KEYS: [Key; 4] = [Key::Esc, Key::Char('?'), Key::Char('q'), Key::Enter];

/// What `key` does in a table of bindings.
pub fn action_of<A: Copy>(bindings: &[Binding<A>], key: Key) -> Option<A> {
    bindings.iter().find(|b| b.key == key).map(|b| b.action)
}

/// What `key` does while a line is typed: every printable character types itself.
pub fn line_action(key: Key) -> Option<LineAction> {
    match key {
        Key::Esc => Some(LineAction::Cancel),
        Key::Enter => Some(LineAction::Submit),
        Key::Backspace => Some(LineAction::Erase),
        Key::CtrlW => Some(LineAction::EraseWord),
        Key::CtrlU => Some(LineAction::Clear),
        Key::Left => Some(LineAction::Move(-1)),
        Key::Right => Some(LineAction::Move(1)),
        Key::Home => Some(LineAction::Home),
        Key::End => Some(LineAction::End),
        Key::Char(c) => Some(LineAction::Type(c)),
        _ => None,
    }
}

/// Applies an editing action to a typed line whose cursor stands `back` characters before
/// its end (0: at the end, where typing appends); `Submit` and `Cancel` leave both.
pub fn edit_line(text: &mut String, back: &mut usize, action: LineAction) {
    let length = text.chars().count();
    *back = (*back).min(length);
    // The cursor's byte offset.
    let at = text
        .char_indices()
        .nth(length - *back)
        .map_or(text.len(), |(i, _)| i);
    match action {
        LineAction::Type(c) => text.insert(at, c),
        LineAction::Erase => {
            if let Some((i, _)) = text[..at].char_indices().next_back() {
                text.replace_range(i..at, "");
            }
        }
        LineAction::EraseWord => {
            let kept = text[..at]
                .trim_end()
                .trim_end_matches(|c: char| !c.is_whitespace())
                .len();
            text.replace_range(kept..at, "");
        }
        LineAction::Clear => {
            text.clear();
            *back = 0;
        }
        LineAction::Move(step) => {
            *back = if step < 0 {
                (*back + 1).min(length)
            } else {
                back.saturating_sub(1)
            };
        }
        LineAction::Home => *back = length,
        LineAction::End => *back = 0,
        LineAction::Submit | LineAction::Cancel => {}
    }
}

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

    #[test]
    fn no_key_is_bound_twice_in_a_mode() {
        fn unique<A>(bindings: &[Binding<A>]) {
            for (i, b) in bindings.iter().enumerate() {
                assert!(
                    bindings[..i].iter().all(|earlier| earlier.key != b.key),
                    "{} bound twice",
                    key_label(b.key)
                );
            }
        }
        unique(NORMAL_KEYS);
        unique(FORM_KEYS);
        unique(CONFIRM_KEYS);
    }
}
