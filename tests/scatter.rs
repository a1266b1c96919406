//! Issue 21: `spinlab scatter`, the consistency of a serve. Its in-share is checked against
//! the service window (with only the angles varied, the share of launches in equals the
//! normal-weighted share of in-cells of a fine map, within the 95 % interval); a seed gives
//! the same answer every time; bad spreads are refused by name.

mod cli_support;

use cli_support::{json, refused};
use spinlab::analysis::scatter::{scatter, ScatterSpread};
use spinlab::analysis::window::{compute_map, sweep_model, AngleRange, Outcome, WindowGrid};
use spinlab::serve_file::presets;

const ANGLES_ONLY: ScatterSpread = ScatterSpread {
    elevation_deg: 0.3,
    azimuth_deg: 0.5,
    speed_kmh: 0.0,
    spin_rpm: 0.0,
};

#[test]
fn with_only_the_angles_varied_the_in_share_is_the_weighted_share_of_the_map() {
    // The kick's window is wide: a wider spread for a share well under 1.
    let wide = ScatterSpread {
        elevation_deg: 0.8,
        azimuth_deg: 2.0,
        ..ANGLES_ONLY
    };
    for (name, spread) in [("flat", ANGLES_ONLY), ("kick", wide), ("slice", wide)] {
        let serve = presets::serve(name).expect("a preset");
        let n_samples = 20_000;
        let result =
            scatter(&serve.spec, &serve.model, &spread, n_samples, 7, 2).expect("a scatter");
        // A fine map over ±4 σ about the aim, each cell weighted by the two normals.
        let angles = serve.spec.launch.angles();
        let (el0, az0) = (
            angles.elevation_rad.to_degrees(),
            angles.azimuth_rad.to_degrees(),
        );
        let (s_el, s_az) = (spread.elevation_deg, spread.azimuth_deg);
        let grid = WindowGrid {
            elevation: AngleRange {
                min_deg: el0 - 4.0 * s_el,
                max_deg: el0 + 4.0 * s_el,
            },
            azimuth: AngleRange {
                min_deg: az0 - 4.0 * s_az,
                max_deg: az0 + 4.0 * s_az,
            },
            n: 201,
        };
        let map = compute_map(
            serve.spec.position_m,
            angles,
            &sweep_model(&serve.model),
            grid,
            2,
        )
        .expect("a map");
        let (mut inside, mut all) = (0.0, 0.0);
        for row in 0..grid.n {
            for column in 0..grid.n {
                let z_el = (grid.elevation_deg(row) - el0) / s_el;
                let z_az = (grid.azimuth_deg(column) - az0) / s_az;
                let w = (-0.5 * (z_el * z_el + z_az * z_az)).exp();
                all += w;
                if map.cell(row, column).outcome == Outcome::In {
                    inside += w;
                }
            }
        }
        let expected = inside / all;
        let [lo, hi] = result.in_share_95;
        eprintln!(
            "{name}: scatter {:.4} ({lo:.4}–{hi:.4}), weighted map {expected:.4}",
            result.in_share
        );
        assert!(
            (lo..=hi).contains(&expected),
            "{name}: the map's weighted share {expected} outside the scatter's 95 % interval \
             {lo}–{hi}"
        );
        assert!(
            result.in_share > 0.3 && result.in_share < 0.99,
            "{name}: {}",
            result.in_share
        );
    }
}

#[test]
fn a_seed_gives_the_same_answer_and_another_seed_another_sample() {
    let serve = presets::serve("flat").expect("flat");
    let spread = ScatterSpread {
        elevation_deg: 0.3,
        azimuth_deg: 0.5,
        speed_kmh: 3.0,
        spin_rpm: 200.0,
    };
    let a = scatter(&serve.spec, &serve.model, &spread, 2000, 42, 2).expect("a");
    let b = scatter(&serve.spec, &serve.model, &spread, 2000, 42, 1).expect("b");
    // The same samples whatever the threads: every landing point to the bit.
    assert_eq!(a, b);
    let c = scatter(&serve.spec, &serve.model, &spread, 2000, 43, 2).expect("c");
    assert_ne!(a.points, c.points);
    assert_eq!(a.counts.iter().sum::<usize>(), 2000);
    let e = a.landing.expect("an ellipse");
    // flat lands at (−0.35, 17.60) m: the mean lies near it, the ellipse longer down the
    // court than across (elevation and speed move the length more than azimuth the side).
    assert!(
        (e.centre_m[0] + 0.35).abs() < 0.1 && (e.centre_m[1] - 17.6).abs() < 0.1,
        "{e:?}"
    );
    assert!(e.angle_deg.abs() > 60.0, "{e:?}");
}

#[test]
fn the_command_reports_the_shares_and_refuses_bad_spreads() {
    let d = json(&[
        "scatter", "--preset", "flat", "-n", "2000", "--seed", "3", "--json",
    ]);
    for key in [
        "samples",
        "seed",
        "counts",
        "in_share",
        "in_share_95",
        "landing",
        "spread",
    ] {
        assert!(d.get(key).is_some(), "{key} in {d}");
    }
    assert_eq!(d["samples"], 2000);
    let again = json(&[
        "scatter", "--preset", "flat", "-n", "2000", "--seed", "3", "--json",
    ]);
    assert_eq!(d["counts"], again["counts"]);
    refused(
        &["scatter", "--preset", "flat", "--sigma-speed-kmh", "40"],
        "0 to 30 km/h",
    );
    refused(
        &["scatter", "--preset", "flat", "--sigma-elevation-deg", "-1"],
        "0 to 5 °",
    );
    refused(
        &["scatter", "--preset", "flat", "-n", "5"],
        "10 to 1000000 samples",
    );
}
