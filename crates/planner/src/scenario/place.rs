//! Where a request's points land: the terrain, and how WGS 84 lies on its local frame (a
//! geo-referenced DEM's own frame, else `mission.origin`). Geographic points are converted here,
//! and their errors speak in lon/lat, pointed at the object's members (`#/mission/start/lat`), with
//! the degrees as the client sent them and local metres after them in parentheses.

use super::checks::Errors;
use super::mission::GeoPoint;
use uavplan_core::dem::Projector;
use uavplan_core::geo::Origin;
use uavplan_core::terrain::{Terrain, TerrainModel};

/// A horizontal point `[x, y]` (m, local frame).
pub(crate) type P2 = [f64; 2];

/// Said when a geographic point has no frame to land in.
const NEEDS_GEO: &str = "needs a geo-referenced terrain (terrain.kind = \"stored\" with a CRS, or mission.origin {lat, lon, alt_m}); give local coordinates instead";

/// How WGS 84 lies on the local frame.
#[derive(Clone, Copy)]
enum Frame<'a> {
    /// A geo-referenced DEM's own frame; heights are in the DEM's vertical datum.
    Dem(&'a Projector),
    /// `mission.origin`: x east, y north from it, z = 0 at its `alt_m`.
    Origin(Origin),
}

/// The terrain a request's points are placed on, with its geo-reference if it has one (the DEM's
/// own frame wins over `mission.origin`, as in [`super::PlanSpec::georef`]).
pub(crate) struct Place<'a> {
    pub(crate) terrain: &'a TerrainModel,
    frame: Option<Frame<'a>>,
}

/// The DEM's projector when `terrain` is a geo-referenced stored terrain.
pub(crate) fn projector(terrain: &TerrainModel) -> Option<&Projector> {
    match terrain {
        TerrainModel::Raster(r) if r.projector().frame().crs.epsg().is_some() => {
            Some(r.projector())
        }
        _ => None,
    }
}

/// An origin [`super::MissionDto::check_origin`] accepts.
fn usable(o: &Origin) -> bool {
    o.lat.abs() <= 89.0 && o.lon.abs() <= 180.0 && o.alt_m.is_finite()
}

impl<'a> Place<'a> {
    /// `terrain`, geo-referenced by its own CRS or else by a usable `origin`.
    pub(crate) fn new(terrain: &'a TerrainModel, origin: Option<Origin>) -> Self {
        let dem = projector(terrain).map(Frame::Dem);
        let origin = origin.filter(usable).map(Frame::Origin);
        Self {
            terrain,
            frame: dem.or(origin),
        }
    }

    /// True when WGS 84 points can be placed.
    pub(crate) fn is_geo(&self) -> bool {
        self.frame.is_some()
    }

    /// The local `[x, y]` of WGS 84 `(lon, lat)`; None without a geo-reference or where the
    /// projection fails.
    pub(crate) fn local_of(&self, lon: f64, lat: f64) -> Option<P2> {
        let p = match self.frame? {
            Frame::Dem(p) => p.wgs84_to_local(lat, lon)?,
            Frame::Origin(o) => {
                let l = o.to_local(lat, lon, 0.0);
                [l[0], l[1]]
            }
        };
        p.iter().all(|v| v.is_finite()).then_some(p)
    }

    /// `(lon, lat)` of local `p`.
    pub(crate) fn lonlat_of(&self, p: P2) -> Option<(f64, f64)> {
        let (lat, lon) = match self.frame? {
            Frame::Dem(d) => d.local_to_wgs84(p[0], p[1])?,
            Frame::Origin(o) => {
                let (lat, lon, _) = o.to_wgs84([p[0], p[1], 0.0]);
                (lat, lon)
            }
        };
        (lat.is_finite() && lon.is_finite()).then_some((lon, lat))
    }

    /// The terrain's horizontal box `[0, X, 0, Y]` (min x, max x, min y, max y).
    pub(crate) fn bbox(&self) -> [f64; 4] {
        let e = self.terrain.extent();
        [0.0, e.x, 0.0, e.y]
    }

    /// True when local `p` lies over the terrain's box (edges included).
    pub(crate) fn inside(&self, p: P2) -> bool {
        let b = self.bbox();
        (b[0]..=b[1]).contains(&p[0]) && (b[2]..=b[3]).contains(&p[1])
    }

    /// The terrain's extent for messages: the local box, and its lon/lat span when geo-referenced.
    pub(crate) fn extent_text(&self) -> String {
        let b = self.bbox();
        let local = format!("[0, {}] × [0, {}] m", b[1], b[3]);
        let corners = [[b[0], b[2]], [b[1], b[2]], [b[1], b[3]], [b[0], b[3]]];
        let geo: Option<Vec<(f64, f64)>> = corners.iter().map(|c| self.lonlat_of(*c)).collect();
        let Some(geo) = geo else {
            return local;
        };
        let span = |f: fn(&(f64, f64)) -> f64| {
            let lo = geo.iter().map(f).fold(f64::INFINITY, f64::min);
            let hi = geo.iter().map(f).fold(f64::NEG_INFINITY, f64::max);
            format!("{lo:.5} to {hi:.5}")
        };
        format!("{local}, lon {}, lat {}", span(|g| g.0), span(|g| g.1))
    }

    /// WGS 84 `(lon, lat)` as local `[x, y]`, or None with the problem recorded: a bad number at
    /// `{ptr}/{keys[0]}` or `{ptr}/{keys[1]}` (`lon`, `lat` in an object; `0`, `1` in a GeoJSON
    /// position).
    pub(crate) fn geo_to_local(
        &self,
        ptr: &str,
        keys: [&str; 2],
        (lon, lat): (f64, f64),
        errs: &mut Errors,
    ) -> Option<P2> {
        if !self.is_geo() {
            errs.push(ptr, format!("a lon/lat point {NEEDS_GEO}"));
            return None;
        }
        let lon_ok = errs.finite_in(&format!("{ptr}/{}", keys[0]), lon, -180.0, 180.0, "lon");
        let lat_ok = errs.finite_in(&format!("{ptr}/{}", keys[1]), lat, -89.0, 89.0, "lat");
        if !(lon_ok && lat_ok) {
            return None;
        }
        let p = self.local_of(lon, lat);
        if p.is_none() {
            errs.push(
                ptr,
                format!("lon {lon}, lat {lat} cannot be placed in the terrain's frame"),
            );
        }
        p
    }

    /// The local `[x, y, z]` of the geo mission point `g` (called `what` in messages), checked
    /// against the terrain's box and its nodata; None with the problems recorded in lon/lat at the
    /// object's members.
    pub(crate) fn geo_point(
        &self,
        ptr: &str,
        what: &str,
        g: &GeoPoint,
        errs: &mut Errors,
    ) -> Option<[f64; 3]> {
        let p = self.geo_to_local(ptr, ["lon", "lat"], (g.lon, g.lat), errs)?;
        let said = format!("{what} (lon {}, lat {})", g.lon, g.lat);
        let [x, y] = self.on_terrain(ptr, &said, p, errs)?;
        let z = self.height(ptr, &said, g, p, errs)?;
        Some([x, y, z])
    }

    /// `p` when it lies over the terrain's box and not over nodata; None with the problem recorded.
    fn on_terrain(&self, ptr: &str, said: &str, p: P2, errs: &mut Errors) -> Option<P2> {
        let b = self.bbox();
        let mut inside = true;
        for (v, lim, key, axis) in [(p[0], b[1], "lon", "x"), (p[1], b[3], "lat", "y")] {
            if !(0.0..=lim).contains(&v) {
                inside = false;
                errs.push(
                    format!("{ptr}/{key}"),
                    format!(
                        "{said} is outside the terrain, which spans {} (local {axis} = {v:.1} m, outside [0, {lim}])",
                        self.extent_text()
                    ),
                );
            }
        }
        if inside && self.terrain.nodata_along(p, p).is_some() {
            errs.push(ptr, format!("{said} is over nodata: the DEM has no ground there (local {:.1}, {:.1} m), so it is not flyable and has no height above ground", p[0], p[1]));
            return None;
        }
        inside.then_some(p)
    }

    /// The local z of `g`'s height over `p`, inside the box; None with the problem recorded at
    /// `alt_m` or `agl_m`.
    fn height(&self, ptr: &str, said: &str, g: &GeoPoint, p: P2, errs: &mut Errors) -> Option<f64> {
        let (key, h) = match (g.alt_m, g.agl_m) {
            (Some(h), None) => ("alt_m", h),
            (None, Some(h)) => ("agl_m", h),
            _ => {
                errs.push(ptr, "give exactly one of alt_m (height in the DEM's vertical datum, or above mean sea level with mission.origin) and agl_m (height above the ground)");
                return None;
            }
        };
        if !errs.finite_in(&format!("{ptr}/{key}"), h, -1e4, 1e5, key) {
            return None;
        }
        let z = match (key, self.frame) {
            ("agl_m", _) => self.terrain.height(p[0], p[1]) + h,
            (_, Some(Frame::Origin(o))) => h - o.alt_m,
            _ => h,
        };
        let top = self.terrain.extent().z;
        if !(0.0..=top).contains(&z) {
            errs.push(
                format!("{ptr}/{key}"),
                format!(
                    "{said}: {key} = {h} puts it at z = {z:.2} m, outside the box [0, {top}] (terrain.max_altitude_m sets the ceiling)"
                ),
            );
            return None;
        }
        Some(z)
    }
}
