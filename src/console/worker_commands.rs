//! The console's worker applying the UI's commands (`Worker` in `worker.rs`): the
//! operator's actions through the driver, pause, speed and view, a save loaded in place of
//! the session, and the end of the run.

use std::time::Instant;

use super::{Worker, WorkerEvent};
use crate::console::command::Command;
use crate::console::load_request::{ACCEPT_CHANGED, LoadRequest};
use crate::console::snapshot::RunState;
use crate::session::OperatorAction;

impl Worker {
    /// Applies one command.
    pub fn handle(&mut self, command: Command, events: &mut Vec<WorkerEvent>) {
        match command {
            Command::Act(action) => self.act(action, events),
            Command::Preview(answer) => {
                if let Some(driver) = &self.driver {
                    events.push(WorkerEvent::Preview(
                        driver.preview(&answer).map_err(|e| e.to_string()),
                    ));
                }
            }
            Command::Pause(paused) => {
                self.paused = paused;
                self.step_once = false;
                self.credited_at = Instant::now();
            }
            Command::StepOnce => {
                self.paused = true;
                self.step_once = true;
            }
            Command::Speed(speed) => {
                self.speed = speed;
                self.credit = 0.0;
                self.credited_at = Instant::now();
            }
            Command::View(view) => self.view = view,
            Command::Load(request) => self.load(&request, events),
            Command::Quit => self.end(events),
        }
    }

    fn act(&mut self, action: OperatorAction, events: &mut Vec<WorkerEvent>) {
        let Some(driver) = self.driver.as_mut() else {
            events.push(WorkerEvent::Refused("the run has ended".to_string()));
            return;
        };
        let stop = action == OperatorAction::Stop;
        let mut session_events = Vec::new();
        if let Err(error) = driver.apply(action, &mut session_events) {
            events.push(WorkerEvent::Refused(error.to_string()));
        }
        self.absorb(session_events, events, true);
        // A waiting worker looks again: the action may have answered the request (a step
        // finds out at once if it still waits).
        if self.state == RunState::Waiting {
            self.state = RunState::Running;
        }
        // A finished run given a larger budget goes on.
        if self.state == RunState::Finished
            && let Some(driver) = &self.driver
            && driver.episodes() < driver.session().budget()
        {
            self.state = RunState::Running;
        }
        if stop {
            self.end(events);
        }
    }

    fn load(&mut self, request: &LoadRequest, events: &mut Vec<WorkerEvent>) {
        let path = request.path.as_path();
        let same = self.driver.as_ref().and_then(|d| d.save_path()) == Some(path);
        // The save being written by this session is finished first (its lock released);
        // another one is loaded first, so a refused load leaves this session running.
        if same {
            self.end(events);
        }
        match (self.loader)(request) {
            Ok(driver) => {
                if !same {
                    self.end(events);
                }
                self.quit = false;
                self.summary = None;
                self.take(driver);
                events.push(WorkerEvent::Loaded(path.to_path_buf()));
            }
            Err(error) => {
                let path = path.display();
                // The save's own message names `sgim resume`'s option, and runs past the
                // message rows with a run's paths; here the command is named, first.
                let message = match error.changed_world() {
                    Some(changes) => format!(
                        "cannot load {path}: its world changed since the save ({changes}); nothing was loaded: `:load {path} {ACCEPT_CHANGED}` carries on with the files as they are now"
                    ),
                    None => format!("cannot load {path}: {error}"),
                };
                events.push(WorkerEvent::Refused(message));
            }
        }
    }

    /// Finishes the run: last evaluation, save, end-of-run files.
    pub(super) fn end(&mut self, events: &mut Vec<WorkerEvent>) {
        if let Some(driver) = self.driver.take() {
            self.state = RunState::Finished;
            let closing = format!(
                "outputs in {}, save {}, journal {}",
                driver.out().display(),
                driver
                    .save_path()
                    .map_or_else(|| "none".to_string(), |p| p.display().to_string()),
                driver
                    .journal()
                    .map_or_else(|| "none".to_string(), |j| j.path().display().to_string()),
            );
            match driver.finish() {
                Ok((_, summary)) => {
                    self.summary = Some(summary);
                    events.push(WorkerEvent::Ended(Ok(closing)));
                }
                Err(error) => events.push(WorkerEvent::Ended(Err(error.to_string()))),
            }
        }
        self.quit = true;
    }
}
