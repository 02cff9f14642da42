//! Stored terrains on the real app: upload a DEM, plan over it with lat/lon mission points, and
//! check the returned path against the raster with a ground model written here (pixel-centre
//! bilinear on the uploaded heights), not the service's.

use crate::helpers::*;
use crate::http_client;
use serde_json::{json, Value};

/// A 60 × 60 Esri ASCII grid at 10 m in UTM 32N (EPSG:32632) near 8.5 E, 47 N: a hill in the middle
/// and, with `nodata_column`, a column of nodata on the east edge.
pub(crate) fn ascii_grid(nodata_column: bool) -> (String, Vec<Vec<f64>>) {
    let n = 60;
    let mut rows = Vec::new();
    for r in 0..n {
        let mut row = Vec::new();
        for c in 0..n {
            let (x, y) = (c as f64 - 30.0, (n - 1 - r) as f64 - 30.0);
            let h = 400.0 + 80.0 * (-(x * x + y * y) / 120.0).exp() + 0.3 * c as f64;
            row.push(if nodata_column && c == n - 1 {
                -9999.0
            } else {
                (h * 100.0).round() / 100.0
            });
        }
        rows.push(row);
    }
    let mut text = format!(
        "ncols {n}\nnrows {n}\nxllcorner 462000\nyllcorner 5205000\ncellsize 10\nNODATA_value -9999\n"
    );
    for row in &rows {
        let line: Vec<String> = row.iter().map(|h| format!("{h}")).collect();
        text.push_str(&line.join(" "));
        text.push('\n');
    }
    (text, rows)
}

async fn upload(app: &TestApp, body: &str, query: &str) -> (u16, Option<String>, Value) {
    let r = app
        .post_raw(&format!("/v1/terrains{query}"), "text/plain", body)
        .await;
    let status = r.status().as_u16();
    let loc = r
        .headers()
        .get("location")
        .map(|v| v.to_str().unwrap().to_string());
    (status, loc, r.json().await.unwrap_or(Value::Null))
}

/// Ground at easting/northing `(e, n)` by pixel-centre bilinear over `rows` (row 0 north), written
/// here independently of the service.
pub(crate) fn ground(rows: &[Vec<f64>], e: f64, n: f64) -> f64 {
    let (x0, y_top) = (462000.0 + 5.0, 5205000.0 + 600.0 - 5.0);
    let u = (e - x0) / 10.0;
    let v = (y_top - n) / 10.0;
    let (c, r) = (
        u.floor().clamp(0.0, 58.0) as usize,
        v.floor().clamp(0.0, 58.0) as usize,
    );
    let (fu, fv) = (u - c as f64, v - r as f64);
    let h = |r: usize, c: usize| rows[r][c];
    (1.0 - fv) * ((1.0 - fu) * h(r, c) + fu * h(r, c + 1))
        + fv * ((1.0 - fu) * h(r + 1, c) + fu * h(r + 1, c + 1))
}

pub(crate) fn geo(meta: &Value, fx: f64, fy: f64, agl: f64) -> Value {
    let b = &meta["bounds_wgs84"];
    let (w, s, e, n) = (
        b[0].as_f64().unwrap(),
        b[1].as_f64().unwrap(),
        b[2].as_f64().unwrap(),
        b[3].as_f64().unwrap(),
    );
    json!({"lon": w + fx * (e - w), "lat": s + fy * (n - s), "agl_m": agl})
}

#[tokio::test]
async fn an_uploaded_grid_is_described_and_the_same_file_gives_the_same_id() {
    let app = spawn().await;
    let (text, _) = ascii_grid(true);
    let (s, loc, meta) = upload(&app, &text, "?crs=EPSG:32632").await;
    assert_eq!(s, 201, "{meta}");
    let id = meta["id"].as_str().unwrap().to_string();
    assert_eq!(loc.as_deref(), Some(format!("/v1/terrains/{id}").as_str()));
    assert_eq!(
        (meta["rows"].clone(), meta["cols"].clone()),
        (json!(60), json!(60))
    );
    assert_eq!(meta["crs"], "EPSG:32632");
    assert_eq!(meta["format"], "esri_ascii");
    assert_eq!(meta["nodata_cells"], 60);
    let b = meta["bounds_wgs84"].as_array().unwrap();
    assert!(
        (8.4..8.6).contains(&b[0].as_f64().unwrap())
            && (46.9..47.1).contains(&b[1].as_f64().unwrap()),
        "{meta}"
    );
    let (again, _, m2) = upload(&app, &text, "?crs=EPSG:32632").await;
    assert_eq!((again, m2["id"].as_str()), (200, Some(id.as_str())));
    let (local, _, m3) = upload(&app, &text, "").await;
    assert_eq!(
        local, 201,
        "the same bytes without a CRS are another terrain"
    );
    assert_ne!(m3["id"], meta["id"]);
    let (g, got) = app.get_json(&format!("/v1/terrains/{id}")).await;
    assert_eq!((g, got["id"].clone()), (200, json!(id)));
    let (_, list) = app.get_json("/v1/terrains").await;
    assert_eq!(list["terrains"].as_array().unwrap().len(), 2);
}

#[tokio::test]
async fn a_plan_from_lat_lon_points_over_a_stored_terrain_clears_the_raster_everywhere() {
    let app = spawn().await;
    let (text, rows) = ascii_grid(false);
    let (_, _, meta) = upload(&app, &text, "?crs=EPSG:32632").await;
    let clearance = 15.0;
    let body = json!({
        "terrain": {"kind": "stored", "id": meta["id"]},
        "mission": {"start": geo(&meta, 0.1, 0.1, 20.0), "goal": geo(&meta, 0.9, 0.85, 25.0),
                    "min_clearance_m": clearance},
        "planner": {"iterations": 60, "population": 20}
    });
    let (id, res) = app.plan_feasible(&body).await;
    let res = &res;
    let wps = res["waypoints"].as_array().unwrap();
    let wgs = res["waypoints_wgs84"].as_array().expect("waypoints_wgs84");
    assert_eq!(wgs.len(), wps.len());
    let origin = &res["frame"]["origin"];
    let (oe, on) = (origin[0].as_f64().unwrap(), origin[1].as_f64().unwrap());
    // The start is 20 m above the ground at its point, as asked.
    let p0: Vec<f64> = serde_json::from_value(wps[0].clone()).unwrap();
    assert!(
        (p0[2] - ground(&rows, oe + p0[0], on + p0[1]) - 20.0).abs() < 1e-6,
        "{p0:?}"
    );
    // Densified, every point of the polyline keeps the clearance over this test's own ground model.
    let pts: Vec<Vec<f64>> = wps
        .iter()
        .map(|w| serde_json::from_value(w.clone()).unwrap())
        .collect();
    for w in pts.windows(2) {
        for k in 0..=20 {
            let t = k as f64 / 20.0;
            let p: Vec<f64> = (0..3).map(|i| w[0][i] + t * (w[1][i] - w[0][i])).collect();
            let g = ground(&rows, oe + p[0], on + p[1]);
            assert!(
                p[2] - g >= clearance - 0.05,
                "{:.3} m above ground at {p:?}",
                p[2] - g
            );
        }
    }
    // The geo-referenced exports need no mission.origin.
    assert_eq!(app.export(&id, "path.geojson").await.status(), 200);
    assert_eq!(app.export(&id, "mission.waypoints").await.status(), 200);
    // The profile's heights are the DEM's (its vertical datum), and its axis says so.
    let profile = svg(&app, &format!("/v1/plans/{id}/plot.svg?view=profile")).await;
    assert!(profile.contains("DEM vertical datum"), "{profile:.300}");
    assert!(!profile.contains("local z"));
}

/// The text of an SVG the app serves at `p` (asserting 200 and the SVG content type).
async fn svg(app: &TestApp, p: &str) -> String {
    let r = app.fetch(p).await;
    assert_eq!(r.status(), 200, "{p}");
    assert_eq!(r.headers()["content-type"], "image/svg+xml");
    r.text().await.unwrap()
}

#[tokio::test]
async fn a_stored_terrain_is_drawn_with_contours_over_its_own_heights_and_its_nodata() {
    let app = spawn().await;
    let (text, _) = ascii_grid(true);
    let (_, _, meta) = upload(&app, &text, "?crs=EPSG:32632").await;
    let id = meta["id"].as_str().unwrap();
    let top = svg(&app, &format!("/v1/terrains/{id}/plot.svg")).await;
    // levels between the lowest and highest ground (≈ 400–498 m here), not from 0
    let label = top
        .split("terrain contours ")
        .nth(1)
        .and_then(|t| t.split(" m,").next())
        .expect("a contour legend");
    let first: f64 = label.split(" to ").next().unwrap().parse().unwrap();
    assert!((400.0..500.0).contains(&first), "{label}");
    assert!(top.contains("no data (not flyable)"));
    assert!(
        top.matches("<polyline").count() > 50,
        "too few contour segments"
    );
    let (s, _) = app.get_json("/v1/terrains/0123/plot.svg").await;
    assert_eq!(s, 404);
}

#[tokio::test]
async fn a_tiled_lzw_geotiff_with_cut_edge_tiles_uploads_with_gdals_heights() {
    // tests/api/fixtures/README.md: written by GDAL; tiff 0.11 refuses its edge tiles
    // (image-rs/image-tiff#395), which crates/core/src/dem/lzw_tiles.rs decodes instead
    let file = include_bytes!("fixtures/lzw-cut-tiles-int32.tif");
    let app = spawn().await;
    let r = app
        .post_raw("/v1/terrains", "image/tiff", file.to_vec())
        .await;
    assert_eq!(r.status(), 201);
    let m: Value = r.json().await.unwrap();
    assert_eq!(
        (m["rows"].as_u64(), m["cols"].as_u64()),
        (Some(37), Some(53))
    );
    // rasterio reads min 754, max 843
    assert_eq!(m["height_range_m"], json!([754.0, 843.0]), "{m}");
    assert_eq!(m["crs"], "EPSG:32632");
}

#[tokio::test]
async fn a_crs_given_with_a_geotiff_is_a_400_bad_parameter_in_plain_words() {
    let file = include_bytes!("fixtures/lzw-cut-tiles-int32.tif");
    let app = spawn().await;
    let r = app
        .post_raw("/v1/terrains?crs=EPSG:32632", "image/tiff", file.to_vec())
        .await;
    assert_eq!(r.status(), 400);
    let p: Value = r.json().await.unwrap();
    assert_eq!(p["code"], "bad_parameter", "{p}");
    let detail = p["detail"].as_str().unwrap();
    assert!(
        detail.contains("EPSG:32632") && detail.contains("GeoKeys"),
        "{p}"
    );
    assert!(!detail.contains("Utm {"), "no Rust debug text: {p}");
}

/// A local ASCII grid of `n` × `n` heights written with 6 decimals (≈ 11 bytes a node), `k` making
/// files of the same size different.
fn big_grid(n: usize, k: usize) -> String {
    let mut text = format!("ncols {n}\nnrows {n}\nxllcorner 0\nyllcorner 0\ncellsize 10\n");
    for r in 0..n {
        let row: Vec<String> = (0..n)
            .map(|c| format!("{:.6}", 400.0 + (r * n + c + k) as f64 * 1e-6))
            .collect();
        text.push_str(&row.join(" "));
        text.push('\n');
    }
    text
}

#[tokio::test]
async fn a_raster_over_max_terrain_nodes_is_a_422_naming_the_limit() {
    let app = spawn_with(|s| s.max_terrain_nodes = 3000).await;
    let (text, _) = ascii_grid(false);
    let (s, _, p) = upload(&app, &text, "?crs=EPSG:32632").await;
    assert_eq!(s, 422, "{p}");
    assert_eq!(p["code"], "limit_exceeded", "{p}");
    assert!(
        p["detail"]
            .as_str()
            .unwrap()
            .contains("max_terrain_nodes = 3000"),
        "{p}"
    );
}

#[tokio::test]
async fn terrains_count_toward_the_tenant_quota_and_a_deletion_frees_it() {
    let app = spawn_with(|s| s.terrain_quota_mb = 1).await;
    let (a, b) = (big_grid(250, 0), big_grid(250, 1));
    assert!(a.len() > 600_000 && a.len() < 1 << 20, "{}", a.len());
    let (s, _, first) = upload(&app, &a, "").await;
    assert_eq!(s, 201, "{first}");
    let (s, _, p) = upload(&app, &b, "").await;
    assert_eq!(s, 422, "{p}");
    let detail = p["detail"].as_str().unwrap();
    assert!(detail.contains("terrain_quota_mb = 1"), "{p}");
    // the same file again is no new byte: still 200
    let (s, _, _) = upload(&app, &a, "").await;
    assert_eq!(s, 200);
    let r = app.delete(&format!("/v1/terrains/{}", id_of(&first)));
    assert_eq!(r.send().await.unwrap().status(), 204);
    let (s, _, p) = upload(&app, &b, "").await;
    assert_eq!(s, 201, "{p}");
}

#[tokio::test]
async fn bad_terrain_files_and_points_are_clear_4xx() {
    let app = spawn_with(|s| s.max_terrain_bytes = 100_000).await;
    let (text, _) = ascii_grid(true);
    let (s, _, p) = upload(&app, "II*\0garbage", "").await;
    assert_eq!(s, 422, "{p}");
    assert!(p["detail"].as_str().unwrap().contains("GeoTIFF"), "{p}");
    let (s, _, p) = upload(&app, &text, "?crs=EPSG:3857").await;
    assert_eq!(s, 400, "{p}");
    let detail = p["detail"].as_str().unwrap();
    assert!(
        detail.contains("EPSG:3857") && detail.contains("Web Mercator"),
        "{p}"
    );
    let (s, _, p) = upload(&app, &"1 ".repeat(60_000), "").await;
    assert_eq!(s, 413, "{p}");
    assert!(
        p["detail"]
            .as_str()
            .unwrap()
            .contains("max_terrain_bytes = 100000"),
        "{p}"
    );
    let (_, _, meta) = upload(&app, &text, "?crs=EPSG:32632").await;
    // A start over the nodata column (east edge) is refused, naming the point.
    // (0.982 of the way east lies between the last two columns of pixel centres, the last one nodata.)
    let mut start = geo(&meta, 0.982, 0.5, 0.0);
    start.as_object_mut().unwrap().remove("agl_m");
    start["alt_m"] = json!(600.0);
    let body = json!({"terrain": {"kind": "stored", "id": meta["id"]},
                      "mission": {"start": start, "goal": geo(&meta, 0.3, 0.3, 20.0)}});
    let (s, p) = status_json(app.post("/v1/plans").json(&body)).await;
    assert_eq!(s, 422, "{p}");
    assert!(
        p["errors"]
            .as_array()
            .unwrap()
            .iter()
            .any(|e| e["pointer"] == "#/mission/start"),
        "{p}"
    );
    // Geo points over a terrain without a geo-reference, and an unknown id.
    let mut local = scenario("paper-s1");
    local["mission"]["start"] = json!({"lon": 8.5, "lat": 47.0, "agl_m": 10});
    let (s, p) = status_json(app.post("/v1/plans").json(&local)).await;
    assert_eq!(
        (s, p["errors"][0]["pointer"].as_str()),
        (422, Some("#/mission/start")),
        "{p}"
    );
    let body = json!({"terrain": {"kind": "stored", "id": "no-such"}, "mission": {"start": [0, 0, 1], "goal": [1, 1, 1]}});
    let (s, p) = status_json(app.post("/v1/plans").json(&body)).await;
    assert_eq!(
        (s, p["errors"][0]["pointer"].as_str()),
        (422, Some("#/terrain/id")),
        "{p}"
    );
}

#[tokio::test]
async fn a_deleted_terrain_is_gone_for_new_plans_but_its_jobs_stay_readable() {
    let app = spawn().await;
    let (text, _) = ascii_grid(false);
    let (_, _, meta) = upload(&app, &text, "?crs=EPSG:32632").await;
    let id = meta["id"].as_str().unwrap();
    let body = json!({"terrain": {"kind": "stored", "id": id},
                      "mission": {"start": geo(&meta, 0.2, 0.2, 20.0), "goal": geo(&meta, 0.8, 0.8, 20.0)},
                      "planner": {"iterations": 10, "population": 10}});
    let (s, v) = status_json(app.post("/v1/plans?wait=30").json(&body)).await;
    assert_eq!(s, 200, "{v}");
    let job = v["id"].as_str().unwrap();
    let r = app
        .delete(&format!("/v1/terrains/{id}"))
        .send()
        .await
        .unwrap();
    assert_eq!(r.status(), 204);
    assert_eq!(app.status_of(&format!("/v1/terrains/{id}")).await, 404);
    let (s, p) = status_json(app.post("/v1/plans").json(&body)).await;
    assert_eq!(s, 422, "{p}");
    let (s, v) = app.get_json(&format!("/v1/plans/{job}")).await;
    assert_eq!((s, v["status"].as_str()), (200, Some("succeeded")), "{v}");
}

#[tokio::test]
async fn another_tenant_cannot_see_use_or_delete_a_terrain() {
    let (ka, kb) = (
        "uvp_terrain_key_a_0123456789",
        "uvp_terrain_key_b_0123456789",
    );
    let app = spawn_with(|s| with_api_keys(s, &[("farm-a", ka), ("farm-b", kb)])).await;
    let key = |t: &str| format!("Bearer uvp_terrain_key_{t}_0123456789");
    let (text, _) = ascii_grid(false);
    let r = (app.post("/v1/terrains?crs=EPSG:32632"))
        .header("Authorization", key("a"))
        .body(text)
        .send()
        .await
        .unwrap();
    assert_eq!(r.status(), 201);
    let meta: Value = r.json().await.unwrap();
    let id = meta["id"].as_str().unwrap();
    let as_b = |req: http_client::RequestBuilder| req.header("Authorization", key("b"));
    let (s, _) = status_json(as_b(app.get(&format!("/v1/terrains/{id}")))).await;
    assert_eq!(s, 404);
    let (_, list) = status_json(as_b(app.get("/v1/terrains"))).await;
    assert_eq!(list["terrains"], json!([]));
    let body = json!({"terrain": {"kind": "stored", "id": id}, "mission": {"start": geo(&meta, 0.2, 0.2, 20.0), "goal": geo(&meta, 0.8, 0.8, 20.0)}});
    let (s, p) = status_json(as_b(app.post("/v1/plans").json(&body))).await;
    assert_eq!(
        (s, p["errors"][0]["pointer"].as_str()),
        (422, Some("#/terrain/id")),
        "{p}"
    );
    let r = as_b(app.delete(&format!("/v1/terrains/{id}")))
        .send()
        .await
        .unwrap();
    assert_eq!(r.status(), 404);
    let (s, _) = status_json(
        app.get(&format!("/v1/terrains/{id}"))
            .header("Authorization", key("a")),
    )
    .await;
    assert_eq!(s, 200);
}

#[tokio::test]
async fn terrains_survive_a_restart_of_an_sqlite_backed_service() {
    let dir = DataDir::new("terrain-restart");
    let settings = || uavplan::api::config::Settings {
        bind: "127.0.0.1:0".into(),
        store: "sqlite".into(),
        data_dir: dir.path().display().to_string(),
        ..Default::default()
    };
    let (text, _) = ascii_grid(false);
    let id = {
        let st = uavplan::api::AppState::build(settings()).await.unwrap();
        let up = st
            .terrains
            .upload("", text.as_bytes(), Some("EPSG:32632"))
            .unwrap();
        assert!(up.created);
        up.meta["id"].as_str().unwrap().to_string()
    };
    let st = uavplan::api::AppState::build(settings()).await.unwrap();
    let meta = st
        .terrains
        .store()
        .meta("", &id)
        .unwrap()
        .expect("kept across the restart");
    assert_eq!(meta["rows"], 60);
    assert!(
        !st.terrains
            .upload("", text.as_bytes(), Some("EPSG:32632"))
            .unwrap()
            .created
    );
}

#[tokio::test]
async fn a_grid_in_etrs89_utm_32n_lands_where_the_same_grid_in_wgs84_utm_does_and_plans() {
    let app = spawn().await;
    let (text, _) = ascii_grid(false);
    let (s, _, etrs) = upload(&app, &text, "?crs=EPSG:25832").await;
    assert_eq!(
        (s, etrs["crs"].as_str()),
        (201, Some("EPSG:25832")),
        "{etrs}"
    );
    let (_, _, wgs) = upload(&app, &text, "?crs=EPSG:32632").await;
    // ETRS89 is WGS 84 here (PROJ's null transform); GRS80 and WGS 84 differ by < 0.1 mm
    for i in 0..4 {
        let (a, b) = (
            etrs["bounds_wgs84"][i].as_f64().unwrap(),
            wgs["bounds_wgs84"][i].as_f64().unwrap(),
        );
        assert!((a - b).abs() < 1e-8, "bounds_wgs84[{i}]: {a} vs {b}");
    }
    let body = json!({"terrain": {"kind": "stored", "id": etrs["id"]},
        "mission": {"start": geo(&etrs, 0.2, 0.2, 20.0), "goal": geo(&etrs, 0.8, 0.8, 20.0)},
        "planner": {"iterations": 20, "population": 20}});
    let (_, result) = app.plan_feasible(&body).await;
    assert_eq!(
        result["frame"]["crs"],
        json!({"kind": "projected", "epsg": 25832})
    );
}
