//! The file dialogs of Load, Save as and the export folder: drawn by egui itself
//! (`egui_file`), so they work under any X server, without a desktop portal, and in the UI
//! tests. One is open at a time; what it picks is handed back with what it was for.

use std::path::{Path, PathBuf};

use egui_file::FileDialog;

/// What a dialog picks a path for.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum DialogPurpose {
    /// A serve set or a CourtVision match to Load.
    LoadSet,
    /// Where to save the serve list.
    SaveSetAs,
    /// The folder screenshots and exports go to.
    ExportFolder,
}

impl DialogPurpose {
    /// The dialog's confirming button (not "Save" or "Open", which the window has already).
    pub fn confirm(self) -> &'static str {
        match self {
            DialogPurpose::LoadSet => "Load this file",
            DialogPurpose::SaveSetAs => "Save here",
            DialogPurpose::ExportFolder => "Use this folder",
        }
    }

    fn title(self) -> &'static str {
        match self {
            DialogPurpose::LoadSet => "Load a serve set (.toml) or a tracked match (.csv)",
            DialogPurpose::SaveSetAs => "Save the serve list as",
            DialogPurpose::ExportFolder => "Folder for screenshots and exports",
        }
    }
}

/// The dialog open, if any.
#[derive(Default)]
pub struct FileDialogs {
    open: Option<(DialogPurpose, FileDialog)>,
}

impl FileDialogs {
    /// Opens the dialog for `purpose`, starting at `current` (its folder for a file) or, where
    /// that folder does not exist, at the user folder.
    pub fn open(&mut self, purpose: DialogPurpose, current: &Path) {
        let folder = match purpose {
            DialogPurpose::ExportFolder => current.to_path_buf(),
            _ => current.parent().map(Path::to_path_buf).unwrap_or_default(),
        };
        let folder = if folder.is_dir() {
            folder
        } else {
            let user = crate::user_folder::user_folder();
            let _ = std::fs::create_dir_all(&user);
            user
        };
        let mut dialog = match purpose {
            DialogPurpose::LoadSet => {
                // Folders stay listed, to walk into.
                FileDialog::open_file().show_files_filter(Box::new(|path: &Path| {
                    path.is_dir()
                        || path.extension().is_some_and(|e| {
                            e.eq_ignore_ascii_case("toml") || e.eq_ignore_ascii_case("csv")
                        })
                }))
            }
            DialogPurpose::SaveSetAs => {
                FileDialog::save_file().default_filename(current.file_name().map_or_else(
                    || "serves.toml".into(),
                    |n| n.to_string_lossy().into_owned(),
                ))
            }
            DialogPurpose::ExportFolder => FileDialog::select_folder(),
        }
        .initial_path(folder)
        .open_button_text(purpose.confirm().into())
        .save_button_text(purpose.confirm().into())
        .title(purpose.title())
        .id(egui::Id::unique(("file dialog", purpose.title())))
        .show_rename(false);
        dialog.open();
        self.open = Some((purpose, dialog));
    }

    /// Whether a dialog is open.
    pub fn is_open(&self) -> bool {
        self.open.is_some()
    }

    /// The purpose of the dialog open, if any.
    pub fn purpose(&self) -> Option<DialogPurpose> {
        self.open.as_ref().map(|(p, _)| *p)
    }

    /// Draws the open dialog; returns the path picked (closing it), if one was this frame.
    pub fn show(&mut self, ctx: &egui::Context) -> Option<(DialogPurpose, PathBuf)> {
        let (purpose, dialog) = self.open.as_mut()?;
        let purpose = *purpose;
        dialog.show(ctx);
        if dialog.selected() {
            let picked = dialog.path().map(Path::to_path_buf);
            self.open = None;
            return picked.map(|p| (purpose, p));
        }
        if !dialog.visible() {
            self.open = None;
        }
        None
    }
}
