//! Coverage missions: transit out → approach → spray lines and turns (terrain-following) → approach
//! → transit back, as one polyline with its segments.
//!
//! - the layout ([`uavplan_core::coverage::layout`]) and its lifting ([`uavplan_core::coverage::follow::lift`]) give
//!   the spray part, proven inside `agl_m ± agl_tolerance_m` along spray legs and above its floor on
//!   turns;
//! - each transit leg (start → above the first line's start, above the last line's end → end, and
//!   the detours and sortie returns below) is a mission of its own planned by the ordinary pipeline
//!   ([`super::plan`]: route seed → optimizer → polish → verified, zones included), at
//!   `min_clearance_m`, unless its straight line verifies: then it is flown straight
//!   ([`straight`], stage `transit_<k>/straight`), or, for a detour whose straight line crosses one
//!   no-fly cylinder, round it when that verifies ([`around`], stage `transit_<k>/around`);
//! - an *approach* is the vertical climb or descent between the transit's end height
//!   (`max(min_clearance_m + 5 m, agl_m)` above ground) and the spray band; it is verified against the
//!   band's floor.
//!
//! **No-fly zones.** The zones (widened by their buffer and [`ZONE_STANDOFF_M`]) are cut out of the
//! field like exclusions ([`uavplan_core::coverage::Region::with_keep_out`]): not sprayed, and not counted in
//! `field_area_m2`. A turn or crossing that would enter a zone becomes a *detour*: climb, a transit leg
//! through the pipeline (which goes around or over the zone), descend. The assembled polyline is then
//! checked against every zone analytically ([`uavplan_core::airspace::Airspace::first_violation`]).
//!
//! **Sorties** ([`sorties`]): with `vehicle.battery_wh` the mission is split so that each sortie uses
//! at most 80 % of it ([`uavplan_core::energy::BATTERY_RESERVE`]); each returns to the end point and the next
//! resumes at the next spray line. A transit leg already planned is flown again rather than planned
//! again ([`reuse`]): the same leg as before, or one reversed (a resumed sortie's way out is the
//! previous sortie's way home backwards, stage `transit_<k>/reversed`).
//!
//! **What the result's numbers describe.** `waypoints`, `length_m`, `energy` (the sum over sorties,
//! each with its own take-off and landing) and `min_clearance_m` are the whole mission. `cost` is the
//! sum of the transit legs' cost terms and `convergence` the sum of their best-cost curves (a leg that
//! stopped earlier counts with its last value): those are the parts an optimizer solved; the spray part
//! is constructed, not optimized, and is described by `coverage`. `stages` lists each transit leg's
//! stages as `transit_<k>/<stage>`. A transit leg of zero length is left out. `stage_convergence`
//! (and the progress after the optimizer) continues `convergence` in the same way: the transit legs'
//! `route_seed` and `polish` points summed ([`super::via::stages_after`]), then `chosen` with the
//! result's `cost.total`, `feasible` and `length_m` (there, the whole mission's length).

mod around;
mod fly;
mod rates;
mod report;
mod reuse;
mod sorties;
mod straight;
mod survey;
mod tank;
#[cfg(test)]
mod tests_keepoff;
#[cfg(test)]
mod tests_more;
#[cfg(test)]
mod tests_rx;
#[cfg(test)]
mod tests_tank;

use super::{PlanResult, StageReport};
use crate::scenario::coverage::CoverageSpec;
use crate::scenario::PlanSpec;
use fly::Field;
use report::{report, sortie_report};
pub use report::{
    runs, CoverageReport, GeoPosition, RateReport, Segment, SegmentKind, Sortie, SortieReport,
};
use sorties::Flown;
use std::sync::atomic::AtomicBool;
pub use survey::CameraReport;
use uavplan_core::coverage::follow::{lift, Band, Lifted};
use uavplan_core::coverage::{corridor, layout, Layout, Leg, LegKind};
use uavplan_core::geom::polyline_length;
use uavplan_core::verify::verify_band;
use uavplan_optim::Observer;

/// Height (m) that transit legs end above `min_clearance_m` over the field: an end point exactly at
/// the clearance leaves the route seeder (which keeps a margin for the fast field's error) no free
/// cell to reach.
const TRANSIT_MARGIN_M: f64 = 5.0;

/// Horizontal distance (m) the spray lines (and so the approaches and detour ends) keep from a
/// zone's widened shape, so that a transit leg starting there is not already inside the cost's zone
/// margin.
pub const ZONE_STANDOFF_M: f64 = 5.0;

/// The height above ground where transit meets the field.
fn transit_agl(spec: &PlanSpec, band: Band) -> f64 {
    (spec.mission.min_clearance_m() + TRANSIT_MARGIN_M).max(band.agl_m)
}

/// The layout's legs between detours, each stretch lifted onto the terrain.
fn lift_runs(spec: &PlanSpec, cov: &CoverageSpec, lay: &Layout) -> Result<Vec<Lifted>, String> {
    let max = crate::scenario::Limits::default().max_waypoints as usize;
    let mut runs = Vec::new();
    let mut used = 0;
    for run in lay
        .legs
        .split(|l: &Leg| matches!(l.kind, LegKind::Detour { .. }))
        .filter(|r| !r.is_empty())
    {
        let l =
            lift(&spec.terrain, run, cov.band, max.saturating_sub(used)).map_err(|e| e.detail)?;
        used += l.points.len();
        runs.push(l);
    }
    Ok(runs)
}

/// Plans a coverage mission (see the module doc). The transit legs' later stages are held back
/// from `obs`; the mission's own ([`super::via::stages_after`]) follow, ending with `chosen`.
pub fn plan_coverage(
    spec: &PlanSpec,
    cov: &CoverageSpec,
    obs: &mut dyn Observer,
    cancel: &AtomicBool,
) -> PlanResult {
    let (mut r, transits) = fly_mission(spec, cov, &mut super::via::Legs::new(obs, None), cancel)
        .unwrap_or_else(|why| (failed(spec, why), Vec::new()));
    r.stage_convergence = super::via::stages_after(&transits, &r, obs);
    r
}

/// The mission planned and assembled, with its transit legs' results; why not, if it cannot be.
fn fly_mission(
    spec: &PlanSpec,
    cov: &CoverageSpec,
    obs: &mut dyn Observer,
    cancel: &AtomicBool,
) -> Result<(PlanResult, Vec<PlanResult>), String> {
    let t0 = std::time::Instant::now();
    let (s, g) = (spec.mission.start(), spec.mission.goal());
    let region = cov
        .region
        .clone()
        .with_keep_out(&spec.airspace.zones, ZONE_STANDOFF_M);
    let ends = ([s[0], s[1]], [g[0], g[1]]);
    let lay = match &cov.corridor {
        Some(c) => corridor::layout(c, &region, &cov.params, ends.0, ends.1),
        None => layout(&region, &cov.params, ends.0, ends.1),
    }
    .map_err(|e| e.detail)?;
    let lay = by_rate(cov, lay);
    let runs = lift_runs(spec, cov, &lay)?;
    let field = Field {
        spec,
        runs: &runs,
        blocks: Field::blocks_of(&runs),
        up: transit_agl(spec, cov.band) - cov.band.agl_m,
        floor: cov.band.agl_m - cov.band.tolerance_m,
    };
    if field.blocks.is_empty() {
        return Err("the layout has no spray line to fly".into());
    }
    let flown = match &cov.spraying {
        Some(sp) => tank::split(&field, sp, obs, cancel)?,
        None => sorties::split(&field, spec.vehicle.battery_wh(), obs, cancel)?,
    };
    Ok(assemble(spec, &lay, &runs, flown, t0))
}

/// The layout with its spray legs cut where a prescription's rate changes (rate-0 pieces flown
/// as crossings, not sprayed); unchanged without a prescription.
fn by_rate(cov: &CoverageSpec, lay: Layout) -> Layout {
    let Some(rx) = cov.spraying.as_ref().and_then(|s| s.prescription.as_ref()) else {
        return lay;
    };
    let legs = rx.split(&lay.legs);
    let spray_length_m = (legs.iter().filter(|l| l.kind == LegKind::Spray))
        .map(Leg::length)
        .sum();
    Layout {
        legs,
        spray_length_m,
        ..lay
    }
}

/// Why the assembled mission is infeasible (None when it is feasible).
fn reason(spec: &PlanSpec, flown: &Flown) -> Option<String> {
    if let Some(why) = rates::too_windy(spec) {
        return Some(why);
    }
    if let Some(h) = spec.airspace.first_violation(&flown.asm.points) {
        let p = h.position;
        return Some(format!(
            "the mission enters {} at ({:.1}, {:.1}, {:.1})",
            spec.airspace.zones[h.zone].label(h.zone),
            p[0],
            p[1],
            p[2]
        ));
    }
    if !flown.asm.infeasible {
        return None;
    }
    Some(
        flown
            .transits
            .iter()
            .find_map(|p| p.infeasible_reason.clone())
            .unwrap_or_else(|| "a spray, turn or approach leg failed the height-band check".into()),
    )
}

fn assemble(
    spec: &PlanSpec,
    lay: &Layout,
    runs: &[Lifted],
    mut flown: Flown,
    t0: std::time::Instant,
) -> (PlanResult, Vec<PlanResult>) {
    let legs = std::mem::take(&mut flown.transits);
    let mut r = legs
        .first()
        .cloned()
        .unwrap_or_else(|| failed(spec, String::new()));
    if !legs.is_empty() {
        (r.cost, r.convergence) = super::via::summed(&legs);
    }
    r.stages = legs
        .iter()
        .enumerate()
        .flat_map(|(k, p)| {
            p.stages.iter().cloned().map(move |mut s| {
                s.stage = format!("transit_{k}/{}", s.stage);
                s
            })
        })
        .collect::<Vec<StageReport>>();
    r.evaluations = legs.iter().map(|p| p.evaluations).sum();
    r.iterations = legs.iter().map(|p| p.iterations).sum();
    let e0 = flown.sorties[0].2;
    r.energy = flown.sorties[1..].iter().fold(e0, |a, s| a.plus(&s.2));
    flown.transits = legs;
    r.infeasible_reason = reason(spec, &flown);
    r.sorties = spec
        .vehicle
        .battery_wh()
        .map(|b| sortie_report(spec, &flown, b));
    let mut covered = report(spec, lay, runs);
    let sp = spec.coverage.as_ref().and_then(|c| c.spraying.as_ref());
    if let (Some(sp), Some(s)) = (sp, &mut r.sorties) {
        rates::report(sp, &flown, s, &mut covered);
    }
    if let (Some(sp), Some(c)) = (sp, spec.coverage.as_ref()) {
        covered.rates = rates::by_feature(sp, &c.region, &flown.asm);
    }
    if let Some(s) = spec.coverage.as_ref().and_then(|c| c.survey.as_ref()) {
        covered.camera = Some(survey::report(
            s,
            &covered,
            &flown.asm.segments,
            &flown.asm.points,
        ));
    }
    let pts = flown.asm.points;
    r.verification = verify_band(&spec.terrain, &pts, 0.0, None, 1);
    r.feasible = r.infeasible_reason.is_none() && runs.iter().all(|l| l.verified);
    if r.infeasible_reason.is_none() && !r.feasible {
        r.infeasible_reason = Some("a spray line or turn failed the height-band check".into());
    }
    r.verification.feasible = r.feasible;
    r.min_clearance_m = r.verification.min_clearance_m;
    r.length_m = polyline_length(&pts);
    r.straight_line_m = uavplan_core::geom::dist(&spec.mission.start(), &spec.mission.goal());
    let (wgs, frame) = super::geo_fields(spec, &pts);
    r.waypoints_wgs84 = wgs;
    r.frame = frame;
    r.waypoints = pts;
    r.segments = Some(flown.asm.segments);
    r.coverage = Some(covered);
    r.chosen = "coverage".into();
    r.elapsed_ms = t0.elapsed().as_secs_f64() * 1e3;
    (r, flown.transits)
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
        verification: uavplan_core::verify::Verification {
            feasible: false,
            ..v
        },
        cost: uavplan_core::cost::CostTerms {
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
        energy: spec.vehicle.path_energy(&[s], 0.0, 0.0),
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
        stop_reason: uavplan_optim::StopReason::MaxIters,
        chosen: "none".into(),
        infeasible_reason: Some(why.clone()),
        via_turn_deg: Vec::new(),
        stages: Vec::new(),
        elapsed_ms: 0.0,
        waypoints_wgs84: None,
        frame: None,
        segments: Some(Vec::new()),
        sorties: None,
        coverage: Some(CoverageReport {
            field_area_m2: 0.0,
            covered_fraction: 0.0,
            overlap_fraction: 0.0,
            unsprayed_m2: 0.0,
            spray_length_m: 0.0,
            turns: 0,
            angle_deg: 0.0,
            min_agl_m: 0.0,
            max_agl_m: 0.0,
            liquid_l: None,
            operation_time_s: None,
            rates: None,
            camera: None,
            note: Some(why),
        }),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::plan::plan;
    use crate::scenario::{parse_request, Limits};
    use uavplan_core::terrain::Terrain;

    #[test]
    fn the_ridge_example_is_one_verified_polyline_from_base_to_field_and_back() {
        let r = parse_request(include_str!(
            "../../../../../examples/scenarios/coverage-ridge.json"
        ))
        .unwrap();
        let spec = r.into_spec(&Limits::default()).unwrap();
        let res = plan(
            &spec,
            &mut |_: &uavplan_optim::Snapshot<'_>| {},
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
                    let p = uavplan_core::geom::lerp(&w[0], &w[1], k as f64 / 200.0);
                    let agl = p[2] - spec.terrain.height(p[0], p[1]);
                    assert!((agl - 3.0).abs() <= 0.5 + 1e-6, "{p:?}: {agl}");
                }
            }
        }
    }
}
