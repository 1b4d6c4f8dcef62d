//! Helpers shared by the integration tests.
#![allow(dead_code)]

pub mod mesh_fixtures;

use std::ffi::OsStr;
use std::path::{Path, PathBuf};
use std::process::{Child, Command, Output, Stdio};

use sgim::math::Real;

/// The `sgim` binary.
pub const SGIM: &str = env!("CARGO_BIN_EXE_sgim");

/// The `sgim` binary as a command run from the package root, for a test to add its
/// arguments, environment and pipes. Every test that runs the binary starts here.
pub fn command() -> Command {
    let mut command = Command::new(SGIM);
    command.current_dir(env!("CARGO_MANIFEST_DIR"));
    command
}

/// Runs the `sgim` binary from the repository root.
pub fn sgim(args: &[&str]) -> Output {
    sgim_with(args)
}

/// Runs `sgim` with any arguments (paths among them) from the repository root.
pub fn sgim_with<I, S>(args: I) -> Output
where
    I: IntoIterator<Item = S>,
    S: AsRef<OsStr>,
{
    command().args(args).output().expect("sgim runs")
}

/// Starts `sgim` from the repository root with its output thrown away: a process for the
/// test to kill or wait for.
pub fn spawn_quiet<I, S>(args: I) -> Child
where
    I: IntoIterator<Item = S>,
    S: AsRef<OsStr>,
{
    command()
        .args(args)
        .stdout(Stdio::null())
        .stderr(Stdio::null())
        .spawn()
        .expect("sgim starts")
}

/// Waits (at most 60 s) until `path` exists: a process started by the test has got that
/// far (a run's first save, its first output).
pub fn wait_for(path: &std::path::Path) {
    let started = std::time::Instant::now();
    while !path.exists() {
        assert!(
            started.elapsed() < std::time::Duration::from_secs(60),
            "no {}",
            path.display()
        );
        std::thread::sleep(std::time::Duration::from_millis(1));
    }
}

/// Runs `command` (stdin closed) under a watchdog: its output once it ends, or a failed
/// test naming `what` if it is still running after `deadline`, the process killed then.
/// Not a measure of speed: a bound on work that grew without one (issue 21).
pub fn within_deadline(mut command: Command, deadline: std::time::Duration, what: &str) -> Output {
    let dir = tempfile::tempdir().expect("a temporary folder");
    let (out, err) = (dir.path().join("stdout"), dir.path().join("stderr"));
    let mut child = command
        .stdin(Stdio::null())
        .stdout(std::fs::File::create(&out).expect("stdout's file"))
        .stderr(std::fs::File::create(&err).expect("stderr's file"))
        .spawn()
        .expect("sgim starts");
    let started = std::time::Instant::now();
    let status = loop {
        if let Some(status) = child.try_wait().expect("the child is there") {
            break status;
        }
        if started.elapsed() > deadline {
            let _ = child.kill();
            let _ = child.wait();
            panic!(
                "{what}: still running after {} s, killed by the watchdog; its stderr so far: {}",
                deadline.as_secs(),
                String::from_utf8_lossy(&std::fs::read(&err).unwrap_or_default())
            );
        }
        std::thread::sleep(std::time::Duration::from_millis(20));
    };
    Output {
        status,
        stdout: std::fs::read(&out).expect("stdout is read"),
        stderr: std::fs::read(&err).expect("stderr is read"),
    }
}

/// A temporary folder for one headless run: its run folder `out` and its save `save`,
/// both inside, so that nothing is written into the checkout.
pub struct RunFolder {
    /// The temporary folder (removed on drop).
    pub dir: tempfile::TempDir,
    /// `DIR/run`.
    pub out: PathBuf,
    /// `DIR/run.save`.
    pub save: PathBuf,
}

impl RunFolder {
    /// A fresh temporary folder.
    pub fn new() -> Self {
        let dir = tempfile::tempdir().expect("a temporary folder");
        let out = dir.path().join("run");
        let save = dir.path().join("run.save");
        Self { dir, out, save }
    }

    /// `sgim run ARGS --out OUT --save SAVE`, as a command to adjust (environment, folder).
    pub fn run_command<I, S>(&self, args: I) -> Command
    where
        I: IntoIterator<Item = S>,
        S: AsRef<OsStr>,
    {
        let mut command = command();
        command
            .arg("run")
            .args(args)
            .arg("--out")
            .arg(&self.out)
            .arg("--save")
            .arg(&self.save);
        command
    }

    /// `sgim run ARGS --out OUT --save SAVE`, run to its end.
    pub fn run<I, S>(&self, args: I) -> Output
    where
        I: IntoIterator<Item = S>,
        S: AsRef<OsStr>,
    {
        self.run_command(args).output().expect("sgim runs")
    }
}

impl Default for RunFolder {
    fn default() -> Self {
        Self::new()
    }
}

/// `output`, once it is known to have succeeded (its stderr is the failure's message).
pub fn ok(output: Output) -> Output {
    assert!(
        output.status.success(),
        "{}",
        String::from_utf8_lossy(&output.stderr)
    );
    output
}

/// Plain Euclidean distance.
pub fn distance(a: &[Real], b: &[Real]) -> Real {
    a.iter()
        .zip(b)
        .map(|(x, y)| (x - y).powi(2))
        .sum::<Real>()
        .sqrt()
}

/// The separator line of a save of formats 3 to 5, up to its checksum.
pub const SEPARATOR: &str = "\n// sgim save body follows: postcard, header crc32 0x";
/// The separator line of a format-6 save, up to its checksum.
pub const SEGMENTS_SEPARATOR: &str = "\n// sgim save segments follow: postcard, header crc32 0x";

/// A save of format 3 or later split into its header text (with its last newline) and
/// what follows its separator line (a body, or segments).
pub fn save_parts(bytes: &[u8]) -> (String, Vec<u8>) {
    let (at, separator) = [SEPARATOR, SEGMENTS_SEPARATOR]
        .iter()
        .find_map(|separator| {
            bytes
                .windows(separator.len())
                .position(|w| w == separator.as_bytes())
                .map(|at| (at, *separator))
        })
        .expect("a save of format 3 or later");
    let header = String::from_utf8(bytes[..at + 1].to_vec()).expect("a text header");
    let body = bytes[at + separator.len() + 9..].to_vec();
    (header, body)
}

/// A save made of `header` and `body` (a format-6 head, saying `base_episodes`, and
/// segments, or an older header and body), its header checksum computed anew (what a
/// careful hand edit of the header would do).
pub fn reframe(header: &str, body: &[u8]) -> Vec<u8> {
    let separator = if header.contains("base_episodes:") {
        SEGMENTS_SEPARATOR
    } else {
        SEPARATOR
    };
    let crc = sgim::session::save::checksum::crc32(header.as_bytes());
    let mut bytes = header.as_bytes().to_vec();
    bytes.extend_from_slice(format!("{}{crc:08x}\n", &separator[1..]).as_bytes());
    bytes.extend_from_slice(body);
    bytes
}

/// The state a save holds (learner state, evaluations, budget, output marks), as bytes:
/// the save read and encoded whole again without its head (whose scenario and run folder
/// name where it came from). Two saves with the same state bytes continue the same way,
/// however their segments fell.
pub fn state_bytes(path: &std::path::Path) -> Vec<u8> {
    let mut record =
        sgim::session::read_unchecked(path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
    record.torn = None;
    let bytes = sgim::session::EncodedSave::of_record(&record, "state")
        .unwrap()
        .into_bytes()
        .unwrap();
    save_parts(&bytes).1
}

/// The working folder of the tests, the package root, as a string.
pub fn root() -> &'static str {
    env!("CARGO_MANIFEST_DIR")
}

/// A refusal of a save by `sgim inspect` and `sgim resume`: non-zero exit, one line that
/// names the file and holds every `expected` part, no panic, the file untouched.
pub fn assert_refused(file: &std::path::Path, expected: &[&str]) {
    let before = std::fs::read(file).ok();
    let out = tempfile::tempdir().unwrap();
    for command in ["inspect", "resume"] {
        let mut args = vec![command, file.to_str().unwrap()];
        if command == "resume" {
            args.extend(["--out", out.path().to_str().unwrap()]);
        }
        let output = sgim(&args);
        assert!(
            !output.status.success(),
            "{command} accepted {}",
            file.display()
        );
        let message = String::from_utf8_lossy(&output.stderr);
        assert!(message.contains(&file.display().to_string()), "{message}");
        for part in expected {
            assert!(
                message.contains(part),
                "{command} {}: expected `{part}` in: {message}",
                file.display()
            );
        }
        assert!(!message.contains("panicked"), "{message}");
        assert_eq!(message.lines().count(), 1, "one line: {message}");
    }
    assert_eq!(
        std::fs::read(file).ok(),
        before,
        "{} was changed",
        file.display()
    );
}

/// The names in `folder`, sorted: what a command left there.
pub fn names(folder: &Path) -> Vec<String> {
    let mut names: Vec<String> = std::fs::read_dir(folder)
        .unwrap()
        .map(|entry| entry.unwrap().file_name().to_string_lossy().into_owned())
        .collect();
    names.sort();
    names
}
