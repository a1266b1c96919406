//! Property tests over random valid inputs: no NaN, no panic, always an end.

use glam::DVec3;
use proptest::prelude::*;
use spinlab::physics::units::rpm_to_rad_s;
use spinlab::physics::{
    simulate, EndReason, Launch, LaunchAngles, Model, ServeSpec, SimError, Surface,
};

fn serve() -> impl Strategy<Value = ServeSpec> {
    (
        (-6.0..6.0f64, -2.0..11.0f64, 0.2..4.0f64),
        (1.0..83.0f64, -60.0..60.0f64, -60.0..60.0f64),
        (-8000.0..8000.0f64, -8000.0..8000.0f64, -8000.0..8000.0f64),
    )
        .prop_map(
            |((x, y, z), (speed, el, az), (top, side, gyro))| ServeSpec {
                position_m: DVec3::new(x, y, z),
                launch: Launch::Angles(LaunchAngles {
                    speed_mps: speed,
                    elevation_rad: el.to_radians(),
                    azimuth_rad: az.to_radians(),
                    topspin_rad_s: rpm_to_rad_s(top),
                    sidespin_rad_s: rpm_to_rad_s(side),
                    gyro_rad_s: rpm_to_rad_s(gyro),
                }),
            },
        )
}

fn model() -> impl Strategy<Value = Model> {
    (
        0..4usize,
        0..4usize,
        0.2..10.0f64,
        prop::array::uniform3(-15.0..15.0f64),
    )
        .prop_map(|(kind, surface, dt_ms, wind)| {
            let mut m = match kind {
                0 => Model::seed(),
                1 => Model {
                    aero: spinlab::physics::aero::AeroModel::Stepanek1988,
                    ..Model::validated()
                },
                _ => Model::validated(),
            };
            m.surface = [
                Surface::hard(),
                Surface::clay(),
                Surface::grass(),
                Surface::itf_lab(),
            ][surface]
                .clone();
            // The seed model accepts 1 to 10 ms (its 5,000 states a phase), the others 0.01 to 10.
            m.dt_s = if kind == 0 {
                1.0 + (dt_ms - 0.2) * (9.0 / 9.8)
            } else {
                dt_ms
            } * 1e-3;
            if kind == 3 {
                m.air.wind_mps = DVec3::from(wind);
            }
            m
        })
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 400, ..ProptestConfig::default() })]

    #[test]
    fn every_valid_serve_ends_without_nan(spec in serve(), model in model()) {
        match simulate(&spec, &model) {
            Ok(t) => {
                prop_assert!(t.end.t_s <= 10.0 + model.dt_s);
                prop_assert!(matches!(t.end.reason, EndReason::SecondBounce | EndReason::Net | EndReason::TimeCap));
                for s in &t.samples {
                    prop_assert!(s.position_m.is_finite() && s.velocity_mps.is_finite() && s.spin_rad_s.is_finite(), "NaN at {}", s.t_s);
                    prop_assert!(s.t_s.is_finite());
                }
                prop_assert!(t.samples.windows(2).all(|w| w[0].t_s <= w[1].t_s), "time runs forward");
                prop_assert!(t.call.margin_mm.is_none_or(f64::is_finite));
            }
            // The seed's own failure mode (its bounce's square root of a negative number) is
            // reported, not a panic.
            Err(SimError::SeedNanRoot { .. }) => prop_assert_eq!(model.stepping, spinlab::physics::Stepping::Seed),
            Err(e) => prop_assert!(false, "valid input refused: {e}"),
        }
    }
}
