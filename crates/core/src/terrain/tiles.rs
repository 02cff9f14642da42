//! A coarse map of a [`Grid`](super::Grid)'s heights: the lowest and highest node of every tile of
//! `TILE × TILE` cells. Every height interpolated in a cell lies between the extremes of its tile,
//! so the cost function can skip the lookup of a sample that is provably clear of its tile (the
//! local form of the skip above the whole field).

/// `log2` of the tile side in cells.
const SHIFT: u32 = 3;
/// Cells per tile side.
const TILE: usize = 1 << SHIFT;

/// The lowest and highest node per tile, tiles in row-major order.
#[derive(Clone, Debug)]
pub struct Tiles {
    cols: usize,
    ranges: Vec<[f64; 2]>,
}

/// The node indices `first ..= last` that the cells of tile `t` touch, for `nodes` nodes along an
/// axis (cells `0 ..= nodes − 2`; a tile's last cell reaches the next tile's first node).
fn node_span(t: usize, nodes: usize) -> (usize, usize) {
    let first = t << SHIFT;
    (first, (first + TILE).min(nodes - 1))
}

/// Tiles along an axis of `nodes ≥ 2` nodes: the tile of its last cell, `nodes − 2`, plus one.
fn tile_count(nodes: usize) -> usize {
    ((nodes - 2) >> SHIFT) + 1
}

/// `[min, max]` of two ranges.
fn merge(a: [f64; 2], b: [f64; 2]) -> [f64; 2] {
    [
        if b[0] < a[0] { b[0] } else { a[0] },
        if b[1] > a[1] { b[1] } else { a[1] },
    ]
}

const EMPTY: [f64; 2] = [f64::INFINITY, f64::NEG_INFINITY];

/// `[min, max]` of a full tile's nodes along a row (fixed length: unrolled, one min and one max
/// instruction per node).
#[inline(always)]
fn extremes(nodes: &[f64; TILE + 1]) -> [f64; 2] {
    nodes[1..]
        .iter()
        .fold([nodes[0]; 2], |m, &h| merge(m, [h, h]))
}

impl Tiles {
    /// The map of a `rows × cols` row-major grid (`rows, cols ≥ 2`): per node row the extremes of
    /// each tile's columns first, then per tile the extremes of its rows (each node read once, or twice at a tile border).
    pub fn new(rows: usize, cols: usize, heights: &[f64]) -> Self {
        let (tile_rows, tile_cols) = (tile_count(rows), tile_count(cols));
        let mut per_row = Vec::with_capacity(rows * tile_cols);
        for row in heights.chunks_exact(cols) {
            per_row.extend((0..tile_cols).map(|tc| {
                let (a, b) = node_span(tc, cols);
                match <&[f64; TILE + 1]>::try_from(&row[a..=b]) {
                    Ok(full) => extremes(full),
                    Err(_) => row[a..=b].iter().fold(EMPTY, |m, &h| merge(m, [h, h])),
                }
            }));
        }
        let mut ranges = Vec::with_capacity(tile_rows * tile_cols);
        for tr in 0..tile_rows {
            let (a, b) = node_span(tr, rows);
            let start = ranges.len();
            ranges.extend_from_slice(&per_row[a * tile_cols..(a + 1) * tile_cols]);
            for r in a + 1..=b {
                let row = &per_row[r * tile_cols..(r + 1) * tile_cols];
                for (acc, &v) in ranges[start..].iter_mut().zip(row) {
                    *acc = merge(*acc, v);
                }
            }
        }
        Self {
            cols: tile_cols,
            ranges,
        }
    }

    /// `1 / TILE`: the tile of cell `(r, c)` is `⌊r / TILE⌋ · columns() + ⌊c / TILE⌋` (a power of
    /// two, so the division is exact in floating point too).
    pub const INV_SIDE: f64 = 1.0 / TILE as f64;

    /// Tiles per row.
    pub fn columns(&self) -> usize {
        self.cols
    }

    /// `[lowest, highest]` node of the tile holding cell `(r, c)` (a cell of the grid).
    #[inline(always)]
    pub fn range(&self, r: usize, c: usize) -> [f64; 2] {
        self.range_at((r >> SHIFT) * self.cols + (c >> SHIFT))
    }

    /// `[lowest, highest]` node of tile `t` (row-major).
    #[inline(always)]
    pub fn range_at(&self, t: usize) -> [f64; 2] {
        self.ranges[t]
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_cell_lies_within_its_tile_range_and_the_range_is_attained() {
        // sizes around the tile side exercise the last, partial tile (and a one-cell axis)
        for (rows, cols) in [(2, 2), (9, 9), (10, 17), (18, 25), (3, 40)] {
            let h: Vec<f64> = (0..rows * cols)
                .map(|i| ((i * 7919) % 103) as f64 - 50.0)
                .collect();
            let t = Tiles::new(rows, cols, &h);
            let mut seen = vec![EMPTY; t.ranges.len()];
            for r in 0..rows - 1 {
                for c in 0..cols - 1 {
                    let [lo, hi] = t.range(r, c);
                    let i = (r >> SHIFT) * t.cols + (c >> SHIFT);
                    for (rr, cc) in [(r, c), (r, c + 1), (r + 1, c), (r + 1, c + 1)] {
                        let v = h[rr * cols + cc];
                        assert!(lo <= v && v <= hi, "{rows}x{cols} cell {r},{c}");
                        seen[i] = merge(seen[i], [v, v]);
                    }
                }
            }
            // the ranges are tight: each is exactly the extremes of the nodes its cells touch
            assert_eq!(seen, t.ranges, "{rows}x{cols}");
        }
    }
}
