//! `mission.coverage`: a field to spray, parsed into a validated [`uavplan_core::coverage::Region`] and the
//! layout and band parameters. Every rejection names its field under `#/mission/coverage`.

use super::checks::Errors;
use serde::{Deserialize, Serialize};
use uavplan_core::coverage::follow::Band;
use uavplan_core::coverage::{
    Params, Pattern, PolygonError, Region, Ring, DEFAULT_TURN_COST_M, P2,
};
use uavplan_core::terrain::{Terrain, TerrainModel};
use utoipa::ToSchema;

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
/// geographic forms need a geo-referenced terrain).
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
    /// The field's boundary.
    pub field: PolygonDto,
    /// Swath width (m), > 0.
    pub swath_width_m: f64,
    /// Spray height above the ground (m), > 0.
    pub agl_m: f64,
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
    /// Fraction of the swath by which neighbouring swaths overlap, in `[0, 0.9]`; default 0.
    #[serde(default)]
    pub overlap: Option<f64>,
    /// Polygons inside the field not to spray.
    #[serde(default)]
    pub exclusions: Vec<PolygonDto>,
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
}

const PTR: &str = "#/mission/coverage";

/// The local rings of `p` (boundary first) with the pointer of each ring's vertex list.
fn rings(
    p: &PolygonDto,
    ptr: &str,
    terrain: &TerrainModel,
    errs: &mut Errors,
) -> Option<Vec<(String, Vec<P2>)>> {
    let local = |lon: f64, lat: f64, at: &str, errs: &mut Errors| -> Option<P2> {
        match terrain {
            TerrainModel::Raster(r) if r.projector().frame().crs.epsg().is_some() => {
                let ok = errs.finite_in(at, lon, -180.0, 180.0, "lon")
                    && errs.finite_in(at, lat, -89.0, 89.0, "lat");
                ok.then(|| r.projector().wgs84_to_local(lat, lon)).flatten()
            }
            _ => {
                errs.push(at, "a geographic polygon needs a geo-referenced terrain (terrain.kind = \"stored\" with a CRS); give [[x, y], …] instead");
                None
            }
        }
    };
    match p {
        PolygonDto::Local(v) => Some(vec![(ptr.to_string(), v.clone())]),
        PolygonDto::Geo(v) => {
            let pts: Option<Vec<P2>> = v
                .iter()
                .enumerate()
                .map(|(i, q)| local(q.lon, q.lat, &format!("{ptr}/{i}"), errs))
                .collect();
            Some(vec![(ptr.to_string(), pts?)])
        }
        PolygonDto::GeoJson(g) => {
            if g.kind != "Polygon" || g.coordinates.is_empty() {
                errs.push(format!("{ptr}/type"), format!("a GeoJSON geometry of type \"Polygon\" with at least one ring is needed, got \"{}\"", g.kind));
                return None;
            }
            g.coordinates
                .iter()
                .enumerate()
                .map(|(k, ring)| {
                    let at = format!("{ptr}/coordinates/{k}");
                    let pts: Option<Vec<P2>> = ring
                        .iter()
                        .enumerate()
                        .map(|(i, q)| local(q[0], q[1], &format!("{at}/{i}"), errs))
                        .collect();
                    Some((at, pts?))
                })
                .collect()
        }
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
    pub(crate) fn parse(&self, terrain: &TerrainModel, errs: &mut Errors) -> Option<CoverageSpec> {
        let before = errs.len();
        let e = terrain.extent();
        let w = self.swath_width_m;
        errs.finite_in(
            &format!("{PTR}/swath_width_m"),
            w,
            0.1,
            1000.0,
            "swath_width_m",
        );
        let agl = self.agl_m;
        errs.finite_in(&format!("{PTR}/agl_m"), agl, 0.1, e.z, "agl_m");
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
        let overlap = self.overlap.unwrap_or(0.0);
        errs.finite_in(&format!("{PTR}/overlap"), overlap, 0.0, 0.9, "overlap");
        if let Some(a) = self.angle_deg {
            errs.finite_in(&format!("{PTR}/angle_deg"), a, -360.0, 360.0, "angle_deg");
        }
        let outer = rings(&self.field, &format!("{PTR}/field"), terrain, errs)?;
        let mut all = outer;
        for (k, x) in self.exclusions.iter().enumerate() {
            all.extend(rings(x, &format!("{PTR}/exclusions/{k}"), terrain, errs)?);
        }
        let n: usize = all.iter().map(|r| r.1.len()).sum();
        if n > MAX_FIELD_VERTICES {
            errs.limit(
                format!("{PTR}/field"),
                format!("{n} vertices exceed the limit of {MAX_FIELD_VERTICES}"),
            );
            return None;
        }
        for (ptr, ring) in &all {
            for (i, p) in ring.iter().enumerate() {
                if !(p[0].is_finite()
                    && p[1].is_finite()
                    && (0.0..=e.x).contains(&p[0])
                    && (0.0..=e.y).contains(&p[1]))
                {
                    errs.push(
                        format!("{ptr}/{i}"),
                        format!(
                            "vertex ({}, {}) is outside the terrain [0, {}] × [0, {}]",
                            p[0], p[1], e.x, e.y
                        ),
                    );
                }
            }
        }
        if errs.len() > before {
            return None;
        }
        let (outer_ptr, outer) = all.remove(0);
        let hole_ptrs: Vec<String> = all.iter().map(|r| r.0.clone()).collect();
        let region = match Region::new(outer, all.into_iter().map(|r| r.1).collect()) {
            Ok(r) => r,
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
        };
        Some(CoverageSpec {
            region,
            params,
            band: Band {
                agl_m: agl,
                tolerance_m: tol,
            },
        })
    }
}
