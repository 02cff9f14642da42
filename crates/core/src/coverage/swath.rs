//! Swath lines and their order.
//!
//! **Lines.** In the frame of the line direction (lines are `v = const`), the centre lines sit `s =
//! w·(1 − overlap)` apart, as few as cover the field's `v` range `(n − 1)·s + w ≥ H`, the excess split
//! evenly at both sides. A line sprays where its *band* `[c − w/2, c + w/2]` meets the field: the
//! pieces are the projection onto the line of (field minus exclusions minus headland) ∩ band, so a
//! line over a concave notch or an exclusion is split in several pieces and a slanted border is still
//! reached by the swath's edge (not only by its centre). The projection is exact for polygons: between
//! two consecutive vertex levels inside the band each chord's ends move linearly in `v`, so the union of
//! a chord over that slab is the hull of its two end chords ([`band_pieces`]). With a headland the
//! region's border has arcs; eight more levels are added and the same hull taken (approximate there; the
//! coverage metric measures the result independently). From those pieces the shadows of the
//! exclusions and zones are then taken out ([`super::keepoff`]): a piece is sprayed only where its
//! whole band is clear of them, so no band overlaps an exclusion or a zone.
//!
//! **Order** (the Fields2Cover names, with the same meaning):
//! - `boustrophedon`: lines in the order of their offset, `0, 1, 2, …, n − 1`, each flown opposite to
//!   the previous one (a U-turn of one spacing between neighbours);
//! - `snake`: every other line outwards and the skipped ones on the way back: `0, 2, 4, …, then the odd
//!   ones in decreasing order` (n = 6: `0 2 4 5 3 1`), each flown opposite to the previous one, so that
//!   every turn but one spans two spacings (wide turns for vehicles that cannot turn on the spot).
//!
//! A turn or crossing that would enter a no-fly zone is a [`LegKind::Detour`].
//!
//! Of the four ways to fly an order (it or its reverse, first line forwards or backwards) the one with
//! the shortest entry from `start` and exit to `end` is taken.

use super::keepoff::KeepOff;
use super::polygon::{subtract, union, Frame, Span, P2};

/// One swath line: its offset `v` and the pieces `[u0, u1]` to spray along it.
#[derive(Clone, Debug, PartialEq)]
pub struct Line {
    /// Offset of the centre line in the rotated frame (m).
    pub v: f64,
    /// Sorted disjoint spray pieces along the line.
    pub pieces: Vec<Span>,
}

/// The visiting order of the lines.
#[derive(
    Clone, Copy, Debug, PartialEq, Eq, serde::Serialize, serde::Deserialize, utoipa::ToSchema,
)]
#[serde(rename_all = "snake_case")]
pub enum Pattern {
    /// `0, 1, 2, …`, alternating directions.
    Boustrophedon,
    /// `0, 2, 4, …, 5, 3, 1`, alternating directions.
    Snake,
}

/// What a 2D leg of the pattern is.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum LegKind {
    /// Spraying along a line piece.
    Spray,
    /// From the end of one line to the start of the next (a change of direction).
    Turn,
    /// Along a line across a gap between two of its pieces (not spraying, no change of direction).
    Cross,
    /// Straight on beyond a line's first or last piece (not spraying): `camera.turnaround_m`, so
    /// that the line is entered and left on a straight course ([`overshoot`]).
    Overshoot,
    /// A turn or crossing that would enter a no-fly zone: not flown straight; the planner replaces
    /// it by a climb, a transit leg around or over the zone, and a descent. `turn`: it changes line
    /// (else it crosses a gap along one).
    Detour {
        /// True when it replaces a turn.
        turn: bool,
    },
}

/// A straight 2D leg of the pattern.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Leg {
    /// What it is.
    pub kind: LegKind,
    /// Start (local frame).
    pub from: P2,
    /// End (local frame).
    pub to: P2,
}

impl Leg {
    /// Horizontal length (m).
    pub fn length(&self) -> f64 {
        (self.to[0] - self.from[0]).hypot(self.to[1] - self.from[1])
    }
}

/// Offsets of the centre lines covering `[lo, hi]` with swath `w` and spacing `s`.
pub fn offsets(lo: f64, hi: f64, w: f64, s: f64) -> Vec<f64> {
    let h = hi - lo;
    if h <= 0.0 {
        return Vec::new();
    }
    let n = if h <= w {
        1
    } else {
        ((h - w) / s - 1e-9).ceil() as usize + 1
    };
    let margin = ((n - 1) as f64 * s + w - h) / 2.0;
    (0..n)
        .map(|k| lo - margin + w / 2.0 + k as f64 * s)
        .collect()
}

/// Spray pieces of the line at `c` with half swath `hw`: the projection of region ∩ band.
pub fn band_pieces(frame: &Frame, c: f64, hw: f64, headland: f64) -> Vec<Span> {
    let (lo, hi) = (c - hw, c + hw);
    let mut levels = vec![lo, hi];
    levels.extend(frame.vertex_levels().filter(|v| *v > lo && *v < hi));
    if headland > 0.0 {
        let shifted: Vec<f64> = frame
            .vertex_levels()
            .flat_map(|v| [v - headland, v + headland])
            .collect();
        levels.extend(shifted.into_iter().filter(|v| *v > lo && *v < hi));
        levels.extend((1..8).map(|k| lo + (hi - lo) * k as f64 / 8.0));
    }
    levels.sort_by(f64::total_cmp);
    levels.dedup_by(|a, b| (*a - *b).abs() < 1e-9);
    let mut all: Vec<Span> = Vec::new();
    for w in levels.windows(2) {
        let e = (1e-7f64).min((w[1] - w[0]) / 4.0);
        let (a, b) = (
            frame.chords(w[0] + e, headland),
            frame.chords(w[1] - e, headland),
        );
        if a.len() == b.len() {
            all.extend(a.iter().zip(&b).map(|(x, y)| (x.0.min(y.0), x.1.max(y.1))));
        } else {
            all.extend(a);
            all.extend(b);
        }
    }
    union(all)
        .into_iter()
        .filter(|(a, b)| b - a > 1e-6)
        .collect()
}

/// The lines of a frame (lines with nothing to spray are dropped): each sprays the pieces of its
/// band over the field where the band keeps off every obstacle of `keep` ([`KeepOff`]).
pub fn lines(frame: &Frame, w: f64, spacing: f64, headland: f64, keep: &KeepOff) -> Vec<Line> {
    let (lo, hi) = frame.v_range();
    offsets(lo + headland, hi - headland, w, spacing)
        .into_iter()
        .map(|v| {
            let pieces = band_pieces(frame, v, w / 2.0, headland);
            let shadows = keep.shadows(v, w / 2.0);
            let pieces = if shadows.is_empty() {
                pieces
            } else {
                subtract(&pieces, &shadows)
                    .into_iter()
                    .filter(|(a, b)| b - a > 1e-6)
                    .collect()
            };
            Line { v, pieces }
        })
        .filter(|l| !l.pieces.is_empty())
        .collect()
}

/// The visiting order of `n` lines.
pub fn order(n: usize, pattern: Pattern) -> Vec<usize> {
    match pattern {
        Pattern::Boustrophedon => (0..n).collect(),
        Pattern::Snake => (0..n).step_by(2).chain((1..n).step_by(2).rev()).collect(),
    }
}

/// The 2D legs of the lines flown in `order`, the first one forwards when `forward`.
fn legs_of(frame: &Frame, lines: &[Line], order: &[usize], forward: bool) -> Vec<Leg> {
    let ends = |i: usize| {
        let l = &lines[i];
        (l.pieces.iter())
            .map(|&(a, b)| (frame.to_local(a, l.v), frame.to_local(b, l.v)))
            .collect()
    };
    join_in_order(frame, order, forward, ends)
}

/// The legs of lines `order` flown alternately, the first one forwards when `forward`; `ends(i)`
/// is line `i`'s spray pieces forwards ([`join`]).
pub fn join_in_order(
    frame: &Frame,
    order: &[usize],
    forward: bool,
    ends: impl Fn(usize) -> Vec<(P2, P2)>,
) -> Vec<Leg> {
    let flown = order.iter().enumerate().map(|(k, &i)| {
        let mut e = ends(i);
        if forward != (k % 2 == 0) {
            e.reverse();
            e.iter_mut().for_each(|p| *p = (p.1, p.0));
        }
        e
    });
    join(frame, flown)
}

/// The legs of lines given in flight order, each as its spray pieces in flight order: `spray`
/// along each piece, and from one piece to the next a `cross` (same line; nothing when they
/// touch) or a `turn` (next line), a `detour` where that straight leg would enter a zone.
pub fn join(frame: &Frame, lines: impl IntoIterator<Item = Vec<(P2, P2)>>) -> Vec<Leg> {
    let mut legs: Vec<Leg> = Vec::new();
    for ends in lines {
        for (j, &(a, b)) in ends.iter().enumerate() {
            if let Some(prev) = legs.last().map(|g| g.to) {
                let kind = if frame.blocked(prev, a) {
                    LegKind::Detour { turn: j == 0 }
                } else if j == 0 {
                    LegKind::Turn
                } else {
                    LegKind::Cross
                };
                if j == 0 || d(prev, a) > 1e-9 {
                    legs.push(Leg {
                        kind,
                        from: prev,
                        to: a,
                    });
                }
            }
            legs.push(Leg {
                kind: LegKind::Spray,
                from: a,
                to: b,
            });
        }
    }
    legs
}

/// True for a leg that changes line.
fn changes_line(l: &Leg) -> bool {
    matches!(l.kind, LegKind::Turn | LegKind::Detour { turn: true })
}

/// Where an overshoot of `d` from `p` along the unit direction `u` ends: cut at `within` (the
/// terrain's box `[x0, x1, y0, y1]`), halved up to three times while it would enter a zone; None
/// when nothing is left.
fn overshoot_end(frame: &Frame, p: P2, u: P2, d: f64, within: Option<[f64; 4]>) -> Option<P2> {
    let mut t = d;
    if let Some(b) = within {
        for (k, (lo, hi)) in [(0, (b[0], b[1])), (1, (b[2], b[3]))] {
            if u[k] > 1e-12 {
                t = t.min((hi - p[k]) / u[k]);
            } else if u[k] < -1e-12 {
                t = t.min((lo - p[k]) / u[k]);
            }
        }
    }
    for _ in 0..4 {
        let q = [p[0] + u[0] * t, p[1] + u[1] * t];
        if t <= 1e-6 {
            return None;
        }
        if !frame.blocked(p, q) {
            return Some(q);
        }
        t /= 2.0;
    }
    None
}

fn unit(l: &Leg) -> P2 {
    let n = l.length().max(1e-12);
    [(l.to[0] - l.from[0]) / n, (l.to[1] - l.from[1]) / n]
}

/// `legs` with every line extended by `d` beyond its first and last spray piece
/// ([`LegKind::Overshoot`], straight along that piece), so that a camera's first and last images
/// are taken on a straight line (QGroundControl's turnaround distance); the turns between lines
/// then join the overshoots' ends (a detour where that would enter a zone). Unchanged for `d = 0`.
pub fn overshoot(frame: &Frame, legs: Vec<Leg>, d: f64, within: Option<[f64; 4]>) -> Vec<Leg> {
    if d <= 0.0 || legs.is_empty() {
        return legs;
    }
    let over = |from: P2, to: Option<P2>| {
        to.map(|to| Leg {
            kind: LegKind::Overshoot,
            from,
            to,
        })
    };
    let lead_in = |l: &Leg| {
        let u = unit(l);
        overshoot_end(frame, l.from, [-u[0], -u[1]], d, within)
    };
    let lead_out = |l: &Leg| overshoot_end(frame, l.to, unit(l), d, within);
    let mut out: Vec<Leg> = Vec::with_capacity(legs.len() + 2 * legs.len() / 3);
    out.extend(lead_in(&legs[0]).and_then(|q| over(q, Some(legs[0].from))));
    for (i, l) in legs.iter().enumerate() {
        if !changes_line(l) || i == 0 || i + 1 == legs.len() {
            out.push(*l);
            continue;
        }
        let (before, after) = (&legs[i - 1], &legs[i + 1]);
        out.extend(over(l.from, lead_out(before)));
        let a = out.last().map_or(l.from, |g| g.to);
        let b = lead_in(after).unwrap_or(after.from);
        let turn = if frame.blocked(a, b) {
            LegKind::Detour { turn: true }
        } else {
            LegKind::Turn
        };
        out.push(Leg {
            kind: turn,
            from: a,
            to: b,
        });
        out.extend(over(b, (b != after.from).then_some(after.from)));
    }
    let last = *legs.last().expect("not empty");
    out.extend(over(last.to, lead_out(&last)));
    out
}

fn d(a: P2, b: P2) -> f64 {
    (b[0] - a[0]).hypot(b[1] - a[1])
}

/// The legs of the pattern, entered nearest `start` and left nearest `end` (see the module doc).
pub fn route(frame: &Frame, lines: &[Line], pattern: Pattern, start: P2, end: P2) -> Vec<Leg> {
    let base = order(lines.len(), pattern);
    let rev: Vec<usize> = base.iter().rev().copied().collect();
    let mut best: Option<(f64, Vec<Leg>)> = None;
    for o in [&base, &rev] {
        for fwd in [true, false] {
            let legs = legs_of(frame, lines, o, fwd);
            let (Some(first), Some(last)) = (legs.first(), legs.last()) else {
                return legs;
            };
            let c = d(start, first.from) + d(last.to, end);
            if best.as_ref().is_none_or(|b| c < b.0 - 1e-9) {
                best = Some((c, legs));
            }
        }
    }
    best.map(|b| b.1).unwrap_or_default()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::coverage::polygon::Region;

    #[test]
    fn the_snake_order_visits_every_other_line_out_and_the_rest_back_as_fields2cover_does() {
        assert_eq!(order(6, Pattern::Snake), vec![0, 2, 4, 5, 3, 1]);
        assert_eq!(order(5, Pattern::Snake), vec![0, 2, 4, 3, 1]);
        assert_eq!(order(4, Pattern::Boustrophedon), vec![0, 1, 2, 3]);
        assert_eq!(order(1, Pattern::Snake), vec![0]);
    }

    #[test]
    fn offsets_cover_the_range_with_the_fewest_lines_centred() {
        let o = offsets(0.0, 100.0, 10.0, 10.0);
        assert_eq!(o.len(), 10);
        assert!((o[0] - 5.0).abs() < 1e-9 && (o[9] - 95.0).abs() < 1e-9);
        let o = offsets(0.0, 101.0, 10.0, 10.0);
        assert_eq!(o.len(), 11);
        assert!((o[0] - 10.0 / 2.0 + 4.5).abs() < 1e-9, "{o:?}");
        assert_eq!(offsets(0.0, 3.0, 10.0, 10.0), vec![1.5]);
    }

    #[test]
    fn a_band_over_a_slanted_edge_reaches_the_farthest_point_of_the_field_inside_it() {
        // triangle (0,0) (100,0) (0,100): the band v ∈ [0, 10] reaches u = 100 at v = 0
        let r = Region::new(vec![[0.0, 0.0], [100.0, 0.0], [0.0, 100.0]], vec![]).unwrap();
        let p = band_pieces(&r.rotated(0.0), 5.0, 5.0, 0.0);
        assert_eq!(p.len(), 1);
        assert!(
            p[0].0.abs() < 1e-6 && (p[0].1 - 100.0).abs() < 1e-5,
            "{p:?}"
        );
    }

    #[test]
    fn a_line_across_a_notch_splits_into_two_pieces_and_a_band_grazing_it_does_not() {
        // U shape: notch x ∈ [40, 60], y ∈ [50, 100]
        let u = vec![
            [0.0, 0.0],
            [100.0, 0.0],
            [100.0, 100.0],
            [60.0, 100.0],
            [60.0, 50.0],
            [40.0, 50.0],
            [40.0, 100.0],
            [0.0, 100.0],
        ];
        let f = Region::new(u, vec![]).unwrap().rotated(0.0);
        assert_eq!(band_pieces(&f, 75.0, 5.0, 0.0).len(), 2);
        assert_eq!(band_pieces(&f, 50.0, 5.0, 0.0), vec![(0.0, 100.0)]);
        let p = band_pieces(&f, 52.0, 5.0, 0.0);
        assert_eq!(
            p.len(),
            1,
            "band [47, 57] still has ground under the notch: {p:?}"
        );
    }

    #[test]
    fn a_boustrophedon_route_alternates_directions_and_turns_once_between_lines() {
        let r = Region::new(
            vec![[0.0, 0.0], [100.0, 0.0], [100.0, 40.0], [0.0, 40.0]],
            vec![],
        )
        .unwrap();
        let f = r.rotated(0.0);
        let ls = lines(&f, 10.0, 10.0, 0.0, &KeepOff::of(&f, 10.0, 0.0));
        assert_eq!(ls.len(), 4);
        let legs = route(&f, &ls, Pattern::Boustrophedon, [0.0, 0.0], [0.0, 0.0]);
        let kinds: Vec<LegKind> = legs.iter().map(|l| l.kind).collect();
        use LegKind::*;
        assert_eq!(kinds, vec![Spray, Turn, Spray, Turn, Spray, Turn, Spray]);
        assert!(legs[0].from[0] < 1e-9 && (legs[0].from[1] - 5.0).abs() < 1e-9);
        assert!((legs[2].from[0] - 100.0).abs() < 1e-9 && (legs[1].length() - 10.0).abs() < 1e-9);
        assert!(legs[6].to[0] < 1e-9, "ends near the exit at the origin");
    }

    fn rect_legs(turnaround: f64, within: Option<[f64; 4]>) -> Vec<Leg> {
        let r = Region::new(
            vec![[0.0, 0.0], [100.0, 0.0], [100.0, 30.0], [0.0, 30.0]],
            vec![],
        )
        .unwrap();
        let f = r.rotated(0.0);
        let ls = lines(&f, 10.0, 10.0, 0.0, &KeepOff::of(&f, 10.0, 0.0));
        let legs = route(&f, &ls, Pattern::Boustrophedon, [0.0, 0.0], [0.0, 0.0]);
        overshoot(&f, legs, turnaround, within)
    }

    #[test]
    fn a_turnaround_extends_every_line_straight_on_at_both_ends_and_turns_outside_the_field() {
        use LegKind::*;
        let legs = rect_legs(12.0, None);
        let kinds: Vec<LegKind> = legs.iter().map(|l| l.kind).collect();
        let line = [Overshoot, Spray, Overshoot];
        let want: Vec<LegKind> = [&line[..], &[Turn], &line[..], &[Turn], &line[..]].concat();
        assert_eq!(kinds, want);
        assert!(legs.windows(2).all(|w| w[0].to == w[1].from), "{legs:?}");
        for l in legs.iter().filter(|l| l.kind == Overshoot) {
            assert!((l.length() - 12.0).abs() < 1e-9, "{l:?}");
            assert!((l.from[1] - l.to[1]).abs() < 1e-12, "along the line: {l:?}");
        }
        for l in legs.iter().filter(|l| l.kind == Turn) {
            assert!(l.from[0] < -11.9 || l.from[0] > 111.9, "{l:?}");
        }
        assert_eq!(rect_legs(0.0, None), rect_legs(-1.0, None));
    }

    #[test]
    fn an_overshoot_stops_at_the_terrain_box() {
        let legs = rect_legs(12.0, Some([-5.0, 200.0, -50.0, 50.0]));
        let x: Vec<f64> = legs.iter().map(|l| l.to[0]).collect();
        assert!(
            x.iter().all(|&x| (-5.0 - 1e-9..=112.0 + 1e-9).contains(&x)),
            "{x:?}"
        );
        assert!(x.iter().any(|&x| (x + 5.0).abs() < 1e-9), "{x:?}");
    }
}
