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

use super::zones::DISC_VERTICES;
use crate::airspace::P2;
use std::collections::HashMap;
use std::f64::consts::TAU;

/// The outward unit normal of the counter-clockwise edge `a → b`.
fn normal(a: P2, b: P2) -> P2 {
    let (dx, dy) = (b[0] - a[0], b[1] - a[1]);
    let l = dx.hypot(dy).max(1e-300);
    [dy / l, -dx / l]
}

/// The counter-clockwise ring `v` offset outwards by `b > 0`, simple and counter-clockwise.
pub fn offset(v: &[P2], b: f64) -> Vec<P2> {
    outer_boundary(&raw_offset(v, b))
}

/// The raw offset ring of the counter-clockwise ring `v` (see the module doc); it may cross itself.
fn raw_offset(v: &[P2], b: f64) -> Vec<P2> {
    let n = v.len();
    let mut out = Vec::with_capacity(n * 4);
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
    }
    out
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
/// tolerance of the ring's size) and, per node, its neighbours.
fn arrangement(ring: &[P2]) -> (Vec<P2>, Vec<Vec<usize>>) {
    let n = ring.len();
    let seg = |i: usize| (ring[i], sub(ring[(i + 1) % n], ring[i]));
    let size = ring
        .iter()
        .fold(0.0f64, |m, p| m.max(p[0].abs()).max(p[1].abs()))
        .max(1.0);
    let tol = 1e-9 * size;
    let mut nodes: Vec<P2> = Vec::new();
    // nodes by cell of side `tol`: a node within `tol` per coordinate lies in one of the nine cells
    // around a point, so the first such node is found without scanning them all
    let mut cells: HashMap<(i64, i64), Vec<usize>> = HashMap::new();
    let cell = |x: P2| ((x[0] / tol).floor() as i64, (x[1] / tol).floor() as i64);
    let mut node = |x: P2| {
        let (cx, cy) = cell(x);
        let near = |m: &P2| (m[0] - x[0]).abs() <= tol && (m[1] - x[1]).abs() <= tol;
        let found = (cx - 1..=cx + 1)
            .flat_map(|i| (cy - 1..=cy + 1).map(move |j| (i, j)))
            .filter_map(|k| cells.get(&k))
            .flat_map(|ids| ids.iter().copied().filter(|&id| near(&nodes[id])))
            .min();
        found.unwrap_or_else(|| {
            nodes.push(x);
            cells.entry((cx, cy)).or_default().push(nodes.len() - 1);
            nodes.len() - 1
        })
    };
    let mut edges: Vec<(usize, usize)> = Vec::new();
    for i in 0..n {
        let (p, r) = seg(i);
        let mut ts = vec![0.0, 1.0];
        for j in (0..n).filter(|&j| j != i) {
            let (q, s) = seg(j);
            splits(p, r, q, s, 1e-9, &mut ts);
        }
        ts.sort_by(f64::total_cmp);
        let ids: Vec<usize> = ts
            .iter()
            .map(|&t| node([p[0] + t * r[0], p[1] + t * r[1]]))
            .collect();
        edges.extend(
            ids.windows(2)
                .filter(|w| w[0] != w[1])
                .map(|w| (w[0], w[1])),
        );
    }
    let mut adj = vec![Vec::new(); nodes.len()];
    for (a, b) in edges {
        if !adj[a].contains(&b) {
            adj[a].push(b);
            adj[b].push(a);
        }
    }
    (nodes, adj)
}

/// The outer boundary of the closed polyline `ring`, counter-clockwise: from its lowest node, at
/// every node the edge first met turning counter-clockwise from the way back (the outside kept on
/// the right).
fn outer_boundary(ring: &[P2]) -> Vec<P2> {
    let (nodes, adj) = arrangement(ring);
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
mod tests {
    use super::*;

    #[test]
    fn two_crossing_loops_trace_to_their_outer_boundary() {
        // a bow tie: the outer boundary is the two triangles joined at the crossing, 6 vertices
        let ring = [[0.0, 0.0], [2.0, 2.0], [2.0, 0.0], [0.0, 2.0]];
        let b = outer_boundary(&ring);
        assert_eq!(b.len(), 6, "{b:?}");
        assert_eq!(b.iter().filter(|p| **p == [1.0, 1.0]).count(), 2, "{b:?}");
        // a square with a tail folded back inside: the tail is interior
        let ring = [
            [0.0, 0.0],
            [4.0, 0.0],
            [4.0, 4.0],
            [2.0, 4.0],
            [2.0, 2.0],
            [2.0, 4.0],
            [0.0, 4.0],
        ];
        let b = outer_boundary(&ring);
        assert!(!b.contains(&[2.0, 2.0]), "{b:?}");
        assert_eq!(crate::coverage::polygon::signed_area2(&b), 32.0);
    }

    #[test]
    fn a_hole_the_buffer_closes_off_is_filled() {
        // a C (a 20 m square ring 3 m thick, its mouth 2 m wide on the right), buffered by 2 m: the
        // mouth closes, the 14 m pocket inside stays free of the buffer but is inside the outline
        let c = [
            [0.0, 0.0],
            [20.0, 0.0],
            [20.0, 9.0],
            [17.0, 9.0],
            [17.0, 3.0],
            [3.0, 3.0],
            [3.0, 17.0],
            [17.0, 17.0],
            [17.0, 11.0],
            [20.0, 11.0],
            [20.0, 20.0],
            [0.0, 20.0],
        ];
        let ring = offset(&c, 2.0);
        assert!(crate::coverage::polygon::inside_ring(&ring, [10.0, 10.0]));
        assert!(!ring
            .iter()
            .any(|p| p[0] > 3.0 && p[0] < 17.0 && p[1] > 3.0 && p[1] < 17.0));
        let area = crate::coverage::polygon::signed_area2(&ring) / 2.0;
        // the 24 m square with round corners, less the dip where the arcs round the mouth's two
        // tips meet (at x = 20 + √3)
        let pi = std::f64::consts::PI;
        let dip = 2.0 * (2.0 - (3f64.sqrt() / 2.0 + pi / 3.0));
        let exact = 24.0 * 24.0 - (4.0 - pi) * 4.0 - dip;
        assert!((area - exact).abs() < 0.05, "{area} vs {exact}");
    }
}
