//! `mission.coverage`: a field to spray, parsed into a validated [`uavplan_core::coverage::Region`] and the
//! layout and band parameters. Every rejection names its field under `#/mission/coverage`.

use super::checks::Errors;
use super::misread::{outside_text, refuse_lonlat};
use super::place::Place;
use serde::{Deserialize, Serialize};
use uavplan_core::airspace::reach::polygon_box_gap;
use uavplan_core::coverage::camera::Survey;
use uavplan_core::coverage::corridor::Corridor;
use uavplan_core::coverage::follow::Band;
use uavplan_core::coverage::{
    Params, Pattern, PolygonError, Region, Ring, DEFAULT_TURN_COST_M, P2,
};
use uavplan_core::terrain::Terrain;
use utoipa::ToSchema;

/// Largest `exclusion_buffer_m` (m): wider than any drift buffer, and beyond it most of a field
/// would be left unsprayed.
pub const MAX_EXCLUSION_BUFFER_M: f64 = 100.0;
/// Most vertices of the field and its exclusions together (ring validation is quadratic).
pub const MAX_FIELD_VERTICES: usize = 2_000;
/// Default `agl_tolerance_m` (m).
pub const DEFAULT_AGL_TOLERANCE_M: f64 = 0.5;

/// A `{"lon", "lat"}` vertex (WGS 84 degrees).
#[derive(Clone, Copy, Debug, PartialEq, Deserialize, Serialize, ToSchema)]
#[serde(deny_unknown_fields)]
pub struct LonLat {
    /// Longitude (°).
    pub lon: f64,
    /// Latitude (°).
    pub lat: f64,
}

/// A GeoJSON Polygon geometry: `coordinates` are rings of `[lon, lat]`, the first the boundary,
/// the others holes (taken as exclusions).
#[derive(Clone, Debug, PartialEq, Deserialize, Serialize, ToSchema)]
#[serde(deny_unknown_fields)]
pub struct GeoJsonPolygon {
    /// Must be `"Polygon"`.
    #[serde(rename = "type")]
    pub kind: String,
    /// Rings of `[lon, lat]` (a closing vertex equal to the first is allowed).
    #[schema(value_type = Vec<Vec<Vec<f64>>>)]
    pub coordinates: Vec<Vec<[f64; 2]>>,
}

/// A polygon: `[[x, y], …]` in the local frame, `[{"lon", "lat"}, …]`, or a GeoJSON Polygon (the
/// geographic forms need a geo-referenced terrain or `mission.origin`).
#[derive(Clone, Debug, PartialEq, Deserialize, Serialize, ToSchema)]
#[serde(untagged)]
pub enum PolygonDto {
    /// Local vertices `[x, y]` (m).
    #[schema(value_type = Vec<Vec<f64>>)]
    Local(Vec<[f64; 2]>),
    /// WGS 84 vertices.
    Geo(Vec<LonLat>),
    /// A GeoJSON Polygon.
    GeoJson(GeoJsonPolygon),
}

/// The coverage part of a mission.
#[derive(Clone, Debug, Deserialize, Serialize, ToSchema)]
#[serde(deny_unknown_fields)]
pub struct CoverageDto {
    /// The field's boundary; or give `corridor` instead (one of the two).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub field: Option<PolygonDto>,
    /// A corridor scan instead of a `field`: lines parallel to `line` over a strip `width_m` wide
    /// (QGroundControl's Corridor Scan; docs/coverage.md).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub corridor: Option<super::corridor::CorridorDto>,
    /// Swath width (m), in [0.1, 1000]; required without a `camera` (which derives it).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub swath_width_m: Option<f64>,
    /// Spray (or imaging) height above the ground (m), > 0; required without a `camera`, and with
    /// one given instead of `camera.gsd_cm`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub agl_m: Option<f64>,
    /// Allowed deviation from `agl_m` along spray lines (m); default 0.5, in `(0, agl_m)`.
    #[serde(default)]
    pub agl_tolerance_m: Option<f64>,
    /// Strip along the field's border where no line sprays (m); default 0.
    #[serde(default)]
    pub headland_m: Option<f64>,
    /// Line direction (°, counter-clockwise from east); null or absent: chosen to minimise the cost.
    #[serde(default)]
    pub angle_deg: Option<f64>,
    /// `boustrophedon` (default: lines 0, 1, 2, …) or `snake` (0, 2, 4, …, then the odd ones back).
    #[serde(default)]
    pub pattern: Option<Pattern>,
    /// Fraction of the swath by which neighbouring swaths overlap, in `[0, 0.9]`; default 0 (with
    /// a `camera`: derived, its `side_overlap`).
    #[serde(default)]
    pub overlap: Option<f64>,
    /// A mapping survey's camera: with it the lines are imaging lines, the height comes from its
    /// `gsd_cm` (or `agl_m`), the line spacing and trigger distance from its overlaps
    /// (QGroundControl's `CameraCalc` formulas; docs/coverage.md).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub camera: Option<super::camera::CameraDto>,
    /// Polygons inside the field not to spray.
    #[serde(default)]
    pub exclusions: Vec<PolygonDto>,
    /// How far every spray band (a line widened by `swath_width_m / 2` on each side) keeps off the
    /// exclusions and the no-fly zones (m; zones widened by their buffer and the 5 m standoff
    /// first); default 0, at most 100. The sprayer is off wherever a band would come closer.
    #[serde(default)]
    pub exclusion_buffer_m: Option<f64>,
    /// A constant application rate (L/ha), in [0.01, 1000]: makes the mission a spraying job
    /// (flow-limited speeds, sorties that end when the tank or the battery runs out, the liquid
    /// reported). Needs `vehicle.kind = "multirotor"` and `vehicle.tank_l`. Absent: no rate, the
    /// mission is flown and reported as geometry (docs/coverage.md).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub rate_l_ha: Option<f64>,
    /// Rates by zone instead of `rate_l_ha` (which it excludes): a GeoJSON FeatureCollection of
    /// Polygon/MultiPolygon features, each with a `rate_l_ha` property (L/ha, in [0, 1000]; 0: not
    /// sprayed there), `[lon, lat]` over a geo-referenced terrain or with `mission.origin`, else
    /// local `[x, y]` metres. Features may share edges but not overlap. Same vehicle rules as
    /// `rate_l_ha` (docs/coverage.md).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    #[schema(value_type = Option<Object>)]
    pub prescription: Option<serde_json::Value>,
    /// The rate (L/ha) where the field lies outside every prescription feature, in [0, 1000];
    /// default 0 (not sprayed there). Only with `prescription`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub default_rate_l_ha: Option<f64>,
}

/// A validated coverage task.
#[derive(Clone, Debug)]
pub struct CoverageSpec {
    /// The field minus exclusions.
    pub region: Region,
    /// Layout parameters.
    pub params: Params,
    /// The spray height band.
    pub band: Band,
    /// The mapping survey (`camera`), None without a camera.
    pub survey: Option<Survey>,
    /// The corridor of a corridor scan (then `region` is its outline); None for a field.
    pub corridor: Option<Corridor>,
    /// The spraying job (`rate_l_ha`), if any.
    pub spraying: Option<super::spraying::Spraying>,
}

const PTR: &str = "#/mission/coverage";

/// One ring as the client gave it: its pointer, name for messages, local vertices and, for a
/// geographic ring, the lon/lat as sent.
pub(super) struct GivenRing {
    pub ptr: String,
    pub what: String,
    pub local: Vec<P2>,
    pub lonlat: Option<Vec<P2>>,
}

/// What the client gives instead of bare vertices that look like lon/lat.
const LONLAT_FORM: &str = " vertices, or a GeoJSON Polygon";

/// The rings of `p` (boundary first), or None with the problems recorded.
pub(super) fn rings(
    p: &PolygonDto,
    (ptr, what): (&str, &str),
    place: &Place,
    errs: &mut Errors,
) -> Option<Vec<GivenRing>> {
    let ring = |ptr: &str, what: &str, local, lonlat| GivenRing {
        ptr: ptr.to_string(),
        what: what.to_string(),
        local,
        lonlat,
    };
    match p {
        PolygonDto::Local(v) => (!refuse_lonlat(place, (ptr, what), v, LONLAT_FORM, errs))
            .then(|| vec![ring(ptr, what, v.clone(), None)]),
        PolygonDto::Geo(v) => {
            let ll: Vec<P2> = v.iter().map(|q| [q.lon, q.lat]).collect();
            let local = geo_ring(ptr, ["lon", "lat"], &ll, place, errs)?;
            Some(vec![ring(ptr, what, local, Some(ll))])
        }
        PolygonDto::GeoJson(g) => {
            if g.kind != "Polygon" || g.coordinates.is_empty() {
                errs.push(format!("{ptr}/type"), format!("a GeoJSON geometry of type \"Polygon\" with at least one ring is needed, got \"{}\"", g.kind));
                return None;
            }
            let rings: Vec<Option<GivenRing>> = g
                .coordinates
                .iter()
                .enumerate()
                .map(|(k, ll)| {
                    let at = format!("{ptr}/coordinates/{k}");
                    let name = match k {
                        0 => what.to_string(),
                        _ => format!("hole {k} of {what}"),
                    };
                    let local = geo_ring(&at, ["0", "1"], ll, place, errs)?;
                    Some(ring(&at, &name, local, Some(ll.clone())))
                })
                .collect();
            rings.into_iter().collect()
        }
    }
}

/// The local vertices of the lon/lat ring `ll` at `ptr`, each a `{lon, lat}` object or a
/// `[lon, lat]` position (`keys`); None with the problems recorded.
fn geo_ring(
    ptr: &str,
    keys: [&str; 2],
    ll: &[P2],
    place: &Place,
    errs: &mut Errors,
) -> Option<Vec<P2>> {
    // stops at the first bad vertex: without a geo-reference every vertex would say the same
    ll.iter()
        .enumerate()
        .map(|(i, q)| place.geo_to_local(&format!("{ptr}/{i}"), keys, (q[0], q[1]), errs))
        .collect()
}

/// Refuses a ring wholly outside the terrain (once, naming it), else each vertex outside it, in
/// lon/lat for a geographic ring.
pub(super) fn check_on_terrain(r: &GivenRing, place: &Place, errs: &mut Errors) {
    if r.local.is_empty() {
        return;
    }
    if polygon_box_gap(&r.local, place.bbox()) > 0.0 {
        errs.push(r.ptr.clone(), outside_text(place, &r.what, &r.local));
        return;
    }
    for (i, p) in r.local.iter().enumerate() {
        if p[0].is_finite() && p[1].is_finite() && place.inside(*p) {
            continue;
        }
        let said = match &r.lonlat {
            Some(ll) => format!(
                "vertex (lon {}, lat {}) is outside the terrain, which spans {} (local {:.1}, {:.1} m)",
                ll[i][0], ll[i][1], place.extent_text(), p[0], p[1]
            ),
            None => format!(
                "vertex ({}, {}) is outside the terrain, which spans {}",
                p[0], p[1], place.extent_text()
            ),
        };
        errs.push(format!("{}/{i}", r.ptr), said);
    }
}

fn polygon_error(e: PolygonError, outer: &str, holes: &[String], errs: &mut Errors) {
    let base = match e.ring {
        Ring::Outer => outer.to_string(),
        Ring::Hole(k) => holes[k].clone(),
    };
    let ptr = e.vertex.map_or(base.clone(), |i| format!("{base}/{i}"));
    errs.push(ptr, e.detail);
}

impl CoverageDto {
    /// The validated task over `terrain`, or None with every problem recorded in `errs`.
    pub(crate) fn parse(&self, place: &Place, errs: &mut Errors) -> Option<CoverageSpec> {
        let before = errs.len();
        let e = place.terrain.extent();
        let survey = super::camera::parse(self, errs);
        let (w, overlap, agl) = self.shape(survey.as_ref(), e.z, errs);
        let tol = self.agl_tolerance_m.unwrap_or(DEFAULT_AGL_TOLERANCE_M);
        if !(tol.is_finite() && tol > 0.0 && tol < agl) {
            errs.push(
                format!("{PTR}/agl_tolerance_m"),
                format!("agl_tolerance_m = {tol} must be > 0 and < agl_m = {agl}"),
            );
        }
        let headland = self.headland_m.unwrap_or(0.0);
        errs.finite_in(
            &format!("{PTR}/headland_m"),
            headland,
            0.0,
            1000.0,
            "headland_m",
        );
        let buffer = self.exclusion_buffer_m.unwrap_or(0.0);
        errs.finite_in(
            &format!("{PTR}/exclusion_buffer_m"),
            buffer,
            0.0,
            MAX_EXCLUSION_BUFFER_M,
            "exclusion_buffer_m",
        );
        if let Some(a) = self.angle_deg {
            errs.finite_in(&format!("{PTR}/angle_deg"), a, -360.0, 360.0, "angle_deg");
        }
        let (corridor, mut all) = self.outer(place, errs)?;
        for (k, x) in self.exclusions.iter().enumerate() {
            let at = (&format!("{PTR}/exclusions/{k}"), &format!("exclusion {k}"));
            all.extend(rings(x, (at.0, at.1), place, errs)?);
        }
        let n: usize = all.iter().map(|r| r.local.len()).sum();
        if n > MAX_FIELD_VERTICES {
            errs.limit(
                format!("{PTR}/field"),
                format!("{n} vertices exceed the limit of {MAX_FIELD_VERTICES}"),
            );
            return None;
        }
        for r in &all {
            check_on_terrain(r, place, errs);
        }
        if errs.len() > before {
            return None;
        }
        let mut all: Vec<(String, Vec<P2>)> = all.into_iter().map(|r| (r.ptr, r.local)).collect();
        let (outer_ptr, outer) = all.remove(0);
        let hole_ptrs: Vec<String> = all.iter().map(|r| r.0.clone()).collect();
        let region = match Region::new(outer, all.into_iter().map(|r| r.1).collect()) {
            Ok(r) => r,
            Err(e) if corridor.is_some() && e.ring == Ring::Outer => {
                errs.push(outer_ptr, format!("the corridor's outline (its line offset by ± width_m / 2) is not a simple polygon ({}): narrow width_m, or lengthen the segments around the bends", e.detail));
                return None;
            }
            Err(e) => {
                polygon_error(e, &outer_ptr, &hole_ptrs, errs);
                return None;
            }
        };
        let params = Params {
            swath_width_m: w,
            headland_m: headland,
            overlap,
            pattern: self.pattern.unwrap_or(Pattern::Boustrophedon),
            angle_deg: self.angle_deg,
            turn_cost_m: DEFAULT_TURN_COST_M,
            exclusion_buffer_m: buffer,
            turnaround_m: self.camera.as_ref().map_or(0.0, |c| c.turnaround()),
            within: Some(place.bbox()),
        };
        Some(CoverageSpec {
            region,
            params,
            band: Band {
                agl_m: agl,
                tolerance_m: tol,
            },
            survey,
            corridor,
            spraying: None,
        })
    }

    /// The corridor (for a corridor scan) and the outer ring: the field's rings, or the corridor's
    /// outline; None with the problems recorded (also when both or neither are given).
    fn outer(
        &self,
        place: &Place,
        errs: &mut Errors,
    ) -> Option<(Option<Corridor>, Vec<GivenRing>)> {
        match (&self.field, &self.corridor) {
            (Some(f), None) => {
                let all = rings(f, (&format!("{PTR}/field"), "the field"), place, errs)?;
                Some((None, all))
            }
            (None, Some(c)) => {
                let (c, ring) = super::corridor::parse(c, self, place, errs)?;
                Some((Some(c), vec![ring]))
            }
            (Some(_), Some(_)) => {
                errs.push(
                    super::corridor::PTR,
                    "give either field (a polygon) or corridor (a line and width_m), not both",
                );
                None
            }
            (None, None) => {
                errs.push(
                    format!("{PTR}/field"),
                    "a coverage needs a field (a polygon) or a corridor (a line and width_m)",
                );
                None
            }
        }
    }

    /// `(swath_width_m, overlap, agl_m)`: the survey's (side footprint, side overlap, height) with a
    /// camera, else as given (each required); each checked against its range, the height up to
    /// `top` (the terrain's relief).
    fn shape(&self, survey: Option<&Survey>, top: f64, errs: &mut Errors) -> (f64, f64, f64) {
        // (pointer, name in the message) of the swath and of the height
        let (w, overlap, agl, w_at, agl_at) = match survey {
            Some(s) => {
                let agl_at = match self.agl_m {
                    Some(_) => ("agl_m", "agl_m"),
                    None => ("camera/gsd_cm", "the height for gsd_cm"),
                };
                let w_at = ("camera", "the camera's side footprint");
                (s.footprint_m()[0], s.side_overlap, s.agl_m, w_at, agl_at)
            }
            // a refused camera: its problems are recorded, these values are not used
            None if self.camera.is_some() => return (1.0, 0.0, 1.0),
            None => {
                for (name, v) in [("swath_width_m", self.swath_width_m), ("agl_m", self.agl_m)] {
                    if v.is_none() {
                        errs.push(format!("{PTR}/{name}"), format!("{name} is required (or give mission.coverage.camera for a mapping survey, which derives it)"));
                    }
                }
                let (w, agl) = (self.swath_width_m.unwrap_or(1.0), self.agl_m.unwrap_or(1.0));
                let overlap = self.overlap.unwrap_or(0.0);
                errs.finite_in(&format!("{PTR}/overlap"), overlap, 0.0, 0.9, "overlap");
                let w_at = ("swath_width_m", "swath_width_m");
                (w, overlap, agl, w_at, ("agl_m", "agl_m"))
            }
        };
        errs.finite_in(&format!("{PTR}/{}", w_at.0), w, 0.1, 1000.0, w_at.1);
        errs.finite_in(&format!("{PTR}/{}", agl_at.0), agl, 0.1, top, agl_at.1);
        (w, overlap, agl)
    }
}
