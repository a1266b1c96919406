//! Issue 20: files where people find them. Sets and exports default to the user folder
//! (`SpinLab` in the documents folder; here `SPINLAB_DOCUMENTS_DIR`, the override this test
//! sets for the whole process before any state is made), never the current folder; Load,
//! Save as and the export folder have file dialogs; every notice names the full path.

mod ui_support;

use std::path::PathBuf;
use std::sync::OnceLock;

use egui_kittest::kittest::Queryable;
use egui_kittest::Harness;
use spinlab::ui::{SpinLabUi, UiState};
use ui_support::{paused, window_at_60_hz};

/// This process's documents folder, set once for every test of the file.
fn documents() -> &'static PathBuf {
    static DIR: OnceLock<PathBuf> = OnceLock::new();
    DIR.get_or_init(|| {
        let dir = std::env::temp_dir().join(format!("spinlab-documents-{}", std::process::id()));
        let _ = std::fs::remove_dir_all(&dir);
        std::fs::create_dir_all(&dir).expect("a temporary documents folder");
        // Before any thread reads the environment: the harness is made after.
        std::env::set_var(spinlab::user_folder::DOCUMENTS_DIR_ENV, &dir);
        dir
    })
}

fn harness() -> Harness<'static, SpinLabUi> {
    documents();
    window_at_60_hz(paused())
}

fn notice(harness: &Harness<'static, SpinLabUi>) -> String {
    harness.state().notice.text().unwrap_or_default().to_owned()
}

#[test]
fn the_defaults_are_in_the_user_folder_not_the_current_one() {
    let dir = documents();
    let state = UiState::default();
    assert_eq!(PathBuf::from(&state.export.directory), *dir);
    assert_eq!(
        PathBuf::from(&state.export.set_path),
        dir.join("serves.toml")
    );
    // A state saved before issue 20 with the old relative defaults moves to the user folder.
    let mut old = UiState::default();
    old.export.directory = ".".into();
    old.export.set_path = "serves.toml".into();
    let moved = old.sanitized();
    assert_eq!(PathBuf::from(&moved.export.directory), *dir);
    assert_eq!(
        PathBuf::from(&moved.export.set_path),
        dir.join("serves.toml")
    );
}

#[test]
fn save_as_and_open_go_through_file_dialogs_and_name_the_full_path() {
    let mut harness = harness();
    let dir = documents().join("dialogs");
    std::fs::create_dir_all(&dir).expect("a folder");
    harness.state_mut().state.export.set_path = dir.join("mine.toml").display().to_string();
    harness.run_steps(2);
    // Save as: the dialog opens in the set's folder with its file name; Save writes it.
    harness.get_by_label("Save as…").click();
    harness.run_steps(3);
    harness.get_by_label_contains("Save the serve list as");
    harness.get_by_label("Save here").click();
    harness.run_steps(3);
    let saved = dir.join("mine.toml");
    assert!(saved.is_file(), "{saved:?} written");
    assert_eq!(
        notice(&harness),
        format!("saved 1 serves to {}", saved.display())
    );
    // Open: the dialog lists the folder's sets; picking one and Open loads it.
    let second = dir.join("second.toml");
    std::fs::copy(&saved, &second).expect("a second set");
    harness.get_by_label("Open…").click();
    harness.run_steps(3);
    harness.get_by_label_contains("second.toml").click();
    harness.run_steps(2);
    harness.get_by_label("Load this file").click();
    for _ in 0..50 {
        harness.run_steps(2);
        if harness.state().loading.is_none() {
            break;
        }
        std::thread::sleep(std::time::Duration::from_millis(20));
    }
    assert_eq!(
        notice(&harness),
        format!("loaded 1 serves from {}", second.display())
    );
    assert_eq!(
        harness.state().state.export.set_path,
        second.display().to_string()
    );
    assert!(!harness.state().dialogs.is_open());
}

#[test]
fn the_export_folder_is_chosen_in_a_dialog() {
    let mut harness = harness();
    let dir = documents().join("exports");
    std::fs::create_dir_all(&dir).expect("a folder");
    harness.state_mut().state.export.directory = dir.display().to_string();
    harness.state_mut().export.open = true;
    harness.run_steps(3);
    harness.get_by_label("Choose…").click();
    harness.run_steps(3);
    harness.get_by_label_contains("Folder for screenshots and exports");
    harness.get_by_label("Use this folder").click();
    harness.run_steps(3);
    assert_eq!(PathBuf::from(&harness.state().state.export.directory), dir);
    assert_eq!(
        notice(&harness),
        format!("screenshots and exports now go to {}", dir.display())
    );
}
