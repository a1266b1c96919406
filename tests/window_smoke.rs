//! The real window opens and draws under a virtual X server: runs `tests/window_smoke.sh`
//! on the built binary. Skipped, with the reason printed, only where `Xvfb` is not installed.

use std::process::Command;

fn installed(program: &str) -> bool {
    std::env::var_os("PATH")
        .is_some_and(|paths| std::env::split_paths(&paths).any(|dir| dir.join(program).is_file()))
}

#[test]
fn the_window_opens_draws_the_court_and_closes_cleanly() {
    if !installed("Xvfb") {
        eprintln!(
            "skipped: Xvfb is not installed (apt-get install xvfb xauth imagemagick xdotool)"
        );
        return;
    }
    let script = concat!(env!("CARGO_MANIFEST_DIR"), "/tests/window_smoke.sh");
    // Process ids repeat across machines' boots: start from an empty folder, never an old run's.
    let out = std::env::temp_dir().join(format!("spinlab-window-smoke-{}", std::process::id()));
    if out.exists() {
        std::fs::remove_dir_all(&out).expect("the old smoke folder can be removed");
    }
    let output = Command::new("bash")
        .arg(script)
        .arg(env!("CARGO_BIN_EXE_spinlab"))
        .arg(&out)
        .output()
        .expect("bash runs the smoke script");
    let stdout = String::from_utf8_lossy(&output.stdout);
    let stderr = String::from_utf8_lossy(&output.stderr);
    println!("{stdout}");
    assert!(
        output.status.success(),
        "window smoke test failed ({}):\n{stdout}\n{stderr}",
        output.status
    );
    assert!(stdout.contains("smoke: ok"), "{stdout}");
}
