//! The per-sample terrain term's inner loop (`Tc` of [`super::PathProblem::terms`]).

use super::tally::Samples;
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
/// everything in registers).
#[inline(never)]
pub(super) fn violations(
    field: &Grid,
    pts: Samples<'_>,
    clearance: f64,
    ceiling: f64,
    skip: &Skip,
) -> (u32, f64) {
    let tiles = field.tiles();
    let (mut n, mut depth) = (0u32, 0.0);
    let [xs, ys, zs] = pts;
    let (ys, zs) = (&ys[..xs.len()], &zs[..xs.len()]);
    for i in 0..xs.len() {
        let z = zs[i];
        if z > skip.field.0 && z < skip.field.1 {
            continue;
        }
        let (r, c, fx, fy) = field.locate(xs[i], ys[i]);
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
