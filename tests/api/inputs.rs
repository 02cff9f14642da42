//! Inputs that cannot be silently misread, on the real app over uploaded DEMs: bare lon/lat points,
//! a zone with swapped lat/lon, a point over nodata (docs/terrain.md, "Points that cannot be
//! misread").

use crate::helpers::*;
use crate::terrains::{ascii_grid, geo};
use serde_json::{json, Value};

/// Uploads `text` as an Esri ASCII grid in UTM 32N and returns its metadata.
async fn upload_utm32n(app: &TestApp, text: &str) -> Value {
    let r = app
        .post_raw("/v1/terrains?crs=EPSG:32632", "text/plain", text)
        .await;
    assert_eq!(r.status().as_u16(), 201);
    r.json().await.unwrap()
}

/// `[lon, lat]` at fractions `(fx, fy)` of the terrain's WGS 84 bounds.
fn lonlat(meta: &Value, fx: f64, fy: f64) -> [f64; 2] {
    let b: Vec<f64> = (0..4)
        .map(|k| meta["bounds_wgs84"][k].as_f64().unwrap())
        .collect();
    [b[0] + fx * (b[2] - b[0]), b[1] + fy * (b[3] - b[1])]
}

/// The errors of a 422 answer to `body`.
async fn refused(app: &TestApp, body: &Value) -> Vec<Value> {
    let (s, p) = status_json(app.post("/v1/plans").json(body)).await;
    assert_eq!(s, 422, "{p}");
    assert_eq!(p["code"], "invalid_request", "{p}");
    p["errors"].as_array().unwrap().clone()
}

#[tokio::test]
async fn a_field_given_as_lon_lat_pairs_over_a_stored_utm_dem_is_refused_as_looking_like_lon_lat() {
    let app = spawn().await;
    let meta = upload_utm32n(&app, include_str!("../../examples/terrain/hill-utm32n.asc")).await;
    let field: Vec<[f64; 2]> = [(0.3, 0.3), (0.7, 0.3), (0.7, 0.7), (0.3, 0.7)]
        .iter()
        .map(|&(fx, fy)| lonlat(&meta, fx, fy))
        .collect();
    let body = json!({"terrain": {"kind": "stored", "id": meta["id"]},
        "mission": {"start": geo(&meta, 0.1, 0.1, 20.0),
                    "coverage": {"field": field, "swath_width_m": 10, "agl_m": 5}}});
    let errors = refused(&app, &body).await;
    assert_eq!(errors.len(), 1, "{errors:?}");
    assert_eq!(errors[0]["pointer"], "#/mission/coverage/field");
    let detail = errors[0]["detail"].as_str().unwrap();
    assert!(
        detail.contains(r#"the field at ("#)
            && detail.contains(r#"looks like lon/lat: give {"lon", "lat"}"#),
        "{detail}"
    );
}

#[tokio::test]
async fn a_geojson_zone_with_swapped_lat_lon_and_a_goal_over_nodata_are_refused_by_name() {
    let app = spawn().await;
    let (text, _) = ascii_grid(true);
    let meta = upload_utm32n(&app, &text).await;
    let ring: Vec<[f64; 2]> = [(0.4, 0.4), (0.6, 0.4), (0.6, 0.6), (0.4, 0.4)]
        .iter()
        .map(|&(fx, fy)| {
            let [lon, lat] = lonlat(&meta, fx, fy);
            [lat, lon]
        })
        .collect();
    let zones = json!({"type": "FeatureCollection", "features": [{"type": "Feature",
        "properties": {"name": "pond"}, "geometry": {"type": "Polygon", "coordinates": [ring]}}]});
    let body = json!({"terrain": {"kind": "stored", "id": meta["id"]},
        "mission": {"start": geo(&meta, 0.2, 0.2, 20.0), "goal": geo(&meta, 0.8, 0.8, 20.0)},
        "airspace": {"geojson": zones}});
    let errors = refused(&app, &body).await;
    assert_eq!(
        errors[0]["pointer"], "#/airspace/geojson/features/0",
        "{errors:?}"
    );
    let detail = errors[0]["detail"].as_str().unwrap();
    assert!(
        detail.contains("\"pond\"") && detail.contains("lon and lat swapped"),
        "{detail}"
    );
    // 0.982 of the way east lies over the cells touching the nodata column; agl_m has no ground there
    let body = json!({"terrain": {"kind": "stored", "id": meta["id"]},
        "mission": {"start": geo(&meta, 0.2, 0.2, 20.0), "goal": geo(&meta, 0.982, 0.5, 20.0)}});
    let errors = refused(&app, &body).await;
    assert_eq!(errors[0]["pointer"], "#/mission/goal", "{errors:?}");
    assert!(
        errors[0]["detail"].as_str().unwrap().contains("nodata"),
        "{errors:?}"
    );
}
