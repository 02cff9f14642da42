//! Terrain following: the 2D legs of a layout lifted to a 3D polyline at `agl_m` above the exact
//! terrain, with as few vertices as keep the height band `agl_m ± agl_tolerance_m` between them.
//!
//! Every vertex is put at exactly `h(x, y) + agl_m`. A straight piece between two vertices is kept
//! when [`verify_band`] (the verifier's Lipschitz certificate on the exact terrain, the same proof as
//! the clearance of a transit leg) proves the band on all of it; otherwise it is halved and each half
//! tried again. So the band is not sampled but proven segment by segment. Pieces shorter than
//! [`MIN_PIECE_M`] that still fail mean the terrain is too rough for the tolerance: an error, not a
//! silent violation. Turns and crossings are lifted the same way (the band implies their rule,
//! height ≥ `agl_m − agl_tolerance_m`), and [`lift`] re-verifies the assembled polyline: spray
//! segments against the band, the others against its floor.

use super::swath::{Leg, LegKind};
use crate::terrain::Terrain;
use crate::verify::verify_band;

/// Shortest piece the lifting may produce before giving up (m).
pub const MIN_PIECE_M: f64 = 0.05;
/// Terrain evaluations one piece's certificate may spend while building.
const PIECE_BUDGET: u64 = 20_000;
/// Terrain evaluations the final verification of one leg may spend.
const LEG_BUDGET: u64 = 2_000_000;

/// The height band: `agl_m ± tolerance_m` above the ground.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Band {
    /// Nominal height above ground (m).
    pub agl_m: f64,
    /// Allowed deviation (m), > 0.
    pub tolerance_m: f64,
}

/// A lifted layout: the 3D polyline and which vertex range is which leg kind.
#[derive(Clone, Debug, PartialEq)]
pub struct Lifted {
    /// The polyline (local frame, m).
    pub points: Vec<[f64; 3]>,
    /// `(kind, from, to)`: consecutive vertex index ranges, one per leg.
    pub segments: Vec<(LegKind, usize, usize)>,
    /// Smallest height above the exact terrain the verifier found along spray legs (m).
    pub min_agl_m: f64,
    /// Largest such height (m).
    pub max_agl_m: f64,
    /// Smallest height above ground along the turns and crossings (m; +∞ without any).
    pub min_connector_agl_m: f64,
    /// The final verification proved every leg's rule.
    pub verified: bool,
    /// Exact terrain evaluations spent (building and verifying).
    pub checks: u64,
}

/// Why a layout cannot be lifted.
#[derive(Clone, Debug, PartialEq)]
pub struct FollowError {
    /// What failed, where, with the numbers.
    pub detail: String,
}

fn at(t: &dyn Terrain, a: [f64; 2], b: [f64; 2], s: f64, agl: f64) -> [f64; 3] {
    let (x, y) = (a[0] + s * (b[0] - a[0]), a[1] + s * (b[1] - a[1]));
    [x, y, t.height(x, y) + agl]
}

/// The vertices of one leg `a → b` (both ends included), and the evaluations spent; `used` vertices
/// of the `max_points` are already taken by the legs before it.
fn lift_leg(
    t: &dyn Terrain,
    leg: &Leg,
    band: Band,
    used: usize,
    max_points: usize,
) -> Result<(Vec<[f64; 3]>, u64), FollowError> {
    let (a, b) = (leg.from, leg.to);
    let len = leg.length();
    let (lo, hi) = (band.agl_m - band.tolerance_m, band.agl_m + band.tolerance_m);
    let mut out = vec![at(t, a, b, 0.0, band.agl_m)];
    let mut checks = 0;
    // intervals still to prove, the next one on top
    let mut todo: Vec<(f64, [f64; 3])> = vec![(1.0, at(t, a, b, 1.0, band.agl_m))];
    let mut s0 = 0.0;
    while let Some(&(s1, p1)) = todo.last() {
        let p0 = *out.last().expect("starts with a vertex");
        let v = verify_band(t, &[p0, p1], lo, Some(hi), PIECE_BUDGET);
        checks += v.checks;
        if v.feasible {
            out.push(p1);
            todo.pop();
            s0 = s1;
            if used + out.len() - 1 > max_points {
                return Err(FollowError {
                    detail: format!("holding the band needs more than {max_points} vertices"),
                });
            }
            continue;
        }
        if (s1 - s0) * len < MIN_PIECE_M {
            return Err(FollowError {
                detail: format!(
                    "the terrain near ({:.1}, {:.1}) is too rough to hold agl_m = {} ± {} m: widen agl_tolerance_m",
                    p0[0], p0[1], band.agl_m, band.tolerance_m
                ),
            });
        }
        let sm = (s0 + s1) / 2.0;
        todo.push((sm, at(t, a, b, sm, band.agl_m)));
    }
    Ok((out, checks))
}

/// Lifts `legs` (consecutive: each starts where the previous ends) onto `terrain`, at most
/// `max_points` vertices in all, and verifies the result.
pub fn lift(
    terrain: &dyn Terrain,
    legs: &[Leg],
    band: Band,
    max_points: usize,
) -> Result<Lifted, FollowError> {
    let mut points: Vec<[f64; 3]> = Vec::new();
    let mut segments = Vec::with_capacity(legs.len());
    let mut checks = 0;
    for leg in legs {
        let (pts, c) = lift_leg(terrain, leg, band, points.len().max(1), max_points)?;
        checks += c;
        let from = points.len().saturating_sub(1);
        points.extend_from_slice(if points.is_empty() { &pts } else { &pts[1..] });
        segments.push((leg.kind, from, points.len() - 1));
    }
    let (lo, hi) = (band.agl_m - band.tolerance_m, band.agl_m + band.tolerance_m);
    let (mut min_agl, mut max_agl, mut min_conn) =
        (f64::INFINITY, f64::NEG_INFINITY, f64::INFINITY);
    let mut verified = true;
    for &(kind, i, j) in &segments {
        let spray = kind == LegKind::Spray;
        let v = verify_band(terrain, &points[i..=j], lo, spray.then_some(hi), LEG_BUDGET);
        checks += v.checks;
        verified &= v.feasible;
        if spray {
            min_agl = min_agl.min(v.min_clearance_m);
            max_agl = max_agl.max(v.max_agl_m);
        } else {
            min_conn = min_conn.min(v.min_clearance_m);
        }
    }
    Ok(Lifted {
        points,
        segments,
        min_agl_m: min_agl,
        max_agl_m: max_agl,
        min_connector_agl_m: min_conn,
        verified,
        checks,
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::terrain::{Extent, Grid, Peak, Peaks};

    fn ridge() -> Peaks {
        let e = Extent {
            x: 400.0,
            y: 400.0,
            z: 500.0,
        };
        Peaks::new(
            e,
            vec![Peak {
                center: [200.0, 200.0],
                height: 60.0,
                spread: [30.0, 400.0],
            }],
        )
    }

    fn leg(kind: LegKind, from: [f64; 2], to: [f64; 2]) -> Leg {
        Leg { kind, from, to }
    }

    /// Dense independent check: the height above ground at 2000 points of every segment.
    fn sampled_agl(t: &dyn Terrain, pts: &[[f64; 3]]) -> (f64, f64) {
        let (mut lo, mut hi) = (f64::INFINITY, f64::NEG_INFINITY);
        for w in pts.windows(2) {
            for k in 0..=2000 {
                let s = k as f64 / 2000.0;
                let p = crate::geom::lerp(&w[0], &w[1], s);
                let agl = p[2] - t.height(p[0], p[1]);
                lo = lo.min(agl);
                hi = hi.max(agl);
            }
        }
        (lo, hi)
    }

    #[test]
    fn a_spray_line_across_a_ridge_holds_the_band_between_its_vertices() {
        let t = ridge();
        let band = Band {
            agl_m: 3.0,
            tolerance_m: 0.5,
        };
        let l = lift(
            &t,
            &[leg(LegKind::Spray, [10.0, 100.0], [390.0, 100.0])],
            band,
            10_000,
        )
        .unwrap();
        assert!(l.verified);
        assert!(
            l.points.len() > 10,
            "a 60 m ridge needs vertices: {}",
            l.points.len()
        );
        let (lo, hi) = sampled_agl(&t, &l.points);
        assert!(lo >= 2.5 - 1e-6 && hi <= 3.5 + 1e-6, "{lo} {hi}");
        assert!(l.min_agl_m >= 2.5 - 1e-6 && l.max_agl_m <= 3.5 + 1e-6 && l.min_agl_m <= 3.0);
        // a tighter band needs more vertices
        let tight = lift(
            &t,
            &[leg(LegKind::Spray, [10.0, 100.0], [390.0, 100.0])],
            Band {
                tolerance_m: 0.1,
                ..band
            },
            10_000,
        )
        .unwrap();
        assert!(tight.points.len() > l.points.len());
    }

    #[test]
    fn flat_ground_needs_only_the_two_ends_and_segments_index_the_polyline() {
        let g = Grid::new(2, 2, 200.0, 300.0, vec![10.0; 4]);
        let band = Band {
            agl_m: 3.0,
            tolerance_m: 0.5,
        };
        let legs = [
            leg(LegKind::Spray, [0.0, 5.0], [200.0, 5.0]),
            leg(LegKind::Turn, [200.0, 5.0], [200.0, 15.0]),
            leg(LegKind::Spray, [200.0, 15.0], [0.0, 15.0]),
        ];
        let l = lift(&g, &legs, band, 100).unwrap();
        assert_eq!(l.points.len(), 4);
        assert_eq!(
            l.segments,
            vec![
                (LegKind::Spray, 0, 1),
                (LegKind::Turn, 1, 2),
                (LegKind::Spray, 2, 3)
            ]
        );
        assert!(l.points.iter().all(|p| p[2] == 13.0));
    }

    #[test]
    fn a_cliff_in_a_grid_that_no_vertex_spacing_can_follow_is_an_error() {
        // a 100 m step over one 0.01 m cell: no piece ≥ 5 cm can hold ±0.1 m
        let g = Grid::new(
            3,
            3,
            0.01,
            300.0,
            vec![0.0, 100.0, 100.0, 0.0, 100.0, 100.0, 0.0, 100.0, 100.0],
        );
        let e = lift(
            &g,
            &[leg(LegKind::Spray, [0.0, 0.01], [0.02, 0.01])],
            Band {
                agl_m: 3.0,
                tolerance_m: 0.1,
            },
            100,
        )
        .unwrap_err();
        assert!(e.detail.contains("too rough"), "{}", e.detail);
    }

    #[test]
    fn too_many_vertices_is_an_error_naming_the_limit() {
        let t = ridge();
        let e = lift(
            &t,
            &[leg(LegKind::Spray, [10.0, 100.0], [390.0, 100.0])],
            Band {
                agl_m: 3.0,
                tolerance_m: 0.05,
            },
            5,
        )
        .unwrap_err();
        assert!(e.detail.contains("more than 5"), "{}", e.detail);
    }

    #[test]
    fn a_whole_field_over_the_ridge_lifts_with_spray_in_the_band_and_connectors_above_its_floor() {
        use crate::coverage::{layout, Params, Pattern, Region};
        let t = ridge();
        let r = Region::new(
            vec![
                [50.0, 50.0],
                [350.0, 80.0],
                [300.0, 350.0],
                [200.0, 200.0],
                [60.0, 330.0],
            ],
            vec![],
        )
        .unwrap();
        let p = Params {
            swath_width_m: 10.0,
            headland_m: 0.0,
            overlap: 0.0,
            pattern: Pattern::Snake,
            angle_deg: Some(90.0),
            turn_cost_m: 20.0,
            exclusion_buffer_m: 0.0,
            turnaround_m: 0.0,
            within: None,
        };
        let lay = layout(&r, &p, [0.0, 0.0], [0.0, 0.0]).unwrap();
        let band = Band {
            agl_m: 4.0,
            tolerance_m: 0.5,
        };
        let l = lift(&t, &lay.legs, band, 100_000).unwrap();
        assert!(l.verified);
        assert_eq!(l.segments.len(), lay.legs.len());
        for &(kind, i, j) in &l.segments {
            let (lo, hi) = sampled_agl(&t, &l.points[i..=j]);
            assert!(lo >= 3.5 - 1e-6, "{kind:?} {lo}");
            if kind == LegKind::Spray {
                assert!(hi <= 4.5 + 1e-6, "{hi}");
            }
        }
    }
}
