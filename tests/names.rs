//! Issue 15: every name a file, a flag or a message uses for an enum comes from one
//! derivation (strum) and agrees with the name serde writes in JSON and TOML, so a name
//! printed by one command is accepted by every other.

use std::str::FromStr;

use serde::Serialize;
use strum::VariantNames;

/// Each of `T`'s names parses to a value whose name is that name again and whose serde name
/// (in JSON) is that name too (`serde_matches`: for enums whose JSON names are their names).
fn check<T>(what: &str, name_of: impl Fn(T) -> &'static str, serde_matches: bool) -> usize
where
    T: VariantNames + FromStr + Serialize + Copy,
    <T as FromStr>::Err: std::fmt::Debug,
{
    for &name in T::VARIANTS {
        let value = T::from_str(name).unwrap_or_else(|e| panic!("{what} {name:?}: {e:?}"));
        assert_eq!(name_of(value), name, "{what}");
        if serde_matches {
            let json = serde_json::to_string(&value).unwrap();
            assert_eq!(
                json,
                format!("\"{name}\""),
                "{what}: serde and strum disagree"
            );
        }
    }
    assert!(T::from_str("no-such-name").is_err(), "{what}");
    T::VARIANTS.len()
}

#[test]
fn every_enum_name_round_trips_and_agrees_with_serde() {
    use spinlab::analysis::calibrate::Param;
    use spinlab::analysis::window::Outcome;
    use spinlab::physics::aero::AeroModel;
    use spinlab::physics::bounce::{BounceModel, BounceRegime};
    use spinlab::physics::cpr::PaceCategory;
    use spinlab::physics::{BoxSide, CallResult, Stepping};
    use spinlab::render::ViewName;
    use spinlab::tracking::CourtKind;
    assert_eq!(check::<AeroModel>("aero", AeroModel::name, true), 3);
    assert_eq!(check::<BounceModel>("bounce", BounceModel::name, true), 2);
    assert_eq!(check::<BounceRegime>("regime", BounceRegime::name, true), 3);
    assert_eq!(check::<BoxSide>("box", BoxSide::name, true), 2);
    assert_eq!(check::<CallResult>("call", CallResult::name, true), 3);
    assert_eq!(check::<PaceCategory>("pace", PaceCategory::name, true), 5);
    assert_eq!(check::<Outcome>("outcome", Outcome::name, true), 4);
    assert_eq!(check::<Param>("param", Param::key, true), 7);
    // Broadcast, side, top, receiver, server and the call close-up.
    assert_eq!(check::<ViewName>("view", ViewName::name, true), 6);
    assert_eq!(check::<CourtKind>("court", CourtKind::name, true), 3);
    assert_eq!(
        check::<spinlab::tracking::CourtSide>("side", spinlab::tracking::CourtSide::name, true),
        2
    );
    use spinlab::physics::surface::SurfacePreset;
    assert_eq!(
        check::<SurfacePreset>("surface", SurfacePreset::name, true),
        4
    );
    // The stepping's name for people ("event-located") is not its file key.
    assert_eq!(check::<Stepping>("stepping", Stepping::name, false), 2);
}

#[test]
fn each_surface_preset_name_gives_its_surface() {
    use spinlab::physics::surface::{SurfacePreset, SURFACE_PRESETS};
    use spinlab::physics::Surface;
    assert_eq!(SURFACE_PRESETS, ["hard", "clay", "grass", "itf-lab"]);
    for &name in SURFACE_PRESETS {
        let preset = SurfacePreset::from_str(name).unwrap();
        assert_eq!(preset.name(), name);
        let surface = Surface::from_name(name).unwrap();
        assert_eq!(surface.name, name);
        assert_eq!(surface, preset.surface());
    }
    assert_eq!(Surface::from_name("custom"), None);
}
