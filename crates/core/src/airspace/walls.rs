//! A proof that no flyable path exists: full-height zones (floor at or below the box bottom, ceiling
//! at or above its top) that separate start from goal horizontally.
//!
//! The box floor plan is cut into square-ish cells. A cell is *blocked* when one full-height zone
//! contains all of it: [`Zone::depth_xy`] is 1-Lipschitz, so a depth above the half diagonal at the
//! cell centre puts the whole closed cell strictly inside. Any path's horizontal trace is a
//! continuous curve through cells that share an edge or a corner, each holding a point of the curve
//! that no full-height zone contains, hence not blocked. So when no 8-connected chain of unblocked
//! cells joins the start's cell to the goal's, every path violates a zone: [`walled_off`] is never
//! true for a plannable mission (it may be false for a walled one when the wall is only a union of
//! zones thinner than a cell, and the planner then finds no feasible path the slow way).

use super::Airspace;
use crate::terrain::Extent;
use std::collections::VecDeque;

/// Cells along the longer side.
pub const CELLS: usize = 256;

/// True when full-height zones provably separate `start` from `goal` inside `extent`.
pub fn walled_off(airspace: &Airspace, extent: Extent, start: [f64; 3], goal: [f64; 3]) -> bool {
    let walls: Vec<_> = airspace
        .zones
        .iter()
        .filter(|z| z.full_height(extent.z))
        .collect();
    if walls.is_empty() {
        return false;
    }
    let h = extent.x.max(extent.y) / CELLS as f64;
    let nx = ((extent.x / h).ceil() as usize).max(1);
    let ny = ((extent.y / h).ceil() as usize).max(1);
    let (cx, cy) = (extent.x / nx as f64, extent.y / ny as f64);
    let half_diag = 0.5 * cx.hypot(cy);
    let blocked: Vec<bool> = (0..nx * ny)
        .map(|k| {
            let c = [
                (k % nx) as f64 * cx + 0.5 * cx,
                (k / nx) as f64 * cy + 0.5 * cy,
            ];
            walls.iter().any(|z| z.depth_xy(c) > half_diag)
        })
        .collect();
    let cell = |p: [f64; 3]| {
        let i = ((p[0] / cx) as usize).min(nx - 1);
        let j = ((p[1] / cy) as usize).min(ny - 1);
        i + nx * j
    };
    let (from, to) = (cell(start), cell(goal));
    let mut seen = vec![false; nx * ny];
    let mut queue = VecDeque::from([from]);
    seen[from] = true;
    while let Some(k) = queue.pop_front() {
        if k == to {
            return false;
        }
        let (i, j) = ((k % nx) as isize, (k / nx) as isize);
        for (di, dj) in (-1..=1).flat_map(|a| (-1..=1).map(move |b| (a, b))) {
            let (a, b) = (i + di, j + dj);
            if a < 0 || b < 0 || a >= nx as isize || b >= ny as isize {
                continue;
            }
            let n = a as usize + nx * b as usize;
            if !seen[n] && !blocked[n] {
                seen[n] = true;
                queue.push_back(n);
            }
        }
    }
    true
}
