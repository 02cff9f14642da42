//! Route seeding: a coarse A* search over a 3D lattice of the free space above terrain + clearance,
//! shortened by string pulling and fitted to control points. It gives the optimizer a feasible
//! corridor, so that runs do not differ in *which way round the peaks* they go.
//!
//! Lattice: 32 cells along the longer horizontal side, 16 altitude levels from 0 to a little above
//! the highest of the terrain and the end points. A node is free when it is `margin` above terrain +
//! clearance on the fast field; edges are checked lazily when a node is expanded, by sampling the
//! segment every quarter cell. Start and goal connect to the lattice through checked segments; an
//! end point nearer the ground than the lattice's clearance first climbs straight up to it.

mod fit;
mod free;
mod search;

pub use fit::interpolating;
pub use free::{FreeSpace, TerrainBound};

use search::{Checks, Lattice};
use uavplan_core::airspace::Airspace;
use uavplan_core::geom::{dist, lerp, polyline_length};
use uavplan_core::terrain::{Extent, Grid};

/// Corridors an alternative route should stay away from: lattice edges ending within `radius_cells`
/// cells (horizontally) of any of `routes` cost `1 + penalty` times their length.
#[derive(Clone, Copy)]
pub struct Avoid<'a> {
    /// Polylines found before.
    pub routes: &'a [Vec<[f64; 3]>],
    /// Tube radius in lattice cells.
    pub radius_cells: f64,
    /// Extra cost factor inside the tube.
    pub penalty: f64,
}

impl Avoid<'_> {
    /// No corridor to avoid.
    pub const NONE: Avoid<'static> = Avoid {
        routes: &[],
        radius_cells: 0.0,
        penalty: 0.0,
    };
    /// Cost factor of an edge ending at `p` (cell size `h`): the tube is not penalised within one
    /// cell more than its radius of the end points `ends`, which every route shares.
    fn factor(&self, p: [f64; 3], h: f64, ends: [[f64; 3]; 2]) -> f64 {
        let r = self.radius_cells * h;
        let at_end = ends
            .iter()
            .any(|e| (p[0] - e[0]).hypot(p[1] - e[1]) < r + h);
        let near = !at_end
            && self.routes.iter().any(|poly| {
                poly.windows(2)
                    .any(|w| xy_distance_to_segment(p, w[0], w[1]) < r)
            });
        if near {
            1.0 + self.penalty
        } else {
            1.0
        }
    }
}

/// What one route search learnt about the lattice (free nodes, free unit edges), reused by the
/// next search over the **same** field, extent, clearance and zones (the alternatives): only the
/// costs differ between those searches, so no segment is checked twice.
#[derive(Default)]
pub struct LatticeCache {
    /// Per node: 0 unknown, 1 free, 2 blocked.
    node: Vec<u8>,
    /// Per node and unit move (27 slots): 0 unknown, 1 free, 2 blocked.
    edge: Vec<u8>,
    /// Per node: its position.
    pts: Vec<[f64; 3]>,
    /// The terrain floors of the lattice cells (none for a very large field).
    bound: Option<TerrainBound>,
}

/// Horizontal distance from `p` to the segment `a`–`b`.
fn xy_distance_to_segment(p: [f64; 3], a: [f64; 3], b: [f64; 3]) -> f64 {
    let (ux, uy) = (b[0] - a[0], b[1] - a[1]);
    let l2 = ux * ux + uy * uy;
    let t = if l2 > 0.0 {
        (((p[0] - a[0]) * ux + (p[1] - a[1]) * uy) / l2).clamp(0.0, 1.0)
    } else {
        0.0
    };
    (p[0] - a[0] - t * ux).hypot(p[1] - a[1] - t * uy)
}

/// A short free polyline from `start` to `goal` (clear of `zones.0` by `zones.1` metres), or `None`
/// when the lattice finds none; with `avoid`, edges near earlier routes cost more, so the search
/// prefers another corridor (another way round the peaks). `cache` carries lattice checks between
/// searches with the same field, extent, clearance, end points and zones.
pub fn route(
    field: &Grid,
    extent: Extent,
    clearance: f64,
    (start, goal): ([f64; 3], [f64; 3]),
    zones: (&Airspace, f64),
    (avoid, cache): (Avoid, &mut LatticeCache),
) -> Option<Vec<[f64; 3]>> {
    let cells = 32usize;
    let h = extent.x.max(extent.y) / cells as f64;
    let nx = (extent.x / h).round() as usize + 1;
    let ny = (extent.y / h).round() as usize + 1;
    let (dx, dy) = (extent.x / (nx - 1) as f64, extent.y / (ny - 1) as f64);
    let nz = 16usize;
    // the highest node (computed once per field)
    let top = (field.height_range()[1] + clearance)
        .max(start[2])
        .max(goal[2]);
    let ztop = (top + 0.15 * top.max(1.0)).min(extent.z);
    let dz = ztop / (nz - 1) as f64;
    let margin = 0.25 * dz.min(h);
    let lat = Lattice {
        n: [nx, ny, nz],
        d: [dx, dy, dz],
    };
    let n = lat.len();
    // per lattice column: the edge cost factor of `avoid`
    let column: Vec<f64> = (0..nx * ny)
        .map(|c| avoid.factor(lat.pos(c), h, [start, goal]))
        .collect();
    if cache.node.len() != n {
        *cache = LatticeCache {
            node: vec![0; n],
            edge: vec![0; 27 * n],
            pts: (0..n).map(|i| lat.pos(i)).collect(),
            bound: TerrainBound::new(field, [nx - 1, ny - 1], [dx, dy], clearance + margin),
        };
    }
    let free = FreeSpace::new(field, extent, clearance + margin, 0.25 * dx.min(dy).min(dz))
        .with_zones(zones.0, zones.1 + margin)
        .with_bound(cache.bound.as_ref());
    let checks = Checks {
        pts: &cache.pts,
        node: &mut cache.node,
        edge: &mut cache.edge,
    };
    // an end point too near the ground for the lattice climbs straight up to it first
    let (s1, g1) = (free.climb(start)?, free.climb(goal)?);
    let pts = search::search(lat, (s1, g1), &column, &free, checks)?;
    // string pulling: from each kept vertex jump to the farthest visible one
    let mut out = if s1 == start {
        vec![pts[0]]
    } else {
        vec![start, pts[0]]
    };
    let mut i = 0;
    while i + 1 < pts.len() {
        let mut j = pts.len() - 1;
        while j > i + 1 && !free.segment(pts[i], pts[j]) {
            j -= 1;
        }
        out.push(pts[j]);
        i = j;
    }
    if g1 != goal {
        out.push(goal);
    }
    Some(out)
}

/// `n` points at equal arc-length fractions `k/(n+1)` along a polyline (its interior).
pub fn resample(poly: &[[f64; 3]], n: usize) -> Vec<[f64; 3]> {
    let total = polyline_length(poly);
    at_lengths(poly, (1..n + 1).map(|k| total * k as f64 / (n + 1) as f64))
}

/// The points of `poly` at arc lengths `targets` (non-decreasing; clamped to the polyline), in one
/// walk along it.
fn at_lengths(poly: &[[f64; 3]], targets: impl ExactSizeIterator<Item = f64>) -> Vec<[f64; 3]> {
    let mut out = Vec::with_capacity(targets.len());
    let (mut seg, mut acc) = (0usize, 0.0);
    for target in targets {
        while seg + 1 < poly.len() - 1 && acc + dist(&poly[seg], &poly[seg + 1]) < target {
            acc += dist(&poly[seg], &poly[seg + 1]);
            seg += 1;
        }
        let l = dist(&poly[seg], &poly[seg + 1]);
        let s = if l > 0.0 {
            ((target - acc) / l).clamp(0.0, 1.0)
        } else {
            0.0
        };
        out.push(lerp(&poly[seg], &poly[seg + 1], s));
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;
    use uavplan_core::terrain::{Peak, Peaks, Terrain};

    /// A 100 × 100 × 400 m box with one 300 m peak in the middle.
    pub(super) fn one_peak(spread: [f64; 2]) -> (Extent, Grid) {
        let e = Extent {
            x: 100.0,
            y: 100.0,
            z: 400.0,
        };
        let peak = Peak {
            center: [50.0, 50.0],
            height: 300.0,
            spread,
        };
        (e, Peaks::new(e, vec![peak]).fast_field())
    }

    #[test]
    fn the_route_around_a_wall_of_peaks_is_free_and_connects_start_to_goal() {
        let (e, f) = one_peak([8.0, 30.0]);
        let (s, g) = ([10.0, 50.0, 20.0], [90.0, 50.0, 20.0]);
        let r = route(
            &f,
            e,
            0.0,
            (s, g),
            (&Airspace::default(), 0.0),
            (Avoid::NONE, &mut LatticeCache::default()),
        )
        .expect("a route exists");
        assert_eq!((r[0], *r.last().unwrap()), (s, g));
        let free = FreeSpace::new(&f, e, 0.0, 0.1);
        assert!(r.windows(2).all(|w| free.segment(w[0], w[1])));
    }

    #[test]
    fn the_route_goes_around_a_full_height_zone_on_the_straight_line() {
        use uavplan_core::airspace::{Shape, Zone};
        let e = Extent {
            x: 100.0,
            y: 100.0,
            z: 100.0,
        };
        let f = Peaks::new(e, vec![]).fast_field();
        let a = Airspace {
            zones: vec![Zone {
                name: None,
                shape: Shape::Disc {
                    center: [50.0, 50.0],
                    radius: 15.0,
                },
                buffer: 0.0,
                floor: f64::NEG_INFINITY,
                ceiling: f64::INFINITY,
            }],
        };
        let (s, g) = ([10.0, 50.0, 20.0], [90.0, 50.0, 20.0]);
        let r = route(
            &f,
            e,
            0.0,
            (s, g),
            (&a, 1.0),
            (Avoid::NONE, &mut LatticeCache::default()),
        )
        .expect("a route exists");
        assert!(a.first_violation(&r).is_none(), "{r:?}");
        assert!(polyline_length(&r) > 80.0);
    }

    #[test]
    fn the_alternative_route_goes_round_the_other_side_of_a_peak() {
        let (e, f) = one_peak([10.0, 10.0]);
        let ends = ([10.0, 50.0, 20.0], [90.0, 50.0, 20.0]);
        let none = (&Airspace::default(), 0.0);
        let mut cache = LatticeCache::default();
        let first =
            route(&f, e, 0.0, ends, none, (Avoid::NONE, &mut cache)).expect("a route exists");
        let found = [first.clone()];
        let avoid = Avoid {
            routes: &found,
            radius_cells: 2.0,
            penalty: 2.0,
        };
        let second =
            route(&f, e, 0.0, ends, none, (avoid, &mut cache)).expect("an alternative exists");
        let side = |r: &[[f64; 3]]| r.iter().map(|p| p[1] - 50.0).sum::<f64>().signum();
        assert_eq!(side(&first), -side(&second), "{first:?} {second:?}");
        let free = FreeSpace::new(&f, e, 0.0, 0.1);
        assert!(second.windows(2).all(|w| free.segment(w[0], w[1])));
    }

    #[test]
    fn an_end_point_nearer_the_ground_than_the_clearance_climbs_straight_up_to_the_route() {
        let (e, f) = one_peak([10.0, 10.0]);
        let (s, g) = ([10.0, 50.0, 3.0], [90.0, 50.0, 3.0]);
        let r = route(
            &f,
            e,
            10.0,
            (s, g),
            (&Airspace::default(), 0.0),
            (Avoid::NONE, &mut LatticeCache::default()),
        )
        .expect("a route after the climbs");
        let n = r.len();
        assert_eq!((r[0], r[n - 1]), (s, g));
        for (end, up) in [(s, r[1]), (g, r[n - 2])] {
            assert_eq!((up[0], up[1]), (end[0], end[1]), "{r:?}");
            assert!(up[2] >= f.height(end[0], end[1]) + 10.0, "{r:?}");
        }
        let free = FreeSpace::new(&f, e, 10.0, 0.1);
        assert!(r[1..n - 1].windows(2).all(|w| free.segment(w[0], w[1])));
    }

    #[test]
    fn resampling_a_straight_line_gives_evenly_spaced_points() {
        let r = resample(&[[0.0, 0.0, 0.0], [10.0, 0.0, 0.0], [40.0, 0.0, 0.0]], 3);
        assert_eq!(
            r,
            vec![[10.0, 0.0, 0.0], [20.0, 0.0, 0.0], [30.0, 0.0, 0.0]]
        );
    }
}
