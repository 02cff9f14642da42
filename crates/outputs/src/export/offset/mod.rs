//! A polygon offset outwards by a buffer, as one simple ring: the outer boundary of the polygon
//! grown by a disc of radius `b` (its Minkowski sum), convex corners rounded by chords.
//!
//! The raw offset ring runs along every edge moved out by `b`, round each convex vertex by an arc
//! ([`DISC_VERTICES`] chords per full turn, vertices on the arc), and at each reflex vertex back to
//! the vertex itself and out again. As a chain that ring is the sum of the polygon, the rectangle of
//! width `b` outside each edge and the sector at each convex vertex, so every point it winds around
//! is within `b` of the polygon and every such point (up to the chords) is wound around. Where the
//! buffer is wider than a notch or a thin part of the polygon the raw ring crosses itself; its outer
//! boundary, traced through every crossing, is the simple ring returned. A hole the buffer encloses
//! (the inside of a C whose mouth it closes) is filled.
//!
//! Cost: raw segments that lie deep inside the widened shape are left out first ([`inside`]), and
//! of the rest only pairs that share a cell of a grid are tested for crossings
//! ([`uavplan_core::crossings`]); the outline is the same as testing every pair of the whole raw ring.

use super::zones::DISC_VERTICES;
use std::collections::HashMap;
use std::f64::consts::TAU;
use std::hash::{BuildHasherDefault, Hasher};
use uavplan_core::airspace::P2;
use uavplan_core::crossings::Grid;

/// The outward unit normal of the counter-clockwise edge `a → b`.
fn normal(a: P2, b: P2) -> P2 {
    let (dx, dy) = (b[0] - a[0], b[1] - a[1]);
    let l = dx.hypot(dy).max(1e-300);
    [dy / l, -dx / l]
}

/// The counter-clockwise ring `v` offset outwards by `b > 0`, simple and counter-clockwise.
pub fn offset(v: &[P2], b: f64) -> Vec<P2> {
    let (raw, from) = raw_offset_from(v, b);
    // a convex polygon's raw ring has no segment deep inside: [`inside`] would find none (at the
    // cost of COVER_TRIES edges per segment), so the skip list is its answer
    let skip = if convex(v) {
        vec![false; raw.len()]
    } else {
        inside(&raw, &from, v, b)
    };
    let (nodes, adj, _) = arrangement(&raw, &skip);
    trace(&nodes, &adj)
}

/// True when the counter-clockwise ring `v` is convex: every vertex takes [`raw_offset_from`]'s
/// convex branch (a left turn) and the turns add up to one full turn (not a star polygon winding
/// twice). Then every point of the raw offset ring lies at distance `b` from `v` (it is
/// `c + b·u` with `u` between the normals of the edges at `c`, so `c` is the nearest point of
/// `v`), farther than the radius [`inside`] tests against, `b · cos(π / DISC_VERTICES)` less a
/// margin of 1e-6 of the size, far above rounding: `inside` marks no segment.
fn convex(v: &[P2]) -> bool {
    let n = v.len();
    let mut turn = 0.0;
    for i in 0..n {
        let (p, c, q) = (v[(i + n - 1) % n], v[i], v[(i + 1) % n]);
        let (n1, n2) = (normal(p, c), normal(c, q));
        let cross = n1[0] * n2[1] - n1[1] * n2[0];
        if cross <= 1e-12 {
            return false;
        }
        turn += cross.atan2(n1[0] * n2[0] + n1[1] * n2[1]);
    }
    turn < 1.5 * TAU
}

/// Edges of `v` [`inside`] tries per raw segment, nearest in the ring to the one it came from first:
/// a bound on its work where none is near enough (a convex polygon under a buffer wider than it).
const COVER_TRIES: usize = 128;

/// Distance from `p` to the segment `a → b`.
fn to_segment(p: P2, a: P2, b: P2) -> f64 {
    let (ab, ap) = (sub(b, a), sub(p, a));
    let t = ((ap[0] * ab[0] + ap[1] * ab[1]) / (ab[0] * ab[0] + ab[1] * ab[1]).max(1e-300))
        .clamp(0.0, 1.0);
    (ap[0] - t * ab[0]).hypot(ap[1] - t * ab[1])
}

/// Per segment of the raw ring of `v` offset by `b` (`from`: each point's vertex of `v`), true when
/// it lies deep inside the widened shape: both its ends nearer than `b · cos(π / DISC_VERTICES)`
/// (the chords' depth, less a margin) to one edge of `v`, so all of it is (the distance to a
/// segment is convex). Every point that near `v` is wound around by the raw ring with room to
/// spare, so such a segment is not on the outer boundary, and neither is any crossing on it: the
/// arrangement leaves it out. Of the edges near its start, [`COVER_TRIES`] are tried, those nearest
/// in the ring to the segment's own vertex first.
fn inside(raw: &[P2], from: &[usize], v: &[P2], b: f64) -> Vec<bool> {
    let (n, m) = (v.len(), raw.len());
    let size = v
        .iter()
        .fold(0.0f64, |s, p| s.max(p[0].abs()).max(p[1].abs()));
    let r = b * (std::f64::consts::PI / DISC_VERTICES as f64).cos() - 1e-6 * (b + size);
    if r <= 0.0 {
        return vec![false; m];
    }
    let edges: Vec<(P2, P2)> = (0..n).map(|i| (v[i], v[(i + 1) % n])).collect();
    let grid = Grid::new(&edges, r);
    (0..m)
        .map(|i| {
            let (a, c) = (raw[i], raw[(i + 1) % m]);
            covered(a, c, grid.at(a), from[i], &edges, r)
        })
        .collect()
}

/// True when one of `near` (ascending edge indices), tried outwards from `own`, [`COVER_TRIES`]
/// at most, has both `a` and `c` nearer than `r`.
fn covered(a: P2, c: P2, near: &[usize], own: usize, edges: &[(P2, P2)], r: f64) -> bool {
    let mut lo = near.partition_point(|&e| e < own);
    let mut hi = lo;
    for t in 0..COVER_TRIES {
        let e = if hi < near.len() && (t % 2 == 0 || lo == 0) {
            hi += 1;
            near[hi - 1]
        } else if lo > 0 {
            lo -= 1;
            near[lo]
        } else {
            return false;
        };
        let (p, q) = edges[e];
        if to_segment(a, p, q) < r && to_segment(c, p, q) < r {
            return true;
        }
    }
    false
}

/// The raw offset ring of the counter-clockwise ring `v` (see the module doc); it may cross itself.
#[cfg(test)]
fn raw_offset(v: &[P2], b: f64) -> Vec<P2> {
    raw_offset_from(v, b).0
}

/// The raw offset ring of `v` and, per point, the vertex of `v` it was built from (the segment from
/// a point to the next runs round that vertex or along the edge after it).
fn raw_offset_from(v: &[P2], b: f64) -> (Vec<P2>, Vec<usize>) {
    let n = v.len();
    let (mut out, mut from) = (Vec::with_capacity(n * 4), Vec::with_capacity(n * 4));
    for i in 0..n {
        let (p, c, q) = (v[(i + n - 1) % n], v[i], v[(i + 1) % n]);
        let (n1, n2) = (normal(p, c), normal(c, q));
        let cross = n1[0] * n2[1] - n1[1] * n2[0];
        let dot = n1[0] * n2[0] + n1[1] * n2[1];
        let at = |d: P2| [c[0] + b * d[0], c[1] + b * d[1]];
        if cross > 1e-12 {
            // convex: an arc from n1 to n2 around the vertex
            let sweep = cross.atan2(dot);
            let steps = (sweep / (TAU / DISC_VERTICES as f64)).ceil().max(1.0) as usize;
            let a1 = n1[1].atan2(n1[0]);
            out.extend((0..=steps).map(|k| {
                let a = a1 + sweep * k as f64 / steps as f64;
                at([a.cos(), a.sin()])
            }));
        } else if cross < -1e-12 {
            // reflex: the end of one offset edge, the vertex, the start of the next
            out.extend([at(n1), c, at(n2)]);
        } else if dot > 0.0 {
            out.push(at(n1));
        } else {
            out.push(at(n1));
            out.push(at(n2));
        }
        from.resize(out.len(), i);
    }
    (out, from)
}

fn cross(a: P2, b: P2) -> f64 {
    a[0] * b[1] - a[1] * b[0]
}

fn sub(a: P2, b: P2) -> P2 {
    [a[0] - b[0], a[1] - b[1]]
}

/// The parameters along `p → p + r` (strictly inside it) where the segment `q → q + s` meets it:
/// the crossing point, or the ends of a collinear overlap.
fn splits(p: P2, r: P2, q: P2, s: P2, eps: f64, out: &mut Vec<f64>) {
    let d = cross(r, s);
    let qp = sub(q, p);
    let rr = r[0] * r[0] + r[1] * r[1];
    let scale = rr.sqrt() * (s[0] * s[0] + s[1] * s[1]).sqrt();
    if d.abs() > 1e-12 * scale {
        let (t, u) = (cross(qp, s) / d, cross(qp, r) / d);
        if (-eps..=1.0 + eps).contains(&t) && (-eps..=1.0 + eps).contains(&u) {
            out.push(t.clamp(0.0, 1.0));
        }
    } else if cross(qp, r).abs() <= eps * rr {
        // collinear: the other segment's ends that fall on this one
        for e in [qp, [qp[0] + s[0], qp[1] + s[1]]] {
            let t = (e[0] * r[0] + e[1] * r[1]) / rr;
            if t > 0.0 && t < 1.0 {
                out.push(t);
            }
        }
    }
}

/// The planar graph of the closed polyline `ring` split at every crossing: nodes (merged within a
/// tolerance of the ring's size), per node its neighbours, and how many segment pairs were tested.
/// Only pairs that share a cell of a [`Grid`] are tested: the others cannot meet.
fn arrangement(ring: &[P2], skip: &[bool]) -> (Vec<P2>, Vec<Vec<usize>>, usize) {
    let n = ring.len();
    let segs: Vec<(P2, P2)> = (0..n)
        .filter(|&i| !skip.get(i).copied().unwrap_or(false))
        .map(|i| (ring[i], ring[(i + 1) % n]))
        .collect();
    let size = ring
        .iter()
        .fold(0.0f64, |m, p| m.max(p[0].abs()).max(p[1].abs()))
        .max(1.0);
    let tol = 1e-9 * size;
    let longest = segs
        .iter()
        .fold(0.0f64, |m, &(a, b)| m.max((b[0] - a[0]).hypot(b[1] - a[1])));
    // `splits` accepts a crossing up to 1e-9 of either segment's length beyond its end
    let grid = Grid::new(&segs, 4e-9 * longest + tol);
    let mut node = node_map(tol);
    let (mut edges, mut near, mut tests) = (Vec::new(), Vec::new(), 0);
    for (i, &(p, end)) in segs.iter().enumerate() {
        let r = sub(end, p);
        let mut ts = vec![0.0, 1.0];
        grid.near(i, &mut near);
        tests += near.len();
        for &j in &near {
            let (q, e) = segs[j];
            splits(p, r, q, sub(e, q), 1e-9, &mut ts);
        }
        ts.sort_by(f64::total_cmp);
        let ids: Vec<usize> = ts
            .iter()
            .map(|&t| node.node([p[0] + t * r[0], p[1] + t * r[1]]))
            .collect();
        edges.extend(
            ids.windows(2)
                .filter(|w| w[0] != w[1])
                .map(|w| (w[0], w[1])),
        );
    }
    let nodes = node.nodes();
    let mut adj = vec![Vec::new(); nodes.len()];
    for (a, b) in edges {
        if !adj[a].contains(&b) {
            adj[a].push(b);
            adj[b].push(a);
        }
    }
    (nodes, adj, tests)
}

/// Nodes merged within `tol` per coordinate: a point's node is the first one so near, else a new one.
struct NodeMap {
    tol: f64,
    nodes: Vec<P2>,
    // nodes by cell of side `2 tol`: a node within `tol` per coordinate lies in one of the four
    // cells nearest to a point, so the first such node is found without scanning them all
    cells: HashMap<(i64, i64), Vec<usize>, BuildHasherDefault<CellHash>>,
}

/// A multiplicative hash of a cell's two coordinates (the standard SipHash costs more than the rest
/// of a lookup).
#[derive(Default)]
struct CellHash(u64);

impl Hasher for CellHash {
    fn write(&mut self, bytes: &[u8]) {
        bytes.iter().for_each(|&b| self.write_u64(b as u64));
    }
    fn write_i64(&mut self, v: i64) {
        self.write_u64(v as u64);
    }
    fn write_u64(&mut self, v: u64) {
        self.0 = (self.0.rotate_left(26) ^ v).wrapping_mul(0x9e37_79b9_7f4a_7c15);
    }
    fn finish(&self) -> u64 {
        self.0 ^ (self.0 >> 29)
    }
}

fn node_map(tol: f64) -> NodeMap {
    NodeMap {
        tol,
        nodes: Vec::new(),
        cells: HashMap::default(),
    }
}

impl NodeMap {
    fn node(&mut self, x: P2) -> usize {
        let tol = self.tol;
        let side = 2.0 * tol;
        let (fx, fy) = (x[0] / side, x[1] / side);
        let (cx, cy) = (fx.floor() as i64, fy.floor() as i64);
        // the neighbouring column (row) on the side of the cell's half the point is in
        let (nx, ny) = (
            cx + if fx - fx.floor() < 0.5 { -1 } else { 1 },
            cy + if fy - fy.floor() < 0.5 { -1 } else { 1 },
        );
        let near = |m: &P2| (m[0] - x[0]).abs() <= tol && (m[1] - x[1]).abs() <= tol;
        let found = [(cx, cy), (nx, cy), (cx, ny), (nx, ny)]
            .iter()
            .filter_map(|k| self.cells.get(k))
            .flat_map(|ids| ids.iter().copied().filter(|&id| near(&self.nodes[id])))
            .min();
        found.unwrap_or_else(|| {
            self.nodes.push(x);
            self.cells
                .entry((cx, cy))
                .or_default()
                .push(self.nodes.len() - 1);
            self.nodes.len() - 1
        })
    }

    fn nodes(self) -> Vec<P2> {
        self.nodes
    }
}

/// The outer boundary of the closed polyline `ring`, counter-clockwise: from its lowest node, at
/// every node the edge first met turning counter-clockwise from the way back (the outside kept on
/// the right).
#[cfg(test)]
fn outer_boundary(ring: &[P2]) -> Vec<P2> {
    let (nodes, adj, _) = arrangement(ring, &[]);
    trace(&nodes, &adj)
}

/// The outer boundary of the planar graph of `nodes` and their neighbours `adj`, counter-clockwise:
/// from its lowest node, at every node the edge first met turning counter-clockwise from the way
/// back (the outside kept on the right).
fn trace(nodes: &[P2], adj: &[Vec<usize>]) -> Vec<P2> {
    let Some(start) = (0..nodes.len()).min_by(|&a, &b| {
        (nodes[a][1], nodes[a][0])
            .partial_cmp(&(nodes[b][1], nodes[b][0]))
            .unwrap_or(std::cmp::Ordering::Equal)
    }) else {
        return Vec::new();
    };
    // arriving from the west: the first edge is the one nearest to east, counter-clockwise
    let mut back = [-1.0, 0.0];
    let (mut at, mut out) = (start, Vec::new());
    let mut first = None;
    for _ in 0..=2 * adj.iter().map(Vec::len).sum::<usize>() {
        let here = nodes[at];
        let turn = |x: usize| {
            let d = sub(nodes[x], here);
            let a = cross(back, d).atan2(back[0] * d[0] + back[1] * d[1]);
            if a <= 0.0 {
                a + TAU
            } else {
                a
            }
        };
        let Some(next) = adj[at]
            .iter()
            .copied()
            .min_by(|&x, &y| turn(x).total_cmp(&turn(y)))
        else {
            break;
        };
        if first == Some((at, next)) {
            break;
        }
        first.get_or_insert((at, next));
        out.push(here);
        back = sub(here, nodes[next]);
        at = next;
    }
    out
}

#[cfg(test)]
mod reference;
#[cfg(test)]
mod tests;
