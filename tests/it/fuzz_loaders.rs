//! Fuzzing every loader of user files (issue 7): saves of formats 2, 3 and 6, scenarios, URDFs,
//! operator scripts and benchmark CSVs. Each target mutates a valid input (bit flips, byte
//! insertions and deletions, token swaps and copies, numbers replaced by NaN, infinities,
//! huge or negative values, truncation) and runs the loader on it: it must return, Ok or
//! Err, without a panic (proptest reports one, shrunk) and within 10 s (a watchdog aborts
//! the run, naming the target and writing the input to the temporary folder).
//!
//! `cargo test --release --test fuzz_loaders` runs 2,000 cases per target. Set
//! `SGIM_FUZZ_CASES=1000000` (and `SGIM_FUZZ_SEED=N` for another stream) for a long run,
//! one target at a time: `cargo test --release --test fuzz_loaders -- --test-threads 1`.
//! Figures of such runs are in `docs/reliability.md`.

use crate::common;

use std::cell::RefCell;
use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicBool, AtomicU64, Ordering};
use std::sync::{Arc, Mutex};
use std::time::{Duration, Instant};

use proptest::prelude::*;
use proptest::test_runner::{Config, RngAlgorithm, TestRng, TestRunner};

use common::{reframe, save_parts};
use sgim::eval::Benchmark;
use sgim::math::Vector3;
use sgim::session::{OperatorScript, SaveWorlds, Scenario, inspect_with, read_unchecked};
use sgim::world::urdf::arm_from_str;

/// Cases per target unless `SGIM_FUZZ_CASES` says otherwise.
const DEFAULT_CASES: u32 = 2_000;
/// Longest a single case may run.
const HANG_AFTER: Duration = Duration::from_secs(10);

/// Values numbers are replaced by.
const NUMBERS: &[&str] = &[
    "NaN",
    "inf",
    "-inf",
    "1e309",
    "-1e309",
    "1e300",
    "-1",
    "-0.0",
    "0",
    "4294967296",
    "18446744073709551615",
    "18446744073709551616",
    "340282366920938463463374607431768211456",
    "99999999999999999999",
    "1e-320",
];

/// Bytes inserted: structure characters mostly, any byte sometimes.
const INSERTED: &[u8] = b"()[]{},:;\"'\\/<>=-.e0 \n\t\x00\xff";

#[derive(Clone, Debug)]
enum Mutation {
    Flip(usize, u8),
    Insert(usize, usize),
    Delete(usize, usize),
    SwapTokens(usize, usize),
    CopyToken(usize, usize),
    Number(usize, usize),
    Truncate(usize),
}

fn mutation() -> impl Strategy<Value = Mutation> {
    prop_oneof![
        (any::<usize>(), 0u8..8).prop_map(|(at, bit)| Mutation::Flip(at, bit)),
        (any::<usize>(), any::<usize>()).prop_map(|(at, b)| Mutation::Insert(at, b)),
        (any::<usize>(), 1usize..16).prop_map(|(at, n)| Mutation::Delete(at, n)),
        (any::<usize>(), any::<usize>()).prop_map(|(a, b)| Mutation::SwapTokens(a, b)),
        (any::<usize>(), any::<usize>()).prop_map(|(a, b)| Mutation::CopyToken(a, b)),
        (any::<usize>(), any::<usize>()).prop_map(|(a, b)| Mutation::Number(a, b)),
        any::<usize>().prop_map(Mutation::Truncate),
    ]
}

fn mutations() -> impl Strategy<Value = Vec<Mutation>> {
    prop::collection::vec(mutation(), 1..4)
}

/// Byte ranges of the tokens of a text: runs of letters, digits and `_ . + -`.
fn tokens(bytes: &[u8]) -> Vec<(usize, usize)> {
    let word = |b: u8| b.is_ascii_alphanumeric() || b"_.+-".contains(&b);
    let mut found = Vec::new();
    let mut start = None;
    for (i, &b) in bytes.iter().enumerate() {
        match (word(b), start) {
            (true, None) => start = Some(i),
            (false, Some(s)) => {
                found.push((s, i));
                start = None;
            }
            _ => {}
        }
    }
    if let Some(s) = start {
        found.push((s, bytes.len()));
    }
    found
}

fn apply(input: &[u8], mutations: &[Mutation]) -> Vec<u8> {
    let mut bytes = input.to_vec();
    for m in mutations {
        let len = bytes.len().max(1);
        match *m {
            Mutation::Flip(at, bit) => {
                if let Some(b) = bytes.get_mut(at % len) {
                    *b ^= 1 << bit;
                }
            }
            Mutation::Insert(at, which) => {
                let byte = if which % 4 == 0 {
                    (which >> 2) as u8
                } else {
                    INSERTED[which % INSERTED.len()]
                };
                bytes.insert((at % (bytes.len() + 1)).min(bytes.len()), byte);
            }
            Mutation::Delete(at, n) => {
                let start = at % len;
                let end = (start + n).min(bytes.len());
                if start < end {
                    bytes.drain(start..end);
                }
            }
            Mutation::SwapTokens(a, b) | Mutation::CopyToken(a, b) => {
                let found = tokens(&bytes);
                if found.len() < 2 {
                    continue;
                }
                let (x, y) = (found[a % found.len()], found[b % found.len()]);
                let (first, second) = if x.0 <= y.0 { (x, y) } else { (y, x) };
                if first == second || first.1 > second.0 {
                    continue;
                }
                let one = bytes[first.0..first.1].to_vec();
                let two = bytes[second.0..second.1].to_vec();
                let copy = matches!(m, Mutation::CopyToken(..));
                let (new_first, new_second) = if copy { (one.clone(), one) } else { (two, one) };
                bytes.splice(second.0..second.1, new_second);
                bytes.splice(first.0..first.1, new_first);
            }
            Mutation::Number(a, b) => {
                let numbers: Vec<(usize, usize)> = tokens(&bytes)
                    .into_iter()
                    .filter(|&(s, e)| {
                        bytes[s..e].iter().any(u8::is_ascii_digit)
                            && bytes[s..e]
                                .iter()
                                .all(|c| c.is_ascii_digit() || b".-+e".contains(c))
                    })
                    .collect();
                if numbers.is_empty() {
                    continue;
                }
                let (s, e) = numbers[a % numbers.len()];
                bytes.splice(s..e, NUMBERS[b % NUMBERS.len()].bytes());
            }
            Mutation::Truncate(at) => bytes.truncate(at % len),
        }
    }
    bytes
}

/// Aborts the test process when one case runs longer than [`HANG_AFTER`].
struct Watchdog {
    started_ms: Arc<AtomicU64>,
    input: Arc<Mutex<Vec<u8>>>,
    stop: Arc<AtomicBool>,
    clock: Instant,
}

impl Watchdog {
    fn start(target: &'static str) -> Self {
        let started_ms = Arc::new(AtomicU64::new(0));
        let input = Arc::new(Mutex::new(Vec::new()));
        let stop = Arc::new(AtomicBool::new(false));
        let clock = Instant::now();
        let (s, i, halt) = (started_ms.clone(), input.clone(), stop.clone());
        std::thread::spawn(move || {
            while !halt.load(Ordering::Relaxed) {
                std::thread::sleep(Duration::from_millis(200));
                let at = s.load(Ordering::Relaxed);
                let now = clock.elapsed().as_millis() as u64;
                if at != 0 && now.saturating_sub(at) > HANG_AFTER.as_millis() as u64 {
                    let path = std::env::temp_dir().join(format!("sgim-fuzz-hang-{target}"));
                    let bytes = i.lock().map(|b| b.clone()).unwrap_or_default();
                    let _ = std::fs::write(&path, bytes);
                    eprintln!(
                        "fuzz {target}: one case ran over {} s (a hang); its input is in {}",
                        HANG_AFTER.as_secs(),
                        path.display()
                    );
                    std::process::abort();
                }
            }
        });
        Self {
            started_ms,
            input,
            stop,
            clock,
        }
    }

    fn begin(&self, bytes: &[u8]) {
        if let Ok(mut input) = self.input.lock() {
            input.clear();
            input.extend_from_slice(bytes);
        }
        let now = self.clock.elapsed().as_millis() as u64;
        self.started_ms.store(now.max(1), Ordering::Relaxed);
    }

    fn end(&self) {
        self.started_ms.store(0, Ordering::Relaxed);
    }
}

impl Drop for Watchdog {
    fn drop(&mut self) {
        self.stop.store(true, Ordering::Relaxed);
    }
}

fn cases() -> u32 {
    std::env::var("SGIM_FUZZ_CASES")
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or(DEFAULT_CASES)
}

/// Runs `load` on mutations of `input`, reporting progress every 100,000 cases.
fn fuzz(target: &'static str, input: &[u8], load: impl Fn(&[u8])) {
    let cases = cases();
    let seed = std::env::var("SGIM_FUZZ_SEED")
        .ok()
        .and_then(|v| v.parse::<u64>().ok())
        .unwrap_or(7);
    let mut seed_bytes = [0u8; 32];
    seed_bytes[..8].copy_from_slice(&seed.to_le_bytes());
    let config = Config {
        cases,
        failure_persistence: None,
        max_shrink_iters: 2_000,
        ..Config::default()
    };
    let mut runner = TestRunner::new_with_rng(
        config,
        TestRng::from_seed(RngAlgorithm::ChaCha, &seed_bytes),
    );
    let watchdog = Watchdog::start(target);
    let started = Instant::now();
    let done = std::cell::Cell::new(0u64);
    let result = runner.run(&mutations(), |mutations| {
        done.set(done.get() + 1);
        if done.get().is_multiple_of(100_000) {
            eprintln!(
                "fuzz {target}: {} cases, {:.0} s",
                done.get(),
                started.elapsed().as_secs_f64()
            );
        }
        let bytes = apply(input, &mutations);
        watchdog.begin(&bytes);
        load(&bytes);
        watchdog.end();
        Ok(())
    });
    eprintln!(
        "fuzz {target}: {cases} cases in {:.1} s",
        started.elapsed().as_secs_f64()
    );
    if let Err(failure) = result {
        panic!("fuzz {target}: {failure}");
    }
}

fn repo(path: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join(path)
}

fn read(path: &str) -> Vec<u8> {
    std::fs::read(repo(path)).unwrap()
}

/// A format-3 save with its header's body length and checksum and its header checksum
/// made right again, so the mutation reaches the decoder and the checks.
fn resealed(header: &str, body: &[u8]) -> Vec<u8> {
    let crc = sgim::session::save::checksum::crc32(body);
    let header: String = header
        .lines()
        .map(|line| {
            if line.starts_with("    body_bytes:") {
                format!("    body_bytes: {},", body.len())
            } else if line.starts_with("    body_crc32:") {
                format!("    body_crc32: {crc},")
            } else {
                line.to_string()
            }
        })
        .map(|line| line + "\n")
        .collect();
    reframe(&header, body)
}

#[test]
fn fuzz_format_2_saves() {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("fuzz.ron");
    let worlds = RefCell::new(SaveWorlds::default());
    fuzz(
        "save-format-2",
        &read("tests/fixtures/saves/valid.ron"),
        |bytes| {
            std::fs::write(&path, bytes).unwrap();
            let _ = inspect_with(&path, &mut worlds.borrow_mut());
        },
    );
}

#[test]
fn fuzz_format_3_saves() {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("fuzz.save");
    let worlds = RefCell::new(SaveWorlds::default());
    let bytes = read("tests/fixtures/saves/valid.save");
    let (header, body) = save_parts(&bytes);
    let head_len = header.len();
    // One input, three ways: the mutations of the first byte's low bits choose whether the
    // body is mutated and resealed (half), the header and resealed (a quarter), or the
    // whole file as is (a quarter: the checksums must refuse it).
    fuzz("save-format-3", &bytes, |mutated| {
        let way = mutated.len() % 4;
        let file = match way {
            0 | 1 => resealed(&header, &body_of(mutated, head_len, &body)),
            2 => {
                let text = String::from_utf8_lossy(&mutated[..head_len.min(mutated.len())]);
                resealed(&text, &body)
            }
            _ => mutated.to_vec(),
        };
        std::fs::write(&path, file).unwrap();
        let _ = inspect_with(&path, &mut worlds.borrow_mut());
    });
}

/// What separates the payloads of a format-6 save in the fuzzer's input: each part is
/// framed anew (its length and checksums made right) after the mutation.
const PAYLOADS_APART: &[u8] = b"\n--next segment--\n";

/// A format-6 save of the quick scenario: the fixture's 20 episodes as its base, then three
/// autosaves of 4 episodes appended (each with episodes, interest points and the state).
fn appended_save(dir: &Path) -> Vec<u8> {
    use sgim::session::{EncodedSave, OutputMarks, SaveWriter};
    let path = dir.join("appended.save");
    std::fs::copy(repo("tests/fixtures/saves/valid.save"), &path).unwrap();
    let mut session = sgim::session::load(&path).unwrap().session;
    session.set_budget(40);
    let mut writer = SaveWriter::open(&path).unwrap();
    for step in 0..4 {
        for _ in 0..4 * usize::from(step > 0) {
            session.step();
        }
        let mark = writer.take_mark().unwrap();
        let save = EncodedSave::of(&session, None, &OutputMarks::default(), "f", mark).unwrap();
        assert_eq!(save.is_append(), step > 0);
        session.forget_logged_points(save.points_through());
        writer.write_encoded(save).unwrap();
    }
    drop(writer);
    std::fs::read(&path).unwrap()
}

/// The payloads of a format-6 save's segments (its frames parsed as written).
fn payloads(segments: &[u8]) -> Vec<&[u8]> {
    let mut parts = Vec::new();
    let mut at = 0;
    while at < segments.len() {
        let length = u64::from_le_bytes(segments[at + 4..at + 12].try_into().unwrap()) as usize;
        parts.push(&segments[at + 20..at + 20 + length]);
        at += 20 + length;
    }
    parts
}

/// Frames each part of `joined` (split at [`PAYLOADS_APART`]) as a segment, after `head`.
fn reframed_segments(head: &[u8], joined: &[u8]) -> Vec<u8> {
    let mut file = head.to_vec();
    let mut rest = joined;
    loop {
        let (part, next) = match rest
            .windows(PAYLOADS_APART.len())
            .position(|w| w == PAYLOADS_APART)
        {
            Some(at) => (&rest[..at], Some(&rest[at + PAYLOADS_APART.len()..])),
            None => (rest, None),
        };
        file.extend_from_slice(&sgim::session::save::segment_frame::frame(part));
        file.extend_from_slice(part);
        match next {
            Some(next) => rest = next,
            None => return file,
        }
    }
}

#[test]
fn fuzz_format_6_saves() {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("fuzz.save");
    let worlds = RefCell::new(SaveWorlds::default());
    let bytes = appended_save(dir.path());
    let (_, segments) = save_parts(&bytes);
    let head = bytes[..bytes.len() - segments.len()].to_vec();
    let joined = payloads(&segments).join(PAYLOADS_APART);
    // Unmutated, the input frames back to the save itself, which loads.
    assert_eq!(reframed_segments(&head, &joined), bytes);
    std::fs::write(&path, &bytes).unwrap();
    let summary = inspect_with(&path, &mut worlds.borrow_mut()).unwrap();
    assert!(summary.episodes > 20, "{} episodes", summary.episodes);
    assert_eq!(payloads(&segments).len(), 4);
    // The input is the payloads joined: three quarters of the cases frame the mutated
    // parts anew (so the mutation reaches the decoder, the replay of the points and the
    // checks), a quarter put the mutated bytes after the head unframed (the frames'
    // checksums must refuse them, or read a cut segment as a cut).
    fuzz("save-format-6", &joined, |mutated| {
        let file = if mutated.len() % 4 == 3 {
            [&head[..], mutated].concat()
        } else {
            reframed_segments(&head, mutated)
        };
        std::fs::write(&path, file).unwrap();
        let _ = inspect_with(&path, &mut worlds.borrow_mut());
    });
}

/// The body of a mutated save: the bytes after the valid header's length and separator,
/// or the valid body if the mutation cut into the header.
fn body_of(mutated: &[u8], head_len: usize, body: &[u8]) -> Vec<u8> {
    let start = head_len + common::SEPARATOR.len() + 8;
    match mutated.get(start..) {
        Some(rest) if !rest.is_empty() => rest.to_vec(),
        _ => body.to_vec(),
    }
}

#[test]
fn fuzz_scenarios() {
    let input = read("scenarios/yumi_sgim_pb.ron");
    fuzz("scenario", &input, |bytes| {
        let text = String::from_utf8_lossy(bytes);
        let _ = Scenario::from_ron(&text, "fuzz.ron", Path::new("."));
    });
}

#[test]
fn fuzz_urdfs() {
    let input = read("tests/fixtures/urdf/tiny_arm.urdf");
    fuzz("urdf", &input, |bytes| {
        let text = String::from_utf8_lossy(bytes);
        let _ = arm_from_str(&text, "fuzz.urdf", "tool", Vector3::zeros());
    });
}

#[test]
fn fuzz_operator_scripts() {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("fuzz.ron");
    let input = read("tests/fixtures/operator/teacher_and_injection.ron");
    fuzz("operator-script", &input, |bytes| {
        std::fs::write(&path, bytes).unwrap();
        let _ = OperatorScript::from_file(&path);
    });
}

#[test]
fn fuzz_benchmark_csvs() {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("fuzz.csv");
    let spaces = read_unchecked(&repo("tests/fixtures/saves/valid.save"))
        .unwrap()
        .state
        .memory
        .spaces;
    let input = read("tests/fixtures/benchmarks/good.csv");
    fuzz("benchmark-csv", &input, |bytes| {
        std::fs::write(&path, bytes).unwrap();
        let _ = Benchmark::from_csv(&path, &spaces);
    });
}

/// The files of a run folder `sgim report` reads, in the order the fuzzer joins them.
const REPORTED_FILES: &[&str] = &[
    "summary.json",
    "eval.csv",
    "strategy_choices.csv",
    "policy_sizes.csv",
    "episodes.csv",
];

/// What separates the files of a run folder in the report fuzzer's input.
const FILES_APART: &[u8] = b"\n--next file--\n";

/// A run folder of 200 episodes of the quick scenario (episodes.csv cut to its first 40
/// lines, to keep the cases small), made by the binary.
fn small_run_folder(dir: &Path) -> PathBuf {
    let out = dir.join("run");
    let output = common::command()
        .args(["run", "scenarios/quick.ron", "--episodes", "200", "--out"])
        .arg(&out)
        .arg("--save")
        .arg(dir.join("run.save"))
        .output()
        .unwrap();
    assert!(output.status.success());
    let episodes = std::fs::read_to_string(out.join("episodes.csv")).unwrap();
    let cut: String = episodes
        .lines()
        .take(40)
        .map(|l| format!("{l}\n"))
        .collect();
    std::fs::write(out.join("episodes.csv"), cut).unwrap();
    out
}

/// `sgim report`'s inputs (issue 21): a run folder whose summary and CSVs are mutated, one
/// input holding them all, split back into the files (a file whose separator the mutation
/// broke is merged with the next; the files it leaves out are kept as they were). The
/// report is built and, when it builds, written with its figures: no panic, no hang.
#[test]
fn fuzz_report_inputs() {
    let dir = tempfile::tempdir().unwrap();
    let folder = small_run_folder(dir.path());
    let originals: Vec<Vec<u8>> = REPORTED_FILES
        .iter()
        .map(|name| std::fs::read(folder.join(name)).unwrap())
        .collect();
    let joined = originals.join(FILES_APART);
    let case = dir.path().join("case");
    std::fs::create_dir(&case).unwrap();
    let out = dir.path().join("report");
    // Unmutated, the folder reports.
    sgim::report::ExperimentReport::build(std::slice::from_ref(&folder)).unwrap();
    fuzz("report-inputs", &joined, |mutated| {
        let mut parts: Vec<&[u8]> = Vec::new();
        let mut rest = mutated;
        while let Some(at) = rest
            .windows(FILES_APART.len())
            .position(|w| w == FILES_APART)
        {
            parts.push(&rest[..at]);
            rest = &rest[at + FILES_APART.len()..];
        }
        parts.push(rest);
        for (index, name) in REPORTED_FILES.iter().enumerate() {
            let bytes = parts.get(index).copied().unwrap_or(&originals[index]);
            std::fs::write(case.join(name), bytes).unwrap();
        }
        if let Ok(report) = sgim::report::ExperimentReport::build(std::slice::from_ref(&case)) {
            let _ = report.write(&out, &sgim::report::Findings::default());
        }
    });
}
