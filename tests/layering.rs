//! The module boundaries DESIGN.md draws, checked on the source: the physics crate
//! (`crates/physics`) depends on no graphics, UI or thread crate and its modules import each
//! other without cycles; `render` imports no egui, winit, UI or snapshot code.

use std::path::Path;

fn sources(dir: &Path) -> Vec<(String, String)> {
    let mut out = Vec::new();
    for entry in std::fs::read_dir(dir).unwrap() {
        let path = entry.unwrap().path();
        if path.is_dir() {
            out.extend(sources(&path));
        } else if path.extension().is_some_and(|e| e == "rs") {
            out.push((
                path.display().to_string(),
                std::fs::read_to_string(&path).unwrap(),
            ));
        }
    }
    out
}

/// Code lines (not comments) of every file under `dir` (from the repository root) that
/// mention a forbidden path.
fn offending_lines(dir: &str, forbidden: &[&str]) -> Vec<String> {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join(dir);
    let files = sources(&dir);
    assert!(!files.is_empty(), "no sources in {}", dir.display());
    let mut bad = Vec::new();
    for (path, text) in files {
        for (n, line) in text.lines().enumerate() {
            let code = line.trim_start();
            if code.starts_with("//") {
                continue;
            }
            for f in forbidden {
                if code.contains(f) {
                    bad.push(format!("{path}:{}: {code}", n + 1));
                }
            }
        }
    }
    bad
}

#[test]
fn physics_imports_no_graphics_ui_or_program_code() {
    // A crate of its own: it cannot name the program's modules, and its manifest says what
    // it may use.
    let bad = offending_lines(
        "crates/physics/src",
        &[
            "wgpu",
            "winit",
            "egui",
            "crossbeam",
            "std::thread",
            "spinlab::",
        ],
    );
    assert!(bad.is_empty(), "{bad:#?}");
    let manifest = std::fs::read_to_string(
        Path::new(env!("CARGO_MANIFEST_DIR")).join("crates/physics/Cargo.toml"),
    )
    .unwrap();
    let deps: Vec<&str> = manifest
        .split("[dependencies]")
        .nth(1)
        .expect("a [dependencies] table")
        .split("\n[")
        .next()
        .unwrap()
        .lines()
        .filter_map(|l| l.split_once('=').map(|(name, _)| name.trim()))
        .filter(|name| !name.is_empty() && !name.starts_with('#'))
        .collect();
    // pulp: explicit SIMD (issue 21), a pure computing crate with no threads or I/O.
    assert_eq!(
        deps,
        ["glam", "pulp", "serde", "strum", "thiserror"],
        "{manifest}"
    );
}

#[test]
fn render_imports_no_egui_winit_ui_or_snapshot_code() {
    let bad = offending_lines(
        "src/render",
        &[
            "egui",
            "winit",
            "crate::ui",
            "crate::snapshot",
            "crate::cli",
        ],
    );
    assert!(bad.is_empty(), "{bad:#?}");
}

/// The modules of the physics crate (file stems; `lib` is `lib.rs`, the façade) and, for
/// each, the sibling modules its code (not comments, not its `#[cfg(test)]` part) names
/// through `super::` or `crate::` (`lib.rs` itself: through `name::`).
fn physics_imports() -> std::collections::BTreeMap<String, std::collections::BTreeSet<String>> {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("crates/physics/src");
    let files: Vec<(String, String)> = sources(&dir)
        .into_iter()
        .map(|(path, text)| {
            let stem = Path::new(&path)
                .file_stem()
                .unwrap()
                .to_string_lossy()
                .into_owned();
            (stem, text)
        })
        .collect();
    let stems: std::collections::BTreeSet<String> = files.iter().map(|(s, _)| s.clone()).collect();
    let mut graph = std::collections::BTreeMap::new();
    for (stem, text) in &files {
        let code: String = text
            .lines()
            .take_while(|l| !l.trim_start().starts_with("#[cfg(test)]"))
            .filter(|l| !l.trim_start().starts_with("//"))
            .map(|l| format!("{l}\n"))
            .collect();
        let mut uses = std::collections::BTreeSet::new();
        if stem == "lib" {
            for other in &stems {
                if code.contains(&format!("{other}::")) {
                    uses.insert(other.clone());
                }
            }
        }
        for prefix in ["super::", "crate::"] {
            if stem == "lib" {
                break;
            }
            for (at, _) in code.match_indices(prefix) {
                let rest = &code[at + prefix.len()..];
                let names: Vec<&str> = match rest.strip_prefix('{') {
                    Some(group) => group[..group.find('}').unwrap_or(group.len())]
                        .split(',')
                        .collect(),
                    None => vec![rest],
                };
                for name in names {
                    let name: String = name
                        .trim()
                        .chars()
                        .take_while(|c| c.is_alphanumeric() || *c == '_')
                        .collect();
                    // Not a sibling: an item of the façade (`super::SimOptions`).
                    uses.insert(if stems.contains(&name) {
                        name
                    } else {
                        "lib".to_owned()
                    });
                }
            }
        }
        uses.remove(stem);
        graph.insert(stem.clone(), uses);
    }
    graph
}

/// Issue 15: the physics core is a tree (a DAG of imports), so that each layer can be read,
/// tested and changed with only the layers below it in mind. The layers are listed in
/// `crates/physics/src/lib.rs`'s doc.
#[test]
fn physics_modules_import_each_other_without_cycles() {
    let graph = physics_imports();
    assert!(graph.len() > 10, "{graph:?}");
    // Depth-first search; a module met again while still on the path closes a cycle.
    fn visit<'a>(
        m: &'a str,
        graph: &'a std::collections::BTreeMap<String, std::collections::BTreeSet<String>>,
        path: &mut Vec<&'a str>,
        done: &mut std::collections::BTreeSet<&'a str>,
        cycles: &mut Vec<String>,
    ) {
        if done.contains(m) {
            return;
        }
        if let Some(at) = path.iter().position(|p| *p == m) {
            cycles.push(format!("{} -> {m}", path[at..].join(" -> ")));
            return;
        }
        path.push(m);
        for next in graph.get(m).into_iter().flatten() {
            visit(next, graph, path, done, cycles);
        }
        path.pop();
        done.insert(m);
    }
    let mut cycles = Vec::new();
    let mut done = std::collections::BTreeSet::new();
    for m in graph.keys() {
        visit(m, &graph, &mut Vec::new(), &mut done, &mut cycles);
    }
    assert!(
        cycles.is_empty(),
        "import cycles in crates/physics/src:\n{}",
        cycles.join("\n")
    );
}

#[test]
fn no_window_panel_is_handed_the_whole_ui() {
    // Issue 15: each panel is lent the state it edits and asks for the rest with a Command;
    // only the window's own module (which lends the parts and carries the commands out) and
    // its whole-list operations (Undo, Load) work on `SpinLabUi`.
    let whole_ui_rooms = ["src/ui/mod.rs", "src/ui/serve_list_ops.rs"];
    let bad: Vec<String> = offending_lines("src/ui", &["SpinLabUi"])
        .into_iter()
        .filter(|line| {
            !whole_ui_rooms
                .iter()
                .any(|room| line.contains(&format!("{room}:")))
        })
        .collect();
    assert!(bad.is_empty(), "{bad:#?}");
}
