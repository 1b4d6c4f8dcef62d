//! A save the operator asked to load, and whether a world changed since it is accepted.

use std::path::PathBuf;

/// `:load PATH [--accept-changed]`.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct LoadRequest {
    /// The save.
    pub path: PathBuf,
    /// Carry on with the world's files as they are now when they changed since the save
    /// (`sgim resume --accept-changed`); otherwise such a save is refused, naming the file.
    pub accept_changed: bool,
}

/// The option that accepts a world changed since the save, as `sgim resume` spells it.
pub const ACCEPT_CHANGED: &str = "--accept-changed";

impl LoadRequest {
    /// A load that refuses a changed world.
    pub fn of(path: impl Into<PathBuf>) -> Self {
        Self {
            path: path.into(),
            accept_changed: false,
        }
    }

    /// What `:load` or the load prompt was given: a path, with [`ACCEPT_CHANGED`] before or
    /// after it (apart from it by a space); `None` without a path.
    pub fn from_text(text: &str) -> Option<Self> {
        let text = text.trim();
        let after = text
            .strip_suffix(ACCEPT_CHANGED)
            .filter(|rest| rest.is_empty() || rest.ends_with(char::is_whitespace));
        let before = text
            .strip_prefix(ACCEPT_CHANGED)
            .filter(|rest| rest.is_empty() || rest.starts_with(char::is_whitespace));
        let (path, accept_changed) = match (after, before) {
            (Some(path), _) | (None, Some(path)) => (path.trim(), true),
            (None, None) => (text, false),
        };
        (!path.is_empty()).then(|| Self {
            path: PathBuf::from(path),
            accept_changed,
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_option_comes_before_or_after_a_path_that_may_hold_spaces() {
        let accepting = Some(LoadRequest {
            path: "my runs/x.save".into(),
            accept_changed: true,
        });
        assert_eq!(
            LoadRequest::from_text(" my runs/x.save --accept-changed "),
            accepting
        );
        assert_eq!(
            LoadRequest::from_text("--accept-changed my runs/x.save"),
            accepting
        );
        assert_eq!(
            LoadRequest::from_text("my runs/x.save"),
            Some(LoadRequest::of("my runs/x.save"))
        );
        // Part of a name is not the option.
        assert_eq!(
            LoadRequest::from_text("x--accept-changed"),
            Some(LoadRequest::of("x--accept-changed"))
        );
        assert_eq!(LoadRequest::from_text("--accept-changed"), None);
        assert_eq!(LoadRequest::from_text("  "), None);
    }
}
