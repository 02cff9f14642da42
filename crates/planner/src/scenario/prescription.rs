//! `mission.coverage.prescription`: a GeoJSON FeatureCollection of Polygon/MultiPolygon features,
//! each with a `rate_l_ha` property (the variable-rate maps farm software exports), read by hand
//! from the JSON value so that every problem names its position, e.g.
//! `#/mission/coverage/prescription/features/2/properties/rate_l_ha`.
//!
//! Positions are `[lon, lat]` (WGS 84) over a geo-referenced terrain or with `mission.origin`, else
//! local `[x, y]` metres. A closing repeat of a ring's first position is dropped; every ring must
//! be simple; a feature wholly outside the terrain is refused (usually swapped lon and lat), and
//! two features may share edges but not overlap.

use super::airspace::check_ring;
use super::checks::Errors;
use super::misread::outside_text;
use super::place::Place;
use serde_json::Value;
use uavplan_core::airspace::reach::polygon_box_gap;
use uavplan_core::coverage::prescription::{overlap_m2, Polygon, RateZone};
use uavplan_core::coverage::P2;

/// Largest rate of a feature or of `default_rate_l_ha` (L/ha), as for `rate_l_ha`.
pub const MAX_RATE_L_HA: f64 = super::spraying::RATE_L_HA.1;
/// Two features overlap when they share more than this fraction of the smaller one's area
/// (shared edges, and the rounding along them, are allowed).
pub const OVERLAP_FRACTION: f64 = 1e-4;
/// Most features of a prescription.
pub const MAX_FEATURES: usize = 500;

const ROOT: &str = "#/mission/coverage/prescription";

/// The zones of the prescription `g`, in feature order; None with the problems recorded.
pub(crate) fn parse(g: &Value, place: &Place, errs: &mut Errors) -> Option<Vec<RateZone>> {
    if g.get("type").and_then(Value::as_str) != Some("FeatureCollection") {
        errs.push(format!("{ROOT}/type"), "must be \"FeatureCollection\"");
        return None;
    }
    let Some(features) = g.get("features").and_then(Value::as_array) else {
        errs.push(
            format!("{ROOT}/features"),
            "must be an array of Feature objects",
        );
        return None;
    };
    if features.is_empty() || features.len() > MAX_FEATURES {
        errs.push(
            format!("{ROOT}/features"),
            format!(
                "a prescription needs 1 to {MAX_FEATURES} features, got {}",
                features.len()
            ),
        );
        return None;
    }
    let n = errs.len();
    let zones: Vec<Option<RateZone>> = (features.iter().enumerate())
        .map(|(i, f)| feature(&format!("{ROOT}/features/{i}"), f, place, errs))
        .collect();
    let zones: Vec<RateZone> = zones.into_iter().collect::<Option<_>>()?;
    check_overlaps(&zones, errs);
    (errs.len() == n).then_some(zones)
}

/// The `rate_l_ha` of the feature at `ptr`: a finite number in [0, 1000].
fn rate(ptr: &str, f: &Value, errs: &mut Errors) -> Option<f64> {
    let at = format!("{ptr}/properties/rate_l_ha");
    match f.get("properties").and_then(|p| p.get("rate_l_ha")) {
        None | Some(Value::Null) => {
            errs.push(at, "every feature needs a rate_l_ha property (L/ha)");
            None
        }
        Some(v) => {
            match v.as_f64() {
                Some(r) if r.is_finite() && (0.0..=MAX_RATE_L_HA).contains(&r) => Some(r),
                _ => {
                    errs.push(
                    at,
                    format!("rate_l_ha = {v} must be a finite number in [0, {MAX_RATE_L_HA}] (L/ha)"),
                );
                    None
                }
            }
        }
    }
}

fn feature(ptr: &str, f: &Value, place: &Place, errs: &mut Errors) -> Option<RateZone> {
    let rate = rate(ptr, f, errs);
    let gptr = format!("{ptr}/geometry");
    let geom = f.get("geometry");
    let kind = geom.and_then(|g| g.get("type")).and_then(Value::as_str);
    let coords = geom.and_then(|g| g.get("coordinates"));
    let cptr = format!("{gptr}/coordinates");
    let polys: Vec<Option<Polygon>> = match (kind, coords) {
        (Some("Polygon"), Some(c)) => vec![polygon(&cptr, c, place, errs)],
        (Some("MultiPolygon"), Some(Value::Array(ps))) if !ps.is_empty() => (ps.iter())
            .enumerate()
            .map(|(k, c)| polygon(&format!("{cptr}/{k}"), c, place, errs))
            .collect(),
        _ => {
            errs.push(
                gptr,
                "a prescription feature's geometry must be a Polygon or MultiPolygon with its coordinates",
            );
            return None;
        }
    };
    let polygons: Vec<Polygon> = polys.into_iter().collect::<Option<_>>()?;
    let outer: Vec<P2> = polygons.iter().flat_map(|p| p[0].iter().copied()).collect();
    if polygon_box_gap(&outer, place.bbox()) > 0.0 {
        errs.push(
            gptr,
            outside_text(
                place,
                &format!("prescription feature {}", feature_index(ptr)),
                &outer,
            ),
        );
        return None;
    }
    Some(RateZone {
        polygons,
        rate_l_ha: rate?,
    })
}

fn feature_index(ptr: &str) -> &str {
    ptr.rsplit('/').next().unwrap_or(ptr)
}

/// One position: `[lon, lat]` over a geo-referenced place, else `[x, y]` (m); a third number (an
/// altitude) is ignored.
fn position(ptr: &str, v: &Value, place: &Place, errs: &mut Errors) -> Option<P2> {
    let a = v.as_array().filter(|a| (2..=3).contains(&a.len()));
    let xy = a.map(|a| (a[0].as_f64(), a[1].as_f64()));
    match xy {
        Some((Some(x), Some(y))) if place.is_geo() => {
            place.geo_to_local(ptr, ["0", "1"], (x, y), errs)
        }
        Some((Some(x), Some(y))) if x.is_finite() && y.is_finite() => Some([x, y]),
        _ => {
            let form = match place.is_geo() {
                true => "[lon, lat] (degrees, WGS 84)",
                false => "[x, y] (local metres: the terrain is not geo-referenced)",
            };
            errs.push(ptr, format!("a position is {form}"));
            None
        }
    }
}

/// A Polygon's rings (outer first), each simple.
fn polygon(ptr: &str, c: &Value, place: &Place, errs: &mut Errors) -> Option<Polygon> {
    let rings = c.as_array().filter(|r| !r.is_empty());
    let Some(rings) = rings else {
        errs.push(
            ptr,
            "a Polygon's coordinates are [[[x, y], …], …] (an outer ring first, then holes)",
        );
        return None;
    };
    let mut out = Vec::with_capacity(rings.len());
    for (k, r) in rings.iter().enumerate() {
        let rptr = format!("{ptr}/{k}");
        let Some(r) = r.as_array() else {
            errs.push(rptr, "a ring is an array of positions");
            return None;
        };
        let pts: Vec<Option<P2>> = (r.iter().enumerate())
            .map(|(i, v)| position(&format!("{rptr}/{i}"), v, place, errs))
            .collect();
        let mut v: Vec<P2> = pts.into_iter().collect::<Option<_>>()?;
        if v.len() > 1 && v.first() == v.last() {
            v.pop();
        }
        if !check_ring(&rptr, &v, errs) {
            return None;
        }
        out.push(v);
    }
    Some(out)
}

/// Refuses every pair of features that overlap (naming both indices at the later one).
fn check_overlaps(zones: &[RateZone], errs: &mut Errors) {
    let areas: Vec<f64> = zones.iter().map(|z| overlap_m2(z, z)).collect();
    let boxes: Vec<[f64; 4]> = zones.iter().map(bbox).collect();
    let apart = |a: [f64; 4], b: [f64; 4]| a[1] < b[0] || b[1] < a[0] || a[3] < b[2] || b[3] < a[2];
    for j in 0..zones.len() {
        for i in (0..j).filter(|&i| !apart(boxes[i], boxes[j])) {
            let o = overlap_m2(&zones[i], &zones[j]);
            if o > OVERLAP_FRACTION * areas[i].min(areas[j]) {
                errs.push(
                    format!("{ROOT}/features/{j}"),
                    format!("prescription features {i} and {j} overlap by {o:.2} m²: each point of the field may have one rate (features may share edges)"),
                );
            }
        }
    }
}

/// `[x_min, x_max, y_min, y_max]` of a zone.
fn bbox(z: &RateZone) -> [f64; 4] {
    let pts = z.polygons.iter().flat_map(|p| p[0].iter());
    pts.fold(
        [
            f64::INFINITY,
            f64::NEG_INFINITY,
            f64::INFINITY,
            f64::NEG_INFINITY,
        ],
        |b, p| {
            [
                b[0].min(p[0]),
                b[1].max(p[0]),
                b[2].min(p[1]),
                b[3].max(p[1]),
            ]
        },
    )
}
