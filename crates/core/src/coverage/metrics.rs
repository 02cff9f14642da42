//! How well a set of spray lines covers the field, measured (not assumed): the field minus
//! exclusions is cut into thin strips across the lines (midpoint rule in `v`, strips at most `w/8`
//! high and never across a vertex level or a band edge); on each strip's centre line the exact chords of the region are intersected with the spray
//! pieces of every line whose band contains it, counting multiplicity.

use super::polygon::{meet, total, Frame, Span, P2};
use super::swath::Line;

/// Covered and doubly covered fractions of the region.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Cover {
    /// Fraction of the region under at least one swath.
    pub covered: f64,
    /// Fraction of the region under two swaths or more.
    pub overlap: f64,
    /// Area of the region as integrated here (m²; without keep-out zones, the polygon's area up to
    /// the strip rule's error).
    pub area_m2: f64,
}

/// Most strips one measurement uses.
const MAX_STRIPS: usize = 20_000;

/// The spans covered at least once and at least twice by `pieces` (any order, may overlap).
fn multiplicity(pieces: &[Span]) -> (Vec<Span>, Vec<Span>) {
    let mut ev: Vec<(f64, i32)> = pieces.iter().flat_map(|p| [(p.0, 1), (p.1, -1)]).collect();
    ev.sort_by(|a, b| a.0.total_cmp(&b.0).then(a.1.cmp(&b.1)));
    let (mut once, mut twice) = (Vec::new(), Vec::new());
    let (mut k, mut start1, mut start2) = (0, 0.0, 0.0);
    for (x, d) in ev {
        let before = k;
        k += d;
        if before == 0 && k == 1 {
            start1 = x;
        }
        if before == 1 && k == 0 {
            once.push((start1, x));
        }
        if before == 1 && k == 2 {
            start2 = x;
        }
        if before == 2 && k == 1 {
            twice.push((start2, x));
        }
    }
    (once, twice)
}

/// The `v` levels where the integrand changes form: the region's vertices and `extra` (the band
/// edges), inside the region's `v` range, with its ends.
fn breakpoints(frame: &Frame, extra: impl Iterator<Item = f64>) -> Vec<f64> {
    let (lo, hi) = frame.v_range();
    let mut b: Vec<f64> = frame.vertex_levels().collect();
    b.extend(extra);
    b.retain(|v| *v > lo && *v < hi);
    b.extend([lo, hi]);
    b.sort_by(f64::total_cmp);
    b.dedup_by(|a, c| (*a - *c).abs() < 1e-9);
    b
}

/// The strip rule over the levels `b` (strips at most `w/8` high, never across a level): on each
/// strip's centre line `v`, the region's chords met by the pieces `fill(v, …)` puts there.
fn integrate(frame: &Frame, b: &[f64], w: f64, mut fill: impl FnMut(f64, &mut Vec<Span>)) -> Cover {
    let (lo, hi) = (b[0], b[b.len() - 1]);
    let step = (w / 8.0).max((hi - lo) / MAX_STRIPS as f64);
    let (mut area, mut once, mut twice) = (0.0, 0.0, 0.0);
    let mut pieces: Vec<Span> = Vec::new();
    for s in b.windows(2) {
        let n = ((s[1] - s[0]) / step).ceil().max(1.0) as usize;
        let dv = (s[1] - s[0]) / n as f64;
        for k in 0..n {
            let v = s[0] + (k as f64 + 0.5) * dv;
            let chords = frame.chords(v, 0.0);
            pieces.clear();
            fill(v, &mut pieces);
            let (one, two) = multiplicity(&pieces);
            area += total(&chords) * dv;
            once += meet(&chords, &one) * dv;
            twice += meet(&chords, &two) * dv;
        }
    }
    if area <= 0.0 {
        return Cover {
            covered: 0.0,
            overlap: 0.0,
            area_m2: 0.0,
        };
    }
    Cover {
        covered: once / area,
        overlap: twice / area,
        area_m2: area,
    }
}

/// Measures how `lines` (swath width `w`) cover the region of `frame` (no headland: the whole field).
/// Strips never straddle a breakpoint, so the midpoint rule only errs where a chord's end crosses a
/// piece's end inside a strip.
pub fn measure(frame: &Frame, lines: &[Line], w: f64) -> Cover {
    let b = breakpoints(
        frame,
        lines.iter().flat_map(|l| [l.v - w / 2.0, l.v + w / 2.0]),
    );
    integrate(frame, &b, w, |v, pieces| {
        for l in lines.iter().filter(|l| (l.v - v).abs() <= w / 2.0) {
            pieces.extend_from_slice(&l.pieces);
        }
    })
}

/// The `x` interval where the horizontal line `y` crosses the convex polygon `q`, if it does.
fn row_span(q: &[P2; 4], y: f64) -> Option<Span> {
    let (mut lo, mut hi) = (f64::INFINITY, f64::NEG_INFINITY);
    for i in 0..4 {
        let (p, r) = (q[i], q[(i + 1) % 4]);
        if (p[1] - y) * (r[1] - y) > 0.0 || p[1] == r[1] {
            continue;
        }
        let x = p[0] + (y - p[1]) / (r[1] - p[1]) * (r[0] - p[0]);
        (lo, hi) = (lo.min(x), hi.max(x));
    }
    (hi > lo).then_some((lo, hi))
}

/// Measures how the bands of the spray legs (each a `w` wide rectangle along its leg) cover
/// `region` (minus its exclusions and keep-out zones), for layouts whose lines are not straight
/// (a corridor's): the same strip rule as [`measure`] in the unrotated frame, with each band's
/// exact chord on each strip's centre line.
pub fn measure_bands(region: &super::Region, legs: &[super::Leg], w: f64) -> Cover {
    let frame = region.rotated(0.0);
    let bands: Vec<([P2; 4], Span)> = (legs.iter())
        .filter(|l| l.kind == super::LegKind::Spray && l.length() > 1e-9)
        .map(|l| {
            let n = l.length();
            let h = [
                -(l.to[1] - l.from[1]) / n * w / 2.0,
                (l.to[0] - l.from[0]) / n * w / 2.0,
            ];
            let (a, b) = (l.from, l.to);
            let q = [
                [a[0] + h[0], a[1] + h[1]],
                [b[0] + h[0], b[1] + h[1]],
                [b[0] - h[0], b[1] - h[1]],
                [a[0] - h[0], a[1] - h[1]],
            ];
            let ys = q.map(|p| p[1]);
            let span = (
                ys.iter().copied().fold(f64::INFINITY, f64::min),
                ys.iter().copied().fold(f64::NEG_INFINITY, f64::max),
            );
            (q, span)
        })
        .collect();
    let b = breakpoints(&frame, bands.iter().flat_map(|(q, _)| q.map(|p| p[1])));
    integrate(&frame, &b, w, |y, pieces| {
        let crossing = bands.iter().filter(|(_, r)| r.0 <= y && y <= r.1);
        pieces.extend(crossing.filter_map(|(q, _)| row_span(q, y)));
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::coverage::polygon::Region;

    #[test]
    fn multiplicity_separates_single_and_double_cover() {
        let (one, two) = multiplicity(&[(0.0, 10.0), (5.0, 15.0), (20.0, 30.0)]);
        assert_eq!(one, vec![(0.0, 15.0), (20.0, 30.0)]);
        assert_eq!(two, vec![(5.0, 10.0)]);
        assert_eq!(meet(&[(0.0, 10.0), (12.0, 20.0)], &[(5.0, 14.0)]), 7.0);
    }

    #[test]
    fn half_a_square_under_one_swath_is_half_covered_without_overlap() {
        let f = Region::new(
            vec![[0.0, 0.0], [10.0, 0.0], [10.0, 10.0], [0.0, 10.0]],
            vec![],
        )
        .unwrap()
        .rotated(0.0);
        let c = measure(
            &f,
            &[Line {
                v: 2.5,
                pieces: vec![(0.0, 10.0)],
            }],
            5.0,
        );
        assert!((c.covered - 0.5).abs() < 1e-9 && c.overlap == 0.0, "{c:?}");
        let two = [
            Line {
                v: 2.5,
                pieces: vec![(0.0, 10.0)],
            },
            Line {
                v: 5.0,
                pieces: vec![(0.0, 10.0)],
            },
        ];
        let c = measure(&f, &two, 5.0);
        assert!(
            (c.covered - 0.75).abs() < 1e-9 && (c.overlap - 0.25).abs() < 1e-9,
            "{c:?}"
        );
    }

    #[test]
    fn bands_of_slanted_legs_cover_a_slanted_square_as_the_strip_rule_says() {
        // a square turned by 30°, covered by two legs along its sides' direction
        let (c, s) = (30f64.to_radians().cos(), 30f64.to_radians().sin());
        let at = |u: f64, v: f64| [u * c - v * s, u * s + v * c];
        let r = Region::new(
            vec![at(0.0, 0.0), at(10.0, 0.0), at(10.0, 10.0), at(0.0, 10.0)],
            vec![],
        )
        .unwrap();
        let leg = |v: f64| crate::coverage::Leg {
            kind: crate::coverage::LegKind::Spray,
            from: at(0.0, v),
            to: at(10.0, v),
        };
        let cov = measure_bands(&r, &[leg(2.5)], 5.0);
        assert!(
            (cov.covered - 0.5).abs() < 1e-3 && cov.overlap == 0.0,
            "{cov:?}"
        );
        let cov = measure_bands(&r, &[leg(2.5), leg(5.0)], 5.0);
        assert!(
            (cov.covered - 0.75).abs() < 1e-3 && (cov.overlap - 0.25).abs() < 1e-3,
            "{cov:?}"
        );
        assert!((cov.area_m2 - 100.0).abs() < 1e-6, "{cov:?}");
    }
}
