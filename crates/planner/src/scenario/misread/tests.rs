//! Inputs that cannot be silently misread: each rule, and the valid requests it must leave alone.

use crate::scenario::{parse_request, Limits, PlanSpec, Rejection, TerrainLookup};
use serde_json::{json, Value};
use std::sync::Arc;
use uavplan_core::dem::{read_dem, Crs, ReadOptions};
use uavplan_core::geo::Origin;
use uavplan_core::terrain::Raster;

const HINT: &str = r#"looks like lon/lat: give {"lon", "lat"}"#;

struct Dem(Arc<Raster>);

impl TerrainLookup for Dem {
    fn raster(&self, _: &str, _: Option<f64>) -> Result<Arc<Raster>, String> {
        Ok(self.0.clone())
    }
}

/// 30 × 30 cells of 10 m at 300 m in UTM 32N (about 9.0 E, 47.85 N; local box [0, 300]², ceiling
/// 1000 m) with one nodata node at local (150, 150): the cells within 10 m of it are not flyable.
fn dem() -> Dem {
    let mut heights = vec!["300"; 31 * 31];
    heights[15 * 31 + 15] = "-1";
    let text = format!(
        "ncols 31\nnrows 31\nxllcorner 499995\nyllcorner 5299995\ncellsize 10\nnodata_value -1\n{}",
        heights.join(" ")
    );
    let options = ReadOptions {
        crs: Some(Crs::from_epsg(32632).unwrap()),
        ..Default::default()
    };
    let dem = read_dem(text.as_bytes(), &options).unwrap();
    Dem(Arc::new(Raster::new(dem, 1000.0).unwrap()))
}

/// `[lon, lat]` of local `(x, y)` over the DEM.
fn lonlat(d: &Dem, x: f64, y: f64) -> [f64; 2] {
    let (lat, lon) = d.0.projector().local_to_wgs84(x, y).unwrap();
    [lon, lat]
}

/// `{"lon", "lat"}` of local `(x, y)` over the DEM, with `height` (e.g. `("agl_m", 20.0)`).
fn geo(d: &Dem, x: f64, y: f64, height: Option<(&str, f64)>) -> Value {
    let [lon, lat] = lonlat(d, x, y);
    let mut v = json!({"lon": lon, "lat": lat});
    if let Some((k, h)) = height {
        v[k] = json!(h);
    }
    v
}

/// A request over the DEM (start [10, 10, 350], goal [290, 290, 350]) changed by `edit`.
fn over_dem(edit: impl FnOnce(&Dem, &mut Value)) -> Result<PlanSpec, Rejection> {
    let d = dem();
    let mut v = json!({"terrain": {"kind": "stored", "id": "t"},
                       "mission": {"start": [10, 10, 350], "goal": [290, 290, 350]}});
    edit(&d, &mut v);
    parse_request(&v.to_string())
        .unwrap()
        .into_spec_with(&Limits::default(), &d)
}

/// A bundled example changed by `edit`, parsed without stored terrains.
fn example(text: &str, edit: impl FnOnce(&mut Value)) -> Result<PlanSpec, Rejection> {
    let mut v: Value = serde_json::from_str(text).unwrap();
    edit(&mut v);
    parse_request(&v.to_string())
        .unwrap()
        .into_spec(&Limits::default())
}

const S1: &str = include_str!("../../../../../examples/scenarios/paper-s1.json");
const RIDGE: &str = include_str!("../../../../../examples/scenarios/coverage-ridge.json");

/// `(pointer, detail)` of every error of a rejection.
fn refused(r: Result<PlanSpec, Rejection>) -> Vec<(String, String)> {
    let e = r.map(|_| ()).expect_err("refused");
    e.errors
        .into_iter()
        .map(|e| (e.pointer, e.detail))
        .collect()
}

fn square(x0: f64, y0: f64, s: f64) -> [[f64; 2]; 4] {
    [[x0, y0], [x0 + s, y0], [x0 + s, y0 + s], [x0, y0 + s]]
}

#[test]
fn a_field_given_as_bare_lon_lat_over_a_georeferenced_terrain_is_refused_with_a_hint() {
    let corners = square(50.0, 50.0, 200.0);
    let e = refused(over_dem(|d, v| {
        let ring: Vec<[f64; 2]> = corners.iter().map(|c| lonlat(d, c[0], c[1])).collect();
        v["mission"]["coverage"] = json!({"field": ring, "swath_width_m": 10, "agl_m": 5});
    }));
    assert_eq!(e.len(), 1, "{e:?}");
    assert_eq!(e[0].0, "#/mission/coverage/field");
    assert!(
        e[0].1.contains(HINT) && e[0].1.contains("the field"),
        "{e:?}"
    );
    // the same vertices as the hint asks for them are the 200 m × 200 m field
    let spec = over_dem(|d, v| {
        let ring: Vec<Value> = corners.iter().map(|c| geo(d, c[0], c[1], None)).collect();
        v["mission"]["coverage"] = json!({"field": ring, "swath_width_m": 10, "agl_m": 5});
    })
    .unwrap();
    let area = spec.coverage.unwrap().region.area();
    assert!((area - 40_000.0).abs() < 1.0, "{area}");
}

#[test]
fn bare_points_all_outside_the_terrain_but_within_lon_lat_ranges_are_refused_per_field() {
    let e = refused(over_dem(|_, v| {
        v["mission"]["start"] = json!([-3.7, 40.4, 350]);
        v["mission"]["via"] = json!([[-3.7, 40.41, 350], [150, 40.42, 350]]);
        v["airspace"] = json!({"no_fly": [
            {"kind": "cylinder", "center": [-3.7, 40.4], "radius_m": 5},
            {"kind": "polygon", "vertices": [[-3.7, 40.4], [-3.6, 40.4], [-3.6, 40.5]]}]});
    }));
    let ptrs: Vec<&str> = e.iter().map(|(p, _)| p.as_str()).collect();
    assert_eq!(
        ptrs,
        [
            "#/mission/start",
            "#/airspace/no_fly/0/center",
            "#/airspace/no_fly/1/vertices"
        ],
        "{e:?}"
    );
    assert!(e.iter().all(|(_, d)| d.contains(HINT)), "{e:?}");
    assert!(e[1].1.starts_with("no-fly zone 0 at (-3.7, 40.4)"), "{e:?}");
    // a via list with one point inside the terrain is a group that does not look like lon/lat
    let e = refused(over_dem(|_, v| {
        v["mission"]["via"] = json!([[-3.7, 40.41, 350], [-3.6, 40.42, 350]]);
    }));
    assert_eq!(e.len(), 1, "{e:?}");
    assert_eq!(e[0].0, "#/mission/via");
    assert!(e[0]
        .1
        .contains("via at (-3.7, 40.41) (2 points) looks like lon/lat"));
}

#[test]
fn small_local_numbers_inside_the_terrain_and_points_beyond_lon_lat_ranges_are_read_as_metres() {
    // over the geo-referenced DEM: (8, 47) and (9, 40) read as lon/lat lie far from it
    let spec = over_dem(|_, v| {
        v["mission"]["start"] = json!([8, 47, 350]);
        v["mission"]["goal"] = json!([9, 40, 350]);
        v["airspace"] =
            json!({"no_fly": [{"kind": "cylinder", "center": [90, 47], "radius_m": 3}]});
    })
    .unwrap();
    assert_eq!(spec.mission.start(), [8.0, 47.0, 350.0]);
    assert_eq!(spec.airspace.zones.len(), 1);
    let spec = over_dem(|_, v| {
        v["mission"]["coverage"] =
            json!({"field": square(10.0, 10.0, 60.0), "swath_width_m": 10, "agl_m": 5});
    })
    .unwrap();
    assert_eq!(spec.coverage.unwrap().region.area(), 3600.0);
    // outside the terrain but beyond lon/lat ranges: the usual box error
    let e = refused(over_dem(|_, v| {
        v["mission"]["goal"] = json!([500, 20, 350])
    }));
    assert_eq!(e[0].0, "#/mission/goal/0");
    assert!(!e[0].1.contains("lon/lat"), "{e:?}");
    // a terrain without geo-reference: lon/lat-like numbers are just outside the box
    let e = refused(example(S1, |v| {
        v["mission"]["start"] = json!([-3.7, 40.4, 80])
    }));
    assert_eq!(e[0].0, "#/mission/start/0");
    assert!(!e.iter().any(|(_, d)| d.contains("lon/lat")), "{e:?}");
}

#[test]
fn with_mission_origin_points_may_be_lon_lat_and_bare_lon_lat_is_refused() {
    let origin = Origin {
        lat: 47.0,
        lon: 8.5,
        alt_m: 400.0,
    };
    let (lat, lon, _) = origin.to_wgs84([10.0, 20.0, 0.0]);
    let spec = example(S1, |v| {
        v["mission"]["origin"] = json!(origin);
        v["mission"]["start"] = json!({"lon": lon, "lat": lat, "alt_m": 480});
    })
    .unwrap();
    let s = spec.mission.start();
    assert!(
        (s[0] - 10.0).abs() < 1e-6 && (s[1] - 20.0).abs() < 1e-6,
        "{s:?}"
    );
    assert!((s[2] - 80.0).abs() < 1e-9, "{s:?}");
    let e = refused(example(S1, |v| {
        v["mission"]["origin"] = json!(origin);
        v["mission"]["start"] = json!([lon, lat, 80]);
    }));
    assert_eq!(e.len(), 1, "{e:?}");
    assert_eq!(e[0].0, "#/mission/start");
    assert!(e[0].1.contains(HINT) && e[0].1.contains(r#""alt_m" or "agl_m""#));
}

#[test]
fn a_zone_wholly_outside_the_terrain_is_refused_naming_it_and_one_partly_inside_is_kept() {
    let e = refused(over_dem(|_, v| {
        v["airspace"] = json!({"no_fly": [
            {"kind": "cylinder", "center": [1000, 1000], "radius_m": 10, "name": "barn"}]});
    }));
    assert_eq!(e.len(), 1, "{e:?}");
    assert_eq!(e[0].0, "#/airspace/no_fly/0");
    assert!(
        e[0].1.contains("no-fly zone 0 \"barn\"") && e[0].1.contains("wholly outside"),
        "{e:?}"
    );
    // a buffer that reaches the terrain keeps it; so do zones partly over it
    let spec = over_dem(|d, v| {
        let far = square(400.0, 100.0, 20.0).map(|c| lonlat(d, c[0], c[1]));
        let near = square(100.0, 200.0, 20.0).map(|c| lonlat(d, c[0], c[1]));
        v["airspace"] = json!({"buffer_m": 2, "no_fly": [
            {"kind": "cylinder", "center": [-5, 100], "radius_m": 10},
            {"kind": "polygon", "vertices": square(-50.0, 150.0, 70.0)},
            {"kind": "cylinder", "center": [310, 100], "radius_m": 9}],
            "geojson": {"type": "FeatureCollection", "features": [{"type": "Feature",
                "geometry": {"type": "MultiPolygon", "coordinates": [[far], [near]]}}]}});
    })
    .unwrap();
    assert_eq!(spec.airspace.zones.len(), 5);
}

#[test]
fn a_geojson_zone_with_swapped_lat_lon_is_refused_with_a_hint_instead_of_being_ignored() {
    let e = refused(over_dem(|d, v| {
        let ring: Vec<[f64; 2]> = square(100.0, 100.0, 20.0)
            .iter()
            .map(|c| {
                let [lon, lat] = lonlat(d, c[0], c[1]);
                [lat, lon]
            })
            .collect();
        v["airspace"] = json!({"geojson": {"type": "FeatureCollection", "features": [
            {"type": "Feature", "properties": {"name": "pond"},
             "geometry": {"type": "Polygon", "coordinates": [ring]}}]}});
    }));
    assert_eq!(e.len(), 1, "{e:?}");
    assert_eq!(e[0].0, "#/airspace/geojson/features/0");
    assert!(
        e[0].1.contains("\"pond\"") && e[0].1.contains("lon and lat swapped"),
        "{e:?}"
    );
}

#[test]
fn a_field_or_exclusion_wholly_outside_the_terrain_is_refused_once_naming_it() {
    let e = refused(example(RIDGE, |v| {
        v["mission"]["coverage"]["field"] = json!(square(1000.0, 1000.0, 100.0));
    }));
    assert_eq!(e.len(), 1, "{e:?}");
    assert_eq!(e[0].0, "#/mission/coverage/field");
    assert!(
        e[0].1.starts_with(
            "the field lies wholly outside the terrain, which spans [0, 600] × [0, 600] m"
        ),
        "{e:?}"
    );
    let e = refused(example(RIDGE, |v| {
        v["mission"]["coverage"]["exclusions"] = json!([square(2000.0, 2000.0, 10.0)]);
    }));
    assert_eq!(e.len(), 1, "{e:?}");
    assert_eq!(e[0].0, "#/mission/coverage/exclusions/0");
    assert!(
        e[0].1.starts_with("exclusion 0 lies wholly outside"),
        "{e:?}"
    );
}

#[test]
fn a_point_over_nodata_is_refused_saying_nodata_whatever_its_height_form() {
    let nodata = |r: Result<PlanSpec, Rejection>, ptr: &str| {
        let e = refused(r);
        assert!(
            e.iter().any(|(p, d)| p == ptr && d.contains("nodata")),
            "{ptr}: {e:?}"
        );
    };
    let agl = Some(("agl_m", 20.0));
    nodata(
        over_dem(|d, v| v["mission"]["goal"] = geo(d, 150.0, 150.0, agl)),
        "#/mission/goal",
    );
    let alt = Some(("alt_m", 350.0));
    nodata(
        over_dem(|d, v| v["mission"]["start"] = geo(d, 148.0, 155.0, alt)),
        "#/mission/start",
    );
    nodata(
        over_dem(|_, v| v["mission"]["goal"] = json!([150, 150, 1200])),
        "#/mission/goal",
    );
    nodata(
        over_dem(|d, v| v["mission"]["via"] = json!([geo(d, 145.0, 152.0, agl)])),
        "#/mission/via/0",
    );
    nodata(
        over_dem(|_, v| v["mission"]["via"] = json!([[145, 152, 350]])),
        "#/mission/via/0",
    );
}

#[test]
fn errors_about_geo_points_speak_in_lon_lat_and_point_into_the_object() {
    let mut sent = [0.0; 2];
    let e = refused(over_dem(|d, v| {
        let start = geo(d, -50.0, 100.0, Some(("agl_m", 20.0)));
        sent = [
            start["lon"].as_f64().unwrap(),
            start["lat"].as_f64().unwrap(),
        ];
        v["mission"]["start"] = start;
        v["mission"]["goal"] = geo(d, 200.0, 200.0, Some(("agl_m", 900.0)));
    }));
    assert_eq!(e[0].0, "#/mission/start/lon", "{e:?}");
    let said = format!(
        "start (lon {}, lat {}) is outside the terrain",
        sent[0], sent[1]
    );
    assert!(
        e[0].1.starts_with(&said) && e[0].1.contains("local x = -50.0 m"),
        "{e:?}"
    );
    assert!(
        e[0].1.contains(", lon 9.00000 to 9.004"),
        "the terrain's span: {e:?}"
    );
    assert_eq!(e[1].0, "#/mission/goal/agl_m", "{e:?}");
    assert!(
        e[1].1.contains("agl_m = 900 puts it at z = 1200.00 m"),
        "{e:?}"
    );
    // the core's clearance check, moved to the member the client gave
    let e = refused(over_dem(|d, v| {
        v["mission"]["goal"] = geo(d, 200.0, 200.0, Some(("alt_m", 250.0)));
    }));
    assert_eq!(e[0].0, "#/mission/goal/alt_m", "{e:?}");
    assert!(e[0].1.contains("below terrain"), "{e:?}");
    // inside a zone, and a field vertex off the terrain
    let e = refused(over_dem(|d, v| {
        v["mission"]["start"] = geo(d, 10.0, 10.0, Some(("agl_m", 50.0)));
        v["airspace"] =
            json!({"no_fly": [{"kind": "cylinder", "center": [10, 10], "radius_m": 5}]});
    }));
    assert_eq!(e[0].0, "#/mission/start", "{e:?}");
    assert!(e[0].1.starts_with("start (lon 9.0001"), "{e:?}");
    let e = refused(over_dem(|d, v| {
        let ring: Vec<Value> = [[50.0, 50.0], [350.0, 50.0], [250.0, 250.0]]
            .iter()
            .map(|c| geo(d, c[0], c[1], None))
            .collect();
        v["mission"]["coverage"] = json!({"field": ring, "swath_width_m": 10, "agl_m": 5});
    }));
    assert_eq!(e.len(), 1, "{e:?}");
    assert_eq!(e[0].0, "#/mission/coverage/field/1");
    assert!(
        e[0].1.starts_with("vertex (lon ") && e[0].1.contains("(local 350.0, 50.0 m)"),
        "{e:?}"
    );
}
