//! The labels the 3D view paints (call labels, the spin axis), read from the shapes egui
//! painted: every serve of an overlay gets its call label, and no label stands where its
//! ball or bounce is not.

use spinlab::sim::SimThread;
use spinlab::ui::ServeEdit;

mod ui_support;
use ui_support::{painted_texts, paused, simulate, window_harness};

#[test]
fn in_the_overlay_every_serve_gets_its_call_label() {
    let mut state = paused();
    state.serves = ["flat", "kick", "slice"]
        .iter()
        .map(|name| ServeEdit::from_preset(name).expect("shipped preset"))
        .collect();
    let mut harness = window_harness(state, [1280.0, 800.0]);
    let mut sim = SimThread::spawn(|| {}).unwrap();
    harness.run_steps(2);
    simulate(&mut harness, &mut sim);
    // After every first bounce (the calls are labelled from the bounce on).
    harness.state_mut().state.playback.time_s = 1.2;
    harness.run_steps(2);
    let labels: Vec<String> = painted_texts(&harness)
        .into_iter()
        .filter(|t| t.starts_with("IN ") || t.starts_with("OUT"))
        .collect();
    // One over the court for each serve (the readouts' own call line is not an "IN +0.40 m"
    // box; it is counted apart below). Margins past 10 cm are in metres (issue 20).
    let boxes = labels
        .iter()
        .filter(|t| t.ends_with(" mm") || t.ends_with(" m"))
        .count();
    assert!(
        boxes >= 3,
        "call labels: {labels:?} of {:?}",
        painted_texts(&harness)
    );
}

#[test]
fn a_ball_that_has_left_the_view_has_no_spin_axis_label() {
    // From the broadcast view the ball at 0.1 s is in the picture and its axis is labelled;
    // from a camera turned away from the court there is neither the ball nor a label (it
    // used to be pulled into a corner of the view).
    let spin_labels = |away: bool| {
        let mut state = paused();
        state.playback.time_s = 0.1;
        if away {
            state.view = None;
            state.camera.yaw_rad = std::f32::consts::PI;
            state.camera.pitch_rad = 5f32.to_radians();
            state.camera.distance_m = 4.0;
            state.camera.target_m = [0.0, -8.0, 1.0];
        }
        let mut harness = window_harness(state, [1280.0, 800.0]);
        let mut sim = SimThread::spawn(|| {}).unwrap();
        harness.run_steps(2);
        simulate(&mut harness, &mut sim);
        let texts = painted_texts(&harness);
        let count = texts.iter().filter(|t| t.starts_with("spin axis")).count();
        (count, texts)
    };
    let (facing, texts) = spin_labels(false);
    assert_eq!(facing, 1, "{texts:?}");
    let (away, texts) = spin_labels(true);
    assert_eq!(away, 0, "{texts:?}");
}
