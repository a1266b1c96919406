//! Aiming: the elevation and azimuth that put a serve's first bounce on a target point.

use glam::{DVec2, DVec3};

use super::first_bounce;
use crate::physics::{Launch, LaunchAngles, Model, ServeSpec, SimError, Trajectory};

/// A solved aim.
#[derive(Clone, Debug)]
pub struct Aim {
    /// Elevation (degrees).
    pub elevation_deg: f64,
    /// Azimuth (degrees).
    pub azimuth_deg: f64,
    /// Where the centre lands (contact point on the court, m).
    pub landing_m: DVec2,
    /// Distance from the landing point to the target (m).
    pub miss_m: f64,
    /// Newton iterations used.
    pub iterations: u32,
    /// The first-bounce trajectory of the solution.
    pub trajectory: Trajectory,
}

fn landing(
    position_m: DVec3,
    angles: LaunchAngles,
    model: &Model,
    elevation_deg: f64,
    azimuth_deg: f64,
) -> Result<(Option<DVec2>, Trajectory), SimError> {
    let spec = ServeSpec {
        position_m,
        launch: Launch::Angles(LaunchAngles {
            elevation_rad: elevation_deg.to_radians(),
            azimuth_rad: azimuth_deg.to_radians(),
            ..angles
        }),
    };
    let t = first_bounce(&spec, model)?;
    Ok((t.first_bounce().map(|b| b.position_m.truncate()), t))
}

/// Newton's method on (elevation, azimuth) with a finite-difference Jacobian, from an aim
/// straight at the target. Returns the best aim found (check `miss_m`: it is below
/// `tolerance_m` when the target is reachable).
pub fn solve_aim(
    position_m: DVec3,
    angles: LaunchAngles,
    model: &Model,
    target_m: DVec2,
    tolerance_m: f64,
) -> Result<Aim, SimError> {
    let to_target = target_m - position_m.truncate();
    let mut az = to_target.x.atan2(to_target.y).to_degrees();
    let mut el = -(position_m.z / to_target.length().max(1.0))
        .atan()
        .to_degrees()
        * 0.5;
    let mut best: Option<Aim> = None;
    for iteration in 1..=40 {
        let (hit, t) = landing(position_m, angles, model, el, az)?;
        let Some(hit) = hit else {
            // Into the net or never landing: lift the aim and try again.
            el += 1.0;
            continue;
        };
        let miss = hit - target_m;
        let candidate = Aim {
            elevation_deg: el,
            azimuth_deg: az,
            landing_m: hit,
            miss_m: miss.length(),
            iterations: iteration,
            trajectory: t,
        };
        if best.as_ref().is_none_or(|b| candidate.miss_m < b.miss_m) {
            best = Some(candidate);
        }
        if miss.length() < tolerance_m {
            break;
        }
        let h = 1e-4;
        let (de, _) = landing(position_m, angles, model, el + h, az)?;
        let (da, _) = landing(position_m, angles, model, el, az + h)?;
        let (Some(de), Some(da)) = (de, da) else {
            el += 0.5;
            continue;
        };
        let j_el = (de - hit) / h;
        let j_az = (da - hit) / h;
        let det = j_el.x * j_az.y - j_az.x * j_el.y;
        if det.abs() < 1e-12 {
            break;
        }
        // Solve J · (d_el, d_az) = −miss.
        let d_el = (-miss.x * j_az.y + miss.y * j_az.x) / det;
        let d_az = (-j_el.x * miss.y + j_el.y * miss.x) / det;
        el += d_el.clamp(-5.0, 5.0);
        az += d_az.clamp(-10.0, 10.0);
        el = el.clamp(-89.0, 89.0);
        az = az.clamp(-89.0, 89.0);
    }
    best.ok_or(SimError::Input(crate::physics::InputError::new(
        "target",
        format!("({}, {})", target_m.x, target_m.y),
        "a point the serve can reach",
    )))
}
