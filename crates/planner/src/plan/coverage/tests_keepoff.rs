//! The keep-off rule through the pipeline, on an 85-vertex field with three small holes (two trees
//! and a pond, 71–106 m²) over the ridge. Judged from the flown waypoints with distances written
//! here (segment–segment; point-in-ring is the ring validation's even–odd test): each spray
//! segment widened by `swath_width_m / 2` with flat ends is a rectangle, and no rectangle comes
//! nearer a hole than `exclusion_buffer_m`, nor nearer a no-fly cylinder than its radius + buffer +
//! the 5 m standoff + `exclusion_buffer_m`.

use super::tests_more::{ridge_with, run};
use super::{SegmentKind, ZONE_STANDOFF_M};
use crate::plan::PlanResult;
use crate::scenario::PlanSpec;
use std::f64::consts::TAU;
use uavplan_core::coverage::polygon::inside_ring as inside;
use uavplan_core::coverage::{layout, LegKind, P2};

/// How far the judged rectangles are shrunk on every side (m): a band that only touches an
/// obstacle (as the pieces' ends do) is then strictly clear of it.
const SHRINK_M: f64 = 1e-6;

/// `n` points on the ellipse `(rx, ry)` around `c`, turned by `turn` radians.
fn ring(c: P2, (rx, ry): (f64, f64), n: usize, turn: f64) -> Vec<P2> {
    (0..n)
        .map(|i| {
            let t = TAU * i as f64 / n as f64;
            let (x, y) = (rx * t.cos(), ry * t.sin());
            let (s, k) = turn.sin_cos();
            [c[0] + x * k - y * s, c[1] + x * s + y * k]
        })
        .collect()
}

/// The field: 85 vertices on a wobbly ellipse around (370, 360), about 5.6 ha.
fn field() -> Vec<P2> {
    (0..85)
        .map(|i| {
            let t = TAU * i as f64 / 85.0;
            let r = 140.0 * (1.0 + 0.08 * (3.0 * t).sin() + 0.05 * (5.0 * t).cos());
            [370.0 + r * t.cos(), 360.0 + 0.9 * r * t.sin()]
        })
        .collect()
}

/// Two trees (a regular 8-gon of 70.7 m² and a 12-gon of 90.8 m²) and a pond (a 10-gon on a turned
/// 8 × 4.5 m ellipse, 105.8 m²).
fn holes() -> Vec<Vec<P2>> {
    vec![
        ring([320.0, 330.0], (5.0, 5.0), 8, 0.2),
        ring([420.0, 395.0], (5.5, 5.5), 12, 0.0),
        ring([365.0, 420.0], (8.0, 4.5), 10, 0.3),
    ]
}

/// The ridge scenario with this field, `exclusion_buffer_m` = `buffer` and `edit` applied.
fn spec(buffer: f64, edit: impl FnOnce(&mut serde_json::Value)) -> PlanSpec {
    ridge_with(|v| {
        let c = &mut v["mission"]["coverage"];
        c["field"] = serde_json::json!(field());
        c["exclusions"] = serde_json::json!(holes());
        c["exclusion_buffer_m"] = serde_json::json!(buffer);
        edit(v);
    })
}

/// Each spray segment of `r` as its band's rectangle (half width `hw`), shrunk by [`SHRINK_M`];
/// asserts that the segment's waypoints lie on the line between its ends.
fn bands(r: &PlanResult, hw: f64) -> Vec<[P2; 4]> {
    let w = &r.waypoints;
    let spray = r.segments.as_ref().unwrap().iter();
    spray
        .filter(|s| s.kind == SegmentKind::Spray)
        .map(|s| {
            let (a, b) = ([w[s.from][0], w[s.from][1]], [w[s.to][0], w[s.to][1]]);
            let len = (b[0] - a[0]).hypot(b[1] - a[1]);
            let (dx, dy) = ((b[0] - a[0]) / len, (b[1] - a[1]) / len);
            for p in &w[s.from..=s.to] {
                let off = (p[0] - a[0]) * -dy + (p[1] - a[1]) * dx;
                assert!(off.abs() < 1e-9, "a spray segment bends: {p:?}");
            }
            let (a, b) = (
                [a[0] + dx * SHRINK_M, a[1] + dy * SHRINK_M],
                [b[0] - dx * SHRINK_M, b[1] - dy * SHRINK_M],
            );
            let (nx, ny) = (-dy * (hw - SHRINK_M), dx * (hw - SHRINK_M));
            [
                [a[0] + nx, a[1] + ny],
                [b[0] + nx, b[1] + ny],
                [b[0] - nx, b[1] - ny],
                [a[0] - nx, a[1] - ny],
            ]
        })
        .collect()
}

fn point_segment(p: P2, a: P2, b: P2) -> f64 {
    let (dx, dy) = (b[0] - a[0], b[1] - a[1]);
    let t = (((p[0] - a[0]) * dx + (p[1] - a[1]) * dy) / (dx * dx + dy * dy)).clamp(0.0, 1.0);
    (a[0] + t * dx - p[0]).hypot(a[1] + t * dy - p[1])
}

fn orient(a: P2, b: P2, c: P2) -> f64 {
    (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0])
}

fn segment_segment(a: P2, b: P2, c: P2, d: P2) -> f64 {
    let crossing =
        orient(a, b, c) * orient(a, b, d) < 0.0 && orient(c, d, a) * orient(c, d, b) < 0.0;
    if crossing {
        return 0.0;
    }
    [
        point_segment(a, c, d),
        point_segment(b, c, d),
        point_segment(c, a, b),
        point_segment(d, a, b),
    ]
    .into_iter()
    .fold(f64::INFINITY, f64::min)
}

fn edges(r: &[P2]) -> impl Iterator<Item = (P2, P2)> + '_ {
    (0..r.len()).map(move |i| (r[i], r[(i + 1) % r.len()]))
}

/// Distance between two polygons (0 when they overlap).
fn polygon_distance(a: &[P2], b: &[P2]) -> f64 {
    if a.iter().any(|p| inside(b, *p)) || b.iter().any(|p| inside(a, *p)) {
        return 0.0;
    }
    edges(a)
        .flat_map(|(p, q)| edges(b).map(move |(c, d)| segment_segment(p, q, c, d)))
        .fold(f64::INFINITY, f64::min)
}

/// Smallest distance from any band to any hole.
fn nearest_hole(bands: &[[P2; 4]]) -> f64 {
    let holes = holes();
    bands
        .iter()
        .flat_map(|b| holes.iter().map(move |h| polygon_distance(b, h)))
        .fold(f64::INFINITY, f64::min)
}

#[test]
fn an_85_vertex_field_with_three_small_holes_sprays_no_band_over_a_hole() {
    let spec = spec(0.0, |_| {});
    let r = run(&spec);
    let c = r.coverage.as_ref().unwrap();
    assert!(r.feasible, "{:?} {:?}", r.infeasible_reason, c.note);
    let b = bands(&r, 4.0);
    assert!(b.len() > 30, "{}", b.len());
    let d = nearest_hole(&b);
    assert!(d > 0.5 * SHRINK_M, "a band overlaps a hole: {d}");
    assert!(d < 0.01, "bands reach up to the holes: {d}");
    // the spray pieces are whole segments of the flown path: one per spray leg, ends on its ends
    let cov = spec.coverage.as_ref().unwrap();
    let (s, g) = (spec.mission.start(), spec.mission.goal());
    let lay = layout(&cov.region, &cov.params, [s[0], s[1]], [g[0], g[1]]).unwrap();
    let legs: Vec<_> = lay
        .legs
        .iter()
        .filter(|l| l.kind == LegKind::Spray)
        .collect();
    let segs: Vec<_> = r
        .segments
        .as_ref()
        .unwrap()
        .iter()
        .filter(|s| s.kind == SegmentKind::Spray)
        .collect();
    assert_eq!(legs.len(), segs.len());
    for (l, s) in legs.iter().zip(&segs) {
        // the lifting puts a leg's end at `from + 1.0 · (to − from)`: equal up to rounding
        let (a, b) = (r.waypoints[s.from], r.waypoints[s.to]);
        let off = |p: [f64; 3], q: P2| (p[0] - q[0]).hypot(p[1] - q[1]);
        assert!(off(a, l.from) < 1e-9 && off(b, l.to) < 1e-9, "{s:?} {l:?}");
    }
    // what the rule leaves unsprayed is reported, consistent with the covered fraction
    assert!((c.unsprayed_m2 - c.field_area_m2 * (1.0 - c.covered_fraction)).abs() < 1e-9);
    assert!(
        c.unsprayed_m2 > 50.0 && c.unsprayed_m2 < 0.01 * c.field_area_m2,
        "{c:?}"
    );
}

#[test]
fn an_exclusion_buffer_of_3_m_widens_the_gap_around_every_hole() {
    let at20 = |v: &mut serde_json::Value| v["mission"]["coverage"]["angle_deg"] = 20.into();
    let (near, far) = (spec(0.0, at20), spec(3.0, at20));
    let cov = far.coverage.as_ref().unwrap();
    assert_eq!(cov.params.exclusion_buffer_m, 3.0);
    let r = run(&far);
    let c = r.coverage.as_ref().unwrap();
    assert!(r.feasible, "{:?} {:?}", r.infeasible_reason, c.note);
    let d = nearest_hole(&bands(&r, 4.0));
    assert!(d > 3.0 + 0.5 * SHRINK_M, "a band comes {d} m near a hole");
    assert!(d < 3.01, "{d}");
    let s = far.mission.start();
    let lay = |spec: &PlanSpec| {
        let cov = spec.coverage.as_ref().unwrap();
        layout(&cov.region, &cov.params, [s[0], s[1]], [s[0], s[1]]).unwrap()
    };
    let (l0, l3) = (lay(&near), lay(&far));
    assert!(
        l3.spray_length_m < l0.spray_length_m - 10.0,
        "{} vs {}",
        l3.spray_length_m,
        l0.spray_length_m
    );
    assert!(
        l3.unsprayed_m2 > l0.unsprayed_m2 + 100.0,
        "{} vs {}",
        l3.unsprayed_m2,
        l0.unsprayed_m2
    );
    assert_eq!(c.unsprayed_m2, l3.unsprayed_m2);
}

#[test]
fn a_no_fly_cylinder_inside_the_field_is_never_under_a_spray_band() {
    let (centre, radius, buffer) = ([300.0, 400.0], 10.0, 2.0);
    let spec = spec(1.0, |v| {
        v["airspace"] = serde_json::json!({"buffer_m": buffer, "no_fly": [
            {"kind": "cylinder", "center": centre, "radius_m": radius}]});
    });
    let r = run(&spec);
    let c = r.coverage.as_ref().unwrap();
    assert!(r.feasible, "{:?} {:?}", r.infeasible_reason, c.note);
    let keep = radius + buffer + ZONE_STANDOFF_M + 1.0;
    let b = bands(&r, 4.0);
    let d = b
        .iter()
        .map(|q| {
            let inner = inside(q, centre);
            let edge = edges(q)
                .map(|(p, q)| point_segment(centre, p, q))
                .fold(f64::INFINITY, f64::min);
            if inner {
                0.0
            } else {
                edge
            }
        })
        .fold(f64::INFINITY, f64::min);
    assert!(
        d > keep + 0.5 * SHRINK_M,
        "a band comes {d} m near the centre"
    );
    assert!(d < keep + 0.01, "{d}");
    assert!(nearest_hole(&b) > 1.0);
}
