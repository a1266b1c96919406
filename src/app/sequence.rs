//! The Export window's image sequence: the window's ask turned into a request for the frame
//! writer (the visible serves, the window's view, units and figures), its progress shown in
//! the Export window each frame, Cancel passed on, and the outcome in the notice.

use super::*;
use crate::snapshot::sequence_job::{SequenceJob, SequenceRequest};
use crate::snapshot::{SnapshotOptions, ViewChoice};

impl Running {
    /// Starts the sequence the Export window asked for, or shows the one being written.
    pub(super) fn follow_sequence(&mut self) {
        if let Some(ask) = self.ui.export.sequence.take() {
            let state = &self.ui.state;
            let serves = state
                .visible()
                .into_iter()
                .map(|i| {
                    let serve = &state.serves[i];
                    crate::serve_set::ColouredServe {
                        serve: serve.to_named(),
                        colour_srgb: serve.colour_srgb,
                        tracked: serve.tracked.clone(),
                    }
                })
                .collect();
            let view = match self.ui.shown.rig.view {
                Some(view) => ViewChoice::Named(view),
                None => ViewChoice::Camera(self.ui.shown.rig.camera()),
            };
            let options = SnapshotOptions {
                size_px: ask.size_px,
                view,
                layout: state.compare.layout,
                legend: true,
                speed_unit: state.units,
                players: state.players,
                caption: ask.caption,
                ..SnapshotOptions::default()
            };
            let proxy = self.proxy.clone();
            self.ui.notice.say(format!(
                "writing the replay at {} fps to {}…",
                ask.fps,
                crate::user_folder::shown(&ask.directory)
            ));
            self.sequence = Some(SequenceJob::start(
                SequenceRequest {
                    serves,
                    options,
                    directory: ask.directory,
                    fps: ask.fps,
                },
                move || {
                    let _ = proxy.send_event(UserEvent::ScreenshotDone);
                },
            ));
        }
        let Some(job) = &self.sequence else {
            self.ui.export.sequence_progress = None;
            return;
        };
        if std::mem::take(&mut self.ui.export.cancel_sequence) {
            job.cancel();
        }
        let (done, total) = job.progress();
        self.ui.export.sequence_progress = Some((job.directory().to_path_buf(), done, total));
        if let Some(outcome) = job.finished() {
            let where_to = crate::user_folder::shown(job.directory());
            self.ui.notice.report(
                outcome
                    .map(|count| format!("wrote {count} frames to {where_to}"))
                    .map_err(|e| format!("image sequence not written: {e}")),
            );
            self.sequence = None;
            self.ui.export.sequence_progress = None;
        }
    }
}
