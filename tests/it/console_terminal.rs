//! The console end to end in a real terminal, through tmux: answering by keys, injecting
//! by the command line, saving, quitting, and what the run leaves behind; resizing
//! mid-run; the terminal given back in cooked mode after a panic; the refusal to open
//! without a terminal; and a resume of a save whose world changed, refused naming the file
//! unless `--accept-changed`. Every session runs on a tmux server of its own (`-L`, no user
//! configuration), writes only into a temporary folder, and is killed when its test ends,
//! also when it fails.
// The console is the `tui` feature; without it (`--no-default-features`) there is none.
#![cfg(feature = "tui")]

use std::path::Path;
use std::process::{Command, Output};
use std::time::{Duration, Instant};

use crate::common::{self, SGIM};
const SCENARIO: &str = "scenarios/yumi_operator.ron";
/// How long a screen may take to show what is waited for; generous, the machine is shared.
const DEADLINE: Duration = Duration::from_secs(30);
const POLL: Duration = Duration::from_millis(100);

/// A detached tmux session running one shell command, killed (with its server) on drop.
struct TmuxSession {
    server: String,
    name: String,
}

impl TmuxSession {
    /// Starts `command` in a `width` x `height` terminal, in the package's folder.
    fn start(suffix: &str, width: u16, height: u16, command: &str) -> Self {
        let name = format!("sgim-console-{}-{suffix}", std::process::id());
        let session = Self {
            server: name.clone(),
            name,
        };
        let output = session.tmux(&[
            "new-session",
            "-d",
            "-s",
            &session.name,
            "-x",
            &width.to_string(),
            "-y",
            &height.to_string(),
            "-c",
            env!("CARGO_MANIFEST_DIR"),
            command,
        ]);
        assert!(
            output.status.success(),
            "tmux could not start `{command}`: {}",
            String::from_utf8_lossy(&output.stderr)
        );
        session
    }

    fn tmux(&self, args: &[&str]) -> Output {
        Command::new("tmux")
            .args(["-L", &self.server, "-f", "/dev/null"])
            .args(args)
            .output()
            .expect("tmux is installed (.ci/run installs it)")
    }

    /// The visible screen as text.
    fn screen(&self) -> String {
        let output = self.tmux(&["capture-pane", "-p", "-t", &self.name]);
        String::from_utf8_lossy(&output.stdout).into_owned()
    }

    /// Sends tmux key names (`Enter`, `Escape`, `q`, ...).
    fn keys(&self, keys: &[&str]) {
        let mut args = vec!["send-keys", "-t", &self.name];
        args.extend_from_slice(keys);
        assert!(self.tmux(&args).status.success(), "tmux send-keys {keys:?}");
    }

    /// Types `text` as it is, one character after the other.
    fn type_text(&self, text: &str) {
        assert!(
            self.tmux(&["send-keys", "-t", &self.name, "-l", text])
                .status
                .success(),
            "tmux send-keys -l {text:?}"
        );
    }

    /// Types a command line (`:` included) and runs it.
    fn command_line(&self, line: &str) {
        self.keys(&[":"]);
        self.wait_for(&format!("`:` prompt before {line:?}"), |s| {
            s.contains("Enter run")
        });
        self.type_text(line);
        self.keys(&["Enter"]);
    }

    /// A tmux format of the pane (`#{alternate_on}`, `#{window_width}`, ...).
    fn format(&self, format: &str) -> String {
        let output = self.tmux(&["display-message", "-p", "-t", &self.name, format]);
        String::from_utf8_lossy(&output.stdout).trim().to_string()
    }

    fn resize(&self, width: u16, height: u16) {
        let output = self.tmux(&[
            "resize-window",
            "-t",
            &self.name,
            "-x",
            &width.to_string(),
            "-y",
            &height.to_string(),
        ]);
        assert!(
            output.status.success(),
            "tmux resize-window to {width} x {height}: {}",
            String::from_utf8_lossy(&output.stderr)
        );
    }

    /// Polls the screen until `done` holds, and returns it; fails with the last screen.
    fn wait_for(&self, what: &str, done: impl Fn(&str) -> bool) -> String {
        let deadline = Instant::now() + DEADLINE;
        loop {
            let screen = self.screen();
            if done(&screen) {
                return screen;
            }
            assert!(
                Instant::now() < deadline,
                "waited {DEADLINE:?} for {what}; the screen:\n{screen}"
            );
            std::thread::sleep(POLL);
        }
    }

    /// Polls the screen until it shows `text`.
    fn wait_for_text(&self, text: &str) -> String {
        self.wait_for(&format!("{text:?}"), |s| s.contains(text))
    }

    /// Quits the console (confirming when it asks) and waits for the shell's line after it.
    fn quit(&self) -> String {
        self.keys(&["q"]);
        let deadline = Instant::now() + DEADLINE;
        let mut confirmed = false;
        loop {
            let screen = self.screen();
            if screen.contains(AFTER_CONSOLE) {
                return screen;
            }
            if !confirmed && screen.contains("n stays") {
                self.keys(&["y"]);
                confirmed = true;
            }
            assert!(
                Instant::now() < deadline,
                "the console did not close within {DEADLINE:?}; the screen:\n{screen}"
            );
            std::thread::sleep(POLL);
        }
    }

    /// Asserts the terminal is the shell's again: main screen, no mouse reporting.
    fn assert_terminal_given_back(&self) {
        assert_eq!(
            self.format("#{alternate_on}"),
            "0",
            "still on the alternate screen"
        );
        assert_eq!(
            self.format("#{mouse_any_flag}"),
            "0",
            "mouse still captured"
        );
    }
}

impl Drop for TmuxSession {
    fn drop(&mut self) {
        // The server leaves its socket file behind when killed.
        let socket = self.format("#{socket_path}");
        let _ = self.tmux(&["kill-session", "-t", &self.name]);
        let _ = self.tmux(&["kill-server"]);
        if !socket.is_empty() {
            let _ = std::fs::remove_file(socket);
        }
    }
}

/// What the shell prints once the console has exited, with its exit code.
const AFTER_CONSOLE: &str = "shell after the console: exit";

/// A shell command opening the console on the operator scenario with its run folder and
/// save in `dir`, then reporting the exit code and keeping the pane open.
fn console_command(dir: &Path, prefix: &str) -> String {
    console_command_on(dir, prefix, SCENARIO)
}

/// The same on `scenario`.
fn console_command_on(dir: &Path, prefix: &str, scenario: &str) -> String {
    format!(
        "{prefix}{SGIM} console {scenario} --out '{}' --save '{}'; echo \"{AFTER_CONSOLE} $?\"; sleep 600",
        dir.join("run").display(),
        dir.join("console.save").display()
    )
}

/// The operator scenario in the waiting protocol, written into `dir`.
fn waiting_scenario(dir: &Path) -> String {
    scenario_variant(dir, "waiting.ron", "mode: Inbox,", "mode: Wait,")
}

/// The operator scenario with `from` replaced by `to`, written into `dir` as `name`.
fn scenario_variant(dir: &Path, name: &str, from: &str, to: &str) -> String {
    let text =
        std::fs::read_to_string(Path::new(env!("CARGO_MANIFEST_DIR")).join(SCENARIO)).unwrap();
    assert!(text.contains(from), "{SCENARIO} has no {from:?}");
    let path = dir.join(name);
    std::fs::write(&path, text.replace(from, to)).unwrap();
    path.display().to_string()
}

/// The episode count the status line shows (`ep 1,234/25,000`).
fn episodes_shown(screen: &str) -> usize {
    let line = status_line(screen);
    let after = line.split("ep ").nth(1).unwrap_or("");
    after
        .split('/')
        .next()
        .unwrap_or("")
        .replace(',', "")
        .parse()
        .unwrap_or(0)
}

fn status_line(screen: &str) -> &str {
    screen.lines().next().unwrap_or("")
}

fn assert_no_panic(screen: &str) {
    assert!(
        !screen.contains("panicked"),
        "a panic on the screen:\n{screen}"
    );
}

/// `(name, count)` of the `strategies:` line of `sgim inspect`.
fn strategy_counts(inspection: &str) -> Vec<(String, usize)> {
    let line = inspection
        .lines()
        .find_map(|l| l.strip_prefix("strategies: "))
        .unwrap_or_else(|| panic!("no strategies line in:\n{inspection}"));
    line.split(", ")
        .filter(|entry| !entry.trim().is_empty())
        .map(|entry| {
            let (name, count) = entry.rsplit_once(' ').expect("`name count`");
            (name.to_string(), count.parse().expect("a count"))
        })
        .collect()
}

#[test]
#[allow(clippy::too_many_lines)] // one session in a real terminal, key by key
fn an_operator_answers_injects_saves_and_quits_and_the_journal_replays_the_run() {
    let dir = tempfile::tempdir().unwrap();
    let saved = dir.path().join("second.save");
    // A budget the learner cannot finish while the person types (it never waits for them).
    let scenario = scenario_variant(
        dir.path(),
        "long.ron",
        "episodes: 25000,",
        "episodes: 1000000,",
    );
    let console = TmuxSession::start(
        "operator",
        160,
        50,
        &console_command_on(dir.path(), "", &scenario),
    );

    let inbox = console.wait_for("a request in the inbox", |s| {
        s.contains("Inbox · ") && s.contains("> 1. #")
    });
    assert!(!status_line(&inbox).contains("WAITING"), "{inbox}");
    // At full speed a request lives its 2,000 episodes for about a second, less than a
    // person takes to answer (an answer to a request gone runs as an injection): 100
    // episodes a second gives it 20 s, and the learner still runs while the form is open.
    console.keys(&["-", "-", "-", "-"]);
    console.wait_for("the speed at 100 a second", |s| {
        status_line(s).contains("100/s")
    });

    // The teacher's suggestion in the kind previewed nearer the goal, previewed, then
    // sent; the learner runs on while the form is open.
    console.keys(&["t"]);
    let in_form =
        |s: &str| s.contains("procedure · next point") || s.contains("pointing · touch points");
    let form = console.wait_for("the answer form", in_form);
    let opened_at = episodes_shown(&form);
    console.wait_for("episodes running while the form is open", |s| {
        episodes_shown(s) > opened_at + 20 && in_form(s)
    });
    console.keys(&["Enter"]);
    let preview = console.wait_for_text("Enter sends");
    assert!(preview.contains("policy of "), "no policy size:\n{preview}");
    console.keys(&["Enter"]);
    // The log's last line of an answer: what it reached.
    console.wait_for_text("answer's episode");

    console.command_line("inject pointing -0.12 0 0.1 0.1");
    console.wait_for_text("injected: episode");
    // A procedure's steps must be in spaces already reached: the pointing just reached
    // omega1 (omega2 would be refused, "omega2 was never reached").
    console.command_line("inject procedure omega1 0.1 0.1 | omega0 -0.1 -0.05");
    console.wait_for("a second injection", |s| {
        s.matches("injected: episode").count() == 2
    });

    console.command_line(&format!("save {}", saved.display()));
    let screen = console.wait_for_text(&format!("saved {}", saved.display()));
    assert_no_panic(&screen);

    let closed = console.quit();
    assert!(
        closed.contains("console closed; outputs in"),
        "no closing line:\n{closed}"
    );
    assert!(
        closed.contains(&format!("{AFTER_CONSOLE} 0")),
        "the console did not exit with 0:\n{closed}"
    );
    console.assert_terminal_given_back();

    // The save shows the operator's episodes: the answer and the injection.
    let inspect = common::sgim(&["inspect", saved.to_str().unwrap()]);
    assert!(inspect.status.success(), "sgim inspect failed: {inspect:?}");
    let inspection = String::from_utf8_lossy(&inspect.stdout).into_owned();
    assert!(
        inspection.contains("scenario yumi_operator (sgim-pb)"),
        "{inspection}"
    );
    let counts = strategy_counts(&inspection);
    let operator: usize = counts
        .iter()
        .filter(|(name, _)| name.starts_with("operator-"))
        .map(|(_, count)| count)
        .sum();
    assert!(
        operator >= 3,
        "the answer and the two injections are not all counted:\n{inspection}"
    );
    assert!(
        counts.iter().any(|(name, _)| name == "operator-policy"),
        "no injected pointing policy:\n{inspection}"
    );

    // The run folder, with the journal of what the operator did.
    let run = dir.path().join("run");
    for file in [
        "episodes.csv",
        "eval.csv",
        "summary.json",
        "evaluation.svg",
        "strategies.svg",
        "console.log",
        "operator_journal.ron",
    ] {
        assert!(run.join(file).is_file(), "no {file} in the run folder");
    }
    let journal = std::fs::read_to_string(run.join("operator_journal.ron")).unwrap();
    assert!(journal.contains("AnswerRequest("), "{journal}");
    assert!(journal.contains("Inject(Pointing("), "{journal}");
    assert!(journal.contains("Inject(Procedure("), "{journal}");

    // Headless, the journal replays the console's episodes exactly.
    let episodes = std::fs::read(run.join("episodes.csv")).unwrap();
    let count = episodes.iter().filter(|b| **b == b'\n').count() - 1;
    let replay = dir.path().join("replay");
    let output = common::command()
        .args(["run", &scenario, "--operator"])
        .arg(run.join("operator_journal.ron"))
        .args(["--episodes", &count.to_string(), "--out"])
        .arg(&replay)
        .arg("--save")
        .arg(dir.path().join("replay.save"))
        .output()
        .unwrap();
    assert!(output.status.success(), "the replay failed: {output:?}");
    let replayed = std::fs::read(replay.join("episodes.csv")).unwrap();
    assert!(
        replayed == episodes,
        "the replay's episodes.csv differs from the console's:\n{}\n---\n{}",
        String::from_utf8_lossy(&episodes),
        String::from_utf8_lossy(&replayed)
    );
    reopened_beside(dir.path(), &scenario);
}

/// The same console opened again on the first session's save and run folder: it asks, and
/// a new session beside it leaves the first one's save, journal and episodes byte for byte.
fn reopened_beside(dir: &Path, scenario: &str) {
    let run = dir.join("run");
    let first = |name: &str| std::fs::read(run.join(name)).unwrap();
    let (journal, episodes) = (first("operator_journal.ron"), first("episodes.csv"));
    let save = std::fs::read(dir.join("console.save")).unwrap();
    let again = TmuxSession::start("again", 160, 50, &console_command_on(dir, "", scenario));
    let asked = again.wait_for_text("start a new one beside it");
    assert!(asked.contains("holds a saved run"), "{asked}");
    assert!(asked.contains("an operator's journal"), "{asked}");
    again.keys(&["n", "Enter"]);
    again.wait_for("the new session's console", |s| s.contains("Inbox · "));
    let closed = again.quit();
    assert!(closed.contains(&format!("{AFTER_CONSOLE} 0")), "{closed}");
    assert!(
        first("operator_journal.ron") == journal,
        "the first journal changed"
    );
    assert!(
        first("episodes.csv") == episodes,
        "the first episodes changed"
    );
    assert!(
        std::fs::read(dir.join("console.save")).unwrap() == save,
        "the first save changed"
    );
    assert!(dir.join("console.2.save").is_file(), "no save beside");
    assert!(dir.join("run.2").join("operator_journal.ron").is_file());
}

#[test]
fn a_click_on_the_table_map_adds_a_point_and_esc_keeps_the_request_open() {
    let dir = tempfile::tempdir().unwrap();
    let scenario = waiting_scenario(dir.path());
    let console = TmuxSession::start(
        "mouse",
        160,
        50,
        &console_command_on(dir.path(), "", &scenario),
    );
    console.wait_for("a request to the operator", |s| {
        status_line(s).contains("WAITING") && s.contains("Request · operator-")
    });
    console.keys(&["a"]);
    console.wait_for_text("paused while you type");
    // The table map fills the top left at 160 x 50: a left click (SGR mouse reports, as
    // the terminal sends them with the console's mouse capture on) in its middle.
    console.type_text("\u{1b}[<0;30;15M\u{1b}[<0;30;15m");
    let clicked = console.wait_for_text("1. omega0");
    assert!(
        clicked.contains("pointer ("),
        "no pointer coordinates:\n{clicked}"
    );
    console.keys(&["BSpace"]);
    console.wait_for("the point removed", |s| !s.contains("1. omega0"));
    // The keyboard's crosshair adds a point too.
    console.keys(&["Right", "Space"]);
    console.wait_for_text("1. omega0");
    console.keys(&["Escape"]);
    let closed = console.wait_for("the form closed", |s| !s.contains("1. omega0"));
    assert!(
        status_line(&closed).contains("WAITING") && closed.contains("Request · operator-"),
        "Esc did not keep the request open:\n{closed}"
    );
    console.quit();
    console.assert_terminal_given_back();
}

#[test]
fn resizing_mid_run_redraws_the_reduced_layout_then_the_too_small_message() {
    let dir = tempfile::tempdir().unwrap();
    let console = TmuxSession::start("resize", 160, 50, &console_command(dir.path(), ""));
    let drawn = |s: &str| status_line(s).contains("yumi_operator · sgim-pb · seed 0");
    console.wait_for("the full layout", |s| {
        drawn(s) && s.contains("Strategies ·")
    });

    console.resize(80, 24);
    let reduced = console.wait_for("the reduced layout at 80 x 24", |s| {
        drawn(s) && s.contains("Table") && s.lines().all(|l| l.chars().count() <= 80)
    });
    assert_no_panic(&reduced);
    assert_eq!(console.format("#{window_width}x#{window_height}"), "80x24");

    console.resize(60, 20);
    let small = console.wait_for_text("sgim needs a terminal of at least 80 x 24");
    assert!(small.contains("this one is 60 x"), "{small}");
    assert_no_panic(&small);

    console.resize(160, 50);
    let full = console.wait_for("the full layout again", |s| {
        drawn(s) && s.contains("Strategies ·")
    });
    assert_no_panic(&full);

    let closed = console.quit();
    assert!(
        closed.contains(&format!("{AFTER_CONSOLE} 0")),
        "the console did not exit with 0:\n{closed}"
    );
    console.assert_terminal_given_back();
}

/// `sgim` without a command takes the console's options (`cargo run --release -- --save S`
/// is what a newcomer types after the README's first command): the console opens on the
/// embedded operator scenario and saves where it was told.
#[test]
fn sgim_without_a_command_takes_the_consoles_options() {
    let dir = tempfile::tempdir().unwrap();
    let (run, save) = (dir.path().join("run"), dir.path().join("mine.save"));
    let command = format!(
        "{SGIM} --out '{}' --save '{}'; echo \"{AFTER_CONSOLE} $?\"; sleep 600",
        run.display(),
        save.display()
    );
    let console = TmuxSession::start("bare", 160, 50, &command);
    console.wait_for("the console on the embedded operator scenario", |s| {
        status_line(s).contains("yumi_operator · sgim-pb · seed 0")
    });
    let closed = console.quit();
    assert!(
        closed.contains(&format!("{AFTER_CONSOLE} 0")),
        "the console did not exit with 0:\n{closed}"
    );
    assert!(save.is_file(), "no save at {}", save.display());
    assert!(
        run.join("episodes.csv").is_file(),
        "no run folder at {}",
        run.display()
    );
}

/// `SGIM_CONSOLE_PANIC_AFTER_MS=N` makes the console's UI thread panic after N ms; the
/// panic hook must give the terminal back in cooked mode before the message is printed.
#[test]
fn a_panic_in_the_console_leaves_the_terminal_in_cooked_mode() {
    let dir = tempfile::tempdir().unwrap();
    let modes = dir.path().join("stty.txt");
    let command = format!(
        "SGIM_CONSOLE_PANIC_AFTER_MS=2000 {SGIM} console {SCENARIO} --out '{}' --save '{}'; rc=$?; stty -a > '{}'; echo \"{AFTER_CONSOLE} $rc\"; sleep 600",
        dir.path().join("run").display(),
        dir.path().join("console.save").display(),
        modes.display()
    );
    let console = TmuxSession::start("panic", 160, 50, &command);
    let screen = console.wait_for_text(AFTER_CONSOLE);
    assert!(
        screen.contains("panicked"),
        "no panic message on the main screen:\n{screen}"
    );
    assert!(
        !screen.contains(&format!("{AFTER_CONSOLE} 0")),
        "the console exited with 0 after a panic:\n{screen}"
    );
    console.assert_terminal_given_back();
    let modes = std::fs::read_to_string(&modes).unwrap();
    let flags: Vec<&str> = modes.split_whitespace().collect();
    for flag in ["icanon", "echo"] {
        assert!(
            flags.contains(&flag),
            "`{flag}` is not set after the panic (raw mode left on):\n{modes}"
        );
    }
}

#[test]
fn without_a_terminal_the_console_points_to_sgim_run() {
    let dir = tempfile::tempdir().unwrap();
    let run = dir.path().join("run");
    let save = dir.path().join("console.save");
    let mut console = common::command();
    console
        .args(["console", SCENARIO, "--out"])
        .arg(&run)
        .arg("--save")
        .arg(&save);
    // `sgim` alone opens the console on the embedded default scenario, with its options
    // too.
    let mut bare = common::command();
    bare.arg("--out").arg(&run).arg("--save").arg(&save);
    for mut sgim in [console, common::command(), bare] {
        let output = sgim
            .stdout(std::process::Stdio::piped())
            .stderr(std::process::Stdio::piped())
            .output()
            .unwrap();
        let stderr = String::from_utf8_lossy(&output.stderr);
        assert_eq!(output.status.code(), Some(2), "{sgim:?}: {stderr}");
        assert!(stderr.contains("sgim run"), "{sgim:?}: {stderr}");
        assert!(
            output.stdout.is_empty(),
            "{sgim:?} wrote on standard output"
        );
    }
    assert!(
        !run.exists() && !save.exists(),
        "the refused console wrote files"
    );
}

#[test]
fn a_second_console_on_a_running_sessions_save_is_refused_and_the_first_runs_on() {
    let dir = tempfile::tempdir().unwrap();
    let scenario = scenario_variant(
        dir.path(),
        "long.ron",
        "episodes: 25000,",
        "episodes: 1000000,",
    );
    let first = TmuxSession::start(
        "first",
        160,
        50,
        &console_command_on(dir.path(), "", &scenario),
    );
    first.wait_for("the first console's inbox", |s| s.contains("Inbox · "));
    let second = TmuxSession::start(
        "second",
        160,
        50,
        &console_command_on(dir.path(), "", &scenario),
    );
    let refused = second.wait_for_text(AFTER_CONSOLE);
    assert!(
        refused.contains("another sgim process is writing this save"),
        "{refused}"
    );
    assert!(
        !refused.contains(&format!("{AFTER_CONSOLE} 0")),
        "{refused}"
    );
    // The first console is untouched and goes on.
    let before = episodes_shown(&first.screen());
    first.wait_for("the first console running on", |s| {
        episodes_shown(s) > before
    });
    let closed = first.quit();
    assert!(closed.contains(&format!("{AFTER_CONSOLE} 0")), "{closed}");
}

/// A 20-episode headless run of the YuMi as a URDF of the test's own in `dir`, saved as
/// `dir/console.save` with its run folder `dir/run`; returns the URDF.
fn saved_own_arm_run(dir: &Path) -> std::path::PathBuf {
    let urdf = dir.join("arm.urdf");
    std::fs::write(&urdf, sgim::world::urdf::EMBEDDED_YUMI_URDF).unwrap();
    let scenario = dir.join("arm.ron");
    std::fs::write(
        &scenario,
        format!(
            "(name: \"own_arm\", algorithm: \"random-policy\", episodes: 40, world: Arm(urdf: Some({:?}), surface_z: -0.10, left_arm: true), evaluation: (every: 10))",
            urdf.display()
        ),
    )
    .unwrap();
    common::ok(common::sgim_with([
        "run".as_ref(),
        scenario.as_os_str(),
        "--episodes".as_ref(),
        "20".as_ref(),
        "--out".as_ref(),
        dir.join("run").as_os_str(),
        "--save".as_ref(),
        dir.join("console.save").as_os_str(),
    ]));
    urdf
}

/// `sgim console --resume dir/console.save EXTRA`, then the exit code, as a shell command.
fn resume_command(dir: &Path, extra: &str) -> String {
    format!(
        "{SGIM} console --resume '{}' {extra}; echo \"{AFTER_CONSOLE} $?\"; sleep 600",
        dir.join("console.save").display()
    )
}

#[test]
fn a_resume_of_a_changed_world_is_refused_naming_the_file_unless_accepted() {
    let dir = tempfile::tempdir().unwrap();
    let urdf = saved_own_arm_run(dir.path());
    // The hand's box made taller between the save and the resume.
    let text = std::fs::read_to_string(&urdf).unwrap();
    let edited = text.replacen("0.084 0.07 0.094", "0.084 0.07 0.124", 1);
    assert_ne!(edited, text, "the URDF has the hand's box");
    std::fs::write(&urdf, edited).unwrap();
    let save = std::fs::read(dir.path().join("console.save")).unwrap();

    let refused = TmuxSession::start("changed", 160, 50, &resume_command(dir.path(), ""));
    let screen = refused.wait_for_text(AFTER_CONSOLE);
    assert_no_panic(&screen);
    // The message may wrap: compare it without the line breaks.
    let joined = screen.replace('\n', "");
    assert!(
        joined.contains(&format!("{}: changed since the save", urdf.display()))
            && joined.contains("--accept-changed"),
        "{screen}"
    );
    assert!(!screen.contains(&format!("{AFTER_CONSOLE} 0")), "{screen}");
    assert!(
        std::fs::read(dir.path().join("console.save")).unwrap() == save,
        "the refused console changed the save"
    );

    let accepted = TmuxSession::start(
        "accepted",
        160,
        50,
        &resume_command(dir.path(), "--accept-changed"),
    );
    // The save's budget is its 20 episodes: the console opens on the finished run.
    let screen = accepted.wait_for("the resumed console", |s| {
        status_line(s).contains("own_arm · random-policy") && episodes_shown(s) == 20
    });
    assert_no_panic(&screen);
    let closed = accepted.quit();
    assert!(closed.contains(&format!("{AFTER_CONSOLE} 0")), "{closed}");
    accepted.assert_terminal_given_back();
    let summary: serde_json::Value =
        serde_json::from_slice(&std::fs::read(dir.path().join("run/summary.json")).unwrap())
            .unwrap();
    assert_eq!(
        summary["accepted_changes"][0]["file"],
        urdf.display().to_string(),
        "{summary}"
    );
}

#[test]
fn a_load_of_a_changed_world_is_refused_naming_the_command_that_accepts_it() {
    let dir = tempfile::tempdir().unwrap();
    let own = dir.path().join("own");
    std::fs::create_dir(&own).unwrap();
    let urdf = saved_own_arm_run(&own);
    let text = std::fs::read_to_string(&urdf).unwrap();
    let edited = text.replacen("0.084 0.07 0.094", "0.084 0.07 0.124", 1);
    assert_ne!(edited, text, "the URDF has the hand's box");
    std::fs::write(&urdf, edited).unwrap();
    let saved = own.join("console.save");
    let before = std::fs::read(&saved).unwrap();

    let console = TmuxSession::start("load-changed", 160, 50, &console_command(dir.path(), ""));
    console.wait_for("the console running", |s| episodes_shown(s) > 0);
    // Answered the question of the unsaved episodes, when there is one.
    let load = |line: &str, what: &str, done: &dyn Fn(&str) -> bool| {
        console.command_line(line);
        let confirmed = std::cell::Cell::new(false);
        console.wait_for(what, |s| {
            if !confirmed.get() && s.contains("and leave this run") {
                console.keys(&["y"]);
                confirmed.set(true);
            }
            done(s)
        })
    };
    let refused = load(
        &format!("load {}", saved.display()),
        "the load refused",
        &|s| s.replace('\n', "").contains("nothing was loaded"),
    );
    assert_no_panic(&refused);
    // The message wraps over the rows above the keys: read them as one line.
    let rows: Vec<&str> = refused.lines().collect();
    let message = rows[rows.len().saturating_sub(5)..rows.len() - 1].join(" ");
    let joined = message.split_whitespace().collect::<Vec<_>>().join(" ");
    assert!(
        joined.contains(&format!("{}: changed since the save", urdf.display()))
            && joined.contains(&format!(":load {} --accept-changed", saved.display())),
        "{refused}"
    );
    assert!(
        std::fs::read(&saved).unwrap() == before,
        "the refused load changed the save"
    );
    // The running session goes on.
    let shown = episodes_shown(&refused);
    console.wait_for("the console still running", |s| {
        status_line(s).contains("yumi_operator") && episodes_shown(s) > shown
    });

    let loaded = load(
        &format!("load {} --accept-changed", saved.display()),
        "the changed save loaded",
        &|s| status_line(s).contains("own_arm · random-policy") && episodes_shown(s) == 20,
    );
    assert_no_panic(&loaded);
    let closed = console.quit();
    assert!(closed.contains(&format!("{AFTER_CONSOLE} 0")), "{closed}");
    let summary: serde_json::Value =
        serde_json::from_slice(&std::fs::read(own.join("run/summary.json")).unwrap()).unwrap();
    assert_eq!(
        summary["accepted_changes"][0]["file"],
        urdf.display().to_string(),
        "{summary}"
    );
}
