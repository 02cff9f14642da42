//! Route seeding: a coarse A* search over a 3D lattice of the free space above terrain + clearance,
//! shortened by string pulling and fitted to control points. It gives the optimizer a feasible
//! corridor, so that runs do not differ in *which way round the peaks* they go.
//!
//! Lattice: 32 cells along the longer horizontal side, 16 altitude levels from 0 to a little above
//! the highest of the terrain and the end points. A node is free when it is `margin` above terrain +
//! clearance on the fast field; edges are checked lazily when a node is expanded, by sampling the
//! segment every quarter cell. Start and goal connect to the lattice through checked segments.

use crate::airspace::Airspace;
use crate::geom::{dist, lerp, polyline_length};
use crate::terrain::{Extent, Grid, Terrain};
use std::cmp::Ordering;
use std::collections::BinaryHeap;

/// Free-space test of a segment on the fast field (and outside no-fly zones grown by a margin).
pub struct FreeSpace<'a> {
    field: &'a Grid,
    extent: Extent,
    clearance: f64,
    step: f64,
    zones: Option<(&'a Airspace, f64)>,
}

impl<'a> FreeSpace<'a> {
    /// Free space `clearance` above `field` in `extent`, segment samples `step` metres apart.
    pub fn new(field: &'a Grid, extent: Extent, clearance: f64, step: f64) -> Self {
        Self {
            field,
            extent,
            clearance,
            step,
            zones: None,
        }
    }
    /// The same free space, also `margin` metres clear of every zone of `airspace`.
    pub fn with_zones(mut self, airspace: &'a Airspace, margin: f64) -> Self {
        self.zones = (!airspace.is_empty()).then_some((airspace, margin));
        self
    }
    /// True when the point is inside the box, `clearance` above the field and clear of the zones.
    pub fn point(&self, p: [f64; 3]) -> bool {
        self.extent.contains(p)
            && p[2] >= self.field.height(p[0], p[1]) + self.clearance
            && self
                .zones
                .map_or(true, |(a, m)| a.zones.iter().all(|z| z.depth(p, m) <= 0.0))
    }
    /// True when every sample of the segment is free.
    pub fn segment(&self, a: [f64; 3], b: [f64; 3]) -> bool {
        let k = (dist(&a, &b) / self.step).ceil().max(1.0) as usize;
        (0..=k).all(|i| self.point(lerp(&a, &b, i as f64 / k as f64)))
    }
}

#[derive(PartialEq)]
struct Open(f64, usize);
impl Eq for Open {}
impl PartialOrd for Open {
    fn partial_cmp(&self, o: &Self) -> Option<Ordering> {
        Some(self.cmp(o))
    }
}
impl Ord for Open {
    fn cmp(&self, o: &Self) -> Ordering {
        o.0.total_cmp(&self.0).then(o.1.cmp(&self.1))
    }
}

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
    let top = (field.max_height() + clearance).max(start[2]).max(goal[2]);
    let ztop = (top + 0.15 * top.max(1.0)).min(extent.z);
    let dz = ztop / (nz - 1) as f64;
    let margin = 0.25 * dz.min(h);
    let free = FreeSpace::new(field, extent, clearance + margin, 0.25 * dx.min(dy).min(dz))
        .with_zones(zones.0, zones.1 + margin);
    let pos = |i: usize| -> [f64; 3] {
        let (x, rest) = (i % nx, i / nx);
        let (y, z) = (rest % ny, rest / ny);
        [x as f64 * dx, y as f64 * dy, z as f64 * dz]
    };
    let n = nx * ny * nz;
    let (start_id, goal_id) = (n, n + 1);
    let at = |id: usize| {
        if id == start_id {
            start
        } else if id == goal_id {
            goal
        } else {
            pos(id)
        }
    };
    let d = dist;
    let mut g = vec![f64::INFINITY; n + 2];
    let mut parent = vec![usize::MAX; n + 2];
    let mut closed = vec![false; n + 2];
    let mut open = BinaryHeap::new();
    g[start_id] = 0.0;
    open.push(Open(d(&start, &goal), start_id));
    let cell_of = |p: [f64; 3]| {
        (
            (p[0] / dx) as isize,
            (p[1] / dy) as isize,
            (p[2] / dz) as isize,
        )
    };
    let (gi, gj, gk) = cell_of(goal);
    // per lattice column: the edge cost factor of `avoid`; per node: free (1), blocked (2), unknown (0)
    let column: Vec<f64> = (0..nx * ny)
        .map(|c| avoid.factor(pos(c), h, [start, goal]))
        .collect();
    if cache.node.len() != n {
        *cache = LatticeCache {
            node: vec![0; n],
            edge: vec![0; 27 * n],
        };
    }
    let edge = &mut cache.edge;
    let node_free = &mut cache.node;
    let mut expansions = 0usize;
    while let Some(Open(_, u)) = open.pop() {
        if closed[u] {
            continue;
        }
        closed[u] = true;
        if u == goal_id {
            break;
        }
        expansions += 1;
        if expansions > 200_000 {
            return None;
        }
        let pu = at(u);
        let (ci, cj, ck) = if u == start_id {
            cell_of(start)
        } else {
            (
                (u % nx) as isize,
                ((u / nx) % ny) as isize,
                (u / (nx * ny)) as isize,
            )
        };
        // `slot`: the cache entry of a unit move between lattice nodes
        let mut relax = |v: usize,
                         pv: [f64; 3],
                         slot: Option<usize>,
                         open: &mut BinaryHeap<Open>,
                         g: &mut Vec<f64>| {
            let factor = if v < n { column[v % (nx * ny)] } else { 1.0 };
            let c = g[u] + d(&pu, &pv) * factor;
            if c >= g[v] {
                return;
            }
            let clear = match slot {
                Some(k) => {
                    if edge[k] == 0 {
                        edge[k] = if free.segment(pu, pv) { 1 } else { 2 };
                    }
                    edge[k] == 1
                }
                None => free.segment(pu, pv),
            };
            if clear {
                g[v] = c;
                parent[v] = u;
                open.push(Open(c + d(&pv, &goal), v));
            }
        };
        if (ci - gi).abs() <= 2 && (cj - gj).abs() <= 2 && (ck - gk).abs() <= 2 {
            relax(goal_id, goal, None, &mut open, &mut g);
        }
        let r: isize = if u == start_id { 2 } else { 1 };
        for kk in -r..=r {
            for jj in -r..=r {
                for ii in -r..=r {
                    let (x, y, z) = (ci + ii, cj + jj, ck + kk);
                    if (ii, jj, kk) == (0, 0, 0) && u != start_id
                        || x < 0
                        || y < 0
                        || z < 0
                        || x >= nx as isize
                        || y >= ny as isize
                        || z >= nz as isize
                    {
                        continue;
                    }
                    let v = x as usize + nx * (y as usize + ny * z as usize);
                    if closed[v] {
                        continue;
                    }
                    let pv = pos(v);
                    if column[v % (nx * ny)].is_infinite() {
                        continue; // an infinite penalty blocks the avoided corridor
                    }
                    if node_free[v] == 0 {
                        node_free[v] = if free.point(pv) { 1 } else { 2 };
                    }
                    if node_free[v] == 2 {
                        continue;
                    }
                    let slot =
                        (u < n).then(|| 27 * u + (ii + 1 + 3 * (jj + 1) + 9 * (kk + 1)) as usize);
                    relax(v, pv, slot, &mut open, &mut g);
                }
            }
        }
    }
    if parent[goal_id] == usize::MAX {
        return None;
    }
    let mut ids = vec![goal_id];
    while *ids.last()? != start_id {
        ids.push(parent[*ids.last()?]);
    }
    ids.reverse();
    let pts: Vec<[f64; 3]> = ids.into_iter().map(at).collect();
    // string pulling: from each kept vertex jump to the farthest visible one
    let mut out = vec![pts[0]];
    let mut i = 0;
    while i + 1 < pts.len() {
        let mut j = pts.len() - 1;
        while j > i + 1 && !free.segment(pts[i], pts[j]) {
            j -= 1;
        }
        out.push(pts[j]);
        i = j;
    }
    Some(out)
}

/// `n` points at equal arc-length fractions `k/(n+1)` along a polyline (its interior).
pub fn resample(poly: &[[f64; 3]], n: usize) -> Vec<[f64; 3]> {
    let total = polyline_length(poly);
    let mut out = Vec::with_capacity(n);
    let (mut seg, mut acc) = (0usize, 0.0);
    for k in 1..=n {
        let target = total * k as f64 / (n + 1) as f64;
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
    use crate::terrain::{Peak, Peaks};

    /// A 100 × 100 × 400 m box with one 300 m peak in the middle.
    fn one_peak(spread: [f64; 2]) -> (Extent, Grid) {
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
        use crate::airspace::{Shape, Zone};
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
    fn resampling_a_straight_line_gives_evenly_spaced_points() {
        let r = resample(&[[0.0, 0.0, 0.0], [10.0, 0.0, 0.0], [40.0, 0.0, 0.0]], 3);
        assert_eq!(
            r,
            vec![[10.0, 0.0, 0.0], [20.0, 0.0, 0.0], [30.0, 0.0, 0.0]]
        );
    }
}
