//! Helpers shared by the serve-set tests: a scratch directory and a set that sets every field.
#![allow(dead_code)]

use spinlab::serve_file::{ModelLayer, ServeLayer};
use spinlab::serve_set::{ServeSet, SetServe};

/// A fresh, empty scratch directory for test `name` of suite `suite`.
pub fn temp_dir(suite: &str, name: &str) -> std::path::PathBuf {
    let dir = std::env::temp_dir().join(format!("spinlab-{suite}-{name}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

/// Four serves that between them set every field of a `[[serve]]` table and its
/// `[serve.model]` to a value that is not the default (and not round in binary, so a lossy float format
/// would show; the first name needs escaping).
pub fn every_field_set() -> ServeSet {
    let angles = SetServe {
        layer: ServeLayer {
            name: Some("kick \"wide\", on clay".into()),
            description: Some("every angle field".into()),
            position_m: Some([0.51, 0.3, 2.843]),
            speed_kmh: Some(151.3),
            elevation_deg: Some(-3.298),
            azimuth_deg: Some(-9.005),
            topspin_rpm: Some(2801.7),
            sidespin_rpm: Some(-123.4),
            gyro_rpm: Some(2200.1),
            model: Some(ModelLayer {
                model: Some("validated".parse().unwrap()),
                aero: Some("stepanek1988".parse().unwrap()),
                bounce: Some("cross".parse().unwrap()),
                surface: Some("clay".parse().unwrap()),
                mu: Some(0.61),
                cd: Some(0.579),
                dt_ms: Some(0.5),
                temperature_c: Some(31.5),
                altitude_m: Some(1609.3),
                humidity_percent: Some(35.0),
                wind_mps: Some([0.5, -3.1, 0.7]),
                ..ModelLayer::default()
            }),
            ..ServeLayer::default()
        },
        colour_srgb: 0xE69F00,
        visible: true,
        // A real serve's points (Hawk-Eye's, in our frame), every key of [serve.tracked] set.
        tracked: Some(spinlab::tracking::TrackedServe {
            id: "atp_australian_open_2020MS101_pbp/1_1_1_2".into(),
            court: Some(spinlab::tracking::CourtKind::Hard),
            serve_number: Some(2),
            server: Some("ATPN409".into()),
            side: Some(spinlab::tracking::CourtSide::Deuce),
            speed_mps: 157.0 / 3.6,
            impact_m: glam::DVec3::new(0.617, 0.266, 2.956),
            net_m: Some(glam::DVec3::new(-0.589, 11.885, 1.108)),
            bounce_m: Some(glam::DVec3::new(-0.824, 16.354, 0.035)),
            return_m: Some(glam::DVec3::new(-1.01, 23.813, 1.508)),
        }),
    };
    let vectors = SetServe {
        layer: ServeLayer {
            name: Some("raw vectors".into()),
            description: Some("seed model, custom surface".into()),
            velocity_mps: Some([-2.1, 49.7, -3.3]),
            spin_rad_s: Some([-180.5, 12.25, 40.125]),
            model: Some(ModelLayer {
                model: Some("seed".parse().unwrap()),
                aero: Some("seed".parse().unwrap()),
                bounce: Some("seed".parse().unwrap()),
                mu: Some(0.71),
                e_y: Some(0.83),
                e_x: Some(0.05),
                dt_ms: Some(2.5),
                air_density_kg_m3: Some(1.1875),
                ..ModelLayer::default()
            }),
            ..ServeLayer::default()
        },
        colour_srgb: 0x56B4E9,
        visible: false,
        tracked: None,
    };
    let other_speeds = SetServe {
        layer: ServeLayer {
            name: Some("mph".into()),
            speed_mph: Some(118.7),
            model: Some(ModelLayer {
                humidity_percent: Some(90.0),
                wind_mps: Some([0.0, 0.0, -1.25]),
                ..ModelLayer::default()
            }),
            ..ServeLayer::default()
        },
        colour_srgb: 0x0072B2,
        visible: true,
        tracked: None,
    };
    let metres_per_second = SetServe {
        layer: ServeLayer {
            speed_mps: Some(47.25),
            ..ServeLayer::default()
        },
        colour_srgb: 0xCC79A7,
        visible: true,
        tracked: None,
    };
    ServeSet {
        serves: vec![angles, vectors, other_speeds, metres_per_second],
    }
}
