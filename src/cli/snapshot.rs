//! `spinlab snapshot`: draws serves offscreen to a PNG (CLI glue; the work is in
//! `spinlab::snapshot`).

use std::path::PathBuf;

use clap::Args;

use spinlab::render::ViewName;
use spinlab::snapshot::{snapshot_to_file, SnapshotError, SnapshotOptions, ViewChoice};

use super::{usage, ServeArgs};

/// Flags of `spinlab snapshot`.
#[derive(Args, Debug)]
pub struct SnapshotArgs {
    /// The PNG to write (written atomically: a temporary file, then a rename).
    #[arg(long, value_name = "FILE.png")]
    pub out: PathBuf,
    /// Image size in pixels.
    #[arg(long, value_name = "WxH", default_value = "1280x720")]
    pub size: String,
    /// Camera: broadcast, side, top, receiver or server.
    #[arg(long, value_name = "NAME", default_value = "broadcast")]
    pub view: String,
    /// Playback time in seconds since contact (trails up to it, balls at it); without it the
    /// whole paths, with each ball at its last position.
    #[arg(long, value_name = "T", allow_hyphen_values = true)]
    pub time_s: Option<f64>,
    /// Also draw the egui panels (serve list with colour, speed, call, margin).
    #[arg(long)]
    pub ui: bool,
    #[command(flatten)]
    pub serve: ServeArgs,
}

/// Parses "WxH" into pixels; zero sizes are refused later with the device's limit in view.
fn parse_size(text: &str) -> anyhow::Result<[u32; 2]> {
    let parse = |part: &str| part.trim().parse::<u32>().ok();
    match text.split_once(['x', 'X']) {
        Some((w, h)) => match (parse(w), parse(h)) {
            (Some(w), Some(h)) => Ok([w, h]),
            _ => Err(usage(format!(
                "--size '{text}': expected WIDTHxHEIGHT in whole pixels, e.g. 1280x720"
            ))),
        },
        None => Err(usage(format!(
            "--size '{text}': expected WIDTHxHEIGHT in whole pixels, e.g. 1280x720"
        ))),
    }
}

pub fn run(args: &SnapshotArgs) -> anyhow::Result<()> {
    let size_px = parse_size(&args.size)?;
    let view = ViewName::parse(&args.view).ok_or_else(|| {
        let names: Vec<&str> = ViewName::ALL.iter().map(|v| v.name()).collect();
        usage(format!(
            "--view '{}': expected one of {}",
            args.view,
            names.join(", ")
        ))
    })?;
    if let Some(t) = args.time_s {
        if !t.is_finite() || t < 0.0 {
            return Err(usage(format!(
                "--time-s {t}: expected a time of zero or more seconds"
            )));
        }
    }
    let serves = args.serve.serves()?;
    let options = SnapshotOptions {
        size_px,
        view: ViewChoice::Named(view),
        time_s: args.time_s,
        ui: args.ui,
    };
    match snapshot_to_file(&serves, &options, &args.out) {
        Ok(_) => Ok(()),
        Err(error @ SnapshotError::Size { .. }) => Err(usage(error.to_string())),
        // The library's messages name the file or the adapter already.
        Err(error) => Err(error.into()),
    }
}
