//! A prescription map: application rates by zone over a field (the variable-rate maps farm
//! software exports), in the local frame. Numeric core: no request JSON.
//!
//! - [`Prescription::rate_at`]: a point's zone (the first whose polygons contain it) and its rate,
//!   or the default rate outside every zone.
//! - [`Prescription::split`]: each spray leg of a layout cut where it crosses a zone's boundary, so
//!   that every piece lies in one zone (or outside all); a piece at rate 0 becomes a crossing
//!   (flown, not sprayed).
//! - [`Prescription::area_in`] and [`overlap_m2`]: areas of intersections measured by strips
//!   (the midpoint rule on chords, strips never across a vertex level and at most
//!   [`STRIP_M`] high).

use super::polygon::{crossings, inside_ring, meet, Region, Span, P2};
use super::swath::{Leg, LegKind};

/// A polygon: its outer ring first, then its holes.
pub type Polygon = Vec<Vec<P2>>;

/// Pieces of a split leg shorter than this (m) join the piece before them.
pub const MIN_PIECE_M: f64 = 1e-3;
/// Highest strip of the area integration (m).
pub const STRIP_M: f64 = 0.25;
/// Most strips one area integration uses.
const MAX_STRIPS: usize = 40_000;

/// One zone of a prescription: one feature's polygons and its rate.
#[derive(Clone, Debug, PartialEq)]
pub struct RateZone {
    /// The polygons (a Polygon feature has one, a MultiPolygon several).
    pub polygons: Vec<Polygon>,
    /// Application rate (L/ha).
    pub rate_l_ha: f64,
}

impl RateZone {
    /// True when `p` lies inside one of the polygons (even-odd over each one's rings).
    pub fn contains(&self, p: P2) -> bool {
        self.polygons
            .iter()
            .any(|poly| poly.iter().filter(|r| inside_ring(r, p)).count() % 2 == 1)
    }

    fn rings(&self) -> impl Iterator<Item = &Vec<P2>> {
        self.polygons.iter().flatten()
    }
}

/// Rates by zone, with a default outside every zone.
#[derive(Clone, Debug, PartialEq)]
pub struct Prescription {
    /// The zones in the order given (feature indices).
    pub zones: Vec<RateZone>,
    /// Rate outside every zone (L/ha); 0: not sprayed there.
    pub default_rate_l_ha: f64,
}

impl Prescription {
    /// The zone containing `p` (the first, if several) and the rate there.
    pub fn rate_at(&self, p: P2) -> (Option<usize>, f64) {
        match self.zones.iter().position(|z| z.contains(p)) {
            Some(k) => (Some(k), self.zones[k].rate_l_ha),
            None => (None, self.default_rate_l_ha),
        }
    }

    /// The largest rate of the job (a zone's or the default).
    pub fn max_rate_l_ha(&self) -> f64 {
        self.zones
            .iter()
            .map(|z| z.rate_l_ha)
            .fold(self.default_rate_l_ha, f64::max)
    }

    /// Where (fractions of `a → b`, sorted, inside (0, 1)) the segment crosses a zone's boundary.
    fn cuts(&self, a: P2, b: P2) -> Vec<f64> {
        let d = [b[0] - a[0], b[1] - a[1]];
        let mut ts = Vec::new();
        for r in self.zones.iter().flat_map(RateZone::rings) {
            for i in 0..r.len() {
                let (c, e) = (r[i], r[(i + 1) % r.len()]);
                let f = [e[0] - c[0], e[1] - c[1]];
                let den = d[0] * f[1] - d[1] * f[0];
                if den == 0.0 {
                    continue; // parallel: the pieces beside it decide
                }
                let g = [c[0] - a[0], c[1] - a[1]];
                let t = (g[0] * f[1] - g[1] * f[0]) / den;
                let u = (g[0] * d[1] - g[1] * d[0]) / den;
                if t > 0.0 && t < 1.0 && (0.0..=1.0).contains(&u) {
                    ts.push(t);
                }
            }
        }
        ts.sort_by(f64::total_cmp);
        ts
    }

    /// `leg` cut at the zone boundaries into pieces of one zone each (consecutive, covering it).
    fn split_leg(&self, leg: &Leg) -> Vec<Leg> {
        let (a, b) = (leg.from, leg.to);
        let len = leg.length();
        let at = |t: f64| [a[0] + t * (b[0] - a[0]), a[1] + t * (b[1] - a[1])];
        let mut ends = vec![0.0];
        for t in self.cuts(a, b) {
            if (t - ends[ends.len() - 1]) * len >= MIN_PIECE_M && (1.0 - t) * len >= MIN_PIECE_M {
                ends.push(t);
            }
        }
        ends.push(1.0);
        let mut out: Vec<(Option<usize>, f64, f64)> = Vec::new();
        for w in ends.windows(2) {
            let (zone, _) = self.rate_at(at(0.5 * (w[0] + w[1])));
            match out.last_mut() {
                Some(last) if last.0 == zone => last.2 = w[1],
                _ => out.push((zone, w[0], w[1])),
            }
        }
        out.into_iter()
            .map(|(zone, t0, t1)| {
                let rate = zone.map_or(self.default_rate_l_ha, |k| self.zones[k].rate_l_ha);
                Leg {
                    kind: if rate > 0.0 {
                        LegKind::Spray
                    } else {
                        LegKind::Cross
                    },
                    from: if t0 == 0.0 { a } else { at(t0) },
                    to: if t1 == 1.0 { b } else { at(t1) },
                }
            })
            .collect()
    }

    /// `legs` with every spray leg split at the zone boundaries (see the module doc).
    pub fn split(&self, legs: &[Leg]) -> Vec<Leg> {
        let mut out = Vec::with_capacity(legs.len());
        for l in legs {
            match l.kind {
                LegKind::Spray => out.extend(self.split_leg(l)),
                _ => out.push(*l),
            }
        }
        out
    }

    /// Area (m²) of zone `k` inside `region` (the field minus its exclusions).
    pub fn area_in(&self, k: usize, region: &Region) -> f64 {
        let field: Vec<&[P2]> = region.rings().collect();
        let zone: Vec<&[P2]> = self.zones[k].rings().map(Vec::as_slice).collect();
        meet_area(&field, &zone)
    }
}

/// Area (m²) where zones `a` and `b` overlap.
pub fn overlap_m2(a: &RateZone, b: &RateZone) -> f64 {
    let ra: Vec<&[P2]> = a.rings().map(Vec::as_slice).collect();
    let rb: Vec<&[P2]> = b.rings().map(Vec::as_slice).collect();
    meet_area(&ra, &rb)
}

/// The chords (even-odd) of the rings `rs` on the line `y = v`.
fn chords(rs: &[&[P2]], v: f64, xs: &mut Vec<f64>) -> Vec<Span> {
    xs.clear();
    for r in rs {
        crossings(r, v, xs);
    }
    xs.sort_by(f64::total_cmp);
    xs.chunks_exact(2).map(|c| (c[0], c[1])).collect()
}

/// Area of (rings `a`) ∩ (rings `b`), each even-odd, by strips in `y`.
fn meet_area(a: &[&[P2]], b: &[&[P2]]) -> f64 {
    let span = |rs: &[&[P2]]| {
        rs.iter()
            .flat_map(|r| r.iter())
            .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), p| {
                (lo.min(p[1]), hi.max(p[1]))
            })
    };
    let ((a0, a1), (b0, b1)) = (span(a), span(b));
    let (lo, hi) = (a0.max(b0), a1.min(b1));
    if hi <= lo {
        return 0.0;
    }
    let mut levels: Vec<f64> = a
        .iter()
        .chain(b)
        .flat_map(|r| r.iter().map(|p| p[1]))
        .collect();
    levels.retain(|y| *y > lo && *y < hi);
    levels.extend([lo, hi]);
    levels.sort_by(f64::total_cmp);
    levels.dedup();
    let h = STRIP_M.max((hi - lo) / MAX_STRIPS as f64);
    let (mut xs, mut area) = (Vec::new(), 0.0);
    for w in levels.windows(2) {
        let n = ((w[1] - w[0]) / h).ceil().max(1.0) as usize;
        let dy = (w[1] - w[0]) / n as f64;
        for k in 0..n {
            let v = w[0] + (k as f64 + 0.5) * dy;
            let ca = chords(a, v, &mut xs);
            let cb = chords(b, v, &mut xs);
            area += meet(&ca, &cb) * dy;
        }
    }
    area
}

#[cfg(test)]
mod tests {
    use super::*;

    fn square(x0: f64, y0: f64, s: f64) -> Polygon {
        vec![vec![[x0, y0], [x0 + s, y0], [x0 + s, y0 + s], [x0, y0 + s]]]
    }

    fn rx() -> Prescription {
        Prescription {
            zones: vec![
                RateZone {
                    polygons: vec![square(0.0, 0.0, 50.0)],
                    rate_l_ha: 10.0,
                },
                RateZone {
                    polygons: vec![square(50.0, 0.0, 50.0)],
                    rate_l_ha: 40.0,
                },
            ],
            default_rate_l_ha: 0.0,
        }
    }

    #[test]
    fn a_spray_leg_is_cut_at_each_zone_boundary_and_left_unsprayed_at_rate_zero() {
        let leg = Leg {
            kind: LegKind::Spray,
            from: [-20.0, 25.0],
            to: [130.0, 25.0],
        };
        let out = rx().split(&[leg]);
        let got: Vec<(LegKind, f64, f64)> =
            out.iter().map(|l| (l.kind, l.from[0], l.to[0])).collect();
        assert_eq!(
            got,
            vec![
                (LegKind::Cross, -20.0, 0.0),
                (LegKind::Spray, 0.0, 50.0),
                (LegKind::Spray, 50.0, 100.0),
                (LegKind::Cross, 100.0, 130.0),
            ]
        );
        assert_eq!(rx().rate_at([75.0, 1.0]), (Some(1), 40.0));
        assert_eq!(rx().rate_at([175.0, 1.0]), (None, 0.0));
    }

    #[test]
    fn zones_sharing_an_edge_do_not_overlap_and_a_shifted_one_does_by_its_area() {
        let p = rx();
        assert!(overlap_m2(&p.zones[0], &p.zones[1]).abs() < 1e-9);
        let shifted = RateZone {
            polygons: vec![square(40.0, 10.0, 50.0)],
            rate_l_ha: 1.0,
        };
        let o = overlap_m2(&p.zones[0], &shifted);
        assert!((o - 10.0 * 40.0).abs() < 1e-6, "{o}");
    }

    #[test]
    fn a_zone_s_area_in_the_field_leaves_out_the_field_s_holes_and_what_lies_outside() {
        let field = Region::new(
            vec![[0.0, 0.0], [80.0, 0.0], [80.0, 50.0], [0.0, 50.0]],
            vec![vec![[60.0, 10.0], [70.0, 10.0], [70.0, 20.0], [60.0, 20.0]]],
        )
        .unwrap();
        let p = rx();
        assert!((p.area_in(0, &field) - 2500.0).abs() < 1e-6);
        let a1 = p.area_in(1, &field);
        assert!((a1 - (30.0 * 50.0 - 100.0)).abs() < 1e-6, "{a1}");
    }
}
