//! The console's screen: the full layout from 140 x 40 (made for 160 x 50), a reduced one
//! from 80 x 24 (the map and one switchable panel), and below that a message with the size
//! needed. Drawing reads the model and returns only where the map went.

use ratatui::Frame;
use ratatui::layout::{Constraint, Layout, Rect};
use ratatui::style::{Color, Style};
use ratatui::widgets::{Block, Paragraph, Wrap};

use crate::console::mode::{Mode, Panel};
use crate::console::model::Model;
use crate::console::panels::palette::ERROR;
use crate::console::panels::{
    error_chart, event_log, help_screen, interest_map, key_line, request_prompt, status_line,
    strategy_panel, table_map,
};

/// The smallest terminal the console draws in.
pub const MIN_SIZE: (u16, u16) = (80, 24);
/// The smallest terminal of the full layout.
pub const FULL_SIZE: (u16, u16) = (140, 40);

/// Where the parts a mouse acts on went, for hit-testing.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct Drawn {
    /// The table map's inner area.
    pub map: Option<Rect>,
    /// The inbox's list.
    pub inbox: Option<Rect>,
}

/// Draws the whole screen from the model, which it never changes; returns where the table
/// map's inner area and the inbox's list went (none when not drawn), for mouse
/// hit-testing.
pub fn draw(frame: &mut Frame, model: &Model) -> Drawn {
    let area = frame.area();
    if area.width < MIN_SIZE.0 || area.height < MIN_SIZE.1 {
        too_small(frame, area);
        return Drawn::default();
    }
    let [status, body, message, keys] = Layout::vertical([
        Constraint::Length(1),
        Constraint::Min(1),
        Constraint::Length(key_line::message_rows(model, area.width)),
        Constraint::Length(1),
    ])
    .areas(area);
    status_line::draw(frame, status, model);
    let drawn = if area.width >= FULL_SIZE.0 && area.height >= FULL_SIZE.1 {
        full(frame, body, model)
    } else {
        reduced(frame, body, model)
    };
    key_line::draw(frame, message, keys, model);
    if let Some(panic) = model.snapshot.panic.clone() {
        let text = format!("the learner stopped: {panic}\nthe last save is kept; q quits");
        let popup = centred(body, 70, 5);
        frame.render_widget(ratatui::widgets::Clear, popup);
        frame.render_widget(
            Paragraph::new(text)
                .wrap(Wrap { trim: true })
                .style(Style::default().fg(ERROR))
                .block(Block::bordered().title(" Error ")),
            popup,
        );
    }
    if model.mode == Mode::Help {
        help_screen::draw(frame, body);
    }
    drawn
}

/// The full layout: the map, the interest map and the strategies above; the errors chart,
/// the operator's panel (when the learner asks or a form is open) and the event log below,
/// side by side, so the chart stays in sight while the operator answers.
fn full(frame: &mut Frame, body: Rect, model: &Model) -> Drawn {
    let [top, bottom] =
        Layout::vertical([Constraint::Percentage(64), Constraint::Percentage(36)]).areas(body);
    let [map, interest, strategies] = Layout::horizontal([
        Constraint::Percentage(38),
        Constraint::Percentage(34),
        Constraint::Percentage(28),
    ])
    .areas(top);
    let prompt = request_prompt::shown(model);
    let [errors, operator, log] = Layout::horizontal(if prompt {
        [
            Constraint::Percentage(38),
            Constraint::Percentage(37),
            Constraint::Percentage(25),
        ]
    } else {
        [
            Constraint::Percentage(60),
            Constraint::Percentage(0),
            Constraint::Percentage(40),
        ]
    })
    .areas(bottom);
    let panel = model.panel;
    let map_area = table_map::draw(frame, map, model, false);
    interest_map::draw(frame, interest, model, panel == Panel::Interest);
    strategy_panel::draw(frame, strategies, model, panel == Panel::Strategies);
    error_chart::draw(frame, errors, model, panel == Panel::Errors);
    let inbox = prompt
        .then(|| request_prompt::draw(frame, operator, model, false))
        .flatten();
    event_log::draw(frame, log, model, panel == Panel::Log);
    Drawn {
        map: map_area,
        inbox,
    }
}

/// The reduced layout: the map and one switchable panel, the operator's panel as a strip
/// below them.
fn reduced(frame: &mut Frame, body: Rect, model: &Model) -> Drawn {
    let prompt = request_prompt::shown(model);
    let [main, strip] = Layout::vertical([
        Constraint::Min(1),
        Constraint::Length(if prompt { 7 } else { 0 }),
    ])
    .areas(body);
    let [map, side] =
        Layout::horizontal([Constraint::Percentage(50), Constraint::Percentage(50)]).areas(main);
    let map_area = table_map::draw(frame, map, model, false);
    match model.panel {
        Panel::Interest => interest_map::draw(frame, side, model, true),
        Panel::Strategies => strategy_panel::draw(frame, side, model, true),
        Panel::Errors => error_chart::draw(frame, side, model, true),
        Panel::Log => event_log::draw(frame, side, model, true),
    }
    let inbox = prompt
        .then(|| request_prompt::draw(frame, strip, model, true))
        .flatten();
    Drawn {
        map: map_area,
        inbox,
    }
}

fn too_small(frame: &mut Frame, area: Rect) {
    let text = format!(
        "sgim needs a terminal of at least {} x {} (this one is {} x {})",
        MIN_SIZE.0, MIN_SIZE.1, area.width, area.height
    );
    let height = 3.min(area.height);
    let popup = Rect {
        x: area.x,
        y: area.y + (area.height - height) / 2,
        width: area.width,
        height,
    };
    frame.render_widget(
        Paragraph::new(text)
            .wrap(Wrap { trim: true })
            .style(Style::default().fg(Color::Yellow))
            .centered(),
        popup,
    );
}

fn centred(area: Rect, width: u16, height: u16) -> Rect {
    let width = width.min(area.width);
    let height = height.min(area.height);
    Rect {
        x: area.x + (area.width - width) / 2,
        y: area.y + (area.height - height) / 2,
        width,
        height,
    }
}
