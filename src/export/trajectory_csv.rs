//! Trajectories as CSV: `t,x,y,z,vx,vy,vz,wx,wy,wz,phase` (SI, ω physical), step-grid rows
//! every N ms plus every event row, optionally led by a `serve` column naming the serve.

use std::io::Write;

use crate::physics::Trajectory;

use super::csv_field;

/// The columns of `spinlab trajectory`.
pub const TRAJECTORY_COLUMNS: &str = "t,x,y,z,vx,vy,vz,wx,wy,wz,phase";

/// Writes the rows of `trajectory` (no header): the first step-grid row at or after each
/// multiple of `every_ms` plus every event row; each row starts with `serve` and a comma when one is given.
pub fn write_trajectory_csv(
    out: &mut dyn Write,
    trajectory: &Trajectory,
    every_ms: u32,
    serve: Option<&str>,
) -> std::io::Result<()> {
    let every_us = i64::from(every_ms.max(1)) * 1000;
    let lead = serve
        .map(|s| format!("{},", csv_field(s)))
        .unwrap_or_default();
    // The first grid row at or after each multiple of N ms: exactly the multiples when the
    // step divides N, every row when the step is N or longer.
    let mut next_due_us = 0;
    for s in &trajectory.samples {
        let t_us = (s.t_s * 1e6).round() as i64;
        if !s.event {
            if t_us < next_due_us {
                continue;
            }
            next_due_us = (t_us.div_euclid(every_us) + 1) * every_us;
        }
        // Times are on a µs-exact grid or located to < 1 µs: 9 decimals lose nothing.
        let t = (s.t_s * 1e9).round() / 1e9;
        let (p, v, w) = (s.position_m, s.velocity_mps, s.spin_rad_s);
        writeln!(
            out,
            "{lead}{t},{},{},{},{},{},{},{},{},{},{}",
            p.x, p.y, p.z, v.x, v.y, v.z, w.x, w.y, w.z, s.phase
        )?;
    }
    Ok(())
}

/// Several serves' trajectories in one CSV with a leading `serve` column.
pub fn serves_csv(serves: &[(&str, &Trajectory)], every_ms: u32) -> String {
    let mut out = Vec::new();
    // Writing into a Vec cannot fail.
    let _ = writeln!(out, "serve,{TRAJECTORY_COLUMNS}");
    for (name, trajectory) in serves {
        let _ = write_trajectory_csv(&mut out, trajectory, every_ms, Some(name));
    }
    String::from_utf8_lossy(&out).into_owned()
}
