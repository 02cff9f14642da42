//! The request's zone checks and GeoJSON reader as the planner compiles them: crates/planner's
//! `scenario/checks.rs`, `scenario/airspace/` (with its `geojson.rs`) and `scenario/misread/` are
//! `#[path]` modules here, word for word, for their crate-private `check_ring`, `band` and
//! `Errors`. Of the rest of the planner they import only `place::Place` (where points land), shimmed
//! below with a plain projection so that no geo-referenced DEM is needed; the glue uses the same
//! `Place`.

#[path = "../../../../crates/planner/src/scenario/checks.rs"]
pub mod checks;

#[path = "../../../../crates/planner/src/scenario/airspace/mod.rs"]
pub mod airspace;

#[path = "../../../../crates/planner/src/scenario/misread/mod.rs"]
pub mod misread;

pub mod mission {
    //! The shim's projection: an equirectangular projection about (LON0, LAT0) in place of the
    //! DEM's CRS.

    pub const LON0: f64 = 8.5;
    pub const LAT0: f64 = 47.0;
    const R: f64 = 6_371_000.0;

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

pub mod place {
    //! Shim of the planner's `scenario::place`: every terrain is geo-referenced by the shim's
    //! projection ([`super::mission::to_local`]); the checks and messages of `geo_to_local` are the
    //! planner's.
    use super::checks::Errors;
    use super::mission::{to_local, to_lonlat};
    use uavplan_core::terrain::{Terrain, TerrainModel};

    pub type P2 = [f64; 2];

    pub struct Place<'a> {
        pub terrain: &'a TerrainModel,
    }

    impl Place<'_> {
        pub fn is_geo(&self) -> bool {
            true
        }
        pub fn local_of(&self, lon: f64, lat: f64) -> Option<P2> {
            Some(to_local(lon, lat))
        }
        pub fn lonlat_of(&self, p: P2) -> Option<(f64, f64)> {
            let q = to_lonlat(p);
            Some((q[0], q[1]))
        }
        pub fn bbox(&self) -> [f64; 4] {
            let e = self.terrain.extent();
            [0.0, e.x, 0.0, e.y]
        }
        pub fn inside(&self, p: P2) -> bool {
            let b = self.bbox();
            (b[0]..=b[1]).contains(&p[0]) && (b[2]..=b[3]).contains(&p[1])
        }
        pub fn extent_text(&self) -> String {
            let b = self.bbox();
            format!("[0, {}] × [0, {}] m", b[1], b[3])
        }
        pub(crate) fn geo_to_local(
            &self,
            ptr: &str,
            keys: [&str; 2],
            (lon, lat): (f64, f64),
            errs: &mut Errors,
        ) -> Option<P2> {
            let lon_ok = errs.finite_in(&format!("{ptr}/{}", keys[0]), lon, -180.0, 180.0, "lon");
            let lat_ok = errs.finite_in(&format!("{ptr}/{}", keys[1]), lat, -89.0, 89.0, "lat");
            (lon_ok && lat_ok).then(|| to_local(lon, lat))
        }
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
    let terrain = terrain();
    match dto.parse(&place::Place { terrain: &terrain }, &mut errs) {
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
