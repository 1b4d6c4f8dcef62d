//! Writing a save never replaces what is not a regular file we may write, never takes the
//! place of a run's own input or output, and never races another writer: each refusal
//! comes before any work, says why once and leaves every file as it was. The special files
//! are made in a temporary folder (a character device only when running as root).

use crate::common;

use common::{reframe, save_parts, sgim};

use std::ffi::CString;
use std::os::unix::ffi::OsStrExt;
use std::os::unix::fs::{FileTypeExt, PermissionsExt};
use std::path::Path;
use std::process::{Output, Stdio};
use std::time::{Duration, Instant};

use sgim::session::read_header;

/// `sgim run scenarios/quick.ron` for 20 episodes into `out`, saving to `save`.
fn quick_run(save: &Path, out: &Path, extra: &[&str]) -> Output {
    let mut args = vec![
        "run",
        "scenarios/quick.ron",
        "--episodes",
        "20",
        "--eval-every",
        "10",
        "--save",
        save.to_str().unwrap(),
        "--out",
        out.to_str().unwrap(),
    ];
    args.extend_from_slice(extra);
    sgim(&args)
}

/// A refusal before any work: non-zero exit, one line naming `save` and saying `cause`,
/// no output folder made.
fn assert_refused_before_any_work(output: &Output, save: &Path, cause: &str, out: &Path) {
    assert!(!output.status.success(), "accepted {}", save.display());
    let message = String::from_utf8_lossy(&output.stderr);
    assert!(message.contains(&save.display().to_string()), "{message}");
    assert!(message.contains(cause), "expected `{cause}` in: {message}");
    assert_eq!(message.lines().count(), 1, "{message}");
    assert!(
        !out.exists(),
        "{} was made before the refusal",
        out.display()
    );
}

fn c_path(path: &Path) -> CString {
    CString::new(path.as_os_str().as_bytes()).unwrap()
}

#[test]
fn a_fifo_is_neither_written_nor_read_as_a_save() {
    let dir = tempfile::tempdir().unwrap();
    let fifo = dir.path().join("pipe.save");
    // SAFETY: a valid C string; mkfifo only makes a file system entry.
    assert_eq!(unsafe { libc::mkfifo(c_path(&fifo).as_ptr(), 0o644) }, 0);
    let out = dir.path().join("run");
    let output = quick_run(&fifo, &out, &[]);
    assert_refused_before_any_work(
        &output,
        &fifo,
        "cannot write the save: it is a FIFO; sgim writes only regular files",
        &out,
    );
    // Reading it would wait for a writer for ever: refused at once instead.
    let started = Instant::now();
    let mut child = common::command()
        .args(["inspect", fifo.to_str().unwrap()])
        .stdout(Stdio::null())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    while child.try_wait().unwrap().is_none() {
        if started.elapsed() > Duration::from_secs(10) {
            child.kill().unwrap();
            panic!("sgim inspect hangs on a FIFO");
        }
        std::thread::sleep(Duration::from_millis(20));
    }
    let output = child.wait_with_output().unwrap();
    assert!(!output.status.success());
    let message = String::from_utf8_lossy(&output.stderr);
    assert!(
        message.contains("cannot read the save: it is a FIFO, not a save file"),
        "{message}"
    );
    assert!(
        std::fs::symlink_metadata(&fifo)
            .unwrap()
            .file_type()
            .is_fifo()
    );
}

#[test]
fn a_character_device_is_never_replaced_by_a_save() {
    // SAFETY: geteuid has no preconditions.
    if unsafe { libc::geteuid() } != 0 {
        println!("note: not root, so no device can be made; the device case is skipped");
        return;
    }
    let dir = tempfile::tempdir().unwrap();
    let device = dir.path().join("null.save");
    // The same device as /dev/null (1, 3), made here so the real one is never at risk.
    // SAFETY: a valid C string; mknod makes a file system entry.
    let made = unsafe {
        libc::mknod(
            c_path(&device).as_ptr(),
            libc::S_IFCHR | 0o666,
            libc::makedev(1, 3),
        )
    };
    assert_eq!(made, 0, "mknod as root");
    let out = dir.path().join("run");
    let output = quick_run(&device, &out, &[]);
    assert_refused_before_any_work(
        &output,
        &device,
        "it is a character device; sgim writes only regular files",
        &out,
    );
    let kind = std::fs::symlink_metadata(&device).unwrap().file_type();
    assert!(kind.is_char_device());
}

#[test]
fn a_folder_is_refused_as_a_save() {
    let dir = tempfile::tempdir().unwrap();
    let folder = dir.path().join("saves");
    std::fs::create_dir(&folder).unwrap();
    let out = dir.path().join("run");
    let output = quick_run(&folder, &out, &[]);
    assert_refused_before_any_work(
        &output,
        &folder,
        "it is a folder; sgim writes only regular files",
        &out,
    );
}

#[test]
fn a_read_only_save_is_refused_and_kept_even_as_root() {
    let dir = tempfile::tempdir().unwrap();
    let kept = dir.path().join("kept.save");
    std::fs::write(&kept, b"keep me").unwrap();
    std::fs::set_permissions(&kept, std::fs::Permissions::from_mode(0o444)).unwrap();
    let out = dir.path().join("run");
    let output = quick_run(&kept, &out, &[]);
    assert_refused_before_any_work(&output, &kept, "it is read-only", &out);
    assert_eq!(std::fs::read(&kept).unwrap(), b"keep me");
}

#[test]
fn a_save_folder_that_does_not_exist_is_refused_before_any_work() {
    let dir = tempfile::tempdir().unwrap();
    let save = dir.path().join("missing").join("run.save");
    let out = dir.path().join("run");
    let output = quick_run(&save, &out, &[]);
    assert_refused_before_any_work(
        &output,
        &save,
        &format!(
            "cannot write the save: the folder {} does not exist",
            dir.path().join("missing").display()
        ),
        &out,
    );
    assert!(!dir.path().join("missing").exists());
}

#[test]
fn a_save_folder_that_is_a_file_is_refused_before_any_work() {
    let dir = tempfile::tempdir().unwrap();
    let blocker = dir.path().join("a_file");
    std::fs::write(&blocker, "").unwrap();
    let save = blocker.join("save.save");
    let out = dir.path().join("run");
    let output = quick_run(&save, &out, &[]);
    assert_refused_before_any_work(
        &output,
        &save,
        &format!("{} is not a folder", blocker.display()),
        &out,
    );
}

#[test]
fn a_symbolic_link_is_followed_its_target_written_and_the_link_kept() {
    let dir = tempfile::tempdir().unwrap();
    let real = dir.path().join("real");
    std::fs::create_dir(&real).unwrap();
    let link = dir.path().join("link.save");
    std::os::unix::fs::symlink("real/target.save", &link).unwrap();
    let out = dir.path().join("run");
    let output = quick_run(&link, &out, &["--save-every", "5"]);
    assert!(
        output.status.success(),
        "{}",
        String::from_utf8_lossy(&output.stderr)
    );
    assert!(
        std::fs::symlink_metadata(&link)
            .unwrap()
            .file_type()
            .is_symlink()
    );
    assert_eq!(read_header(&real.join("target.save")).unwrap().episodes, 20);
    let names: Vec<_> = std::fs::read_dir(&real)
        .unwrap()
        .map(|e| e.unwrap().file_name())
        .collect();
    assert_eq!(
        names,
        ["target.save"],
        "the temporaries went in the target's folder"
    );
    let resumed = sgim(&["resume", link.to_str().unwrap(), "--episodes", "5"]);
    assert!(
        resumed.status.success(),
        "{}",
        String::from_utf8_lossy(&resumed.stderr)
    );
    assert!(
        std::fs::symlink_metadata(&link)
            .unwrap()
            .file_type()
            .is_symlink()
    );
    assert_eq!(read_header(&link).unwrap().episodes, 25);
}

#[test]
fn a_save_onto_the_runs_own_inputs_or_outputs_is_refused_before_any_work() {
    let dir = tempfile::tempdir().unwrap();
    let scenario = dir.path().join("quick.ron");
    std::fs::copy("scenarios/quick.ron", &scenario).unwrap();
    let benchmark = dir.path().join("good.csv");
    std::fs::copy("tests/fixtures/benchmarks/good.csv", &benchmark).unwrap();
    let operator = dir.path().join("script.ron");
    std::fs::copy(
        "tests/fixtures/operator/teacher_and_injection.ron",
        &operator,
    )
    .unwrap();
    let out = dir.path().join("run");
    let before: Vec<Vec<u8>> = [&scenario, &benchmark, &operator]
        .iter()
        .map(|p| std::fs::read(p).unwrap())
        .collect();
    let run = |save: &Path| {
        sgim(&[
            "run",
            scenario.to_str().unwrap(),
            "--episodes",
            "10",
            "--benchmark",
            benchmark.to_str().unwrap(),
            "--operator",
            operator.to_str().unwrap(),
            "--save",
            save.to_str().unwrap(),
            "--out",
            out.to_str().unwrap(),
        ])
    };
    for (save, what) in [
        (scenario.clone(), "the save would replace the scenario"),
        (benchmark.clone(), "the save would replace the benchmark"),
        (
            operator.clone(),
            "the save would replace the operator script",
        ),
        (
            out.join("episodes.csv"),
            "the save would replace the run's output",
        ),
        (
            dir.path().join("run/../quick.ron"),
            "the save would replace the scenario",
        ),
    ] {
        let output = run(&save);
        assert_refused_before_any_work(&output, &save, what, &out);
    }
    let after: Vec<Vec<u8>> = [&scenario, &benchmark, &operator]
        .iter()
        .map(|p| std::fs::read(p).unwrap())
        .collect();
    assert_eq!(before, after);
}

#[test]
fn a_second_process_writing_the_same_save_is_refused_at_once() {
    let dir = tempfile::tempdir().unwrap();
    let save = dir.path().join("shared.save");
    let mut first = common::spawn_quiet([
        "run",
        "scenarios/quick.ron",
        "--episodes",
        "10000000",
        "--eval-every",
        "1000000",
        "--save-every",
        "0",
        "--save",
        save.to_str().unwrap(),
        "--out",
        dir.path().join("first").to_str().unwrap(),
    ]);
    // The first run saves before its first episode and holds the lock from then on.
    let started = Instant::now();
    while !save.exists() {
        assert!(started.elapsed() < Duration::from_secs(20), "no save made");
        std::thread::sleep(Duration::from_millis(20));
    }
    let before = std::fs::read(&save).unwrap();
    let second_out = dir.path().join("second");
    let refused_at = Instant::now();
    let output = quick_run(&save, &second_out, &[]);
    let waited = refused_at.elapsed();
    let resume = sgim(&[
        "resume",
        save.to_str().unwrap(),
        "--out",
        second_out.to_str().unwrap(),
    ]);
    first.kill().unwrap();
    first.wait().unwrap();
    assert_refused_before_any_work(
        &output,
        &save,
        "cannot write the save: another sgim process is writing this save",
        &second_out,
    );
    assert!(
        waited < Duration::from_secs(5),
        "refused at once, not after {waited:?}"
    );
    assert!(!resume.status.success());
    assert!(
        String::from_utf8_lossy(&resume.stderr)
            .contains("another sgim process is writing this save"),
        "{}",
        String::from_utf8_lossy(&resume.stderr)
    );
    assert!(!second_out.exists());
    assert_eq!(std::fs::read(&save).unwrap(), before);
}

#[test]
fn relative_paths_in_a_save_are_taken_from_the_saves_own_folder() {
    let dir = tempfile::tempdir().unwrap();
    let bench = dir.path().join("bench.csv");
    std::fs::copy("tests/fixtures/benchmarks/good.csv", &bench).unwrap();
    let save = dir.path().join("run.save");
    let out = dir.path().join("run");
    // Paths given relative to the working folder are written absolute.
    let output = quick_run(
        &save,
        &out,
        &["--benchmark", "tests/fixtures/benchmarks/good.csv"],
    );
    assert!(
        output.status.success(),
        "{}",
        String::from_utf8_lossy(&output.stderr)
    );
    let header = read_header(&save).unwrap();
    let written = header.scenario.evaluation.benchmark.clone().unwrap();
    assert!(written.is_absolute(), "{}", written.display());
    assert!(header.run_folder.as_ref().unwrap().is_absolute());
    // A hand edit makes them relative: they are then the save folder's.
    let (text, body) = save_parts(&std::fs::read(&save).unwrap());
    let text = text
        .replace(
            &format!("benchmark: Some(\"{}\")", written.display()),
            "benchmark: Some(\"bench.csv\")",
        )
        .replace(
            &format!("run_folder: Some(\"{}\")", out.display()),
            "run_folder: Some(\"run\")",
        );
    assert!(
        text.contains("Some(\"bench.csv\")") && text.contains("Some(\"run\")"),
        "{text}"
    );
    std::fs::write(&save, reframe(&text, &body)).unwrap();
    let resumed = common::ok(
        common::command()
            .args(["resume", save.to_str().unwrap(), "--episodes", "10"])
            .current_dir("/")
            .output()
            .unwrap(),
    );
    assert!(
        String::from_utf8_lossy(&resumed.stdout).contains("(appended)"),
        "{}",
        String::from_utf8_lossy(&resumed.stdout)
    );
    let episodes = std::fs::read_to_string(out.join("episodes.csv")).unwrap();
    assert_eq!(episodes.lines().count(), 31);
    let header = read_header(&save).unwrap();
    assert_eq!(header.scenario.evaluation.benchmark, Some(bench));
}

#[test]
fn the_save_benchmark_writes_only_in_a_scratch_folder_and_reports_the_format_in_use() {
    let dir = tempfile::tempdir().unwrap();
    let save = dir.path().join("s.save");
    let out = dir.path().join("run");
    let output = quick_run(&save, &out, &[]);
    assert!(
        output.status.success(),
        "{}",
        String::from_utf8_lossy(&output.stderr)
    );
    // The names the old benchmark wrote and then deleted beside the save.
    for name in ["s.bench.ron", "s.bench.bin"] {
        std::fs::write(dir.path().join(name), b"the user's").unwrap();
    }
    let before = crate::common::names(dir.path());
    let saved = std::fs::read(&save).unwrap();
    let output = sgim(&["bench", "save", save.to_str().unwrap(), "--json"]);
    assert!(
        output.status.success(),
        "{}",
        String::from_utf8_lossy(&output.stderr)
    );
    let report: serde_json::Value = serde_json::from_slice(&output.stdout).unwrap();
    assert_eq!(report["episodes"], 20);
    assert_eq!(report["input_format"], 6);
    // The copy is the same state written whole (its size near the save's: its head
    // names other paths, and the run's save may hold segments appended).
    let bytes = report["bytes"].as_u64().unwrap();
    assert!(
        bytes.abs_diff(saved.len() as u64) < saved.len() as u64 / 10,
        "{bytes} of {}",
        saved.len()
    );
    // Three autosaves after it, each appended or, once the file has grown five-fold
    // since its whole write (this one is small), written whole again.
    let field = |key: &str| report[key].as_array().unwrap().clone();
    let written: Vec<u64> = field("autosave_bytes")
        .iter()
        .map(|b| b.as_u64().unwrap())
        .collect();
    let appended: Vec<bool> = field("autosave_appended")
        .iter()
        .map(|b| b.as_bool().unwrap())
        .collect();
    assert_eq!((written.len(), appended.len()), (3, 3));
    assert!(appended[0], "the first autosave appends");
    let mut file = bytes;
    for (bytes, append) in written.iter().zip(&appended) {
        file = if *append { file + bytes } else { *bytes };
    }
    assert_eq!(report["autosaved_file_bytes"].as_u64().unwrap(), file);
    for key in [
        "load_seconds",
        "save_seconds",
        "ron_load_seconds",
        "ron_save_seconds",
    ] {
        assert!(report[key].as_f64().unwrap() > 0.0, "{key}: {report}");
    }
    assert!(report["ron_bytes"].as_u64().unwrap() > report["bytes"].as_u64().unwrap());
    assert_eq!(
        crate::common::names(dir.path()),
        before,
        "nothing left, nothing deleted"
    );
    for name in ["s.bench.ron", "s.bench.bin"] {
        assert_eq!(std::fs::read(dir.path().join(name)).unwrap(), b"the user's");
    }
    assert_eq!(std::fs::read(&save).unwrap(), saved);
}
