//! Mission points and the safety envelope of a request (`mission`).

use super::checks::Errors;
use serde::{Deserialize, Serialize};
use uavplan_core::geo::Origin;
use uavplan_core::mission::Mission;
use uavplan_core::terrain::{Terrain, TerrainModel};
use utoipa::ToSchema;

/// A mission point: local `[x, y, z]` (m), or WGS 84 longitude/latitude with a height — `alt_m` in
/// the DEM's vertical datum (AMSL for usual DEMs) or `agl_m` above the DEM there. Geo points need a
/// geo-referenced terrain (`terrain.kind = "stored"` with a CRS).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, ToSchema)]
#[serde(untagged)]
pub enum MissionPoint {
    /// `[x, y, z]` in the local frame (x east, y north, z up; m).
    #[schema(value_type = Vec<f64>)]
    Local([f64; 3]),
    /// `{"lon", "lat", "alt_m"}` or `{"lon", "lat", "agl_m"}`.
    Geo(GeoPoint),
}

/// A WGS 84 point with one height.
#[derive(Clone, Copy, Debug, PartialEq, Deserialize, Serialize, ToSchema)]
#[serde(deny_unknown_fields)]
pub struct GeoPoint {
    /// Longitude (°, WGS 84).
    pub lon: f64,
    /// Latitude (°, WGS 84).
    pub lat: f64,
    /// Height in the DEM's vertical datum (m); give this or `agl_m`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub alt_m: Option<f64>,
    /// Height above the DEM at this point (m); give this or `alt_m`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub agl_m: Option<f64>,
}

/// By hand rather than `#[serde(untagged)]`, which buffers the value and so loses the position of
/// an error inside it (`#/mission/start/2`) and names the Rust type in its message.
impl<'de> Deserialize<'de> for MissionPoint {
    fn deserialize<D: serde::Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        d.deserialize_any(PointVisitor)
    }
}

struct PointVisitor;

impl<'de> serde::de::Visitor<'de> for PointVisitor {
    type Value = MissionPoint;

    fn expecting(&self, f: &mut std::fmt::Formatter) -> std::fmt::Result {
        f.write_str("[x, y, z] or {\"lon\", \"lat\", \"alt_m\" | \"agl_m\"}")
    }

    fn visit_seq<A: serde::de::SeqAccess<'de>>(self, mut seq: A) -> Result<MissionPoint, A::Error> {
        use serde::de::Error;
        let mut p = [0.0; 3];
        for (i, v) in p.iter_mut().enumerate() {
            *v = seq
                .next_element()?
                .ok_or_else(|| A::Error::invalid_length(i, &"three numbers [x, y, z]"))?;
        }
        if seq.next_element::<serde::de::IgnoredAny>()?.is_some() {
            return Err(A::Error::invalid_length(4, &"three numbers [x, y, z]"));
        }
        Ok(MissionPoint::Local(p))
    }

    fn visit_map<A: serde::de::MapAccess<'de>>(self, map: A) -> Result<MissionPoint, A::Error> {
        GeoPoint::deserialize(serde::de::value::MapAccessDeserializer::new(map))
            .map(MissionPoint::Geo)
    }
}

impl From<[f64; 3]> for MissionPoint {
    fn from(p: [f64; 3]) -> Self {
        Self::Local(p)
    }
}

impl MissionPoint {
    /// The local `[x, y, z]` of this point over `terrain`, or None with the problem recorded at `ptr`.
    pub(crate) fn local(
        &self,
        ptr: &str,
        terrain: &TerrainModel,
        errs: &mut Errors,
    ) -> Option<[f64; 3]> {
        let g = match self {
            MissionPoint::Local(p) => return Some(*p),
            MissionPoint::Geo(g) => g,
        };
        let [x, y] = geo_to_local(ptr, g.lon, g.lat, terrain, errs)?;
        let height = match (g.alt_m, g.agl_m) {
            (Some(h), None) => errs
                .finite_in(&format!("{ptr}/alt_m"), h, -1e4, 1e5, "alt_m")
                .then_some(h),
            (None, Some(h)) => errs
                .finite_in(&format!("{ptr}/agl_m"), h, -1e4, 1e5, "agl_m")
                .then(|| terrain.height(x, y) + h),
            _ => {
                errs.push(ptr, "give exactly one of alt_m (height in the DEM's vertical datum) and agl_m (height above the ground)");
                None
            }
        };
        Some([x, y, height?])
    }
}

/// The DEM's projector when `terrain` is a geo-referenced stored terrain.
pub(crate) fn projector(terrain: &TerrainModel) -> Option<&uavplan_core::dem::crs::Projector> {
    match terrain {
        TerrainModel::Raster(r) if r.projector().frame().crs.epsg().is_some() => {
            Some(r.projector())
        }
        _ => None,
    }
}

/// WGS 84 `lon`, `lat` as local `[x, y]` over `terrain`, or None with the problem recorded at `ptr`.
pub(crate) fn geo_to_local(
    ptr: &str,
    lon: f64,
    lat: f64,
    terrain: &TerrainModel,
    errs: &mut Errors,
) -> Option<[f64; 2]> {
    let Some(projector) = projector(terrain) else {
        errs.push(ptr, "a {lon, lat} point needs a geo-referenced terrain (terrain.kind = \"stored\" with a CRS); give local coordinates instead");
        return None;
    };
    let lon_ok = errs.finite_in(&format!("{ptr}/lon"), lon, -180.0, 180.0, "lon");
    let lat_ok = errs.finite_in(&format!("{ptr}/lat"), lat, -89.0, 89.0, "lat");
    projector
        .wgs84_to_local(lat, lon)
        .filter(|_| lon_ok && lat_ok)
}

/// Start, goal and the safety envelope.
#[derive(Clone, Debug, Deserialize, Serialize, ToSchema)]
#[serde(deny_unknown_fields)]
pub struct MissionDto {
    /// Start: `[x, y, z]` (m, local frame: x east, y north, z up), or `{"lon", "lat", "alt_m" | "agl_m"}`
    /// over a geo-referenced terrain.
    pub start: MissionPoint,
    /// Goal, in the same forms as `start`; required unless `coverage` is given.
    #[serde(default)]
    pub goal: Option<MissionPoint>,
    /// With `coverage`: where the mission ends (default: `goal`, else back at `start`).
    #[serde(default)]
    pub end: Option<MissionPoint>,
    /// A field to spray between `start` and the end ([`super::coverage::CoverageDto`]).
    #[serde(default)]
    pub coverage: Option<super::coverage::CoverageDto>,
    /// Points to pass through in order between start and goal, in the same forms: each is a vertex
    /// of the returned polyline; each leg is its own B-spline, and the turn at a via point is at most
    /// `MAX_VIA_TURN_DEG` (45°) when the path is feasible.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub via: Vec<MissionPoint>,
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
        let start = self.start.local("#/mission/start", terrain, errs);
        let coverage = self.coverage.is_some();
        let (ptr, goal) = match (coverage, self.end, self.goal) {
            (true, Some(end), _) => ("#/mission/end", Some(end)),
            (true, None, g) => ("#/mission/goal", g.or(Some(self.start))),
            (false, Some(_), _) => {
                errs.push(
                    "#/mission/end",
                    "end is only for coverage missions (mission.coverage); use goal",
                );
                return None;
            }
            (false, None, g) => ("#/mission/goal", g),
        };
        let Some(goal) = goal else {
            errs.push(
                "#/mission/goal",
                "goal is required unless mission.coverage is given",
            );
            return None;
        };
        let goal = goal.local(ptr, terrain, errs);
        let built = if coverage {
            Mission::round_trip(terrain, start?, goal?, clearance, self.max_agl_m)
        } else {
            Mission::new(terrain, start?, goal?, clearance, self.max_agl_m)
        };
        match built {
            Ok(m) => Some(m),
            Err(es) => {
                errs.list.extend(es);
                None
            }
        }
    }

    /// The validated via points over `terrain` for `mission` (inside the box, clear of the terrain
    /// by the clearance, under the ceiling, none equal to its predecessor); None with the problems
    /// recorded.
    pub(crate) fn parse_via(
        &self,
        terrain: &TerrainModel,
        mission: &Mission,
        errs: &mut Errors,
    ) -> Option<Vec<[f64; 3]>> {
        let n = errs.len();
        let mut out = Vec::with_capacity(self.via.len());
        let mut prev = mission.start();
        for (i, v) in self.via.iter().enumerate() {
            let ptr = format!("#/mission/via/{i}");
            let Some(p) = v.local(&ptr, terrain, errs) else {
                continue;
            };
            // the same checks as a start point, reported under this via point's pointer
            let (c, a) = (mission.min_clearance_m(), mission.max_agl_m());
            if let Err(es) = Mission::new(terrain, p, mission.goal(), c, a) {
                for e in es
                    .into_iter()
                    .filter(|e| e.pointer.starts_with("#/mission/start"))
                {
                    let tail = &e.pointer["#/mission/start".len()..];
                    let detail = e.detail.replacen("start", &format!("via point {i}"), 1);
                    errs.push(format!("{ptr}{tail}"), detail);
                }
            }
            if uavplan_core::geom::dist(&p, &prev) < 1e-6 {
                errs.push(
                    ptr.clone(),
                    format!("via point {i} equals the point before it"),
                );
            }
            prev = p;
            out.push(p);
        }
        if uavplan_core::geom::dist(&prev, &mission.goal()) < 1e-6 && !self.via.is_empty() {
            errs.push(
                format!("#/mission/via/{}", self.via.len() - 1),
                "the last via point equals the goal",
            );
        }
        (errs.len() == n).then_some(out)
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
