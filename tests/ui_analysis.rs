//! The analysis panel (service window, sweep, consistency) and click-to-aim in the window's
//! UI, driven headless with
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
            AnalysisRequest::Sweep(request) => thread.request_sweep(*request),
            AnalysisRequest::Scatter(request) => thread.request_scatter(request),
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

/// Issue 21: the Sweep tab sweeps two inputs of the selected serve live: its cells are the
/// serve with those two values (flown with the panel's faster model), the hover reads a cell,
/// a click sets both inputs on the serve in one undoable edit, and an edit asks again.
#[test]
fn the_sweep_tab_follows_the_serve_and_a_click_sets_both_inputs() {
    use spinlab::analysis::window::sweep_model;
    use spinlab::ui::window_panel::AnalysisTab;
    let mut state = paused();
    state.window_panel.open = true;
    state.window_panel.tab = AnalysisTab::Sweep;
    state.window_panel.sweep.steps = 51;
    let mut harness = harness(state);
    let mut thread = AnalysisThread::spawn(|| {}).unwrap();
    harness.run_steps(2);
    assert_eq!(pump(&mut harness, &mut thread), 1, "one sweep asked for");
    let result = harness.state().shown.sweep.clone().expect("a sweep");
    let sweep = result.sweep.as_ref().expect("the flat serve sweeps");
    assert_eq!(
        (sweep.x.key.as_str(), sweep.y.key.as_str()),
        ("speed_kmh", "topspin_rpm")
    );
    assert_eq!(sweep.values.len(), 51 * 51);
    // A cell is the serve with those two values, simulated alone with the panel's model, to
    // 1 µm (the cell sets speed in km/h through a serve file's key, the editor in m/s).
    let (row, column) = (17, 33);
    let mut edit = harness.state().state.serves[0].clone();
    edit.speed_mps = sweep.x.value(column) / 3.6;
    edit.topspin_rpm = sweep.y.value(row);
    let named = edit.to_named();
    let options = physics::SimOptions {
        stop_at_bounce: 1,
        record_steps: false,
        ..physics::SimOptions::default()
    };
    let alone = physics::simulate_with(&named.spec, &sweep_model(&named.model), &options).unwrap();
    let want = alone.serve_net().and_then(|n| n.clearance_m).unwrap();
    let got = sweep.values[row * 51 + column].unwrap();
    assert!((got - want).abs() < 1e-6, "cell {got} vs alone {want}");
    // Nothing changed: nothing asked.
    assert_eq!(pump(&mut harness, &mut thread), 0);
    // Hover the map: the read-out names the cell; click it: both inputs set.
    let read_out = harness
        .get_by_label_contains("hover over the map to read a cell")
        .rect();
    let at = egui::pos2(read_out.center().x, read_out.top() - 80.0);
    harness.hover_at(at);
    harness.run_steps(2);
    harness.get_by_label_contains("net_clearance_m ");
    let before = harness.state().state.serves[0].clone();
    ui_support::press(&mut harness, at, true);
    ui_support::press(&mut harness, at, false);
    harness.run_steps(3);
    let after = harness.state().state.serves[0].clone();
    assert!(
        (after.speed_mps - before.speed_mps).abs() > 1e-9
            && (after.topspin_rpm - before.topspin_rpm).abs() > 1e-9,
        "a click sets both: {} → {} m/s, {} → {} rpm",
        before.speed_mps,
        after.speed_mps,
        before.topspin_rpm,
        after.topspin_rpm
    );
    // The values set are a cell's own (on the grid).
    let on_grid = |v: f64, lo: f64, hi: f64| {
        let f = (v - lo) / (hi - lo) * 50.0;
        (f - f.round()).abs() < 1e-6
    };
    assert!(
        on_grid(after.speed_mps * 3.6, 150.0, 230.0),
        "{}",
        after.speed_mps * 3.6
    );
    assert!(
        on_grid(after.topspin_rpm, 0.0, 4000.0),
        "{}",
        after.topspin_rpm
    );
    // The edit asks for a new sweep; undo takes both back at once.
    assert_eq!(pump(&mut harness, &mut thread), 1);
    harness
        .state_mut()
        .apply(vec![spinlab::ui::command::Command::Undo]);
    harness.run_steps(2);
    let undone = &harness.state().state.serves[0];
    assert_eq!(
        (undone.speed_mps, undone.topspin_rpm),
        (before.speed_mps, before.topspin_rpm)
    );
}

/// Issue 21: the Consistency tab samples launches around the selected serve live: the
/// in-share shown is the scatter's (the same as `spinlab scatter` with those spreads and
/// seed), its cloud is drawn on the court, and a wider spread lowers the share.
#[test]
fn the_consistency_tab_shows_the_in_share_and_draws_the_cloud() {
    use spinlab::analysis::scatter::scatter;
    use spinlab::ui::window_panel::AnalysisTab;
    let mut state = paused();
    state.window_panel.open = true;
    state.window_panel.tab = AnalysisTab::Consistency;
    let mut harness = harness(state);
    let mut thread = AnalysisThread::spawn(|| {}).unwrap();
    harness.run_steps(2);
    assert_eq!(pump(&mut harness, &mut thread), 1, "one scatter asked for");
    let result = harness.state().shown.scatter.clone().expect("a scatter");
    let shown = result.scatter.as_ref().unwrap();
    let panel = harness.state().state.window_panel.consistency.clone();
    let named = harness.state().state.serves[0].to_named();
    let direct = scatter(
        &named.spec,
        &named.model,
        &panel.spread(),
        panel.samples,
        panel.seed,
        1,
    )
    .unwrap();
    assert_eq!(
        shown.counts, direct.counts,
        "the same samples, the same landings"
    );
    harness.get_by_label_contains(&format!(
        "in {:.1} % (95 % interval",
        100.0 * shown.in_share
    ));
    // The cloud on the court: one dot per sample that landed, coloured by outcome.
    let cloud = spinlab::ui::consistency_panel::scatter_cloud(shown, 6000);
    let landed = shown.points.iter().filter(|(l, _)| l.is_some()).count();
    assert_eq!(cloud.len(), landed.min(6000));
    assert!(cloud.iter().any(|d| d.colour_srgb == 0x009E73), "some in");
    // A sloppier toss: more misses.
    harness
        .state_mut()
        .state
        .window_panel
        .consistency
        .sigma_elevation_deg = 1.5;
    harness.run_steps(2);
    assert_eq!(pump(&mut harness, &mut thread), 1);
    let wider = harness.state().shown.scatter.clone().unwrap();
    let wider = wider.scatter.as_ref().unwrap();
    assert!(
        wider.in_share < shown.in_share,
        "{} vs {}",
        wider.in_share,
        shown.in_share
    );
}

/// Bad input in the Sweep tab: an axis whose "from" is not below its "to", or the same input on
/// both axes, is named in the panel with what is accepted, and nothing is asked of the thread.
#[test]
fn a_bad_sweep_axis_is_named_and_not_flown() {
    use spinlab::ui::window_panel::AnalysisTab;
    let mut state = paused();
    state.window_panel.open = true;
    state.window_panel.tab = AnalysisTab::Sweep;
    state.window_panel.sweep.x.lo = 300.0;
    let mut harness = harness(state);
    let mut thread = AnalysisThread::spawn(|| {}).unwrap();
    harness.run_steps(2);
    assert_eq!(pump(&mut harness, &mut thread), 0, "nothing flown");
    harness.get_by_label_contains("x speed_kmh: 'from' must be below 'to' (got 300 to 230)");
    let sweep = &mut harness.state_mut().state.window_panel.sweep;
    sweep.x.lo = 150.0;
    sweep.y.key = "speed_kmh".into();
    harness.run_steps(2);
    assert_eq!(pump(&mut harness, &mut thread), 0, "nothing flown");
    harness.get_by_label_contains("x and y both vary speed_kmh: pick two inputs");
}
