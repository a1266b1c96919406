//! Helpers shared by the command-line tests: run the built `spinlab` as a script would.
#![allow(dead_code)]

use std::process::{Command, Output};

/// Runs `spinlab` with `args` and returns what it did.
pub fn spinlab(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_spinlab"))
        .args(args)
        .output()
        .expect("spinlab runs")
}

/// Runs `spinlab`, checks it succeeded, and parses its standard output as JSON.
pub fn json(args: &[&str]) -> serde_json::Value {
    let out = spinlab(args);
    assert!(
        out.status.success(),
        "{args:?}: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    serde_json::from_slice(&out.stdout).expect("JSON")
}
