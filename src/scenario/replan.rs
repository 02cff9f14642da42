//! `POST /v1/plans/{id}/replan`: a new request from a finished job's request — the same terrain,
//! vehicle, planner and cost; start at `from`; the via points not yet passed; the old zones plus the
//! new ones (one buffer for all: the larger of the two).

use super::{AirspaceDto, MissionPoint, PlanRequest};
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

/// The replanning request: `old` from `from`, without its first `passed` via points, with the zones
/// of `add` appended.
pub fn replanned(old: &PlanRequest, r: &ReplanRequest, passed: usize) -> PlanRequest {
    let mut new = old.clone();
    new.mission.start = r.from;
    new.mission.via.drain(..passed.min(new.mission.via.len()));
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
