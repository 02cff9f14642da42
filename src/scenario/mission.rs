//! Mission points and the safety envelope of a request (`mission`).

use super::checks::Errors;
use crate::geo::Origin;
use crate::mission::Mission;
use crate::terrain::TerrainModel;
use serde::{Deserialize, Serialize};
use utoipa::ToSchema;

/// Start, goal and the safety envelope.
#[derive(Clone, Debug, Deserialize, Serialize, ToSchema)]
#[serde(deny_unknown_fields)]
pub struct MissionDto {
    /// Start `[x, y, z]` (m, local frame: x east, y north, z up).
    pub start: [f64; 3],
    /// Goal `[x, y, z]`.
    pub goal: [f64; 3],
    /// Required clearance above terrain along the whole flown polyline (m). Default **0**, as in the
    /// paper: a real operator should set a margin (e.g. 10–30 m).
    #[serde(default)]
    pub min_clearance_m: Option<f64>,
    /// Optional ceiling above ground level (m), e.g. 120.
    #[serde(default)]
    pub max_agl_m: Option<f64>,
    /// Optional WGS84 anchor of the local frame (x east, y north from it; z = 0 at `alt_m` AMSL),
    /// needed for the QGroundControl, Mission Planner and KML exports.
    #[serde(default)]
    pub origin: Option<Origin>,
}

impl MissionDto {
    /// The validated mission over `terrain`, or `None` with the problems recorded in `errs`.
    pub(crate) fn parse(&self, terrain: &TerrainModel, errs: &mut Errors) -> Option<Mission> {
        let clearance = self.min_clearance_m.unwrap_or(0.0);
        match Mission::new(terrain, self.start, self.goal, clearance, self.max_agl_m) {
            Ok(m) => Some(m),
            Err(es) => {
                errs.list.extend(es);
                None
            }
        }
    }

    /// Checks the origin's coordinates, when there is one.
    pub(crate) fn check_origin(&self, errs: &mut Errors) {
        if let Some(o) = &self.origin {
            errs.finite_in("#/mission/origin/lat", o.lat, -89.0, 89.0, "lat");
            errs.finite_in("#/mission/origin/lon", o.lon, -180.0, 180.0, "lon");
            errs.finite_in(
                "#/mission/origin/alt_m",
                o.alt_m,
                -1000.0,
                10_000.0,
                "alt_m",
            );
        }
    }
}
