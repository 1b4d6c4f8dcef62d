//! Which key does what, per mode: a key becomes an action of its mode here and nowhere
//! else, and the help screen is written from these tables (`key_help.rs`), so the help and
//! the keys cannot disagree. What an action does is the model's business (`model.rs`, `form_keys.rs`);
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

#[cfg(test)]
mod tests {
    use super::*;
    use crate::console::key_help::key_label;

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
