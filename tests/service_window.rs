//! The aim solver and the service window (issue: serve analysis).
//!
//! Tolerances: a solved aim must land within 1 mm of its target (the requirement;
//! the solver works to 0.1 mm); the sweep's 10 ms step must put every landing within 1 mm of
//! the dt = 1 ms result and give every cell the same call.

use glam::{DVec2, DVec3};
use spinlab::analysis::aim::{solve_aim, Unreachable};
use spinlab::analysis::watch::Unwatched;
use spinlab::analysis::window::{
    compute_map, compute_map_adaptive, service_window, sweep_model, Outcome, SWEEP_DT_S,
};
use spinlab::physics::units::{kmh_to_mps, rpm_to_rad_s};
use spinlab::physics::{simulate, CallResult, Launch, LaunchAngles, Model, ServeSpec};
use spinlab::serve_file::presets;

const VALIDATED_PRESETS: [&str; 5] = ["flat", "slice", "kick", "topspin", "second-serve"];

/// Targets in the deuce box, 15 cm inside its lines: on the T, out wide, at the body.
const TARGETS: [(&str, [f64; 2]); 3] = [
    ("T", [-0.15, 18.1]),
    ("wide", [-3.95, 18.0]),
    ("body", [-2.0, 17.4]),
];

#[test]
fn solve_then_simulate_lands_within_a_millimetre() {
    for preset in VALIDATED_PRESETS {
        let serve = presets::serve(preset).unwrap();
        let angles = serve.spec.launch.angles();
        for (name, target) in TARGETS {
            let target = DVec2::from(target);
            let solution =
                solve_aim(serve.spec.position_m, angles, &serve.model, target, 1e-4).unwrap();
            assert_eq!(solution.unreachable, None, "{preset} at the {name}");
            // Fly the solved launch the ordinary way, to the second bounce with every step.
            let spec = ServeSpec {
                position_m: serve.spec.position_m,
                launch: Launch::Angles(LaunchAngles {
                    elevation_rad: solution.aim.elevation_deg.to_radians(),
                    azimuth_rad: solution.aim.azimuth_deg.to_radians(),
                    ..angles
                }),
            };
            let t = simulate(&spec, &serve.model).unwrap();
            let landing = t.first_bounce().unwrap().position_m.truncate();
            let miss_m = (landing - target).length();
            assert!(miss_m < 1e-3, "{preset} at the {name}: {miss_m} m off");
            assert_eq!(t.call.result, CallResult::In, "{preset} at the {name}");
        }
    }
}

#[test]
fn unreachable_targets_are_reported_with_the_reason() {
    let flat = presets::serve("flat").unwrap();
    let angles = flat.spec.launch.angles();
    let position = flat.spec.position_m;
    // 190 km/h flat: the lowest path over the net lands near 16.2 m, so a ball cannot land
    // 40 cm behind the net.
    let s = solve_aim(position, angles, &flat.model, DVec2::new(-1.0, 12.3), 1e-4).unwrap();
    assert_eq!(s.unreachable, Some(Unreachable::NetInTheWay));
    assert!(
        s.aim.miss_m > 1.0 && s.aim.miss_m.is_finite(),
        "{:?}",
        s.aim.miss_m
    );
    // 30 km/h from 2.84 m carries about 8 m at most: the box is beyond reach.
    let slow = LaunchAngles {
        speed_mps: kmh_to_mps(30.0),
        ..angles
    };
    let s = solve_aim(position, slow, &flat.model, DVec2::new(-2.0, 16.0), 1e-4).unwrap();
    assert_eq!(s.unreachable, Some(Unreachable::BeyondReach));
    assert!(
        s.aim.landing_m.y < 12.0,
        "closest landing {:?}",
        s.aim.landing_m
    );
}

/// Where a launch of `angles` at (elevation, azimuth) first lands, if it does.
fn landing_of(
    position: DVec3,
    angles: LaunchAngles,
    model: &Model,
    el: f64,
    az: f64,
) -> Option<DVec2> {
    let spec = ServeSpec {
        position_m: position,
        launch: Launch::Angles(LaunchAngles {
            elevation_rad: el.to_radians(),
            azimuth_rad: az.to_radians(),
            ..angles
        }),
    };
    simulate(&spec, model)
        .ok()?
        .first_bounce()
        .map(|b| b.position_m.truncate())
}

#[test]
fn beyond_reach_the_closest_launch_is_the_closest_around_it_even_with_sidespin() {
    // 35 km/h with 3000 rpm of sidespin carries about 10 m and curves the ball: the longest
    // launch along the line to the target lands beside that line. The launch reported must be
    // the nearest of its neighbourhood: no launch 0.05–0.5° away in elevation or azimuth
    // lands more than 0.1 mm nearer (the searches stop at 1e-6°). Measured: 7.559 m, where the
    // longest launch along the line lands 7.645 m away.
    let flat = presets::serve("flat").unwrap();
    let position = flat.spec.position_m;
    let angles = LaunchAngles {
        speed_mps: kmh_to_mps(35.0),
        sidespin_rad_s: rpm_to_rad_s(3000.0),
        ..flat.spec.launch.angles()
    };
    let target = DVec2::new(-3.0, 18.0);
    let s = solve_aim(position, angles, &flat.model, target, 1e-4).unwrap();
    assert_eq!(s.unreachable, Some(Unreachable::BeyondReach));
    let (el, az) = (s.aim.elevation_deg, s.aim.azimuth_deg);
    for step in [0.05, 0.2, 0.5] {
        for (d_el, d_az) in [(step, 0.0), (-step, 0.0), (0.0, step), (0.0, -step)] {
            if let Some(l) = landing_of(position, angles, &flat.model, el + d_el, az + d_az) {
                let miss = (l - target).length();
                assert!(
                    miss > s.aim.miss_m - 1e-4,
                    "({d_el:+}°, {d_az:+}°) lands {miss:.4} m away, the reported {:.4} m",
                    s.aim.miss_m
                );
            }
        }
    }
    // And nearer than the longest launch along the straight line.
    let to_target = target - position.truncate();
    let straight_deg = to_target.x.atan2(to_target.y).to_degrees();
    assert!(
        (az - straight_deg).abs() > 1.0,
        "azimuth {az}° vs {straight_deg}°"
    );
}

fn window_area(speed_kmh: f64, topspin_rpm: f64) -> f64 {
    let spec = ServeSpec {
        position_m: DVec3::new(0.5, 0.3, 2.84),
        launch: Launch::Angles(LaunchAngles {
            speed_mps: kmh_to_mps(speed_kmh),
            elevation_rad: (-5.0f64).to_radians(),
            azimuth_rad: (-7.0f64).to_radians(),
            topspin_rad_s: rpm_to_rad_s(topspin_rpm),
            sidespin_rad_s: 0.0,
            gyro_rad_s: 0.0,
        }),
    };
    service_window(&spec, &Model::validated(), 101, 2)
        .unwrap()
        .map
        .area_deg2()
}

#[test]
fn a_slow_serve_that_cannot_reach_the_deep_corners_still_has_its_window() {
    // 50 km/h from 2.84 m cannot carry to the box's far corners (about 18.2 m), but it
    // reaches the front of the box: `solve` lands it on (-1.5, 14.5) m, and the map must show
    // in-launches there, topped by the longest launch (no lobs above it). It used to fall back
    // to a grid around the serve's own -6.5° aim, where every launch hits the net.
    let flat = presets::serve("flat").unwrap();
    let mut spec = flat.spec;
    let angles = spec.launch.angles();
    spec.launch = Launch::Angles(LaunchAngles {
        speed_mps: kmh_to_mps(50.0),
        ..angles
    });
    let window = service_window(&spec, &flat.model, 51, 2).unwrap();
    let front = solve_aim(
        spec.position_m,
        spec.launch.angles(),
        &flat.model,
        DVec2::new(-1.5, 14.5),
        1e-4,
    )
    .unwrap();
    assert_eq!(front.unreachable, None);
    let grid = window.map.grid;
    assert!(
        (grid.elevation.min_deg..=grid.elevation.max_deg).contains(&front.aim.elevation_deg),
        "the front of the box ({:.2}°) lies in the grid {:?}",
        front.aim.elevation_deg,
        grid.elevation
    );
    // Brody: slower, larger. 60 km/h reaches the deep corners; 50 km/h's window is larger.
    let at_60 = window_area(60.0, 0.0);
    assert!(
        window.map.area_deg2() > at_60,
        "{} deg² at 50 km/h, {at_60} at 60",
        window.map.area_deg2()
    );
    // No lobs: the grid stops near the longest launch (its range peaks near 40° here).
    assert!(grid.elevation.max_deg < 50.0, "{:?}", grid.elevation);
}

/// Brody (2003) and Cross & Lindsey: the faster the serve, the smaller the window; topspin
/// opens it. Each step here changes the area by more than 10 % (measured: 150 → 230 km/h
/// flat shrinks it from about 30 to 16 deg²; 0 → 3000 rpm at 160 km/h grows it from 24 to 41).
#[test]
fn the_window_shrinks_with_speed_and_grows_with_topspin() {
    let by_speed: Vec<f64> = [150.0, 190.0, 230.0]
        .iter()
        .map(|s| window_area(*s, 0.0))
        .collect();
    assert!(
        by_speed.windows(2).all(|w| w[1] < 0.9 * w[0]),
        "{by_speed:?}"
    );
    let by_topspin: Vec<f64> = [0.0, 1500.0, 3000.0]
        .iter()
        .map(|t| window_area(160.0, *t))
        .collect();
    assert!(
        by_topspin.windows(2).all(|w| w[1] > 1.1 * w[0]),
        "{by_topspin:?}"
    );
}

/// The fast sweep (10 ms RK4 with events located inside the step) against the reference
/// step (1 ms) on every cell of each preset's map: the same call, landings within 1 mm.
#[test]
fn the_fast_sweep_agrees_with_the_reference_step_on_every_cell() {
    assert_eq!(SWEEP_DT_S, 0.01);
    for (preset, n) in [
        ("flat", 201),
        ("slice", 101),
        ("kick", 101),
        ("topspin", 101),
        ("second-serve", 101),
    ] {
        let serve = presets::serve(preset).unwrap();
        let window = service_window(&serve.spec, &serve.model, n, 2).unwrap();
        let fast = &window.map;
        assert_eq!(window.sweep_dt_s, SWEEP_DT_S);
        assert_eq!(sweep_model(&serve.model).dt_s, SWEEP_DT_S);
        let reference = compute_map(
            serve.spec.position_m,
            serve.spec.launch.angles(),
            &serve.model,
            fast.grid,
            2,
        )
        .unwrap();
        let mut worst_m: f64 = 0.0;
        for (i, (a, b)) in fast.cells.iter().zip(&reference.cells).enumerate() {
            assert_eq!(a.outcome, b.outcome, "{preset} cell {i}: {a:?} vs {b:?}");
            match (a.landing_m, b.landing_m) {
                (Some(p), Some(q)) => worst_m = worst_m.max((p - q).length()),
                (None, None) => {}
                _ => panic!("{preset} cell {i}: {a:?} vs {b:?}"),
            }
        }
        assert!(
            worst_m < 1e-3,
            "{preset}: worst landing difference {worst_m} m"
        );
        eprintln!(
            "{preset}: worst landing difference {:.3e} m over {} cells",
            worst_m,
            n * n
        );
        // The map covers the window with a border of faults on every side.
        let counts = fast.counts();
        assert!(counts.iter().all(|c| *c > 0), "{preset}: {counts:?}");
    }
}

#[test]
fn the_flat_serve_window_has_the_expected_shape() {
    let flat = presets::serve("flat").unwrap();
    let w = service_window(&flat.spec, &flat.model, 201, 2).unwrap();
    assert_eq!(w.aim_outcome, Outcome::In);
    let margin = w.margin.unwrap();
    // Below the aim the ball goes into the net, above it long; either side, wide.
    assert_eq!(
        margin.faults,
        [Outcome::Net, Outcome::Long, Outcome::Wide, Outcome::Wide]
    );
    // Brody's point: a fast flat serve has about a degree of vertical room (here 1.1° down
    // to the net and 0.5° up to the service line, from an aim 0.5 m inside the line).
    let vertical = margin.elevation_down_deg + margin.elevation_up_deg;
    assert!((1.0..2.5).contains(&vertical), "{margin:?}");
    // The in-cells' elevations span the window's height; the area is their count times a cell.
    let (el, _) = w.map.extents().unwrap();
    assert!(el.span_deg() >= vertical, "{el:?} vs {vertical}");
    let cell = w.map.grid.cell_area_deg2();
    assert!((w.map.area_deg2() / cell - w.map.counts()[0] as f64).abs() < 1e-9);
}

#[test]
fn a_grid_too_small_for_a_map_is_refused_not_a_panic() {
    let flat = presets::serve("flat").unwrap();
    for n in [0, 1, 2] {
        let err = service_window(&flat.spec, &flat.model, n, 2).unwrap_err();
        assert!(err.to_string().starts_with("grid:"), "{err}");
    }
}

/// The adaptive map against the full one on `serve`'s own covering grid of `n`: every
/// outcome the same, and every cell it flew the same to the bit; returns the share flown.
fn adaptive_equals_full(name: &str, spec: &ServeSpec, model: &Model, n: usize) -> Option<f64> {
    let window = match service_window(spec, model, n, 2) {
        Ok(window) => window,
        Err(e) => {
            // The seed program's own test cases (its backspin lob) hit its NaN root: no full
            // map to compare with. Said, never silent.
            eprintln!("skipped {name}: the full map itself fails: {e}");
            return None;
        }
    };
    let full = &window.map;
    let fast = sweep_model(model);
    let adaptive = compute_map_adaptive(
        spec.position_m,
        spec.launch.angles(),
        &fast,
        full.grid,
        2,
        &Unwatched,
    )
    .expect("the adaptive map");
    let mut flown = 0;
    for (i, (a, f)) in adaptive.cells.iter().zip(&full.cells).enumerate() {
        assert_eq!(
            a.outcome,
            f.outcome,
            "{name} cell {i} (row {}, column {})",
            i / n,
            i % n
        );
        if a.landing_m.is_some() || a.margin_mm.is_some() {
            assert_eq!(a, f, "{name} cell {i}: a flown cell is the full map's");
            flown += 1;
        }
    }
    Some(flown as f64 / (n * n) as f64)
}

#[test]
fn the_adaptive_map_equals_the_full_map_cell_by_cell_on_every_preset() {
    let mut compared = 0;
    for name in presets::names() {
        let serve = presets::serve(name).expect("a preset");
        let Some(share) = adaptive_equals_full(name, &serve.spec, &serve.model, 201) else {
            continue;
        };
        compared += 1;
        eprintln!(
            "{name}: the adaptive map flew {:.1} % of 201×201",
            share * 100.0
        );
        // Only the boundaries are flown: well under half of the cells (the seed model's
        // stepping is flown whole, its scattered islands being beyond any coarse grid).
        if serve.model.stepping != spinlab::physics::Stepping::Seed {
            assert!(share < 0.3, "{name}: flew {:.1} %", share * 100.0);
        }
    }
    // Every coaching preset and the seed program's own serves at least.
    assert!(compared >= 8, "{compared} presets compared");
}

#[test]
fn the_adaptive_map_equals_the_full_map_on_randomized_serves() {
    // A fixed linear congruential sequence: the same serves every run.
    let mut state: u64 = 0x5eed_2026_1222;
    let mut uniform = || {
        state = state
            .wrapping_mul(6_364_136_223_846_793_005)
            .wrapping_add(1_442_695_040_888_963_407);
        (state >> 11) as f64 / (1u64 << 53) as f64
    };
    for k in 0..24 {
        let base = presets::serve(VALIDATED_PRESETS[k % VALIDATED_PRESETS.len()]).expect("preset");
        let mut angles = base.spec.launch.angles();
        angles.speed_mps = kmh_to_mps(120.0 + 110.0 * uniform());
        angles.topspin_rad_s = rpm_to_rad_s(-500.0 + 4500.0 * uniform());
        angles.sidespin_rad_s = rpm_to_rad_s(-2500.0 + 5000.0 * uniform());
        angles.gyro_rad_s = rpm_to_rad_s(-2500.0 + 5000.0 * uniform());
        // Half of them from the ad court.
        let side = if k % 2 == 0 { 1.0 } else { -1.0 };
        let position_m = DVec3::new(
            side * (0.2 + 1.2 * uniform()),
            base.spec.position_m.y,
            2.5 + 0.5 * uniform(),
        );
        let spec = ServeSpec {
            position_m,
            launch: Launch::Angles(angles),
        };
        let share = adaptive_equals_full(&format!("random serve {k}"), &spec, &base.model, 101)
            .expect("a validated serve's full map");
        eprintln!("random serve {k}: flew {:.1} % of 101×101", share * 100.0);
    }
}
