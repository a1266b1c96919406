//! The integrator and the event location: fourth-order convergence, events against a much
//! finer step, energy that never rises, and mirror symmetry.

use glam::DVec3;
use spinlab::physics::units::rpm_to_rad_s;
use spinlab::physics::{
    simulate, simulate_with, EndReason, Launch, LaunchAngles, Model, ServeSpec, SimOptions,
    Trajectory,
};
use spinlab::serve_file::presets;

fn lob() -> ServeSpec {
    // Launched high and upward: no contact in the first second, so only the integrator acts.
    ServeSpec {
        position_m: DVec3::new(0.3, 0.0, 4.0),
        launch: Launch::Angles(LaunchAngles {
            speed_mps: 40.0,
            elevation_rad: 35f64.to_radians(),
            azimuth_rad: 0.1,
            topspin_rad_s: rpm_to_rad_s(3000.0),
            sidespin_rad_s: rpm_to_rad_s(1500.0),
            gyro_rad_s: rpm_to_rad_s(800.0),
        }),
    }
}

fn state_after_one_second(dt_s: f64) -> (DVec3, DVec3) {
    let model = Model {
        dt_s,
        ..Model::validated()
    };
    let options = SimOptions {
        time_cap_s: 1.0,
        ..SimOptions::default()
    };
    let t = simulate_with(&lob(), &model, &options).unwrap();
    assert_eq!(t.end.reason, EndReason::TimeCap);
    let last = t.samples.last().unwrap();
    assert!((last.t_s - 1.0).abs() < 1e-12);
    (last.position_m, last.velocity_mps)
}

#[test]
fn rk4_error_falls_sixteenfold_when_the_step_halves() {
    // Classical RK4 is fourth order: halving dt divides the global error by 2^4 = 16.
    // Reference at dt = 0.125 ms; errors at 8, 4 and 2 ms are far above its own (~1e-14 m).
    let (p_ref, _) = state_after_one_second(0.125e-3);
    let errors: Vec<f64> = [8e-3, 4e-3, 2e-3]
        .iter()
        .map(|&dt| (state_after_one_second(dt).0 - p_ref).length())
        .collect();
    eprintln!("RK4 position errors after 1 s at dt = 8, 4, 2 ms: {errors:?}");
    for pair in errors.windows(2) {
        let ratio = pair[0] / pair[1];
        // ±15 %: the error constant still drifts slightly at the coarsest step.
        assert!(
            (ratio - 16.0).abs() < 2.4,
            "error ratio {ratio} ({errors:?})"
        );
    }
    assert!(errors[0] < 1e-5, "8 ms error {}", errors[0]);
}

#[test]
fn events_agree_with_a_hundred_times_finer_step_to_one_microsecond() {
    for preset in ["flat", "slice", "kick", "second-serve"] {
        let serve = presets::serve(preset).unwrap();
        let coarse = simulate(&serve.spec, &serve.model).unwrap();
        let fine_model = Model {
            dt_s: 1e-5,
            ..serve.model.clone()
        };
        let fine = simulate(&serve.spec, &fine_model).unwrap();
        let (cn, fnet) = (coarse.net.unwrap(), fine.net.unwrap());
        assert!(
            (cn.t_s - fnet.t_s).abs() < 1e-6,
            "{preset} net {} vs {}",
            cn.t_s,
            fnet.t_s
        );
        assert!((cn.z_m - fnet.z_m).abs() < 1e-6, "{preset} net height");
        assert_eq!(coarse.bounces.len(), fine.bounces.len());
        for (a, b) in coarse.bounces.iter().zip(&fine.bounces) {
            assert!(
                (a.t_s - b.t_s).abs() < 1e-6,
                "{preset} bounce {} vs {}",
                a.t_s,
                b.t_s
            );
            // At ~30 m/s, 1 µs is 30 µm: positions agree to well under a millimetre.
            assert!(
                (a.position_m - b.position_m).length() < 1e-4,
                "{preset} bounce position"
            );
            // Contact is where the bottom of the ball meets the court.
            assert!((a.position_m.z - serve.model.ball.radius_m).abs() < 1e-9);
        }
    }
}

fn energy_j(model: &Model, v: DVec3, w: DVec3, z: f64) -> f64 {
    let b = &model.ball;
    let inertia = b.inertia_factor * b.mass_kg * b.radius_m * b.radius_m;
    0.5 * b.mass_kg * v.length_squared()
        + 0.5 * inertia * w.length_squared()
        + b.mass_kg * model.gravity_mps2 * z
}

#[test]
fn energy_never_rises_in_flight_nor_through_a_cross_bounce() {
    // Translational plus rotational kinetic energy plus potential energy (kinetic energy alone
    // rises as a ball falls): drag and spin decay only remove energy, Magnus lift does no
    // work, and a cross bounce loses energy to restitution and friction.
    for preset in ["flat", "slice", "kick", "topspin", "second-serve"] {
        let serve = presets::serve(preset).unwrap();
        for surface in ["hard", "clay", "grass"] {
            let model = Model {
                surface: spinlab::physics::Surface::from_name(surface).unwrap(),
                ..serve.model.clone()
            };
            let t = simulate(&serve.spec, &model).unwrap();
            for pair in t.samples.windows(2) {
                let (a, b) = (pair[0], pair[1]);
                let (ea, eb) = (
                    energy_j(&model, a.velocity_mps, a.spin_rad_s, a.position_m.z),
                    energy_j(&model, b.velocity_mps, b.spin_rad_s, b.position_m.z),
                );
                // 1e-9 J: round-off on energies of ~10 J.
                assert!(
                    eb <= ea + 1e-9,
                    "{preset} on {surface}: energy rose {ea} → {eb} at t = {}",
                    b.t_s
                );
            }
            for bounce in &t.bounces {
                let before = energy_j(&model, bounce.velocity_in_mps, bounce.spin_in_rad_s, 0.0);
                let after = energy_j(&model, bounce.velocity_out_mps, bounce.spin_out_rad_s, 0.0);
                assert!(
                    after < before,
                    "{preset} on {surface}: bounce gained energy"
                );
            }
        }
    }
}

fn mirrored(spec: &ServeSpec) -> ServeSpec {
    let Launch::Angles(a) = spec.launch else {
        panic!("angles")
    };
    ServeSpec {
        position_m: DVec3::new(-spec.position_m.x, spec.position_m.y, spec.position_m.z),
        launch: Launch::Angles(LaunchAngles {
            azimuth_rad: -a.azimuth_rad,
            sidespin_rad_s: -a.sidespin_rad_s,
            gyro_rad_s: -a.gyro_rad_s,
            ..a
        }),
    }
}

fn assert_mirror(a: &Trajectory, b: &Trajectory) {
    assert_eq!(a.samples.len(), b.samples.len());
    for (s, m) in a.samples.iter().zip(&b.samples) {
        let p = DVec3::new(-m.position_m.x, m.position_m.y, m.position_m.z);
        assert!(
            (s.position_m - p).length() < 1e-9,
            "t {}: {} vs mirrored {}",
            s.t_s,
            s.position_m,
            p
        );
    }
}

#[test]
fn negated_sidespin_and_x_mirror_the_path() {
    // With no gyro spin and the serve straight down the court, mirroring x means negating the
    // sidespin only.
    let serve = presets::serve("slice").unwrap();
    let Launch::Angles(a) = serve.spec.launch else {
        panic!()
    };
    let straight = ServeSpec {
        launch: Launch::Angles(LaunchAngles {
            azimuth_rad: 0.0,
            gyro_rad_s: 0.0,
            ..a
        }),
        ..serve.spec.clone()
    };
    let t = simulate(&straight, &serve.model).unwrap();
    let m = simulate(&mirrored(&straight), &serve.model).unwrap();
    assert_mirror(&t, &m);
    // In general the azimuth and the gyro spin (an axial vector along d) mirror too.
    for preset in ["kick", "second-serve"] {
        let serve = presets::serve(preset).unwrap();
        let t = simulate(&serve.spec, &serve.model).unwrap();
        let m = simulate(&mirrored(&serve.spec), &serve.model).unwrap();
        assert_mirror(&t, &m);
        assert_ne!(
            t.call.box_side, m.call.box_side,
            "a mirrored server serves into the other box"
        );
    }
}

/// `==` on f64 takes −0.0 for +0.0; `{:?}` prints every f64 in a form that reads back to its
/// bits (signed zeros included), so equal texts mean equal values bit for bit.
fn assert_same_bits<T: std::fmt::Debug>(batched: &T, alone: &T, context: &str) {
    let (batched, alone) = (format!("{batched:?}"), format!("{alone:?}"));
    if let Some(at) = batched.bytes().zip(alone.bytes()).position(|(b, a)| b != a) {
        let around = |text: &str| {
            text.get(at.saturating_sub(80)..(at + 80).min(text.len()))
                .map(str::to_owned)
        };
        panic!(
            "{context}: batched and alone differ at byte {at}:\nbatched …{:?}…\nalone   …{:?}…",
            around(&batched),
            around(&alone)
        );
    }
    assert_eq!(
        batched.len(),
        alone.len(),
        "{context}: one result is longer"
    );
}

#[test]
fn a_batch_gives_the_same_bits_as_serves_run_alone() {
    let flat = presets::serve("flat").unwrap();
    let set = spinlab::bench::variations(&flat.spec, 11);
    for model in [Model::validated(), Model::seed()] {
        let batch = spinlab::physics::simulate_batch(&set, &model, &SimOptions::default());
        for (spec, result) in set.iter().zip(batch) {
            let alone = simulate(spec, &model).unwrap();
            assert_same_bits(&result.unwrap(), &alone, &format!("{:?}", model.aero));
        }
    }
}

/// Every kind of lane traffic a seed or validated batch sees: more serves than lanes (lanes
/// are refilled), the seed scenarios, a serve into the net, one that the time cap ends, one
/// whose input is refused (its lane is skipped), events-only recording and a first-bounce
/// stop. Each result must be the serve's own result alone, bit for bit (errors included).
#[test]
fn a_batch_of_every_kind_of_serve_gives_each_its_result_alone() {
    let flat = presets::serve("flat").unwrap();
    let mut set = spinlab::bench::variations(&flat.spec, 3 * spinlab::physics::LANES + 5);
    let seed_scenarios = presets::names()
        .into_iter()
        .filter(|n| n.starts_with("seed-"));
    for name in seed_scenarios {
        set.insert(set.len() / 2, presets::serve(name).unwrap().spec);
    }
    assert!(
        set.len() >= 3 * spinlab::physics::LANES + 5 + 6,
        "the six seed scenarios"
    );
    let mut into_net = flat.spec.clone();
    if let Launch::Angles(a) = &mut into_net.launch {
        a.elevation_rad = (-12f64).to_radians();
    }
    set.insert(7, into_net);
    let mut refused = flat.spec.clone();
    if let Launch::Angles(a) = &mut refused.launch {
        a.speed_mps = f64::NAN;
    }
    set.insert(20, refused);
    let options = [
        SimOptions::default(),
        SimOptions {
            record_steps: false,
            ..SimOptions::default()
        },
        SimOptions {
            stop_at_bounce: 1,
            ..SimOptions::default()
        },
        SimOptions {
            time_cap_s: 0.3,
            ..SimOptions::default()
        },
    ];
    // Both steppings, and the force laws' other paths: Štěpánek's coefficients (computed
    // lane by lane), and a wind under each stepping (the seed's shortcut then subtracts it).
    let stepanek = Model {
        aero: spinlab::physics::aero::AeroModel::Stepanek1988,
        ..Model::validated()
    };
    let mut windy_seed = Model::seed();
    windy_seed.air.wind_mps = glam::DVec3::new(2.0, -3.0, 0.0);
    let mut windy = Model::validated();
    windy.air.wind_mps = glam::DVec3::new(-1.5, 4.0, 0.0);
    let models = [
        Model::validated(),
        Model::seed(),
        stepanek,
        windy_seed,
        windy,
    ];
    let units = spinlab::physics::simd::VectorUnit::all();
    // This processor's widest unit, and at least the one-lane one (a processor without a
    // vector unit), run every batch.
    assert!(units.len() >= 2, "{units:?}");
    for unit in &units {
        for model in &models {
            for options in &options {
                let batch = spinlab::physics::simulate_batch_on(*unit, &set, model, options);
                assert_eq!(batch.len(), set.len());
                let mut ends = Vec::new();
                for (spec, result) in set.iter().zip(batch) {
                    let alone = simulate_with(spec, model, options);
                    if let Ok(t) = &alone {
                        ends.push(t.end.reason);
                    }
                    assert_same_bits(
                        &result,
                        &alone,
                        &format!("{unit:?} {:?} {options:?}", model.aero),
                    );
                }
                // The set really holds what it is meant to: a refused serve, a net hit (in
                // 0.3 s, before the cap), and, capped at 0.3 s, every other serve still flying.
                assert_eq!(ends.len(), set.len() - 1);
                assert!(ends.contains(&EndReason::Net), "{model:?}: {ends:?}");
                if options.time_cap_s < 1.0 {
                    let capped = ends.iter().filter(|r| **r == EndReason::TimeCap).count();
                    assert_eq!(capped, ends.len() - 1, "{ends:?}");
                }
            }
        }
    }
}
