//! The layers of `docs/architecture.md`, held against the code: every `crate::` path in a
//! file under `src/` (outside comments and `#[cfg(test)]` modules) names a module of the
//! file's own layer or a lower one.

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

/// The binary's files and folder: they stand on every layer and are not in the list.
const BINARY: [&str; 5] = ["main.rs", "cli.rs", "cli_args.rs", "commands", "lib.rs"];

/// The layer of each top-level module, read from the first `text` block of the
/// architecture page.
fn layers() -> BTreeMap<String, usize> {
    let page =
        std::fs::read_to_string(Path::new(env!("CARGO_MANIFEST_DIR")).join("docs/architecture.md"))
            .unwrap();
    let block = page
        .split("```text\n")
        .nth(1)
        .and_then(|rest| rest.split("```").next())
        .expect("a ```text block of layers in docs/architecture.md");
    let mut layers = BTreeMap::new();
    for line in block.lines() {
        let mut words = line.split_whitespace();
        let Some(number) = words.next() else { continue };
        let number: usize = number.parse().expect("a layer line starts with its number");
        for module in words {
            assert!(
                layers.insert(module.to_string(), number).is_none(),
                "{module} is in two layers"
            );
        }
    }
    layers
}

fn rust_files(folder: &Path, found: &mut Vec<PathBuf>) {
    for entry in std::fs::read_dir(folder).unwrap() {
        let path = entry.unwrap().path();
        if path.is_dir() {
            rust_files(&path, found);
        } else if path.extension().is_some_and(|e| e == "rs") {
            found.push(path);
        }
    }
}

/// The top-level module a file under `src/` belongs to.
fn module_of(relative: &Path) -> String {
    let first = relative
        .components()
        .next()
        .unwrap()
        .as_os_str()
        .to_string_lossy();
    first.trim_end_matches(".rs").to_string()
}

/// The modules a file's code names through `crate::`, with the line of each, up to its
/// first `#[cfg(test)]` (test modules come last in a file, by this crate's convention).
fn named_modules(text: &str) -> Vec<(usize, String)> {
    let mut named = Vec::new();
    for (number, line) in text.lines().enumerate() {
        if line.trim_start().starts_with("#[cfg(test)]") {
            break;
        }
        let code = line.split("//").next().unwrap_or("");
        for (at, _) in code.match_indices("crate::") {
            if code[..at].ends_with(|c: char| c.is_alphanumeric() || c == '_') {
                continue; // `sgim_crate::`, not ours
            }
            let module: String = code[at + "crate::".len()..]
                .chars()
                .take_while(|c| c.is_ascii_alphanumeric() || *c == '_')
                .collect();
            named.push((number + 1, module));
        }
    }
    named
}

#[test]
fn no_module_imports_one_of_a_higher_layer() {
    let layers = layers();
    let src = Path::new(env!("CARGO_MANIFEST_DIR")).join("src");
    let mut files = Vec::new();
    rust_files(&src, &mut files);
    files.sort();
    let mut upward = Vec::new();
    let mut unknown = Vec::new();
    for file in &files {
        let relative = file.strip_prefix(&src).unwrap();
        if BINARY.iter().any(|b| relative.starts_with(b)) {
            continue;
        }
        let module = module_of(relative);
        let Some(&own) = layers.get(&module) else {
            unknown.push(format!("{} (module {module})", relative.display()));
            continue;
        };
        // A test-only file (declared under `#[cfg(test)]`) is a test module.
        let name = relative.file_name().unwrap().to_string_lossy();
        if name.ends_with("_tests.rs") || name == "test_support.rs" {
            continue;
        }
        let text = std::fs::read_to_string(file).unwrap();
        for (line, named) in named_modules(&text) {
            match layers.get(&named) {
                Some(&layer) if layer > own => upward.push(format!(
                    "src/{}:{line}: {module} (layer {own}) imports {named} (layer {layer})",
                    relative.display()
                )),
                Some(_) => {}
                None => unknown.push(format!("src/{}:{line}: crate::{named}", relative.display())),
            }
        }
    }
    assert!(
        unknown.is_empty(),
        "modules missing from docs/architecture.md's layers:\n{}",
        unknown.join("\n")
    );
    assert!(
        upward.is_empty(),
        "imports that point up:\n{}",
        upward.join("\n")
    );
}

#[test]
fn every_top_level_module_has_a_layer() {
    let layers = layers();
    let lib =
        std::fs::read_to_string(Path::new(env!("CARGO_MANIFEST_DIR")).join("src/lib.rs")).unwrap();
    for line in lib.lines() {
        if let Some(module) = line
            .trim()
            .strip_prefix("pub mod ")
            .and_then(|m| m.strip_suffix(';'))
        {
            assert!(
                layers.contains_key(module),
                "src/lib.rs declares {module}, which has no layer"
            );
        }
    }
}

#[test]
fn the_checker_sees_an_upward_path_and_skips_comments_and_tests() {
    let text = "use crate::math::Real;\n// crate::report is only mentioned\nfn f() { crate::console::x(); }\n#[cfg(test)]\nmod tests { use crate::report::X; }\n";
    assert_eq!(
        named_modules(text),
        vec![(1, "math".to_string()), (3, "console".to_string())]
    );
}
