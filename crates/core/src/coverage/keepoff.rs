//! The keep-off rule: no spray band overlaps an exclusion or a no-fly zone.
//!
//! A line at offset `c` sprays the band `[c − w/2, c + w/2]` along each of its pieces: a rectangle
//! with flat ends. No such rectangle may overlap
//! - an exclusion widened by `exclusion_buffer_m` (the points closer than that to it, or in it);
//! - a no-fly zone widened by its buffer, the coverage standoff and `exclusion_buffer_m`, whether or
//!   not it reaches the field (a band may reach beyond the field's border at a slanted edge).
//!
//! So the *shadow* of every such obstacle is taken out of each line's pieces: the `u` where the
//! band's cross-section `{u} × (c − w/2, c + w/2)` meets the obstacle, i.e. the projection onto the
//! line of obstacle ∩ band. The projection is exact, not sampled: a widened ring is the ring plus,
//! per edge, a rectangle (the edge shifted by ± the width) and a disc at its start (the Minkowski
//! sum with a disc); each part is convex, so its shadow is one interval ([`slab_span`] for the
//! polygons, a chord for the discs). A cross-section wholly inside the ring meets no edge: the ring's
//! chords on the band's centre line catch it. The band is taken open by [`TOUCH_M`] at both edges,
//! so a band that only touches an obstacle along its edge is not cut.
//!
//! A piece is therefore sprayed only where its whole band is clear: beside an exclusion, the field
//! under the part of the band that is clear stays unsprayed (the coverage metric measures it).

use super::polygon::{crossings, edge_quad, Frame, Span, P2};
use crate::airspace::Shape;

/// How far inside its edges a band is taken (m): a band edge closer than this to an obstacle
/// counts as touching, not overlapping.
pub const TOUCH_M: f64 = 1e-7;

/// One obstacle in the rotated frame.
#[derive(Clone, Debug)]
enum Obstacle {
    /// A ring (exclusion or polygon zone) widened by `widen` ≥ 0; `v` its ring's `v` range.
    Ring { ring: Vec<P2>, widen: f64, v: Span },
    /// A disc zone, the widening included in the radius.
    Disc { center: P2, radius: f64 },
}

/// The obstacles of one frame that the spray bands keep off.
#[derive(Clone, Debug)]
pub struct KeepOff {
    obstacles: Vec<Obstacle>,
}

fn ring(ring: Vec<P2>, widen: f64) -> Obstacle {
    let v = ring
        .iter()
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), p| {
            (a.min(p[1]), b.max(p[1]))
        });
    Obstacle::Ring { ring, widen, v }
}

/// The `(u, v)` box of an obstacle, its widening included.
fn bbox(o: &Obstacle) -> [f64; 4] {
    match o {
        Obstacle::Disc { center, radius } => [
            center[0] - radius,
            center[1] - radius,
            center[0] + radius,
            center[1] + radius,
        ],
        Obstacle::Ring { ring, widen, v } => {
            let (a, b) = ring
                .iter()
                .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), p| {
                    (a.min(p[0]), b.max(p[0]))
                });
            [a - widen, v.0 - widen, b + widen, v.1 + widen]
        }
    }
}

impl KeepOff {
    /// The exclusions and zones of `frame` (swath `w`) widened by `exclusion_buffer_m`. Zones whose
    /// box stays a swath away from the field's box cannot meet a band and are left out.
    pub fn of(frame: &Frame, w: f64, exclusion_buffer_m: f64) -> Self {
        let e = exclusion_buffer_m;
        let mut obstacles: Vec<Obstacle> = frame.holes.iter().map(|h| ring(h.clone(), e)).collect();
        let (lo, hi) = frame.outer.iter().fold(
            ([f64::INFINITY; 2], [f64::NEG_INFINITY; 2]),
            |(lo, hi), p| {
                (
                    [lo[0].min(p[0]), lo[1].min(p[1])],
                    [hi[0].max(p[0]), hi[1].max(p[1])],
                )
            },
        );
        for z in frame.keep_off() {
            let d = z.buffer + e;
            let o = match &z.shape {
                Shape::Disc { center, radius } => Obstacle::Disc {
                    center: frame.to_frame(*center),
                    radius: radius + d,
                },
                Shape::Polygon { vertices } => {
                    ring(vertices.iter().map(|p| frame.to_frame(*p)).collect(), d)
                }
            };
            let b = bbox(&o);
            if b[0] <= hi[0] && b[2] >= lo[0] && b[1] <= hi[1] + w && b[3] >= lo[1] - w {
                obstacles.push(o);
            }
        }
        Self { obstacles }
    }

    /// True when there is nothing to keep off.
    pub fn is_empty(&self) -> bool {
        self.obstacles.is_empty()
    }

    /// The intervals of `u` where the band of the line `c` with half width `hw` meets an obstacle
    /// (unsorted, may overlap).
    pub fn shadows(&self, c: f64, hw: f64) -> Vec<Span> {
        let (lo, hi) = (c - hw + TOUCH_M, c + hw - TOUCH_M);
        let mut out = Vec::new();
        for o in &self.obstacles {
            match o {
                Obstacle::Disc { center, radius } => disc_span(*center, *radius, lo, hi, &mut out),
                Obstacle::Ring { ring, widen, v } => {
                    if v.1 + widen >= lo && v.0 - widen <= hi {
                        ring_shadow(ring, *widen, (lo, hi), &mut out);
                    }
                }
            }
        }
        out
    }
}

/// The shadow of `ring` widened by `d` on the band `lo ≤ v ≤ hi` (see the module doc).
fn ring_shadow(ring: &[P2], d: f64, (lo, hi): Span, out: &mut Vec<Span>) {
    ring_chords(ring, 0.5 * (lo + hi), out);
    let n = ring.len();
    for i in 0..n {
        let (p, q) = (ring[i], ring[(i + 1) % n]);
        if p[1].min(q[1]) - d > hi || p[1].max(q[1]) + d < lo {
            continue;
        }
        if d <= 0.0 {
            slab_span(&[p, q], lo, hi, out);
            continue;
        }
        disc_span(p, d, lo, hi, out);
        if p != q {
            slab_span(&edge_quad(p, q, d), lo, hi, out);
        }
    }
}

/// The chords of one ring on the line `v` (even–odd, as [`Frame::chords`]).
fn ring_chords(ring: &[P2], v: f64, out: &mut Vec<Span>) {
    let mut xs: Vec<f64> = Vec::new();
    crossings(ring, v, &mut xs);
    xs.sort_by(f64::total_cmp);
    out.extend(xs.chunks_exact(2).map(|c| (c[0], c[1])));
}

/// The `u` range of the convex polygon (or segment) `poly` ∩ the slab `lo ≤ v ≤ hi`, if any: the
/// clipped polygon's vertices are the vertices inside the slab and the edges' crossings of its
/// two lines.
pub fn slab_span(poly: &[P2], lo: f64, hi: f64, out: &mut Vec<Span>) {
    let (mut a, mut b) = (f64::INFINITY, f64::NEG_INFINITY);
    let n = poly.len();
    for i in 0..n {
        let (p, q) = (poly[i], poly[(i + 1) % n]);
        if p[1] >= lo && p[1] <= hi {
            a = a.min(p[0]);
            b = b.max(p[0]);
        }
        for l in [lo, hi] {
            if (p[1] - l) * (q[1] - l) < 0.0 {
                let x = p[0] + (l - p[1]) / (q[1] - p[1]) * (q[0] - p[0]);
                a = a.min(x);
                b = b.max(x);
            }
        }
    }
    if a <= b {
        out.push((a, b));
    }
}

/// The `u` range of the open disc `(c, r)` ∩ the slab `lo ≤ v ≤ hi`, if any.
fn disc_span(c: P2, r: f64, lo: f64, hi: f64, out: &mut Vec<Span>) {
    let dv = c[1] - c[1].clamp(lo, hi);
    if dv.abs() < r {
        let h = (r * r - dv * dv).sqrt();
        out.push((c[0] - h, c[0] + h));
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::coverage::polygon::Region;

    fn square_with_hole(hole: Vec<P2>) -> Frame {
        let outer = vec![[0.0, 0.0], [100.0, 0.0], [100.0, 100.0], [0.0, 100.0]];
        Region::new(outer, vec![hole]).unwrap().rotated(0.0)
    }

    #[test]
    fn a_band_touching_a_hole_along_its_edge_is_not_cut_and_one_reaching_into_it_is() {
        let f = square_with_hole(vec![[40.0, 40.0], [60.0, 40.0], [60.0, 60.0], [40.0, 60.0]]);
        let k = KeepOff::of(&f, 8.0, 0.0);
        assert!(
            k.shadows(36.0, 4.0).is_empty(),
            "band [32, 40] touches y = 40"
        );
        let s = crate::coverage::polygon::union(k.shadows(36.5, 4.0));
        assert_eq!(s, vec![(40.0, 60.0)]);
    }

    #[test]
    fn a_buffer_widens_the_shadow_by_the_round_corner_of_the_widened_hole() {
        let f = square_with_hole(vec![[40.0, 40.0], [60.0, 40.0], [60.0, 60.0], [40.0, 60.0]]);
        let k = KeepOff::of(&f, 8.0, 3.0);
        // band [33, 41] (open by TOUCH_M): the corner discs reach it at full width 3
        let s = crate::coverage::polygon::union(k.shadows(37.0, 4.0));
        assert_eq!(s.len(), 1);
        assert!(
            (s[0].0 - 37.0).abs() < 1e-9 && (s[0].1 - 63.0).abs() < 1e-9,
            "{s:?}"
        );
        // band [29, 37.5]: 0.5 m into the buffer, so the discs give √(3² − 2.5²) on each side
        let s = crate::coverage::polygon::union(k.shadows(33.25, 4.25));
        let h = (9.0f64 - 2.5 * 2.5).sqrt();
        assert!(
            (s[0].0 - (40.0 - h)).abs() < 1e-6 && (s[0].1 - (60.0 + h)).abs() < 1e-6,
            "{s:?}"
        );
        assert!(
            k.shadows(32.0, 4.0).is_empty(),
            "band [28, 36] stays 1 m off"
        );
    }

    #[test]
    fn a_band_inside_a_wide_hole_is_shadowed_by_the_hole_chords_though_it_meets_no_edge() {
        let f = square_with_hole(vec![[20.0, 20.0], [80.0, 20.0], [80.0, 80.0], [20.0, 80.0]]);
        let k = KeepOff::of(&f, 8.0, 0.0);
        let s = crate::coverage::polygon::union(k.shadows(50.0, 4.0));
        assert_eq!(s, vec![(20.0, 80.0)]);
    }

    #[test]
    fn a_zone_beyond_the_field_border_is_kept_off_where_a_band_overhangs_it() {
        // the zone stops 1 m short of the field's border y = 0
        let zone = crate::airspace::Zone {
            name: None,
            shape: Shape::Disc {
                center: [50.0, -10.0],
                radius: 4.0,
            },
            buffer: 0.0,
            floor: f64::NEG_INFINITY,
            ceiling: f64::INFINITY,
        };
        let r = Region::new(
            vec![[0.0, 0.0], [100.0, 0.0], [100.0, 100.0], [0.0, 100.0]],
            vec![],
        )
        .unwrap()
        .with_keep_out(std::slice::from_ref(&zone), 5.0);
        let k = KeepOff::of(&r.rotated(0.0), 8.0, 0.0);
        // widened to 9 m, it reaches y = −1: a band [−2, 6] overhanging the border meets it
        let s = k.shadows(2.0, 4.0);
        let h = (81.0f64 - 64.0).sqrt();
        assert_eq!(s.len(), 1);
        assert!((s[0].0 - (50.0 - h)).abs() < 1e-5, "{s:?}");
        assert!(k.shadows(4.0, 3.0).is_empty());
    }
}
