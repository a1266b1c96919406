//! The window's command line: `spinlab` with no subcommand opens the window; without a
//! display it says so in one line and exits 1 (no panic); `--help` still prints the help.

use std::process::Command;

fn spinlab() -> Command {
    Command::new(env!("CARGO_BIN_EXE_spinlab"))
}

#[test]
fn without_a_display_the_window_fails_in_one_clear_line() {
    let output = spinlab()
        .env_remove("DISPLAY")
        .env_remove("WAYLAND_DISPLAY")
        .env_remove("WAYLAND_SOCKET")
        .env(
            "SPINLAB_CONFIG_DIR",
            std::env::temp_dir().join("spinlab-no-display"),
        )
        .output()
        .unwrap();
    assert_eq!(output.status.code(), Some(1));
    let stderr = String::from_utf8_lossy(&output.stderr);
    assert_eq!(stderr.trim_end().lines().count(), 1, "{stderr}");
    assert!(
        stderr.starts_with("spinlab: cannot open the window:"),
        "{stderr}"
    );
    assert!(stderr.contains("DISPLAY"), "{stderr}");
    assert!(!stderr.contains("panicked"), "{stderr}");
}

#[test]
fn help_still_prints_the_usage_and_the_subcommands() {
    let output = spinlab().arg("--help").output().unwrap();
    assert!(output.status.success());
    let stdout = String::from_utf8_lossy(&output.stdout);
    assert!(
        stdout.contains("Usage: spinlab [OPTIONS] [COMMAND]"),
        "{stdout}"
    );
    assert!(
        stdout.contains("snapshot") && stdout.contains("--frame-stats"),
        "{stdout}"
    );
}
