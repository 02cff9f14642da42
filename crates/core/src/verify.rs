//! Verification of a returned polyline against the **exact** terrain, segment by segment.
//!
//! The optimizer's cost looks at a finite set of curve samples on an approximate height field, and
//! optimizers learn to slip between samples. What the service returns is therefore judged here, on the
//! polyline that will actually be flown:
//!
//! 1. every vertex lies inside the box (the box is convex, so then every segment does);
//! 2. on every segment `A→B`, `g(s) = z(s) − h(x(s), y(s)) − clearance ≥ 0` for all `s ∈ [0, 1]`
//!    (and `h + max_agl − z ≥ 0` when a ceiling is set). `g` is Lipschitz in `s` with constant
//!    `L = |B_z − A_z| + |B_xy − A_xy| · slope_bound(bounding rectangle)`, where
//!    [`Terrain::slope_bound`] is a rigorous local bound of `|∇h|`. On an interval of width `w` with end
//!    values `g0, g1`, `min g ≥ (g0 + g1 − L·w)/2`. An interval whose bound is `≥ −TOLERANCE_M` is
//!    certified; otherwise it is halved (the bound tightens quadratically near the terrain). A negative
//!    evaluated value is a violation. An interval that cannot be certified within the check budget
//!    counts as a violation (conservative).
//!
//! 3. no segment passes over ground without data ([`Terrain::nodata_along`]: nodata cells of a DEM);
//! 4. with no-fly zones ([`verify_path`]), no segment enters one: an analytic segment–zone test
//!    ([`crate::airspace`]), not sampling; the first violation names the zone.
//!
//! So `feasible = true` is a proof (up to `TOLERANCE_M`, 1 µm) that the flown polyline clears the exact
//! terrain everywhere, not only at its vertices.

use crate::airspace::Airspace;
use crate::geom::lerp;
use crate::mission::Mission;
use crate::terrain::Terrain;

/// Slack of the certificate (metres).
pub const TOLERANCE_M: f64 = 1e-6;
/// Most terrain evaluations one verification may spend.
pub const CHECK_BUDGET: u64 = 4_000_000;

/// The first point of the polyline found inside a no-fly zone.
#[derive(Clone, Debug, PartialEq, serde::Serialize, serde::Deserialize, utoipa::ToSchema)]
pub struct ZoneViolation {
    /// Index of the zone (`airspace.no_fly` first, then the GeoJSON zones in order).
    pub zone: usize,
    /// The zone's name, if it has one.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub name: Option<String>,
    /// Index of the waypoint segment (from waypoint `segment` to `segment + 1`).
    pub segment: usize,
    /// A point of that segment inside the zone.
    #[schema(value_type = Vec<f64>)]
    pub position: [f64; 3],
}

/// The verdict on a polyline.
#[derive(Clone, Debug, PartialEq, serde::Serialize, serde::Deserialize, utoipa::ToSchema)]
pub struct Verification {
    /// Proven inside the box and clear of terrain + clearance (and under the ceiling) everywhere.
    pub feasible: bool,
    /// Every vertex inside the box.
    pub inside_box: bool,
    /// Smallest height above the exact terrain found at the vertices and the verifier's check points (m).
    pub min_clearance_m: f64,
    /// Largest height above the exact terrain found at those points (m).
    pub max_agl_m: f64,
    /// Exact terrain evaluations spent.
    pub checks: u64,
    /// The first point found in violation, if any.
    #[schema(value_type = Option<Vec<f64>>)]
    pub first_violation: Option<[f64; 3]>,
    /// The first no-fly zone the polyline enters, if any.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub zone_violation: Option<ZoneViolation>,
}

struct Probe<'a> {
    terrain: &'a dyn Terrain,
    clearance: f64,
    ceiling: Option<f64>,
    checks: u64,
    min_agl: f64,
    max_agl: f64,
}

/// `(g_clear, g_ceiling)` at a point: both must be ≥ 0.
type Margins = (f64, f64);

/// A piece `[s0, s1]` of a segment still to check, with the margins at its two ends.
type Piece = (f64, f64, Margins, Margins);

impl Probe<'_> {
    /// `(g_clear, g_ceiling)` at a point; both must be ≥ 0.
    fn g(&mut self, p: [f64; 3]) -> (f64, f64) {
        self.checks += 1;
        let agl = p[2] - self.terrain.height(p[0], p[1]);
        self.min_agl = self.min_agl.min(agl);
        self.max_agl = self.max_agl.max(agl);
        (
            agl - self.clearance,
            self.ceiling.map_or(f64::INFINITY, |c| c - agl),
        )
    }
}

/// Verifies the polyline `pts` for `mission` over `terrain`.
pub fn verify_polyline(terrain: &dyn Terrain, mission: &Mission, pts: &[[f64; 3]]) -> Verification {
    verify_band(
        terrain,
        pts,
        mission.min_clearance_m(),
        mission.max_agl_m(),
        CHECK_BUDGET,
    )
}

/// Verifies that `pts` stays at least `clearance` and (when given) at most `ceiling` metres above the
/// exact terrain everywhere, spending at most `budget` terrain evaluations (the same certificate as
/// [`verify_polyline`]; coverage uses it for the spray band `agl_m ± agl_tolerance_m`).
pub fn verify_band(
    terrain: &dyn Terrain,
    pts: &[[f64; 3]],
    clearance: f64,
    ceiling: Option<f64>,
    budget: u64,
) -> Verification {
    let e = terrain.extent();
    let inside_box = pts.iter().all(|p| e.contains(*p));
    let mut probe = Probe {
        terrain,
        clearance,
        ceiling,
        checks: 0,
        min_agl: f64::INFINITY,
        max_agl: f64::NEG_INFINITY,
    };
    let mut first_violation = if inside_box {
        None
    } else {
        pts.iter().find(|p| !e.contains(**p)).copied()
    };
    let mut feasible = inside_box;
    let bad = |g: (f64, f64)| g.0 < -TOLERANCE_M || g.1 < -TOLERANCE_M;
    let mut stack: Vec<Piece> = Vec::with_capacity(64);
    let mut ga = probe.g(pts[0]);
    if bad(ga) {
        feasible = false;
        first_violation.get_or_insert(pts[0]);
    }
    for w in pts.windows(2) {
        let (a, b) = (w[0], w[1]);
        let gb = probe.g(b);
        if bad(gb) {
            feasible = false;
            first_violation.get_or_insert(b);
        }
        if let Some(s) = terrain.nodata_along([a[0], a[1]], [b[0], b[1]]) {
            // ground without data is not flyable, whatever the height
            feasible = false;
            first_violation.get_or_insert(lerp(&a, &b, s));
        }
        let lz = (b[2] - a[2]).abs();
        let lxy = (b[0] - a[0]).hypot(b[1] - a[1]);
        stack.clear();
        stack.push((0.0, 1.0, ga, gb));
        while let Some((s0, s1, g0, g1)) = stack.pop() {
            let width = s1 - s0;
            let (p0, p1) = (lerp(&a, &b, s0), lerp(&a, &b, s1));
            let slope = terrain.slope_bound(
                p0[0].min(p1[0]),
                p0[1].min(p1[1]),
                p0[0].max(p1[0]),
                p0[1].max(p1[1]),
            );
            let l = lz + lxy * slope;
            let lb_clear = (g0.0 + g1.0 - l * width) / 2.0;
            let lb_ceil = (g0.1 + g1.1 - l * width) / 2.0;
            // Certify or split (waypoints are close, so most segments certify at once).
            if lb_clear >= -TOLERANCE_M && lb_ceil >= -TOLERANCE_M {
                continue;
            }
            if probe.checks >= budget || width < 1e-12 {
                feasible = false;
                first_violation.get_or_insert(lerp(&a, &b, (s0 + s1) / 2.0));
                continue;
            }
            let sm = (s0 + s1) / 2.0;
            let pm = lerp(&a, &b, sm);
            let gm = probe.g(pm);
            if bad(gm) {
                feasible = false;
                first_violation.get_or_insert(pm);
                continue;
            }
            stack.push((s0, sm, g0, gm));
            stack.push((sm, s1, gm, g1));
        }
        ga = gb;
    }
    Verification {
        feasible,
        inside_box,
        min_clearance_m: probe.min_agl,
        max_agl_m: probe.max_agl,
        checks: probe.checks,
        first_violation,
        zone_violation: None,
    }
}

/// [`verify_polyline`], and no segment inside any zone of `airspace` (checked analytically).
pub fn verify_path(
    terrain: &dyn Terrain,
    mission: &Mission,
    airspace: &Airspace,
    pts: &[[f64; 3]],
) -> Verification {
    with_zones(verify_polyline(terrain, mission, pts), airspace, pts)
}

/// `v` with the first zone of `airspace` that `pts` enters, if any (infeasible then).
fn with_zones(mut v: Verification, airspace: &Airspace, pts: &[[f64; 3]]) -> Verification {
    if let Some(h) = airspace.first_violation(pts) {
        v.feasible = false;
        v.first_violation.get_or_insert(h.position);
        v.zone_violation = Some(ZoneViolation {
            zone: h.zone,
            name: airspace.zones[h.zone].name.clone(),
            segment: h.segment,
            position: h.position,
        });
    }
    v
}

/// A stretch of a polyline (vertex indices `from..=to`) with its own height band: at least
/// `clearance` and (when given) at most `ceiling` metres above the exact terrain. A coverage
/// mission's spray lines keep `agl_m ± agl_tolerance_m`, its turns and approaches the band's floor,
/// its transits the mission's clearance.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Band {
    /// First vertex.
    pub from: usize,
    /// Last vertex.
    pub to: usize,
    /// Least height above the ground (m).
    pub clearance: f64,
    /// Greatest height above the ground (m), if any.
    pub ceiling: Option<f64>,
}

/// [`verify_path`] with each stretch of `bands` held to its own band (vertices `0..=last` not in any
/// band keep `mission`'s); zones are checked on the whole polyline. Without bands, [`verify_path`].
pub fn verify_banded(
    terrain: &dyn Terrain,
    mission: &Mission,
    airspace: &Airspace,
    pts: &[[f64; 3]],
    bands: &[Band],
) -> Verification {
    if bands.is_empty() || pts.len() < 2 {
        return verify_path(terrain, mission, airspace, pts);
    }
    let last = pts.len() - 1;
    let default = |from, to| Band {
        from,
        to,
        clearance: mission.min_clearance_m(),
        ceiling: mission.max_agl_m(),
    };
    let mut sorted: Vec<Band> = bands
        .iter()
        .filter(|b| b.from <= b.to && b.to <= last)
        .copied()
        .collect();
    sorted.sort_by_key(|b| b.from);
    let mut all = Vec::with_capacity(2 * sorted.len() + 1);
    let mut at = 0;
    for b in sorted {
        if b.from > at {
            all.push(default(at, b.from));
        }
        all.push(b);
        at = at.max(b.to);
    }
    if at < last {
        all.push(default(at, last));
    }
    let mut v = verify_band(terrain, &pts[..1], 0.0, None, 1);
    v.checks = 0;
    for b in all {
        let w = verify_band(
            terrain,
            &pts[b.from..=b.to],
            b.clearance,
            b.ceiling,
            CHECK_BUDGET,
        );
        v.feasible &= w.feasible;
        v.inside_box &= w.inside_box;
        v.min_clearance_m = v.min_clearance_m.min(w.min_clearance_m);
        v.max_agl_m = v.max_agl_m.max(w.max_agl_m);
        v.checks += w.checks;
        if v.first_violation.is_none() {
            v.first_violation = w.first_violation;
        }
    }
    with_zones(v, airspace, pts)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::terrain::{Extent, Grid, Peak, Peaks};

    fn hill() -> Peaks {
        Peaks::new(
            Extent {
                x: 100.0,
                y: 100.0,
                z: 400.0,
            },
            vec![Peak {
                center: [50.0, 50.0],
                height: 100.0,
                spread: [5.0, 5.0],
            }],
        )
    }

    #[test]
    fn a_segment_whose_end_points_are_clear_but_which_cuts_through_a_peak_is_infeasible() {
        let t = hill();
        let m = Mission::new(&t, [10.0, 50.0, 60.0], [90.0, 50.0, 60.0], 0.0, None).unwrap();
        let v = verify_polyline(&t, &m, &[m.start(), m.goal()]);
        assert!(!v.feasible);
        assert!(v.min_clearance_m < 0.0);
        let p = v.first_violation.unwrap();
        assert!((p[0] - 50.0).abs() < 10.0, "{p:?}");
    }

    #[test]
    fn a_segment_above_the_peak_is_certified_and_its_clearance_reported() {
        let t = hill();
        let m = Mission::new(&t, [10.0, 50.0, 120.0], [90.0, 50.0, 120.0], 5.0, None).unwrap();
        let v = verify_polyline(&t, &m, &[m.start(), m.goal()]);
        assert!(v.feasible, "{v:?}");
        assert!(
            (v.min_clearance_m - 20.0).abs() < 1e-6,
            "{}",
            v.min_clearance_m
        ); // the midpoint is over the summit
    }

    #[test]
    fn grazing_the_summit_by_a_millimetre_is_feasible_and_by_a_millimetre_under_is_not() {
        let t = hill();
        for (dz, ok) in [(1e-3, true), (-1e-3, false)] {
            let z = 100.0 + dz;
            let m = Mission::new(&t, [10.0, 50.0, z], [90.0, 50.0, z], 0.0, None).unwrap();
            // put a vertex off the summit so the minimum is inside a segment
            let v = verify_polyline(&t, &m, &[m.start(), [37.3, 50.0, z], m.goal()]);
            assert_eq!(v.feasible, ok, "dz = {dz}: {v:?}");
        }
    }

    #[test]
    fn the_ceiling_above_ground_is_checked_between_vertices() {
        // Flat ground at 0, a valley-less plain: a segment rising to 150 m breaks a 120 m ceiling.
        let g = Grid::new(2, 2, 100.0, 400.0, vec![0.0; 4]);
        let m = Mission::new(
            &g,
            [0.0, 0.0, 100.0],
            [100.0, 100.0, 100.0],
            0.0,
            Some(120.0),
        )
        .unwrap();
        assert!(verify_polyline(&g, &m, &[m.start(), m.goal()]).feasible);
        let v = verify_polyline(&g, &m, &[m.start(), [50.0, 50.0, 150.0], m.goal()]);
        assert!(!v.feasible);
    }

    #[test]
    fn a_path_clear_of_terrain_through_a_zone_is_infeasible_and_names_the_zone() {
        use crate::airspace::{Shape, Zone};
        let t = hill();
        let m = Mission::new(&t, [10.0, 20.0, 150.0], [90.0, 20.0, 150.0], 0.0, None).unwrap();
        let zone = |ceiling| Zone {
            name: Some("mast".into()),
            shape: Shape::Disc {
                center: [50.0, 22.0],
                radius: 5.0,
            },
            buffer: 0.0,
            floor: f64::NEG_INFINITY,
            ceiling,
        };
        let pts = [m.start(), [30.0, 20.0, 150.0], m.goal()];
        let a = Airspace {
            zones: vec![zone(100.0), zone(f64::INFINITY)],
        };
        let v = verify_path(&t, &m, &a, &pts);
        assert!(!v.feasible);
        let z = v.zone_violation.unwrap();
        assert_eq!((z.zone, z.name.as_deref(), z.segment), (1, Some("mast"), 1));
        assert!((z.position[0] - 50.0).abs() < 5.0, "{z:?}");
        assert_eq!(v.first_violation, Some(z.position));
        // under the ceiling of the first zone only: feasible
        let low = Airspace {
            zones: vec![zone(100.0)],
        };
        assert!(verify_path(&t, &m, &low, &pts).feasible);
    }

    #[test]
    fn banded_stretches_are_held_to_their_own_band_and_not_to_the_missions_clearance() {
        let t = hill();
        let m = Mission::new(&t, [10.0, 20.0, 15.0], [90.0, 20.0, 15.0], 10.0, None).unwrap();
        let low = |z: f64| [m.start(), [30.0, 20.0, z], [70.0, 20.0, z], m.goal()];
        let band = |from, to, clearance, ceiling| Band {
            from,
            to,
            clearance,
            ceiling,
        };
        let spray = [
            band(0, 1, 2.0, None),
            band(1, 2, 2.0, Some(4.0)),
            band(2, 3, 2.0, None),
        ];
        let none = Airspace::default();
        assert!(
            !verify_banded(&t, &m, &none, &low(3.0), &[]).feasible,
            "3 m < 10 m clearance"
        );
        assert!(verify_banded(&t, &m, &none, &low(3.0), &spray).feasible);
        let high = verify_banded(&t, &m, &none, &low(5.0), &spray);
        assert!(!high.feasible, "5 m is over the spray band's 4 m");
        assert!((high.max_agl_m - 15.0).abs() < 1e-6, "{high:?}");
        // a stretch no band names keeps the mission's clearance
        let gap = verify_banded(&t, &m, &none, &low(3.0), &spray[1..2]);
        assert!(!gap.feasible);
    }

    #[test]
    fn a_vertex_outside_the_box_is_infeasible() {
        let t = hill();
        let m = Mission::new(&t, [10.0, 10.0, 120.0], [90.0, 90.0, 120.0], 0.0, None).unwrap();
        let v = verify_polyline(&t, &m, &[m.start(), [50.0, 50.0, 401.0], m.goal()]);
        assert!(!v.inside_box && !v.feasible);
    }
}
