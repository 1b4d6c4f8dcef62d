//! The help screen (`?`): every key, the command line, the mouse.

use ratatui::Frame;
use ratatui::layout::Rect;
use ratatui::text::Line;
use ratatui::widgets::{Block, Clear, Paragraph, Wrap};

/// The help text, one line per entry.
pub const HELP: [&str; 30] = [
    "space   pause / resume            .   one episode, then pause",
    "+ -     speed steps (1/s ... 1000/s, max)",
    "a       answer the open request   d   decline it (Ctrl-D too)",
    "t       the form filled with the procedural teacher's suggestion",
    "i       inject a procedure        p   inject a pointing policy",
    "r       requests: ask me, a teacher's rule (1-4), decline all",
    "s       save                      S   save as",
    "o       load a save (asks before leaving unsaved episodes)",
    "q       quit (asks when episodes are unsaved; a second q forces)",
    "Tab     next panel                1-5 space of the interest map",
    "[ ]     strategy of the interest map (best over strategies first)",
    "< >     the two dimensions drawn  l   log scale of the errors",
    "?       this help                 :   command line",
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
    "  :save [PATH]   :load PATH   :quit",
    "",
    "Table coordinates are metres from the table's centre; the pointer's",
    "are shown under the map. Every action is journaled into the run",
    "folder's operator_journal.ron: `sgim run SCENARIO --operator` it to",
    "replay this session exactly.",
    "",
];

/// Draws the help over `area`.
pub fn draw(frame: &mut Frame, area: Rect) {
    let width = area.width.min(84);
    let height = area.height.min(HELP.len() as u16 + 2);
    let popup = Rect {
        x: area.x + (area.width - width) / 2,
        y: area.y + (area.height - height) / 2,
        width,
        height,
    };
    frame.render_widget(Clear, popup);
    let lines: Vec<Line> = HELP.iter().map(|l| Line::from(*l)).collect();
    frame.render_widget(
        Paragraph::new(lines)
            .block(Block::bordered().title(" Help · Esc closes "))
            .wrap(Wrap { trim: false }),
        popup,
    );
}
