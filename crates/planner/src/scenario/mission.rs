//! Mission points and the safety envelope of a request (`mission`).

use super::checks::Errors;
use super::misread::refuse_lonlat;
use super::place::Place;
use serde::{Deserialize, Serialize};
use uavplan_core::geo::Origin;
use uavplan_core::invalid::FieldError;
use uavplan_core::mission::Mission;
use utoipa::ToSchema;

/// A mission point: local `[x, y, z]` (m), or WGS 84 longitude/latitude with a height — `alt_m` in
/// the DEM's vertical datum (AMSL for usual DEMs; with `mission.origin`, above mean sea level) or
/// `agl_m` above the ground there. Geo points need a geo-referenced terrain (`terrain.kind =
/// "stored"` with a CRS) or `mission.origin`; over one, bare points that look like lon/lat are
/// refused (docs/terrain.md, "Points that cannot be misread").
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
    /// The local `[x, y, z]` of this point (called `what` in messages) on `place`, or None with
    /// the problem recorded at `ptr`.
    pub(crate) fn local(
        &self,
        ptr: &str,
        what: &str,
        place: &Place,
        errs: &mut Errors,
    ) -> Option<[f64; 3]> {
        match self {
            MissionPoint::Local(p) => Some(*p),
            MissionPoint::Geo(g) => place.geo_point(ptr, what, g, errs),
        }
    }

    /// The point as messages give it: `(x, y, z)` for a local point, the lon/lat as sent with the
    /// local metres after it for a geo point at `local`.
    pub(crate) fn label(&self, local: [f64; 3]) -> String {
        let [x, y, z] = local;
        match self {
            MissionPoint::Local(_) => format!("({x:.3}, {y:.3}, {z:.3})"),
            MissionPoint::Geo(g) => {
                format!(
                    "(lon {}, lat {}; local {x:.3}, {y:.3}, {z:.3} m)",
                    g.lon, g.lat
                )
            }
        }
    }

    /// The local `[x, y]` of a bare point (for the lon/lat look-alike rule).
    fn bare(&self) -> Option<[f64; 2]> {
        match self {
            MissionPoint::Local(p) => Some([p[0], p[1]]),
            MissionPoint::Geo(_) => None,
        }
    }

    /// A core mission error about `core` (`#/mission/start` or `#/mission/goal`, named `core_name`)
    /// moved to this point's pointer `ptr` and name `what`; for a geo point its height error goes to
    /// the height member the client gave. Errors about other fields are None.
    fn moved(
        &self,
        e: &FieldError,
        (core, core_name): (&str, &str),
        (ptr, what): (&str, &str),
    ) -> Option<FieldError> {
        let tail = e.pointer.strip_prefix(core)?;
        let tail = match (self, tail) {
            (MissionPoint::Geo(g), "/2") if g.agl_m.is_some() => "/agl_m",
            (MissionPoint::Geo(_), "/2") => "/alt_m",
            (_, t) => t,
        };
        let detail = e.detail.replacen(core_name, what, 1);
        Some(FieldError::new(format!("{ptr}{tail}"), detail))
    }
}

/// Start, goal and the safety envelope.
#[derive(Clone, Debug, Deserialize, Serialize, ToSchema)]
#[serde(deny_unknown_fields)]
pub struct MissionDto {
    /// Start: `[x, y, z]` (m, local frame: x east, y north, z up), or `{"lon", "lat", "alt_m" | "agl_m"}`
    /// over a geo-referenced terrain or with `origin`.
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
    /// needed for the QGroundControl, Mission Planner and KML exports; it also lets points be given
    /// as lon/lat (a geo-referenced stored terrain's own frame wins over it).
    #[serde(default)]
    pub origin: Option<Origin>,
    /// A constant wind over a spraying job (`coverage.rate_l_ha`): every segment's energy is
    /// computed at the air-relative speed; above `vehicle.max_wind_mps` the job is planned but
    /// infeasible.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub wind: Option<super::spraying::WindDto>,
}

impl MissionDto {
    /// The point the mission ends at, with its pointer and name: `end`, else `goal`, else
    /// (coverage) back at `start`; or the pointer and text of why there is none.
    fn ending(
        &self,
    ) -> Result<(&'static str, &'static str, MissionPoint), (&'static str, &'static str)> {
        match (self.coverage.is_some(), self.end, self.goal) {
            (true, Some(end), _) => Ok(("#/mission/end", "end", end)),
            (true, None, g) => Ok(("#/mission/goal", "goal", g.unwrap_or(self.start))),
            (false, Some(_), _) => Err((
                "#/mission/end",
                "end is only for coverage missions (mission.coverage); use goal",
            )),
            (false, None, Some(g)) => Ok(("#/mission/goal", "goal", g)),
            (false, None, None) => Err((
                "#/mission/goal",
                "goal is required unless mission.coverage is given",
            )),
        }
    }

    /// Refuses the bare points of start, goal, end and the via list that look like lon/lat
    /// ([`super::misread`]); true when any did.
    pub(crate) fn misread(&self, place: &Place, errs: &mut Errors) -> bool {
        let form = " with \"alt_m\" or \"agl_m\"";
        let mut any = false;
        let ends = [
            ("start", Some(self.start)),
            ("goal", self.goal),
            ("end", self.end),
        ];
        for (name, p) in ends {
            if let Some(q) = p.and_then(|p| p.bare()) {
                let ptr = format!("#/mission/{name}");
                any |= refuse_lonlat(place, (&ptr, name), &[q], form, errs);
            }
        }
        let via: Option<Vec<[f64; 2]>> = self.via.iter().map(MissionPoint::bare).collect();
        if let Some(v) = via {
            any |= refuse_lonlat(place, ("#/mission/via", "via"), &v, form, errs);
        }
        any
    }

    /// The validated mission on `place`, or `None` with the problems recorded in `errs`.
    pub(crate) fn parse(&self, place: &Place, errs: &mut Errors) -> Option<Mission> {
        let clearance = self.min_clearance_m.unwrap_or(0.0);
        let start = self.start.local("#/mission/start", "start", place, errs);
        let (ptr, name, last) = self
            .ending()
            .map_err(|(ptr, why)| errs.push(ptr, why))
            .ok()?;
        let goal = last.local(ptr, name, place, errs);
        let built = if self.coverage.is_some() {
            Mission::round_trip(place.terrain, start?, goal?, clearance, self.max_agl_m)
        } else {
            Mission::new(place.terrain, start?, goal?, clearance, self.max_agl_m)
        };
        let es = built.as_ref().err().cloned().unwrap_or_default();
        for e in es {
            let moved = self
                .start
                .moved(
                    &e,
                    ("#/mission/start", "start"),
                    ("#/mission/start", "start"),
                )
                .or_else(|| last.moved(&e, ("#/mission/goal", "goal"), (ptr, name)));
            errs.list.push(moved.unwrap_or(e));
        }
        built.ok()
    }

    /// The validated via points on `place` for `mission` (inside the box, clear of the terrain
    /// by the clearance, under the ceiling, none equal to its predecessor); None with the problems
    /// recorded.
    pub(crate) fn parse_via(
        &self,
        place: &Place,
        mission: &Mission,
        errs: &mut Errors,
    ) -> Option<Vec<[f64; 3]>> {
        let n = errs.len();
        let mut out = Vec::with_capacity(self.via.len());
        let mut prev = mission.start();
        for (i, v) in self.via.iter().enumerate() {
            let (ptr, what) = (format!("#/mission/via/{i}"), format!("via point {i}"));
            let Some(p) = v.local(&ptr, &what, place, errs) else {
                continue;
            };
            // the same checks as a start point, reported under this via point's pointer
            let (c, a) = (mission.min_clearance_m(), mission.max_agl_m());
            if let Err(es) = Mission::new(place.terrain, p, mission.goal(), c, a) {
                let at = (ptr.as_str(), what.as_str());
                let moved = es
                    .iter()
                    .filter_map(|e| v.moved(e, ("#/mission/start", "start"), at));
                errs.list.extend(moved);
            }
            if uavplan_core::geom::dist(&p, &prev) < 1e-6 {
                errs.push(ptr.clone(), format!("{what} equals the point before it"));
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

    /// Start, via points and goal of `mission` with their pointers and labels, for messages.
    pub(crate) fn named_points(
        &self,
        m: &Mission,
        via: &[[f64; 3]],
    ) -> Vec<(String, String, [f64; 3])> {
        let mut named = vec![(
            "#/mission/start".to_string(),
            self.start.label(m.start()),
            m.start(),
        )];
        named.extend(
            self.via
                .iter()
                .zip(via)
                .enumerate()
                .map(|(i, (v, p))| (format!("#/mission/via/{i}"), v.label(*p), *p)),
        );
        if let Ok((ptr, _, last)) = self.ending() {
            named.push((ptr.to_string(), last.label(m.goal()), m.goal()));
        }
        named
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
