//! The region in a rotated frame, where the swath lines are `v = const`, and its chords.

use super::{subtract, Region, Span, P2};
use crate::airspace::{Shape, Zone};

impl Region {
    /// The region in the frame `(u, v) = (p·d, p·n)` with `d = (cos a, sin a)`, `n = (−sin a, cos a)`.
    pub fn rotated(&self, angle_rad: f64) -> Frame {
        let (s, c) = angle_rad.sin_cos();
        let f = |r: &[P2]| {
            r.iter()
                .map(|p| [p[0] * c + p[1] * s, -p[0] * s + p[1] * c])
                .collect::<Vec<P2>>()
        };
        Frame {
            sin: s,
            cos: c,
            outer: f(&self.outer),
            holes: self.holes.iter().map(|h| f(h)).collect(),
            // (sin, cos) = (−1, 0) turns v into x, (0, 1) leaves it y
            zone_boxes: (self.zones.iter())
                .map(|z| {
                    let (x, y) = (v_reach(z, -1.0, 0.0), v_reach(z, 0.0, 1.0));
                    [x.0, x.1, y.0, y.1]
                })
                .collect(),
            zones: self.zones.clone(),
            keep_out_v: self.keep_out.iter().map(|z| v_reach(z, s, c)).collect(),
            keep_out: self.keep_out.clone(),
            keep_off: self.keep_off.clone(),
        }
    }
}

/// The `[v_min, v_max]` zone `z` reaches in the frame turned by `(sin, cos)`: a line `v = const`
/// outside it cannot meet the zone.
fn v_reach(z: &Zone, s: f64, c: f64) -> Span {
    let v = |p: &P2| -p[0] * s + p[1] * c;
    let (lo, hi) = match &z.shape {
        Shape::Disc { center, radius } => (v(center) - radius, v(center) + radius),
        Shape::Polygon { vertices } => vertices
            .iter()
            .map(v)
            .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), x| {
                (lo.min(x), hi.max(x))
            }),
    };
    (lo - z.buffer, hi + z.buffer)
}

/// A region in a rotated frame in which the swath lines are `v = const`.
#[derive(Clone, Debug)]
pub struct Frame {
    sin: f64,
    cos: f64,
    /// Outer ring in `(u, v)`.
    pub outer: Vec<P2>,
    /// Exclusions in `(u, v)`.
    pub holes: Vec<Vec<P2>>,
    /// No-fly zones (local frame), as given.
    zones: Vec<Zone>,
    /// Each zone's box `[x0, x1, y0, y1]` (local frame, its buffer included).
    zone_boxes: Vec<[f64; 4]>,
    /// The zones widened by the standoff (local frame).
    keep_out: Vec<Zone>,
    /// The `[v_min, v_max]` each of `keep_out` reaches (its shape widened by its buffer).
    keep_out_v: Vec<Span>,
    /// Every zone widened by the standoff, near the field or not (local frame).
    keep_off: Vec<Zone>,
}

impl Frame {
    /// The local-frame point of `(u, v)`.
    pub fn to_local(&self, u: f64, v: f64) -> P2 {
        [u * self.cos - v * self.sin, u * self.sin + v * self.cos]
    }
    /// `(u, v)` of the local-frame point `p` (the inverse of [`Frame::to_local`]).
    pub fn to_frame(&self, p: P2) -> P2 {
        [
            p[0] * self.cos + p[1] * self.sin,
            -p[0] * self.sin + p[1] * self.cos,
        ]
    }
    /// Every zone widened by the standoff (local frame), also those that do not reach the field:
    /// what the spray bands keep off ([`crate::coverage::keepoff`]).
    pub fn keep_off(&self) -> &[Zone] {
        &self.keep_off
    }
    /// The open intervals of `u` where the line `v` is inside a widened keep-out zone.
    pub fn keep_out_spans(&self, v: f64) -> Vec<Span> {
        // to_local is affine in u: the zone's line parameter s is u itself
        let (a, b) = (self.to_local(0.0, v), self.to_local(1.0, v));
        let mut out = Vec::new();
        for (z, r) in self.keep_out.iter().zip(&self.keep_out_v) {
            if r.0 <= v && v <= r.1 {
                z.line_pieces(a, b, &mut out);
            }
        }
        out
    }
    /// True when the straight leg `a → b` (local frame) enters a zone (as given) horizontally.
    /// A zone whose box the leg's box does not reach is skipped unsolved.
    #[inline]
    pub fn blocked(&self, a: P2, b: P2) -> bool {
        !self.zones.is_empty() && self.blocked_by_zones(a, b)
    }
    fn blocked_by_zones(&self, a: P2, b: P2) -> bool {
        let (x0, x1) = (a[0].min(b[0]), a[0].max(b[0]));
        let (y0, y1) = (a[1].min(b[1]), a[1].max(b[1]));
        let mut s = Vec::new();
        (self.zones.iter().zip(&self.zone_boxes))
            .filter(|(_, r)| r[0] <= x1 && x0 <= r[1] && r[2] <= y1 && y0 <= r[3])
            .any(|(z, _)| {
                s.clear();
                z.line_pieces(a, b, &mut s);
                s.iter().any(|&(s1, s2)| s1 < 1.0 && s2 > 0.0)
            })
    }
    /// `[v_min, v_max]` of the outer ring.
    pub fn v_range(&self) -> Span {
        self.outer
            .iter()
            .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), p| {
                (lo.min(p[1]), hi.max(p[1]))
            })
    }
    fn rings(&self) -> impl Iterator<Item = &[P2]> {
        std::iter::once(self.outer.as_slice()).chain(self.holes.iter().map(|h| h.as_slice()))
    }
    /// Every vertex's `v`.
    pub fn vertex_levels(&self) -> impl Iterator<Item = f64> + '_ {
        self.rings().flat_map(|r| r.iter().map(|p| p[1]))
    }
    /// The chords of the region (field minus exclusions) on the line `v`, sorted, disjoint. With a
    /// headland `d > 0`, the parts within `d` of the outer boundary are removed as well.
    pub fn chords(&self, v: f64, headland: f64) -> Vec<Span> {
        let mut xs: Vec<f64> = Vec::new();
        for r in self.rings() {
            crossings(r, v, &mut xs);
        }
        xs.sort_by(f64::total_cmp);
        let mut chords: Vec<Span> = xs.chunks_exact(2).map(|c| (c[0], c[1])).collect();
        if !self.keep_out.is_empty() {
            chords = subtract(&chords, &self.keep_out_spans(v));
        }
        if headland <= 0.0 {
            return chords;
        }
        let n = self.outer.len();
        let cut: Vec<Span> = (0..n)
            .filter_map(|i| capsule_span(self.outer[i], self.outer[(i + 1) % n], headland, v))
            .collect();
        subtract(&chords, &cut)
    }
}

/// The rectangle of the capsule around the segment `ab` (`a ≠ b`): the segment shifted by `± d`
/// along its normal.
pub fn edge_quad(a: P2, b: P2, d: f64) -> [P2; 4] {
    let (ex, ey) = (b[0] - a[0], b[1] - a[1]);
    let len = ex.hypot(ey);
    let (nx, ny) = (-ey / len * d, ex / len * d);
    [
        [a[0] + nx, a[1] + ny],
        [b[0] + nx, b[1] + ny],
        [b[0] - nx, b[1] - ny],
        [a[0] - nx, a[1] - ny],
    ]
}

/// Pushes the `u` where the edges of `ring` cross the line `v` (an edge counts when exactly one of
/// its ends is above `v`, so a vertex on the line is counted once).
pub fn crossings(ring: &[P2], v: f64, xs: &mut Vec<f64>) {
    for i in 0..ring.len() {
        let (a, b) = (ring[i], ring[(i + 1) % ring.len()]);
        if (a[1] > v) != (b[1] > v) {
            xs.push(a[0] + (v - a[1]) / (b[1] - a[1]) * (b[0] - a[0]));
        }
    }
}

/// The interval of `u` on the line `v` within distance `d` of the segment `ab` (a capsule), if any.
fn capsule_span(a: P2, b: P2, d: f64, v: f64) -> Option<Span> {
    let mut lo = f64::INFINITY;
    let mut hi = f64::NEG_INFINITY;
    for c in [a, b] {
        let dy = v - c[1];
        if dy.abs() <= d {
            let h = (d * d - dy * dy).sqrt();
            lo = lo.min(c[0] - h);
            hi = hi.max(c[0] + h);
        }
    }
    let quad = edge_quad(a, b, d);
    for i in 0..4 {
        let (p, q) = (quad[i], quad[(i + 1) % 4]);
        if (p[1] - v) * (q[1] - v) <= 0.0 && p[1] != q[1] {
            let x = p[0] + (v - p[1]) / (q[1] - p[1]) * (q[0] - p[0]);
            lo = lo.min(x);
            hi = hi.max(x);
        }
    }
    (lo <= hi).then_some((lo, hi))
}
