//! The driver answering the learner's requests by the script's rule (`Driver` in
//! `driver.rs`): one request at a time, or the inbox's, and what it does when the learner
//! refuses an answer.

use super::Driver;
use crate::learner::{OperatorAnswer, Strategy};
use crate::run::action_error::ActionError;
use crate::run::output_error::OutputError;
use crate::session::operator_action::AnswerRule;
use crate::session::operator_script::to_answer;
use crate::session::session_event::{DeclinedBy, SessionEvent};
use crate::session::suggestion_preview::{nearer_preview, suggestion_previews};

impl Driver {
    /// The rule answers the open request; an answer the learner refuses is declined.
    pub(super) fn answer_by_rule(
        &mut self,
        events: &mut Vec<SessionEvent>,
    ) -> Result<(), OutputError> {
        let Some(request) = self.session.learner().state.pending.clone() else {
            return Ok(());
        };
        let answer = match self.script.answer {
            AnswerRule::Top { max, .. } => Ok(self
                .nearer_suggestion(&request)
                .filter(|_| self.answers_given < max)
                .unwrap_or(OperatorAnswer::Decline)),
            _ => self.script.answer(&request, self.session.world()),
        };
        let answered = answer.and_then(|answer| {
            let before = self.before_answer(&answer, None);
            let number = self.session.answer(answer)?;
            Ok(number.map(|number| (number, before)))
        });
        match answered {
            Ok(Some((number, before))) => {
                self.announced = None;
                self.answered(number, before, events)?;
            }
            Ok(None) => {
                self.announced = None;
                events.push(SessionEvent::Declined(DeclinedBy::Rule));
            }
            Err(error) => {
                if self.refused == 0 {
                    events.push(SessionEvent::Error(format!(
                        "operator rule: answer refused ({error}); declining"
                    )));
                }
                self.decline(DeclinedBy::Refused, events);
            }
        }
        Ok(())
    }

    /// The rules' part in the inbox, before the learner's step: a rule answering each
    /// request answers the next one filed; `Top` answers the best-ranked request it can
    /// build at every multiple of its `every`. Whether an answer ran.
    pub(super) fn answer_inbox_by_rule(
        &mut self,
        done: usize,
        events: &mut Vec<SessionEvent>,
    ) -> Result<bool, OutputError> {
        while let Some(id) = self.rule_queue.pop_front() {
            let Some(filed) = self.session.inbox().iter().find(|r| r.id == id).cloned() else {
                continue;
            };
            let answered = self
                .script
                .answer(&filed.request, self.session.world())
                .map_err(ActionError::from)
                .and_then(|answer| self.answer_request(id, answer, events));
            self.rule_refused(answered, events)?;
            return Ok(true);
        }
        let AnswerRule::Top { every, max } = self.script.answer else {
            return Ok(false);
        };
        let due = done > 0 && done.is_multiple_of(every) && self.top_tried_at != Some(done);
        if !due || self.answers_given >= max {
            return Ok(false);
        }
        self.top_tried_at = Some(done);
        let ranked: Vec<_> = self.session.inbox().to_vec();
        for filed in ranked {
            if let Some(answer) = self.nearer_suggestion(&filed.request) {
                let answered = self.answer_request(filed.id, answer, events);
                self.rule_refused(answered, events)?;
                return Ok(true);
            }
        }
        Ok(false)
    }

    /// An answer by rule that the learner refused is said once, and counted.
    pub(super) fn rule_refused(
        &mut self,
        answered: Result<(), ActionError>,
        events: &mut Vec<SessionEvent>,
    ) -> Result<(), OutputError> {
        match answered {
            Ok(()) => Ok(()),
            Err(ActionError::Output(error)) => Err(error),
            Err(error) => {
                if self.refused == 0 {
                    events.push(SessionEvent::Error(format!(
                        "operator rule: answer refused ({error})"
                    )));
                }
                self.refused += 1;
                Ok(())
            }
        }
    }

    /// The procedural teacher's suggestion for `request`, in the kind whose preview lands
    /// nearer the goal (the preferred kind when both land alike or neither reaches the
    /// goal's space), made now against the learner as it stands; `None` when neither kind
    /// can be built.
    pub(super) fn nearer_suggestion(
        &self,
        request: &crate::learner::OperatorRequest,
    ) -> Option<OperatorAnswer> {
        let (learner, world) = (self.session.learner(), self.session.world());
        let previews = suggestion_previews(request, learner, world)?;
        let chosen = nearer_preview(&previews, request.strategy == Strategy::OperatorPolicy)?;
        to_answer(&chosen.answer, world).ok()
    }
}
