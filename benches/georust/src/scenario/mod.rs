//! The request's zone checks and GeoJSON reader as the planner compiles them: crates/planner's
//! `scenario/checks.rs` and `scenario/airspace/` (with its `geojson.rs`) are `#[path]` modules here,
//! word for word, for their crate-private `check_ring`, `band` and `Errors`. Of the rest of the
//! planner they import only `mission::{geo_to_local, projector}`, shimmed below with a plain
//! projection so that no geo-referenced DEM is needed.

#[path = "../../../../crates/planner/src/scenario/checks.rs"]
pub mod checks;

#[path = "../../../../crates/planner/src/scenario/airspace/mod.rs"]
pub mod airspace;

pub mod mission {
    //! Shim of the planner's `scenario::mission` for the GeoJSON reader: the same checks and
    //! messages, an equirectangular projection about (LON0, LAT0) in place of the DEM's CRS.
    use super::checks::Errors;
    use uavplan_core::terrain::TerrainModel;

    pub const LON0: f64 = 8.5;
    pub const LAT0: f64 = 47.0;
    const R: f64 = 6_371_000.0;

    /// Every terrain counts as geo-referenced here.
    pub fn projector(_: &TerrainModel) -> Option<()> {
        Some(())
    }

    /// The planner's `geo_to_local` checks (same messages), with [`to_local`] as the projection.
    pub(crate) fn geo_to_local(
        ptr: &str,
        lon: f64,
        lat: f64,
        _terrain: &TerrainModel,
        errs: &mut Errors,
    ) -> Option<[f64; 2]> {
        let lon_ok = errs.finite_in(&format!("{ptr}/lon"), lon, -180.0, 180.0, "lon");
        let lat_ok = errs.finite_in(&format!("{ptr}/lat"), lat, -89.0, 89.0, "lat");
        (lon_ok && lat_ok).then(|| to_local(lon, lat))
    }

    pub fn to_local(lon: f64, lat: f64) -> [f64; 2] {
        let k = std::f64::consts::PI / 180.0;
        [
            R * (lon - LON0) * k * (LAT0 * k).cos(),
            R * (lat - LAT0) * k,
        ]
    }

    pub fn to_lonlat(p: [f64; 2]) -> [f64; 2] {
        let k = std::f64::consts::PI / 180.0;
        [
            LON0 + p[0] / (R * k * (LAT0 * k).cos()),
            LAT0 + p[1] / (R * k),
        ]
    }
}

use uavplan_core::airspace::{Airspace, P2};
use uavplan_core::terrain::{Extent, Peaks, TerrainModel};

/// A flat terrain to pass along (the shim's projection does not look at it).
pub fn terrain() -> TerrainModel {
    let extent = Extent {
        x: 1e6,
        y: 1e6,
        z: 1e3,
    };
    TerrainModel::Peaks(Peaks::new(extent, Vec::new()))
}

/// `airspace.geojson` through the planner's own parse: the zones, or the `(pointer, detail)` of
/// every problem.
pub fn parse_geojson(
    g: &serde_json::Value,
    buffer: f64,
) -> Result<Airspace, Vec<(String, String)>> {
    let dto = airspace::AirspaceDto {
        no_fly: Vec::new(),
        buffer_m: Some(buffer),
        geojson: Some(g.clone()),
    };
    let mut errs = checks::Errors::default();
    match dto.parse(&terrain(), &mut errs) {
        Some(p) if errs.list.is_empty() => Ok(p.airspace),
        _ => Err(errs
            .list
            .into_iter()
            .map(|e| (e.pointer, e.detail))
            .collect()),
    }
}

/// The planner's `check_ring` on a zone's local vertices: the `(pointer, detail)` of the problems.
pub fn check_zone_ring(v: &[P2]) -> Vec<(String, String)> {
    let mut errs = checks::Errors::default();
    airspace::check_ring("#/airspace/no_fly/0/vertices", v, &mut errs);
    errs.list
        .into_iter()
        .map(|e| (e.pointer, e.detail))
        .collect()
}
