//! What the console's model is told: keys and mouse events (the terminal adapter
//! translates crossterm's), the time that passed, the worker's snapshots and events.

use crate::console::snapshot::Snapshot;
use crate::console::worker::WorkerEvent;
use crate::math::Real;

/// A key, as the console reads it (the terminal adapter translates crossterm's).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Key {
    /// A printable character.
    Char(char),
    /// Enter.
    Enter,
    /// Escape.
    Esc,
    /// Backspace.
    Backspace,
    /// Tab.
    Tab,
    /// Shift-Tab.
    BackTab,
    /// Arrow up.
    Up,
    /// Arrow down.
    Down,
    /// Arrow left.
    Left,
    /// Arrow right.
    Right,
    /// Page up.
    PageUp,
    /// Page down.
    PageDown,
    /// Home.
    Home,
    /// End.
    End,
    /// Shift + an arrow (dx, dy: one of -1, 0, 1): the crosshair's long step.
    ShiftArrow(i8, i8),
    /// Ctrl-C.
    CtrlC,
    /// Ctrl-D.
    CtrlD,
    /// Ctrl-U: clear the typed line.
    CtrlU,
    /// Ctrl-W: erase the typed line's last word.
    CtrlW,
}

/// A mouse event at a terminal cell.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum MouseKind {
    /// The pointer moved.
    Moved,
    /// The left button was pressed.
    Click,
}

/// What the model is told.
#[derive(Clone, Debug, PartialEq)]
pub enum Message {
    /// A key.
    Key(Key),
    /// Text pasted at once (the terminal's bracketed paste), typed into the line open.
    Paste(String),
    /// A mouse event at (column, row).
    Mouse(MouseKind, u16, u16),
    /// Time passed, seconds.
    Tick(Real),
    /// A new snapshot.
    Snapshot(Box<Snapshot>),
    /// A worker event.
    Worker(Box<WorkerEvent>),
}
