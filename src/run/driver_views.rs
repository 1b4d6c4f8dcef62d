//! What the driver shows its callers (`Driver` in `driver.rs`): the session, the inbox
//! and the open request explained, previews of answers, episodes replayed for drawing, and
//! where the run writes.

use std::path::Path;

use super::Driver;
use crate::run::journal::Journal;
use crate::session::answer_preview::{AnswerPreview, preview};
use crate::session::episode_view::EpisodeView;
use crate::session::operator_action::{AnswerRule, ScriptAnswer, TimedAction};
use crate::session::request_view::RequestView;
use crate::session::script_answer_error::ScriptAnswerError;
use crate::session::session::Session;

impl Driver {
    /// The session.
    pub fn session(&self) -> &Session {
        &self.session
    }

    /// Episodes in the memory.
    pub fn episodes(&self) -> usize {
        self.session.learner().memory().len()
    }

    /// The inbox's requests, explained, best ranked first.
    pub fn inbox(&self) -> &[RequestView] {
        &self.inbox_views
    }

    /// The open request, explained, if one waits (the waiting protocol).
    pub fn pending_request(&self) -> Option<RequestView> {
        let request = self.session.learner().state.pending.as_ref()?;
        match &self.announced {
            Some(view) if view.request == *request => Some(view.clone()),
            _ => Some(RequestView::of(
                request,
                self.session.learner(),
                self.session.world(),
            )),
        }
    }

    /// What `answer` would do now, without executing it.
    pub fn preview(&self, answer: &ScriptAnswer) -> Result<AnswerPreview, ScriptAnswerError> {
        preview(answer, self.session.learner(), self.session.world())
    }

    /// Episode `number` replayed for drawing (the YuMi world only).
    pub fn episode_view(&self, number: usize) -> Option<EpisodeView> {
        let yumi = self.session.world().yumi()?;
        EpisodeView::of(number, self.session.learner(), yumi)
    }

    /// The answer rule.
    pub fn rule(&self) -> &AnswerRule {
        &self.script.answer
    }

    /// The save file, if the session has one.
    pub fn save_path(&self) -> Option<&Path> {
        self.save.as_ref().map(|s| s.path())
    }

    /// The run's folder.
    pub fn out(&self) -> &Path {
        &self.out
    }

    /// The journal, in a live session.
    pub fn journal(&self) -> Option<&Journal> {
        self.journal.as_ref()
    }

    /// Whether the run was stopped.
    pub fn stopped(&self) -> bool {
        self.stopped
    }

    /// Answers refused by the learner (and declined instead) so far.
    pub fn refused(&self) -> usize {
        self.refused
    }

    /// The script's actions still waiting for their episode: at the end of a run, the ones
    /// it never reached.
    pub fn unapplied(&self) -> Vec<&TimedAction> {
        self.queue.iter().collect()
    }
}
