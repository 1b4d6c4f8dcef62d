//! The help screen (`?`): every key (written from the keymap, so it says what the keys
//! do), the form, the command line, the mouse.

use ratatui::Frame;
use ratatui::layout::Rect;
use ratatui::text::Line;
use ratatui::widgets::{Block, Clear, Paragraph, Wrap};

use crate::console::key_help::help_lines;

/// The help below the key lines: the form, the command line, the coordinates.
pub const MORE_HELP: [&str; 17] = [
    "",
    "In the form: click the table map (or move the crosshair with the arrows",
    "and press space) to add a point tagged with its space (0-3; Omega3 takes",
    "two points); Backspace removes the last; Enter previews, Enter again",
    "sends; p switches procedure / pointing; Esc closes (the request stays).",
    "",
    "Command line (the operator-script vocabulary):",
    "  :inject procedure omega1 X Y | omega2 X Y    :inject pointing X Y [X Y ...]",
    "  :answer procedure ...   :answer pointing ...   :decline",
    "  :rule ask|decline|teacher N   :budget N   :speed N|max",
    "  :save [PATH]   :load PATH [--accept-changed]   :quit",
    "",
    "Table coordinates are metres from the table's centre; the pointer's",
    "are shown under the map. Every action is journaled into the run",
    "folder's operator_journal.ron: `sgim run SCENARIO --operator` it to",
    "replay this session exactly.",
    "",
];

/// The whole help, one line per entry: the keys, written from the keymap, then the rest.
pub fn help_text() -> Vec<String> {
    let mut lines = help_lines();
    lines.extend(MORE_HELP.iter().map(|line| line.to_string()));
    lines
}

/// Draws the help over `area`.
pub fn draw(frame: &mut Frame, area: Rect) {
    let width = area.width.min(84);
    let text = help_text();
    let height = area.height.min(text.len() as u16 + 2);
    let popup = Rect {
        x: area.x + (area.width - width) / 2,
        y: area.y + (area.height - height) / 2,
        width,
        height,
    };
    frame.render_widget(Clear, popup);
    let lines: Vec<Line> = text.into_iter().map(Line::from).collect();
    frame.render_widget(
        Paragraph::new(lines)
            .block(Block::bordered().title(" Help · Esc closes "))
            .wrap(Wrap { trim: false }),
        popup,
    );
}
