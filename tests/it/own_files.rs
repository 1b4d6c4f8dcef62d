//! A run writes only its own files (issue 21, class 3), through the binary: an output of
//! the run folder replaced by a symbolic link is refused, not followed, by a resume and by
//! a fresh run, and the link's target is left as it was.

use crate::common;

use common::{RunFolder, ok, sgim_with};

use std::ffi::OsString;

fn stderr(output: &std::process::Output) -> String {
    String::from_utf8_lossy(&output.stderr).into_owned()
}

#[test]
fn a_linked_output_is_refused_by_a_resume_and_by_a_fresh_run_and_its_target_kept() {
    let runs = RunFolder::new();
    ok(runs.run(["scenarios/quick.ron", "--episodes", "300"]));
    let precious = runs.dir.path().join("precious.csv");
    let eval = runs.out.join("eval.csv");
    std::fs::copy(&eval, &precious).unwrap();
    let text = std::fs::read(&precious).unwrap();
    std::fs::remove_file(&eval).unwrap();
    std::os::unix::fs::symlink(&precious, &eval).unwrap();
    let refused = format!(
        "sgim: {}: is a symbolic link; a run writes only its own files, never through a link: remove it or give another --out\n",
        eval.display()
    );
    // The example: a resume in the run's own folder, which cuts eval.csv back to its mark.
    let resumed = sgim_with([
        OsString::from("resume"),
        runs.save.clone().into(),
        "--episodes".into(),
        "50".into(),
    ]);
    assert!(!resumed.status.success());
    assert_eq!(stderr(&resumed), refused);
    assert_eq!(std::fs::read(&precious).unwrap(), text);
    // A variant: a fresh run replacing the folder's run.
    let fresh = runs.run(["scenarios/quick.ron", "--episodes", "100", "--overwrite"]);
    assert!(!fresh.status.success());
    assert_eq!(stderr(&fresh), refused);
    assert_eq!(std::fs::read(&precious).unwrap(), text);
}
