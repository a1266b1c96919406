//! The serve presets shipped in `assets/serves/`, embedded in the binary.

use super::{ServeFileError, ServeLayer};

/// (name, TOML text) of every preset, in the order `spinlab presets` lists them.
const PRESETS: [(&str, &str); 11] = [
    ("flat", include_str!("../../assets/serves/flat.toml")),
    ("slice", include_str!("../../assets/serves/slice.toml")),
    ("kick", include_str!("../../assets/serves/kick.toml")),
    ("topspin", include_str!("../../assets/serves/topspin.toml")),
    (
        "second-serve",
        include_str!("../../assets/serves/second-serve.toml"),
    ),
    (
        "seed-topspin",
        include_str!("../../assets/serves/seed-topspin.toml"),
    ),
    (
        "seed-slice",
        include_str!("../../assets/serves/seed-slice.toml"),
    ),
    (
        "seed-kick",
        include_str!("../../assets/serves/seed-kick.toml"),
    ),
    (
        "seed-test3-topspin",
        include_str!("../../assets/serves/seed-test3-topspin.toml"),
    ),
    (
        "seed-test3-flat",
        include_str!("../../assets/serves/seed-test3-flat.toml"),
    ),
    (
        "seed-test3-backspin",
        include_str!("../../assets/serves/seed-test3-backspin.toml"),
    ),
];

/// What begins the name of each of the seed program's presets (its serves and its test
/// fixtures), kept apart from the coaching presets in the window's pickers.
pub const SEED_PREFIX: &str = "seed-";

/// The coaching presets: a flat, slice, kick, topspin and second serve.
pub fn coaching_names() -> Vec<&'static str> {
    names()
        .into_iter()
        .filter(|n| !n.starts_with(SEED_PREFIX))
        .collect()
}

/// The seed program's presets (its own serves and the cases its tests fly).
pub fn seed_names() -> Vec<&'static str> {
    names()
        .into_iter()
        .filter(|n| n.starts_with(SEED_PREFIX))
        .collect()
}

/// The preset names.
pub fn names() -> Vec<&'static str> {
    PRESETS.iter().map(|(n, _)| *n).collect()
}

/// The layer of the preset called `name`.
///
/// Each preset is parsed once per run and then copied: every serve resolves on top of
/// `flat` (`super::resolve`), and a sweep resolves ten thousand (the parse was most of a
/// 101×101 sweep's time).
pub fn layer(name: &str) -> Result<ServeLayer, ServeFileError> {
    static PARSED: std::sync::OnceLock<Vec<Option<ServeLayer>>> = std::sync::OnceLock::new();
    let parse = |(name, text): &(&str, &str)| {
        ServeLayer::parse(text, &format!("assets/serves/{name}.toml"))
    };
    let at = PRESETS
        .iter()
        .position(|(n, _)| *n == name)
        .ok_or_else(|| ServeFileError::UnknownPreset(name.to_string()))?;
    let parsed = PARSED.get_or_init(|| PRESETS.iter().map(|p| parse(p).ok()).collect());
    match &parsed[at] {
        Some(layer) => Ok(layer.clone()),
        // A shipped preset that does not parse (a bug the tests catch): its own error.
        None => parse(&PRESETS[at]),
    }
}

/// The preset `name`, resolved.
pub fn serve(name: &str) -> Result<super::NamedServe, ServeFileError> {
    super::resolve(&[layer(name)?])
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_preset_parses_and_resolves() {
        for name in names() {
            let serve = serve(name).unwrap_or_else(|e| panic!("{name}: {e}"));
            assert_eq!(serve.name, name);
        }
    }
}
