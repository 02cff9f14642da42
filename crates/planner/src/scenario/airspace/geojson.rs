//! `airspace.geojson`: a FeatureCollection (RFC 7946, lon/lat on WGS 84) read by hand from the JSON
//! value so that every problem names its position, e.g.
//! `#/airspace/geojson/features/2/geometry/coordinates/0/5`.
//!
//! - `Polygon`: its outer ring is one zone (the closing repeat of the first position is dropped;
//!   holes are filled, which only forbids more).
//! - `MultiPolygon`: one zone per polygon, all with the feature's properties.
//! - `Point` with a `radius_m` property: a cylinder.
//!
//! Properties `floor_m`, `ceiling_m` (numbers) and `name` (string) are optional.

use super::{band, check_ring, Parsed};
use crate::scenario::checks::Errors;
use crate::scenario::place::Place;
use serde_json::Value;
use uavplan_core::airspace::{Shape, P2};

const ROOT: &str = "#/airspace/geojson";

/// Appends the collection's zones to `out`.
pub(super) fn parse(g: &Value, place: &Place, buffer: f64, out: &mut Parsed, errs: &mut Errors) {
    if !place.is_geo() {
        errs.push(ROOT, "GeoJSON zones are lon/lat and need a geo-referenced terrain (terrain.kind = \"stored\" with a CRS, or mission.origin); give no_fly zones in local coordinates instead");
        return;
    }
    if g.get("type").and_then(Value::as_str) != Some("FeatureCollection") {
        errs.push(format!("{ROOT}/type"), "must be \"FeatureCollection\"");
        return;
    }
    let Some(features) = g.get("features").and_then(Value::as_array) else {
        errs.push(
            format!("{ROOT}/features"),
            "must be an array of Feature objects",
        );
        return;
    };
    for (i, f) in features.iter().enumerate() {
        feature(&format!("{ROOT}/features/{i}"), f, place, buffer, out, errs);
    }
}

fn feature(ptr: &str, f: &Value, place: &Place, buffer: f64, out: &mut Parsed, errs: &mut Errors) {
    let props = f.get("properties").filter(|p| !p.is_null());
    let number = |key: &str, errs: &mut Errors| match props.and_then(|p| p.get(key)) {
        None | Some(Value::Null) => None,
        Some(v) => v.as_f64().or_else(|| {
            errs.push(
                format!("{ptr}/properties/{key}"),
                format!("{key} must be a number"),
            );
            Some(f64::NAN)
        }),
    };
    let name = props
        .and_then(|p| p.get("name"))
        .and_then(Value::as_str)
        .map(str::to_string);
    let real = |v: Option<f64>| v.filter(|v| !v.is_nan()); // a non-number is already reported
    let (floor, ceiling) = (
        real(number("floor_m", errs)),
        real(number("ceiling_m", errs)),
    );
    let radius = number("radius_m", errs);
    let Some((floor, ceiling)) = band(&format!("{ptr}/properties"), floor, ceiling, errs) else {
        return;
    };
    let gptr = format!("{ptr}/geometry");
    let geom = f.get("geometry");
    let kind = geom.and_then(|g| g.get("type")).and_then(Value::as_str);
    let coords = geom.and_then(|g| g.get("coordinates"));
    let cptr = format!("{gptr}/coordinates");
    let shapes: Vec<Option<Shape>> = match (kind, coords) {
        (Some("Polygon"), Some(c)) => vec![ring(&cptr, c, place, errs)],
        (Some("MultiPolygon"), Some(Value::Array(ps))) => ps
            .iter()
            .enumerate()
            .map(|(k, c)| ring(&format!("{cptr}/{k}"), c, place, errs))
            .collect(),
        (Some("Point"), Some(c)) => vec![circle(ptr, &cptr, c, radius, place, errs)],
        _ => {
            errs.push(
                gptr,
                "geometry must be a Polygon, MultiPolygon or Point (with a radius_m property) with its coordinates",
            );
            return;
        }
    };
    for s in shapes.into_iter().flatten() {
        out.push(ptr.to_string(), name.clone(), s, buffer, floor, ceiling);
    }
}

/// One `[lon, lat]` (a third number, an altitude, is ignored).
fn position(ptr: &str, v: &Value, place: &Place, errs: &mut Errors) -> Option<P2> {
    let a = v.as_array().filter(|a| (2..=3).contains(&a.len()));
    match a.map(|a| (a[0].as_f64(), a[1].as_f64())) {
        Some((Some(lon), Some(lat))) => place.geo_to_local(ptr, ["0", "1"], (lon, lat), errs),
        _ => {
            errs.push(ptr, "a position is [lon, lat] (degrees, WGS 84)");
            None
        }
    }
}

/// The outer ring of a Polygon's coordinates.
fn ring(ptr: &str, c: &Value, place: &Place, errs: &mut Errors) -> Option<Shape> {
    let Some(outer) = c.get(0).and_then(Value::as_array) else {
        errs.push(
            ptr,
            "a Polygon's coordinates are [[[lon, lat], …], …] (an outer ring first)",
        );
        return None;
    };
    let rptr = format!("{ptr}/0");
    let pts: Vec<Option<P2>> = outer
        .iter()
        .enumerate()
        .map(|(i, v)| position(&format!("{rptr}/{i}"), v, place, errs))
        .collect();
    let mut vertices: Vec<P2> = pts.into_iter().collect::<Option<_>>()?;
    if vertices.len() > 1 && vertices.first() == vertices.last() {
        vertices.pop();
    }
    check_ring(&rptr, &vertices, errs).then_some(Shape::Polygon { vertices })
}

fn circle(
    ptr: &str,
    cptr: &str,
    c: &Value,
    radius: Option<f64>,
    place: &Place,
    errs: &mut Errors,
) -> Option<Shape> {
    let center = position(cptr, c, place, errs);
    let radius = match radius {
        Some(r) if r.is_finite() && r > 0.0 => Some(r),
        Some(r) if r.is_nan() => None, // already reported as not a number
        Some(r) => {
            errs.push(
                format!("{ptr}/properties/radius_m"),
                format!("radius_m = {r} must be greater than 0"),
            );
            None
        }
        None => {
            errs.push(
                format!("{ptr}/properties/radius_m"),
                "a Point zone needs a radius_m property (m)",
            );
            None
        }
    };
    Some(Shape::Disc {
        center: center?,
        radius: radius?,
    })
}
