//! The module boundaries DESIGN.md draws, checked on the source: `physics` imports no
//! graphics, UI or program code; `render` imports no egui, winit, UI or snapshot code.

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

/// Code lines (not comments) of every file under `src/<module>` that mention a forbidden
/// path.
fn offending_lines(module: &str, forbidden: &[&str]) -> Vec<String> {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("src")
        .join(module);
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
    let bad = offending_lines(
        "physics",
        &[
            "wgpu",
            "winit",
            "egui",
            "crate::render",
            "crate::snapshot",
            "crate::ui",
            "crate::sim",
        ],
    );
    assert!(bad.is_empty(), "{bad:#?}");
}

#[test]
fn render_imports_no_egui_winit_ui_or_snapshot_code() {
    let bad = offending_lines(
        "render",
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
