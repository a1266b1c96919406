//! A tracked match in the window, driven headless with egui_kittest: Load takes the CourtVision
//! sample (tests/data/hawkeye/atp_australian_open_2020MS101_pbp_first60.csv, the first 60
//! rows of a real AO 2020 match file), the filter chooses second serves in the list and on
//! the placement chart, and a click on a dot selects that serve for replay.

use std::time::{Duration, Instant};

use egui_kittest::kittest::Queryable;
use egui_kittest::Harness;

use spinlab::ui::placement_panel::{dot_position, placed};
use spinlab::ui::SpinLabUi;

mod ui_support;
use ui_support::{paused, window_harness};

const MATCH: &str = concat!(
    env!("CARGO_MANIFEST_DIR"),
    "/tests/data/hawkeye/atp_australian_open_2020MS101_pbp_first60.csv"
);

/// The window with the sample loaded through Load (fitted on the load thread).
fn loaded() -> Harness<'static, SpinLabUi> {
    let mut harness = window_harness(paused(), [1280.0, 800.0]);
    harness.run_steps(2);
    harness.state_mut().start_load(MATCH.into());
    let started = Instant::now();
    while harness.state().loading.is_some() {
        assert!(
            started.elapsed() < Duration::from_secs(20),
            "the import did not finish"
        );
        std::thread::sleep(Duration::from_millis(20));
        harness.run_steps(1);
    }
    harness
}

#[test]
fn a_match_file_loads_as_its_fitted_serves_with_their_points() {
    let harness = loaded();
    let app = harness.state();
    // As `spinlab import courtvision` writes it (tests/import.rs): 43 chosen, at least 38 fit.
    assert!(app.state.serves.len() >= 38, "{}", app.state.serves.len());
    assert!(app.state.serves.iter().all(|s| s.tracked.is_some()));
    let notice = app.notice.text().unwrap_or_default();
    assert!(notice.starts_with("loaded "), "{notice}");
    assert!(notice.contains("not imported"), "{notice}");
    // Only the first is shown at first; every serve is on the placement chart.
    assert_eq!(app.state.visible(), vec![0]);
    assert_eq!(placed(&app.state, None).len(), app.state.serves.len());
}

#[test]
fn filtering_by_serve_number_and_clicking_a_dot_selects_that_serve_for_replay() {
    let mut harness = loaded();
    harness.state_mut().state.placement.open = true;
    harness.run_steps(2);
    // The list's filter row and the panel's share one filter: its first "2nd" is the list's.
    harness.get_all_by_label("2nd").next().unwrap().click();
    harness.run_steps(2);
    let app = harness.state();
    assert_eq!(app.state.filter.serve_number, Some(2));
    let seconds = placed(&app.state, None);
    // Every second serve of the list, and only those (the file has 15 with a net crossing and
    // a bounce; those the fit found are in the list).
    let in_list = app
        .state
        .serves
        .iter()
        .filter(|s| s.tracked.as_ref().unwrap().serve_number == Some(2))
        .count();
    assert_eq!(seconds.len(), in_list);
    assert!(
        seconds.len() >= 10,
        "{} second serves placed",
        seconds.len()
    );
    for p in &seconds {
        let tracked = app.state.serves[p.index].tracked.as_ref().unwrap();
        assert_eq!(tracked.serve_number, Some(2));
    }
    // A second serve that is neither selected nor shown: click its dot.
    let target = seconds
        .iter()
        .rev()
        .find(|p| p.index != app.state.selected && !app.state.serves[p.index].visible)
        .expect("a hidden second serve")
        .clone();
    // At its dot's centre: the nearest dot to the pointer is the one clicked.
    let rect = harness.get_by_label("placement chart").rect();
    let at = dot_position(rect, target.bounce_m);
    harness.hover_at(at);
    harness.run_steps(1);
    harness.drag_at(at);
    harness.run_steps(1);
    harness.drop_at(at);
    harness.run_steps(2);
    let app = harness.state();
    assert_eq!(app.state.selected, target.index, "the clicked dot's serve");
    assert!(app.state.serves[target.index].visible, "shown for replay");
}
