//! Which request the operator's keys act on (SPEC 3): in the inbox, the one chosen with the
//! arrows or the mouse (the best-ranked while none is chosen, or once the chosen one left);
//! in the waiting protocol, the open one.

use crate::console::form::{Form, FormKind, FormPurpose};
use crate::console::mode::Mode;
use crate::console::model::Model;
use crate::learner::Strategy;
use crate::session::suggestion_preview::nearer_preview;
use crate::session::{RequestView, ScriptAnswer};

impl Model {
    /// The request the keys act on: the waiting protocol's open one, else the inbox's
    /// chosen one, else its best-ranked.
    pub fn chosen_request(&self) -> Option<&RequestView> {
        if let Some(open) = &self.snapshot.request {
            return Some(open);
        }
        let inbox = &self.snapshot.inbox;
        let answering = match &self.mode {
            Mode::Form(Form {
                purpose: FormPurpose::Answer(Some(id)),
                ..
            }) => Some(*id),
            _ => None,
        };
        answering
            .filter(|id| inbox.iter().any(|r| r.id() == Some(*id)))
            .or(self.selected)
            .and_then(|id| inbox.iter().find(|r| r.id() == Some(id)))
            .or_else(|| inbox.first())
    }

    /// The request a form answers: the inbox's request `id`, or the open one.
    pub fn request_for(&self, id: Option<usize>) -> Option<&RequestView> {
        match id {
            Some(id) => self.snapshot.inbox.iter().find(|r| r.id() == Some(id)),
            None => self.snapshot.request.as_ref(),
        }
    }

    /// Chooses the request `step` places down (up when negative) the inbox, wrapping.
    pub(super) fn select_request(&mut self, step: i64) {
        let inbox = &self.snapshot.inbox;
        if inbox.is_empty() {
            self.complain("the inbox is empty: the learner files a request when it asks");
            return;
        }
        let now = self
            .chosen_request()
            .and_then(|chosen| inbox.iter().position(|r| r.id() == chosen.id()))
            .unwrap_or(0) as i64;
        let next = (now + step).rem_euclid(inbox.len() as i64) as usize;
        self.selected = inbox[next].id();
    }

    /// A request replaced by a newer one for its region (SPEC 3) stays chosen as that one,
    /// and a form answering it answers that one: nothing vanishes under the cursor.
    pub(super) fn follow_replacement(&mut self, old: usize, new: usize) {
        if self.selected == Some(old) {
            self.selected = Some(new);
        }
        if let Mode::Form(form) = &mut self.mode
            && form.purpose == FormPurpose::Answer(Some(old))
        {
            form.purpose = FormPurpose::Answer(Some(new));
        }
    }

    /// Chooses the inbox's request at `row` of the inbox panel's list (a click).
    pub(super) fn select_row(&mut self, row: usize) {
        if let Some(id) = self.snapshot.inbox.get(row).and_then(RequestView::id) {
            self.selected = Some(id);
        }
    }

    /// Opens the answer form on the chosen request: empty, in the kind it prefers, or
    /// (`suggested`) filled with the teacher's suggestion in the kind whose preview lands
    /// nearer the goal.
    pub(super) fn open_answer_form(&mut self, suggested: bool) {
        let Some(request) = self.chosen_request() else {
            return;
        };
        let purpose = FormPurpose::Answer(request.id());
        let kind = match request.request.strategy {
            Strategy::OperatorPolicy => FormKind::Pointing,
            _ => FormKind::Procedure,
        };
        let suggestion = nearer_suggestion(request).or_else(|| request.suggestion.clone());
        let form = match (suggestion, suggested) {
            (Some(answer), true) => Form::filled(purpose, &answer, &self.snapshot.spaces),
            (None, true) => {
                self.complain("no teacher's suggestion for this request");
                Form::new(purpose, kind)
            }
            _ => Form::new(purpose, kind),
        };
        self.mode = Mode::Form(form);
    }
}

/// Of the previewed suggestions, the one the inbox's column names ([`nearer_preview`]).
fn nearer_suggestion(request: &RequestView) -> Option<ScriptAnswer> {
    let previews = request.previews.as_ref()?;
    nearer_preview(
        previews,
        request.request.strategy == Strategy::OperatorPolicy,
    )
    .map(|p| p.answer.clone())
}
