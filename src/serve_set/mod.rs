//! Serve sets: several serves compared side by side, each with its own model settings
//! (so one serve can be flown under the `seed` and the validated model, or on clay and on
//! grass), a trail colour and a visibility, saved and loaded as TOML.
//!
//! File format: one `[[serve]]` table per serve, with every field of a `--serve` file (see
//! [`crate::serve_file`]) plus `colour` (`"#RRGGBB"`) and `visible` (default true):
//! ```toml
//! [[serve]]
//! name = "kick on clay"
//! colour = "#E69F00"
//! visible = true
//! speed_kmh = 150.0
//! topspin_rpm = 2800.0
//! [serve.model]
//! surface = "clay"
//! ```
//! A serve imported from tracking data also has a `[serve.tracked]` table: the points the
//! tracking system recorded ([`crate::tracking::TrackedServe`]'s keys: `id`, `court`,
//! `serve_number`, `server`, `side`, `speed_mps`, `impact_m`, `net_m`, `bounce_m`,
//! `return_m`), drawn beside the simulated path and compared with it.
//! Each serve is resolved like a `--serve` file: on top of the `flat` preset. Loading checks
//! every serve completely and names the file, line and field of the first fault; saving
//! writes a temporary file and renames it (see [`crate::atomic_file`]).
//!
//! Depends on [`crate::serve_file`] and [`crate::physics`] only: no UI, no GPU.

mod colour;
mod file;

pub use colour::{format_colour, parse_colour};
pub use file::{load, parse, save, to_toml, SetFileError};

use crate::serve_file::{resolve, NamedServe, ServeFileError, ServeLayer};

/// The most serves a set holds (the window's list holds as many): a whole tracked match, whose
/// longest five-setters have about 400 serves in play.
pub const MAX_SET_SERVES: usize = 600;

/// One serve of a set.
#[derive(Clone, Debug, PartialEq)]
pub struct SetServe {
    /// The serve and its model, as a `--serve` file gives them (its `name` is the serve's).
    pub layer: ServeLayer,
    /// Trail, ball-mark and legend colour (sRGB 0xRRGGBB).
    pub colour_srgb: u32,
    /// Drawn in the overlay and split views, the plots and the comparison.
    pub visible: bool,
    /// What a tracking system recorded of this serve, if it is a real one.
    pub tracked: Option<crate::tracking::TrackedServe>,
}

impl SetServe {
    /// The serve's name (`custom` when the layer has none, as a `--serve` file).
    pub fn name(&self) -> &str {
        self.layer.name.as_deref().unwrap_or("custom")
    }

    /// The serve resolved on top of the `flat` preset, as `--serve FILE` resolves.
    pub fn resolve(&self) -> Result<NamedServe, ServeFileError> {
        resolve(std::slice::from_ref(&self.layer))
    }
}

/// A serve to draw: resolved, in its colour, with what was tracked of it (if anything).
#[derive(Clone, Debug, PartialEq)]
pub struct ColouredServe {
    /// The serve and its model.
    pub serve: NamedServe,
    /// Trail colour (sRGB 0xRRGGBB).
    pub colour_srgb: u32,
    /// The tracked points drawn beside its path.
    pub tracked: Option<crate::tracking::TrackedServe>,
}

/// An ordered list of serves.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct ServeSet {
    /// The serves, in list order.
    pub serves: Vec<SetServe>,
}

impl ServeSet {
    /// The visible serves, resolved, with their colours, in list order.
    pub fn visible_resolved(&self) -> Result<Vec<ColouredServe>, ServeFileError> {
        self.serves
            .iter()
            .filter(|s| s.visible)
            .map(|s| {
                Ok(ColouredServe {
                    serve: s.resolve()?,
                    colour_srgb: s.colour_srgb,
                    tracked: s.tracked.clone(),
                })
            })
            .collect()
    }
}
