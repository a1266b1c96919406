//! Issue 20: units people read. With mph picked, every length the window shows is in feet
//! and inches (clearance, landing, margins, heights); margins past 10 cm are in metres; the
//! call names the line its margin is to and gives the service line's as well.

mod ui_support;

use egui_kittest::kittest::{NodeT, Queryable};
use spinlab::lengths::INCHES_PER_M;
use spinlab::physics::{self, CallLine, CallResult};
use spinlab::sim::SimThread;
use spinlab::ui::ServeEdit;
use ui_support::{painted_texts, paused, simulate, window_at_60_hz};

fn call_of(serve: &ServeEdit) -> physics::Trajectory {
    let named = serve.to_named();
    physics::simulate(&named.spec, &named.model).expect("the serve flies")
}

#[test]
fn the_call_names_its_line_and_the_service_lines_margin() {
    // flat lands at (−0.35, 17.60) m in the deuce box (x −4.115 to +0.025 m, y to 18.285 m):
    // the centre line is nearer (+404 mm, `spinlab simulate --preset flat`) than the service
    // line (0.685 m less the footprint's reach).
    let flat = call_of(&ServeEdit::default());
    let call = flat.call;
    assert_eq!(call.result, CallResult::In);
    assert_eq!(call.line, Some(CallLine::CentreLine));
    let margin = call.margin_mm.expect("a margin");
    assert!((margin - 404.0).abs() < 1.0, "{margin}");
    let deep = call.service_line_mm.expect("the service line's margin");
    assert!(deep > margin && (600.0..700.0).contains(&deep), "{deep}");
    // 260 km/h flies long: the margin is to the service line, and the same as its own.
    let long = ServeEdit {
        speed_mps: 260.0 / 3.6,
        ..ServeEdit::default()
    };
    let call = call_of(&long).call;
    assert_eq!(call.result, CallResult::Out);
    assert_eq!(call.line, Some(CallLine::ServiceLine));
    assert_eq!(call.service_line_mm, call.margin_mm);
    // Mirrored to the ad court the nearest line is still the centre line.
    let ad = call_of(&ServeEdit::default().other_court().other_hand()).call;
    assert_eq!(ad.line, Some(CallLine::CentreLine));
}

#[test]
fn with_mph_every_readout_length_is_in_feet_and_inches() {
    let mut sim = SimThread::spawn(|| {}).expect("the simulation thread");
    let mut harness = window_at_60_hz(paused());
    simulate(&mut harness, &mut sim);
    // After the bounce: the call is labelled over the court from the bounce on.
    harness.state_mut().state.playback.time_s = 1.2;
    harness.run_steps(2);
    // Metric first: margins past 10 cm in metres, the line named, the service line's too.
    // The readout's large margin and the comparison table's.
    assert_eq!(harness.get_all_by_label("+0.40 m").count(), 2);
    harness
        .get_by_label_contains("in, deuce box, +0.40 m inside the centre line; service line +0.");
    harness.get_by_label_contains("cm over the cord");
    harness.get_by_label("mph").click();
    harness.run_steps(3);
    let t = harness.state().trajectory(0).expect("a path").clone();
    let net = t
        .serve_net()
        .and_then(|n| n.clearance_m)
        .expect("over the net");
    let bounce = t.first_bounce().expect("a bounce").position_m;
    let peak = t.peak_after_bounce_m.expect("a peak");
    // 404 mm = 15.9 in: "+1 ft 4 in".
    assert_eq!(harness.get_all_by_label("+1 ft 4 in").count(), 2);
    harness.get_by_label_contains("in, deuce box, +1 ft 4 in inside the centre line");
    harness.get_by_label(&format!("{:.1} in over the cord", net * INCHES_PER_M));
    harness.get_by_label(&format!(
        "x {:+.2} ft, y {:.2} ft",
        bounce.x * INCHES_PER_M / 12.0,
        bounce.y * INCHES_PER_M / 12.0
    ));
    let inches = (peak * INCHES_PER_M).round() as i64;
    harness.get_by_label(&format!("{} ft {} in", inches / 12, inches % 12));
    // The comparison table's row too.
    harness.get_by_label(&format!("{:.1} in", net * INCHES_PER_M));
    // The plots' axes, the call label over the court and the side view's scale too.
    let painted = painted_texts(&harness);
    for text in [
        "height (ft)",
        "distance down the court (ft)",
        "IN +1 ft 4 in",
    ] {
        assert!(painted.iter().any(|t| t == text), "{text} in {painted:?}");
    }
    harness
        .state_mut()
        .apply(vec![spinlab::ui::Command::GoToView(
            spinlab::render::ViewName::Side,
        )]);
    harness.run_steps(60);
    let painted = painted_texts(&harness);
    let over = format!("{:.1} in over the net", net * INCHES_PER_M);
    assert!(painted.contains(&over), "{over} in {painted:?}");
    // Ticks every foot, labelled as far apart as they fit (here every third).
    assert!(painted.iter().any(|t| t == "3 ft"), "{painted:?}");
    // The contact's sliders read feet: 2.84 m is 9.32 ft.
    let contact = harness
        .get_by_role_and_label(egui::accesskit::Role::Slider, "Contact height")
        .accesskit_node()
        .numeric_value()
        .expect("a value");
    assert!(
        (contact - 2.84 * INCHES_PER_M / 12.0).abs() < 1e-9,
        "{contact}"
    );
    // No metric length is left in the readouts.
    assert!(harness
        .query_by_label_contains("cm over the cord")
        .is_none());
    assert!(harness.query_by_label("+0.40 m").is_none());
}
