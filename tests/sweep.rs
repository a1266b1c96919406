//! Issue 21: `spinlab sweep`, any output against any two inputs. A cell equals `spinlab
//! simulate` with those two values (to the bit, as JSON prints it), a model's field sweeps as
//! under `[model]`, the heatmap is drawn, and bad axes are refused by name.

mod cli_support;

use cli_support::{json, refused, scratch_dir, spinlab};

fn sweep_csv(args: &[&str]) -> Vec<Vec<String>> {
    let out = spinlab(args);
    assert!(
        out.status.success(),
        "{args:?}: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    String::from_utf8_lossy(&out.stdout)
        .lines()
        .skip(1)
        .map(|l| l.split(',').map(str::to_owned).collect())
        .collect()
}

#[test]
fn a_sweep_cell_equals_spinlab_simulate_with_its_two_values() {
    let rows = sweep_csv(&[
        "sweep",
        "--preset",
        "flat",
        "--x",
        "speed_kmh=150:230:3",
        "--y",
        "topspin_rpm=0:4000:3",
        "--output",
        "landing_y_m",
        "--csv",
    ]);
    assert_eq!(rows.len(), 9);
    for (x, y) in [("230", "2000"), ("150", "0"), ("230", "4000")] {
        let row = rows
            .iter()
            .find(|r| r[0] == x && r[1] == y)
            .unwrap_or_else(|| panic!("a cell at {x}, {y}: {rows:?}"));
        let simulated = json(&[
            "simulate",
            "--preset",
            "flat",
            "--speed-kmh",
            x,
            "--topspin-rpm",
            y,
            "--json",
        ]);
        let landing_y = simulated["bounces"][0]["position_m"][1]
            .as_f64()
            .expect("a bounce");
        let swept: f64 = row[2].parse().expect("a number");
        assert_eq!(swept, landing_y, "speed {x} km/h, topspin {y} rpm");
    }
}

#[test]
fn a_models_field_and_the_air_sweep_as_a_file_sets_them() {
    // e_y under [model]: a livelier court sends the ball higher past the receiver.
    let rows = sweep_csv(&[
        "sweep",
        "--preset",
        "kick",
        "--x",
        "e_y=0.70:0.90:2",
        "--y",
        "speed_kmh=140:160:2",
        "--output",
        "height_at_receiver_m",
        "--csv",
    ]);
    let at = |x: &str, y: &str| -> f64 {
        rows.iter()
            .find(|r| r[0] == x && r[1] == y)
            .expect("a cell")[2]
            .parse()
            .expect("a height")
    };
    assert!(at("0.9", "140") > at("0.7", "140") + 0.1, "{rows:?}");
    let serve_file = scratch_dir("sweep").join("kick-ey.toml");
    std::fs::write(&serve_file, "[model]\ne_y = 0.9\n").expect("a serve file");
    let simulated = json(&[
        "simulate",
        "--preset",
        "kick",
        "--serve",
        serve_file.to_str().expect("utf-8"),
        "--speed-kmh",
        "140",
        "--json",
    ]);
    assert!(simulated.get("bounces").is_some());
}

#[test]
fn the_heatmap_is_written_and_bad_axes_are_refused() {
    let dir = scratch_dir("sweep-png");
    let png = dir.join("map.png");
    let out = spinlab(&[
        "sweep",
        "--preset",
        "flat",
        "--x",
        "speed_kmh=150:230:11",
        "--y",
        "topspin_rpm=0:4000:11",
        "--output",
        "net_clearance_m",
        "--out",
        png.to_str().expect("utf-8"),
    ]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let picture = image::open(&png).expect("a PNG").to_rgb8();
    assert_eq!(picture.dimensions(), (760, 560));
    refused(
        &[
            "sweep",
            "--preset",
            "flat",
            "--x",
            "speed_kmh=150:230",
            "--y",
            "topspin_rpm=0:1:2",
            "--output",
            "call",
        ],
        "accepted KEY=LO:HI:N",
    );
    refused(
        &[
            "sweep",
            "--preset",
            "flat",
            "--x",
            "speed_kmh=150:230:500",
            "--y",
            "topspin_rpm=0:1:2",
            "--output",
            "call",
        ],
        "N from 2 to 401",
    );
    refused(
        &[
            "sweep",
            "--preset",
            "flat",
            "--x",
            "bogus=1:2:2",
            "--y",
            "topspin_rpm=0:1:2",
            "--output",
            "call",
        ],
        "unknown field `bogus`",
    );
    refused(
        &[
            "sweep",
            "--preset",
            "flat",
            "--x",
            "speed_kmh=1:900:2",
            "--y",
            "topspin_rpm=0:1:2",
            "--output",
            "call",
        ],
        "speed_kmh",
    );
    refused(
        &[
            "sweep",
            "--preset",
            "flat",
            "--x",
            "speed_kmh=150:160:2",
            "--y",
            "topspin_rpm=0:1:2",
            "--output",
            "spin",
        ],
        "net_clearance_m",
    );
}
