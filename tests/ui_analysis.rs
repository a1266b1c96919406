//! The service-window panel and click-to-aim in the window's UI, driven headless with
//! egui_kittest against the real analysis thread (the app's own wiring: requests out of the
//! UI, results back in).

use std::time::Duration;

use egui_kittest::kittest::Queryable;
use egui_kittest::Harness;
use glam::DVec2;

use spinlab::physics;
use spinlab::sim::analysis::AnalysisThread;
use spinlab::ui::window_panel::{landing_cloud, AnalysisRequest};
use spinlab::ui::{SpinLabUi, UiState};

mod ui_support;
use ui_support::{paused, window_harness};

fn harness(state: UiState) -> Harness<'static, SpinLabUi> {
    window_harness(state, [1280.0, 800.0])
}

/// What the app does between frames: forward the UI's requests, hand back the answers. The
/// test waits for each (the window never does).
fn pump(harness: &mut Harness<'static, SpinLabUi>, thread: &mut AnalysisThread) -> usize {
    let requests = std::mem::take(&mut harness.state_mut().analysis.outgoing);
    let count = requests.len();
    for request in requests {
        let generation = match request {
            AnalysisRequest::Window { serve, grid } => thread.request_window(serve, grid),
            AnalysisRequest::Aim { serve, target_m } => thread.request_aim(serve, target_m),
        };
        let result = thread
            .wait_for(generation, Duration::from_secs(60))
            .expect("an analysis result within 60 s");
        harness.state_mut().set_analysis(result);
    }
    harness.run_steps(2);
    count
}

#[test]
fn the_panel_shows_the_selected_serves_window_and_follows_its_edits() {
    let mut state = paused();
    state.window_panel.open = true;
    state.window_panel.grid = 51;
    let mut harness = harness(state);
    let mut thread = AnalysisThread::spawn(|| {}).unwrap();
    harness.run_steps(2);
    assert_eq!(pump(&mut harness, &mut thread), 1, "one map asked for");
    let (window, _, stale) = harness.state().service_window().expect("a map");
    assert!(!stale);
    assert_eq!(window.map.grid.n, 51);
    let area = window.map.area_deg2();
    assert!(area > 1.0, "{area}");
    // The panel prints the same area as the map has.
    harness.get_by_label_contains(&format!("window {area:.2} deg²"));
    // Nothing changed: no new request.
    assert_eq!(pump(&mut harness, &mut thread), 0);
    // A faster serve: a new map is asked for, and it is smaller (Brody).
    harness.state_mut().state.serves[0].speed_mps += 15.0;
    harness.run_steps(2);
    assert_eq!(pump(&mut harness, &mut thread), 1);
    let faster = harness.state().service_window().unwrap().0.map.area_deg2();
    assert!(faster < area, "{faster} vs {area}");
    // The landing cloud drawn on the court: at most the cap, coloured like the heatmap.
    let (window, _, _) = harness.state().service_window().unwrap();
    let dots = landing_cloud(window, 6000);
    assert!(!dots.is_empty() && dots.len() <= 51 * 51);
    assert!(
        dots.iter().any(|d| d.colour_srgb == 0x009E73),
        "some dots are in"
    );
}

#[test]
fn aiming_at_a_court_point_moves_the_serve_there_and_undo_takes_it_back() {
    let state = paused();
    let mut harness = harness(state);
    let mut thread = AnalysisThread::spawn(|| {}).unwrap();
    harness.run_steps(2);
    let before = harness.state().state.serves[0].clone();
    let target = DVec2::new(-3.5, 17.2);
    harness.state_mut().aim_selected_at(target);
    assert_eq!(pump(&mut harness, &mut thread), 1);
    let app = harness.state();
    let serve = &app.state.named_serves()[0];
    let landing = physics::simulate(&serve.spec, &serve.model)
        .unwrap()
        .bounces[0]
        .position_m
        .truncate();
    assert!((landing - target).length() < 1e-3, "lands at {landing}");
    assert!(app.notice.text().unwrap_or("").starts_with("aimed"));
    assert!(harness.state_mut().undo_last());
    assert_eq!(harness.state().state.serves[0], before);

    // A point no launch reaches gets a message and leaves the serve alone.
    harness.state_mut().aim_selected_at(DVec2::new(-1.0, 12.2));
    pump(&mut harness, &mut thread);
    let app = harness.state();
    assert_eq!(app.state.serves[0], before);
    assert!(
        app.notice.text().unwrap_or("").contains("no launch lands"),
        "{:?}",
        app.notice
    );
}

#[test]
fn the_maps_hover_read_out_is_a_line_of_the_docked_panel_never_cut() {
    // Issue 20: the read-out was a tooltip, cut off at the window's edge.
    let mut state = paused();
    state.window_panel.open = true;
    state.window_panel.grid = 51;
    let mut harness = harness(state);
    let mut thread = AnalysisThread::spawn(|| {}).unwrap();
    harness.run_steps(2);
    pump(&mut harness, &mut thread);
    let map = harness.get_by_label_contains("hover over the map").rect();
    // Hover the map's centre (the map is the image above the read-out's line).
    let at = egui::pos2(map.center().x, map.top() - 60.0);
    harness.hover_at(at);
    harness.run_steps(2);
    // "elevation −6.12°, azimuth −2.50°: in at (−1.20, 17.10) m, margin +640 mm".
    let read_out = harness.get_by_label_contains("°: ").rect();
    let panel_right = 1280.0 - harness.state().state.layout.readouts_width;
    let panel_left = panel_right - harness.state().state.layout.window_panel_width;
    assert!(
        read_out.left() >= panel_left - 1.0 && read_out.right() <= panel_right + 1.0,
        "read-out {read_out:?} beyond the panel's {panel_left}..{panel_right}"
    );
    assert!(harness
        .query_by_label_contains("hover over the map")
        .is_none());
}
