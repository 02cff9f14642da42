//! A spraying job's numbers on a flown mission (`mission.coverage.rate_l_ha`): the speed of each
//! segment, the rate and flow of the spray segments, the energy of a sortie with its mass draining
//! and in wind ([`uavplan_core::energy::spraying`]), and what the result reports of them.
//!
//! Speeds are horizontal ground speeds: spray lines at the fastest speed within the pump's flow
//! and `max_spray_speed_mps` at their rate (a prescription's rate where the segment lies, else the
//! constant rate), turns at [`Spraying::speed_mps`] (the speed at the job's largest rate), transit
//! legs and approaches at `cruise_speed_mps`; every edge slower where its climb or sink rate would
//! exceed `vertical_speed_mps`.

use super::fly::{Assembly, Field};
use super::report::{spray_length, CoverageReport, RateReport, Segment, SegmentKind, SortieReport};
use super::sorties::Flown;
use crate::scenario::spraying::Spraying;
use crate::scenario::PlanSpec;
use uavplan_core::coverage::Region;
use uavplan_core::energy::{spraying, Edge, Energy};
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

/// The middle (horizontal) of segment `s` of `pts`: a spray segment lies in one zone.
fn middle(pts: &[[f64; 3]], s: &Segment) -> [f64; 2] {
    let (p, q) = (pts[s.from], pts[s.to]);
    [0.5 * (p[0] + q[0]), 0.5 * (p[1] + q[1])]
}

/// The rate of segment `s` of `pts` (L/ha; 0 off the spray segments).
fn rate_of(sp: &Spraying, pts: &[[f64; 3]], s: &Segment) -> f64 {
    match s.kind {
        SegmentKind::Spray => sp.rate_at(middle(pts, s)),
        _ => 0.0,
    }
}

/// The horizontal ground speed of a segment of `kind` at `rate` (m/s).
fn speed_of(sp: &Spraying, kind: SegmentKind, rate: f64) -> f64 {
    match kind {
        SegmentKind::Spray if sp.prescription.is_some() => sp.speed_at(rate),
        SegmentKind::Spray | SegmentKind::Turn => sp.speed_mps,
        SegmentKind::Transit | SegmentKind::Approach => sp.vehicle.cruise_speed_mps,
    }
}

/// Sets each segment's speed, and the spray segments' rate and flow.
pub(super) fn annotate(sp: &Spraying, a: &mut Assembly) {
    for s in a.segments.iter_mut() {
        let rate = rate_of(sp, &a.points, s);
        let speed = speed_of(sp, s.kind, rate);
        s.speed_mps = Some(speed);
        if s.kind == SegmentKind::Spray {
            s.rate_l_ha = Some(rate);
            s.flow_l_min = Some(spraying::flow_l_min(rate, sp.spacing_m, speed));
        }
    }
}

/// The edges of `a` with their speeds and the litres each sprays.
fn edges(sp: &Spraying, a: &Assembly) -> Vec<Edge> {
    let mut out = Vec::with_capacity(a.points.len());
    for s in &a.segments {
        let rate = rate_of(sp, &a.points, s);
        let speed_mps = speed_of(sp, s.kind, rate);
        for w in a.points[s.from..=s.to].windows(2) {
            let h = (w[1][0] - w[0][0]).hypot(w[1][1] - w[0][1]);
            let liquid_l = match s.kind {
                SegmentKind::Spray => spraying::liquid_l(rate, sp.spacing_m, h),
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
    if sp.prescription.is_none() {
        return sp.liquid_l(spray_length(&a.segments, &a.points, 0, last));
    }
    (a.segments.iter().filter(|s| s.kind == SegmentKind::Spray))
        .map(|s| {
            let len = spray_length(std::slice::from_ref(s), &a.points, 0, last);
            spraying::liquid_l(rate_of(sp, &a.points, s), sp.spacing_m, len)
        })
        .sum()
}

/// `coverage.rates` of a prescription job flown as `a` over `region`: per feature its area in the
/// field, what the spray segments inside it cover (length × line spacing) and their litres.
pub(super) fn by_feature(sp: &Spraying, region: &Region, a: &Assembly) -> Option<Vec<RateReport>> {
    let rx = sp.prescription.as_ref()?;
    let mut len = vec![0.0; rx.zones.len()];
    let last = a.points.len().saturating_sub(1);
    for s in a.segments.iter().filter(|s| s.kind == SegmentKind::Spray) {
        if let (Some(k), _) = rx.rate_at(middle(&a.points, s)) {
            len[k] += spray_length(std::slice::from_ref(s), &a.points, 0, last);
        }
    }
    let out = (rx.zones.iter().zip(len).enumerate())
        .map(|(k, (z, l))| RateReport {
            feature: k,
            area_m2: rx.area_in(k, region),
            sprayed_m2: l * sp.spacing_m,
            rate_l_ha: z.rate_l_ha,
            liquid_l: spraying::liquid_l(z.rate_l_ha, sp.spacing_m, l),
        })
        .collect();
    Some(out)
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
    let sp = spec.coverage.as_ref()?.spraying.as_ref()?;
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
