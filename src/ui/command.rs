//! What a panel asks of the window beyond what it was lent: a panel receives only the state
//! it edits (the serves, a camera, its own settings) and hands anything that reaches further
//! (a notice, Undo, a named view, a dialog, a screenshot, an aim, a Load) to the window as a
//! [`Command`], which [`super::SpinLabUi`] carries out in one place.

use std::path::PathBuf;

use glam::DVec2;

use crate::render::ViewName;

/// One thing a panel or a key asked the window to do.
#[derive(Clone, Debug, PartialEq)]
pub enum Command {
    /// Show this line in the notice.
    Say(String),
    /// Take back the last edit of the serve list.
    Undo,
    /// Make again the last edit undone.
    Redo,
    /// Show this error in the notice (it stays longer).
    Warn(String),
    /// Read the serve set in this file (off the UI thread) and replace the list by it.
    Load(PathBuf),
    /// Aim the selected serve's first bounce at this court point (m), solved off the UI thread.
    AimAt(DVec2),
    /// Set the selected serve's launch angles (degrees), undoably.
    SetAim {
        /// Elevation (degrees).
        elevation_deg: f64,
        /// Azimuth (degrees).
        azimuth_deg: f64,
    },
    /// Set two inputs of the selected serve (a click on the sweep's map).
    SetInputs(super::sweep_panel::SetInputs),
    /// Move every camera smoothly to this named view.
    GoToView(ViewName),
    /// Show or hide the shortcut help.
    ToggleHelp,
    /// Show or hide the export window.
    ToggleExport,
    /// Close the help if it is shown, else the export window (Esc).
    CloseDialog,
    /// Take a screenshot with the export settings.
    Screenshot,
    /// Open the file dialog for this purpose.
    Browse(super::file_dialogs::DialogPurpose),
    /// Save and close the window.
    Quit,
}

/// The commands given in a frame, carried out in order.
#[derive(Debug, Default)]
pub struct Commands(Vec<Command>);

impl Commands {
    /// Asks for `command`.
    pub fn push(&mut self, command: Command) {
        self.0.push(command);
    }

    /// Asks for `text` to be shown in the notice.
    pub fn say(&mut self, text: impl Into<String>) {
        self.push(Command::Say(text.into()));
    }

    /// Asks for the error `text` to be shown in the notice.
    pub fn warn(&mut self, text: impl Into<String>) {
        self.push(Command::Warn(text.into()));
    }

    /// The commands given, oldest first, leaving none.
    pub fn take(&mut self) -> Vec<Command> {
        std::mem::take(&mut self.0)
    }
}
