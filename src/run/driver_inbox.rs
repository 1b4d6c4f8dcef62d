//! The driver's side of the operator's inbox (`Driver` in `driver.rs`): the requests
//! explained as they are filed, answers and dismissals, and declines.

use super::{Driver, REPLACEMENTS_KEPT};
use crate::learner::{AnswerError, Departure, InboxEvent, OperatorAnswer, OperatorMode, Strategy};
use crate::run::action_error::ActionError;
use crate::run::output_error::OutputError;
use crate::session::answer_baseline::AnswerBaseline;
use crate::session::answer_effect::AnswerEffect;
use crate::session::operator_action::{OperatorAction, ScriptAnswer};
use crate::session::operator_script::to_answer;
use crate::session::request_view::RequestView;
use crate::session::session_event::{DeclinedBy, SessionEvent};

impl Driver {
    /// An answer or dismissal in the inbox: by number, or (the vocabulary of the waiting
    /// protocol, `Answer` and `Decline`) the best-ranked request. An answer to a request
    /// replaced meanwhile goes to its replacement; to one gone for good, it runs as an
    /// injection.
    pub(super) fn perform_in_inbox(
        &mut self,
        action: OperatorAction,
        events: &mut Vec<SessionEvent>,
    ) -> Result<(), ActionError> {
        match action {
            OperatorAction::Answer(ScriptAnswer::Decline) | OperatorAction::Decline => {
                let id = self.top_request().ok_or(AnswerError::NothingPending)?;
                self.dismiss(id, events)?;
            }
            OperatorAction::Answer(answer) => {
                let id = self.top_request().ok_or(AnswerError::NothingPending)?;
                let answer = to_answer(&answer, self.session.world())?;
                self.answer_request(id, answer, events)?;
            }
            OperatorAction::AnswerRequest(id, ScriptAnswer::Decline)
            | OperatorAction::Dismiss(id) => {
                self.dismiss(id, events)?;
            }
            OperatorAction::AnswerRequest(id, answer) => {
                let answer = to_answer(&answer, self.session.world())?;
                match self.open_request(id) {
                    Some(open) => {
                        if open != id {
                            events.push(SessionEvent::Error(format!(
                                "request #{id} was replaced by #{open} (same region): the answer goes to #{open}"
                            )));
                        }
                        self.answer_request(open, answer, events)?;
                    }
                    // Gone for good (expired or pushed out): what the operator made still
                    // runs, as an injection.
                    None => {
                        let number = self.session.inject(answer)?;
                        events.push(SessionEvent::Error(format!(
                            "request #{id} left the inbox before the answer arrived: it ran as an injection"
                        )));
                        events.push(SessionEvent::Injected { episode: number });
                        self.episode_done(number, events)?;
                    }
                }
            }
            _ => {}
        }
        Ok(())
    }

    /// Whether the learner asks through the inbox.
    pub(super) fn inbox_mode(&self) -> bool {
        self.session.scenario().operator.mode == OperatorMode::Inbox
    }

    /// Whether the learner has the operator strategies.
    pub(super) fn has_operator(&self) -> bool {
        self.session
            .learner()
            .strategies()
            .contains(&Strategy::OperatorProcedure)
    }

    /// The open request answering for `id`: itself, or the request that replaced it (and
    /// so on); `None` once the line ended in an expiry or a push-out.
    pub(super) fn open_request(&self, mut id: usize) -> Option<usize> {
        let inbox = self.session.inbox();
        for _ in 0..=self.replaced_by.len() {
            if inbox.iter().any(|r| r.id == id) {
                return Some(id);
            }
            id = *self.replaced_by.get(&id)?;
        }
        None
    }

    /// The inbox's best-ranked request.
    pub(super) fn top_request(&self) -> Option<usize> {
        self.session.inbox().first().map(|r| r.id)
    }

    /// Explains every request of the inbox anew (a resumed inbox, whose views were not
    /// kept).
    pub(super) fn explain_inbox(&mut self) {
        let (learner, world) = (self.session.learner(), self.session.world());
        self.inbox_views = self
            .session
            .inbox()
            .iter()
            .map(|filed| Self::explained(filed, learner, world))
            .collect();
    }

    /// An inbox request explained, without its previews: a filing happens every few
    /// episodes, and previewing each (two executions and an inverse kinematics search,
    /// about 7 ms) slowed the console's learner to 0.72 of its pace without the operator
    /// (`sgim bench console`); [`Driver::preview_inbox`] previews the requests that stay.
    pub(super) fn explained(
        filed: &crate::learner::FiledRequest,
        learner: &crate::learner::Learner,
        world: &crate::world::AnyWorld,
    ) -> RequestView {
        RequestView::of(&filed.request, learner, world).in_inbox(filed)
    }

    /// Previews the teacher's suggestion, in both kinds, of up to `most` inbox requests
    /// not previewed yet, best ranked first; how many it previewed. The console's worker
    /// calls it when it publishes a snapshot, so the cost is bounded by the snapshot rate,
    /// whatever the rate of filings.
    pub fn preview_inbox(&mut self, most: usize) -> usize {
        let mut done = 0;
        for index in 0..self.inbox_views.len() {
            if done >= most {
                break;
            }
            let view = &self.inbox_views[index];
            let Some(filed) = view.filed.as_ref().filter(|_| view.previews.is_none()) else {
                continue;
            };
            let (learner, world) = (self.session.learner(), self.session.world());
            let previewed = RequestView::previewed(&filed.request, learner, world).in_inbox(filed);
            self.inbox_views[index] = previewed;
            done += 1;
        }
        done
    }

    /// Takes what happened to the inbox: explains the requests filed (counting them),
    /// forgets those gone, and says both.
    pub(super) fn inbox_changed(&mut self, events: &mut Vec<SessionEvent>) {
        let changes = self.session.take_inbox_events();
        if changes.is_empty() {
            return;
        }
        for change in changes {
            match change {
                InboxEvent::Filed(filed) => {
                    let view =
                        Self::explained(&filed, self.session.learner(), self.session.world());
                    self.requests.count(filed.filed_at, view.answerable);
                    if self.script.answer.answers_each() {
                        self.rule_queue.push_back(filed.id);
                    }
                    self.inbox_views.push(view.clone());
                    events.push(SessionEvent::RequestFiled(Box::new(view)));
                }
                InboxEvent::Left(filed, departure) => {
                    self.inbox_views.retain(|v| v.id() != Some(filed.id));
                    if let Departure::Replaced(by) = departure {
                        self.replaced_by.insert(filed.id, by);
                        // The oldest replacements are long answered or gone: the map
                        // stays small however long the run.
                        while self.replaced_by.len() > REPLACEMENTS_KEPT {
                            self.replaced_by.pop_first();
                        }
                    }
                    if matches!(
                        departure,
                        Departure::Expired | Departure::PushedOut | Departure::Replaced(_)
                    ) {
                        self.requests.expired += 1;
                    }
                    events.push(SessionEvent::RequestLeft {
                        id: filed.id,
                        departure,
                    });
                }
            }
        }
        let order: Vec<usize> = self.session.inbox().iter().map(|r| r.id).collect();
        self.inbox_views
            .sort_by_key(|v| v.id().and_then(|id| order.iter().position(|o| *o == id)));
    }

    /// Answers the inbox's request `id`; its episode runs now.
    pub(super) fn answer_request(
        &mut self,
        id: usize,
        answer: OperatorAnswer,
        events: &mut Vec<SessionEvent>,
    ) -> Result<(), ActionError> {
        let before = self.before_answer(&answer, Some(id));
        let answered = self.session.answer_request(id, answer)?;
        self.inbox_changed(events);
        if let Some(number) = answered {
            self.answered(number, before, events)?;
        }
        Ok(())
    }

    /// What an answer is measured against, read before it runs, for the request it
    /// answers (the inbox's `id`, or the open one).
    pub(super) fn before_answer(
        &self,
        answer: &OperatorAnswer,
        id: Option<usize>,
    ) -> Option<AnswerBaseline> {
        let learner = self.session.learner();
        let request = match id {
            Some(id) => &learner.inbox().iter().find(|f| f.id == id)?.request,
            None => learner.state.pending.as_ref()?,
        };
        Some(AnswerBaseline::read(learner, request, answer))
    }

    /// An answer's episode `number` ran: counted, said, and what it did measured.
    pub(super) fn answered(
        &mut self,
        number: usize,
        before: Option<AnswerBaseline>,
        events: &mut Vec<SessionEvent>,
    ) -> Result<(), OutputError> {
        self.answers_given += 1;
        events.push(SessionEvent::Answered { episode: number });
        self.episode_done(number, events)?;
        let effect = before.and_then(|b| AnswerEffect::measure(self.session.learner(), number, &b));
        if let Some(effect) = effect {
            events.push(SessionEvent::AnswerLanded(Box::new(effect)));
        }
        Ok(())
    }

    /// Dismisses the inbox's request `id`.
    pub(super) fn dismiss(
        &mut self,
        id: usize,
        events: &mut Vec<SessionEvent>,
    ) -> Result<(), ActionError> {
        self.session.dismiss(id)?;
        self.inbox_changed(events);
        Ok(())
    }

    pub(super) fn decline(&mut self, by: DeclinedBy, events: &mut Vec<SessionEvent>) {
        if by == DeclinedBy::Refused {
            self.refused += 1;
        }
        // Declining an open request cannot be refused; were it, the next step would ask
        // again and be declined again.
        let _ = self.session.answer(OperatorAnswer::Decline);
        self.announced = None;
        events.push(SessionEvent::Declined(by));
    }
}
