//! The A* search over the route lattice: nodes `x + nx·(y + ny·z)`, then the start (`n`) and the
//! goal (`n + 1`). Lattice nodes move to their 26 neighbours, the start to the 124 nodes of its
//! 5 × 5 × 5 block, and nodes within two cells of the goal try the goal. The open list pops the
//! lowest estimate first, the lowest id among equal estimates.

use super::free::FreeSpace;
use std::cmp::Ordering;
use std::collections::BinaryHeap;
use uavplan_core::geom::dist;

/// Node counts and spacings of the lattice along x, y, z.
#[derive(Clone, Copy)]
pub(super) struct Lattice {
    pub n: [usize; 3],
    pub d: [f64; 3],
}

impl Lattice {
    /// Number of lattice nodes.
    pub fn len(&self) -> usize {
        self.n[0] * self.n[1] * self.n[2]
    }
    /// Position of lattice node `i`.
    pub fn pos(&self, i: usize) -> [f64; 3] {
        let [nx, ny, _] = self.n;
        let (x, rest) = (i % nx, i / nx);
        let (y, z) = (rest % ny, rest / ny);
        [
            x as f64 * self.d[0],
            y as f64 * self.d[1],
            z as f64 * self.d[2],
        ]
    }
    fn cell_of(&self, p: [f64; 3]) -> [isize; 3] {
        [0, 1, 2].map(|a| (p[a] / self.d[a]) as isize)
    }
}

/// What the search reads and fills of the lattice cache: node positions, node and unit-edge states
/// (0 unknown, 1 free, 2 blocked).
pub(super) struct Checks<'a> {
    pub pts: &'a [[f64; 3]],
    pub node: &'a mut [u8],
    pub edge: &'a mut [u8],
}

/// An open-list entry: the estimate as a key that orders like `f64::total_cmp` (the same
/// transformation of the bits, done once per push instead of in every comparison), and the node.
#[derive(PartialEq, Eq)]
struct Open(i64, usize);
impl Open {
    fn new(estimate: f64, node: usize) -> Self {
        let bits = estimate.to_bits() as i64;
        Self(bits ^ (((bits >> 63) as u64) >> 1) as i64, node)
    }
}
impl PartialOrd for Open {
    fn partial_cmp(&self, o: &Self) -> Option<Ordering> {
        Some(self.cmp(o))
    }
}
impl Ord for Open {
    /// The heap pops the greatest: the lowest estimate, then the lowest node.
    fn cmp(&self, o: &Self) -> Ordering {
        o.0.cmp(&self.0).then(o.1.cmp(&self.1))
    }
}

/// Costs so far, parents and the open list of one search.
struct Search {
    g: Vec<f64>,
    parent: Vec<usize>,
    open: BinaryHeap<Open>,
    goal: [f64; 3],
}

impl Search {
    /// Reaches `v` from `u` when that is cheaper than before and `clear()` (asked only then).
    #[inline(always)]
    fn relax(
        &mut self,
        (u, pu): (usize, [f64; 3]),
        (v, pv): (usize, [f64; 3]),
        factor: f64,
        clear: impl FnOnce() -> bool,
    ) {
        let c = self.g[u] + dist(&pu, &pv) * factor;
        if c >= self.g[v] {
            return;
        }
        if clear() {
            self.g[v] = c;
            self.parent[v] = u;
            self.open.push(Open::new(c + dist(&pv, &self.goal), v));
        }
    }
}

/// The lattice path from `start` to `goal` as points (start and goal included), or `None`; edges
/// into column `c` cost `column[c]` times their length (infinite: not entered).
pub(super) fn search(
    lat: Lattice,
    (start, goal): ([f64; 3], [f64; 3]),
    column: &[f64],
    free: &FreeSpace,
    checks: Checks,
) -> Option<Vec<[f64; 3]>> {
    let Checks { pts, node, edge } = checks;
    let n = lat.len();
    let [nx, ny, nz] = lat.n;
    let nxy = nx * ny;
    let (start_id, goal_id) = (n, n + 1);
    let at = |id: usize| match id {
        _ if id == start_id => start,
        _ if id == goal_id => goal,
        _ => pts[id],
    };
    let mut s = Search {
        g: vec![f64::INFINITY; n + 2],
        parent: vec![usize::MAX; n + 2],
        open: BinaryHeap::new(),
        goal,
    };
    let mut closed = vec![false; n + 2];
    s.g[start_id] = 0.0;
    s.open.push(Open::new(dist(&start, &goal), start_id));
    let [gi, gj, gk] = lat.cell_of(goal);
    // unit moves in the order (dz, dy, dx) ascending; slot `m` of a node's 27 edge states
    let offset: [isize; 27] = std::array::from_fn(|m| {
        let [i, j, k] = [m % 3, m / 3 % 3, m / 9].map(|a| a as isize - 1);
        i + nx as isize * (j + ny as isize * k)
    });
    let mut expansions = 0usize;
    while let Some(Open(_, u)) = s.open.pop() {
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
        let [ci, cj, ck] = if u == start_id {
            lat.cell_of(start)
        } else {
            [u % nx, u / nx % ny, u / nxy].map(|a| a as isize)
        };
        if (ci - gi).abs() <= 2 && (cj - gj).abs() <= 2 && (ck - gk).abs() <= 2 {
            s.relax((u, pu), (goal_id, goal), 1.0, || free.segment(pu, goal));
        }
        // a lattice node `v` reached by move `m` (`None` from the start)
        let mut visit = |v: usize, m: Option<usize>| {
            if closed[v] {
                return;
            }
            let pv = pts[v];
            let factor = column[v % nxy];
            if factor.is_infinite() {
                return; // an infinite penalty blocks the avoided corridor
            }
            if node[v] == 0 {
                node[v] = if free.point(pv) { 1 } else { 2 };
            }
            if node[v] == 2 {
                return;
            }
            s.relax((u, pu), (v, pv), factor, || match m {
                Some(m) => {
                    let k = 27 * u + m;
                    if edge[k] == 0 {
                        edge[k] = if free.segment(pu, pv) { 1 } else { 2 };
                    }
                    edge[k] == 1
                }
                None => free.segment(pu, pv),
            });
        };
        let inner = |c: isize, n: usize| c >= 1 && c + 1 < n as isize;
        if u != start_id && inner(ci, nx) && inner(cj, ny) && inner(ck, nz) {
            for (m, &o) in offset.iter().enumerate() {
                if m != 13 {
                    visit(u.wrapping_add_signed(o), Some(m));
                }
            }
            continue;
        }
        let r: isize = if u == start_id { 2 } else { 1 };
        for kk in -r..=r {
            for jj in -r..=r {
                for ii in -r..=r {
                    let (x, y, z) = (ci + ii, cj + jj, ck + kk);
                    if (ii, jj, kk) == (0, 0, 0) && u != start_id
                        || !(0..nx as isize).contains(&x)
                        || !(0..ny as isize).contains(&y)
                        || !(0..nz as isize).contains(&z)
                    {
                        continue;
                    }
                    let v = x as usize + nx * (y as usize + ny * z as usize);
                    let m = (ii + 1 + 3 * (jj + 1) + 9 * (kk + 1)) as usize;
                    visit(v, (u != start_id).then_some(m));
                }
            }
        }
    }
    if s.parent[goal_id] == usize::MAX {
        return None;
    }
    let mut ids = vec![goal_id];
    while *ids.last()? != start_id {
        ids.push(s.parent[*ids.last()?]);
    }
    Some(ids.into_iter().rev().map(at).collect())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_open_list_pops_in_the_order_of_total_cmp_then_the_lower_node() {
        let keys = [3.5, -0.0, 0.0, 1e-300, -2.0, 3.5, f64::INFINITY, 7.25, 3.5];
        let mut heap: BinaryHeap<Open> = keys
            .iter()
            .enumerate()
            .map(|(i, &f)| Open::new(f, 100 - i))
            .collect();
        let mut want: Vec<(f64, usize)> = keys
            .iter()
            .enumerate()
            .map(|(i, &f)| (f, 100 - i))
            .collect();
        want.sort_by(|a, b| a.0.total_cmp(&b.0).then(a.1.cmp(&b.1)));
        let popped: Vec<usize> = std::iter::from_fn(|| heap.pop().map(|o| o.1)).collect();
        assert_eq!(popped, want.iter().map(|w| w.1).collect::<Vec<_>>());
    }
}
