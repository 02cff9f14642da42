//! The per-sample terrain term's inner loop (`Tc` of [`super::PathProblem::terms`]).

use super::tally::{Samples, BLOCK};
use crate::terrain::{Grid, Located};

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
    scratch: &mut Scratch,
) -> (u32, f64) {
    let tiles = field.tiles();
    let (mut n, mut depth) = (0u32, 0.0);
    let [xs, ys, zs] = pts;
    let Scratch {
        nodes,
        tiles: tile,
        fx,
        fy,
    } = scratch;
    let located = Located {
        nodes: &mut nodes[..],
        tiles: &mut tile[..],
        fx: &mut fx[..],
        fy: &mut fy[..],
    };
    field.locate_all(tiles, xs, ys, located);
    let m = xs.len();
    let (zs, nodes, tile) = (&zs[..m], &nodes[..m], &tile[..m]);
    let (fx, fy) = (&fx[..m], &fy[..m]);
    for i in 0..m {
        let z = zs[i];
        if z > skip.field.0 && z < skip.field.1 {
            continue;
        }
        let [low, high] = tiles.range_at(tile[i]);
        if z > high + skip.tile.0 && z < low + skip.tile.1 {
            continue;
        }
        let h = field.interpolate_at(nodes[i], fx[i], fy[i]);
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

/// Scratch of [`violations`]: where each sample of a block lies ([`Located`]).
pub(super) struct Scratch {
    nodes: [usize; BLOCK],
    tiles: [usize; BLOCK],
    fx: [f64; BLOCK],
    fy: [f64; BLOCK],
}

impl Scratch {
    pub const fn new() -> Self {
        Self {
            nodes: [0; BLOCK],
            tiles: [0; BLOCK],
            fx: [0.0; BLOCK],
            fy: [0.0; BLOCK],
        }
    }
}
