//! The analytic segment–zone check. For a segment `A→B`, `s ∈ [0, 1]`:
//!
//! - the band gives one closed interval `[lo, hi]` of `s` (the height is linear in `s`);
//! - the strict inside of the widened shape gives a union of open intervals of `s` on the segment's
//!   line: one root pair of a quadratic for a disc; for a polygon, the pieces between consecutive
//!   boundary crossings whose midpoint is inside, and with a buffer also, per edge, the open strip
//!   around it (a slab clip) and the open discs at its end points — together exactly the points
//!   closer than the buffer to the polygon.
//!
//! The segment violates the zone iff one open interval `(s1, s2)` meets `[lo, hi]`, i.e.
//! `s1 < hi && lo < s2`; the midpoint of `(max(s1, lo), min(s2, hi))` is then a point inside.

use super::{cross, dot, edges, sub, Shape, Zone, P2};

/// Where a segment is inside a zone.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Hit {
    /// Smallest parameter of the violating piece (its infimum; that point itself may be on the boundary).
    pub entry: f64,
    /// A parameter strictly inside the zone.
    pub inside: f64,
}

/// The closed interval of `s ∈ [0, 1]` where `a + s (b − a)` is in `[floor, ceiling]`.
fn band(a: f64, b: f64, floor: f64, ceiling: f64) -> Option<(f64, f64)> {
    let dz = b - a;
    let (lo, hi) = if dz == 0.0 {
        if a >= floor && a <= ceiling {
            (0.0, 1.0)
        } else {
            return None;
        }
    } else {
        let (sf, sc) = ((floor - a) / dz, (ceiling - a) / dz);
        (sf.min(sc).max(0.0), sf.max(sc).min(1.0))
    };
    (lo <= hi).then_some((lo, hi))
}

/// The open interval where the line `a + s d` is strictly inside the disc, if any.
fn disc(a: P2, d: P2, c: P2, r: f64, out: &mut Vec<(f64, f64)>) {
    let w = sub(a, c);
    let qa = dot(d, d);
    let qb = dot(w, d);
    let qc = dot(w, w) - r * r;
    if qa == 0.0 {
        if qc < 0.0 {
            out.push((f64::NEG_INFINITY, f64::INFINITY));
        }
        return;
    }
    let disc = qb * qb - qa * qc;
    if disc <= 0.0 || r <= 0.0 {
        return;
    }
    let root = disc.sqrt();
    // numerically stable pair of roots
    let q = -(qb + qb.signum() * root);
    let (r1, r2) = if q != 0.0 {
        (q / qa, qc / q)
    } else {
        (0.0, 0.0)
    };
    let (s1, s2) = (r1.min(r2), r1.max(r2));
    if s1 < s2 {
        out.push((s1, s2));
    }
}

/// The open interval where the line `a + s d` is strictly inside the strip `{0 < (x − p)·u < |e|,
/// |(x − p)·n| < w}` around the edge `p → p + e`.
fn strip(a: P2, d: P2, p: P2, e: P2, w: f64, out: &mut Vec<(f64, f64)>) {
    let l = dot(e, e).sqrt();
    if l == 0.0 || w <= 0.0 {
        return;
    }
    let u = [e[0] / l, e[1] / l];
    let n = [-u[1], u[0]];
    let r = sub(a, p);
    let (mut lo, mut hi) = (f64::NEG_INFINITY, f64::INFINITY);
    for (f0, f1, min, max) in [
        (dot(r, u), dot(d, u), 0.0, l),
        (dot(r, n), dot(d, n), -w, w),
    ] {
        if f1 == 0.0 {
            if !(f0 > min && f0 < max) {
                return;
            }
        } else {
            let (t0, t1) = ((min - f0) / f1, (max - f0) / f1);
            lo = lo.max(t0.min(t1));
            hi = hi.min(t0.max(t1));
        }
    }
    if lo < hi {
        out.push((lo, hi));
    }
}

/// The open pieces of the line `a + s d` strictly inside a simple polygon.
fn interior(a: P2, d: P2, v: &[P2], out: &mut Vec<(f64, f64)>) {
    let mut cuts: Vec<f64> = Vec::new();
    for (p, q) in edges(v) {
        let e = sub(q, p);
        let den = cross(d, e);
        let w = sub(p, a);
        if den == 0.0 {
            // parallel: a collinear edge bounds pieces at its end points
            if cross(w, d) == 0.0 {
                let dd = dot(d, d);
                cuts.push(dot(w, d) / dd);
                cuts.push(dot(sub(q, a), d) / dd);
            }
            continue;
        }
        let s = cross(w, e) / den;
        let t = cross(w, d) / den;
        if (0.0..=1.0).contains(&t) {
            cuts.push(s);
        }
    }
    cuts.sort_by(f64::total_cmp);
    cuts.dedup();
    for c in cuts.windows(2) {
        let m = 0.5 * (c[0] + c[1]);
        let pm = [a[0] + m * d[0], a[1] + m * d[1]];
        if c[0] < c[1] && super::polygon_signed_distance(pm, v) < 0.0 {
            out.push((c[0], c[1]));
        }
    }
}

impl Zone {
    /// The open intervals of the line through `a`, `b` (parameter `s`, `a` at 0) strictly inside
    /// the widened shape.
    pub fn line_pieces(&self, a: P2, b: P2, out: &mut Vec<(f64, f64)>) {
        let d = sub(b, a);
        if d == [0.0, 0.0] {
            if self.depth_xy(a) > 0.0 {
                out.push((f64::NEG_INFINITY, f64::INFINITY));
            }
            return;
        }
        match &self.shape {
            Shape::Disc { center, radius } => disc(a, d, *center, radius + self.buffer, out),
            Shape::Polygon { vertices } => {
                interior(a, d, vertices, out);
                if self.buffer > 0.0 {
                    for (p, q) in edges(vertices) {
                        disc(a, d, p, self.buffer, out);
                        strip(a, d, p, sub(q, p), self.buffer, out);
                    }
                }
            }
        }
    }

    /// Where the segment `a → b` first violates the zone, or None when it stays clear.
    pub fn first_hit(&self, a: [f64; 3], b: [f64; 3]) -> Option<Hit> {
        let (lo, hi) = band(a[2], b[2], self.floor, self.ceiling)?;
        let mut pieces = Vec::new();
        self.line_pieces([a[0], a[1]], [b[0], b[1]], &mut pieces);
        pieces
            .into_iter()
            .filter(|&(s1, s2)| s1 < hi && lo < s2)
            .map(|(s1, s2)| {
                let (l, h) = (s1.max(lo), s2.min(hi));
                Hit {
                    entry: l,
                    inside: 0.5 * (l + h),
                }
            })
            .min_by(|x, y| x.entry.total_cmp(&y.entry))
    }
}
