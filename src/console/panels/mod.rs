//! The console's panels, one file each; each draws from the model into an area and never
//! panics on any size (areas too small for their content are left blank or cut).
//!
//! A panel reads the model and draws; it never changes it (`view::draw` takes `&Model`).
//!
//! May import: the console's model, snapshot and form, and the views `session` makes; never
//! the worker or the terminal adapter (a panel draws what it is given).

pub mod error_chart;
pub mod event_log;
pub mod help_screen;
pub mod inbox_list;
pub mod interest_map;
pub mod key_line;
pub mod label_placer;
pub mod palette;
pub mod request_prompt;
pub mod status_line;
pub mod strategy_panel;
pub mod table_map;

use ratatui::style::{Color, Modifier, Style};
use ratatui::widgets::Block;

/// A bordered block with a title, its border bright when the panel has the focus.
pub fn titled(title: &str, focused: bool) -> Block<'static> {
    let style = if focused {
        Style::default()
            .fg(Color::White)
            .add_modifier(Modifier::BOLD)
    } else {
        Style::default().fg(Color::DarkGray)
    };
    Block::bordered()
        .border_style(style)
        .title(format!(" {title} "))
}

/// A point as the console shows it: three decimals, in brackets.
pub fn point_text(point: &[crate::math::Real]) -> String {
    let parts: Vec<String> = point.iter().map(|v| format!("{v:.3}")).collect();
    format!("({})", parts.join(", "))
}
