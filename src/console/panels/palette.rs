//! The console's colours: a sequential palette for interest (dark to bright, readable on a
//! dark terminal), and the colours of the disks, the arm and the states.

use ratatui::style::Color;

use crate::math::Real;

/// Interest from none to the panel's highest (five stops, interpolated).
const STOPS: [(u8, u8, u8); 5] = [
    (24, 24, 40),
    (40, 60, 130),
    (30, 140, 140),
    (120, 200, 70),
    (250, 230, 40),
];

/// The palette's colour at `share` in [0, 1] (clamped; NaN is the lowest).
pub fn heat(share: Real) -> Color {
    let share = if share.is_nan() {
        0.0
    } else {
        share.clamp(0.0, 1.0)
    };
    let scaled = share * (STOPS.len() - 1) as Real;
    let low = (scaled.floor() as usize).min(STOPS.len() - 2);
    let t = scaled - low as Real;
    let (a, b) = (STOPS[low], STOPS[low + 1]);
    let mix = |x: u8, y: u8| (Real::from(x) + t * (Real::from(y) - Real::from(x))).round() as u8;
    Color::Rgb(mix(a.0, b.0), mix(a.1, b.1), mix(a.2, b.2))
}

/// The palette's highest colour.
pub const HEAT_TOP: Color = Color::Rgb(250, 230, 40);
/// Object 1.
pub const DISK_ONE: Color = Color::Blue;
/// Object 2.
pub const DISK_TWO: Color = Color::Green;
/// The arm seen from above.
pub const ARM: Color = Color::Gray;
/// The tip's path.
pub const TIP_PATH: Color = Color::Cyan;
/// Touches.
pub const TOUCH: Color = Color::Red;
/// The goal and the form's points.
pub const GOAL: Color = Color::Yellow;
/// A request waiting (the status line, the prompt).
pub const WAITING: Color = Color::Rgb(255, 176, 0);
/// An error message.
pub const ERROR: Color = Color::LightRed;
/// One colour per space in the errors chart (global first).
pub const SERIES: [Color; 7] = [
    Color::White,
    Color::LightRed,
    Color::LightBlue,
    Color::LightGreen,
    Color::LightMagenta,
    Color::LightYellow,
    Color::LightCyan,
];
