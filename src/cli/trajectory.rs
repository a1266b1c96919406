//! `spinlab trajectory`: one serve's states as CSV.

use std::io::Write;

use clap::Args;

use super::ServeArgs;
use spinlab::physics::{simulate, Trajectory};

/// Flags of `spinlab trajectory`.
#[derive(Args, Debug)]
pub struct TrajectoryArgs {
    #[command(flatten)]
    pub serve: ServeArgs,
    /// Keep grid rows every N ms (event rows are always kept).
    #[arg(long, value_name = "N", default_value_t = 10, value_parser = clap::value_parser!(u32).range(1..=10_000))]
    pub every_ms: u32,
}

pub fn run(args: &TrajectoryArgs) -> anyhow::Result<()> {
    let serve = args.serve.single()?;
    let trajectory = simulate(&serve.spec, &serve.model)?;
    let stdout = std::io::stdout();
    let mut out = std::io::BufWriter::new(stdout.lock());
    write_csv(&mut out, &trajectory, args.every_ms)?;
    out.flush()?;
    Ok(())
}

/// Writes the CSV header and rows: step-grid rows at multiples of `every_ms` plus every event.
pub fn write_csv(
    out: &mut impl Write,
    trajectory: &Trajectory,
    every_ms: u32,
) -> std::io::Result<()> {
    writeln!(out, "t,x,y,z,vx,vy,vz,wx,wy,wz,phase")?;
    let every_us = i64::from(every_ms) * 1000;
    for s in &trajectory.samples {
        let t_us = (s.t_s * 1e6).round() as i64;
        if !s.event && t_us % every_us != 0 {
            continue;
        }
        // Times are on a µs-exact grid or located to < 1 µs: 9 decimals lose nothing.
        let t = (s.t_s * 1e9).round() / 1e9;
        let (p, v, w) = (s.position_m, s.velocity_mps, s.spin_rad_s);
        writeln!(
            out,
            "{t},{},{},{},{},{},{},{},{},{},{}",
            p.x, p.y, p.z, v.x, v.y, v.z, w.x, w.y, w.z, s.phase
        )?;
    }
    Ok(())
}
