//! The derivation, and everything built on it, must never read the formulas
//! it is checked against. Only this tests crate may depend on
//! `whipple-reference`, directly or through another crate (checked on the
//! dependency graph `cargo metadata` reports for the platform the tests run
//! on, which is what works offline on a fresh checkout), and no source file of any
//! other package names the reference or includes one of its files
//! (`include!`, `include_str!`, `include_bytes!`, `#[path]`).

use serde_json::Value;
use std::path::{Path, PathBuf};

const REFERENCE: &str = "whipple-reference";
const TESTS: &str = "whipple-tests";

fn metadata() -> Value {
    let out = std::process::Command::new(env!("CARGO"))
        .args([
            "metadata",
            "--format-version",
            "1",
            "--offline",
            "--filter-platform",
            env!("WHIPPLE_TARGET"),
        ])
        .current_dir(env!("CARGO_MANIFEST_DIR"))
        .output()
        .expect("cargo metadata runs");
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    serde_json::from_slice(&out.stdout).expect("cargo metadata prints JSON")
}

fn name_of(id: &str, meta: &Value) -> String {
    meta["packages"]
        .as_array()
        .unwrap()
        .iter()
        .find(|p| p["id"] == id)
        .map(|p| p["name"].as_str().unwrap().to_owned())
        .unwrap_or_default()
}

#[test]
fn only_the_tests_crate_depends_on_the_reference() {
    let meta = metadata();
    let nodes = meta["resolve"]["nodes"].as_array().unwrap();
    let members: Vec<String> = meta["workspace_members"]
        .as_array()
        .unwrap()
        .iter()
        .map(|m| m.as_str().unwrap().to_owned())
        .collect();
    assert!(members.len() >= 8, "found the workspace: {members:?}");
    let deps = |id: &str| -> Vec<String> {
        nodes
            .iter()
            .find(|n| n["id"] == id)
            .map(|n| {
                n["deps"]
                    .as_array()
                    .unwrap()
                    .iter()
                    .map(|d| d["pkg"].as_str().unwrap().to_owned())
                    .collect()
            })
            .unwrap_or_default()
    };
    let mut seen_reference_user = false;
    for member in &members {
        let name = name_of(member, &meta);
        // Everything reachable from this package, any kind of dependency.
        let mut stack = deps(member);
        let mut reached = Vec::new();
        while let Some(id) = stack.pop() {
            if reached.contains(&id) {
                continue;
            }
            stack.extend(deps(&id));
            reached.push(id);
        }
        let uses = reached.iter().any(|id| name_of(id, &meta) == REFERENCE);
        if name == TESTS {
            seen_reference_user = uses;
        } else {
            assert!(!uses, "{name} depends on {REFERENCE}, directly or indirectly");
        }
    }
    assert!(
        seen_reference_user,
        "the graph is read right: {TESTS} uses {REFERENCE}"
    );
}

/// Every `.rs` file under `dir`.
fn sources(dir: &Path, out: &mut Vec<PathBuf>) {
    let Ok(entries) = std::fs::read_dir(dir) else {
        return;
    };
    for entry in entries {
        let p = entry.unwrap().path();
        if p.is_dir() {
            if p.file_name().is_some_and(|n| n != "target") {
                sources(&p, out);
            }
        } else if p.extension().is_some_and(|e| e == "rs") {
            out.push(p);
        }
    }
}

/// What in `text` (the file `file`) reaches into `reference`: a mention of
/// the crate, or an include or module path whose literal path resolves
/// into that directory.
fn reaches_the_reference(file: &Path, text: &str, reference: &Path) -> Vec<String> {
    let mut found = Vec::new();
    for needle in ["whipple_reference", "whipple-reference", "reference::"] {
        if text.contains(needle) {
            found.push(format!("mentions {needle}"));
        }
    }
    let dir = file.parent().unwrap();
    for marker in ["include!(", "include_str!(", "include_bytes!(", "#[path"] {
        for (at, _) in text.match_indices(marker) {
            // The first string literal after the marker is the path.
            let rest = &text[at + marker.len()..];
            let Some(open) = rest.find('"') else { continue };
            let Some(len) = rest[open + 1..].find('"') else {
                continue;
            };
            let literal = &rest[open + 1..open + 1 + len];
            // Generated files in OUT_DIR, not a path in the workspace.
            if rest[..open].contains("env!") {
                continue;
            }
            let target = dir.join(literal);
            let resolved = normalise(&target);
            if resolved.starts_with(reference) {
                found.push(format!("{marker}\"{literal}\") reaches {}", resolved.display()));
            }
        }
    }
    found
}

/// `a/b/../c` as `a/c`, without touching the file system.
fn normalise(p: &Path) -> PathBuf {
    let mut out = PathBuf::new();
    for c in p.components() {
        match c {
            std::path::Component::ParentDir => {
                out.pop();
            }
            std::path::Component::CurDir => {}
            other => out.push(other),
        }
    }
    out
}

fn workspace() -> PathBuf {
    normalise(&Path::new(env!("CARGO_MANIFEST_DIR")).join(".."))
}

#[test]
fn no_other_package_names_or_includes_the_reference() {
    let meta = metadata();
    let root = workspace();
    let reference = root.join("reference");
    let mut checked = 0;
    for p in meta["packages"].as_array().unwrap() {
        let name = p["name"].as_str().unwrap();
        let manifest = PathBuf::from(p["manifest_path"].as_str().unwrap());
        if !manifest.starts_with(&root) || name == TESTS || name == REFERENCE {
            continue;
        }
        let dir = manifest.parent().unwrap();
        let mut files = Vec::new();
        sources(dir, &mut files);
        for f in files {
            let text = std::fs::read_to_string(&f).unwrap();
            let found = reaches_the_reference(&f, &text, &reference);
            assert!(found.is_empty(), "{}: {}", f.display(), found.join("; "));
            checked += 1;
        }
    }
    assert!(checked > 60, "checked {checked} files");
}

#[test]
fn the_scan_catches_an_include_of_the_reference() {
    let root = workspace();
    let reference = root.join("reference");
    let file = root.join("derive/src/bicycle/mod.rs");
    for text in [
        "const F: &str = include_str!(\"../../../reference/src/lib.rs\");",
        "#[path = \"../../../reference/src/lib.rs\"]\nmod formulas;",
        "include!(\"../../../reference/src/lib.rs\");",
        "use whipple_reference::FORMULAS;",
    ] {
        assert!(
            !reaches_the_reference(&file, text, &reference).is_empty(),
            "missed: {text}"
        );
    }
    // Generated code in OUT_DIR is not the reference.
    let generated = "include!(concat!(env!(\"OUT_DIR\"), \"/basic.rs\"));";
    assert!(reaches_the_reference(&file, generated, &reference).is_empty());
}
