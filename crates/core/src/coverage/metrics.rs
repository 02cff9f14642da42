//! How well a set of spray lines covers the field, measured (not assumed): the field minus
//! exclusions is cut into thin strips across the lines (midpoint rule in `v`, strips at most `w/8`
//! high and never across a vertex level or a band edge); on each strip's centre line the exact chords of the region are intersected with the spray
//! pieces of every line whose band contains it, counting multiplicity.

use super::polygon::{meet, total, Frame, Span};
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

/// The `v` levels where the integrand changes form: the region's vertices and every band's edges.
fn breakpoints(frame: &Frame, lines: &[Line], w: f64) -> Vec<f64> {
    let (lo, hi) = frame.v_range();
    let mut b: Vec<f64> = frame.vertex_levels().collect();
    b.extend(lines.iter().flat_map(|l| [l.v - w / 2.0, l.v + w / 2.0]));
    b.retain(|v| *v > lo && *v < hi);
    b.extend([lo, hi]);
    b.sort_by(f64::total_cmp);
    b.dedup_by(|a, c| (*a - *c).abs() < 1e-9);
    b
}

/// Measures how `lines` (swath width `w`) cover the region of `frame` (no headland: the whole field).
/// Strips never straddle a breakpoint, so the midpoint rule only errs where a chord's end crosses a
/// piece's end inside a strip.
pub fn measure(frame: &Frame, lines: &[Line], w: f64) -> Cover {
    let b = breakpoints(frame, lines, w);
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
            for l in lines.iter().filter(|l| (l.v - v).abs() <= w / 2.0) {
                pieces.extend_from_slice(&l.pieces);
            }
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
}
