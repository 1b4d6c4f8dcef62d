//! How the console's model takes what the worker tells it: a session's events into the log
//! and the messages, previews and refusals into the form, the run's end, a panic.

use crate::console::event_wording::{preview_line, session_line};
use crate::console::mode::Mode;
use crate::console::model::Model;
use crate::console::replay::Replay;
use crate::console::worker::WorkerEvent;
use crate::learner::Departure;
use crate::session::SessionEvent;

impl Model {
    /// Applies what the worker said: a session's event, a preview, a refusal, a load, the
    /// run's end, a replay or a panic.
    pub(super) fn worker_event(&mut self, event: WorkerEvent) {
        match event {
            WorkerEvent::Session(event) => self.session_event(*event),
            WorkerEvent::Preview(result) => {
                if let Mode::Form(form) = &mut self.mode {
                    match result {
                        Ok(preview) => {
                            form.preview = Some(preview_line(&preview));
                            form.error = None;
                        }
                        Err(message) => {
                            form.error = Some(message);
                            form.preview = None;
                        }
                    }
                }
            }
            WorkerEvent::Refused(message) => {
                if let Mode::Form(form) = &mut self.mode {
                    form.error = Some(message.clone());
                }
                self.log_line(format!("refused: {message}"));
                self.complain(message);
            }
            WorkerEvent::Loaded(path) => {
                self.log_line(format!("loaded {}", path.display()));
                self.say(format!("loaded {}", path.display()));
                self.quitting = false;
            }
            WorkerEvent::Ended(result) => {
                match result {
                    Ok(closing) => {
                        self.log_line(format!("run finished; {closing}"));
                        self.closing = Some(closing);
                    }
                    Err(message) => {
                        self.log_line(format!("the run's files could not be written: {message}"))
                    }
                }
                if self.quitting {
                    self.exit = true;
                }
            }
            WorkerEvent::Replay(view) => self.replay = Some(Replay::of(*view)),
            WorkerEvent::Panicked(message) => {
                self.log_line(format!(
                    "the learner stopped: {message}; the last save is kept"
                ));
                self.complain(format!("the learner stopped: {message}"));
                self.snapshot.panic = Some(message);
            }
        }
    }

    fn session_event(&mut self, event: SessionEvent) {
        match &event {
            SessionEvent::Saved(report) => self.note(format!("saved {}", report.path.display())),
            SessionEvent::Error(message) => self.complain(message.clone()),
            SessionEvent::RequestLeft {
                id,
                departure: Departure::Replaced(by),
            } => self.follow_replacement(*id, *by),
            SessionEvent::RequestLeft {
                departure: Departure::Expired,
                ..
            } => self.expired += 1,
            _ => {}
        }
        // Filings and the inbox's own churn (a newer request for a region, a full inbox,
        // an expiry) happen every few episodes, evaluations several times a second at full
        // speed: the inbox panel and the errors chart show them; the log keeps what the
        // person did and what it did.
        let churn = matches!(
            event,
            SessionEvent::RequestFiled(_)
                | SessionEvent::Evaluated(_)
                | SessionEvent::RequestLeft {
                    departure: Departure::Replaced(_) | Departure::PushedOut | Departure::Expired,
                    ..
                }
        );
        // An answer's episode is said once, by what it did (`AnswerLanded`, which follows).
        if let SessionEvent::Answered { episode } = &event {
            self.answered_episode = Some(*episode);
        }
        let said_by_its_effect = matches!(
            &event,
            SessionEvent::Episode(report) if self.answered_episode == Some(report.number)
        );
        if !churn && !said_by_its_effect {
            let line = session_line(&event, &self.snapshot.spaces);
            self.log_line(line);
        }
    }
}
