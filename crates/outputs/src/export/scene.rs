//! What GeoJSON and KML show beside the path: the no-fly zones, the via points, a coverage
//! mission's field and its segments (the spray lines marked).
//!
//! - GeoJSON: a plan with any of them is a `FeatureCollection` whose first feature is the path (the
//!   `Feature` a plain plan exports, unchanged), then one feature per zone (`Polygon`, the widened
//!   shape of [`super::zones::outline`], a cylinder with [`super::zones::DISC_VERTICES`] vertices;
//!   properties `name`, `floor_m`, `ceiling_m` — null when absent —, `buffer_m`, `zone_kind`), per
//!   via point (`Point`), per segment (`LineString`, property `kind`: transit, approach, spray or
//!   turn; a spraying job's spray segments also `rate_l_ha`, `speed_mps` and `sortie`, the 1-based
//!   sortie that flies it) and the field (`Polygon`, exclusions as holes). Each feature's `feature`
//!   property says which it is.
//! - KML: the path, then folders: "No-fly zones" (extruded polygons, `altitudeMode absolute`, the
//!   top at `ceiling_m` or, without one, at the terrain box's top; a zone with `floor_m` also gets
//!   its floor as a second polygon), "Via points" (placemarks), "Spray lines" (one styled
//!   LineString per spray segment; a spraying job's with `ExtendedData` `rate_l_ha`, `speed_mps`
//!   and `sortie`) and "Field" (clamped to the ground).

use super::zones::outline;
use super::{geodetic, geojson};
use serde_json::{json, Value};
use std::fmt::Write as _;
use uavplan_core::airspace::{Airspace, Shape, P2};
use uavplan_core::coverage::Region;
use uavplan_core::geo::Georef;
use uavplan_core::geom::P3;
use uavplan_planner::plan::coverage::{Segment, SegmentKind};
use uavplan_planner::plan::PlanResult;

/// What is drawn beside a path.
#[derive(Clone, Copy)]
pub struct Scene<'a> {
    /// The no-fly zones.
    pub airspace: &'a Airspace,
    /// The via points, in order.
    pub via: &'a [P3],
    /// The segments, as indices into the exported waypoints.
    pub segments: &'a [Segment],
    /// The 1-based sortie of each segment (parallel to `segments`; empty without sorties).
    pub sortie_of: &'a [usize],
    /// A coverage mission's field.
    pub field: Option<&'a Region>,
    /// The top of the terrain box (local z): where a zone without a ceiling is drawn up to.
    pub top: f64,
    /// Why the path is not verified, when it is not: KML names the document and the path
    /// "NOT VERIFIED" and gives this as their description.
    pub unverified: Option<&'a str>,
}

impl Scene<'_> {
    /// True when there is nothing beside the path.
    pub fn is_empty(&self) -> bool {
        self.airspace.is_empty()
            && self.via.is_empty()
            && self.segments.is_empty()
            && self.field.is_none()
    }
}

fn finite(v: f64) -> Value {
    if v.is_finite() {
        json!(v)
    } else {
        Value::Null
    }
}

/// A closed ring of `[lon, lat]` (or local `[x, y]` without a geo-reference).
fn ring(o: Option<&dyn Georef>, r: &[P2]) -> Vec<Value> {
    let mut out: Vec<Value> = (r.iter())
        .map(|p| match o {
            Some(o) => {
                let (lat, lon, _) = o.to_wgs84([p[0], p[1], 0.0]);
                json!([lon, lat])
            }
            None => json!(p),
        })
        .collect();
    if let Some(first) = out.first().cloned() {
        out.push(first);
    }
    out
}

fn point(o: Option<&dyn Georef>, p: P3) -> Value {
    match o {
        Some(o) => {
            let (lat, lon, alt) = o.to_wgs84(p);
            json!([lon, lat, alt])
        }
        None => json!(p),
    }
}

fn feature(geometry: Value, properties: Value) -> Value {
    json!({"type": "Feature", "geometry": geometry, "properties": properties})
}

fn kind_name(k: SegmentKind) -> Value {
    serde_json::to_value(k).unwrap_or(Value::Null)
}

/// The 1-based sortie flying each of `r`'s segments (empty when `r` has no sorties).
pub fn sortie_numbers(r: &PlanResult) -> Vec<usize> {
    let Some(s) = &r.sorties else {
        return Vec::new();
    };
    (r.segments.iter().flatten())
        .map(|g| 1 + (s.list.iter()).take_while(|q| g.to > q.to).count())
        .collect()
}

/// A spraying job's numbers of segment `k` (rate, speed, sortie), None for other segments.
fn spray_numbers(scene: &Scene, k: usize) -> Option<(f64, Option<f64>, Option<usize>)> {
    let s = scene.segments[k];
    let rate = s.rate_l_ha.filter(|_| s.kind == SegmentKind::Spray)?;
    Some((rate, s.speed_mps, scene.sortie_of.get(k).copied()))
}

/// The path's GeoJSON `Feature` alone for a plan with nothing beside it, else a
/// `FeatureCollection` of the path and the scene (see the module notes).
pub fn geojson_scene(o: Option<&dyn Georef>, pts: &[P3], props: Value, scene: &Scene) -> Value {
    let path = geojson(o, pts, props);
    if scene.is_empty() {
        return path;
    }
    let mut features = vec![path];
    for (i, z) in scene.airspace.zones.iter().enumerate() {
        let (kind, vertices) = match z.shape {
            Shape::Disc { .. } => ("cylinder", json!(super::zones::DISC_VERTICES)),
            Shape::Polygon { .. } => ("polygon", Value::Null),
        };
        features.push(feature(
            json!({"type": "Polygon", "coordinates": [ring(o, &outline(z))]}),
            json!({"feature": "no_fly_zone", "index": i, "name": z.name, "zone_kind": kind,
                   "floor_m": finite(z.floor), "ceiling_m": finite(z.ceiling), "buffer_m": z.buffer,
                   "circle_vertices": vertices}),
        ));
    }
    for (i, v) in scene.via.iter().enumerate() {
        features.push(feature(
            json!({"type": "Point", "coordinates": point(o, *v)}),
            json!({"feature": "via", "index": i}),
        ));
    }
    for (k, s) in scene.segments.iter().enumerate() {
        let line: Vec<Value> = pts[s.from..=s.to].iter().map(|p| point(o, *p)).collect();
        let mut props =
            json!({"feature": "segment", "kind": kind_name(s.kind), "from": s.from, "to": s.to});
        if let Some((rate, speed, sortie)) = spray_numbers(scene, k) {
            props["rate_l_ha"] = json!(rate);
            props["speed_mps"] = json!(speed);
            props["sortie"] = json!(sortie);
        }
        features.push(feature(
            json!({"type": "LineString", "coordinates": line}),
            props,
        ));
    }
    if let Some(f) = scene.field {
        let rings: Vec<Vec<Value>> = f.rings().map(|r| ring(o, r)).collect();
        features.push(feature(
            json!({"type": "Polygon", "coordinates": rings}),
            json!({"feature": "field", "area_m2": f.area()}),
        ));
    }
    json!({"type": "FeatureCollection", "features": features})
}

fn esc(s: &str) -> String {
    s.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
}

/// `lon,lat,alt` of each point, space separated.
fn kml_coords(o: &dyn Georef, pts: &[P3]) -> String {
    let c: Vec<String> = (geodetic(o, pts).iter())
        .map(|(lat, lon, alt)| format!("{lon:.9},{lat:.9},{alt:.3}"))
        .collect();
    c.join(" ")
}

/// A closed ring at local height `z`.
fn kml_ring(o: &dyn Georef, r: &[P2], z: f64) -> String {
    let mut pts: Vec<P3> = r.iter().map(|p| [p[0], p[1], z]).collect();
    if let Some(&first) = pts.first() {
        pts.push(first);
    }
    format!(
        "<LinearRing><coordinates>{}</coordinates></LinearRing>",
        kml_coords(o, &pts)
    )
}

const STYLES: &str = "<Style id=\"zone\"><LineStyle><color>ff1c1cd6</color><width>2</width></LineStyle><PolyStyle><color>591c1cd6</color></PolyStyle></Style>\n<Style id=\"spray\"><LineStyle><color>ff22b422</color><width>4</width></LineStyle></Style>\n<Style id=\"field\"><LineStyle><color>ff3c9be0</color><width>2</width></LineStyle><PolyStyle><color>333c9be0</color></PolyStyle></Style>\n";

fn zone_placemarks(o: &dyn Georef, scene: &Scene, out: &mut String) {
    out.push_str("<Folder><name>No-fly zones</name>\n");
    for (i, z) in scene.airspace.zones.iter().enumerate() {
        let r = outline(z);
        let name = esc(&z.label(i));
        let top = if z.ceiling.is_finite() {
            z.ceiling
        } else {
            scene.top
        };
        let roof = format!("<Polygon><extrude>1</extrude><altitudeMode>absolute</altitudeMode><outerBoundaryIs>{}</outerBoundaryIs></Polygon>", kml_ring(o, &r, top));
        let geometry = if z.floor.is_finite() {
            format!("<MultiGeometry>{roof}<Polygon><altitudeMode>absolute</altitudeMode><outerBoundaryIs>{}</outerBoundaryIs></Polygon></MultiGeometry>", kml_ring(o, &r, z.floor))
        } else {
            roof
        };
        let data = |k: &str, v: f64| {
            if v.is_finite() {
                format!("<Data name=\"{k}\"><value>{v}</value></Data>")
            } else {
                String::new()
            }
        };
        let _ = writeln!(
            out,
            "<Placemark><name>{name}</name><styleUrl>#zone</styleUrl><ExtendedData>{}{}{}</ExtendedData>{geometry}</Placemark>",
            data("floor_m", z.floor),
            data("ceiling_m", z.ceiling),
            data("buffer_m", z.buffer),
        );
    }
    out.push_str("</Folder>\n");
}

fn via_placemarks(o: &dyn Georef, scene: &Scene, out: &mut String) {
    out.push_str("<Folder><name>Via points</name>\n");
    for (i, v) in scene.via.iter().enumerate() {
        let _ = writeln!(out, "<Placemark><name>via {i}</name><Point><altitudeMode>absolute</altitudeMode><coordinates>{}</coordinates></Point></Placemark>", kml_coords(o, &[*v]));
    }
    out.push_str("</Folder>\n");
}

/// `ExtendedData` with a spraying job's numbers of segment `k`, empty for other segments.
fn spray_data(scene: &Scene, k: usize) -> String {
    let Some((rate, speed, sortie)) = spray_numbers(scene, k) else {
        return String::new();
    };
    let data = |name: &str, v: String| format!("<Data name=\"{name}\"><value>{v}</value></Data>");
    let mut out = data("rate_l_ha", rate.to_string());
    if let Some(v) = speed {
        out += &data("speed_mps", v.to_string());
    }
    if let Some(n) = sortie {
        out += &data("sortie", n.to_string());
    }
    format!("<ExtendedData>{out}</ExtendedData>")
}

fn spray_placemarks(o: &dyn Georef, pts: &[P3], scene: &Scene, out: &mut String) {
    out.push_str("<Folder><name>Spray lines</name>\n");
    let spray = (scene.segments.iter().enumerate()).filter(|(_, s)| s.kind == SegmentKind::Spray);
    for (k, (i, s)) in spray.enumerate() {
        let _ = writeln!(out, "<Placemark><name>spray {k} (waypoints {}–{})</name><styleUrl>#spray</styleUrl>{}<LineString><altitudeMode>absolute</altitudeMode><coordinates>{}</coordinates></LineString></Placemark>", s.from, s.to, spray_data(scene, i), kml_coords(o, &pts[s.from..=s.to]));
    }
    out.push_str("</Folder>\n");
}

/// KML document: the path (LineString, `altitudeMode absolute`) and the scene's folders; an
/// unverified path's document and placemark are named "NOT VERIFIED: …" and say why.
pub fn kml_scene(o: &dyn Georef, pts: &[P3], name: &str, scene: &Scene) -> String {
    let (esc, about) = match scene.unverified {
        None => (esc(name), String::new()),
        Some(why) => (
            esc(&format!("NOT VERIFIED: {name}")),
            format!(
                "<description>{}</description>",
                esc(&format!("NOT VERIFIED, do not fly: {why}"))
            ),
        ),
    };
    let mut out = format!(
        "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<kml xmlns=\"http://www.opengis.net/kml/2.2\"><Document><name>{esc}</name>{about}\n{STYLES}<Placemark><name>{esc}</name>{about}\n<LineString><altitudeMode>absolute</altitudeMode><coordinates>{}</coordinates></LineString></Placemark>\n",
        kml_coords(o, pts)
    );
    if !scene.airspace.is_empty() {
        zone_placemarks(o, scene, &mut out);
    }
    if !scene.via.is_empty() {
        via_placemarks(o, scene, &mut out);
    }
    if scene.segments.iter().any(|s| s.kind == SegmentKind::Spray) {
        spray_placemarks(o, pts, scene, &mut out);
    }
    if let Some(f) = scene.field {
        let mut rings = f.rings();
        let outer = rings
            .next()
            .map(|r| kml_ring(o, r, 0.0))
            .unwrap_or_default();
        let holes: String = rings
            .map(|r| format!("<innerBoundaryIs>{}</innerBoundaryIs>", kml_ring(o, r, 0.0)))
            .collect();
        let _ = writeln!(out, "<Folder><name>Field</name><Placemark><name>field</name><styleUrl>#field</styleUrl><Polygon><altitudeMode>clampToGround</altitudeMode><outerBoundaryIs>{outer}</outerBoundaryIs>{holes}</Polygon></Placemark></Folder>");
    }
    out.push_str("</Document></kml>\n");
    out
}
