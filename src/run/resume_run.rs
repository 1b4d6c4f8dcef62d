//! The continuation of a save, made ready before its first episode, for `sgim resume` and
//! the console: a plain resume, which writes the save itself and (by default) its run
//! folder, or a [`Branch`] into a new save and folder, which only reads the save.
//!
//! An operator script applies to the continued run from the save's episode count on. The
//! resumed learner keeps the strategies it was made with: `sgim run --operator` gives a new
//! learner the operator strategies, but adding them at a resume would make another learner
//! (its interest model holds one region tree per space and strategy, and its choices would
//! change), and a "what if" branch would then differ from its sibling by more than its
//! teaching. So for a learner made without them a script that answers requests, which such
//! a learner never makes, is refused; injections, saves, `Stop` and `Budget` need no
//! request and are kept. Timed actions before the save's episode count are skipped (the
//! run never reaches them; [`Resumed::skipped_actions`] counts them, for one warning), and
//! `Fixed` answers start again from the first: the save does not record how many the
//! earlier run used.

use std::path::{Path, PathBuf};

use crate::run::branch::Branch;

use crate::run::branch_error::BranchError;
use crate::run::path_collision::same_path;
use crate::run::prepare_error::PrepareError;
use crate::run::prepared_run::{PreparedRun, default_out};
use crate::run::run_outputs::{OutputStart, RunOutputs};
use crate::run::{BranchOrigin, DriverSettings, RunProvenance};
use crate::session::save::SAVE_FORMAT_VERSION;
use crate::session::save::save_mark::SaveMark;
use crate::session::save::save_record::SegmentLayout;
use crate::session::save::segment_frame::TornTail;
use crate::session::{
    LoadOptions, OperatorScript, OutputMarks, Restored, SaveWriter, Session, SourceChange,
};
use checks::{check_paths, check_script};

/// What a resumed run is made from.
pub struct ResumeRun<'a> {
    /// The save to continue.
    pub save: &'a Path,
    /// A branch's new save (`--save NEW`); naming `save` itself is a plain resume.
    pub branch: Option<PathBuf>,
    /// Episodes past the save (to the saved budget when omitted).
    pub more: Option<usize>,
    /// The run folder: the save's own when omitted, or for a branch `runs/<stem of NEW>`.
    pub out: Option<PathBuf>,
    /// Autosave every N episodes (the scenario's when omitted).
    pub save_every: Option<usize>,
    /// The operator's script and its file.
    pub operator: Option<(OperatorScript, &'a Path)>,
    /// A branch's new random generator ([`crate::learner::Learner::reseed`]).
    pub seed: Option<u64>,
    /// A person at the console answers requests.
    pub live: bool,
    /// Carry on when a file the save's world was built from changed (else refused).
    pub accept_changed: bool,
}

impl<'a> ResumeRun<'a> {
    /// A plain headless resume of `save` to its budget, in its own folder.
    pub fn of(save: &'a Path) -> Self {
        Self {
            save,
            branch: None,
            more: None,
            out: None,
            save_every: None,
            operator: None,
            seed: None,
            live: false,
            accept_changed: false,
        }
    }
}

/// What a resumed run started from.
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub struct Resumed {
    /// Episodes in the save.
    pub episodes: usize,
    /// The save's format version (older ones are converted by the first save).
    pub format_version: u32,
    /// Whether the run folder's CSVs are continued (else written anew).
    pub continued: bool,
    /// The branch, when the run continues into a new save.
    pub branch: Option<Branch>,
    /// The script's timed actions before the save's episode count, skipped.
    pub skipped_actions: usize,
    /// The cut segment set aside at the save's end (an autosave interrupted).
    pub torn: Option<TornTail>,
    /// The files of the world changed since the save, accepted (`--accept-changed`).
    pub changed_sources: Vec<SourceChange>,
}

/// Prepares the continuation of a save. A plain resume continues into the save and its run
/// folder (or `out`): in its own folder the CSVs are cut back to where the save recorded
/// them and continued; elsewhere, or when they are gone or shorter, written anew. A branch
/// writes its new save (at once, so that it exists from the start) and its CSVs anew.
pub fn prepare_resume(run: ResumeRun<'_>) -> Result<PreparedRun, PrepareError> {
    let Restored {
        mut session,
        run_folder,
        outputs,
        format_version,
        torn,
        layout,
        changed_sources,
    } = crate::session::load_with(
        run.save,
        LoadOptions {
            accept_changed: run.accept_changed,
        },
    )?;
    let done = session.learner().memory().len();
    set_budget(&run, &mut session, done)?;
    let recorded_folder = run_folder.clone();
    let own = run_folder.unwrap_or_else(|| default_out(session.scenario()));
    let branch = match &run.branch {
        Some(new) => Branch::plan(run.save, new, run.out.clone(), &own)?,
        None => None,
    };
    if let (Some(seed), None) = (run.seed, &branch) {
        return Err(BranchError::SeedWithoutBranch {
            seed,
            save: run.save.display().to_string(),
        }
        .into());
    }
    let (save_path, out, start) = destination(&run, branch.as_ref(), own, outputs);
    let skipped_actions = check_script(&run, &session, branch.as_ref(), done)?;
    check_paths(&run, &session, branch.is_some(), &save_path, &out)?;
    let save_every = run.save_every.unwrap_or(session.scenario().autosave_every);
    // Only the save written into is opened (and locked): a branch leaves the original be.
    let mut writer = SaveWriter::open(&save_path)?;
    // Not after accepted changes: the first save is whole, so that its head records the
    // files as they are now.
    if branch.is_none() && changed_sources.is_empty() {
        adopt_loaded(&mut writer, &session, layout, recorded_folder, &out);
    }
    if let Some(seed) = run.seed {
        session.reseed_learner(seed);
    }
    let provenance = RunProvenance {
        operator_script: run
            .operator
            .as_ref()
            .map(|(_, path)| path.display().to_string()),
        branched_from: branch.as_ref().map(|_| BranchOrigin {
            save: run.save.display().to_string(),
            episodes: done,
            seed: run.seed,
        }),
        accepted_changes: session.accepted_changes().to_vec(),
    };
    let converted = format_version < SAVE_FORMAT_VERSION;
    let continued = matches!(start, OutputStart::Continue(_));
    Ok(PreparedRun {
        session,
        settings: DriverSettings {
            out,
            start,
            operator: run.operator.map(|(script, _)| script),
            live: run.live,
            save_every,
            save_at_start: converted || branch.is_some(),
            provenance,
        },
        writer,
        resumed: Some(Resumed {
            episodes: done,
            format_version,
            continued,
            branch,
            skipped_actions,
            torn,
            changed_sources,
        }),
    })
}

/// The budget of a resume given `--episodes N`: N past the episodes saved, within
/// [`crate::range::MAX_EPISODES`].
fn set_budget(run: &ResumeRun<'_>, session: &mut Session, done: usize) -> Result<(), PrepareError> {
    if let Some(more) = run.more {
        let budget = done
            .checked_add(more)
            .filter(|b| *b <= crate::range::MAX_EPISODES)
            .ok_or(PrepareError::TooMany { more, done })?;
        session.set_budget(budget);
    }
    Ok(())
}

/// A plain resume of a format-6 save in the folder its head names appends to it: its
/// first autosave is one segment, not the whole save again (with a large memory, the whole
/// state a second time in memory). Elsewhere the head would name another folder, so the
/// first save is written whole.
fn adopt_loaded(
    writer: &mut SaveWriter,
    session: &Session,
    layout: Option<SegmentLayout>,
    recorded_folder: Option<PathBuf>,
    out: &Path,
) {
    let Some(layout) = layout else {
        return;
    };
    if !recorded_folder.is_some_and(|folder| same_path(&folder, out)) {
        return;
    }
    let interest = &session.learner().state.interest;
    writer.adopt(
        SaveMark {
            lineage: interest.log().lineage(),
            episodes: session.learner().memory().len(),
            points: interest.log().end(),
            evaluations: session.evaluations().len(),
            scenario: session.scenario().clone(),
            run_folder: Some(out.to_path_buf()),
            length: layout.length,
            base_bytes: layout.base_bytes,
        },
        layout,
    );
}

/// Where the resumed run writes: a branch into its new save and folder, from scratch; a
/// plain resume into the save itself and its folder, continuing the outputs where the save
/// left them when they are still there.
fn destination(
    run: &ResumeRun<'_>,
    branch: Option<&Branch>,
    own: PathBuf,
    outputs: Option<OutputMarks>,
) -> (PathBuf, PathBuf, OutputStart) {
    match branch {
        Some(branch) => (branch.save.clone(), branch.out.clone(), OutputStart::Fresh),
        None => {
            let out = run.out.clone().unwrap_or_else(|| own.clone());
            let start = match outputs {
                Some(marks) if same_path(&out, &own) && RunOutputs::can_continue(&out, &marks) => {
                    OutputStart::Continue(marks)
                }
                _ => OutputStart::Fresh,
            };
            (run.save.to_path_buf(), out, start)
        }
    }
}

#[path = "resume_checks.rs"]
mod checks;
