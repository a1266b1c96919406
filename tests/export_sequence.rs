//! Issue 20: the replay exported from the window as an image sequence, with a caption (time,
//! speed, height) drawn into each frame and its progress shown while it writes. The UI asks
//! from the Export window; the frame writer runs on a thread of its own (here driven as the
//! window drives it). Runs on whatever adapter wgpu finds (CI: lavapipe).

mod common;
mod ui_support;

use std::time::{Duration, Instant};

use common::*;
use egui_kittest::kittest::Queryable;
use spinlab::render::ViewName;
use spinlab::serve_set::ColouredServe;
use spinlab::snapshot::sequence_job::{SequenceJob, SequenceRequest};
use spinlab::snapshot::{SnapshotOptions, ViewChoice, FRAMES_MANIFEST};
use ui_support::{paused, window_at_60_hz};

fn flat() -> Vec<ColouredServe> {
    serves(&["flat"])
        .into_iter()
        .map(|serve| ColouredServe {
            serve,
            colour_srgb: 0xE69F00,
            tracked: None,
        })
        .collect()
}

fn wait(job: &SequenceJob) -> Result<usize, String> {
    let start = Instant::now();
    loop {
        if let Some(outcome) = job.finished() {
            return outcome;
        }
        assert!(
            start.elapsed() < Duration::from_secs(120),
            "the writer finishes"
        );
        std::thread::sleep(Duration::from_millis(20));
    }
}

#[test]
fn the_export_window_asks_for_a_sequence_in_a_new_folder() {
    let dir = tempfile::tempdir().expect("a folder");
    let mut harness = window_at_60_hz(paused());
    harness.state_mut().state.export.directory = dir.path().display().to_string();
    harness.state_mut().export.open = true;
    harness.run_steps(3);
    harness.get_by_label("Write image sequence").click();
    harness.run_steps(2);
    let ask = harness
        .state()
        .export
        .sequence
        .clone()
        .expect("a sequence asked for");
    assert_eq!(ask.directory, dir.path().join("spinlab-frames-001"));
    assert_eq!((ask.fps, ask.caption), (30, true));
    assert_eq!(ask.size_px, [1920, 1080]);
    // While the app writes it, the window shows how far it is and offers Cancel.
    harness.state_mut().export.sequence_progress = Some((ask.directory.clone(), 7, 36));
    harness.run_steps(2);
    harness.get_by_label_contains("frame 7 of 36");
    harness.get_by_label("Cancel").click();
    harness.run_steps(2);
    assert!(harness.state().export.cancel_sequence);
}

#[test]
fn the_writer_writes_every_frame_and_a_cancel_leaves_nothing() {
    let dir = tempfile::tempdir().expect("a folder");
    let options = SnapshotOptions {
        size_px: [160, 90],
        view: ViewChoice::Named(ViewName::Broadcast),
        caption: true,
        ..Default::default()
    };
    let frames = dir.path().join("frames");
    let job = SequenceJob::start(
        SequenceRequest {
            serves: flat(),
            options,
            directory: frames.clone(),
            fps: 10,
        },
        || {},
    );
    let count = wait(&job).expect("the sequence is written");
    // flat's path ends at its second bounce's rest time: frames at 10 fps from 0 to the end,
    // both ends included, as `spinlab snapshot --frames DIR --fps 10` writes them.
    let end_s = spinlab::physics::simulate(&flat()[0].serve.spec, &flat()[0].serve.model)
        .expect("flat flies")
        .samples
        .last()
        .expect("samples")
        .t_s;
    assert_eq!(count, (end_s * 10.0).ceil() as usize + 1);
    assert_eq!(job.progress(), (count, count));
    let pngs = std::fs::read_dir(&frames)
        .expect("the folder")
        .filter(|e| {
            e.as_ref()
                .is_ok_and(|e| e.path().extension().is_some_and(|x| x == "png"))
        })
        .count();
    assert_eq!(pngs, count);
    assert!(frames.join(FRAMES_MANIFEST).is_file());

    // Cancelled at once: interrupted, and no folder is left behind.
    let cancelled = dir.path().join("cancelled");
    let job = SequenceJob::start(
        SequenceRequest {
            serves: flat(),
            options,
            directory: cancelled.clone(),
            fps: 60,
        },
        || {},
    );
    job.cancel();
    let outcome = wait(&job);
    assert!(
        outcome.as_ref().is_err_and(|e| e.contains("interrupted")),
        "{outcome:?}"
    );
    assert!(!cancelled.exists());
}

#[test]
fn the_caption_is_drawn_along_the_foot_of_the_frame() {
    let mut snapshotter = snapshotter();
    let options = SnapshotOptions {
        size_px: [640, 360],
        view: ViewChoice::Named(ViewName::Broadcast),
        time_s: Some(0.3),
        ..Default::default()
    };
    let (plain, simulated) = picture(&mut snapshotter, &serves(&["kick"]), &options);
    let (captioned, _) = picture(
        &mut snapshotter,
        &serves(&["kick"]),
        &SnapshotOptions {
            caption: true,
            ..options
        },
    );
    // The text the caption carries: kick at 0.3 s.
    let text =
        spinlab::snapshot::caption_text(&simulated[0].trajectory, 0.3, spinlab::ui::SpeedUnit::Kmh);
    assert!(
        text.starts_with("t 0.300 s  ·  ") && text.contains(" km/h  ·  height "),
        "{text}"
    );
    // The band darkens the bottom rows (the court's white baseline and blue run there);
    // the top half is untouched.
    let luma = |p: &spinlab::snapshot::Picture, rows: std::ops::Range<u32>| -> f64 {
        let mut sum = 0.0;
        let mut n = 0.0;
        for y in rows {
            for x in 0..p.size_px[0] {
                let i = ((y * p.size_px[0] + x) * 4) as usize;
                sum += f64::from(p.rgba[i]) + f64::from(p.rgba[i + 1]) + f64::from(p.rgba[i + 2]);
                n += 3.0;
            }
        }
        sum / n
    };
    let foot = 350..360;
    assert!(
        luma(&captioned, foot.clone()) < 0.8 * luma(&plain, foot.clone()),
        "foot {} with the caption, {} without",
        luma(&captioned, foot.clone()),
        luma(&plain, foot)
    );
    assert_eq!(luma(&captioned, 0..180), luma(&plain, 0..180));
}
