//! Parsing `airspace`: every shape, the GeoJSON form, and every rejection with its pointer.

use crate::scenario::{parse_request, Limits, PlanRequest, Rejection, TerrainLookup};
use serde_json::{json, Value};
use std::sync::Arc;
use uavplan_core::airspace::Shape;
use uavplan_core::dem::{read_dem, Crs, ReadOptions};
use uavplan_core::terrain::Raster;

/// paper-s1 (start [10, 10, 80], goal [80, 90, 200] in a 100 × 100 × 400 box) with `airspace`.
fn s1_with(airspace: Value) -> PlanRequest {
    let mut v: Value = serde_json::from_str(include_str!(
        "../../../../../examples/scenarios/paper-s1.json"
    ))
    .unwrap();
    v["airspace"] = airspace;
    parse_request(&v.to_string()).unwrap()
}

fn rejection(airspace: Value) -> Rejection {
    s1_with(airspace)
        .into_spec(&Limits::default())
        .expect_err("rejected")
}

fn pointers(r: &Rejection) -> Vec<&str> {
    r.errors.iter().map(|e| e.pointer.as_str()).collect()
}

#[test]
fn cylinders_and_polygons_parse_with_their_band_name_and_the_common_buffer() {
    let spec = s1_with(json!({"buffer_m": 2.5, "no_fly": [
        {"kind": "cylinder", "center": [50, 50], "radius_m": 10, "ceiling_m": 150, "name": "pylon"},
        {"kind": "polygon", "vertices": [[20, 60], [40, 60], [40, 80]], "floor_m": 30}
    ]}))
    .into_spec(&Limits::default())
    .unwrap();
    let z = &spec.airspace.zones;
    assert_eq!(z.len(), 2);
    assert_eq!(
        z[0].shape,
        Shape::Disc {
            center: [50.0, 50.0],
            radius: 10.0
        }
    );
    assert_eq!(
        (z[0].floor, z[0].ceiling, z[0].buffer),
        (f64::NEG_INFINITY, 150.0, 2.5)
    );
    assert_eq!(z[0].name.as_deref(), Some("pylon"));
    assert_eq!((z[1].floor, z[1].ceiling), (30.0, f64::INFINITY));
}

#[test]
fn a_request_without_airspace_has_no_zones() {
    let r: PlanRequest = parse_request(include_str!(
        "../../../../../examples/scenarios/paper-s1.json"
    ))
    .unwrap();
    assert!(r.into_spec(&Limits::default()).unwrap().airspace.is_empty());
}

#[test]
fn bad_shapes_and_bands_are_refused_with_pointers() {
    let r = rejection(json!({"buffer_m": -1, "no_fly": [
        {"kind": "cylinder", "center": [50, 50], "radius_m": -3},
        {"kind": "polygon", "vertices": [[0, 0], [10, 0]]},
        {"kind": "polygon", "vertices": [[0, 0], [10, 10], [10, 0], [0, 10]]},
        {"kind": "cylinder", "center": [50, 50], "radius_m": 3, "floor_m": 50, "ceiling_m": 20},
        {"kind": "cylinder", "radius_m": 3},
        {"kind": "polygon", "vertices": [[0, 0], [10, 0], [10, 0], [0, 10]]}
    ]}));
    assert_eq!(
        pointers(&r),
        vec![
            "#/airspace/buffer_m",
            "#/airspace/no_fly/0/radius_m",
            "#/airspace/no_fly/1/vertices",
            "#/airspace/no_fly/2/vertices",
            "#/airspace/no_fly/3/floor_m",
            "#/airspace/no_fly/4/center",
            "#/airspace/no_fly/5/vertices",
        ]
    );
    let d = |i: usize| r.errors[i].detail.as_str();
    assert!(
        d(1).contains("radius_m = -3 must be greater than 0"),
        "{}",
        d(1)
    );
    assert!(d(2).contains("at least 3 vertices, got 2"), "{}", d(2));
    assert!(d(3).contains("intersects itself: edge 0"), "{}", d(3));
    assert!(
        d(4).contains("floor_m = 50 must be below ceiling_m = 20"),
        "{}",
        d(4)
    );
    assert!(d(5).contains("center is required"), "{}", d(5));
    assert!(!r.limit_exceeded);
}

#[test]
fn a_start_or_goal_inside_a_zone_is_refused_naming_the_point_and_the_zone() {
    let r = rejection(json!({"no_fly": [
        {"kind": "cylinder", "center": [80, 90], "radius_m": 5, "name": "barn"},
        {"kind": "polygon", "vertices": [[0, 0], [30, 0], [0, 30]], "ceiling_m": 100}
    ]}));
    assert_eq!(pointers(&r), vec!["#/mission/start", "#/mission/goal"]);
    assert!(
        r.errors[0]
            .detail
            .contains("inside no-fly zone 1 (#/airspace/no_fly/1)"),
        "{}",
        r.errors[0].detail
    );
    assert!(
        r.errors[1].detail.contains("no-fly zone 0 \"barn\""),
        "{}",
        r.errors[1].detail
    );
    // the start at z = 80 is above a ceiling of 70: allowed
    let ok = s1_with(json!({"no_fly": [
        {"kind": "polygon", "vertices": [[0, 0], [30, 0], [0, 30]], "ceiling_m": 70}
    ]}));
    assert!(ok.into_spec(&Limits::default()).is_ok());
}

#[test]
fn unknown_fields_and_kinds_are_refused_by_the_schema() {
    let mut v: Value = serde_json::from_str(include_str!(
        "../../../../../examples/scenarios/paper-s1.json"
    ))
    .unwrap();
    v["airspace"] = json!({"no_fly": [{"kind": "sphere", "center": [1, 2], "radius_m": 1}]});
    assert!(parse_request(&v.to_string())
        .unwrap_err()
        .contains("sphere"));
    v["airspace"] = json!({"no_fly": [], "bufer_m": 1});
    assert!(parse_request(&v.to_string())
        .unwrap_err()
        .contains("bufer_m"));
}

#[test]
fn geojson_zones_over_a_local_terrain_are_refused() {
    let r = rejection(json!({"geojson": {"type": "FeatureCollection", "features": []}}));
    assert_eq!(pointers(&r), vec!["#/airspace/geojson"]);
}

struct One(Arc<Raster>);
impl TerrainLookup for One {
    fn raster(&self, _: &str, _: Option<f64>) -> Result<Arc<Raster>, String> {
        Ok(self.0.clone())
    }
}

/// A 40 × 40 m UTM raster and a request over it with start and goal at opposite corners.
fn geo_request(airspace: Value) -> (One, PlanRequest) {
    // 21 × 21 cells of 2 m at 300 m, top-left corner at UTM 32N (500 000, 5 300 000)
    let grid = format!(
        "ncols 21\nnrows 21\nxllcorner 500000\nyllcorner 5299958\ncellsize 2\n{}",
        "300 ".repeat(21 * 21)
    );
    let options = ReadOptions {
        crs: Some(Crs::from_epsg(32632).unwrap()),
        ..Default::default()
    };
    let dem = read_dem(grid.as_bytes(), &options).unwrap();
    let raster = Arc::new(Raster::new(dem, 1000.0).unwrap());
    let req = json!({
        "terrain": {"kind": "stored", "id": "t"},
        "mission": {"start": [1, 1, 350], "goal": [39, 39, 350]},
        "airspace": airspace,
    });
    (One(raster), parse_request(&req.to_string()).unwrap())
}

fn lonlat(r: &Raster, x: f64, y: f64) -> Value {
    let (lat, lon) = r.projector().local_to_wgs84(x, y).unwrap();
    json!([lon, lat])
}

#[test]
fn geojson_polygons_multipolygons_and_points_become_zones_in_the_local_frame() {
    let (probe, _) = geo_request(json!({}));
    let r = &probe.0;
    let ring = |x0: f64| {
        json!([[
            lonlat(r, x0, 10.0),
            lonlat(r, x0 + 5.0, 10.0),
            lonlat(r, x0 + 5.0, 15.0),
            lonlat(r, x0, 10.0)
        ]])
    };
    let fc = json!({"type": "FeatureCollection", "features": [
        {"type": "Feature", "properties": {"name": "field", "ceiling_m": 320},
         "geometry": {"type": "Polygon", "coordinates": ring(10.0)}},
        {"type": "Feature", "properties": null,
         "geometry": {"type": "MultiPolygon", "coordinates": [ring(20.0), ring(30.0)]}},
        {"type": "Feature", "properties": {"radius_m": 3},
         "geometry": {"type": "Point", "coordinates": lonlat(r, 20.0, 30.0)}}
    ]});
    let (lookup, req) = geo_request(json!({ "geojson": fc }));
    let spec = req.into_spec_with(&Limits::default(), &lookup).unwrap();
    let z = &spec.airspace.zones;
    assert_eq!(z.len(), 4);
    assert_eq!((z[0].name.as_deref(), z[0].ceiling), (Some("field"), 320.0));
    let Shape::Polygon { vertices } = &z[2].shape else {
        panic!("{:?}", z[2])
    };
    assert_eq!(vertices.len(), 3, "the closing repeat is dropped");
    assert!((vertices[1][0] - 35.0).abs() < 1e-6 && (vertices[1][1] - 10.0).abs() < 1e-6);
    let Shape::Disc { center, radius } = z[3].shape else {
        panic!("{:?}", z[3])
    };
    assert!((center[0] - 20.0).abs() < 1e-6 && (center[1] - 30.0).abs() < 1e-6);
    assert_eq!(radius, 3.0);
    // lon/lat points in no_fly too
    let (lookup, req) = geo_request(json!({"no_fly": [
        {"kind": "cylinder", "center": {"lon": lonlat(r, 20.0, 20.0)[0], "lat": lonlat(r, 20.0, 20.0)[1]}, "radius_m": 2}
    ]}));
    let spec = req.into_spec_with(&Limits::default(), &lookup).unwrap();
    assert!(spec.airspace.zones[0].contains([20.5, 20.0, 300.0]));
}

#[test]
fn bad_geojson_names_the_feature_and_the_coordinate() {
    let (lookup, req) = geo_request(
        json!({"geojson": {"type": "FeatureCollection", "features": [
            {"type": "Feature", "properties": {}, "geometry": {"type": "Point", "coordinates": [9.0, 47.0]}},
            {"type": "Feature", "properties": {"floor_m": "low"}, "geometry": {"type": "LineString", "coordinates": []}},
            {"type": "Feature", "geometry": {"type": "Polygon", "coordinates": [[[9.0, 47.0], [9.0, "x"], [9.1, 47.0]]]}},
        ]}}),
    );
    let r = req.into_spec_with(&Limits::default(), &lookup).unwrap_err();
    assert_eq!(
        pointers(&r),
        vec![
            "#/airspace/geojson/features/0/properties/radius_m",
            "#/airspace/geojson/features/1/properties/floor_m",
            "#/airspace/geojson/features/1/geometry",
            "#/airspace/geojson/features/2/geometry/coordinates/0/1",
        ]
    );
}

#[test]
fn polygon_vertices_beyond_the_request_budget_are_refused_naming_the_limit() {
    use crate::scenario::airspace::{MAX_TOTAL_VERTICES, MAX_VERTICES};
    // regular polygons of the most vertices each, one more of them than the budget holds
    let ring: Vec<[f64; 2]> = (0..MAX_VERTICES)
        .map(|k| {
            let a = std::f64::consts::TAU * k as f64 / MAX_VERTICES as f64;
            [50.0 + 5.0 * a.cos(), 40.0 + 5.0 * a.sin()]
        })
        .collect();
    let zones = |n: usize| -> Vec<Value> {
        (0..n)
            .map(|_| json!({"kind": "polygon", "vertices": ring}))
            .collect()
    };
    let fits = MAX_TOTAL_VERTICES / MAX_VERTICES;
    let spec = s1_with(json!({"buffer_m": 1, "no_fly": zones(fits)}))
        .into_spec(&Limits::default())
        .expect("as many vertices as the budget holds");
    assert_eq!(spec.airspace.zones.len(), fits);
    let r = rejection(json!({"buffer_m": 1, "no_fly": zones(fits + 1)}));
    assert_eq!(pointers(&r), vec!["#/airspace/no_fly"]);
    assert!(r.limit_exceeded);
    let want = format!(
        "{} polygon vertices exceed the limit of {MAX_TOTAL_VERTICES}",
        (fits + 1) * MAX_VERTICES
    );
    assert!(r.errors[0].detail.contains(&want), "{}", r.errors[0].detail);
}

/// Random rings, `k` choosing the kind and size (as the field tests' `random_ring` in
/// crates/core/src/coverage/polygon/tests.rs): 4–30 vertices, every 50th one 100–400; a third
/// lattice stars (collinear edges, vertices on edges), a third on a 10 m lattice (repeated
/// vertices, folds), a third free; some at centimetre scale or a thousand kilometres out.
fn random_ring(k: usize, rnd: &mut impl FnMut() -> f64) -> Vec<[f64; 2]> {
    let n = if k % 50 == 49 {
        100 + k % 301
    } else {
        4 + k % 27
    };
    let mut ring: Vec<[f64; 2]> = match k % 3 {
        0 => {
            let mut a: Vec<f64> = (0..n).map(|_| std::f64::consts::TAU * rnd()).collect();
            a.sort_by(f64::total_cmp);
            let w = if n > 30 { 10.0 * n as f64 } else { 20.0 };
            a.iter()
                .map(|&t| {
                    let r = 5.0 + w * rnd();
                    [(r * t.cos()).round(), (r * t.sin()).round()]
                })
                .collect()
        }
        1 => (0..n)
            .map(|_| [(10.0 * rnd()).round(), (10.0 * rnd()).round()])
            .collect(),
        _ => (0..n).map(|_| [100.0 * rnd(), 100.0 * rnd()]).collect(),
    };
    let (scale, shift) = match k % 7 {
        0 => (0.01, 0.0),
        1 => (1.0, 1e6),
        _ => (1.0, 0.0),
    };
    ring.iter_mut()
        .for_each(|p| *p = [p[0] * scale + shift, p[1] * scale - shift]);
    ring
}

#[test]
fn the_grid_finds_the_same_first_pair_as_every_pair() {
    use super::{self_intersection, self_intersection_among};
    use uavplan_core::crossings::{Candidates, Grid};
    let mut s = 99u64;
    let mut rnd = || {
        s = s
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        (s >> 11) as f64 / (1u64 << 53) as f64
    };
    let (mut rejected, mut big) = (0, 0);
    for k in 0..20_000 {
        let r = random_ring(k, &mut rnd);
        let want = self_intersection_among(&r, &Candidates::every(&[&r]));
        let grid = Candidates::Grid(Grid::of_rings(&[&r]));
        assert_eq!(self_intersection_among(&r, &grid), want, "ring {k}: {r:?}");
        assert_eq!(self_intersection(&r), want, "ring {k}");
        rejected += usize::from(want.is_some());
        big += usize::from(r.len() >= 100 && want.is_none());
    }
    assert!((8_000..19_000).contains(&rejected), "{rejected}");
    assert!(big > 50, "{big}");
}
