//! `spinlab trajectory`: one serve's states as CSV.

use std::io::Write;

use clap::Args;

use super::ServeArgs;
use spinlab::export::{write_trajectory_csv, TRAJECTORY_COLUMNS};
use spinlab::physics::{simulate, Trajectory};

/// Flags of `spinlab trajectory`.
#[derive(Args, Debug)]
pub struct TrajectoryArgs {
    #[command(flatten)]
    pub serve: ServeArgs,
    /// Keep a grid row every N ms, 1 to 10000: the first at or after each multiple of N (event
    /// rows are always kept).
    #[arg(long, value_name = "N", default_value_t = 10, value_parser = every_ms,
          allow_hyphen_values = true)]
    pub every_ms: u32,
}

fn every_ms(text: &str) -> Result<u32, String> {
    super::whole_number(text, 1, 10_000, " ms")
}

pub fn run(args: &TrajectoryArgs) -> anyhow::Result<()> {
    let serve = args.serve.single()?;
    let trajectory = simulate(&serve.spec, &serve.model)?;
    let stdout = std::io::stdout();
    let mut out = std::io::BufWriter::new(stdout.lock());
    write_csv(&mut out, &trajectory, args.every_ms).map_err(super::output_error)?;
    out.flush().map_err(super::output_error)?;
    Ok(())
}

/// Writes the CSV header and rows: a step-grid row every `every_ms` plus every event.
pub fn write_csv(
    out: &mut impl Write,
    trajectory: &Trajectory,
    every_ms: u32,
) -> std::io::Result<()> {
    writeln!(out, "{TRAJECTORY_COLUMNS}")?;
    write_trajectory_csv(out, trajectory, every_ms, None)
}
