//! `spinlab snapshot --set SET.toml --placement --out map.png`: the placement chart of a set's
//! serves (all of them, visible or not, as the filters choose; see
//! [`spinlab::charts::placement`]).

use std::path::Path;

use clap::Args;
use glam::DVec2;
use spinlab::analysis::placement::{Placed, ServeFilter, Summary};
use spinlab::charts::placement::{draw, ColourBy};
use spinlab::tracking::CourtSide;

use super::usage;

/// Flags of the placement chart.
#[derive(Args, Debug)]
pub struct PlacementArgs {
    /// With --set: draw the placement chart instead (every serve's first bounce on the
    /// service boxes, tracked where the serve has tracked points, with the count, median
    /// speed and shares wide / body / T); --size and the view flags do not apply.
    #[arg(long, requires = "set", conflicts_with_all = ["frames", "split", "ui", "time_s"])]
    pub placement: bool,
    /// With --placement: only this server's serves (a tracked serve's `server`).
    #[arg(long, value_name = "ID", requires = "placement")]
    pub server: Option<String>,
    /// With --placement: only first (1) or second (2) serves.
    #[arg(long, value_name = "1|2", requires = "placement", value_parser = |t: &str| super::whole_number(t, 1, 2, " (first or second serve)"))]
    pub serve_number: Option<u32>,
    /// With --placement: only serves into this court.
    #[arg(long, value_name = "deuce|ad", requires = "placement", value_parser = super::import::side)]
    pub side: Option<CourtSide>,
    /// With --placement: colour the dots by speed or by serve number.
    #[arg(long, value_name = "speed|serve-number", requires = "placement", value_parser = |t: &str| match t { "speed" => Ok(ColourBy::Speed), "serve-number" => Ok(ColourBy::ServeNumber), _ => Err(format!("'{t}': accepted speed or serve-number")) })]
    pub colour_by: Option<ColourBy>,
}

/// Draws the chart of the set in `set_path` into `out`.
pub fn run(args: &PlacementArgs, set_path: &Path, out: &Path) -> anyhow::Result<()> {
    let set = spinlab::serve_set::load(set_path).map_err(|e| usage(format!("--set {e}")))?;
    let filter = ServeFilter {
        server: args.server.clone(),
        serve_number: args.serve_number.map(|n| n as u8),
        side: args.side,
    };
    let mut placed = Vec::new();
    for (index, serve) in set.serves.iter().enumerate() {
        if !filter.admits(serve.tracked.as_ref()) {
            continue;
        }
        // A serve without a tracked bounce is placed where its path bounces.
        let simulated = || -> anyhow::Result<(Option<DVec2>, f64)> {
            let named = serve.resolve()?;
            let trajectory = spinlab::physics::simulate(&named.spec, &named.model)?;
            let bounce = trajectory.first_bounce().map(|b| b.position_m.truncate());
            let speed = trajectory
                .samples
                .first()
                .map_or(0.0, |s| s.velocity_mps.length());
            Ok((bounce, speed))
        };
        let tracked = serve.tracked.as_ref();
        let (bounce, speed) = match tracked {
            Some(t) if t.bounce_m.is_some() => (None, t.speed_mps),
            _ => simulated()?,
        };
        placed.extend(Placed::of_serve(index, tracked, bounce, speed));
    }
    if placed.is_empty() {
        return Err(usage(format!(
            "--set {}: no serve passes the filters (--server, --serve-number, --side)",
            set_path.display()
        )));
    }
    let name = set_path
        .file_stem()
        .map_or_else(String::new, |s| s.to_string_lossy().into_owned());
    let summary = Summary::of(&placed);
    let canvas = draw(
        &placed,
        args.colour_by.unwrap_or_default(),
        &format!("placement: {name} ({} serves)", summary.count),
    );
    spinlab::snapshot::png::write_rgba_png_atomic(out, canvas.size_px, &canvas.rgba)
        .map_err(|error| super::unwritable("--out", error))?;
    say!(
        "placement of {} serves written to {}",
        summary.count,
        out.display()
    )?;
    say!("  {}", summary.box_line(CourtSide::Deuce))?;
    say!("  {}", summary.box_line(CourtSide::Ad))?;
    Ok(())
}
