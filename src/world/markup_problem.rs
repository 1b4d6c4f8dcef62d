//! What is wrong with a URDF's markup before any parsing: elements nested deeper than the
//! XML reader's stack allows, or more elements than a robot description has. Counted on
//! the raw text in one pass, so that neither costs more than reading it: the parser took
//! 10 s and 2.8 GB on a 60 MB URDF of 426,000 links before the links could be counted
//! (issue 21).

/// Deepest element nesting read: a robot description nests four or five deep.
pub const MAX_XML_DEPTH: usize = 64;
/// Most elements read: a robot of 1,000 links with visuals, collisions and inertials has
/// some 20,000; 100,000 parse in about half a second.
pub const MAX_XML_ELEMENTS: usize = 100_000;

/// A markup the URDF reader is not handed.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum MarkupProblem {
    /// Nested this deep (counting stops just past [`MAX_XML_DEPTH`]).
    TooDeep(usize),
    /// This many elements, more than [`MAX_XML_ELEMENTS`].
    TooManyElements(usize),
}

impl MarkupProblem {
    /// The first problem of `text`, if any. Opening tags deepen, closing and self-closing
    /// ones do not; declarations, comments and processing instructions are no elements.
    /// The next `>` is looked for only once the last one found is behind (looking from
    /// each `<` made a text of many `<` before one `/>` quadratic).
    pub fn of(text: &str) -> Option<Self> {
        let bytes = text.as_bytes();
        let mut depth: usize = 0;
        let mut elements: usize = 0;
        let mut next_close: Option<usize> = None;
        for (i, &byte) in bytes.iter().enumerate() {
            if byte != b'<' {
                continue;
            }
            match bytes.get(i + 1) {
                Some(b'/') => depth = depth.saturating_sub(1),
                Some(b'?' | b'!') => {}
                _ => {
                    elements += 1;
                    if next_close.is_none_or(|end| end < i) {
                        next_close = Some(
                            bytes[i..]
                                .iter()
                                .position(|&b| b == b'>')
                                .map_or(bytes.len(), |p| i + p),
                        );
                    }
                    let end = next_close.filter(|&end| end < bytes.len());
                    let closes_itself = end.is_some_and(|e| e > 0 && bytes[e - 1] == b'/');
                    if !closes_itself {
                        depth += 1;
                        if depth > MAX_XML_DEPTH {
                            return Some(Self::TooDeep(depth));
                        }
                    }
                }
            }
        }
        (elements > MAX_XML_ELEMENTS).then_some(Self::TooManyElements(elements))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn depth_and_element_counts_follow_the_tags() {
        assert_eq!(
            MarkupProblem::of("<robot><link/><link></link></robot>"),
            None
        );
        let deep = "<a>".repeat(MAX_XML_DEPTH + 5);
        assert_eq!(
            MarkupProblem::of(&deep),
            Some(MarkupProblem::TooDeep(MAX_XML_DEPTH + 1))
        );
        let many = format!("<robot>{}</robot>", "<link/>".repeat(MAX_XML_ELEMENTS));
        assert_eq!(
            MarkupProblem::of(&many),
            Some(MarkupProblem::TooManyElements(MAX_XML_ELEMENTS + 1))
        );
        // Comments and declarations are no elements.
        let comments = format!("<?xml?><robot>{}</robot>", "<!-- c -->".repeat(200_000));
        assert_eq!(MarkupProblem::of(&comments), None);
    }

    #[test]
    fn many_unclosed_tags_before_one_self_closing_end_take_one_pass() {
        // Each `<a ` sees the one `/>` at the end, so none deepens; each counts.
        let text = format!("{}/>", "<a ".repeat(200_000));
        assert_eq!(
            MarkupProblem::of(&text),
            Some(MarkupProblem::TooManyElements(200_000))
        );
    }
}
