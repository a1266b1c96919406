//! `spinlab import courtvision`: a real match file (tests/data/hawkeye/
//! atp_australian_open_2020MS101_pbp_first60.csv, the first 60 rows of a CourtVision
//! play-by-play file of the 2020 Australian Open, every column as published) becomes a serve
//! set whose serves carry their tracked points and fly through them.

mod cli_support;

use cli_support::{scratch_dir, spinlab};
use spinlab::analysis::watch::Unwatched;
use spinlab::import::{import, Choice, ImportError};
use spinlab::tracking::CourtSide;

const MATCH: &str = "tests/data/hawkeye/atp_australian_open_2020MS101_pbp_first60.csv";

fn match_text() -> String {
    std::fs::read_to_string(MATCH).expect("the match sample is in the repository")
}

fn imported(choice: &Choice) -> spinlab::import::Imported {
    import(
        &match_text(),
        "atp_australian_open_2020MS101_pbp_first60",
        choice,
        &Unwatched,
    )
    .expect("the sample imports")
}

#[test]
fn every_serve_of_the_match_is_fitted_through_its_points_or_listed_with_its_reason() {
    let all = imported(&Choice::default());
    // Counted in the file: 60 rows, 16 faults (speed "0 KPH"), 44 serves with a radar speed,
    // one of them without a net crossing.
    let faults = all
        .left
        .iter()
        .filter(|l| l.reason.contains("no radar speed"))
        .count();
    assert_eq!(faults, 16, "{:#?}", all.left);
    let unfittable = all
        .left
        .iter()
        .filter(|l| l.reason.contains("no net crossing or no bounce"))
        .count();
    assert_eq!(unfittable, 1);
    assert_eq!(all.chosen, 43);
    // Every chosen serve is either written or listed.
    assert_eq!(all.set.serves.len() + all.left.len() - 17, 43);
    // Most real serves are found (the fit's 5 mm bound at the net and the bounce): on 1,000
    // tracked serves the fit finds 98 %; a few dozen leave room for two or three misses.
    assert!(
        all.set.serves.len() >= 38,
        "{} written",
        all.set.serves.len()
    );
    for serve in &all.set.serves {
        let tracked = serve
            .tracked
            .as_ref()
            .expect("every imported serve has its points");
        let named = serve.resolve().expect("an imported serve resolves");
        assert_eq!(named.court, spinlab::physics::surface::SurfacePreset::Hard);
        assert_eq!(named.spec.position_m, tracked.impact_m);
        // Flown from the set as the window and `snapshot --set` fly it: through the bounce
        // within the fit's 5 mm (Hawk-Eye's bounce is good to a few millimetres).
        let trajectory = spinlab::physics::simulate(&named.spec, &named.model).unwrap();
        let bounce = trajectory.first_bounce().expect("it bounces").position_m;
        let tracked_bounce = tracked.bounce_m.unwrap();
        let miss_m = (bounce.truncate() - tracked_bounce.truncate()).length();
        assert!(
            miss_m < 5e-3,
            "{}: bounce missed by {miss_m} m",
            serve.name()
        );
    }
    // The names say who served, which serve, how fast, where and which point.
    assert_eq!(
        all.set.serves[0].name(),
        "ATPN409 2nd 157 km/h deuce 1_1_1_2"
    );
}

#[test]
fn a_choice_takes_only_its_server_serve_and_side() {
    let chosen = imported(&Choice {
        server: Some("ATPDA31".into()),
        serve_number: Some(1),
        side: Some(CourtSide::Ad),
        limit: None,
    });
    // Counted in the file: ATPDA31 served 9 first serves into the ad court with a net
    // crossing and a bounce.
    assert_eq!(chosen.chosen, 9);
    for serve in &chosen.set.serves {
        let t = serve.tracked.as_ref().unwrap();
        assert_eq!(t.server.as_deref(), Some("ATPDA31"));
        assert_eq!(t.serve_number, Some(1));
        assert_eq!(t.side, Some(CourtSide::Ad));
    }
    let limited = imported(&Choice {
        limit: Some(5),
        ..Choice::default()
    });
    assert_eq!(limited.chosen, 5);
}

#[test]
fn a_server_not_in_the_file_is_named_with_the_files_servers() {
    let error = import(
        &match_text(),
        "m",
        &Choice {
            server: Some("ATPX1".into()),
            ..Choice::default()
        },
        &Unwatched,
    )
    .unwrap_err();
    assert!(matches!(error, ImportError::NoSuchServer { .. }));
    assert_eq!(
        error.to_string(),
        "server ATPX1: no serve of this file is by that server; the file's servers are ATPDA31, ATPN409"
    );
}

#[test]
fn an_imported_set_round_trips_through_its_file_and_the_window_unchanged() {
    let set = imported(&Choice {
        limit: Some(12),
        ..Choice::default()
    })
    .set;
    let text = spinlab::serve_set::to_toml(&set);
    let back = spinlab::serve_set::parse(&text, "match.toml").expect("the written set reads back");
    assert_eq!(back, set);
    // The window's Load then Save: each serve through the editor's form and back.
    let through_window = spinlab::serve_set::ServeSet {
        serves: back
            .serves
            .iter()
            .map(|s| {
                spinlab::ui::ServeEdit::from_set_serve(s)
                    .unwrap()
                    .to_set_serve()
            })
            .collect(),
    };
    assert_eq!(spinlab::serve_set::to_toml(&through_window), text);
}

#[test]
fn a_tracked_table_with_a_bad_point_is_refused_naming_it() {
    let set = imported(&Choice {
        limit: Some(1),
        ..Choice::default()
    })
    .set;
    let text = spinlab::serve_set::to_toml(&set);
    let bad = text.replace("bounce_m = [", "bounce_m = [1e9, ");
    let error = spinlab::serve_set::parse(&bad, "match.toml").unwrap_err();
    let message = error.to_string();
    let header_line = bad
        .lines()
        .position(|l| l.trim() == "[serve.tracked]")
        .unwrap()
        + 1;
    assert!(
        message.starts_with(&format!("match.toml:{header_line}: serve 1: tracked: ")),
        "{message}"
    );
    let unknown = text.replace("[serve.tracked]\n", "[serve.tracked]\nspeed_kmh = 180.0\n");
    let message = spinlab::serve_set::parse(&unknown, "match.toml")
        .unwrap_err()
        .to_string();
    assert!(message.contains("unknown field `speed_kmh`"), "{message}");
}

#[test]
fn the_command_writes_the_set_and_lists_what_it_left_out() {
    let dir = scratch_dir("import");
    let out = dir.join("match.toml");
    let run = spinlab(&[
        "import",
        "courtvision",
        MATCH,
        "--serve",
        "2",
        "--out",
        out.to_str().unwrap(),
    ]);
    let stdout = String::from_utf8_lossy(&run.stdout);
    assert!(
        run.status.success(),
        "{}",
        String::from_utf8_lossy(&run.stderr)
    );
    // Counted in the file: 15 second serves with a net crossing and a bounce.
    assert!(stdout.contains("(15 chosen"), "{stdout}");
    let set = spinlab::serve_set::load(&out).expect("the set it wrote reads back");
    assert!(set
        .serves
        .iter()
        .all(|s| s.tracked.as_ref().unwrap().serve_number == Some(2)));
    assert!(
        stdout.contains("not imported: line 2: no radar speed"),
        "{stdout}"
    );
}

#[test]
fn bad_input_is_refused_in_one_line_and_nothing_is_written() {
    let dir = scratch_dir("import-bad");
    let out = dir.join("set.toml");
    let out = out.to_str().unwrap();
    let not_courtvision = dir.join("other.csv");
    std::fs::write(&not_courtvision, "a,b,c\n1,2,3\n").unwrap();
    for (args, says) in [
        (
            vec![not_courtvision.to_str().unwrap(), "--out", out],
            "no column hit_x",
        ),
        (
            vec![MATCH, "--server", "ATPX1", "--out", out],
            "server ATPX1",
        ),
        (vec![MATCH, "--serve", "3", "--out", out], "--serve"),
        (
            vec![MATCH, "--side", "left", "--out", out],
            "accepted deuce or ad",
        ),
        (vec![MATCH, "--out", "/nonexistent-folder/x.toml"], "--out"),
        (vec![MATCH, "--out", "set.txt"], "ending in .toml"),
        (vec!["/nonexistent.csv", "--out", out], "/nonexistent.csv"),
    ] {
        let mut all = vec!["import", "courtvision"];
        all.extend(args);
        let run = spinlab(&all);
        let stderr = String::from_utf8_lossy(&run.stderr);
        assert_eq!(run.status.code(), Some(2), "{all:?}: {stderr}");
        assert_eq!(stderr.lines().count(), 1, "{stderr}");
        assert!(stderr.contains(says), "{all:?}: {stderr}");
    }
    assert_eq!(
        std::fs::read_dir(&dir).unwrap().count(),
        1,
        "only other.csv"
    );
}

#[test]
fn the_placement_chart_puts_each_serves_dot_on_its_tracked_bounce() {
    let dir = scratch_dir("placement");
    let set_path = dir.join("match.toml");
    let png = dir.join("map.png");
    let set = imported(&Choice::default()).set;
    spinlab::serve_set::save(&set_path, &set).unwrap();
    let run = spinlab(&[
        "snapshot",
        "--set",
        set_path.to_str().unwrap(),
        "--placement",
        "--colour-by",
        "serve-number",
        "--out",
        png.to_str().unwrap(),
    ]);
    let stdout = String::from_utf8_lossy(&run.stdout);
    assert!(
        run.status.success(),
        "{}",
        String::from_utf8_lossy(&run.stderr)
    );
    // Every serve of the set, visible or not.
    assert!(
        stdout.starts_with(&format!("placement of {} serves", set.serves.len())),
        "{stdout}"
    );
    let picture = image::open(&png).unwrap().to_rgb8();
    for serve in &set.serves {
        let t = serve.tracked.as_ref().unwrap();
        let at = spinlab::charts::placement::picture_px(t.bounce_m.unwrap().truncate());
        // A first or a second serve's dot there (another's, or its outline, where dots
        // overlap: so within a pixel of the centre), never court.
        let dots = [
            spinlab::charts::placement::FIRST_SERVE,
            spinlab::charts::placement::SECOND_SERVE,
        ];
        let (x, y) = (at.x as u32, at.y as u32);
        let near: Vec<[u8; 3]> = (x - 1..=x + 1)
            .flat_map(|x| (y - 1..=y + 1).map(move |y| (x, y)))
            .map(|(x, y)| picture.get_pixel(x, y).0)
            .collect();
        assert!(
            near.iter().any(|rgb| dots.contains(rgb)),
            "{}: {near:?} at {at}",
            serve.name()
        );
    }
    // The filters choose; a filter that leaves nothing is refused.
    let run = spinlab(&[
        "snapshot",
        "--set",
        set_path.to_str().unwrap(),
        "--placement",
        "--serve-number",
        "2",
        "--side",
        "ad",
        "--out",
        png.to_str().unwrap(),
    ]);
    let seconds_ad = set
        .serves
        .iter()
        .filter(|s| {
            let t = s.tracked.as_ref().unwrap();
            t.serve_number == Some(2) && t.side == Some(CourtSide::Ad)
        })
        .count();
    let stdout = String::from_utf8_lossy(&run.stdout);
    assert!(
        stdout.starts_with(&format!("placement of {seconds_ad} serves")),
        "{stdout}"
    );
    cli_support::refused(
        &[
            "snapshot",
            "--set",
            set_path.to_str().unwrap(),
            "--placement",
            "--server",
            "nobody",
            "--out",
            png.to_str().unwrap(),
        ],
        "no serve passes the filters",
    );
}
