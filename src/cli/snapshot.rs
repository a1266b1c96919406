//! `spinlab snapshot`: draws serves (presets, a serve file or a serve set) offscreen to a
//! PNG, or a replay to an image sequence (CLI glue; the work is in `spinlab::snapshot`).

use spinlab::serve_set::ColouredServe;
use std::path::PathBuf;

use clap::Args;

use spinlab::players::PlayerSettings;
use spinlab::render::ViewName;
use spinlab::serve_file::resolve;
use spinlab::snapshot::{
    simulate_coloured, snapshot_frames, write_png_atomic, Layout, SnapshotError, SnapshotOptions,
    Snapshotter, ViewChoice, MAX_SPLIT_PANES,
};
use strum::VariantNames;

use super::{usage, ServeArgs};

/// Frames per second of `--frames` when `--fps` is not given.
const DEFAULT_FPS: u32 = 30;

fn fps(text: &str) -> Result<u32, String> {
    use spinlab::snapshot::FPS_RANGE;
    super::whole_number(
        text,
        *FPS_RANGE.start(),
        *FPS_RANGE.end(),
        " frames per second",
    )
}

/// Flags of `spinlab snapshot`.
#[derive(Args, Debug)]
pub struct SnapshotArgs {
    /// The PNG to write (written atomically: a temporary file, then a rename).
    #[arg(
        long,
        value_name = "FILE.png",
        required_unless_present = "frames",
        conflicts_with = "frames"
    )]
    pub out: Option<PathBuf>,
    /// Write an image sequence of the replay instead: DIR/frame_00000.png, … from contact to
    /// the end of the longest path, every serve launched together (DIR is made if missing; its
    /// parent must exist). The sequence replaces SpinLab's earlier one in DIR whole, once
    /// every frame is drawn; a DIR holding other files is refused (see --force).
    #[arg(long, value_name = "DIR")]
    pub frames: Option<PathBuf>,
    /// With --frames: write into a DIR that holds files SpinLab did not write, beside them
    /// (only SpinLab's own earlier frames are removed).
    #[arg(long, requires = "frames")]
    pub force: bool,
    /// A caption along the foot of each picture: the time, and the first serve's ball speed
    /// and height at that time (for a replay with --frames, or a still at --time-s).
    #[arg(long)]
    pub caption: bool,
    /// Frames per second of serve time for --frames, 1 to 240 (default 30).
    #[arg(long, value_name = "N", value_parser = fps, allow_hyphen_values = true)]
    pub fps: Option<u32>,
    /// A serve-set file (TOML, one [[serve]] table per serve): draws its visible serves in
    /// their colours; serve and model flags apply on top of each.
    #[arg(long, value_name = "FILE.toml", conflicts_with_all = ["preset", "serve"])]
    pub set: Option<PathBuf>,
    /// One pane per serve (1 to 4), side by side on the same clock and camera, instead of all
    /// serves in one view.
    #[arg(long)]
    pub split: bool,
    /// No legend over the view (by default one is drawn when there are several serves or
    /// panes).
    #[arg(long)]
    pub no_legend: bool,
    /// Image size in pixels.
    #[arg(
        long,
        value_name = "WxH",
        default_value = "1280x720",
        allow_hyphen_values = true
    )]
    pub size: String,
    /// Camera: one of the named views.
    #[arg(
        long,
        value_name = "NAME",
        default_value = "broadcast",
        value_parser = clap::builder::PossibleValuesParser::new(ViewName::VARIANTS)
    )]
    pub view: String,
    /// Playback time in seconds since contact (trails up to it, balls at it); without it the
    /// whole paths, with each ball at its last position.
    #[arg(
        long,
        value_name = "T",
        allow_hyphen_values = true,
        conflicts_with = "frames"
    )]
    pub time_s: Option<f64>,
    /// Also draw the egui panels (serve list with colour, speed, call, margin).
    #[arg(long)]
    pub ui: bool,
    /// Draw figures for scale: a 1.85 m server reaching up to each pane's contact point and a
    /// receiver (see --receiver-x-m, --receiver-behind-m).
    #[arg(long)]
    pub players: bool,
    #[arg(
        long,
        value_name = "X",
        requires = "players",
        allow_hyphen_values = true,
        help = spinlab::players::flag_help("receiver_x_m")
    )]
    pub receiver_x_m: Option<f64>,
    #[arg(
        long,
        value_name = "M",
        requires = "players",
        allow_hyphen_values = true,
        help = spinlab::players::flag_help("receiver_behind_m")
    )]
    pub receiver_behind_m: Option<f64>,
    #[command(flatten)]
    pub placement: super::placement::PlacementArgs,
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
    super::require_png(args.out.as_deref())?;
    if let (true, Some(set), Some(out)) = (args.placement.placement, &args.set, &args.out) {
        return super::placement::run(&args.placement, set, out);
    }
    if let Some(frames) = &args.frames {
        super::require_folder_of("--frames", frames)?;
        if frames.exists() && !frames.is_dir() {
            return Err(usage(format!(
                "--frames {}: not a folder; accepted a folder (made if missing) for frame_NNNNN.png",
                frames.display()
            )));
        }
    }
    if args.fps.is_some() && args.frames.is_none() {
        return Err(usage(
            "--fps: only with --frames (a single picture has no frame rate)",
        ));
    }
    if let Some(t) = args.time_s {
        if !t.is_finite() || t < 0.0 {
            return Err(usage(format!(
                "--time-s {t}: expected a time of zero or more seconds"
            )));
        }
    }
    let serves = coloured_serves(args)?;
    if args.split && serves.len() > MAX_SPLIT_PANES {
        return Err(usage(format!(
            "--split: {} serves to show; a split view has 1 to {MAX_SPLIT_PANES} panes",
            serves.len()
        )));
    }
    let defaults = PlayerSettings::default();
    let players = PlayerSettings {
        shown: args.players,
        receiver_x_m: args.receiver_x_m.unwrap_or(defaults.receiver_x_m),
        receiver_behind_m: args.receiver_behind_m.unwrap_or(defaults.receiver_behind_m),
    };
    players
        .check(|field| format!("--{}", field.replace('_', "-")))
        .map_err(usage)?;
    let options = SnapshotOptions {
        size_px,
        view: ViewChoice::Named(view),
        time_s: args.time_s,
        ui: args.ui,
        layout: if args.split {
            Layout::Split
        } else {
            Layout::Overlay
        },
        legend: legend_wanted(serves.len(), args.split, args.ui, args.no_legend),
        // (`snapshot_frames` frames every frame for the whole paths itself.)
        frame_whole_paths: false,
        speed_unit: spinlab::ui::units::SpeedUnit::Kmh,
        players,
        caption: args.caption,
    };
    let result = match (&args.frames, &args.out) {
        (Some(directory), _) => {
            let fps = args.fps.unwrap_or(DEFAULT_FPS);
            let progress = super::progress::Progress::start("frames");
            snapshot_frames(
                &serves,
                &options,
                directory,
                fps,
                args.force,
                &mut |done, count| progress.at(done, count),
            )
            .map(|n| {
                // The bar off the line before the summary takes it.
                drop(progress);
                eprintln!(
                    "spinlab: {n} frames at {fps} fps in {}",
                    directory.display()
                );
            })
        }
        (None, Some(out)) => picture_to_file(&serves, &options, out),
        (None, None) => Err(SnapshotError::Serve("--out or --frames is required".into())),
    };
    match result {
        Ok(()) => Ok(()),
        Err(error @ (SnapshotError::Size { .. } | SnapshotError::Refused(_))) => {
            Err(usage(error.to_string()))
        }
        // Stopped by Ctrl+C or SIGTERM between two frames: the status of SIGINT, 128 + 2.
        Err(SnapshotError::Interrupted(message)) => {
            eprintln!("spinlab: {message}");
            std::process::exit(130);
        }
        // Within the adapter's size limit but more than its memory holds: name the size.
        // A size, like every refused size, is the request's fault: exit 2.
        Err(error) if error.to_string().contains("Out of Memory") => Err(usage(format!(
            "--size {}: the adapter ran out of memory for an image this large ({error}); \
             accepted sizes its memory holds, e.g. up to 3840x2160",
            args.size
        ))),
        // Name the flag, and what it accepts.
        Err(error @ SnapshotError::Write { .. }) => Err(super::unwritable(
            if args.frames.is_some() {
                "--frames"
            } else {
                "--out"
            },
            error,
        )),
        // The library's messages name the file or the adapter already.
        Err(error) => Err(error.into()),
    }
}

fn picture_to_file(
    serves: &[ColouredServe],
    options: &SnapshotOptions,
    out: &std::path::Path,
) -> Result<(), SnapshotError> {
    spinlab::snapshot::check_picture_size(options.size_px)?;
    let start = std::time::Instant::now();
    let simulated = simulate_coloured(serves)?;
    log::debug!(
        "{} serves simulated in {:.1} ms",
        serves.len(),
        ms_since(start)
    );
    let start = std::time::Instant::now();
    let mut snapshotter = Snapshotter::new()?;
    log::debug!("renderer ready in {:.1} ms", ms_since(start));
    let start = std::time::Instant::now();
    let picture = snapshotter.render(&simulated, options)?;
    log::debug!(
        "{}x{} picture drawn in {:.1} ms",
        options.size_px[0],
        options.size_px[1],
        ms_since(start)
    );
    write_png_atomic(out, &picture)?;
    log::debug!("written to {}", out.display());
    Ok(())
}

fn ms_since(start: std::time::Instant) -> f64 {
    start.elapsed().as_secs_f64() * 1e3
}

/// The serves to draw with their colours: the set's visible serves (flags on top of each),
/// or the presets / serve file in the palette's order.
fn coloured_serves(args: &SnapshotArgs) -> anyhow::Result<Vec<ColouredServe>> {
    let Some(path) = &args.set else {
        // One trail colour each, never two serves alike.
        let colours = spinlab::render::palette::TRAIL_COLOURS_SRGB.len();
        if args.serve.preset.len() > colours {
            return Err(usage(format!(
                "--preset: given {} times; a picture draws 1 to {colours} presets, one per trail \
                 colour (a serve set, --set, takes up to {} serves in colours of its own)",
                args.serve.preset.len(),
                spinlab::serve_set::MAX_SET_SERVES
            )));
        }
        let serves = args.serve.serves()?;
        return Ok(serves
            .into_iter()
            .enumerate()
            .map(|(i, s)| ColouredServe {
                serve: s,
                colour_srgb: spinlab::render::palette::trail_colour_srgb(i),
                tracked: None,
            })
            .collect());
    };
    // A set file that cannot be read (missing, a directory, not UTF-8) is input too.
    let set = spinlab::serve_set::load(path).map_err(|e| usage(format!("--set {e}")))?;
    let flags = args.serve.flag_layer()?;
    let serves: Vec<ColouredServe> = set
        .serves
        .iter()
        .enumerate()
        .filter(|(_, s)| s.visible)
        .map(|(i, s)| {
            // The set's serves were checked as they loaded: what fails here is the set's
            // serve with the flags on top.
            let serve = resolve(&[s.layer.clone(), flags.clone()]).map_err(|e| {
                usage(format!(
                    "--set {}: serve {} with the flags given: {e}",
                    path.display(),
                    i + 1
                ))
            })?;
            Ok(ColouredServe {
                serve,
                colour_srgb: s.colour_srgb,
                tracked: s.tracked.clone(),
            })
        })
        .collect::<anyhow::Result<_>>()?;
    if serves.is_empty() {
        return Err(usage(format!(
            "--set {}: no visible serve (set visible = true on one)",
            path.display()
        )));
    }
    Ok(serves)
}

/// Whether a snapshot draws legends over its view: over each split pane, and over the overlay
/// of several serves unless `--ui`'s panel already lists them; never with `--no-legend`.
fn legend_wanted(serves: usize, split: bool, ui: bool, no_legend: bool) -> bool {
    !no_legend && (split || (serves > 1 && !ui))
}

#[cfg(test)]
mod tests {
    use super::legend_wanted;

    #[test]
    fn the_overlay_legend_is_left_to_the_panel_with_ui() {
        // Several serves in one view: a legend, unless the panel lists them.
        assert!(legend_wanted(3, false, false, false));
        assert!(!legend_wanted(3, false, true, false));
        // Split panes keep theirs (the panel does not say which pane is which).
        assert!(legend_wanted(3, true, true, false));
        // One serve in one view needs none; --no-legend wins.
        assert!(!legend_wanted(1, false, false, false));
        assert!(!legend_wanted(3, true, false, true));
    }
}
