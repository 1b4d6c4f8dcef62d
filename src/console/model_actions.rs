//! The console model's actions of the normal mode: pause, step, speed, the views, the
//! forms and prompts they open, a load and the quit (keys through `keymap.rs`).

use crate::console::command::{Command, Speed};
use crate::console::form::{Form, FormKind, FormPurpose};
use crate::console::form_keys::decline_action;
use crate::console::keymap::NormalAction;
use crate::console::load_request::LoadRequest;
use crate::console::mode::{Confirm, Mode, PathPurpose};
use crate::console::model::Model;
use crate::console::snapshot::RunState;
use crate::learner::Strategy;
use crate::session::interest_view::StrategyFilter;
use crate::session::{OperatorAction, RequestView};

impl Model {
    /// Applies an action of the normal mode (the keymap's `NORMAL_KEYS`).
    pub(super) fn normal(&mut self, action: NormalAction, commands: &mut Vec<Command>) {
        let request_open = self.chosen_request().is_some();
        match action {
            NormalAction::TogglePause => {
                self.paused = !self.paused;
                self.say(if self.paused {
                    "paused (space resumes)"
                } else {
                    "running"
                });
                commands.push(Command::Pause(self.paused));
            }
            NormalAction::StepOnce => {
                self.paused = true;
                commands.push(Command::StepOnce);
            }
            NormalAction::Faster => self.set_speed(true, commands),
            NormalAction::Slower => self.set_speed(false, commands),
            NormalAction::Answer if request_open => self.open_answer_form(false),
            NormalAction::Answer => self.complain("no request is open: i or p injects instead"),
            NormalAction::AnswerWithSuggestion if request_open => self.open_answer_form(true),
            NormalAction::AnswerWithSuggestion => {
                self.complain("no request is open: the teacher's suggestion answers one")
            }
            NormalAction::Decline if request_open => {
                let id = self.chosen_request().and_then(RequestView::id);
                commands.push(Command::Act(decline_action(FormPurpose::Answer(id))));
            }
            NormalAction::NextRequest => self.select_request(1),
            NormalAction::PreviousRequest => self.select_request(-1),
            NormalAction::Decline => self.complain("no request is open"),
            NormalAction::InjectProcedure => {
                self.mode = Mode::Form(Form::new(FormPurpose::Inject, FormKind::Procedure));
            }
            NormalAction::InjectPointing => {
                self.mode = Mode::Form(Form::new(FormPurpose::Inject, FormKind::Pointing));
            }
            NormalAction::CycleRule => self.mode = Mode::RuleMenu,
            NormalAction::Save if self.snapshot.save_path.is_some() => {
                commands.push(Command::Act(OperatorAction::Save(None)));
                self.say("saving");
            }
            NormalAction::Save | NormalAction::SaveAs => {
                let text = self
                    .snapshot
                    .save_path
                    .as_ref()
                    .map(|p| p.display().to_string())
                    .unwrap_or_default();
                self.mode = Mode::Path(PathPurpose::SaveAs, text, None);
            }
            NormalAction::Load => self.mode = Mode::Path(PathPurpose::Load, String::new(), None),
            NormalAction::Quit => self.quit(commands, false),
            NormalAction::Help => self.mode = Mode::Help,
            NormalAction::CommandLine => self.mode = Mode::CommandLine(String::new(), None),
            NormalAction::NextPanel => self.panel = self.panel.next(),
            NormalAction::PreviousPanel => self.panel = self.panel.previous(),
            NormalAction::ShowSpace(space) => {
                if space < self.snapshot.spaces.len().max(1) {
                    self.view.space = space;
                    self.view.dims = [0, 1];
                    commands.push(Command::View(self.view));
                }
            }
            NormalAction::NextStrategy => self.cycle_strategy(1, commands),
            NormalAction::PreviousStrategy => self.cycle_strategy(-1, commands),
            NormalAction::NextDimensions => self.cycle_dims(1, commands),
            NormalAction::PreviousDimensions => self.cycle_dims(-1, commands),
            NormalAction::ToggleLogScale => self.log_scale = !self.log_scale,
            NormalAction::ClearMessage => self.message = None,
        }
    }

    fn set_speed(&mut self, faster: bool, commands: &mut Vec<Command>) {
        let now = self.speed.unwrap_or(Speed::Max);
        let speed = if faster { now.faster() } else { now.slower() };
        self.speed = Some(speed);
        self.say(format!("speed {speed}"));
        commands.push(Command::Speed(speed));
    }

    fn cycle_strategy(&mut self, step: i64, commands: &mut Vec<Command>) {
        let strategies: &[Strategy] = &self.snapshot.strategy_ids;
        // Position 0 is "best over strategies".
        let count = strategies.len() as i64 + 1;
        let now = match self.view.filter {
            StrategyFilter::Best => 0,
            StrategyFilter::Only(s) => strategies
                .iter()
                .position(|x| *x == s)
                .map_or(0, |i| i as i64 + 1),
        };
        let next = (now + step).rem_euclid(count);
        self.view.filter = if next == 0 {
            StrategyFilter::Best
        } else {
            StrategyFilter::Only(strategies[next as usize - 1])
        };
        commands.push(Command::View(self.view));
    }

    fn cycle_dims(&mut self, step: i64, commands: &mut Vec<Command>) {
        let dims = self
            .snapshot
            .spaces
            .get(self.view.space)
            .map_or(2, |s| s.dims());
        let pairs: Vec<[usize; 2]> = (0..dims)
            .flat_map(|a| ((a + 1)..dims).map(move |b| [a, b]))
            .collect();
        if pairs.len() <= 1 {
            return;
        }
        let now = pairs.iter().position(|p| *p == self.view.dims).unwrap_or(0) as i64;
        self.view.dims = pairs[(now + step).rem_euclid(pairs.len() as i64) as usize];
        commands.push(Command::View(self.view));
    }

    pub(super) fn load(&mut self, request: LoadRequest, commands: &mut Vec<Command>) {
        if self.snapshot.unsaved > 0 {
            self.mode = Mode::Confirm(Confirm::Load(request));
        } else {
            commands.push(Command::Load(request));
        }
    }

    pub(super) fn quit(&mut self, commands: &mut Vec<Command>, confirmed: bool) {
        if self.quitting || self.snapshot.state == RunState::Finished && self.snapshot.episodes == 0
        {
            // A second quit while the run finishes forces the exit.
            self.exit = true;
            return;
        }
        if !confirmed && self.snapshot.unsaved > 0 {
            self.mode = Mode::Confirm(Confirm::Quit);
            return;
        }
        self.quitting = true;
        self.say("finishing the run (last evaluation, save, figures); q again quits at once, keeping the last save");
        commands.push(Command::Quit);
    }
}
