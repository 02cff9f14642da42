//! A spraying job's numbers on a flown mission (`mission.coverage.rate_l_ha`): the speed of each
//! segment, the rate and flow of the spray segments, the energy of a sortie with its mass draining
//! and in wind ([`uavplan_core::energy::spraying`]), and what the result reports of them.
//!
//! Speeds are horizontal ground speeds: spray lines and turns at the line speed
//! ([`Spraying::speed_mps`], the fastest within the pump's flow and `max_spray_speed_mps`), transit
//! legs and approaches at `cruise_speed_mps`; every edge slower where its climb or sink rate would
//! exceed `vertical_speed_mps`.

use super::fly::{Assembly, Field};
use super::report::{spray_length, CoverageReport, Segment, SegmentKind, SortieReport};
use super::sorties::Flown;
use crate::scenario::spraying::Spraying;
use crate::scenario::PlanSpec;
use uavplan_core::energy::{Edge, Energy};
use uavplan_core::terrain::Terrain;

/// What one sortie of a spraying job carries.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(super) struct Load {
    /// Litres it sprays (and takes off with).
    pub liquid_l: f64,
    /// All-up mass at take-off and at landing (kg).
    pub mass_kg: [f64; 2],
    /// The waypoint (of the whole mission) where it resumes a line cut by the previous sortie.
    pub resume_at: Option<usize>,
}

/// The horizontal ground speed of a segment of `kind` (m/s).
pub(super) fn speed_of(sp: &Spraying, kind: SegmentKind) -> f64 {
    match kind {
        SegmentKind::Spray | SegmentKind::Turn => sp.speed_mps,
        SegmentKind::Transit | SegmentKind::Approach => sp.vehicle.cruise_speed_mps,
    }
}

/// Sets each segment's speed, and the spray segments' rate and flow.
pub(super) fn annotate(sp: &Spraying, segs: &mut [Segment]) {
    for s in segs {
        s.speed_mps = Some(speed_of(sp, s.kind));
        if s.kind == SegmentKind::Spray {
            s.rate_l_ha = Some(sp.rate_l_ha);
            s.flow_l_min = Some(sp.flow_l_min());
        }
    }
}

/// The edges of `a` with their speeds and the litres each sprays.
fn edges(sp: &Spraying, a: &Assembly) -> Vec<Edge> {
    let mut out = Vec::with_capacity(a.points.len());
    for s in &a.segments {
        let speed_mps = speed_of(sp, s.kind);
        for w in a.points[s.from..=s.to].windows(2) {
            let h = (w[1][0] - w[0][0]).hypot(w[1][1] - w[0][1]);
            let liquid_l = match s.kind {
                SegmentKind::Spray => sp.liquid_l(h),
                _ => 0.0,
            };
            out.push(Edge {
                a: w[0],
                b: w[1],
                speed_mps,
                liquid_l,
            });
        }
    }
    out
}

/// Litres the sortie `a` sprays.
pub(super) fn liquid_l(sp: &Spraying, a: &Assembly) -> f64 {
    let last = a.points.len().saturating_sub(1);
    sp.liquid_l(spray_length(&a.segments, &a.points, 0, last))
}

/// The energy of the sortie `a` (taking off under its first point with the liquid it sprays,
/// landing under its last) and its load.
pub(super) fn energy(f: &Field, sp: &Spraying, a: &Assembly) -> (Energy, Load) {
    let t = &f.spec.terrain;
    let agl = |p: &[f64; 3]| p[2] - t.height(p[0], p[1]);
    let (first, last) = (a.points[0], a.points[a.points.len() - 1]);
    let liquid = liquid_l(sp, a);
    let v = &sp.vehicle;
    let (e, end) = v.spraying_flight(&edges(sp, a), sp.wind, liquid, [agl(&first), agl(&last)]);
    let load = Load {
        liquid_l: liquid,
        mass_kg: [v.mass_kg(liquid), end],
        resume_at: None,
    };
    (e, load)
}

/// Why a spraying job may not fly in its wind (`#/mission/wind` above `vehicle.max_wind_mps`).
pub(super) fn too_windy(spec: &PlanSpec) -> Option<String> {
    let sp = spec.coverage.as_ref()?.spraying?;
    let (w, max) = (sp.wind.speed_mps, sp.vehicle.max_wind_mps);
    (w > max).then(|| {
        format!("#/mission/wind: the wind of {w} m/s exceeds vehicle.max_wind_mps = {max} m/s; the aircraft may not spray in it")
    })
}

/// Fills a spraying job's numbers into the sortie report and the coverage report.
pub(super) fn report(sp: &Spraying, flown: &Flown, s: &mut SortieReport, c: &mut CoverageReport) {
    for (q, load) in s.list.iter_mut().zip(&flown.loads) {
        q.liquid_l = Some(load.liquid_l);
        q.sprayed_m2 = Some(q.spray_length_m * sp.spacing_m);
        q.resume_at = Some(load.resume_at);
        q.start_mass_kg = Some(load.mass_kg[0]);
        q.end_mass_kg = Some(load.mass_kg[1]);
    }
    c.liquid_l = Some(flown.loads.iter().map(|l| l.liquid_l).sum());
    let flight: f64 = s.list.iter().map(|q| q.flight_time_s).sum();
    let services = s.list.len().saturating_sub(1) as f64;
    c.operation_time_s = Some(flight + services * sp.vehicle.service_time_s);
}
