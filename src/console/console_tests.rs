//! The console drawn with ratatui's TestBackend from a real session stepped synchronously
//! (fixed seed; the clock-dependent fields of the snapshot fixed), as insta snapshots of
//! whole screens, style checks, every size from 1 x 1 to 200 x 60, and the update rules.

use ratatui::Terminal;
use ratatui::backend::TestBackend;
use ratatui::buffer::Buffer;

use crate::console::command::Command;
use crate::console::form::FormPurpose;
use crate::console::load_error::LoadError;
use crate::console::load_request::LoadRequest;
use crate::console::message::{Key, Message};
use crate::console::mode::{Confirm, Mode, PathPurpose};
use crate::console::model::Model;
use crate::console::panels::palette::{HEAT_TOP, WAITING};
use crate::console::snapshot::{RunState, Snapshot};
use crate::console::view;
use crate::console::worker::{Worker, WorkerEvent};
use crate::learner::OperatorSettings;
use crate::run::run_outputs::OutputStart;
use crate::run::{Driver, DriverSettings};
use crate::session::{OperatorAction, Scenario, Session};

/// SGIM-PB with the operator's inbox.
fn operator_scenario(episodes: usize) -> Scenario {
    let mut scenario = Scenario::embedded_default();
    scenario.name = "yumi_operator".to_string();
    scenario.learner.operator = true;
    scenario.episodes = episodes;
    scenario.evaluation.every = 50;
    scenario
}

/// The same in the waiting protocol: each request stops the learner until answered.
fn waiting_scenario(episodes: usize) -> Scenario {
    let mut scenario = operator_scenario(episodes);
    scenario.operator = OperatorSettings::wait();
    scenario
}

fn worker(scenario: Scenario, folder: &std::path::Path) -> Worker {
    let session = Session::new(scenario).unwrap();
    let settings = DriverSettings {
        out: folder.join("run"),
        start: OutputStart::Fresh,
        operator: None,
        live: true,
        save_every: 0,
        save_at_start: false,
        provenance: Default::default(),
    };
    let save = crate::session::SaveWriter::open(&folder.join("run.save")).unwrap();
    let driver = Driver::new(session, settings, Some(save)).unwrap();
    Worker::new(
        driver,
        Box::new(|_| Err(LoadError::Unavailable("no loading in this test"))),
    )
}

/// Runs the worker until `stop` holds, declining requests that `accept` refuses.
fn run_until(
    worker: &mut Worker,
    stop: impl Fn(&Worker) -> bool,
    accept: impl Fn(&crate::session::RequestView) -> bool,
) {
    let mut events = Vec::new();
    for _ in 0..100_000 {
        if stop(worker) {
            return;
        }
        if let Some(request) = worker.driver().and_then(|d| d.pending_request())
            && !accept(&request)
        {
            worker.handle(Command::Act(OperatorAction::Decline), &mut events);
            continue;
        }
        // One episode at a time, so the count stops exactly where asked.
        worker.handle(Command::StepOnce, &mut events);
        worker.work(std::time::Duration::from_secs(1), &mut events);
    }
    panic!("the worker never reached the state asked for");
}

/// A worker whose learner waits on its first request.
fn worker_at_first_request() -> (Worker, tempfile::TempDir) {
    let dir = tempfile::tempdir().unwrap();
    let mut worker = worker(waiting_scenario(400), dir.path());
    run_until(
        &mut worker,
        |w| w.driver().unwrap().pending_request().is_some(),
        |_| true,
    );
    (worker, dir)
}

/// The snapshot with what depends on the clock fixed.
fn fixed(mut snapshot: Snapshot) -> Snapshot {
    snapshot.episodes_per_second = 2_500.0;
    snapshot.saved_ago_s = Some(41.0);
    snapshot.out = "runs/yumi_operator-0".into();
    snapshot.save_path = Some("saves/yumi_operator-0.save".into());
    snapshot
}

fn model_of(snapshot: Snapshot) -> Model {
    let mut model = Model::new(false);
    let _ = model.update(Message::Snapshot(Box::new(fixed(snapshot))));
    model
}

/// Types `text` into the model, one key per character.
fn typed(model: &mut Model, text: &str) {
    for c in text.chars() {
        let _ = model.update(Message::Key(Key::Char(c)));
    }
}

fn render(model: &mut Model, width: u16, height: u16) -> Buffer {
    let mut terminal = Terminal::new(TestBackend::new(width, height)).unwrap();
    let mut drawn = view::Drawn::default();
    terminal.draw(|f| drawn = view::draw(f, model)).unwrap();
    model.map_area = drawn.map;
    model.inbox_area = drawn.inbox;
    terminal.backend().buffer().clone()
}

fn text(buffer: &Buffer) -> String {
    let area = buffer.area;
    (0..area.height)
        .map(|y| {
            (0..area.width)
                .map(|x| buffer[(x, y)].symbol().to_string())
                .collect::<String>()
                .trim_end()
                .to_string()
        })
        .collect::<Vec<_>>()
        .join("\n")
}

fn screens(name: &str, model: &mut Model) {
    for (width, height) in [(160, 50), (80, 24)] {
        let screen = text(&render(model, width, height));
        insta::assert_snapshot!(format!("{name}_{width}x{height}"), screen);
    }
}

/// One session for every screen: 120 episodes of SGIM-PB with the operator's inbox, no
/// request answered.
fn running_snapshot() -> (Snapshot, tempfile::TempDir) {
    let dir = tempfile::tempdir().unwrap();
    let mut worker = worker(operator_scenario(400), dir.path());
    run_until(
        &mut worker,
        |w| w.driver().unwrap().episodes() >= 120,
        |_| false,
    );
    // What the worker previews over a few frames, at once.
    worker.preview_inbox(usize::MAX);
    // Stepped one episode at a time, the worker is paused; shown running.
    let mut snapshot = worker.snapshot();
    snapshot.state = RunState::Running;
    snapshot.paused = false;
    (snapshot, dir)
}

#[test]
fn whole_screens_running_paused_help_save_as_load_and_too_small() {
    let (snapshot, _dir) = running_snapshot();
    assert_eq!(snapshot.episodes, 120);
    let mut model = model_of(snapshot.clone());
    model.log_line("evaluated at 100: global error 3.2100");
    screens("running", &mut model);

    let mut paused = snapshot.clone();
    paused.state = RunState::Paused;
    paused.paused = true;
    let mut model = model_of(paused);
    screens("paused", &mut model);

    let mut model = model_of(snapshot.clone());
    let _ = model.update(Message::Key(Key::Char('?')));
    screens("help", &mut model);

    let mut model = model_of(snapshot.clone());
    let _ = model.update(Message::Key(Key::Char('S')));
    assert!(matches!(model.mode, Mode::Path(PathPurpose::SaveAs, _, _)));
    typed(&mut model, "-as");
    screens("save_as", &mut model);

    let mut unsaved = snapshot.clone();
    unsaved.unsaved = 20;
    let mut model = model_of(unsaved);
    let _ = model.update(Message::Key(Key::Char(':')));
    typed(&mut model, "load saves/other.save");
    let commands = model.update(Message::Key(Key::Enter));
    assert!(
        commands.is_empty(),
        "a load with unsaved episodes asks first"
    );
    assert_eq!(
        model.mode,
        Mode::Confirm(Confirm::Load(LoadRequest::of("saves/other.save")))
    );
    screens("load_confirmation", &mut model);

    // The load prompt (`o`) takes `:load`'s option too; with nothing unsaved, it loads.
    let mut saved = snapshot.clone();
    saved.unsaved = 0;
    let mut model = model_of(saved);
    let _ = model.update(Message::Key(Key::Char('o')));
    typed(&mut model, "saves/other.save --accept-changed");
    let commands = model.update(Message::Key(Key::Enter));
    assert_eq!(
        commands,
        vec![Command::Load(LoadRequest {
            path: "saves/other.save".into(),
            accept_changed: true,
        })]
    );

    let mut finished = snapshot.clone();
    finished.state = RunState::Finished;
    let mut model = model_of(finished);
    model.log_line("run finished; outputs in runs/yumi_operator-0");
    screens("finished", &mut model);

    let mut model = model_of(snapshot);
    let screen = text(&render(&mut model, 60, 20));
    insta::assert_snapshot!("too_small_60x20", screen);
}

#[test]
fn a_request_with_an_input_error_and_an_omega4_request() {
    let (mut worker, _dir) = worker_at_first_request();
    let mut model = model_of(worker.snapshot());
    let _ = model.update(Message::Key(Key::Char('a')));
    let commands = model.update(Message::Key(Key::Enter));
    assert!(
        commands.is_empty(),
        "an empty answer is refused before any preview"
    );
    match &model.mode {
        Mode::Form(form) => {
            assert_eq!(form.purpose, FormPurpose::Answer(None));
            assert_eq!(form.error.as_deref(), Some("the answer is empty"));
        }
        other => panic!("the form closed: {other:?}"),
    }
    screens("request_input_error", &mut model);
    let buffer = render(&mut model, 160, 50);
    let waiting = (0..160).any(|x| buffer[(x, 0)].bg == WAITING);
    assert!(waiting, "the status line shows the waiting state in amber");

    run_until(
        &mut worker,
        |w| {
            w.driver()
                .unwrap()
                .pending_request()
                .is_some_and(|r| r.request.goal.space == 4)
        },
        |r| r.request.goal.space == 4,
    );
    let mut model = model_of(worker.snapshot());
    screens("request_omega4", &mut model);
}

#[test]
fn the_heat_map_paints_the_most_interesting_leaf_in_the_palette_top() {
    let (snapshot, _dir) = running_snapshot();
    let view = snapshot.interest.clone().unwrap();
    assert!(
        view.max_interest > 0.0,
        "120 episodes measure some interest"
    );
    let mut model = model_of(snapshot);
    let buffer = render(&mut model, 160, 50);
    let top = buffer
        .content()
        .iter()
        .filter(|c| c.fg == HEAT_TOP || c.bg == HEAT_TOP)
        .count();
    assert!(top > 0, "no cell painted with the palette's top colour");
}

#[test]
fn every_size_from_1x1_to_200x60_draws_without_panic() {
    let (snapshot, _dir) = running_snapshot();
    let mut model = model_of(snapshot);
    let _ = model.update(Message::Key(Key::Char('i')));
    let mut terminal = Terminal::new(TestBackend::new(1, 1)).unwrap();
    for width in 1..=200 {
        for height in 1..=60 {
            terminal.backend_mut().resize(width, height);
            terminal
                .resize(ratatui::layout::Rect::new(0, 0, width, height))
                .unwrap();
            terminal
                .draw(|f| {
                    view::draw(f, &model);
                })
                .unwrap();
        }
    }
}

#[test]
fn a_q_typed_in_a_form_or_a_line_is_a_letter_and_esc_keeps_the_request_open() {
    let (snapshot, _dir) = running_snapshot();
    let mut model = model_of(snapshot);
    let _ = model.update(Message::Key(Key::Char('p')));
    let commands = model.update(Message::Key(Key::Char('q')));
    assert!(commands.is_empty() && !model.quitting);
    assert!(
        matches!(model.mode, Mode::Form(_)),
        "q does not close the form"
    );
    let _ = model.update(Message::Key(Key::Esc));
    assert_eq!(model.mode, Mode::Normal);

    let _ = model.update(Message::Key(Key::Char(':')));
    let _ = model.update(Message::Key(Key::Char('q')));
    assert_eq!(model.mode, Mode::CommandLine("q".to_string(), None));
    let _ = model.update(Message::Key(Key::Esc));

    let _ = model.update(Message::Key(Key::Char('S')));
    let _ = model.update(Message::Key(Key::Char('q')));
    assert!(matches!(&model.mode, Mode::Path(_, text, _) if text.ends_with('q')));
    let _ = model.update(Message::Key(Key::Esc));
    assert!(!model.quitting);
}

#[test]
fn esc_closes_the_answer_form_and_the_request_stays_open() {
    let (mut worker, _dir) = worker_at_first_request();
    let mut model = model_of(worker.snapshot());
    let _ = model.update(Message::Key(Key::Char('a')));
    let commands = model.update(Message::Key(Key::Esc));
    assert!(commands.is_empty(), "Esc sends nothing: {commands:?}");
    assert_eq!(model.mode, Mode::Normal);
    assert!(model.snapshot.request.is_some());
    // The countdown pauses while typing and runs out otherwise, declining once.
    let timeout = model.snapshot.timeout_s;
    let _ = model.update(Message::Key(Key::Char('a')));
    assert!(model.update(Message::Tick(timeout + 1.0)).is_empty());
    let _ = model.update(Message::Key(Key::Esc));
    let commands = model.update(Message::Tick(timeout + 1.0));
    assert_eq!(commands, vec![Command::Act(OperatorAction::Decline)]);
    assert!(model.update(Message::Tick(1.0)).is_empty());
    let mut events = Vec::new();
    worker.handle(commands[0].clone(), &mut events);
    assert!(
        events
            .iter()
            .any(|e| matches!(e, WorkerEvent::Session(s) if matches!(**s, crate::session::SessionEvent::Declined(_)))),
        "{events:?}"
    );
}

#[test]
fn a_panic_on_the_worker_thread_is_caught_and_reported() {
    let dir = tempfile::tempdir().unwrap();
    let worker = {
        let session = Session::new(operator_scenario(400)).unwrap();
        let settings = DriverSettings {
            out: dir.path().join("run"),
            start: OutputStart::Fresh,
            operator: None,
            live: true,
            save_every: 0,
            save_at_start: false,
            provenance: Default::default(),
        };
        let driver = Driver::new(session, settings, None).unwrap();
        #[allow(clippy::panic)]
        let loader: crate::console::worker::Loader =
            Box::new(|_| panic!("a loader that fails hard"));
        Worker::new(driver, loader)
    };
    let handle =
        crate::console::worker::spawn(worker, std::time::Duration::from_millis(10)).unwrap();
    handle
        .commands
        .send(Command::Load(LoadRequest::of("any.save")))
        .unwrap();
    let event = handle
        .events
        .iter()
        .find(|e| matches!(e, WorkerEvent::Panicked(_)))
        .unwrap();
    assert_eq!(
        event,
        WorkerEvent::Panicked("a loader that fails hard".to_string())
    );
    assert!(
        handle.thread.join().is_ok(),
        "the thread ended cleanly after the panic"
    );
}

#[test]
fn a_new_request_at_the_same_episode_gets_its_own_countdown() {
    let (worker, _dir) = worker_at_first_request();
    let snapshot = worker.snapshot();
    let timeout = snapshot.timeout_s;
    let mut model = model_of(snapshot.clone());
    assert_eq!(model.countdown.left(), Some(timeout));
    let _ = model.update(Message::Tick(10.0));
    assert_eq!(model.countdown.left(), Some(timeout - 10.0));
    // The same request again keeps its time left.
    let _ = model.update(Message::Snapshot(Box::new(snapshot.clone())));
    assert_eq!(model.countdown.left(), Some(timeout - 10.0));
    // A decline adds no episode: the next request opens at the same count, with a new goal.
    let mut next = snapshot;
    let view = next.request.as_mut().unwrap();
    view.request.goal.point[0] += 0.01;
    let _ = model.update(Message::Snapshot(Box::new(next)));
    assert_eq!(model.countdown.left(), Some(timeout));
}

#[test]
fn the_inbox_panel_lists_requests_and_the_keys_and_clicks_act_on_the_chosen_one() {
    let (snapshot, _dir) = running_snapshot();
    assert!(
        snapshot.inbox.len() >= 2,
        "120 episodes file requests: {:?}",
        snapshot.inbox.len()
    );
    let ids: Vec<usize> = snapshot.inbox.iter().filter_map(|r| r.id()).collect();
    let mut model = model_of(snapshot.clone());
    assert_eq!(model.chosen_request().and_then(|r| r.id()), Some(ids[0]));
    let _ = model.update(Message::Key(Key::Down));
    assert_eq!(model.chosen_request().and_then(|r| r.id()), Some(ids[1]));
    screens("inbox_second_chosen", &mut model);
    let _ = model.update(Message::Key(Key::Up));
    let _ = model.update(Message::Key(Key::Up));
    assert_eq!(
        model.chosen_request().and_then(|r| r.id()),
        ids.last().copied(),
        "the choice wraps"
    );
    // A click on the list's second row chooses it.
    let _ = render(&mut model, 160, 50);
    let area = model.inbox_area.expect("the list was drawn");
    let _ = model.update(Message::Mouse(
        crate::console::message::MouseKind::Click,
        area.x + 3,
        area.y + 1,
    ));
    assert_eq!(model.chosen_request().and_then(|r| r.id()), Some(ids[1]));
    // d dismisses the chosen request by its number; the learner never waited.
    let commands = model.update(Message::Key(Key::Char('d')));
    assert_eq!(
        commands,
        vec![Command::Act(OperatorAction::Dismiss(ids[1]))]
    );
    assert_ne!(snapshot.state, RunState::Waiting);
    // t opens the form on the chosen request, filled with the suggestion landing nearer.
    let _ = model.update(Message::Key(Key::Char('t')));
    match &model.mode {
        Mode::Form(form) => {
            assert_eq!(form.purpose, FormPurpose::Answer(Some(ids[1])));
            assert!(!form.steps.is_empty(), "filled with the suggestion");
        }
        other => panic!("no form: {other:?}"),
    }
    screens("inbox_form", &mut model);
    // The request answered is replaced by a newer one for its region: the form and the
    // choice follow it.
    let replaced = crate::session::SessionEvent::RequestLeft {
        id: ids[1],
        departure: crate::learner::Departure::Replaced(999),
    };
    let _ = model.update(Message::Worker(Box::new(WorkerEvent::Session(Box::new(
        replaced,
    )))));
    assert_eq!(model.selected, Some(999));
    match &model.mode {
        Mode::Form(form) => assert_eq!(form.purpose, FormPurpose::Answer(Some(999))),
        other => panic!("the form closed: {other:?}"),
    }
}

/// A worker at episode 40 or later whose top inbox request was just answered with a
/// pointing that picks disk 1 at its start and puts it down at (0.1, 0.1); the events of
/// that answer.
fn answered_worker() -> (Worker, Vec<WorkerEvent>, tempfile::TempDir) {
    let dir = tempfile::tempdir().unwrap();
    let mut worker = worker(operator_scenario(400), dir.path());
    run_until(
        &mut worker,
        |w| !w.driver().unwrap().inbox().is_empty() && w.driver().unwrap().episodes() >= 40,
        |_| false,
    );
    let id = worker.driver().unwrap().inbox()[0].id().unwrap();
    let pointing = crate::session::ScriptAnswer::Pointing(vec![[-0.12, 0.0], [0.1, 0.1]]);
    let mut events = Vec::new();
    worker.handle(
        Command::Act(OperatorAction::AnswerRequest(id, pointing)),
        &mut events,
    );
    (worker, events, dir)
}

fn replayed(events: &[WorkerEvent]) -> crate::session::episode_view::EpisodeView {
    events
        .iter()
        .find_map(|e| match e {
            WorkerEvent::Replay(view) => Some((**view).clone()),
            _ => None,
        })
        .expect("the answer's episode is sent to be replayed")
}

#[test]
fn an_answers_effect_says_what_it_reached_against_what_was_known() {
    use crate::session::answer_effect::Novelty;
    let (_worker, events, _dir) = answered_worker();
    let effect = events
        .iter()
        .find_map(|e| match e {
            WorkerEvent::Session(s) => match &**s {
                crate::session::SessionEvent::AnswerLanded(effect) => Some(effect.clone()),
                _ => None,
            },
            _ => None,
        })
        .expect("the answer's effect is said");
    let first_move = effect
        .reached
        .iter()
        .find(|(space, _)| *space == 1)
        .map(|(_, novelty)| *novelty);
    assert_eq!(
        first_move,
        Some(Novelty::NewSpace),
        "the first disk moved in the run: {effect:?}"
    );
    assert!(effect.interest.is_some(), "{effect:?}");
    assert_eq!(replayed(&events).number, effect.episode);
}

#[test]
fn the_replayed_episode_carries_the_disk_from_its_pick_to_its_place() {
    let (worker, events, _dir) = answered_worker();
    let view = replayed(&events);
    let starts = worker.snapshot().map.unwrap().table.object_starts;
    assert_eq!(view.carries.len(), 1, "{:?}", view.carries);
    let carry = view.carries[0];
    let placed = carry.placed_at.expect("put down");
    assert_eq!(carry.object, 0);
    // The disk waits at its start, follows the tip from the pick, stays where it was put.
    assert_eq!(view.disks_at(carry.picked_at - 1, starts), starts);
    let between = (carry.picked_at + placed) / 2;
    assert_eq!(view.disks_at(between, starts)[0], view.tip_path[between]);
    assert_eq!(view.disks_at(between, starts)[1], starts[1]);
    assert_eq!(view.disks_at(placed, starts)[0], view.tip_path[placed]);
    assert_eq!(view.disks_at(view.tip_path.len(), starts), view.disks);
    let [x, y] = view.disks[0];
    assert!(
        (x - 0.1).hypot(y - 0.1) < 0.02,
        "put down at {:?}",
        view.disks[0]
    );
}

#[test]
fn an_answer_is_replayed_on_the_map_for_two_seconds_any_key_skips_and_the_log_says_it() {
    let (worker, events, _dir) = answered_worker();
    let view = replayed(&events);
    let mut snapshot = worker.snapshot();
    snapshot.state = RunState::Running;
    snapshot.paused = false;
    let mut model = model_of(snapshot);
    for event in events {
        let _ = model.update(Message::Worker(Box::new(event)));
    }
    let said = model
        .log
        .iter()
        .find(|line| line.starts_with("answer's episode"))
        .expect("the log says what the answer did");
    assert!(said.contains("(first time)"), "{said}");
    assert!(said.contains("region interest"), "{said}");
    let _ = model.update(Message::Tick(1.0));
    assert!(model.replay.is_some(), "still replaying after a second");
    screens("answer_replay", &mut model);
    let _ = model.update(Message::Tick(1.5));
    assert!(model.replay.is_none(), "over after about two seconds");
    // Any key skips a replay, and still does what it does.
    let mut model = model_of(worker.snapshot());
    let replay = WorkerEvent::Replay(Box::new(view));
    let _ = model.update(Message::Worker(Box::new(replay)));
    assert!(model.replay.is_some());
    let _ = model.update(Message::Key(Key::Char('?')));
    assert!(model.replay.is_none());
    assert!(matches!(model.mode, Mode::Help), "{:?}", model.mode);
}

#[test]
fn the_event_log_shows_its_newest_line_when_lines_wrap() {
    let (snapshot, _dir) = running_snapshot();
    let mut model = model_of(snapshot);
    for i in 0..40 {
        model.log_line(format!(
            "line {i}: a long line that wraps over several rows of the event log's narrow \
             panel, as an answer's effect does"
        ));
    }
    model.log_line("the newest line");
    let screen = text(&render(&mut model, 160, 50));
    assert!(screen.contains("the newest line"), "{screen}");
    assert!(screen.contains("line 39:"), "{screen}");
}

#[test]
fn space_pauses_even_while_a_request_waits_and_its_countdown_stops() {
    let (worker, _dir) = worker_at_first_request();
    let snapshot = worker.snapshot();
    let timeout = snapshot.timeout_s;
    let mut model = model_of(snapshot);
    let commands = model.update(Message::Key(Key::Char(' ')));
    assert_eq!(commands, vec![Command::Pause(true)]);
    assert_eq!(
        model.message.as_ref().map(|m| m.0.as_str()),
        Some("paused (space resumes)")
    );
    let commands = model.update(Message::Tick(timeout * 2.0));
    assert!(commands.is_empty(), "declined while paused: {commands:?}");
    assert_eq!(model.countdown.left(), Some(timeout));
    let commands = model.update(Message::Key(Key::Char(' ')));
    assert_eq!(commands, vec![Command::Pause(false)]);
}

#[test]
fn q_asks_when_episodes_are_unsaved_and_q_again_quits_as_the_help_says() {
    let (mut snapshot, _dir) = running_snapshot();
    snapshot.unsaved = 14;
    let mut model = model_of(snapshot);
    assert!(model.update(Message::Key(Key::Char('q'))).is_empty());
    assert_eq!(model.mode, Mode::Confirm(Confirm::Quit));
    let prompt = text(&render(&mut model, 160, 50));
    assert!(prompt.contains("y (or q) quits"), "{prompt}");
    assert_eq!(
        model.update(Message::Key(Key::Char('q'))),
        vec![Command::Quit]
    );
    // While the run finishes, q quits at once.
    let _ = model.update(Message::Key(Key::Char('q')));
    assert!(model.exit);
}

#[test]
fn r_opens_the_rules_menu_and_nothing_changes_until_one_is_chosen() {
    let (snapshot, _dir) = running_snapshot();
    let mut model = model_of(snapshot);
    assert!(model.update(Message::Key(Key::Char('r'))).is_empty());
    assert_eq!(model.mode, Mode::RuleMenu);
    assert!(model.update(Message::Key(Key::Char('x'))).is_empty());
    assert_eq!(
        model.mode,
        Mode::RuleMenu,
        "another key leaves the menu open"
    );
    assert!(model.update(Message::Key(Key::Esc)).is_empty());
    assert_eq!(model.mode, Mode::Normal);
    let _ = model.update(Message::Key(Key::Char('r')));
    let commands = model.update(Message::Key(Key::Char('2')));
    assert_eq!(
        commands,
        vec![Command::Act(OperatorAction::Rule(
            crate::session::AnswerRule::Teacher("ProceduralTeacher2".parse().unwrap())
        ))]
    );
    let _ = model.update(Message::Key(Key::Char('r')));
    let commands = model.update(Message::Key(Key::Char('d')));
    assert_eq!(
        commands,
        vec![Command::Act(OperatorAction::Rule(
            crate::session::AnswerRule::Decline
        ))]
    );
}

#[test]
fn a_message_fades_after_a_few_seconds_and_an_error_after_twice_that() {
    let mut model = Model::new(false);
    model.say("sent");
    let _ = model.update(Message::Tick(4.0));
    assert!(model.message.is_some());
    let _ = model.update(Message::Tick(1.5));
    assert!(model.message.is_none(), "an old message stays");
    model.complain("point 1 lies off the table");
    let _ = model.update(Message::Tick(6.0));
    assert!(model.message.is_some(), "an error reads longer");
    let _ = model.update(Message::Tick(5.0));
    assert!(model.message.is_none());
}

#[test]
fn an_autosave_does_not_hide_a_complaint_still_showing() {
    let mut model = Model::new(false);
    let saved = || {
        Message::Worker(Box::new(WorkerEvent::Session(Box::new(
            crate::session::SessionEvent::Saved(crate::session::session_event::SaveReport {
                path: "saves/a.save".into(),
                episodes: 100,
                seconds: 0.0,
                behind: true,
            }),
        ))))
    };
    let _ = model.update(Message::Worker(Box::new(WorkerEvent::Refused(
        "cannot load b.save: its world changed since the save".to_string(),
    ))));
    let _ = model.update(saved());
    assert_eq!(
        model.message,
        Some((
            "cannot load b.save: its world changed since the save".to_string(),
            true
        ))
    );
    // Once the complaint has faded, the next one shows.
    let _ = model.update(Message::Tick(11.0));
    let _ = model.update(saved());
    assert_eq!(
        model.message,
        Some(("saved saves/a.save".to_string(), false))
    );
    // What the person does next is said at once, whatever shows.
    model.complain("point 1 lies off the table");
    model.say("sent");
    assert_eq!(model.message, Some(("sent".to_string(), false)));
}

#[test]
fn typed_lines_edit_as_in_a_shell_and_a_paste_is_one_edit() {
    let mut model = Model::new(false);
    let _ = model.update(Message::Key(Key::Char(':')));
    let pasted = format!("inject pointing {}\n", "0.1 0.1 ".repeat(1_000));
    let _ = model.update(Message::Paste(pasted));
    let Mode::CommandLine(line, _) = &model.mode else {
        panic!("the line closed: {:?}", model.mode)
    };
    assert!(line.starts_with("inject pointing 0.1 0.1"), "{line}");
    assert!(!line.contains('\n'), "a pasted newline would run the line");
    let _ = model.update(Message::Key(Key::CtrlU));
    assert_eq!(model.mode, Mode::CommandLine(String::new(), None));
    typed(&mut model, "save runs/a b");
    let _ = model.update(Message::Key(Key::CtrlW));
    assert_eq!(
        model.mode,
        Mode::CommandLine("save runs/a ".to_string(), None)
    );
    let _ = model.update(Message::Key(Key::CtrlW));
    assert_eq!(model.mode, Mode::CommandLine("save ".to_string(), None));
    // Save-as opens filled with the save's path: Ctrl-U clears it in one key.
    let mut model = Model::new(false);
    model.snapshot.save_path = Some("saves/a-very-long-name-0.save".into());
    let _ = model.update(Message::Key(Key::Char('S')));
    let _ = model.update(Message::Key(Key::CtrlU));
    assert_eq!(
        model.mode,
        Mode::Path(
            crate::console::mode::PathPurpose::SaveAs,
            String::new(),
            None
        )
    );
}

#[test]
fn an_injection_typed_on_the_command_line_says_what_it_queued() {
    let (snapshot, _dir) = running_snapshot();
    let mut model = model_of(snapshot);
    let _ = model.update(Message::Key(Key::Char(':')));
    typed(&mut model, "inject pointing -0.12 0 0.1 0.1");
    let commands = model.update(Message::Key(Key::Enter));
    assert_eq!(commands.len(), 1, "{commands:?}");
    assert_eq!(
        model.message.as_ref().map(|m| m.0.as_str()),
        Some("queued: a pointing through 2 points, the next episode")
    );
}

#[test]
fn a_finished_run_given_a_larger_budget_goes_on() {
    let dir = tempfile::tempdir().unwrap();
    let mut worker = worker(operator_scenario(60), dir.path());
    let mut events = Vec::new();
    worker.work(std::time::Duration::from_secs(30), &mut events);
    for _ in 0..1_000 {
        if worker.snapshot().state == RunState::Finished {
            break;
        }
        worker.work(std::time::Duration::from_secs(1), &mut events);
    }
    assert_eq!(worker.snapshot().state, RunState::Finished);
    assert_eq!(worker.driver().unwrap().episodes(), 60);
    worker.handle(Command::Act(OperatorAction::Budget(80)), &mut events);
    assert_eq!(worker.snapshot().state, RunState::Running);
    for _ in 0..1_000 {
        if worker.snapshot().state == RunState::Finished {
            break;
        }
        worker.work(std::time::Duration::from_secs(1), &mut events);
    }
    assert_eq!(worker.driver().unwrap().episodes(), 80);
}

#[test]
fn tab_to_the_log_then_arrows_and_pages_scroll_it_and_end_comes_back() {
    let (snapshot, _dir) = running_snapshot();
    let mut model = model_of(snapshot);
    for i in 0..60 {
        model.log_line(format!("entry {i}"));
    }
    while model.panel != crate::console::mode::Panel::Log {
        let _ = model.update(Message::Key(Key::Tab));
    }
    let screen = text(&render(&mut model, 160, 50));
    assert!(screen.contains("entry 59"), "{screen}");
    let _ = model.update(Message::Key(Key::PageUp));
    let _ = model.update(Message::Key(Key::Up));
    assert_eq!(model.log_scroll, 11);
    let screen = text(&render(&mut model, 160, 50));
    assert!(
        screen.contains("entry 48") && !screen.contains("entry 59"),
        "{screen}"
    );
    assert!(screen.contains("11 back"), "{screen}");
    // A new entry keeps the view where it was.
    model.log_line("entry 60");
    assert_eq!(model.log_scroll, 12);
    let _ = model.update(Message::Key(Key::End));
    let screen = text(&render(&mut model, 160, 50));
    assert!(screen.contains("entry 60"), "{screen}");
}

#[test]
fn a_long_error_wraps_over_the_message_rows_instead_of_running_off() {
    let (snapshot, _dir) = running_snapshot();
    let mut model = model_of(snapshot);
    model.complain(format!(
        "point 1: (0.5, 0.5) lies off the table {} and that is the end",
        "of 0.6 x 0.4 m centred on the table's centre, ".repeat(3)
    ));
    let screen = text(&render(&mut model, 80, 24));
    assert!(screen.contains("and that is the end"), "{screen}");
}

#[test]
fn home_end_and_the_arrows_move_the_typed_lines_cursor() {
    let mut model = Model::new(false);
    let _ = model.update(Message::Key(Key::Char(':')));
    typed(&mut model, "ave runs/b");
    let _ = model.update(Message::Key(Key::Home));
    typed(&mut model, "s");
    assert_eq!(
        model.mode,
        Mode::CommandLine("save runs/b".to_string(), None)
    );
    let _ = model.update(Message::Key(Key::End));
    let _ = model.update(Message::Key(Key::Left));
    typed(&mut model, "a");
    assert_eq!(
        model.mode,
        Mode::CommandLine("save runs/ab".to_string(), None)
    );
    let _ = model.update(Message::Key(Key::Backspace));
    let _ = model.update(Message::Key(Key::Right));
    typed(&mut model, "c");
    assert_eq!(
        model.mode,
        Mode::CommandLine("save runs/bc".to_string(), None)
    );
    let screen = text(&render(&mut model, 80, 24));
    assert!(screen.contains(":save runs/bc_"), "{screen}");
    // A new line starts with the cursor at its end.
    let _ = model.update(Message::Key(Key::Esc));
    let _ = model.update(Message::Key(Key::Char(':')));
    let _ = model.update(Message::Key(Key::Home));
    let _ = model.update(Message::Key(Key::Esc));
    let _ = model.update(Message::Key(Key::Char(':')));
    typed(&mut model, "x");
    assert_eq!(model.cursor_back, 0);
}

#[test]
fn shift_and_an_arrow_moves_the_crosshair_five_centimetres_and_the_map_shows_where() {
    let (snapshot, _dir) = running_snapshot();
    let mut model = model_of(snapshot);
    let _ = model.update(Message::Key(Key::Char('i')));
    let _ = model.update(Message::Key(Key::ShiftArrow(1, 0)));
    let _ = model.update(Message::Key(Key::Up));
    let Mode::Form(form) = &model.mode else {
        panic!("no form: {:?}", model.mode)
    };
    assert_eq!(form.crosshair, [0.05, 0.01]);
    let screen = text(&render(&mut model, 160, 50));
    assert!(
        screen.contains("crosshair + (+0.050, +0.010) m"),
        "{screen}"
    );
}

#[test]
fn the_last_episode_is_replayed_once_however_many_snapshots_show_it() {
    // An idle console took a snapshot every 33 ms, each replaying the last episode: a
    // 2,000-point injection kept both cores busy (issue 21).
    let (mut worker, _dir) = worker_at_first_request();
    let made = worker.episode_views_made();
    let first = worker.snapshot().episode.expect("an episode to draw");
    for _ in 0..5 {
        assert_eq!(worker.snapshot().episode.as_ref(), Some(&first));
    }
    assert_eq!(worker.episode_views_made(), made + 1, "made once");
    let number = first.number;
    assert_eq!(
        worker.driver().unwrap().episode_view(number).as_ref(),
        Some(&first),
        "the kept view is the episode's"
    );
    // The next episode is made once too.
    let mut events = Vec::new();
    worker.handle(Command::Act(OperatorAction::Decline), &mut events);
    worker.handle(Command::StepOnce, &mut events);
    worker.work(std::time::Duration::from_secs(1), &mut events);
    let next = worker.snapshot().episode.expect("an episode to draw");
    let _ = worker.snapshot();
    assert!(next.number > number, "{} after {number}", next.number);
    assert_eq!(worker.episode_views_made(), made + 2);
}

#[test]
fn a_paste_beyond_the_line_cap_is_cut_and_says_so() {
    use crate::console::pasted_text::MAX_TYPED_LINE;
    // A 19 KB paste stalled the console's input for minutes (issue 21).
    let pasted = "0.1 0.1 ".repeat(19 << 7);
    for opening in [':', 'S'] {
        let mut model = Model::new(false);
        let _ = model.update(Message::Key(Key::Char(opening)));
        let _ = model.update(Message::Key(Key::CtrlU));
        let _ = model.update(Message::Paste(pasted.clone()));
        let (Mode::CommandLine(line, error) | Mode::Path(_, line, error)) = &model.mode else {
            panic!("the line closed: {:?}", model.mode)
        };
        assert_eq!(line.len(), MAX_TYPED_LINE);
        let error = error.as_deref().unwrap_or_default();
        assert!(
            error.contains(&format!(
                "paste cut: {} of its {} bytes left out",
                pasted.len() - MAX_TYPED_LINE,
                pasted.len()
            )),
            "{error}"
        );
        // Drawn at 80 columns, the line keeps to the message rows.
        let mut terminal = Terminal::new(TestBackend::new(80, 24)).unwrap();
        terminal
            .draw(|f| {
                let _ = view::draw(f, &model);
            })
            .unwrap();
    }
}
