//! Serve-set files: every field survives a save and a load; truncated or corrupt files are
//! refused with their line and field; saving never leaves a half-written file.

mod set_support;

use set_support::every_field_set;
use spinlab::serve_set::{load, parse, save, to_toml, SetServe};

fn temp_dir(name: &str) -> std::path::PathBuf {
    set_support::temp_dir("set", name)
}

#[test]
fn a_set_round_trips_through_save_and_load_with_every_field() {
    let dir = temp_dir("roundtrip");
    let path = dir.join("set.toml");
    let set = every_field_set();
    save(&path, &set).unwrap();
    let loaded = load(&path).unwrap();
    // Exact equality: every optional field, the colours, the visibility and the order.
    assert_eq!(loaded, set);
    assert!(!loaded.serves[1].visible);
    assert_eq!(loaded.serves[3].name(), "custom");
    // The set's serves resolve as --serve files do: the mph serve is 118.7 mph = 53.06 m/s.
    let mph = loaded.serves[2].resolve().unwrap();
    let (v, _) = mph.spec.initial_velocity_and_spin();
    assert!(
        (v.length() - 118.7 * 0.44704).abs() < 1e-9,
        "{}",
        v.length()
    );
    // Only the file is left in the directory: the temporary was renamed.
    assert_eq!(std::fs::read_dir(&dir).unwrap().count(), 1);
}

#[test]
fn the_shipped_example_set_loads() {
    let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("assets/sets/kick-clay-grass-seed.toml");
    let set = load(&path).unwrap();
    let names: Vec<&str> = set.serves.iter().map(SetServe::name).collect();
    assert_eq!(
        names,
        [
            "kick on clay",
            "kick on grass",
            "kick, seed model",
            "flat T"
        ]
    );
    let surfaces: Vec<String> = set
        .serves
        .iter()
        .map(|s| s.resolve().unwrap().model.surface.name)
        .collect();
    assert_eq!(surfaces, ["clay", "grass", "hard", "hard"]);
    // The same file written back reads back equal.
    assert_eq!(parse(&to_toml(&set), "again").unwrap(), set);
}

/// The error of loading `text`, which must fail.
fn error_of(text: &str) -> String {
    parse(text, "bad.toml").unwrap_err().to_string()
}

#[test]
fn a_truncated_file_is_refused_with_its_line() {
    let full = to_toml(&every_field_set());
    // Cut inside the second serve's colour string: an unterminated string on that line.
    let cut = full.find("colour = \"#56B4").unwrap() + "colour = \"#56B4".len();
    let line = full[..cut].matches('\n').count() + 1;
    let err = error_of(&full[..cut]);
    assert!(err.starts_with(&format!("bad.toml:{line}: ")), "{err}");
    // Cut after a key's '=': the value is missing on that line.
    let cut = full.find("speed_mph =").unwrap() + "speed_mph =".len();
    let line = full[..cut].matches('\n').count() + 1;
    let err = error_of(&full[..cut]);
    assert!(err.starts_with(&format!("bad.toml:{line}: ")), "{err}");
}

#[test]
fn corrupt_fields_are_refused_with_file_line_field_and_range() {
    let good = "[[serve]]\nname = \"a\"\ncolour = \"#E69F00\"\n\n[[serve]]\nname = \"b\"\ncolour = \"#56B4E9\"\n";
    assert!(parse(good, "ok.toml").is_ok());
    let cases = [
        (
            "speed_kmh = 900\n",
            "bad.toml:8: serve 2: speed_kmh: 900 is out of range; accepted 1 to 300 km/h",
        ),
        (
            "elevaton_deg = 3\n",
            "bad.toml:8: serve 2: unknown field `elevaton_deg`",
        ),
        (
            "topspin_rpm = \"lots\"\n",
            "bad.toml:8: serve 2: topspin_rpm: invalid type",
        ),
        (
            "visible = \"yes\"\n",
            "bad.toml:8: serve 2: visible: \"yes\"; accepted true or false",
        ),
        (
            "[serve.model]\nsurface = \"ice\"\n",
            "bad.toml:9: serve 2: surface: 'ice' is unknown; accepted hard, clay, grass, itf-lab",
        ),
        // A number beyond what a float holds: its range too, not the parser's word alone.
        (
            "speed_kmh = 1e999\n",
            "bad.toml:8: serve 2: speed_kmh: 1e999 overflows a number; accepted 1 to 300 km/h",
        ),
        (
            "position_m = [0.5, 0.3, 2.84, 1]\n",
            "bad.toml:8: serve 2: position_m: invalid length 4, expected an array of 3 numbers",
        ),
        // The seed model's step, refused only by the whole serve: at the step's own line.
        (
            "[serve.model]\nmodel = \"seed\"\ndt_ms = 0.5\n",
            "bad.toml:10: serve 2: dt_ms (seed model): 0.5 is out of range; accepted 1 to 10 ms",
        ),
    ];
    for (extra, expected) in cases {
        let err = error_of(&format!("{good}{extra}"));
        assert!(err.starts_with(expected), "{extra:?}: {err}");
    }
    // A misspelt field lists every field a set's serve takes, its own two included.
    let err = error_of(&format!("{good}visibel = false\n"));
    assert!(
        err.starts_with("bad.toml:8: serve 2: unknown field `visibel`")
            && err.ends_with("`model`, `colour`, `visible`"),
        "{err}"
    );
    // … and in [serve.model], only what a model takes.
    let err = error_of(&format!("{good}[serve.model]\nvisible = false\n"));
    assert!(
        err.starts_with("bad.toml:9: serve 2: unknown field `visible`")
            && err.ends_with("`wind_mps`"),
        "{err}"
    );
    let err = error_of("[[serve]]\nname = \"a\"\ncolour = \"orange\"\n");
    assert!(
        err.starts_with(
            "bad.toml:3: serve 1: colour: 'orange' is not a colour; accepted \"#RRGGBB\""
        ),
        "{err}"
    );
    let err = error_of("[[serve]]\nname = \"a\"\n");
    assert!(
        err.starts_with("bad.toml:1: serve 1: colour: missing"),
        "{err}"
    );
    let err = error_of("");
    assert!(err.contains("no [[serve]] table"), "{err}");
    let err = error_of("[serves]\nname = \"a\"\n");
    assert!(err.starts_with("bad.toml:1: table [serves]"), "{err}");
}

#[test]
fn a_failed_load_leaves_the_old_file_and_a_failed_save_leaves_no_file() {
    let dir = temp_dir("failures");
    let path = dir.join("set.toml");
    save(&path, &every_field_set()).unwrap();
    let before = std::fs::read_to_string(&path).unwrap();
    // Saving into a directory that does not exist fails with the path, and writes nothing.
    let missing = dir.join("no-such-dir").join("set.toml");
    let err = save(&missing, &every_field_set()).unwrap_err().to_string();
    assert!(err.contains("no-such-dir"), "{err}");
    assert_eq!(std::fs::read_to_string(&path).unwrap(), before);
    assert_eq!(std::fs::read_dir(&dir).unwrap().count(), 1);
}
