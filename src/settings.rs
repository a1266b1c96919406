//! The window's state file: [`UiState`] as TOML in the platform config directory,
//! written atomically (a temporary file in the same directory, then a rename), read back at
//! start. A file that is unreadable, corrupt or of another version is reported, kept aside
//! under a dated name (never overwritten) and the window starts from defaults; it never stops
//! the program.
//!
//! Directory: `$SPINLAB_CONFIG_DIR` if set (tests point it at a temporary directory), else
//! `$XDG_CONFIG_HOME/spinlab`, else `$HOME/.config/spinlab`.

use std::path::{Path, PathBuf};

use crate::ui::{UiState, STATE_VERSION};

/// The environment variable that overrides the config directory.
pub const CONFIG_DIR_ENV: &str = "SPINLAB_CONFIG_DIR";
/// The state file's name inside the config directory.
pub const STATE_FILE: &str = "window.toml";

/// Why the state file could not be written.
#[derive(Debug, thiserror::Error)]
pub enum SettingsError {
    /// No config directory could be worked out (no `$HOME`).
    #[error("no config directory: set {CONFIG_DIR_ENV}, XDG_CONFIG_HOME or HOME")]
    NoDirectory,
    /// The state could not be encoded.
    #[error("cannot encode the window state: {0}")]
    Encode(#[from] toml::ser::Error),
    /// A file operation failed.
    #[error("{path}: {source}")]
    Io {
        /// The file or directory.
        path: String,
        /// The error.
        source: std::io::Error,
    },
    /// The state file could not be written (the old one is kept, no temporary is left).
    #[error(transparent)]
    Write(#[from] crate::atomic_file::WriteError),
}

/// The config directory, from the environment.
pub fn config_dir() -> Option<PathBuf> {
    let non_empty = |name: &str| std::env::var_os(name).filter(|v| !v.is_empty());
    if let Some(dir) = non_empty(CONFIG_DIR_ENV) {
        return Some(PathBuf::from(dir));
    }
    if let Some(xdg) = non_empty("XDG_CONFIG_HOME") {
        return Some(PathBuf::from(xdg).join("spinlab"));
    }
    non_empty("HOME").map(|home| PathBuf::from(home).join(".config").join("spinlab"))
}

/// The state read from `dir`, and a message for the user if the file could not be used (a
/// missing file is not worth a message: it is the first run). A file that cannot be used is
/// kept aside under a dated name first ([`keep_aside`]), never overwritten.
pub fn load(dir: &Path) -> (UiState, Option<String>) {
    let path = dir.join(STATE_FILE);
    let text =
        match crate::bounded_read::read_text(&path, crate::bounded_read::SETTINGS_FILE_MAX_BYTES) {
            Ok(text) => text,
            Err(e) if e.kind() == std::io::ErrorKind::NotFound => {
                return (UiState::default(), None)
            }
            Err(e) => {
                return (
                    UiState::default(),
                    Some(format!("{}: {e}; using defaults", path.display())),
                )
            }
        };
    match parse_counting(&text) {
        Ok((state, listed)) if listed > state.serves.len() => {
            // More serves than the window holds: the first are loaded, and the whole file is
            // kept, since the next save writes only those.
            let reason = format!(
                "{listed} serves, and the window holds at most {}: the first {} are loaded",
                crate::ui::MAX_SERVES,
                state.serves.len()
            );
            let notice = match keep_aside(&path, "all-serves") {
                Ok(kept) => format!(
                    "{}: {reason}; kept as {} with every serve",
                    path.display(),
                    kept.display()
                ),
                Err(e) => format!(
                    "{}: {reason}; it could not be kept aside ({e}): the next save keeps only \
                     those",
                    path.display()
                ),
            };
            (state, Some(notice))
        }
        Ok((state, _)) => (state, None),
        Err(reason) => {
            let notice = match keep_aside(&path, "bad") {
                Ok(kept) => format!(
                    "{}: {reason}; kept as {} and starting from defaults",
                    path.display(),
                    kept.display()
                ),
                Err(e) => format!(
                    "{}: {reason}; it could not be kept aside ({e}) and will be replaced by \
                     defaults",
                    path.display()
                ),
            };
            (UiState::default(), Some(notice))
        }
    }
}

/// Moves a state file SpinLab cannot use in full (a typo, another version's: `tag` "bad"; more
/// serves than the window holds: "all-serves") out of the way, to
/// `window.toml.<tag>-<UTC date and time>`, so that the next save loses nothing. Returns
/// where it went.
fn keep_aside(path: &Path, tag: &str) -> std::io::Result<PathBuf> {
    let stamp = humantime::format_rfc3339_seconds(std::time::SystemTime::now())
        .to_string()
        .replace(':', "-");
    let mut kept = path.with_file_name(format!("{STATE_FILE}.{tag}-{stamp}"));
    // Two failures in one second: a suffix, never over an earlier one.
    let mut n = 1;
    while kept.exists() {
        n += 1;
        kept = path.with_file_name(format!("{STATE_FILE}.{tag}-{stamp}-{n}"));
    }
    std::fs::rename(path, &kept)?;
    Ok(kept)
}

/// Parses a state file's text; the reason in words if it is not a current state file.
pub fn parse(text: &str) -> Result<UiState, String> {
    parse_counting(text).map(|(state, _)| state)
}

/// [`parse`], and how many serves the file lists (the state keeps at most
/// [`crate::ui::MAX_SERVES`]).
fn parse_counting(text: &str) -> Result<(UiState, usize), String> {
    let value: toml::Table = toml::from_str(text).map_err(|e| {
        format!(
            "not a valid state file ({})",
            e.message().lines().next().unwrap_or("parse error")
        )
    })?;
    let version = value.get("version").and_then(toml::Value::as_integer);
    if version != Some(i64::from(STATE_VERSION)) {
        return Err(format!(
            "state file version {} is not the version {STATE_VERSION} this program writes",
            version.map_or_else(|| "missing".to_string(), |v| v.to_string())
        ));
    }
    let listed = value
        .get("serves")
        .and_then(|s| s.as_array().map(Vec::len))
        .unwrap_or(0);
    let state: UiState = value
        .try_into()
        .map_err(|e: toml::de::Error| format!("not a valid state file ({})", e.message()))?;
    state.check()?;
    Ok((state.sanitized(), listed))
}

/// Writes `state` to `dir` atomically, creating the directory if needed.
pub fn save(dir: &Path, state: &UiState) -> Result<PathBuf, SettingsError> {
    let io = |path: &Path| {
        let path = path.display().to_string();
        move |source| SettingsError::Io { path, source }
    };
    std::fs::create_dir_all(dir).map_err(io(dir))?;
    let text = toml::to_string(state)?;
    let path = dir.join(STATE_FILE);
    // The same atomic write as every file for the user: a random, exclusive temporary.
    crate::atomic_file::write_atomic(&path, |w| w.write_all(text.as_bytes()))?;
    Ok(path)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn temp_dir(name: &str) -> PathBuf {
        let dir =
            std::env::temp_dir().join(format!("spinlab-settings-{name}-{}", std::process::id()));
        let _ = std::fs::remove_dir_all(&dir);
        dir
    }

    #[test]
    fn an_unreadable_or_newer_state_file_is_kept_aside_not_lost() {
        // Issue 16: a typo used to be reported, then overwritten with defaults 5 s later.
        for (name, text) in [
            ("typo", "version = 1\nserves = [[[\n".to_owned()),
            ("newer", format!("version = {}\n", STATE_VERSION + 1)),
        ] {
            let dir = temp_dir(name);
            std::fs::create_dir_all(&dir).unwrap();
            let path = dir.join(STATE_FILE);
            std::fs::write(&path, &text).unwrap();
            let (state, notice) = load(&dir);
            assert_eq!(state, UiState::default());
            let notice = notice.expect("a notice");
            assert!(!path.exists(), "{name}: still in place, to be overwritten");
            let kept: Vec<_> = std::fs::read_dir(&dir)
                .unwrap()
                .map(|e| e.unwrap().path())
                .collect();
            assert_eq!(kept.len(), 1, "{kept:?}");
            assert!(
                kept[0].to_string_lossy().contains("window.toml.bad-"),
                "{kept:?}"
            );
            assert_eq!(std::fs::read_to_string(&kept[0]).unwrap(), text);
            assert!(notice.contains(&kept[0].display().to_string()), "{notice}");
            // Saving the defaults now writes a new file beside the kept one.
            save(&dir, &state).unwrap();
            assert_eq!(std::fs::read_dir(&dir).unwrap().count(), 2);
        }
    }

    #[test]
    fn more_serves_than_the_window_holds_are_said_and_kept() {
        // Issue 16: a hand-made list of 1,000 serves was silently cut to the first 8.
        let dir = temp_dir("many");
        std::fs::create_dir_all(&dir).unwrap();
        let mut state = UiState::default();
        let one = state.serves[0].clone();
        state.serves = vec![one; 8];
        let mut text = toml::to_string(&state).unwrap();
        let serve = text[text.find("[[serves]]").unwrap()..]
            .split("\n[[serves]]")
            .next()
            .unwrap()
            .to_owned();
        for _ in 8..1000 {
            text.push('\n');
            text.push_str(&serve);
        }
        assert_eq!(parse_counting(&text).unwrap().1, 1000);
        let path = dir.join(STATE_FILE);
        std::fs::write(&path, &text).unwrap();
        let (loaded, notice) = load(&dir);
        assert_eq!(loaded.serves.len(), crate::ui::MAX_SERVES);
        let notice = notice.expect("a notice");
        assert!(notice.contains("1000 serves"), "{notice}");
        assert!(notice.contains("with every serve"), "{notice}");
        let kept: Vec<_> = std::fs::read_dir(&dir)
            .unwrap()
            .map(|e| e.unwrap().path())
            .collect();
        assert_eq!(kept.len(), 1, "{kept:?}");
        assert!(kept[0]
            .to_string_lossy()
            .contains("window.toml.all-serves-"));
        assert_eq!(std::fs::read_to_string(&kept[0]).unwrap(), text);
        // A file within the limit says nothing.
        save(&dir, &state).unwrap();
        assert_eq!(load(&dir).1, None);
    }

    #[test]
    fn a_nan_or_huge_value_in_the_state_file_is_refused_by_name_and_kept() {
        // Issue 16: NaN or huge values reached the view (a blank view, "NaN s", 1.1 GB).
        let good = toml::to_string(&UiState::default()).unwrap();
        let cases = [
            ("distance_m = ", "distance_m = nan", "camera.distance_m"),
            ("rate = ", "rate = inf", "playback.rate"),
            ("grid = ", "grid = 1000000", "window_panel.grid"),
            ("steps = ", "steps = 100000", "window_panel.sweep.steps"),
            (
                "sigma_spin_rpm = ",
                "sigma_spin_rpm = nan",
                "window_panel.consistency.sigma_spin_rpm",
            ),
            ("speed_mps = ", "speed_mps = 1e300", "serves[0]"),
        ];
        for (key, replacement, field) in cases {
            let line = good
                .lines()
                .find(|l| l.starts_with(key))
                .unwrap_or_else(|| panic!("{key} in {good}"));
            let text = good.replacen(line, replacement, 1);
            assert_ne!(text, good, "{key}");
            let dir = temp_dir(&format!("strict-{}", field.replace(['[', ']', '.'], "-")));
            std::fs::create_dir_all(&dir).unwrap();
            std::fs::write(dir.join(STATE_FILE), &text).unwrap();
            let (state, notice) = load(&dir);
            assert_eq!(state, UiState::default(), "{field}");
            let notice = notice.expect("a notice");
            assert!(notice.contains(field), "{field}: {notice}");
            assert!(notice.contains("kept as"), "{field}: {notice}");
        }
        // A default state passes.
        assert_eq!(UiState::default().check(), Ok(()));
    }

    #[test]
    fn a_saved_state_loads_back_equal() {
        let dir = temp_dir("roundtrip");
        let mut state = UiState {
            units: crate::ui::SpeedUnit::Mph,
            ..UiState::default()
        };
        state
            .serves
            .push(crate::ui::ServeEdit::from_preset("kick").unwrap());
        state.selected = 1;
        state.layout.editor_width = 333.0;
        save(&dir, &state).unwrap();
        let (loaded, note) = load(&dir);
        assert_eq!(note, None);
        assert_eq!(loaded, state);
        // No temporary file is left behind.
        let names: Vec<_> = std::fs::read_dir(&dir)
            .unwrap()
            .map(|e| e.unwrap().file_name())
            .collect();
        assert_eq!(names, vec![std::ffi::OsString::from(STATE_FILE)]);
    }

    #[test]
    fn a_corrupt_file_is_reported_and_kept_while_defaults_are_used() {
        let dir = temp_dir("corrupt");
        std::fs::create_dir_all(&dir).unwrap();
        std::fs::write(dir.join(STATE_FILE), "version = 1\nserves = \"oops\u{0}").unwrap();
        let (state, note) = load(&dir);
        assert_eq!(state, UiState::default());
        let note = note.unwrap();
        assert!(
            note.contains("kept as") && note.contains("starting from defaults"),
            "{note}"
        );
    }

    #[test]
    fn an_old_version_is_reported_and_defaults_are_used() {
        let dir = temp_dir("old");
        std::fs::create_dir_all(&dir).unwrap();
        std::fs::write(dir.join(STATE_FILE), "version = 0\nselected = 3\n").unwrap();
        let (state, note) = load(&dir);
        assert_eq!(state, UiState::default());
        assert!(note.unwrap().contains("version 0"));
    }

    #[test]
    fn a_missing_file_is_the_first_run_without_a_message() {
        let (state, note) = load(&temp_dir("missing"));
        assert_eq!(state, UiState::default());
        assert_eq!(note, None);
    }
}
