//! Saves that append (issue 20): a writer's autosaves after its first write are segments
//! at the end of the file, which loads to the state a save written at once holds; a cut
//! last segment (a kill during an append) loads as the segment before it, and `sgim
//! resume` says so and continues from there exactly.

use std::path::Path;

use sgim::session::{OutputMarks, SaveWriter, Scenario, Session, load, read_unchecked, save_bytes};

use crate::common::{names, ok, save_parts, sgim_with, state_bytes};

fn quick() -> Session {
    let scenario = Scenario::from_file(Path::new(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/scenarios/quick.ron"
    )))
    .unwrap();
    let mut session = Session::new(scenario).unwrap();
    session.set_budget(1_000);
    session
}

/// Steps `session` to `episodes`, evaluating when due, as a run does.
fn step_to(session: &mut Session, episodes: usize) {
    while session.learner().memory().len() < episodes {
        session.step();
        if session.evaluation_due() {
            let evaluation = session.evaluate();
            session.push_evaluation(evaluation);
        }
    }
}

/// Writes the next save of `session` through `writer` as a driver does (behind, the
/// logged points forgotten once encoded); whether it was an append.
fn autosave(writer: &mut SaveWriter, session: &mut Session) -> bool {
    let encoded = writer
        .encode(session, None, &OutputMarks::default())
        .unwrap();
    let append = encoded.is_append();
    session.forget_logged_points(encoded.points_through());
    writer.write_behind(encoded).unwrap();
    writer.finish().unwrap();
    append
}

/// A state's whole encoding without its head (whose scenario names the file it came
/// from): two sessions with the same bytes are the same state.
fn whole(session: &Session) -> Vec<u8> {
    let bytes = save_bytes(session, None, &OutputMarks::default(), "x").unwrap();
    save_parts(&bytes).1
}

#[test]
fn a_save_appended_100_times_loads_to_the_state_of_one_written_at_once() {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("appended.save");
    let mut session = quick();
    let mut writer = SaveWriter::open(&path).unwrap();
    step_to(&mut session, 300);
    assert!(
        !autosave(&mut writer, &mut session),
        "the first save is whole"
    );
    let head = std::fs::read(&path).unwrap();
    let mut lengths = vec![head.len()];
    for append in 1..=100 {
        step_to(&mut session, 300 + 3 * append);
        assert!(
            autosave(&mut writer, &mut session),
            "save {append} appended"
        );
        let bytes = std::fs::read(&path).unwrap();
        assert_eq!(&bytes[..head.len()], &head[..], "the base is left as it is");
        lengths.push(bytes.len());
        if append % 25 == 0 {
            let restored = load(&path).unwrap().session;
            assert_eq!(whole(&restored), whole(&session), "after append {append}");
        }
    }
    assert!(lengths.windows(2).all(|w| w[1] > w[0]));
    drop(writer);
    let restored = load(&path).unwrap();
    assert_eq!(restored.torn, None);
    assert_eq!(restored.session.learner().memory().len(), 600);
    assert!(!restored.session.evaluations().is_empty());
    assert_eq!(whole(&restored.session), whole(&session));
    // And the state continues exactly: 50 more episodes from the appended save and from
    // the session itself.
    let mut continued = restored.session;
    step_to(&mut continued, 650);
    step_to(&mut session, 650);
    assert_eq!(whole(&continued), whole(&session));
}

#[test]
fn a_whole_save_streamed_into_its_file_is_the_one_encoded_in_memory() {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("streamed.save");
    let mut session = quick();
    session.set_budget(2_000);
    step_to(&mut session, 2_000);
    let mut writer = SaveWriter::open(&path).unwrap();
    let encoded = writer
        .encode(&session, None, &OutputMarks::default())
        .unwrap();
    assert!(!encoded.is_append(), "a writer's first save is whole");
    assert_eq!(
        names(dir.path()).len(),
        1,
        "the whole save waits in a temporary file beside the save"
    );
    writer.write_encoded(encoded).unwrap();
    let streamed = std::fs::read(&path).unwrap();
    let in_memory = save_bytes(&session, None, &OutputMarks::default(), "x").unwrap();
    assert!(
        streamed.len() > 1 << 20,
        "more than one chunk of the stream: {} bytes",
        streamed.len()
    );
    assert_eq!(streamed, in_memory, "byte for byte");
    assert_eq!(names(dir.path()), ["streamed.save"], "no temporary is left");
    assert_eq!(writer.bytes_written(), streamed.len() as u64);
    assert_eq!(whole(&load(&path).unwrap().session), whole(&session));
}

#[test]
fn a_streamed_save_whose_name_became_a_folder_is_refused_and_leaves_no_temporary() {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("taken.save");
    let mut session = quick();
    step_to(&mut session, 100);
    let mut writer = SaveWriter::open(&path).unwrap();
    let encoded = writer
        .encode(&session, None, &OutputMarks::default())
        .unwrap();
    std::fs::create_dir(&path).unwrap();
    let refused = sgim::warning::error_chain(&writer.write_encoded(encoded).unwrap_err());
    assert!(
        refused.contains("taken.save") && refused.contains("it is a folder"),
        "{refused}"
    );
    assert_eq!(
        names(dir.path()),
        ["taken.save"],
        "the temporary is removed"
    );
}

#[test]
fn a_save_grown_five_fold_since_its_base_is_written_whole_again_streamed() {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("compacted.save");
    let mut session = quick();
    step_to(&mut session, 20);
    let mut writer = SaveWriter::open(&path).unwrap();
    assert!(
        !autosave(&mut writer, &mut session),
        "the first save is whole"
    );
    let base = std::fs::metadata(&path).unwrap().len();
    let mut appended = 0;
    loop {
        let before = std::fs::metadata(&path).unwrap().len();
        let next = session.learner().memory().len() + 20;
        step_to(&mut session, next);
        if !autosave(&mut writer, &mut session) {
            // Due once the appended bytes passed four times the base's.
            assert!(
                before - base > 4 * base,
                "{before} bytes on a base of {base}"
            );
            break;
        }
        appended += 1;
        assert!(appended < 1_000, "never written whole again");
    }
    assert!(appended > 0, "segments were appended first");
    let bytes = std::fs::read(&path).unwrap();
    let in_memory = save_bytes(&session, None, &OutputMarks::default(), "x").unwrap();
    assert_eq!(
        bytes, in_memory,
        "one base segment, as a save written at once"
    );
    assert_eq!(whole(&load(&path).unwrap().session), whole(&session));
    assert!(
        autosave(&mut writer, &mut session),
        "and appended to again after"
    );
}

#[test]
fn a_save_cut_at_every_byte_of_its_last_segment_reads_as_the_segment_before() {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("cut.save");
    let mut session = quick();
    let mut writer = SaveWriter::open(&path).unwrap();
    step_to(&mut session, 60);
    autosave(&mut writer, &mut session);
    step_to(&mut session, 80);
    assert!(autosave(&mut writer, &mut session));
    let before = whole(&load(&path).unwrap().session);
    let complete = std::fs::metadata(&path).unwrap().len() as usize;
    step_to(&mut session, 81);
    assert!(autosave(&mut writer, &mut session));
    drop(writer);
    let bytes = std::fs::read(&path).unwrap();
    let before_record = encode_record(&path, &bytes[..complete]);
    let cut_path = dir.path().join("cutting.save");
    for cut in complete + 1..bytes.len() {
        std::fs::write(&cut_path, &bytes[..cut]).unwrap();
        let record = read_unchecked(&cut_path).unwrap_or_else(|e| panic!("cut at {cut}: {e}"));
        let torn = record.torn.clone().expect("the cut segment is said");
        assert_eq!(
            (torn.segment, torn.present),
            (2, cut - complete),
            "cut at {cut}"
        );
        assert_eq!(record.state.memory.episodes.len(), 80, "cut at {cut}");
        assert_eq!(state_bytes(&cut_path), before_record, "cut at {cut}");
    }
    // Loaded (checked, indexed) at a few cuts: the state of the save before.
    for cut in [complete + 1, complete + 20, bytes.len() - 1] {
        std::fs::write(&cut_path, &bytes[..cut]).unwrap();
        assert_eq!(whole(&load(&cut_path).unwrap().session), before);
    }
}

/// The state of the save `bytes` (written beside `path`).
fn encode_record(path: &Path, bytes: &[u8]) -> Vec<u8> {
    let copy = path.with_extension("copy");
    std::fs::write(&copy, bytes).unwrap();
    state_bytes(&copy)
}

#[test]
fn every_flipped_bit_of_an_appended_save_is_refused() {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("flip.save");
    let mut session = quick();
    let mut writer = SaveWriter::open(&path).unwrap();
    step_to(&mut session, 10);
    autosave(&mut writer, &mut session);
    let base = std::fs::metadata(&path).unwrap().len() as usize;
    step_to(&mut session, 12);
    assert!(autosave(&mut writer, &mut session));
    drop(writer);
    let bytes = std::fs::read(&path).unwrap();
    let flipped_path = dir.path().join("flipped.save");
    let mut accepted = Vec::new();
    // Every bit of the appended segment, and of the base's frame.
    let head_end = bytes.len() - save_parts(&bytes).1.len();
    let bits = (head_end * 8..(head_end + 20) * 8).chain(base * 8..bytes.len() * 8);
    for bit in bits {
        let mut flipped = bytes.clone();
        flipped[bit / 8] ^= 1 << (bit % 8);
        std::fs::write(&flipped_path, &flipped).unwrap();
        if read_unchecked(&flipped_path).is_ok() {
            accepted.push(bit);
        }
    }
    assert!(accepted.is_empty(), "flips accepted at bits {accepted:?}");
}

/// `sgim run SCENARIO --episodes N --save-every 100 --out DIR/NAME --save DIR/NAME.save`.
fn run_quick(dir: &Path, name: &str, episodes: &str) -> std::path::PathBuf {
    let save = dir.join(format!("{name}.save"));
    let out = dir.join(name);
    ok(sgim_with([
        "run",
        "scenarios/quick.ron",
        "--episodes",
        episodes,
        "--save-every",
        "100",
        "--out",
        out.to_str().unwrap(),
        "--save",
        save.to_str().unwrap(),
    ]));
    save
}

#[test]
fn a_run_writes_its_autosaves_as_segments() {
    let dir = tempfile::tempdir().unwrap();
    let save = run_quick(dir.path(), "quick", "3000");
    let bytes = std::fs::read(&save).unwrap();
    let segments = bytes.windows(4).filter(|w| *w == b"SGS6").count();
    // 30 autosaves and the last save: written whole at the first and each time the file
    // has grown five-fold, appended otherwise.
    assert!(segments >= 10, "{segments} segments");
    let restored = load(&save).unwrap();
    assert_eq!(restored.session.learner().memory().len(), 3000);
}

/// `sgim resume` of a save whose last segment was cut says so, continues from the segment
/// before it, and ends with the outputs and save of a run never interrupted.
#[test]
fn a_resume_of_a_cut_save_says_so_and_ends_as_a_straight_run() {
    let dir = tempfile::tempdir().unwrap();
    let straight = run_quick(dir.path(), "straight", "400");
    let cut = run_quick(dir.path(), "cut", "300");
    // Its segments: the base (written whole at 200 episodes, the empty save of the start
    // having been outgrown five-fold), the autosave at 300 and the last save (no new
    // episode). Cut the autosave at 300 half-way, as a kill in it would.
    let bytes = std::fs::read(&cut).unwrap();
    let starts: Vec<usize> = (0..bytes.len() - 4)
        .filter(|&i| &bytes[i..i + 4] == b"SGS6")
        .collect();
    assert_eq!(starts.len(), 3, "{starts:?}");
    std::fs::write(&cut, &bytes[..starts[1] + (starts[2] - starts[1]) / 2]).unwrap();
    let output = ok(sgim_with([
        "resume",
        cut.to_str().unwrap(),
        "--episodes",
        "200",
    ]));
    let message = String::from_utf8_lossy(&output.stderr);
    assert!(
        message.contains("is cut") && message.contains("at episode 200"),
        "{message}"
    );
    for csv in ["episodes.csv", "eval.csv"] {
        assert_eq!(
            std::fs::read(dir.path().join("cut").join(csv)).unwrap(),
            std::fs::read(dir.path().join("straight").join(csv)).unwrap(),
            "{csv}"
        );
    }
    let straight_state = whole(&load(&straight).unwrap().session);
    assert_eq!(whole(&load(&cut).unwrap().session), straight_state);
    // The resume appended to the save it loaded (its head and base are as they were, the
    // cut segment gone): it did not write the whole save again.
    let resumed = std::fs::read(&cut).unwrap();
    assert_eq!(&resumed[..starts[1]], &bytes[..starts[1]]);
    assert!(load(&cut).unwrap().torn.is_none());
}

/// A plain resume into another folder than the one its head names writes its first save
/// whole (the head then names the new folder).
#[test]
fn a_resume_into_another_folder_writes_the_save_whole() {
    let dir = tempfile::tempdir().unwrap();
    let save = run_quick(dir.path(), "first", "200");
    let before = std::fs::read(&save).unwrap();
    let elsewhere = dir.path().join("elsewhere");
    ok(sgim_with([
        "resume",
        save.to_str().unwrap(),
        "--episodes",
        "100",
        "--out",
        elsewhere.to_str().unwrap(),
    ]));
    let after = std::fs::read(&save).unwrap();
    let (head, _) = save_parts(&after);
    assert!(head.contains(elsewhere.to_str().unwrap()), "{head}");
    assert_ne!(&after[..before.len().min(after.len())], &before[..]);
    assert_eq!(load(&save).unwrap().session.learner().memory().len(), 300);
}
