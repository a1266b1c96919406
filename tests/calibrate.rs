//! `analysis::calibrate` recovers a known surface from synthetic tracked serves: serves flown
//! on that surface, reduced to the points Hawk-Eye records (impact, net crossing, bounce,
//! return contact) with tracking noise added, then calibrated from another surface.

use glam::DVec3;
use spinlab::analysis::calibrate::{calibrate, reconstruct, Param};
use spinlab::analysis::fit::after_bounce_at_y;
use spinlab::physics::{simulate, Launch, LaunchAngles, Model, ServeSpec, Surface};
use spinlab::tracking::{CourtKind, TrackedServe};

const RPM: f64 = std::f64::consts::PI / 30.0;

/// A fixed-seed uniform number in [0, 1).
struct Lcg(u64);

impl Lcg {
    fn next(&mut self) -> f64 {
        self.0 = self
            .0
            .wrapping_mul(6_364_136_223_846_793_005)
            .wrapping_add(1_442_695_040_888_963_407);
        (self.0 >> 11) as f64 / (1u64 << 53) as f64
    }
}

/// `n` serves flown on `truth`, as Hawk-Eye would record them (noise in m: `noise_m` at the
/// net and the return, a third of it at the bounce).
fn synthetic_serves(truth: &Surface, n: usize, noise_m: f64) -> Vec<TrackedServe> {
    synthetic_serves_with_clearance(truth, n, noise_m)
        .into_iter()
        .map(|(s, _)| s)
        .collect()
}

/// [`synthetic_serves`] with each serve's true net clearance (m).
fn synthetic_serves_with_clearance(
    truth: &Surface,
    n: usize,
    noise_m: f64,
) -> Vec<(TrackedServe, f64)> {
    let model = Model {
        surface: truth.clone(),
        ..Model::validated()
    };
    let mut rng = Lcg(2020);
    let mut out: Vec<(TrackedServe, f64)> = Vec::new();
    while out.len() < n {
        let launch = LaunchAngles {
            speed_mps: 40.0 + 15.0 * rng.next(),
            elevation_rad: (-2.0 - 5.0 * rng.next()).to_radians(),
            azimuth_rad: (-9.0 + 6.0 * rng.next()).to_radians(),
            topspin_rad_s: (300.0 + 2500.0 * rng.next()) * RPM,
            sidespin_rad_s: (-1500.0 + 4000.0 * rng.next()) * RPM,
            gyro_rad_s: 0.0,
        };
        let impact_m = DVec3::new(0.3 + 0.4 * rng.next(), 0.3, 2.6 + 0.4 * rng.next());
        let spec = ServeSpec {
            position_m: impact_m,
            launch: Launch::Angles(launch),
        };
        let Ok(path) = simulate(&spec, &model) else {
            continue;
        };
        let (Some(net), Some(bounce)) = (path.serve_net(), path.first_bounce()) else {
            continue;
        };
        let return_y = 24.0 + 2.0 * rng.next();
        let Some(ret) = after_bounce_at_y(&path, return_y) else {
            continue;
        };
        // A path that never reaches the returner (it bounced twice before) is no sample.
        if ret.y < return_y - 1e-6 {
            continue;
        }
        let mut noise =
            |scale: f64| DVec3::new(rng.next() - 0.5, 0.0, rng.next() - 0.5) * 2.0 * scale;
        let net_noise = noise(noise_m);
        let bounce_noise = noise(noise_m / 3.0);
        let return_noise = noise(noise_m);
        let clearance_m = net.clearance_m.unwrap_or(f64::INFINITY);
        out.push((
            TrackedServe {
                id: format!("synthetic/{}", out.len()),
                court: Some(CourtKind::Hard),
                serve_number: Some(1),
                server: None,
                side: None,
                speed_mps: launch.speed_mps,
                impact_m,
                net_m: Some(DVec3::new(net.x_m, 11.885, net.z_m) + net_noise),
                bounce_m: Some(bounce.position_m + DVec3::new(bounce_noise.x, bounce_noise.z, 0.0)),
                return_m: Some(ret + return_noise),
            },
            clearance_m,
        ));
    }
    out
}

#[test]
fn calibration_recovers_the_surface_the_serves_were_flown_on() {
    let truth = Surface {
        name: "truth".into(),
        mu: 0.70,
        e_y: 0.80,
        ..Surface::hard()
    };
    // 1 cm of noise at the net and the return, 3 mm at the bounce (Hawk-Eye: millimetres at
    // the bounce, centimetres in flight).
    let with_clearance = synthetic_serves_with_clearance(&truth, 120, 0.01);
    let serves: Vec<TrackedServe> = with_clearance.iter().map(|(s, _)| s.clone()).collect();
    let start = Model::validated(); // the hard preset: μ 0.586, e_y 0.853
    let reconstructed = reconstruct(&serves, &start, 2);
    // Every serve is reconstructed but those that cleared the cord by less than the tracking
    // noise (1 cm): their noisy net point can lie where no path over the cord passes.
    for (serve, clearance_m) in &with_clearance {
        if !reconstructed.iter().any(|r| r.id == serve.id) {
            assert!(
                *clearance_m < 0.02,
                "{} (clearance {clearance_m} m) not reconstructed",
                serve.id
            );
        }
    }
    assert!(
        reconstructed.len() >= 110,
        "{} of 120 reconstructed",
        reconstructed.len()
    );
    let c = calibrate(&reconstructed, &start, &[Param::Mu, Param::EY], 50, 2).unwrap();
    let mu = c.fitted[0].value;
    let e_y = c.fitted[1].value;
    // Tolerances: a few standard errors of what 120 serves with this noise can fix (the
    // bootstrap's own figures are printed on failure).
    assert!(
        (mu - 0.70).abs() < 0.03,
        "μ {mu} ± {:?}",
        c.fitted[0].std_error
    );
    assert!(
        (e_y - 0.80).abs() < 0.01,
        "e_y {e_y} ± {:?}",
        c.fitted[1].std_error
    );
    // After the fit the held-out half is centred, as it was not before.
    assert!(
        c.held_after.height_bias_m.abs() < 0.01,
        "{:?}",
        c.held_after
    );
    assert!(
        c.held_before.height_bias_m.abs() > 0.03,
        "{:?}",
        c.held_before
    );
    assert!(c
        .fitted
        .iter()
        .all(|f| f.std_error.is_finite() && f.std_error > 0.0));
}

#[test]
fn too_few_serves_are_refused() {
    let serves = synthetic_serves(&Surface::hard(), 5, 0.0);
    let model = Model::validated();
    let reconstructed = reconstruct(&serves, &model, 1);
    let error = calibrate(&reconstructed, &model, &[Param::Mu], 10, 1).unwrap_err();
    assert!(error.to_string().contains("at least 20"), "{error}");
}
