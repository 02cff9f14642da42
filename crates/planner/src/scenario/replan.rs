//! `POST /v1/plans/{id}/replan`: a new request from a finished job's request — the same terrain,
//! vehicle, planner and cost; start at `from`; the via points not yet passed; the old zones plus the
//! new ones (one buffer for all: the larger of the two).

use super::{AirspaceDto, MissionPoint, PlanRequest, PlanSpec, Rejection};
use serde::{Deserialize, Serialize};
use utoipa::ToSchema;

/// Body of `POST /v1/plans/{id}/replan`.
#[derive(Clone, Debug, Deserialize, Serialize, ToSchema)]
#[serde(deny_unknown_fields)]
pub struct ReplanRequest {
    /// The vehicle's current position: `[x, y, z]` or `{"lon", "lat", "alt_m" | "agl_m"}`.
    pub from: MissionPoint,
    /// New no-fly zones, added to the job's own (optional).
    #[serde(default)]
    pub airspace: Option<AirspaceDto>,
}

/// The replanning request with every via point still in: `old` from `from`, with the zones of `add`
/// appended ([`finish`] drops the passed via points once `from` is known in the local frame).
pub fn replanned(old: &PlanRequest, r: &ReplanRequest) -> PlanRequest {
    let mut new = old.clone();
    new.mission.start = r.from;
    if let Some(add) = &r.airspace {
        let mut a = old.airspace.clone().unwrap_or_default();
        a.no_fly.extend(add.no_fly.iter().cloned());
        a.buffer_m = match (a.buffer_m, add.buffer_m) {
            (Some(x), Some(y)) => Some(x.max(y)),
            (x, y) => x.or(y),
        };
        a.geojson = match (a.geojson.take(), &add.geojson) {
            (Some(mut g), Some(h)) => {
                if let (Some(fs), Some(more)) = (
                    g.get_mut("features").and_then(|f| f.as_array_mut()),
                    h.get("features").and_then(|f| f.as_array()),
                ) {
                    fs.extend(more.iter().cloned());
                }
                Some(g)
            }
            (g, h) => g.or_else(|| h.clone()),
        };
        new.airspace = Some(a);
    }
    new
}

/// Most vertices of a warm start (the rest of the old path is thinned to this many).
const WARM_START_POINTS: usize = 256;

/// The replanning request and its problem, from `all` (= [`replanned`] with no via point dropped)
/// and its validation `parsed`: the via points `old_path` passed before `from` dropped from both,
/// and the rest of `old_path` from `from` as `planner.warm_start` (in both, with the values the
/// stored request parses back to, so any replica re-parsing it plans the same path).
pub fn finish(
    mut all: PlanRequest,
    parsed: Result<PlanSpec, Rejection>,
    old_path: &[[f64; 3]],
    old_via: &[[f64; 3]],
) -> Result<(PlanRequest, PlanSpec), Rejection> {
    let mut spec = parsed?;
    let from = spec.mission.start();
    let passed = uavplan_core::via::passed(old_path, old_via, from).min(spec.via.len());
    spec.via.drain(..passed);
    all.mission.via.drain(..passed.min(all.mission.via.len()));
    let rest = uavplan_core::via::rest(old_path, from);
    let step = rest.len().div_ceil(WARM_START_POINTS).max(1);
    let mut warm: Vec<[f64; 3]> = rest.iter().step_by(step).copied().collect();
    if warm.last() != rest.last() {
        warm.extend(rest.last());
    }
    let text = serde_json::to_string(&warm).expect("finite points serialise");
    let warm: Vec<[f64; 3]> = serde_json::from_str(&text).expect("and parse back");
    all.planner.get_or_insert_with(Default::default).warm_start = Some(warm.clone());
    spec.planner.warm_start = Some(warm);
    Ok((all, spec))
}

/// Maps a pointer into the replanning request back into the replan body: the start is `#/from`,
/// an added zone `#/airspace/no_fly/k` counts from the body's first zone.
pub fn body_pointer(ptr: &str, old_zones: usize) -> String {
    if let Some(rest) = ptr.strip_prefix("#/mission/start") {
        return format!("#/from{rest}");
    }
    if let Some(rest) = ptr.strip_prefix("#/airspace/no_fly/") {
        let (i, tail) = rest.split_at(rest.find('/').unwrap_or(rest.len()));
        if let Ok(i) = i.parse::<usize>() {
            if i >= old_zones {
                return format!("#/airspace/no_fly/{}{tail}", i - old_zones);
            }
        }
    }
    ptr.to_string()
}
