//! What the figures' tests share: stand-in names and the checks of a written SVG.

use std::path::Path;

use super::FigureError;

/// `n` names `prefix0`, `prefix1`, ...
pub(super) fn names(prefix: &str, n: usize) -> Vec<String> {
    (0..n).map(|i| format!("{prefix}{i}")).collect()
}

/// Reads the figure and checks it is an SVG with `title` and every name in it.
pub(super) fn check_svg(path: &Path, title: &str, names: &[String]) -> String {
    let text = std::fs::read_to_string(path).expect("figure written");
    assert!(
        text.starts_with("<svg"),
        "not an SVG: {}",
        &text[..text.len().min(80)]
    );
    assert!(text.trim_end().ends_with("</svg>"));
    assert!(text.contains(title), "title {title:?} missing");
    for n in names {
        assert!(text.contains(n.as_str()), "name {n:?} missing");
    }
    text
}

/// Checks that writing into a missing folder failed with a write error naming the file.
pub(super) fn missing_folder_error(result: Result<(), FigureError>, path: &Path) {
    let err = result.expect_err("a missing folder must fail");
    assert!(matches!(err, FigureError::Write { .. }), "{err:?}");
    let message = err.to_string();
    assert!(message.contains(&path.display().to_string()), "{message}");
}
