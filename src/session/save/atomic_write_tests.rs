//! Tests of `atomic_write`.

use super::*;

fn names(folder: &Path) -> Vec<String> {
    let mut names: Vec<String> = std::fs::read_dir(folder)
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .collect();
    names.sort();
    names
}

#[test]
fn the_target_gets_the_new_bytes_and_no_temporary_is_left() {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("state.save");
    write_atomically(&WriteTarget::check(&path).unwrap(), &[b"old"], false).unwrap();
    write_atomically(&WriteTarget::check(&path).unwrap(), &[b"new"], false).unwrap();
    assert_eq!(std::fs::read(&path).unwrap(), b"new");
    assert_eq!(names(dir.path()), ["state.save"]);
    let mode = std::fs::metadata(&path).unwrap().permissions().mode() & 0o777;
    assert_eq!(mode, 0o644);
}

#[test]
fn a_folder_that_does_not_exist_is_refused_naming_it() {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("missing").join("state.save");
    let error = WriteTarget::check(&path).unwrap_err();
    assert!(
        matches!(error, WriteError::FolderMissing { .. }),
        "{error:?}"
    );
    assert_eq!(
        error.to_string(),
        format!(
            "the folder {} does not exist; make it first",
            dir.path().join("missing").display()
        )
    );
}

#[test]
fn a_symbolic_link_is_followed_and_kept() {
    let dir = tempfile::tempdir().unwrap();
    let real = dir.path().join("real");
    std::fs::create_dir(&real).unwrap();
    std::fs::write(real.join("target.save"), b"old").unwrap();
    let link = dir.path().join("link.save");
    std::os::unix::fs::symlink("real/target.save", &link).unwrap();
    let target = WriteTarget::check(&link).unwrap();
    assert_eq!(target.resolved(), real.join("target.save"));
    write_atomically(&target, &[b"new"], false).unwrap();
    assert!(
        std::fs::symlink_metadata(&link)
            .unwrap()
            .file_type()
            .is_symlink()
    );
    assert_eq!(std::fs::read(real.join("target.save")).unwrap(), b"new");
    assert_eq!(names(&real), ["target.save"]);
}

#[test]
fn a_folder_and_a_read_only_file_are_refused() {
    let dir = tempfile::tempdir().unwrap();
    let error = WriteTarget::check(dir.path()).unwrap_err();
    assert_eq!(
        error.to_string(),
        "it is a folder; sgim writes only regular files"
    );
    let file = dir.path().join("kept.save");
    std::fs::write(&file, b"kept").unwrap();
    std::fs::set_permissions(&file, Permissions::from_mode(0o444)).unwrap();
    assert!(matches!(
        WriteTarget::check(&file).unwrap_err(),
        WriteError::ReadOnly
    ));
    assert_eq!(std::fs::read(&file).unwrap(), b"kept");
}

#[test]
fn a_write_that_fails_leaves_no_temporary() {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("state.save");
    let target = WriteTarget::check(&path).unwrap();
    // A folder takes the name between the check and the rename: the rename fails.
    std::fs::create_dir(&path).unwrap();
    let error = write_atomically(&target, &[b"new"], false).unwrap_err();
    assert!(
        error
            .to_string()
            .starts_with("cannot rename a temporary file onto"),
        "{error}"
    );
    assert_eq!(names(dir.path()), ["state.save"]);
    assert!(path.is_dir());
}

#[test]
fn a_loop_of_links_is_refused() {
    let dir = tempfile::tempdir().unwrap();
    let (a, b) = (dir.path().join("a"), dir.path().join("b"));
    std::os::unix::fs::symlink(&b, &a).unwrap();
    std::os::unix::fs::symlink(&a, &b).unwrap();
    assert!(matches!(
        WriteTarget::check(&a).unwrap_err(),
        WriteError::SymlinkLoop
    ));
}

#[test]
fn stale_temporaries_of_the_target_only_are_removed() {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("state.save");
    for name in [
        ".state.save.abc123.tmp",
        ".other.save.abc123.tmp",
        "state.save.tmp",
    ] {
        std::fs::write(dir.path().join(name), b"").unwrap();
    }
    remove_stale_temporaries(&WriteTarget::check(&path).unwrap());
    assert_eq!(
        names(dir.path()),
        [".other.save.abc123.tmp", "state.save.tmp"]
    );
}
