//! The flights of a plan, one mission file each: a coverage mission split by `vehicle.battery_wh`
//! flies one per sortie (take-off at its base, landing where it returns to); any other plan is one
//! flight. A flight's waypoints are simplified and verified on their own ([`super::simplify`]), each
//! of its segments held to its height band, and its segments are re-indexed into what is kept.

use super::sprayer::Spray;
use super::{simplify, Simplified};
use uavplan_core::geom::P3;
use uavplan_core::verify::Band;
use uavplan_planner::plan::coverage::{Segment, SegmentKind};
use uavplan_planner::plan::PlanResult;
use uavplan_planner::scenario::PlanSpec;

/// The Douglas–Peucker tolerance (m) mission files are simplified to unless the client asks
/// otherwise: it keeps the verified clearance (the result is verified again, the tolerance halved
/// until it is) and every segment end.
pub const DEFAULT_TOLERANCE_M: f64 = 0.5;

/// One flight: waypoints `from..=to` of the result.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Flight {
    /// Index of its first waypoint (the take-off point).
    pub from: usize,
    /// Index of its last waypoint (where it lands).
    pub to: usize,
}

/// The flights of `r`, in flight order: its sorties, or the whole plan as one.
pub fn flights(r: &PlanResult) -> Vec<Flight> {
    match &r.sorties {
        Some(s) if !s.list.is_empty() => (s.list.iter())
            .map(|q| Flight {
                from: q.from,
                to: q.to,
            })
            .collect(),
        _ => vec![whole(r)],
    }
}

/// The whole plan as one flight.
pub fn whole(r: &PlanResult) -> Flight {
    Flight {
        from: 0,
        to: r.waypoints.len().saturating_sub(1),
    }
}

/// How a file's waypoints are thinned ([`super::simplify`]).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Thinning {
    /// Douglas–Peucker tolerance (m); None or 0 keeps every waypoint.
    pub tolerance_m: Option<f64>,
    /// At most this many waypoints (wins over `tolerance_m`).
    pub max_waypoints: Option<usize>,
}

impl Thinning {
    /// A mission file's: `tolerance_m` as given, else [`DEFAULT_TOLERANCE_M`] (0 keeps every
    /// waypoint).
    pub fn mission(tolerance_m: Option<f64>, max_waypoints: Option<usize>) -> Self {
        Self {
            tolerance_m: Some(tolerance_m.unwrap_or(DEFAULT_TOLERANCE_M)),
            max_waypoints,
        }
    }
}

/// A flight's waypoints as exported: simplified and verified, with its segments in them.
#[derive(Clone, Debug)]
pub struct FlightPath {
    /// The waypoints kept and their verification.
    pub simplified: Simplified,
    /// The flight's segments, as indices into `simplified.points` (empty for a plain plan).
    pub segments: Vec<Segment>,
}

impl FlightPath {
    /// The waypoints.
    pub fn points(&self) -> &[P3] {
        &self.simplified.points
    }

    /// The spray segments with their pump levels ([`sprays`]).
    pub fn sprays(&self, max_flow_l_min: Option<f64>) -> Vec<Spray> {
        sprays(&self.segments, max_flow_l_min)
    }

    /// Where the speed changes ([`speeds`]).
    pub fn speeds(&self) -> Vec<(usize, f64)> {
        speeds(&self.segments)
    }
}

/// `(waypoint, speed)` where a spraying job's speed changes along `segs` (the first segment's
/// speed at its first waypoint included); empty when no segment has a speed.
pub fn speeds(segs: &[Segment]) -> Vec<(usize, f64)> {
    let mut out: Vec<(usize, f64)> = Vec::new();
    for g in segs {
        if let Some(v) = g.speed_mps {
            if out.last().is_none_or(|&(_, u)| u != v) {
                out.push((g.from, v));
            }
        }
    }
    out
}

/// The spray segments' `(from, to)` of `segs`.
pub fn spray(segs: &[Segment]) -> Vec<(usize, usize)> {
    (sprays(segs, None).iter())
        .map(|s| (s.from, s.to))
        .collect()
}

/// The spray segments of `segs`, each at pump level flow ÷ `max_flow_l_min` (a spraying job's;
/// None without a flow or a maximum: full on).
pub fn sprays(segs: &[Segment], max_flow_l_min: Option<f64>) -> Vec<Spray> {
    (segs.iter())
        .filter(|g| g.kind == SegmentKind::Spray)
        .map(|g| Spray {
            from: g.from,
            to: g.to,
            level: g.flow_l_min.zip(max_flow_l_min).map(|(f, m)| f / m),
        })
        .collect()
}

/// Flight `f` of `r` thinned as `t` asks, verified as the planner verified it; `Err` says why the
/// thinning asked for cannot be had (see [`super::simplify`]).
pub fn flight_path(
    spec: &PlanSpec,
    r: &PlanResult,
    f: Flight,
    t: Thinning,
) -> Result<FlightPath, String> {
    let pts = &r.waypoints[f.from..=f.to.min(r.waypoints.len().saturating_sub(1))];
    let segs = segments_of(r, f);
    let tolerance = t.tolerance_m.filter(|&x| x > 0.0);
    let s = simplify(
        &spec.terrain,
        &spec.mission,
        &spec.airspace,
        pts,
        &bands(spec, &segs),
        tolerance,
        t.max_waypoints,
    )?;
    let at = |i: usize| s.kept.binary_search(&i).unwrap_or_else(|k| k);
    let segments = (segs.iter())
        .map(|g| Segment {
            from: at(g.from),
            to: at(g.to),
            ..*g
        })
        .collect();
    Ok(FlightPath {
        simplified: s,
        segments,
    })
}

/// The result's segments inside flight `f`, as indices into its waypoints.
fn segments_of(r: &PlanResult, f: Flight) -> Vec<Segment> {
    (r.segments.iter().flatten())
        .filter(|g| g.from >= f.from && g.to <= f.to)
        .map(|g| Segment {
            from: g.from - f.from,
            to: g.to - f.from,
            ..*g
        })
        .collect()
}

/// A coverage plan's segments as height bands (spray: `agl_m ± agl_tolerance_m`; turns and
/// approaches: at least its floor; transits: the mission's clearance), so a simplified export is
/// verified as the planner verified it; none for a plain plan.
pub fn bands(spec: &PlanSpec, segs: &[Segment]) -> Vec<Band> {
    let Some(cov) = &spec.coverage else {
        return Vec::new();
    };
    let m = &spec.mission;
    let (agl, tol) = (cov.band.agl_m, cov.band.tolerance_m);
    (segs.iter())
        .map(|g| {
            let (clearance, ceiling) = match g.kind {
                SegmentKind::Spray => (agl - tol, Some(agl + tol)),
                SegmentKind::Turn | SegmentKind::Approach => (agl - tol, None),
                SegmentKind::Transit => (m.min_clearance_m(), m.max_agl_m()),
            };
            Band {
                from: g.from,
                to: g.to,
                clearance,
                ceiling,
            }
        })
        .collect()
}
