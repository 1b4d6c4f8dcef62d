//! The console's one adapter to crossterm: entering and leaving the terminal's raw,
//! alternate-screen, mouse-capturing mode (also from a panic, in either thread), and
//! turning crossterm's events into the model's messages.

use std::io::{Stdout, Write};
use std::time::Duration;

use crossterm::event::{
    self, DisableBracketedPaste, DisableMouseCapture, EnableBracketedPaste, EnableMouseCapture,
    Event, KeyCode, KeyEvent, KeyEventKind, KeyModifiers, MouseButton, MouseEventKind,
};
use crossterm::execute;
use crossterm::terminal::{
    EnterAlternateScreen, LeaveAlternateScreen, disable_raw_mode, enable_raw_mode,
};
use ratatui::Terminal;
use ratatui::backend::CrosstermBackend;

use crate::console::message::{Key, Message, MouseKind};
use crate::console::worker::WORKER_THREAD;

/// The terminal the console draws on.
pub type ConsoleTerminal = Terminal<CrosstermBackend<Stdout>>;

/// Puts the terminal back in cooked mode: main screen, no mouse capture, cursor shown.
/// Safe to call more than once, and from a panic hook.
pub fn restore() {
    let _ = disable_raw_mode();
    let mut out = std::io::stdout();
    let _ = execute!(
        out,
        DisableBracketedPaste,
        DisableMouseCapture,
        LeaveAlternateScreen,
        crossterm::cursor::Show
    );
    let _ = out.flush();
}

/// While alive, the terminal is the console's; dropped, it is restored.
pub struct TerminalGuard {
    /// The terminal to draw on.
    pub terminal: ConsoleTerminal,
}

impl TerminalGuard {
    /// Takes the terminal, and makes a panic of the UI thread restore it before its message
    /// is printed; a panic of the worker (caught there, and shown by the UI) goes to the
    /// console's log, since the screen is still the UI's.
    pub fn enter() -> std::io::Result<Self> {
        let previous = std::panic::take_hook();
        std::panic::set_hook(Box::new(move |info| {
            if std::thread::current().name() == Some(WORKER_THREAD) {
                crate::warning::warn(format_args!("sgim: the learner's thread panicked: {info}"));
                return;
            }
            restore();
            previous(info);
        }));
        enable_raw_mode()?;
        let mut out = std::io::stdout();
        if let Err(error) = execute!(
            out,
            EnterAlternateScreen,
            EnableMouseCapture,
            EnableBracketedPaste
        ) {
            restore();
            return Err(error);
        }
        let terminal = Terminal::new(CrosstermBackend::new(out)).inspect_err(|_| restore())?;
        Ok(Self { terminal })
    }
}

impl Drop for TerminalGuard {
    fn drop(&mut self) {
        restore();
        let _ = self.terminal.show_cursor();
    }
}

/// The next input within `timeout`, as a message (`None`: nothing, or nothing the console
/// uses; a resize needs no message, the next draw takes the new size).
pub fn next_message(timeout: Duration) -> std::io::Result<Option<Message>> {
    if !event::poll(timeout)? {
        return Ok(None);
    }
    Ok(match event::read()? {
        Event::Key(key) => key_message(key),
        Event::Mouse(mouse) => match mouse.kind {
            MouseEventKind::Moved | MouseEventKind::Drag(_) => {
                Some(Message::Mouse(MouseKind::Moved, mouse.column, mouse.row))
            }
            MouseEventKind::Down(MouseButton::Left) => {
                Some(Message::Mouse(MouseKind::Click, mouse.column, mouse.row))
            }
            _ => None,
        },
        Event::Resize(..) => Some(Message::Tick(0.0)),
        // One message for the whole paste: a 20 KB paste is one edit, not 20,000 keys.
        Event::Paste(text) => Some(Message::Paste(text)),
        _ => None,
    })
}

fn key_message(key: KeyEvent) -> Option<Message> {
    if key.kind == KeyEventKind::Release {
        return None;
    }
    let control = key.modifiers.contains(KeyModifiers::CONTROL);
    let shift = key.modifiers.contains(KeyModifiers::SHIFT);
    let key = match key.code {
        KeyCode::Up if shift => Key::ShiftArrow(0, 1),
        KeyCode::Down if shift => Key::ShiftArrow(0, -1),
        KeyCode::Left if shift => Key::ShiftArrow(-1, 0),
        KeyCode::Right if shift => Key::ShiftArrow(1, 0),
        KeyCode::Char('c') if control => Key::CtrlC,
        KeyCode::Char('d') if control => Key::CtrlD,
        KeyCode::Char('u') if control => Key::CtrlU,
        KeyCode::Char('w') if control => Key::CtrlW,
        KeyCode::Char(c) if !control => Key::Char(c),
        KeyCode::Enter => Key::Enter,
        KeyCode::Esc => Key::Esc,
        KeyCode::Backspace => Key::Backspace,
        KeyCode::Tab => Key::Tab,
        KeyCode::BackTab => Key::BackTab,
        KeyCode::Up => Key::Up,
        KeyCode::Down => Key::Down,
        KeyCode::Left => Key::Left,
        KeyCode::Right => Key::Right,
        KeyCode::PageUp => Key::PageUp,
        KeyCode::PageDown => Key::PageDown,
        KeyCode::Home => Key::Home,
        KeyCode::End => Key::End,
        _ => return None,
    };
    Some(Message::Key(key))
}
