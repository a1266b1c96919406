//! The `spinlab snapshot` command from outside: files, exit codes, messages.

use std::process::Command;

fn spinlab() -> Command {
    Command::new(env!("CARGO_BIN_EXE_spinlab"))
}

fn png_size(path: &std::path::Path) -> Option<(u32, u32)> {
    let bytes = std::fs::read(path).ok()?;
    (bytes.len() > 24 && bytes[..8] == *b"\x89PNG\r\n\x1a\n").then(|| {
        let w = u32::from_be_bytes(bytes[16..20].try_into().unwrap());
        let h = u32::from_be_bytes(bytes[20..24].try_into().unwrap());
        (w, h)
    })
}

fn temp_dir(name: &str) -> std::path::PathBuf {
    let dir = std::env::temp_dir().join(format!("spinlab-cli-{name}-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

#[test]
fn two_presets_make_a_png_of_the_asked_size_and_no_temporary_file() {
    let dir = temp_dir("ok");
    let out = dir.join("s.png");
    let result = spinlab()
        .args([
            "snapshot", "--preset", "kick", "--preset", "flat", "--size", "640x360", "--out",
        ])
        .arg(&out)
        .output()
        .unwrap();
    assert!(
        result.status.success(),
        "{}",
        String::from_utf8_lossy(&result.stderr)
    );
    assert_eq!(png_size(&out), Some((640, 360)));
    let leftovers: Vec<_> = std::fs::read_dir(&dir)
        .unwrap()
        .map(|e| e.unwrap().file_name())
        .collect();
    assert_eq!(leftovers.len(), 1, "{leftovers:?}");
}

#[test]
fn bad_sizes_and_views_exit_2_with_one_line_and_no_file() {
    let dir = temp_dir("bad");
    let out = dir.join("z.png");
    for args in [
        vec!["--size", "0x0"],
        vec!["--size", "640x0"],
        vec!["--size", "100000x100"],
        vec!["--size", "wide"],
        vec!["--view", "blimp"],
    ] {
        let result = spinlab()
            .arg("snapshot")
            .args(&args)
            .arg("--out")
            .arg(&out)
            .output()
            .unwrap();
        let stderr = String::from_utf8_lossy(&result.stderr);
        let lines: Vec<&str> = stderr
            .lines()
            .filter(|l| l.starts_with("spinlab:"))
            .collect();
        assert_eq!(result.status.code(), Some(2), "{args:?}: {stderr}");
        assert_eq!(lines.len(), 1, "{args:?}: {stderr}");
        assert!(!stderr.contains("panicked"), "{args:?}: {stderr}");
        assert!(!out.exists(), "{args:?}");
    }
}

#[test]
fn an_unwritable_path_fails_with_one_line() {
    let result = spinlab()
        .args([
            "snapshot",
            "--size",
            "64x36",
            "--out",
            "/nonexistent-dir/x.png",
        ])
        .output()
        .unwrap();
    let stderr = String::from_utf8_lossy(&result.stderr);
    assert_eq!(result.status.code(), Some(1), "{stderr}");
    assert!(
        stderr.contains("/nonexistent-dir/x.png") && !stderr.contains("panicked"),
        "{stderr}"
    );
}

#[test]
fn no_adapter_is_one_clear_line_not_a_panic() {
    // An empty WGPU_BACKEND enables no backend at all (PLATFORM-NOTES).
    let dir = temp_dir("noadapter");
    let out = dir.join("n.png");
    let result = spinlab()
        .env("WGPU_BACKEND", "")
        .args(["snapshot", "--size", "64x36", "--out"])
        .arg(&out)
        .output()
        .unwrap();
    let stderr = String::from_utf8_lossy(&result.stderr);
    assert_eq!(result.status.code(), Some(1), "{stderr}");
    assert!(stderr.contains("no graphics adapter"), "{stderr}");
    assert!(!stderr.contains("panicked") && !out.exists(), "{stderr}");
}
