//! Exports of plans with no-fly zones, a via point or a coverage field: the QGC fence, the sprayer
//! commands, the GeoJSON features, the KML folders and the plots, judged against the request's
//! shapes and the job's waypoints (positions read back through the origin's tangent plane).

use crate::coverage::{dist_seg, inside};
use crate::helpers::{scenario, spawn, TestApp};
use serde_json::{json, Value};
use uavplan_core::geo::Origin;

const ORIGIN: Origin = Origin {
    lat: 47.0,
    lon: 8.5,
    alt_m: 400.0,
};

/// Status, the `X-Uavplan-Fence-Omitted` header and the body of an export.
async fn get(app: &TestApp, id: &str, q: &str) -> (u16, Option<String>, String) {
    let r = app.export(id, q).await;
    let omitted =
        (r.headers().get("x-uavplan-fence-omitted")).map(|v| v.to_str().unwrap().to_string());
    (r.status().as_u16(), omitted, r.text().await.unwrap())
}

fn xy(v: &Value) -> [f64; 2] {
    [v[0].as_f64().unwrap(), v[1].as_f64().unwrap()]
}

/// Local `[x, y]` of a `[lat, lon]` pair.
fn local(lat_lon: &Value) -> [f64; 2] {
    let p = ORIGIN.to_local(
        lat_lon[0].as_f64().unwrap(),
        lat_lon[1].as_f64().unwrap(),
        0.0,
    );
    [p[0], p[1]]
}

fn ring_dist(p: [f64; 2], r: &[[f64; 2]]) -> f64 {
    (0..r.len())
        .map(|i| {
            let (a, b) = (r[i], r[(i + 1) % r.len()]);
            dist_seg(p, [a[0], a[1], 0.0], [b[0], b[1], 0.0])
        })
        .fold(f64::INFINITY, f64::min)
}

/// paper-s1-airspace with an origin, a via point and a full-height concave polygon off the route;
/// the barn (ceiling 120 m) is stretched across the box, so every path to the via point overflies it.
fn airspace_body() -> Value {
    let mut b = scenario("paper-s1-airspace");
    b["mission"]["origin"] = json!(ORIGIN);
    b["mission"]["via"] = json!([[50, 80, 150]]);
    b["airspace"]["no_fly"][1]["vertices"] = json!([[0, 30], [100, 30], [100, 45], [0, 45]]);
    b["airspace"]["no_fly"]
        .as_array_mut()
        .unwrap()
        .push(json!({"kind": "polygon", "name": "hedge",
        "vertices": [[70, 5], [95, 5], [95, 30], [88, 30], [88, 14], [70, 14]]}));
    b
}

#[tokio::test]
async fn a_plan_with_zones_exports_them_as_a_qgc_fence_geojson_features_kml_folders_and_plot_hatches(
) {
    let app = spawn().await;
    let body = airspace_body();
    let (id, res) = app.plan_feasible(&body).await;
    let path: Vec<[f64; 2]> = res["waypoints"]
        .as_array()
        .unwrap()
        .iter()
        .map(xy)
        .collect();
    let zones = body["airspace"]["no_fly"].as_array().unwrap();
    let ring =
        |z: &Value| -> Vec<[f64; 2]> { z["vertices"].as_array().unwrap().iter().map(xy).collect() };
    // the barn (zone 1, ceiling 120 m) is overflown: its widened shape (5 m buffer) holds a waypoint
    let barn = ring(&zones[1]);
    assert!(path
        .iter()
        .any(|p| inside(&barn, *p) || ring_dist(*p, &barn) < 5.0));

    let (s, h, text) = get(&app, &id, "mission.plan").await;
    assert_eq!(s, 200);
    assert_eq!(h.as_deref(), Some("1"), "the overflown barn is left out");
    let fence = &serde_json::from_str::<Value>(&text).unwrap()["geoFence"];
    assert_eq!(fence["version"], 2);
    let circles = fence["circles"].as_array().unwrap();
    assert_eq!(circles.len(), 1);
    assert_eq!(
        (
            circles[0]["version"].as_u64(),
            circles[0]["inclusion"].as_bool()
        ),
        (Some(1), Some(false))
    );
    assert!(
        (circles[0]["circle"]["radius"].as_f64().unwrap() - 13.0).abs() < 1e-9,
        "8 m + 5 m buffer"
    );
    let c = local(&circles[0]["circle"]["center"]);
    assert!(
        (c[0] - 45.0).abs() < 1e-6 && (c[1] - 52.0).abs() < 1e-6,
        "{c:?}"
    );
    let polys = fence["polygons"].as_array().unwrap();
    assert_eq!(polys.len(), 1, "the hedge");
    let hedge = ring(&zones[2]);
    let fence_ring: Vec<[f64; 2]> = polys[0]["polygon"]
        .as_array()
        .unwrap()
        .iter()
        .map(local)
        .collect();
    for p in &fence_ring {
        let d = ring_dist(*p, &hedge);
        assert!(
            (d - 5.0).abs() < 1e-3 && !inside(&hedge, *p),
            "fence vertex {p:?} is {d} m from the hedge"
        );
    }
    assert!(
        path.iter().all(|p| !inside(&fence_ring, *p)),
        "the path stays out of the fence"
    );

    let (_, _, g) = get(&app, &id, "path.geojson").await;
    let g: Value = serde_json::from_str(&g).unwrap();
    assert_eq!(g["type"], "FeatureCollection");
    let feats = g["features"].as_array().unwrap();
    let of = |k: &str| {
        feats
            .iter()
            .filter(|f| f["properties"]["feature"] == k)
            .collect::<Vec<_>>()
    };
    assert_eq!(of("path").len(), 1);
    let gz = of("no_fly_zone");
    assert_eq!(gz.len(), 3);
    assert_eq!(
        (
            gz[1]["properties"]["name"].as_str(),
            gz[1]["properties"]["ceiling_m"].as_f64()
        ),
        (Some("barn"), Some(120.0))
    );
    assert!(gz[0]["properties"]["floor_m"].is_null() && gz[0]["properties"]["ceiling_m"].is_null());
    let mast = gz[0]["geometry"]["coordinates"][0].as_array().unwrap();
    assert_eq!(mast.len(), 65, "64 vertices, closed");
    assert!(mast.iter().all(|p| {
        let q = ORIGIN.to_local(p[1].as_f64().unwrap(), p[0].as_f64().unwrap(), 0.0);
        ((q[0] - 45.0).hypot(q[1] - 52.0) - 13.0).abs() < 1e-3
    }));
    let via = of("via");
    assert_eq!(via.len(), 1);
    let v = &via[0]["geometry"]["coordinates"];
    let q = ORIGIN.to_local(
        v[1].as_f64().unwrap(),
        v[0].as_f64().unwrap(),
        v[2].as_f64().unwrap(),
    );
    assert!(
        uavplan_core::geom::dist(&q, &[50.0, 80.0, 150.0]) < 1e-3,
        "{q:?}"
    );

    let (_, _, k) = get(&app, &id, "path.kml").await;
    assert!(
        k.contains("<Folder><name>No-fly zones</name>")
            && k.contains("<Folder><name>Via points</name>")
    );
    assert_eq!(k.matches("<extrude>1</extrude>").count(), 3);
    let barn_roof = k
        .split("no-fly zone 1 \"barn\"")
        .nth(1)
        .unwrap()
        .split("<coordinates>")
        .nth(1)
        .unwrap();
    let alt: f64 = barn_roof
        .split(' ')
        .next()
        .unwrap()
        .split(',')
        .nth(2)
        .unwrap()
        .parse()
        .unwrap();
    assert!(
        (alt - 520.0).abs() < 1e-3,
        "the barn's roof is at its ceiling (AMSL): {alt}"
    );

    let (_, _, svg) = get(&app, &id, "plot.svg?view=top").await;
    assert!(
        svg.matches("stroke=\"#D61C1C\"").count() > 10,
        "zone outlines and hatch"
    );
    assert!(svg.contains("fill=\"#7828A0\""), "the via point");
    app.shutdown().await.unwrap();
}

#[tokio::test]
async fn a_coverage_plan_switches_the_sprayer_around_every_spray_segment_in_every_export() {
    let app = spawn().await;
    let mut body = scenario("coverage-ridge");
    body["mission"]["origin"] = json!(ORIGIN);
    let (id, res) = app.plan_feasible(&body).await;
    let wps = res["waypoints"].as_array().unwrap();
    let spray: Vec<(usize, usize)> = (res["segments"].as_array().unwrap().iter())
        .filter(|s| s["kind"] == "spray")
        .map(|s| {
            (
                s["from"].as_u64().unwrap() as usize,
                s["to"].as_u64().unwrap() as usize,
            )
        })
        .collect();
    assert!(spray.len() > 10);

    let (_, _, text) = get(&app, &id, "mission.waypoints").await;
    let rows: Vec<Vec<&str>> = text
        .lines()
        .skip(1)
        .map(|l| l.split('\t').collect())
        .collect();
    let mut last_wp = None;
    let (mut on, mut off) = (Vec::new(), Vec::new());
    for r in &rows[2..] {
        match r[3] {
            "16" => last_wp = Some([r[8], r[9], r[10]].map(|v| v.parse::<f64>().unwrap())),
            "216" => {
                let [la, lo, al] = last_wp.unwrap();
                let at = ORIGIN.to_local(la, lo, al);
                if r[4] == "1" {
                    on.push(at)
                } else {
                    off.push(at)
                }
            }
            _ => {}
        }
    }
    let p = |i: usize| [0, 1, 2].map(|k| wps[i][k].as_f64().unwrap());
    assert_eq!((on.len(), off.len()), (spray.len(), spray.len()));
    for ((a, b), (s, e)) in spray.iter().zip(on.iter().zip(&off)) {
        assert!(
            uavplan_core::geom::dist(s, &p(*a)) < 2e-3
                && uavplan_core::geom::dist(e, &p(*b)) < 2e-3,
            "spray {a}–{b}"
        );
    }

    for q in ["mission.waypoints", "mission.plan?max_waypoints=400"] {
        let r = app.export(&id, q).await;
        assert_eq!(
            r.headers()["x-uavplan-feasible"],
            "true",
            "{q}: the export is verified segment by segment, spray lines in their band"
        );
    }
    let (_, _, plan) = get(&app, &id, "mission.plan?firmware=px4&max_waypoints=400").await;
    let items = serde_json::from_str::<Value>(&plan).unwrap()["mission"]["items"].clone();
    let acts: Vec<f64> = (items.as_array().unwrap().iter())
        .filter(|i| i["command"] == 187)
        .map(|i| i["params"][0].as_f64().unwrap())
        .collect();
    assert_eq!(
        acts.len(),
        2 * spray.len(),
        "simplification keeps every spray segment"
    );
    assert!(acts.chunks(2).all(|c| c == [1.0, -1.0]));
    let (s, _, p) = get(&app, &id, "mission.plan?max_waypoints=20").await;
    assert_eq!(s, 422, "fewer waypoints than segment ends: {p}");
    assert!(p.contains("segment ends"), "{p}");

    let (_, _, g) = get(&app, &id, "path.geojson").await;
    let g: Value = serde_json::from_str(&g).unwrap();
    let kinds: Vec<&str> = (g["features"].as_array().unwrap().iter())
        .filter(|f| f["properties"]["feature"] == "segment")
        .map(|f| f["properties"]["kind"].as_str().unwrap())
        .collect();
    assert_eq!(kinds.iter().filter(|k| **k == "spray").count(), spray.len());
    assert_eq!(kinds.len(), res["segments"].as_array().unwrap().len());
    let (_, _, k) = get(&app, &id, "path.kml").await;
    let folder = k
        .split("<Folder><name>Spray lines</name>")
        .nth(1)
        .unwrap()
        .split("</Folder>")
        .next()
        .unwrap();
    assert_eq!(
        folder.matches("<styleUrl>#spray</styleUrl>").count(),
        spray.len()
    );
    let (_, _, svg) = get(&app, &id, "plot.svg?view=profile").await;
    assert!(svg.contains("spray band 2.5–3.5 m above the ground"));
    app.shutdown().await.unwrap();
}
