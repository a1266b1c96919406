//! Where the window keeps what the user saves unless told otherwise: `SpinLab` in the
//! platform's documents folder (`~/Documents/SpinLab` on Linux and macOS, the Documents
//! library on Windows; the `directories` crate knows each platform's), or in the platform's
//! data folder where there is no documents folder; never the folder the program happened
//! to be started in. `SPINLAB_DOCUMENTS_DIR` names another (tests, kiosks).

use std::path::{Path, PathBuf};

/// The environment variable that replaces the documents folder.
pub const DOCUMENTS_DIR_ENV: &str = "SPINLAB_DOCUMENTS_DIR";

/// The folder sets and exports go to by default.
pub fn user_folder() -> PathBuf {
    if let Some(dir) = std::env::var_os(DOCUMENTS_DIR_ENV).filter(|d| !d.is_empty()) {
        return PathBuf::from(dir);
    }
    let documents =
        directories::UserDirs::new().and_then(|u| u.document_dir().map(|d| d.join("SpinLab")));
    let data =
        || directories::ProjectDirs::from("", "", "SpinLab").map(|p| p.data_dir().to_path_buf());
    documents
        .or_else(data)
        .or_else(|| std::env::current_dir().ok())
        .unwrap_or_default()
}

/// `path` as the user should read it in a notice: absolute (a relative path is taken from
/// the current folder, as the file system takes it).
pub fn shown(path: &Path) -> String {
    std::path::absolute(path)
        .unwrap_or_else(|_| path.to_path_buf())
        .display()
        .to_string()
}

/// Makes the folder `path` goes into, if it is missing (the documents folder's `SpinLab` on
/// the first save).
pub fn make_parent(path: &Path) -> std::io::Result<()> {
    match path.parent() {
        Some(parent) if !parent.as_os_str().is_empty() => std::fs::create_dir_all(parent),
        _ => Ok(()),
    }
}
