//! The arrangement as it was built before the grid (every segment tested against every other, nodes
//! merged through a map of cells of side `tol`): the reference the tests hold the fast one to.

use super::{splits, sub};
use std::collections::HashMap;
use uavplan_core::airspace::P2;

/// [`super::arrangement`] by testing all pairs: nodes, neighbours, pairs tested.
pub fn arrangement(ring: &[P2]) -> (Vec<P2>, Vec<Vec<usize>>, usize) {
    let n = ring.len();
    let seg = |i: usize| (ring[i], sub(ring[(i + 1) % n], ring[i]));
    let size = ring
        .iter()
        .fold(0.0f64, |m, p| m.max(p[0].abs()).max(p[1].abs()))
        .max(1.0);
    let tol = 1e-9 * size;
    let mut nodes: Vec<P2> = Vec::new();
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
    (nodes, adj, n * (n - 1))
}
