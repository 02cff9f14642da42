//! The request's `airspace`: no-fly zones as cylinders and polygons (local or geo points), a common
//! buffer, and GeoJSON input, parsed into [`uavplan_core::airspace::Airspace`]. Every rejection names its
//! field: `#/airspace/no_fly/2/vertices`, `#/airspace/geojson/features/0/properties/radius_m`, …

mod geojson;
#[cfg(test)]
mod tests;

use super::checks::Errors;
use super::misread::{refuse_lonlat, zones_outside};
use super::place::Place;
use serde::{Deserialize, Serialize};
use uavplan_core::airspace::{Airspace, Shape, Zone, P2};
use uavplan_core::crossings::Candidates;
use utoipa::ToSchema;

/// Most zones in one request (no_fly and GeoJSON features together).
pub const MAX_ZONES: usize = 500;
/// Most vertices of one polygon.
pub const MAX_VERTICES: usize = 2000;
/// Most polygon vertices in one request, all zones together: bounds the work of the `.plan` fence,
/// whose outline of a polygon costs up to its vertex count squared where the buffer is wider than
/// many of its notches at once (docs/benchmarks.md, "Fence offset scaling").
pub const MAX_TOTAL_VERTICES: usize = 20_000;
/// Largest |coordinate| of a local zone point and largest buffer (m).
const FAR_M: f64 = 1e7;

/// No-fly zones (`airspace`).
#[derive(Clone, Debug, Default, Deserialize, Serialize, ToSchema)]
#[serde(deny_unknown_fields)]
pub struct AirspaceDto {
    /// The zones: cylinders and polygons.
    #[serde(default)]
    pub no_fly: Vec<ZoneDto>,
    /// Horizontal widening of every zone (m, ≥ 0; default 0).
    #[serde(default)]
    pub buffer_m: Option<f64>,
    /// More zones as a GeoJSON FeatureCollection (WGS 84 lon/lat; needs a geo-referenced terrain
    /// or `mission.origin`):
    /// `Polygon` / `MultiPolygon` features (outer rings; holes are filled, which is conservative) and
    /// `Point` features with a `radius_m` property; optional properties `floor_m`, `ceiling_m`, `name`.
    #[serde(default)]
    #[schema(value_type = Option<Object>)]
    pub geojson: Option<serde_json::Value>,
}

/// Zone shape.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Deserialize, Serialize, ToSchema)]
#[serde(rename_all = "snake_case")]
pub enum ZoneKind {
    /// A vertical cylinder: `center` and `radius_m`.
    Cylinder,
    /// A vertical prism over a simple polygon: `vertices`.
    Polygon,
}

/// One no-fly zone: `{"kind": "cylinder", "center", "radius_m"}` or `{"kind": "polygon",
/// "vertices"}`, with an optional height band and name. A point violates it when it lies strictly
/// inside the shape (widened by `buffer_m`) and within `[floor_m, ceiling_m]`.
#[derive(Clone, Debug, Deserialize, Serialize, ToSchema)]
#[serde(deny_unknown_fields)]
pub struct ZoneDto {
    /// `cylinder` or `polygon`.
    pub kind: ZoneKind,
    /// Free-form name, echoed in violations and exports.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub name: Option<String>,
    /// Cylinder centre: `[x, y]` (m, local frame) or `{"lon", "lat"}`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub center: Option<PlanePoint>,
    /// Cylinder radius (m, > 0).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub radius_m: Option<f64>,
    /// Polygon vertices (at least 3, not self-intersecting; the closing edge is implied), each
    /// `[x, y]` or `{"lon", "lat"}`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub vertices: Option<Vec<PlanePoint>>,
    /// Lowest height of the zone (m, the terrain's vertical frame, like z); absent: from the ground.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub floor_m: Option<f64>,
    /// Highest height of the zone (m); absent: unlimited.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub ceiling_m: Option<f64>,
}

/// A horizontal point: local `[x, y]` (m) or WGS 84 `{"lon", "lat"}` over a geo-referenced terrain
/// or with `mission.origin`.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, ToSchema)]
#[serde(untagged)]
pub enum PlanePoint {
    /// `[x, y]` in the local frame (m).
    #[schema(value_type = Vec<f64>)]
    Local([f64; 2]),
    /// `{"lon", "lat"}` (°, WGS 84).
    Geo(LonLat),
}

/// A WGS 84 horizontal position.
#[derive(Clone, Copy, Debug, PartialEq, Deserialize, Serialize, ToSchema)]
#[serde(deny_unknown_fields)]
pub struct LonLat {
    /// Longitude (°).
    pub lon: f64,
    /// Latitude (°).
    pub lat: f64,
}

/// By hand, like [`super::MissionPoint`], so that errors keep their position.
impl<'de> Deserialize<'de> for PlanePoint {
    fn deserialize<D: serde::Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        struct V;
        impl<'de> serde::de::Visitor<'de> for V {
            type Value = PlanePoint;
            fn expecting(&self, f: &mut std::fmt::Formatter) -> std::fmt::Result {
                f.write_str("[x, y] or {\"lon\", \"lat\"}")
            }
            fn visit_seq<A: serde::de::SeqAccess<'de>>(self, s: A) -> Result<PlanePoint, A::Error> {
                <[f64; 2]>::deserialize(serde::de::value::SeqAccessDeserializer::new(s))
                    .map(PlanePoint::Local)
            }
            fn visit_map<A: serde::de::MapAccess<'de>>(self, m: A) -> Result<PlanePoint, A::Error> {
                LonLat::deserialize(serde::de::value::MapAccessDeserializer::new(m))
                    .map(PlanePoint::Geo)
            }
        }
        d.deserialize_any(V)
    }
}

impl PlanePoint {
    fn local(&self, ptr: &str, place: &Place, errs: &mut Errors) -> Option<P2> {
        match *self {
            PlanePoint::Local(p) => {
                let ok = (0..2).all(|k| {
                    errs.finite_in(&format!("{ptr}/{k}"), p[k], -FAR_M, FAR_M, "coordinate")
                });
                ok.then_some(p)
            }
            PlanePoint::Geo(g) => place.geo_to_local(ptr, ["lon", "lat"], (g.lon, g.lat), errs),
        }
    }
}

/// A parsed zone and the pointer of its request entry (for messages).
pub(crate) struct Parsed {
    pub(crate) airspace: Airspace,
    pub(crate) pointers: Vec<String>,
}

impl AirspaceDto {
    /// Whether it names no zone at all.
    pub fn is_empty(&self) -> bool {
        self.no_fly.is_empty() && self.geojson.is_none()
    }

    /// The validated zones on `place`, or None with the problems in `errs`.
    pub(crate) fn parse(&self, place: &Place, errs: &mut Errors) -> Option<Parsed> {
        let before = errs.len();
        let buffer = self.buffer_m.unwrap_or(0.0);
        errs.finite_in("#/airspace/buffer_m", buffer, 0.0, FAR_M, "buffer_m");
        let mut out = Parsed {
            airspace: Airspace::default(),
            pointers: Vec::new(),
        };
        for (i, z) in self.no_fly.iter().enumerate() {
            let ptr = format!("#/airspace/no_fly/{i}");
            let shape = match z.kind {
                ZoneKind::Cylinder => cylinder((&ptr, i), z, place, errs),
                ZoneKind::Polygon => polygon((&ptr, i), z, place, errs),
            };
            let band = band(&ptr, z.floor_m, z.ceiling_m, errs);
            if let (Some(shape), Some((floor, ceiling))) = (shape, band) {
                out.push(ptr, z.name.clone(), shape, buffer, floor, ceiling);
            }
        }
        if let Some(g) = &self.geojson {
            geojson::parse(g, place, buffer, &mut out, errs);
        }
        zones_outside(place, &out, errs);
        if out.airspace.zones.len() > MAX_ZONES {
            errs.limit(
                "#/airspace/no_fly",
                format!(
                    "{} zones exceed the limit of {MAX_ZONES} (no_fly and GeoJSON features together)",
                    out.airspace.zones.len()
                ),
            );
        }
        let vertices: usize = out
            .airspace
            .zones
            .iter()
            .map(|z| match &z.shape {
                Shape::Polygon { vertices } => vertices.len(),
                Shape::Disc { .. } => 0,
            })
            .sum();
        if vertices > MAX_TOTAL_VERTICES {
            errs.limit(
                "#/airspace/no_fly",
                format!(
                    "{vertices} polygon vertices exceed the limit of {MAX_TOTAL_VERTICES} per request (no_fly and GeoJSON polygons together)"
                ),
            );
        }
        (errs.len() == before).then_some(out)
    }
}

impl Parsed {
    fn push(
        &mut self,
        ptr: String,
        name: Option<String>,
        shape: Shape,
        buffer: f64,
        floor: f64,
        ceiling: f64,
    ) {
        self.pointers.push(ptr);
        self.airspace.zones.push(Zone {
            name,
            shape,
            buffer,
            floor,
            ceiling,
        });
    }

    /// Records an error for each of the named mission points (pointer, label for messages, local
    /// point) that lies inside a zone.
    pub(crate) fn check_points(&self, points: &[(String, String, [f64; 3])], errs: &mut Errors) {
        for (ptr, label, p) in points {
            if let Some(k) = self.airspace.zone_containing(*p) {
                let z = &self.airspace.zones[k];
                let what = ptr.trim_start_matches("#/mission/").replace('/', " ");
                errs.push(
                    ptr.clone(),
                    format!(
                        "{what} {label} is inside {} ({}): plan from and to points outside every zone",
                        z.label(k),
                        self.pointers[k]
                    ),
                );
            }
        }
    }
}

/// What the client gives instead of bare points that look like lon/lat.
const LONLAT_FORM: &str = " points, or airspace.geojson";

/// `no-fly zone 2 "barn"`, as [`Zone::label`] says it.
fn label(i: usize, z: &ZoneDto) -> String {
    match &z.name {
        Some(n) => format!("no-fly zone {i} \"{n}\""),
        None => format!("no-fly zone {i}"),
    }
}

fn cylinder(
    (ptr, i): (&str, usize),
    z: &ZoneDto,
    place: &Place,
    errs: &mut Errors,
) -> Option<Shape> {
    let cptr = format!("{ptr}/center");
    let what = label(i, z);
    let center = match &z.center {
        Some(PlanePoint::Local(c))
            if refuse_lonlat(place, (&cptr, &what), &[*c], LONLAT_FORM, errs) =>
        {
            None
        }
        Some(c) => c.local(&cptr, place, errs),
        None => required(errs, ptr, "center", "cylinder"),
    };
    let radius = match z.radius_m {
        Some(r) if r.is_finite() && r > 0.0 && r <= FAR_M => Some(r),
        Some(r) => {
            errs.push(
                format!("{ptr}/radius_m"),
                format!("radius_m = {r} must be greater than 0 and at most {FAR_M}"),
            );
            None
        }
        None => required(errs, ptr, "radius_m", "cylinder"),
    };
    if z.vertices.is_some() {
        errs.push(
            format!("{ptr}/vertices"),
            "a cylinder has center and radius_m, not vertices",
        );
    }
    Some(Shape::Disc {
        center: center?,
        radius: radius?,
    })
}

fn polygon(
    (ptr, i): (&str, usize),
    z: &ZoneDto,
    place: &Place,
    errs: &mut Errors,
) -> Option<Shape> {
    if z.center.is_some() || z.radius_m.is_some() {
        errs.push(
            ptr.to_string(),
            "a polygon has vertices, not center or radius_m",
        );
    }
    let Some(vs) = &z.vertices else {
        return required(errs, ptr, "vertices", "polygon");
    };
    let vptr = format!("{ptr}/vertices");
    let bare: Option<Vec<P2>> = vs
        .iter()
        .map(|v| match v {
            PlanePoint::Local(p) => Some(*p),
            PlanePoint::Geo(_) => None,
        })
        .collect();
    if let Some(b) = bare {
        if refuse_lonlat(place, (&vptr, &label(i, z)), &b, LONLAT_FORM, errs) {
            return None;
        }
    }
    let pts: Option<Vec<P2>> = vs
        .iter()
        .enumerate()
        .map(|(i, v)| v.local(&format!("{vptr}/{i}"), place, errs))
        .collect::<Vec<_>>()
        .into_iter()
        .collect();
    let vertices = pts?;
    check_ring(&vptr, &vertices, errs).then_some(Shape::Polygon { vertices })
}

fn required<T>(errs: &mut Errors, ptr: &str, field: &str, kind: &str) -> Option<T> {
    errs.push(
        format!("{ptr}/{field}"),
        format!("{field} is required for kind \"{kind}\""),
    );
    None
}

/// `(floor, ceiling)` with ±∞ for absent bounds, or None with the problem recorded.
pub(crate) fn band(
    ptr: &str,
    floor: Option<f64>,
    ceiling: Option<f64>,
    errs: &mut Errors,
) -> Option<(f64, f64)> {
    let n = errs.len();
    for (name, v) in [("floor_m", floor), ("ceiling_m", ceiling)] {
        if let Some(v) = v {
            errs.finite_in(&format!("{ptr}/{name}"), v, -FAR_M, FAR_M, name);
        }
    }
    let (f, c) = (
        floor.unwrap_or(f64::NEG_INFINITY),
        ceiling.unwrap_or(f64::INFINITY),
    );
    if errs.len() == n && f >= c {
        errs.push(
            format!("{ptr}/floor_m"),
            format!("floor_m = {f} must be below ceiling_m = {c}"),
        );
    }
    (errs.len() == n).then_some((f, c))
}

/// Checks that `v` is a simple polygon: 3 to [`MAX_VERTICES`] vertices, no repeated consecutive
/// vertex, no two edges touching except neighbours at their shared vertex, non-zero area.
pub(crate) fn check_ring(ptr: &str, v: &[P2], errs: &mut Errors) -> bool {
    if v.len() < 3 {
        errs.push(
            ptr,
            format!("a polygon needs at least 3 vertices, got {}", v.len()),
        );
        return false;
    }
    if v.len() > MAX_VERTICES {
        errs.limit(
            ptr,
            format!(
                "{} vertices exceed the limit of {MAX_VERTICES} per polygon",
                v.len()
            ),
        );
        return false;
    }
    match self_intersection(v) {
        Some((i, j)) => {
            errs.push(
                ptr,
                format!(
                    "the polygon intersects itself: edge {i} ({i}→{}) touches edge {j} ({j}→{}) away from a shared vertex",
                    (i + 1) % v.len(),
                    (j + 1) % v.len()
                ),
            );
            false
        }
        None => true,
    }
}

fn orient(a: P2, b: P2, c: P2) -> f64 {
    (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0])
}

fn on_segment(a: P2, b: P2, p: P2) -> bool {
    p[0] >= a[0].min(b[0])
        && p[0] <= a[0].max(b[0])
        && p[1] >= a[1].min(b[1])
        && p[1] <= a[1].max(b[1])
}

/// True when the closed segments `a–b` and `c–d` share a point.
fn segments_touch(a: P2, b: P2, c: P2, d: P2) -> bool {
    let (d1, d2) = (orient(c, d, a), orient(c, d, b));
    let (d3, d4) = (orient(a, b, c), orient(a, b, d));
    if ((d1 > 0.0 && d2 < 0.0) || (d1 < 0.0 && d2 > 0.0))
        && ((d3 > 0.0 && d4 < 0.0) || (d3 < 0.0 && d4 > 0.0))
    {
        return true;
    }
    (d1 == 0.0 && on_segment(c, d, a))
        || (d2 == 0.0 && on_segment(c, d, b))
        || (d3 == 0.0 && on_segment(a, b, c))
        || (d4 == 0.0 && on_segment(a, b, d))
}

/// The first pair of edges `(i, j)` that makes the ring non-simple (a zero-length edge is its own
/// pair), in the order of a loop over `i` and then `j`. The pairs tested are those that share a
/// cell of a [`Grid`] (every pair for small rings): the same first pair in about linear time.
fn self_intersection(v: &[P2]) -> Option<(usize, usize)> {
    self_intersection_among(v, &Candidates::of_rings(&[v], v.len() * v.len()))
}

/// [`self_intersection`] testing the pairs `candidates` gives, in the same order.
fn self_intersection_among(v: &[P2], candidates: &Candidates) -> Option<(usize, usize)> {
    let n = v.len();
    let e = |i: usize| (v[i], v[(i + 1) % n]);
    let mut near = Vec::new();
    for i in 0..n {
        let (a, b) = e(i);
        if a == b {
            return Some((i, i));
        }
        // the next edge may only share b: it must not fold back over this one
        let (_, c) = e((i + 1) % n);
        if orient(a, b, c) == 0.0
            && (c[0] - b[0]) * (a[0] - b[0]) + (c[1] - b[1]) * (a[1] - b[1]) > 0.0
        {
            return Some((i, (i + 1) % n));
        }
        candidates.near(i, &mut near);
        for &j in near.iter().filter(|&&j| j >= i + 2) {
            if i == 0 && j == n - 1 {
                continue; // neighbours through the closing vertex
            }
            let (c, d) = e(j);
            if segments_touch(a, b, c, d) {
                return Some((i, j));
            }
        }
    }
    zero_area(v)
}

/// `Some((0, 0))` when the ring's signed area is exactly zero.
fn zero_area(v: &[P2]) -> Option<(usize, usize)> {
    let n = v.len();
    let area: f64 = (0..n)
        .map(|i| {
            let (a, b) = (v[i], v[(i + 1) % n]);
            a[0] * b[1] - a[1] * b[0]
        })
        .sum();
    (area == 0.0).then_some((0, 0))
}
