//! The export window: a screenshot of the 3D view alone or with the panels, at a size picked
//! here (up to 3840×2160, whatever the window's size; the app renders it off-screen), the
//! visible serves' trajectories as CSV and the comparison table as JSON or CSV. Every file is
//! written to a temporary file and renamed.

use std::path::{Path, PathBuf};

use egui::{RichText, Ui};
use serde::{Deserialize, Serialize};

use crate::export::{save_text, trajectory_csv::serves_csv};

use super::notice::Notice;
use super::value_slider::{count_box, show_note};
use super::view_state::Seen;

/// The largest screenshot (px): the cap of every picture.
pub const MAX_SCREENSHOT_PX: [u32; 2] = crate::render::MAX_PICTURE_PX;
/// The smallest screenshot side (px).
pub const MIN_SCREENSHOT_PX: u32 = 16;

/// What the export window remembers.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default)]
pub struct ExportSettings {
    /// Screenshot size (px).
    pub size_px: [u32; 2],
    /// Draw the window's panels (serve list and editor, readouts, comparison, plots,
    /// timeline) around the 3D view in the screenshot, laid out at its size.
    pub with_panels: bool,
    /// Where screenshots and exports go ([`crate::user_folder`] by default).
    pub directory: String,
    /// The serve-set file of the Load and Save buttons (`serves.toml` in the user folder by
    /// default).
    pub set_path: String,
    /// Trajectory CSV: grid rows every N ms (event rows always).
    pub every_ms: u32,
    /// Image sequence: frames per second of serve time.
    pub fps: u32,
    /// Image sequence: a caption (time, speed, height) along the foot of each frame.
    pub caption: bool,
}

impl Default for ExportSettings {
    fn default() -> Self {
        Self {
            size_px: [1920, 1080],
            with_panels: false,
            directory: crate::user_folder::user_folder().display().to_string(),
            set_path: crate::user_folder::user_folder()
                .join("serves.toml")
                .display()
                .to_string(),
            every_ms: 10,
            fps: 30,
            caption: true,
        }
    }
}

/// A screenshot for the app to render off-screen and write.
#[derive(Clone, Debug, PartialEq)]
pub struct ScreenshotRequest {
    /// The PNG to write.
    pub path: PathBuf,
    /// Its size (px), within [`MAX_SCREENSHOT_PX`].
    pub size_px: [u32; 2],
    /// With the window's panels, laid out at `size_px`.
    pub with_panels: bool,
}

/// `directory/stem-001.ext`, the first number not taken (`-10000` and beyond when every
/// smaller one is): a file that exists is never overwritten.
pub fn next_free_path(directory: &Path, stem: &str, extension: &str) -> PathBuf {
    next_free_path_except(directory, stem, extension, &[])
}

/// [`next_free_path`], also passing over `reserved` (files asked for, not yet written).
pub fn next_free_path_except(
    directory: &Path,
    stem: &str,
    extension: &str,
    reserved: &[PathBuf],
) -> PathBuf {
    // Numbers of any width (-1000 after -999): an existing file is never the answer.
    (1u64..)
        .map(|n| directory.join(format!("{stem}-{n:03}.{extension}")))
        .find(|p| !p.exists() && !reserved.contains(p))
        .expect("a folder cannot hold a file of every number")
}

/// The export window and the screenshots asked for: whether it is shown, the screenshot
/// waiting for the app to render, and the names of those not written yet.
#[derive(Debug, Default)]
pub struct ExportWindow {
    /// The window is shown.
    pub open: bool,
    /// A screenshot the user asked for, for the app to render off-screen and save.
    pub screenshot: Option<ScreenshotRequest>,
    /// Screenshot files asked for (newest last), whose names are not given out again.
    shot_paths: Vec<PathBuf>,
    /// An image sequence the user asked for, for the app to write off the UI thread.
    pub sequence: Option<SequenceAsk>,
    /// The sequence being written: its folder, frames written and in all (set by the app).
    pub sequence_progress: Option<(PathBuf, usize, usize)>,
    /// The user pressed Cancel on the sequence being written (the app stops it).
    pub cancel_sequence: bool,
}

/// An image sequence of the replay asked for from the Export window: the window's serves,
/// view and units, `fps` frames a second into a new folder `directory`.
#[derive(Clone, Debug, PartialEq)]
pub struct SequenceAsk {
    /// A new folder, `spinlab-frames-NNN` in the export folder.
    pub directory: PathBuf,
    /// Frames per second of serve time.
    pub fps: u32,
    /// Each frame's size (px): the screenshot size.
    pub size_px: [u32; 2],
    /// With the caption (time, speed, height).
    pub caption: bool,
}

/// `directory/spinlab-frames-001`, the first number no file or folder has.
pub fn next_free_folder(directory: &Path) -> PathBuf {
    (1u64..)
        .map(|n| directory.join(format!("spinlab-frames-{n:03}")))
        .find(|p| !p.exists())
        .expect("a folder cannot hold an entry of every number")
}

/// A button of the export window that writes a file.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ExportAction {
    /// A screenshot with the settings.
    Screenshot,
    /// The visible serves' trajectories as CSV.
    TrajectoriesCsv,
    /// The comparison table as JSON.
    ComparisonJson,
    /// The comparison table as CSV.
    ComparisonCsv,
    /// Pick the folder in a file dialog (the window opens it).
    ChooseFolder,
    /// Write the replay as an image sequence.
    ImageSequence,
}

impl ExportWindow {
    /// Asks the app for a screenshot with `export`'s settings (the S key, the button).
    pub fn request_screenshot(&mut self, export: &ExportSettings) {
        let size_px = [
            export.size_px[0].clamp(MIN_SCREENSHOT_PX, MAX_SCREENSHOT_PX[0]),
            export.size_px[1].clamp(MIN_SCREENSHOT_PX, MAX_SCREENSHOT_PX[1]),
        ];
        let directory = PathBuf::from(export.directory.trim());
        // The user folder is made on the first export (a failure is the writer's to report).
        let _ = std::fs::create_dir_all(&directory);
        // Screenshots are written on another thread: one asked for a moment ago may not
        // exist yet, so its name stays reserved.
        let path = next_free_path_except(&directory, "spinlab-shot", "png", &self.shot_paths);
        const REMEMBERED: usize = 64;
        if self.shot_paths.len() >= REMEMBERED {
            self.shot_paths.remove(0);
        }
        self.shot_paths.push(path.clone());
        self.screenshot = Some(ScreenshotRequest {
            path,
            size_px,
            with_panels: export.with_panels,
        });
    }

    /// A screenshot that could not be written gives its name back: the next one takes it,
    /// rather than leaving a gap in the numbering.
    pub fn release_shot_path(&mut self, path: &Path) {
        self.shot_paths.retain(|p| p != path);
    }

    /// Draws the window while it is open, editing `export`; returns the button pressed.
    pub fn show(
        &mut self,
        ctx: &egui::Context,
        export: &mut ExportSettings,
    ) -> Option<ExportAction> {
        if !self.open {
            return None;
        }
        let mut open = true;
        let mut action = None;
        egui::Window::new("Export")
            .open(&mut open)
            .collapsible(false)
            .resizable(false)
            .show(ctx, |ui| {
                action = export_ui(ui, export);
                if let Some((directory, done, total)) = &self.sequence_progress {
                    ui.horizontal(|ui| {
                        let fraction = if *total == 0 {
                            0.0
                        } else {
                            *done as f32 / *total as f32
                        };
                        ui.add(
                            egui::ProgressBar::new(fraction)
                                .desired_width(240.0)
                                .text(format!("frame {done} of {total}")),
                        )
                        .on_hover_text(crate::user_folder::shown(directory));
                        if ui.button("Cancel").clicked() {
                            self.cancel_sequence = true;
                        }
                    });
                }
            });
        self.open &= open;
        action
    }

    /// Does what `action` asks: a screenshot request, or a file of what `seen` shows, written
    /// next to the screenshots; the notice says where (or why not).
    pub fn perform(&mut self, action: ExportAction, seen: Seen<'_>, notice: &mut Notice) {
        let export = &seen.state.export;
        let directory = PathBuf::from(export.directory.trim());
        let (stem, extension, text) = match action {
            ExportAction::Screenshot => return self.request_screenshot(export),
            // The window's file dialog, opened by the window.
            ExportAction::ChooseFolder => return,
            ExportAction::ImageSequence => {
                if self.sequence_progress.is_some() {
                    notice.warn("an image sequence is being written: wait, or cancel it");
                    return;
                }
                let _ = std::fs::create_dir_all(&directory);
                self.sequence = Some(SequenceAsk {
                    directory: next_free_folder(&directory),
                    fps: export.fps,
                    size_px: [
                        export.size_px[0].clamp(MIN_SCREENSHOT_PX, MAX_SCREENSHOT_PX[0]),
                        export.size_px[1].clamp(MIN_SCREENSHOT_PX, MAX_SCREENSHOT_PX[1]),
                    ],
                    caption: export.caption,
                });
                return;
            }
            ExportAction::TrajectoriesCsv => {
                ("spinlab-trajectories", "csv", trajectories_csv(seen))
            }
            ExportAction::ComparisonJson => (
                "spinlab-comparison",
                "json",
                super::compare_table::table(seen).to_json(),
            ),
            ExportAction::ComparisonCsv => (
                "spinlab-comparison",
                "csv",
                super::compare_table::table(seen).to_csv(),
            ),
        };
        let _ = std::fs::create_dir_all(&directory);
        let path = next_free_path(&directory, stem, extension);
        notice.report(saved(&path, save_text(&path, &text)));
    }
}

/// The visible serves' trajectories as CSV (the `spinlab trajectory` columns after a `serve`
/// column).
pub fn trajectories_csv(seen: Seen<'_>) -> String {
    let serves: Vec<(&str, &crate::physics::Trajectory)> = seen
        .trajectories()
        .into_iter()
        .map(|(i, t)| (seen.state.serves[i].name.as_str(), t))
        .collect();
    serves_csv(&serves, seen.state.export.every_ms)
}

fn export_ui(ui: &mut Ui, export: &mut ExportSettings) -> Option<ExportAction> {
    let mut action = None;
    ui.label(RichText::new("Screenshot (S)").strong());
    let note_id = ui.scope_id().with("screenshot size note");
    ui.horizontal(|ui| {
        ui.label("Size");
        let [width, height] = &mut export.size_px;
        let widths = MIN_SCREENSHOT_PX..=MAX_SCREENSHOT_PX[0];
        count_box(ui, "the width", width, widths, "px", note_id);
        ui.label("×");
        let heights = MIN_SCREENSHOT_PX..=MAX_SCREENSHOT_PX[1];
        count_box(ui, "the height", height, heights, "px", note_id);
    });
    show_note(ui, note_id);
    ui.horizontal(|ui| {
        for size in [[1280, 720], [1920, 1080], [2560, 1440], [3840, 2160]] {
            if ui
                .selectable_label(export.size_px == size, format!("{}×{}", size[0], size[1]))
                .clicked()
            {
                export.size_px = size;
            }
        }
    });
    ui.checkbox(&mut export.with_panels, "With the window's panels");
    ui.horizontal(|ui| {
        ui.label("Folder");
        ui.add(egui::TextEdit::singleline(&mut export.directory).desired_width(260.0));
        if ui
            .button("Choose…")
            .on_hover_text("Pick the folder in a dialog")
            .clicked()
        {
            action = Some(ExportAction::ChooseFolder);
        }
    });
    if ui.button("Save screenshot").clicked() {
        action = Some(ExportAction::Screenshot);
    }
    ui.separator();
    ui.label(RichText::new("Replay as an image sequence").strong());
    let fps_note = ui.scope_id().with("fps note");
    ui.horizontal(|ui| {
        let fps = crate::snapshot::FPS_RANGE;
        count_box(
            ui,
            "frames per second",
            &mut export.fps,
            fps,
            "fps",
            fps_note,
        );
        ui.checkbox(&mut export.caption, "caption (time, speed, height)");
    });
    show_note(ui, fps_note);
    if ui
        .button("Write image sequence")
        .on_hover_text(
            "The replay from contact to the end, in the window's view and at the screenshot \
             size, into a new folder spinlab-frames-NNN in the folder above",
        )
        .clicked()
    {
        action = Some(ExportAction::ImageSequence);
    }
    ui.separator();
    ui.label(RichText::new("Data (visible serves)").strong());
    ui.horizontal(|ui| {
        let buttons = [
            ("Trajectories CSV", ExportAction::TrajectoriesCsv),
            ("Comparison JSON", ExportAction::ComparisonJson),
            ("Comparison CSV", ExportAction::ComparisonCsv),
        ];
        for (label, pressed) in buttons {
            if ui.button(label).clicked() {
                action = Some(pressed);
            }
        }
    });
    action
}

fn saved(
    path: &Path,
    result: Result<(), crate::atomic_file::WriteError>,
) -> Result<String, String> {
    match result {
        Ok(()) => Ok(format!("saved {}", crate::user_folder::shown(path))),
        Err(e) => Err(e.to_string()),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_next_free_name_never_overwrites_even_past_9999() {
        // Issue 16: with -001 … -9999 taken, the old search fell back to `spinlab-shot.png`
        // and overwrote it every time.
        let dir = std::env::temp_dir().join(format!("spinlab-names-{}", std::process::id()));
        let _ = std::fs::remove_dir_all(&dir);
        std::fs::create_dir_all(&dir).unwrap();
        std::fs::write(dir.join("spinlab-shot.png"), "keep").unwrap();
        for n in 1..10_000u32 {
            std::fs::write(dir.join(format!("spinlab-shot-{n:03}.png")), "").unwrap();
        }
        let next = next_free_path(&dir, "spinlab-shot", "png");
        assert_eq!(next, dir.join("spinlab-shot-10000.png"));
        let reserved = [next.clone()];
        assert_eq!(
            next_free_path_except(&dir, "spinlab-shot", "png", &reserved),
            dir.join("spinlab-shot-10001.png")
        );
        std::fs::remove_dir_all(&dir).unwrap();
    }
}
