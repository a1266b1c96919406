//! The service-window map flown where it matters: a coarse grid first, then every cell of
//! each block whose corners disagree; a flown block's edges are shared with its neighbours,
//! a band into each of them, and a neighbour whose band shows another outcome than its
//! corners is crossed by the boundary and flown too, and so on along the boundary until every
//! block left agrees with its corners and its flown edges; those take their corners' outcome
//! without being flown. Most of a map is deep inside one region (in,
//! long, wide, net), so only the boundaries are flown.
//!
//! The outcomes equal the full map's cell by cell on every preset and on randomized serves
//! (tests/service_window.rs); a region smaller than a block that touches no flown cell (an
//! island inside another region, between four coarse points) would be missed: none of the
//! presets' or the randomized serves' maps has one. Cells not
//! flown carry no landing point, margin or clearance.
//!
//! The seed model's stepping is flown whole: its fixed steps scatter single cells of one
//! outcome inside another (a landing jumps by a few centimetres from one launch to the next),
//! islands no coarse grid can find.

use glam::DVec3;

use super::map::{Cell, WindowGrid, WindowMap};
use crate::analysis::watch::Watch;
use crate::physics::{BoxSide, LaunchAngles, Model, SimError};

/// Cells between two coarse points of the adaptive map.
pub const COARSE_STEP: usize = 4;

/// The coarse rows (or columns) of an `n`-cell side: every [`COARSE_STEP`]th and the last.
fn coarse_lines(n: usize) -> Vec<usize> {
    let mut lines: Vec<usize> = (0..n).step_by(COARSE_STEP).collect();
    if lines.last() != Some(&(n - 1)) {
        lines.push(n - 1);
    }
    lines
}

/// The map of `grid` with the outcomes of [`super::compute_map`], flying only the cells
/// near a boundary (see the module documentation), split across `threads` threads.
pub fn compute_map_adaptive(
    position_m: DVec3,
    angles: LaunchAngles,
    model: &Model,
    grid: WindowGrid,
    threads: usize,
    watch: &dyn Watch,
) -> Result<WindowMap, SimError> {
    super::check_grid(grid.n)?;
    if model.stepping == crate::physics::Stepping::Seed {
        return super::compute_map_watched(position_m, angles, model, grid, threads, watch);
    }
    let n = grid.n;
    let mut known: Vec<Option<Cell>> = vec![None; n * n];
    let fly = |indices: Vec<usize>, known: &mut Vec<Option<Cell>>| -> Result<(), SimError> {
        let cells = super::fly_cells(position_m, angles, model, grid, &indices, threads, watch)?;
        for (i, cell) in indices.into_iter().zip(cells) {
            known[i] = Some(cell);
        }
        Ok(())
    };
    let lines = coarse_lines(n);
    let coarse: Vec<usize> = lines
        .iter()
        .flat_map(|&r| lines.iter().map(move |&c| r * n + c))
        .collect();
    fly(coarse, &mut known)?;
    // Blocks between consecutive coarse lines; their cells include both edges.
    let blocks = lines.len() - 1;
    let cells_of = |bi: usize, bj: usize| {
        let (r0, r1) = (lines[bi], lines[bi + 1]);
        let (c0, c1) = (lines[bj], lines[bj + 1]);
        (r0..=r1).flat_map(move |r| (c0..=c1).map(move |c| r * n + c))
    };
    let corner = |known: &[Option<Cell>], bi: usize, bj: usize| {
        known[lines[bi] * n + lines[bj]].map(|c| c.outcome)
    };
    let mut to_fly = vec![false; blocks * blocks];
    for bi in 0..blocks {
        for bj in 0..blocks {
            let corners = [
                corner(&known, bi, bj),
                corner(&known, bi + 1, bj),
                corner(&known, bi, bj + 1),
                corner(&known, bi + 1, bj + 1),
            ];
            if corners.iter().any(|c| *c != corners[0]) {
                to_fly[bi * blocks + bj] = true;
            }
        }
    }
    let mut flown = vec![false; blocks * blocks];
    loop {
        let mut wanted: Vec<usize> = Vec::new();
        for b in 0..blocks * blocks {
            if to_fly[b] && !flown[b] {
                flown[b] = true;
                wanted.extend(cells_of(b / blocks, b % blocks).filter(|&i| known[i].is_none()));
            }
        }
        if wanted.is_empty() {
            break;
        }
        wanted.sort_unstable();
        wanted.dedup();
        fly(wanted, &mut known)?;
        // A block left to be filled whose edge (flown with a neighbour) shows another outcome
        // than its corners is crossed by a boundary: fly it too.
        for (b, fly_it) in to_fly.iter_mut().enumerate() {
            if *fly_it {
                continue;
            }
            let (bi, bj) = (b / blocks, b % blocks);
            let fill = corner(&known, bi, bj);
            *fly_it = cells_of(bi, bj).any(|i| known[i].is_some_and(|c| Some(c.outcome) != fill));
        }
    }
    // The rest takes its block's outcome.
    for (b, _) in flown.iter().enumerate().filter(|(_, flown)| !**flown) {
        let (bi, bj) = (b / blocks, b % blocks);
        let Some(outcome) = corner(&known, bi, bj) else {
            continue;
        };
        for i in cells_of(bi, bj) {
            if known[i].is_none() {
                known[i] = Some(Cell {
                    outcome,
                    landing_m: None,
                    margin_mm: None,
                    net_clearance_m: None,
                });
            }
        }
    }
    let cells = known
        .into_iter()
        .map(|c| {
            c.ok_or_else(|| {
                SimError::Input(crate::physics::InputError::new(
                    "grid",
                    n.to_string(),
                    "a cell the adaptive map neither flew nor filled (a bug)",
                ))
            })
        })
        .collect::<Result<Vec<Cell>, SimError>>()?;
    Ok(WindowMap {
        grid,
        cells,
        box_side: BoxSide::for_server_x(position_m.x),
    })
}
