//! `sgim inspect`: what a save holds, without building its world's indices.

use anyhow::Result;
use sgim::eval::evaluation::error_text;
use sgim::session::inspect;
use std::path::Path;

/// `sgim inspect`.
pub(crate) fn print_inspection(path: &Path) -> Result<()> {
    let summary = inspect(path)?;
    say!(
        "save {} (format {}): scenario {} ({}), seed {}",
        path.display(),
        summary.format_version,
        summary.scenario,
        summary.algorithm,
        summary.seed
    );
    say!(
        "episodes: {} of a budget of {}",
        summary.episodes,
        summary.budget
    );
    say!(
        "spaces reached: {}",
        if summary.spaces_reached.is_empty() {
            "none".to_string()
        } else {
            summary.spaces_reached.join(", ")
        }
    );
    let errors: Vec<String> = summary
        .last_errors
        .iter()
        .map(|(k, v)| format!("{k} {}", error_text(*v)))
        .collect();
    say!(
        "last errors: {}",
        if errors.is_empty() {
            "none yet".to_string()
        } else {
            errors.join(", ")
        }
    );
    let counts: Vec<String> = summary
        .strategy_counts
        .iter()
        .map(|(k, v)| format!("{k} {v}"))
        .collect();
    say!("strategies: {}", counts.join(", "));
    if summary.pending_request {
        say!("an operator request is waiting for an answer");
    }
    if let Some(folder) = &summary.run_folder {
        say!("run folder: {}", folder.display());
    }
    if let Some(torn) = &summary.torn {
        say!("{torn}: the save is what the segments before it hold");
    }
    for change in &summary.changed_sources {
        say!("{change}: a resume refuses it without --accept-changed");
    }
    Ok(())
}
