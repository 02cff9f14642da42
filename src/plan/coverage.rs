//! Coverage missions: transit out → approach → spray lines and turns (terrain-following) → approach
//! → transit back, as one polyline with its segments.
//!
//! - the layout ([`crate::coverage::layout`]) and its lifting ([`crate::coverage::follow::lift`]) give
//!   the spray part, proven inside `agl_m ± agl_tolerance_m` along spray legs and above its floor on
//!   turns;
//! - each transit leg (start → above the first line's start, above the last line's end → end) is a
//!   mission of its own planned by the ordinary pipeline ([`super::plan`]: route seed → optimizer →
//!   polish → verified), at `min_clearance_m`;
//! - an *approach* is the vertical climb or descent between the transit's end height
//!   (`max(min_clearance_m + 5 m, agl_m)` above ground) and the spray band; it is verified against the band's
//!   floor.
//!
//! A transit leg of zero length (start right above the first line) is left out. Zones are not handled
//! yet: they plug into the transit missions and into the verification of the lifted legs.

use super::{plan, PlanResult, StageReport};
use crate::coverage::follow::{lift, Band, Lifted};
use crate::coverage::{layout, Layout, LegKind};
use crate::geom::polyline_length;
use crate::mission::Mission;
use crate::optim::Observer;
use crate::scenario::coverage::CoverageSpec;
use crate::scenario::PlanSpec;
use crate::terrain::Terrain;
use crate::verify::verify_band;
use serde::{Deserialize, Serialize};
use std::sync::atomic::AtomicBool;
use utoipa::ToSchema;

/// What a range of waypoints is.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize, ToSchema)]
#[serde(rename_all = "snake_case")]
pub enum SegmentKind {
    /// A leg planned by the pipeline at `min_clearance_m` (to or from the field).
    Transit,
    /// The vertical climb or descent between a transit leg and the spray band.
    Approach,
    /// Spraying along a line, inside `agl_m ± agl_tolerance_m`.
    Spray,
    /// Not spraying at band height: between two lines, or along a line over a gap (notch, exclusion).
    Turn,
}

/// A range of waypoints `from..=to` of one kind.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize, ToSchema)]
pub struct Segment {
    /// What the range is.
    pub kind: SegmentKind,
    /// Index of its first waypoint.
    pub from: usize,
    /// Index of its last waypoint.
    pub to: usize,
}

/// What the coverage part of a mission achieves, measured on the result.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize, ToSchema)]
pub struct CoverageReport {
    /// Area of the field minus exclusions (m²).
    pub field_area_m2: f64,
    /// Fraction of that area under the spray lines widened by `swath_width_m / 2`.
    pub covered_fraction: f64,
    /// Fraction of it under two swaths or more.
    pub overlap_fraction: f64,
    /// Horizontal length of the spray legs (m).
    pub spray_length_m: f64,
    /// Changes of line.
    pub turns: usize,
    /// Direction of the lines (°, counter-clockwise from east).
    pub angle_deg: f64,
    /// Smallest height above the exact ground along the spray legs (m), as verified.
    pub min_agl_m: f64,
    /// Largest height above the exact ground along the spray legs (m), as verified.
    pub max_agl_m: f64,
    /// Why the mission could not be planned or falls short (`covered_fraction < 0.99`), if so.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub note: Option<String>,
}

struct Assembly {
    points: Vec<[f64; 3]>,
    segments: Vec<Segment>,
    feasible: bool,
}

impl Assembly {
    /// Appends `pts` (its first point equals the last one so far, except for the very first part).
    fn push(&mut self, kind: SegmentKind, pts: &[[f64; 3]]) {
        if pts.len() < 2 {
            return;
        }
        let from = self.points.len().saturating_sub(1);
        let skip = usize::from(!self.points.is_empty());
        self.points.extend_from_slice(&pts[skip..]);
        self.segments.push(Segment {
            kind,
            from,
            to: self.points.len() - 1,
        });
    }
}

/// Height (m) that transit legs end above `min_clearance_m` over the field: an end point exactly at
/// the clearance leaves the route seeder (which keeps a margin for the fast field's error) no free
/// cell to reach.
const TRANSIT_MARGIN_M: f64 = 5.0;

/// The height above ground where transit meets the field.
fn transit_agl(spec: &PlanSpec, band: Band) -> f64 {
    (spec.mission.min_clearance_m() + TRANSIT_MARGIN_M).max(band.agl_m)
}

/// A transit leg `a → b` through the pipeline; None when there is nothing to fly.
fn transit(
    spec: &PlanSpec,
    a: [f64; 3],
    b: [f64; 3],
    obs: &mut dyn Observer,
    cancel: &AtomicBool,
) -> Result<Option<PlanResult>, String> {
    if crate::geom::dist(&a, &b) < 1e-6 {
        return Ok(None);
    }
    let m = &spec.mission;
    let mission =
        Mission::new(&spec.terrain, a, b, m.min_clearance_m(), m.max_agl_m()).map_err(|e| {
            format!(
                "transit leg to the field: {}",
                e.iter()
                    .map(|e| e.detail.clone())
                    .collect::<Vec<_>>()
                    .join("; ")
            )
        })?;
    let sub = PlanSpec {
        mission,
        coverage: None,
        ..spec.clone()
    };
    Ok(Some(plan(&sub, obs, cancel)))
}

/// Plans a coverage mission (see the module doc).
pub fn plan_coverage(
    spec: &PlanSpec,
    cov: &CoverageSpec,
    obs: &mut dyn Observer,
    cancel: &AtomicBool,
) -> PlanResult {
    let t0 = std::time::Instant::now();
    let (s, g) = (spec.mission.start(), spec.mission.goal());
    let lay = match layout(&cov.region, &cov.params, [s[0], s[1]], [g[0], g[1]]) {
        Ok(l) => l,
        Err(e) => return failed(spec, e.detail),
    };
    let max = crate::scenario::Limits::default().max_waypoints as usize;
    let lifted = match lift(&spec.terrain, &lay.legs, cov.band, max) {
        Ok(l) => l,
        Err(e) => return failed(spec, e.detail),
    };
    let (first, last) = (
        lifted.points[0],
        *lifted.points.last().expect("a layout has legs"),
    );
    let up = transit_agl(spec, cov.band) - cov.band.agl_m;
    let (top0, top1) = (
        [first[0], first[1], first[2] + up],
        [last[0], last[1], last[2] + up],
    );
    let out = match transit(spec, s, top0, obs, cancel) {
        Ok(r) => r,
        Err(e) => return failed(spec, e),
    };
    let back = match transit(spec, top1, g, obs, cancel) {
        Ok(r) => r,
        Err(e) => return failed(spec, e),
    };
    let mut a = Assembly {
        points: Vec::new(),
        segments: Vec::new(),
        feasible: lifted.verified,
    };
    let floor = cov.band.agl_m - cov.band.tolerance_m;
    let approach = |a: &mut Assembly, p: [[f64; 3]; 2]| {
        let v = verify_band(&spec.terrain, &p, floor, None, crate::verify::CHECK_BUDGET);
        a.feasible &= v.feasible;
        a.push(SegmentKind::Approach, &p);
    };
    if let Some(r) = &out {
        a.feasible &= r.feasible;
        a.push(SegmentKind::Transit, &r.waypoints);
    }
    approach(&mut a, [top0, first]);
    append_lifted(&mut a, &lifted);
    approach(&mut a, [last, top1]);
    if let Some(r) = &back {
        a.feasible &= r.feasible;
        a.push(SegmentKind::Transit, &r.waypoints);
    }
    assemble(spec, &lay, &lifted, a, [out, back], t0)
}

fn append_lifted(a: &mut Assembly, l: &Lifted) {
    for &(kind, i, j) in &l.segments {
        let k = if kind == LegKind::Spray {
            SegmentKind::Spray
        } else {
            SegmentKind::Turn
        };
        a.push(k, &l.points[i..=j]);
    }
}

fn report(lay: &Layout, l: &Lifted, note: Option<String>) -> CoverageReport {
    let short = (lay.covered_fraction < 0.99).then(|| {
        format!("covered_fraction {:.4} < 0.99: the field is too narrow for the swath or the headland leaves its border unsprayed", lay.covered_fraction)
    });
    CoverageReport {
        field_area_m2: lay.field_area_m2,
        covered_fraction: lay.covered_fraction,
        overlap_fraction: lay.overlap_fraction,
        spray_length_m: lay.spray_length_m,
        turns: lay.turns,
        angle_deg: lay.angle_deg,
        min_agl_m: l.min_agl_m,
        max_agl_m: l.max_agl_m,
        note: note.or(short),
    }
}

fn assemble(
    spec: &PlanSpec,
    lay: &Layout,
    l: &Lifted,
    a: Assembly,
    legs: [Option<PlanResult>; 2],
    t0: std::time::Instant,
) -> PlanResult {
    let base = legs.iter().flatten().next().cloned();
    let mut r = base.unwrap_or_else(|| failed(spec, String::new()));
    let mut stages: Vec<StageReport> = Vec::new();
    let mut evaluations = 0;
    for (name, leg) in ["transit_out", "transit_back"].iter().zip(&legs) {
        if let Some(p) = leg {
            evaluations += p.evaluations;
            stages.extend(p.stages.iter().cloned().map(|mut s| {
                s.stage = format!("{name}/{}", s.stage);
                s
            }));
        }
    }
    let length = polyline_length(&a.points);
    let climb: f64 = a
        .points
        .windows(2)
        .map(|w| (w[1][2] - w[0][2]).max(0.0))
        .sum();
    let (s, g) = (spec.mission.start(), spec.mission.goal());
    let t = &spec.terrain;
    r.energy = spec.vehicle.estimate(
        length,
        climb,
        s[2] - t.height(s[0], s[1]),
        g[2] - t.height(g[0], g[1]),
    );
    r.verification = verify_band(t, &a.points, 0.0, None, 1);
    r.verification.feasible = a.feasible;
    r.feasible = a.feasible;
    r.min_clearance_m = r.verification.min_clearance_m;
    r.length_m = length;
    r.straight_line_m = crate::geom::dist(&s, &g);
    let (wgs, frame) = super::geo_fields(spec, &a.points);
    r.waypoints_wgs84 = wgs;
    r.frame = frame;
    r.waypoints = a.points;
    r.segments = Some(a.segments);
    r.coverage = Some(report(lay, l, None));
    r.stages = stages;
    r.evaluations = evaluations;
    r.chosen = "coverage".into();
    r.infeasible_reason = (!a.feasible).then(|| {
        legs.iter()
            .flatten()
            .find_map(|p| p.infeasible_reason.clone())
            .unwrap_or_else(|| "a spray, turn or approach leg failed the height-band check".into())
    });
    r.elapsed_ms = t0.elapsed().as_secs_f64() * 1e3;
    r
}

/// A result that plans nothing, with why in `coverage.note` (feasible false).
fn failed(spec: &PlanSpec, why: String) -> PlanResult {
    let s = spec.mission.start();
    let v = verify_band(&spec.terrain, &[s], 0.0, None, 1);
    PlanResult {
        waypoints: vec![s],
        control_points: vec![s],
        length_m: 0.0,
        straight_line_m: 0.0,
        min_clearance_m: v.min_clearance_m,
        feasible: false,
        verification: crate::verify::Verification {
            feasible: false,
            ..v
        },
        cost: crate::cost::CostTerms {
            length: 0.0,
            terrain: 0.0,
            boundary: 0.0,
            energy: 0.0,
            energy_j: 0.0,
            violations: 0,
            zones: 0.0,
            joints: 0.0,
            total: 0.0,
        },
        energy: spec.vehicle.estimate(0.0, 0.0, 0.0, 0.0),
        convergence: Vec::new(),
        stage_convergence: Vec::new(),
        algorithm: spec.planner.algorithm.algorithm.name().into(),
        params: spec.planner.algorithm.params.to_json(),
        seed: spec.planner.seed,
        population: spec.planner.population,
        control_point_count: spec.planner.control_points,
        samples: 0,
        iterations: 0,
        evaluations: 0,
        stop_reason: crate::optim::StopReason::MaxIters,
        chosen: "none".into(),
        infeasible_reason: Some(why.clone()),
        via_turn_deg: Vec::new(),
        stages: Vec::new(),
        elapsed_ms: 0.0,
        waypoints_wgs84: None,
        frame: None,
        segments: Some(Vec::new()),
        coverage: Some(CoverageReport {
            field_area_m2: 0.0,
            covered_fraction: 0.0,
            overlap_fraction: 0.0,
            spray_length_m: 0.0,
            turns: 0,
            angle_deg: 0.0,
            min_agl_m: 0.0,
            max_agl_m: 0.0,
            note: Some(why),
        }),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::scenario::{parse_request, Limits};

    #[test]
    fn the_ridge_example_is_one_verified_polyline_from_base_to_field_and_back() {
        let r =
            parse_request(include_str!("../../examples/scenarios/coverage-ridge.json")).unwrap();
        let spec = r.into_spec(&Limits::default()).unwrap();
        let res = plan(
            &spec,
            &mut |_: &crate::optim::Snapshot<'_>| {},
            &AtomicBool::new(false),
        );
        let c = res.coverage.as_ref().unwrap();
        assert!(
            res.feasible,
            "{:?} {:?} {:?}",
            c.note, res.stages, res.verification
        );
        assert!(c.covered_fraction >= 0.99, "{c:?}");
        assert!(
            c.min_agl_m >= 2.5 - 1e-6 && c.max_agl_m <= 3.5 + 1e-6,
            "{c:?}"
        );
        let seg = res.segments.as_ref().unwrap();
        let kinds: Vec<SegmentKind> = seg.iter().map(|s| s.kind).collect();
        assert_eq!(kinds[..2], [SegmentKind::Transit, SegmentKind::Approach]);
        assert_eq!(
            kinds[kinds.len() - 2..],
            [SegmentKind::Approach, SegmentKind::Transit]
        );
        assert_eq!(seg[0].from, 0);
        assert_eq!(seg.last().unwrap().to, res.waypoints.len() - 1);
        assert!(seg.windows(2).all(|w| w[0].to == w[1].from));
        assert_eq!(res.waypoints[0], spec.mission.start());
        assert_eq!(*res.waypoints.last().unwrap(), spec.mission.start());
        // an independent look at the spray legs: 200 points per segment inside the band
        for s in seg.iter().filter(|s| s.kind == SegmentKind::Spray) {
            for w in res.waypoints[s.from..=s.to].windows(2) {
                for k in 0..=200 {
                    let p = crate::geom::lerp(&w[0], &w[1], k as f64 / 200.0);
                    let agl = p[2] - spec.terrain.height(p[0], p[1]);
                    assert!((agl - 3.0).abs() <= 0.5 + 1e-6, "{p:?}: {agl}");
                }
            }
        }
    }
}
