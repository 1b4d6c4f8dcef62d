//! Text pasted into a typed line: one edit, on one line, and no longer than a line can
//! usefully be. The terminal hands a bracketed paste over whole ([`crate::console::terminal`]);
//! an unbounded one made every frame wrap and redraw a 19 KB line (issue 21), so the line
//! keeps at most [`MAX_TYPED_LINE`] bytes and the rest is said to be cut.

/// Most bytes a typed line (the `:` command line, a path) holds after a paste: 4 KiB, some
/// 500 points of an injection, far beyond any path or command typed.
pub const MAX_TYPED_LINE: usize = 4 << 10;

/// What a paste did to the line.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct PastedText {
    /// Bytes of the paste that went in.
    pub kept: usize,
    /// Bytes of the paste left out for want of room.
    pub cut: usize,
}

impl PastedText {
    /// Appends `text` to `line`, control characters (a pasted newline among them: it would
    /// run the line) as spaces, up to [`MAX_TYPED_LINE`] bytes of line, cut at a character.
    pub fn append(line: &mut String, text: &str) -> Self {
        let room = MAX_TYPED_LINE.saturating_sub(line.len());
        let mut kept = 0;
        for c in text.chars() {
            let c = if c.is_control() { ' ' } else { c };
            if kept + c.len_utf8() > room {
                break;
            }
            line.push(c);
            kept += c.len_utf8();
        }
        Self {
            kept,
            cut: text.len() - kept,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_paste_is_flattened_onto_one_line() {
        let mut line = "inject ".to_string();
        let pasted = PastedText::append(&mut line, "pointing 0.1\n0.2\t");
        assert_eq!(line, "inject pointing 0.1 0.2 ");
        assert_eq!(pasted, PastedText { kept: 17, cut: 0 });
    }

    #[test]
    fn a_19_kb_paste_is_cut_to_the_line_cap_at_a_character() {
        let mut line = "inject pointing".to_string();
        // Two-byte characters, so the cut falls where a byte cut would split one.
        let text = "é".repeat(19 << 9);
        let pasted = PastedText::append(&mut line, &text);
        assert!(line.len() <= MAX_TYPED_LINE, "{}", line.len());
        assert!(line.len() >= MAX_TYPED_LINE - 1, "{}", line.len());
        assert_eq!(pasted.kept + pasted.cut, text.len());
        assert!(pasted.cut > 0);
        // A full line takes nothing more (here one byte short of the cap: not a
        // two-byte character).
        assert_eq!(line.len(), MAX_TYPED_LINE - 1);
        let again = PastedText::append(&mut line, "é");
        assert_eq!(again, PastedText { kept: 0, cut: 2 });
    }
}
