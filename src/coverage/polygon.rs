//! The field as a validated polygon with holes (exclusions), and the one query the swath generator
//! needs: the chords of the field on a line `v = const` of a rotated frame.
//!
//! Rings are simple (no self-intersection), non-degenerate, with exclusions strictly inside the outer
//! ring and disjoint from each other. A closing vertex equal to the first (GeoJSON) is dropped.

use crate::airspace::Zone;

/// A point `[x, y]` of the local frame (m).
pub type P2 = [f64; 2];

/// Which ring of a field a validation error is about.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Ring {
    /// The field's boundary.
    Outer,
    /// Exclusion `i`.
    Hole(usize),
}

/// What is wrong with a polygon: the ring, the vertex when one is to blame, and why.
#[derive(Clone, Debug, PartialEq)]
pub struct PolygonError {
    /// The ring.
    pub ring: Ring,
    /// The offending vertex index (after dropping a closing duplicate), if any.
    pub vertex: Option<usize>,
    /// What is wrong, with the values.
    pub detail: String,
}

fn err(ring: Ring, vertex: Option<usize>, detail: impl Into<String>) -> PolygonError {
    PolygonError {
        ring,
        vertex,
        detail: detail.into(),
    }
}

/// A field: an outer ring and exclusions (holes), all simple, counter-clockwise outer.
#[derive(Clone, Debug, PartialEq)]
pub struct Region {
    outer: Vec<P2>,
    holes: Vec<Vec<P2>>,
    /// The zones as given (what a leg must not enter).
    zones: Vec<Zone>,
    /// The zones widened by the standoff (what the lines keep out of).
    keep_out: Vec<Zone>,
}

/// Twice the signed area of a ring (positive when counter-clockwise).
pub(crate) fn signed_area2(r: &[P2]) -> f64 {
    (0..r.len())
        .map(|i| {
            let (a, b) = (r[i], r[(i + 1) % r.len()]);
            a[0] * b[1] - b[0] * a[1]
        })
        .sum()
}

fn cross(o: P2, a: P2, b: P2) -> f64 {
    (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0])
}

/// True when the closed segments `ab` and `cd` share a point.
fn segments_touch(a: P2, b: P2, c: P2, d: P2) -> bool {
    let (d1, d2) = (cross(c, d, a), cross(c, d, b));
    let (d3, d4) = (cross(a, b, c), cross(a, b, d));
    let on = |p: P2, q: P2, r: P2| {
        r[0] >= p[0].min(q[0])
            && r[0] <= p[0].max(q[0])
            && r[1] >= p[1].min(q[1])
            && r[1] <= p[1].max(q[1])
    };
    if ((d1 > 0.0 && d2 < 0.0) || (d1 < 0.0 && d2 > 0.0))
        && ((d3 > 0.0 && d4 < 0.0) || (d3 < 0.0 && d4 > 0.0))
    {
        return true;
    }
    (d1 == 0.0 && on(c, d, a))
        || (d2 == 0.0 && on(c, d, b))
        || (d3 == 0.0 && on(a, b, c))
        || (d4 == 0.0 && on(a, b, d))
}

/// Even–odd point-in-ring test.
pub fn inside_ring(r: &[P2], p: P2) -> bool {
    let mut inside = false;
    for i in 0..r.len() {
        let (a, b) = (r[i], r[(i + 1) % r.len()]);
        if (a[1] > p[1]) != (b[1] > p[1])
            && p[0] < a[0] + (p[1] - a[1]) / (b[1] - a[1]) * (b[0] - a[0])
        {
            inside = !inside;
        }
    }
    inside
}

/// Drops a closing duplicate and checks one ring on its own.
fn clean_ring(ring: Ring, mut r: Vec<P2>) -> Result<Vec<P2>, PolygonError> {
    if let Some(i) = r
        .iter()
        .position(|p| !(p[0].is_finite() && p[1].is_finite()))
    {
        return Err(err(ring, Some(i), "coordinates must be finite numbers"));
    }
    if r.len() > 1 && r.first() == r.last() {
        r.pop();
    }
    if r.len() < 3 {
        return Err(err(
            ring,
            None,
            format!(
                "a polygon needs at least 3 distinct vertices, got {}",
                r.len()
            ),
        ));
    }
    for i in 0..r.len() {
        if r[i] == r[(i + 1) % r.len()] {
            return Err(err(
                ring,
                Some((i + 1) % r.len()),
                "repeats the previous vertex",
            ));
        }
    }
    let n = r.len();
    for i in 0..n {
        for j in i + 1..n {
            // adjacent edges share a vertex by construction; skip them
            if j == i + 1 || (i == 0 && j == n - 1) {
                continue;
            }
            if segments_touch(r[i], r[(i + 1) % n], r[j], r[(j + 1) % n]) {
                return Err(err(
                    ring,
                    Some(j),
                    format!(
                        "edge {j}→{} crosses or touches edge {i}→{}: the ring must be simple",
                        (j + 1) % n,
                        (i + 1) % n
                    ),
                ));
            }
        }
    }
    if signed_area2(&r).abs() < 1e-6 {
        return Err(err(ring, None, "the polygon has no area"));
    }
    Ok(r)
}

/// True when some edge of `a` touches some edge of `b`.
fn rings_touch(a: &[P2], b: &[P2]) -> bool {
    (0..a.len()).any(|i| {
        (0..b.len()).any(|j| segments_touch(a[i], a[(i + 1) % a.len()], b[j], b[(j + 1) % b.len()]))
    })
}

impl Region {
    /// Validates a field and its exclusions.
    pub fn new(outer: Vec<P2>, holes: Vec<Vec<P2>>) -> Result<Self, PolygonError> {
        let mut outer = clean_ring(Ring::Outer, outer)?;
        if signed_area2(&outer) < 0.0 {
            outer.reverse();
        }
        let mut clean: Vec<Vec<P2>> = Vec::with_capacity(holes.len());
        for (k, h) in holes.into_iter().enumerate() {
            let h = clean_ring(Ring::Hole(k), h)?;
            if let Some(i) = h.iter().position(|p| !inside_ring(&outer, *p)) {
                return Err(err(
                    Ring::Hole(k),
                    Some(i),
                    "exclusion vertex lies outside the field",
                ));
            }
            if rings_touch(&outer, &h) {
                return Err(err(
                    Ring::Hole(k),
                    None,
                    "exclusion touches the field's boundary",
                ));
            }
            for (j, o) in clean.iter().enumerate() {
                if rings_touch(o, &h) || inside_ring(o, h[0]) || inside_ring(&h, o[0]) {
                    return Err(err(
                        Ring::Hole(k),
                        None,
                        format!("exclusion overlaps exclusion {j}"),
                    ));
                }
            }
            clean.push(h);
        }
        Ok(Self {
            outer,
            holes: clean,
            zones: Vec::new(),
            keep_out: Vec::new(),
        })
    }
    /// The region with no-fly zones taken out (see the module doc): lines keep `standoff_m` (≥ 0)
    /// from each zone's widened shape. Only zones whose widened shape comes near the field matter.
    pub fn with_keep_out(mut self, zones: &[Zone], standoff_m: f64) -> Self {
        let near = |z: &Zone| {
            let mut probe = z.clone();
            probe.buffer += standoff_m;
            box_near(&self.outer, &probe)
        };
        self.zones = zones.iter().filter(|z| near(z)).cloned().collect();
        self.keep_out = self
            .zones
            .iter()
            .map(|z| Zone {
                buffer: z.buffer + standoff_m,
                ..z.clone()
            })
            .collect();
        self
    }
    /// The zones that cut the field (as given, without the standoff).
    pub fn zones(&self) -> &[Zone] {
        &self.zones
    }
    /// The outer ring (counter-clockwise).
    pub fn outer(&self) -> &[P2] {
        &self.outer
    }
    /// The exclusions.
    pub fn holes(&self) -> &[Vec<P2>] {
        &self.holes
    }
    /// Area of the field minus the exclusions (m²).
    pub fn area(&self) -> f64 {
        (signed_area2(&self.outer).abs()
            - self
                .holes
                .iter()
                .map(|h| signed_area2(h).abs())
                .sum::<f64>())
            / 2.0
    }
    /// True when `p` is in the field and not in an exclusion.
    pub fn contains(&self, p: P2) -> bool {
        inside_ring(&self.outer, p) && !self.holes.iter().any(|h| inside_ring(h, p))
    }
    /// Every ring, outer first.
    pub fn rings(&self) -> impl Iterator<Item = &[P2]> {
        std::iter::once(self.outer.as_slice()).chain(self.holes.iter().map(|h| h.as_slice()))
    }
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
            zones: self.zones.clone(),
            keep_out: self.keep_out.clone(),
        }
    }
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
    /// The zones widened by the standoff (local frame).
    keep_out: Vec<Zone>,
}

/// An interval `[lo, hi]` along a line.
pub type Span = (f64, f64);

impl Frame {
    /// The local-frame point of `(u, v)`.
    pub fn to_local(&self, u: f64, v: f64) -> P2 {
        [u * self.cos - v * self.sin, u * self.sin + v * self.cos]
    }
    /// The open intervals of `u` where the line `v` is inside a widened keep-out zone.
    pub fn keep_out_spans(&self, v: f64) -> Vec<Span> {
        // to_local is affine in u: the zone's line parameter s is u itself
        let (a, b) = (self.to_local(0.0, v), self.to_local(1.0, v));
        let mut out = Vec::new();
        for z in &self.keep_out {
            z.line_pieces(a, b, &mut out);
        }
        out
    }
    /// True when the straight leg `a → b` (local frame) enters a zone (as given) horizontally.
    pub fn blocked(&self, a: P2, b: P2) -> bool {
        self.zones.iter().any(|z| {
            let mut s = Vec::new();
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
            for i in 0..r.len() {
                let (a, b) = (r[i], r[(i + 1) % r.len()]);
                if (a[1] > v) != (b[1] > v) {
                    xs.push(a[0] + (v - a[1]) / (b[1] - a[1]) * (b[0] - a[0]));
                }
            }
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
    let (ex, ey) = (b[0] - a[0], b[1] - a[1]);
    let len = ex.hypot(ey);
    let (nx, ny) = (-ey / len * d, ex / len * d);
    let quad = [
        [a[0] + nx, a[1] + ny],
        [b[0] + nx, b[1] + ny],
        [b[0] - nx, b[1] - ny],
        [a[0] - nx, a[1] - ny],
    ];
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

/// True when `z` reaches into the ring `r`'s bounding box (a cheap, conservative filter).
fn box_near(r: &[P2], z: &Zone) -> bool {
    let (lo, hi) = r.iter().fold(
        ([f64::INFINITY; 2], [f64::NEG_INFINITY; 2]),
        |(lo, hi), p| {
            (
                [lo[0].min(p[0]), lo[1].min(p[1])],
                [hi[0].max(p[0]), hi[1].max(p[1])],
            )
        },
    );
    let c = [0.5 * (lo[0] + hi[0]), 0.5 * (lo[1] + hi[1])];
    // the zone's depth is 1-Lipschitz: a zone whose depth at the box centre is below minus half the
    // diagonal cannot reach the box
    let half_diag = 0.5 * (hi[0] - lo[0]).hypot(hi[1] - lo[1]);
    z.depth_xy(c) > -half_diag
}

/// Sorted disjoint union of spans.
pub fn union(mut s: Vec<Span>) -> Vec<Span> {
    s.sort_by(|a, b| a.0.total_cmp(&b.0));
    let mut out: Vec<Span> = Vec::with_capacity(s.len());
    for (lo, hi) in s {
        match out.last_mut() {
            Some(last) if lo <= last.1 => last.1 = last.1.max(hi),
            _ => out.push((lo, hi)),
        }
    }
    out
}

/// `a` minus the union of `cut` (both lists of spans; `a` sorted and disjoint).
pub fn subtract(a: &[Span], cut: &[Span]) -> Vec<Span> {
    let cut = union(cut.to_vec());
    let mut out = Vec::new();
    for &(lo, hi) in a {
        let mut x = lo;
        for &(c0, c1) in &cut {
            if c1 <= x || c0 >= hi {
                continue;
            }
            if c0 > x {
                out.push((x, c0));
            }
            x = x.max(c1);
        }
        if x < hi {
            out.push((x, hi));
        }
    }
    out
}

/// Total length of sorted disjoint spans.
pub fn total(s: &[Span]) -> f64 {
    s.iter().map(|(a, b)| b - a).sum()
}

#[cfg(test)]
mod tests {
    use super::*;

    fn square(x0: f64, y0: f64, s: f64) -> Vec<P2> {
        vec![[x0, y0], [x0 + s, y0], [x0 + s, y0 + s], [x0, y0 + s]]
    }

    #[test]
    fn a_square_with_a_hole_has_the_difference_of_areas_and_two_chords_through_the_hole() {
        let r = Region::new(square(0.0, 0.0, 100.0), vec![square(40.0, 40.0, 20.0)]).unwrap();
        assert_eq!(r.area(), 10_000.0 - 400.0);
        let f = r.rotated(0.0);
        let c = f.chords(50.0, 0.0);
        assert_eq!(c.len(), 2);
        assert!(
            (c[0].0 - 0.0).abs() < 1e-9
                && (c[0].1 - 40.0).abs() < 1e-9
                && (c[1].0 - 60.0).abs() < 1e-9
        );
        assert!(r.contains([10.0, 10.0]) && !r.contains([50.0, 50.0]));
    }

    #[test]
    fn a_headland_shortens_each_chord_by_its_width_at_both_ends() {
        let r = Region::new(square(0.0, 0.0, 100.0), vec![]).unwrap();
        let c = r.rotated(0.0).chords(50.0, 5.0);
        assert_eq!(c.len(), 1);
        assert!(
            (c[0].0 - 5.0).abs() < 1e-9 && (c[0].1 - 95.0).abs() < 1e-9,
            "{c:?}"
        );
        assert!(r.rotated(0.0).chords(3.0, 5.0).is_empty());
    }

    #[test]
    fn a_closing_vertex_is_dropped_and_a_clockwise_ring_is_accepted() {
        let mut ring = square(0.0, 0.0, 10.0);
        ring.reverse();
        ring.push(ring[0]);
        let r = Region::new(ring, vec![]).unwrap();
        assert_eq!(r.outer().len(), 4);
        assert_eq!(r.area(), 100.0);
    }

    #[test]
    fn bad_polygons_are_rejected_naming_the_ring_and_vertex() {
        let bow = vec![[0.0, 0.0], [10.0, 10.0], [10.0, 0.0], [0.0, 10.0]];
        let e = Region::new(bow, vec![]).unwrap_err();
        assert_eq!(e.ring, Ring::Outer);
        assert!(e.detail.contains("simple"), "{}", e.detail);
        let e = Region::new(vec![[0.0, 0.0], [1.0, 1.0]], vec![]).unwrap_err();
        assert!(e.detail.contains("at least 3"));
        let e = Region::new(vec![[0.0, 0.0], [1.0, 1.0], [2.0, 2.0]], vec![]).unwrap_err();
        assert!(e.detail.contains("no area"), "{}", e.detail);
        let e = Region::new(square(0.0, 0.0, 10.0), vec![square(8.0, 8.0, 5.0)]).unwrap_err();
        assert_eq!((e.ring, e.vertex), (Ring::Hole(0), Some(1)));
        let e = Region::new(
            square(0.0, 0.0, 10.0),
            vec![square(2.0, 2.0, 3.0), square(4.0, 4.0, 3.0)],
        )
        .unwrap_err();
        assert_eq!(e.ring, Ring::Hole(1));
        let e = Region::new(vec![[0.0, 0.0], [f64::NAN, 1.0], [1.0, 0.0]], vec![]).unwrap_err();
        assert_eq!(e.vertex, Some(1));
    }

    #[test]
    fn rotating_and_mapping_back_is_the_identity() {
        let r = Region::new(square(3.0, 4.0, 10.0), vec![]).unwrap();
        let f = r.rotated(0.7);
        for (p, q) in r.outer().iter().zip(&f.outer) {
            let b = f.to_local(q[0], q[1]);
            assert!((b[0] - p[0]).abs() < 1e-12 && (b[1] - p[1]).abs() < 1e-12);
        }
    }
}
