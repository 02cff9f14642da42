//! The per-sample terrain term's inner loop (`Tc` of [`super::PathProblem::terms`]).

use super::tally::{Samples, BLOCK};
use crate::terrain::Grid;

/// The skip thresholds of [`violations`]: a sample with `field.0 < z < field.1` is clear of the
/// whole field; one with `max + tile.0 < z < min + tile.1` (its tile's lowest and highest node)
/// is clear of its tile. Both include the rounding tolerance.
pub(super) struct Skip {
    pub field: (f64, f64),
    pub tile: (f64, f64),
}

/// Count and total depth of the clearance and ceiling violations of `pts` on `field`, skipping
/// the lookup of the samples `skip` proves clear (a separate function: its loop then keeps
/// everything in registers). Every sample is located first, in one loop that runs on several
/// samples per instruction.
#[inline(never)]
pub(super) fn violations(
    field: &Grid,
    pts: Samples<'_>,
    clearance: f64,
    ceiling: f64,
    skip: &Skip,
    located: &mut Located,
) -> (u32, f64) {
    let tiles = field.tiles();
    let (mut n, mut depth) = (0u32, 0.0);
    let [xs, ys, zs] = pts;
    let Located { cells, fractions } = located;
    field.locate_all(xs, ys, cells, fractions);
    let (zs, cells, fractions) = (&zs[..xs.len()], &cells[..xs.len()], &fractions[..xs.len()]);
    for i in 0..xs.len() {
        let z = zs[i];
        if z > skip.field.0 && z < skip.field.1 {
            continue;
        }
        let ([r, c], [fx, fy]) = (cells[i], fractions[i]);
        let [low, high] = tiles.range(r, c);
        if z > high + skip.tile.0 && z < low + skip.tile.1 {
            continue;
        }
        let h = field.interpolate(r, c, fx, fy);
        let below = h + clearance - z;
        if below > 0.0 {
            n += 1;
            depth += below;
        }
        let above = z - h - ceiling;
        if above > 0.0 {
            n += 1;
            depth += above;
        }
    }
    (n, depth)
}

/// Scratch of [`violations`]: the cell and the fractions of each sample of a block (one per
/// evaluation, so it is zeroed once per evaluation, not once per block).
pub(super) struct Located {
    cells: [[usize; 2]; BLOCK],
    fractions: [[f64; 2]; BLOCK],
}

impl Located {
    pub fn new() -> Self {
        Self {
            cells: [[0; 2]; BLOCK],
            fractions: [[0.0; 2]; BLOCK],
        }
    }
}
