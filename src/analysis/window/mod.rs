//! The service window: the launch angles (elevation × azimuth) that clear the net and land
//! in the box, for one speed, spin and contact point — Brody's "margin for error" of the
//! serve, on the full 3D model.
//!
//! A map is an N×N grid of launches, each flown to its first bounce and called. The sweep
//! runs on the validated stepping with a 10 ms step ([`SWEEP_DT_S`]): the net plane and the
//! contact are located inside the step by Hermite bracketing, an RK4 sub-step from the step's
//! start and Newton (as every validated run), so a landing point depends on the step only
//! through RK4's own error, well under a millimetre here (tests/service_window.rs measures
//! it against dt = 1 ms on every cell). The seed model keeps its own step: its stepping is
//! part of what it is. Rows are split across the machine's cores, and each core steps
//! [`crate::physics::LANES`] serves side by side.

use glam::{DVec2, DVec3};

use super::aim::{solve_aim_watched, Unreachable};
use super::bisect;
use super::watch::{Unwatched, Watch};

mod adaptive;
mod map;
use crate::physics::{
    simulate_batch, BoxSide, Launch, LaunchAngles, Model, ServeSpec, SimError, SimOptions, Stepping,
};
pub use adaptive::{compute_map_adaptive, COARSE_STEP};

/// The step of the sweep on the validated stepping (s).
pub const SWEEP_DT_S: f64 = 0.01;

/// Grid size of `spinlab service-window` by default.
pub const DEFAULT_GRID: usize = 201;

/// Smallest and largest accepted grid sizes.
pub const GRID_RANGE: (usize, usize) = (3, 1001);

/// Serves simulated per batch call: a few lanes' worth.
const BATCH: usize = 16 * crate::physics::LANES;

const SWEEP_OPTIONS: SimOptions = SimOptions {
    stop_at_bounce: 1,
    record_steps: false,
    time_cap_s: 10.0,
};

pub use map::{AimMargin, AngleRange, Cell, Outcome, ServiceWindow, WindowGrid, WindowMap};

/// Refuses a launch whose horizontal direction points away from the net (a raw velocity can
/// say so): the map's launches are angles within ±90° of down the court.
fn check_toward_the_net(azimuth_deg: f64) -> Result<(), SimError> {
    if (-90.0..=90.0).contains(&azimuth_deg) {
        Ok(())
    } else {
        Err(SimError::Input(crate::physics::InputError::new(
            "launch direction",
            format!("azimuth {}°", crate::physics::error::readable(azimuth_deg)),
            "-90 to 90 ° (toward the net, +y)",
        )))
    }
}

/// Refuses a grid size outside [`GRID_RANGE`] (a map needs at least three launches a side).
fn check_grid(n: usize) -> Result<(), SimError> {
    let (lo, hi) = GRID_RANGE;
    if (lo..=hi).contains(&n) {
        Ok(())
    } else {
        Err(SimError::Input(crate::physics::InputError::new(
            "grid",
            n.to_string(),
            format!("{lo} to {hi} launches per side"),
        )))
    }
}

/// The model the sweep flies: the validated stepping with the sweep's step, or the seed's own.
pub fn sweep_model(model: &Model) -> Model {
    match model.stepping {
        Stepping::EventLocated => Model {
            dt_s: SWEEP_DT_S,
            ..model.clone()
        },
        Stepping::Seed => model.clone(),
    }
}

fn spec_at(
    position_m: DVec3,
    angles: LaunchAngles,
    elevation_deg: f64,
    azimuth_deg: f64,
) -> ServeSpec {
    ServeSpec {
        position_m,
        launch: Launch::Angles(LaunchAngles {
            elevation_rad: elevation_deg.to_radians(),
            azimuth_rad: azimuth_deg.to_radians(),
            ..angles
        }),
    }
}

/// The worker threads a sweep uses: the machine's cores.
pub fn default_threads() -> usize {
    std::thread::available_parallelism().map_or(1, |n| n.get())
}

/// Flies every launch of `grid` under `model` exactly as given (no change of step), split
/// across `threads` threads.
pub fn compute_map(
    position_m: DVec3,
    angles: LaunchAngles,
    model: &Model,
    grid: WindowGrid,
    threads: usize,
) -> Result<WindowMap, SimError> {
    compute_map_watched(position_m, angles, model, grid, threads, &Unwatched)
}

/// [`compute_map`], each batch of launches reported to `watch`, which may stop it.
fn compute_map_watched(
    position_m: DVec3,
    angles: LaunchAngles,
    model: &Model,
    grid: WindowGrid,
    threads: usize,
    watch: &dyn Watch,
) -> Result<WindowMap, SimError> {
    check_grid(grid.n)?;
    let all: Vec<usize> = (0..grid.n * grid.n).collect();
    let cells = fly_cells(position_m, angles, model, grid, &all, threads, watch)?;
    Ok(WindowMap {
        grid,
        cells,
        box_side: BoxSide::for_server_x(position_m.x),
    })
}

/// Flies the cells `indices` (row-major: `row * n + column`) of `grid`, in batches split
/// across `threads` threads, each batch reported to `watch` (which may stop it); returns
/// their cells in the order given.
fn fly_cells(
    position_m: DVec3,
    angles: LaunchAngles,
    model: &Model,
    grid: WindowGrid,
    indices: &[usize],
    threads: usize,
    watch: &dyn Watch,
) -> Result<Vec<Cell>, SimError> {
    watch.expect(indices.len() as u64);
    let n = grid.n;
    let spec_of = |i: usize| {
        spec_at(
            position_m,
            angles,
            grid.elevation_deg(i / n),
            grid.azimuth_deg(i % n),
        )
    };
    let empty = Cell {
        outcome: Outcome::Net,
        landing_m: None,
        margin_mm: None,
        net_clearance_m: None,
    };
    let mut cells = vec![empty; indices.len()];
    let chunk = cells.len().div_ceil(threads.max(1)).max(1);
    let failures: Vec<Option<SimError>> = std::thread::scope(|scope| {
        let workers: Vec<_> = cells
            .chunks_mut(chunk)
            .zip(indices.chunks(chunk))
            .map(|(part, wanted)| {
                scope.spawn(move || {
                    // Small batches whose serves are made as they are needed, so the memory
                    // of one batch's runs is reused by the next instead of faulting in fresh
                    // pages for all 40,000.
                    let mut specs = Vec::with_capacity(BATCH);
                    for (out, batch) in part.chunks_mut(BATCH).zip(wanted.chunks(BATCH)) {
                        if watch.stop_asked() {
                            return Some(SimError::Stopped);
                        }
                        specs.clear();
                        specs.extend(batch.iter().map(|&i| spec_of(i)));
                        for (cell, r) in
                            out.iter_mut()
                                .zip(simulate_batch(&specs, model, &SWEEP_OPTIONS))
                        {
                            match r {
                                Ok(t) => *cell = Cell::of(&t),
                                Err(e) => return Some(e),
                            }
                        }
                        watch.advance(out.len() as u64);
                    }
                    None
                })
            })
            .collect();
        workers
            .into_iter()
            .map(|w| {
                w.join()
                    .unwrap_or_else(|panic| std::panic::resume_unwind(panic))
            })
            .collect()
    });
    if let Some(e) = failures.into_iter().flatten().next() {
        return Err(e);
    }
    Ok(cells)
}

/// Angles that cover the box for this serve: from just under the net-skimming elevation to
/// just over the deepest corner, and across both far corners and the near corners the
/// net-skimming path reaches. A slow serve that cannot reach a far corner is covered up to
/// its longest launch toward it (the part of the box it can reach), and the grid's top is
/// then a cap (the `true` returned with the grid): above it lie the lobs. `None` when a far
/// corner is only kept out by the net.
fn covering_grid(
    position_m: DVec3,
    angles: LaunchAngles,
    model: &Model,
    n: usize,
    watch: &dyn Watch,
) -> Result<Option<(WindowGrid, bool)>, SimError> {
    let rect = BoxSide::for_server_x(position_m.x).rect();
    let inset = 0.05;
    let far = [
        DVec2::new(rect.x_min_m + inset, rect.y_max_m - inset),
        DVec2::new(rect.x_max_m - inset, rect.y_max_m - inset),
    ];
    let mut elevations = Vec::new();
    let mut azimuths = Vec::new();
    let mut beyond_reach = false;
    for target in far {
        let solution = solve_aim_watched(position_m, angles, model, target, 1e-3, watch)?;
        // Near enough bounds the grid: the seed model's landings jump by a few centimetres.
        // Beyond reach, the closest launch is the longest toward the corner: the grid runs up
        // to it, and what the serve reaches of the box lies below it.
        if !matches!(
            solution.unreachable,
            None | Some(Unreachable::StepGrid) | Some(Unreachable::BeyondReach)
        ) {
            return Ok(None);
        }
        beyond_reach |= solution.unreachable == Some(Unreachable::BeyondReach);
        let a = solution.aim;
        elevations.push(a.elevation_deg);
        azimuths.push(a.azimuth_deg);
        // The lowest elevation that clears the net at this azimuth, and where it lands.
        let clearance = |elevation: f64| -> Result<f64, SimError> {
            let t = super::first_bounce(
                &spec_at(position_m, angles, elevation, a.azimuth_deg),
                model,
            )?;
            Ok(match t.net {
                Some(net) => net.clearance_m.unwrap_or(0.0),
                None => -1.0,
            })
        };
        let net_elevation = bisect(clearance, a.elevation_deg - 30.0, a.elevation_deg, 1e-6)?
            .unwrap_or(a.elevation_deg - 2.0);
        elevations.push(net_elevation);
        let skim = super::first_bounce(
            &spec_at(position_m, angles, net_elevation + 1e-3, a.azimuth_deg),
            model,
        )?;
        if let Some(b) = skim.first_bounce() {
            let near = DVec2::new(target.x, b.position_m.y.max(rect.y_min_m) + inset);
            let s = solve_aim_watched(position_m, angles, model, near, 1e-3, watch)?;
            azimuths.push(s.aim.azimuth_deg);
        }
    }
    let range = |v: &[f64]| AngleRange {
        min_deg: v.iter().copied().fold(f64::INFINITY, f64::min),
        max_deg: v.iter().copied().fold(f64::NEG_INFINITY, f64::max),
    };
    let grid = WindowGrid {
        elevation: range(&elevations).padded(0.12, 0.05),
        azimuth: range(&azimuths).padded(0.12, 0.1),
        n,
    };
    Ok(Some((grid, beyond_reach)))
}

/// The grid around the serve's own aim, for a serve whose box is out of reach.
fn grid_around_aim(aim_deg: (f64, f64), n: usize) -> WindowGrid {
    WindowGrid {
        elevation: AngleRange {
            min_deg: aim_deg.0 - 5.0,
            max_deg: aim_deg.0 + 5.0,
        },
        azimuth: AngleRange {
            min_deg: aim_deg.1 - 10.0,
            max_deg: aim_deg.1 + 10.0,
        },
        n,
    }
}

/// The service window of a serve on an `n`×`n` grid that covers its box, flown on the sweep
/// model ([`sweep_model`]) with `threads` threads.
pub fn service_window(
    spec: &ServeSpec,
    model: &Model,
    n: usize,
    threads: usize,
) -> Result<ServiceWindow, SimError> {
    service_window_watched(spec, model, n, threads, &Unwatched)
}

/// [`service_window`] with its map flown only along its boundaries
/// ([`compute_map_adaptive`]: the same outcomes in every cell; the cells inside a region
/// carry no landing point): what the window's panel shows, recomputed at every slider step.
pub fn service_window_adaptive(
    spec: &ServeSpec,
    model: &Model,
    n: usize,
    threads: usize,
) -> Result<ServiceWindow, SimError> {
    window_of(spec, model, n, threads, &Unwatched, MapFlight::Adaptive)
}

/// How a map's cells are flown.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum MapFlight {
    /// Every launch.
    Full,
    /// Only along the boundaries ([`compute_map_adaptive`]).
    Adaptive,
}

/// [`service_window`] with its launches reported to `watch`, which may stop it
/// ([`SimError::Stopped`]).
pub fn service_window_watched(
    spec: &ServeSpec,
    model: &Model,
    n: usize,
    threads: usize,
    watch: &dyn Watch,
) -> Result<ServiceWindow, SimError> {
    window_of(spec, model, n, threads, watch, MapFlight::Full)
}

fn window_of(
    spec: &ServeSpec,
    model: &Model,
    n: usize,
    threads: usize,
    watch: &dyn Watch,
    flight: MapFlight,
) -> Result<ServiceWindow, SimError> {
    spec.check()?;
    model.check()?;
    check_grid(n)?;
    let fast = sweep_model(model);
    let angles = spec.launch.angles();
    let fly = match flight {
        MapFlight::Full => compute_map_watched,
        MapFlight::Adaptive => compute_map_adaptive,
    };
    let map_of = |grid: WindowGrid| fly(spec.position_m, angles, &fast, grid, threads, watch);
    check_toward_the_net(angles.azimuth_rad.to_degrees())?;
    let aim_deg = (
        angles.elevation_rad.to_degrees(),
        angles.azimuth_rad.to_degrees(),
    );
    let (mut grid, top_capped) = covering_grid(spec.position_m, angles, &fast, n, watch)?
        .unwrap_or_else(|| (grid_around_aim(aim_deg, n), false));
    let mut map = map_of(grid)?;
    // The corners bound the window for every serve tried; should spin bend it past the
    // grid anyway, widen that side and fly again.
    for _ in 0..3 {
        let [low, mut high, left, right] = map.touches_edge();
        // A slow serve's longest launch tops the grid: higher ones are lobs.
        high &= !top_capped;
        if !(low || high || left || right) {
            break;
        }
        let (el, az) = (
            grid.elevation.span_deg() * 0.5,
            grid.azimuth.span_deg() * 0.5,
        );
        grid.elevation.min_deg -= if low { el } else { 0.0 };
        grid.elevation.max_deg += if high { el } else { 0.0 };
        grid.azimuth.min_deg -= if left { az } else { 0.0 };
        grid.azimuth.max_deg += if right { az } else { 0.0 };
        map = map_of(grid)?;
    }
    let outcome_at = |elevation: f64, azimuth: f64| -> Result<Outcome, SimError> {
        let t = super::first_bounce(&spec_at(spec.position_m, angles, elevation, azimuth), &fast)?;
        Ok(Outcome::of(&t.call))
    };
    let aim_outcome = outcome_at(aim_deg.0, aim_deg.1)?;
    let margin = if aim_outcome == Outcome::In {
        let steps = (
            grid.elevation.span_deg() / (n - 1) as f64,
            grid.azimuth.span_deg() / (n - 1) as f64,
        );
        let edge = |d_el: f64, d_az: f64| -> Result<(f64, Outcome), SimError> {
            edge_distance(|s| outcome_at(aim_deg.0 + s * d_el, aim_deg.1 + s * d_az))
        };
        let (down, down_fault) = edge(-steps.0, 0.0)?;
        let (up, up_fault) = edge(steps.0, 0.0)?;
        let (left, left_fault) = edge(0.0, -steps.1)?;
        let (right, right_fault) = edge(0.0, steps.1)?;
        Some(AimMargin {
            elevation_down_deg: down * steps.0,
            elevation_up_deg: up * steps.0,
            azimuth_left_deg: left * steps.1,
            azimuth_right_deg: right * steps.1,
            faults: [down_fault, up_fault, left_fault, right_fault],
        })
    } else {
        None
    };
    Ok(ServiceWindow {
        map,
        aim_deg,
        aim_outcome,
        margin,
        sweep_dt_s: fast.dt_s,
    })
}

/// How many unit steps (grid cells) from 0 the outcome stays `In`, bisected to 1e-4 of a
/// step, and the outcome beyond. Walks one cell at a time so that a thin fault band is not
/// stepped over; gives up at 10,000 cells.
fn edge_distance(
    mut outcome: impl FnMut(f64) -> Result<Outcome, SimError>,
) -> Result<(f64, Outcome), SimError> {
    let mut inside = 0.0;
    let step = 1.0;
    let mut outside = None;
    while inside < 10_000.0 {
        let o = outcome(inside + step)?;
        if o != Outcome::In {
            outside = Some((inside + step, o));
            break;
        }
        inside += step;
    }
    let Some((mut out, mut fault)) = outside else {
        return Ok((inside, Outcome::In));
    };
    while out - inside > 1e-4 {
        let mid = 0.5 * (inside + out);
        let o = outcome(mid)?;
        if o == Outcome::In {
            inside = mid;
        } else {
            out = mid;
            fault = o;
        }
    }
    Ok((inside, fault))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_nearest_cell_rounds_and_clamps() {
        let grid = WindowGrid {
            elevation: AngleRange {
                min_deg: -8.0,
                max_deg: -6.0,
            },
            azimuth: AngleRange {
                min_deg: -10.0,
                max_deg: 0.0,
            },
            n: 11,
        };
        // Elevation step 0.2°, azimuth step 1°.
        assert_eq!(grid.nearest_cell(-7.01, -4.4), (5, 6));
        assert_eq!(grid.nearest_cell(-9.0, 3.0), (0, 10));
        assert_eq!(grid.elevation_deg(5), -7.0);
    }
}
