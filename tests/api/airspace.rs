//! No-fly zones through the real service: zones across the best route of the paper scenarios are
//! avoided (judged here, independently, by dense sampling of the returned waypoints), walled goals
//! finish infeasible at once, and every bad zone is a 422 naming its field.

use crate::helpers::*;
use serde_json::{json, Value};
use std::time::Duration;

/// Plans `body` and returns the finished job's result.
async fn result(app: &TestApp, body: &Value) -> Value {
    app.plan(body).await["result"].clone()
}

fn xyz(v: &Value) -> [f64; 3] {
    [0, 1, 2].map(|k| v[k].as_f64().unwrap())
}

/// Is `p` (horizontal) strictly inside the zone JSON widened by `buffer`, and within its band?
fn inside(zone: &Value, buffer: f64, p: [f64; 3]) -> bool {
    let floor = zone["floor_m"].as_f64().unwrap_or(f64::NEG_INFINITY);
    let ceiling = zone["ceiling_m"].as_f64().unwrap_or(f64::INFINITY);
    if p[2] < floor || p[2] > ceiling {
        return false;
    }
    if zone["kind"] == "cylinder" {
        let c = &zone["center"];
        let r = zone["radius_m"].as_f64().unwrap() + buffer;
        return (p[0] - c[0].as_f64().unwrap()).hypot(p[1] - c[1].as_f64().unwrap()) < r;
    }
    let v: Vec<[f64; 2]> = zone["vertices"]
        .as_array()
        .unwrap()
        .iter()
        .map(|q| [q[0].as_f64().unwrap(), q[1].as_f64().unwrap()])
        .collect();
    let mut odd = false;
    let mut near = f64::INFINITY;
    for i in 0..v.len() {
        let (a, b) = (v[i], v[(i + 1) % v.len()]);
        if (a[1] > p[1]) != (b[1] > p[1])
            && p[0] < a[0] + (p[1] - a[1]) / (b[1] - a[1]) * (b[0] - a[0])
        {
            odd = !odd;
        }
        let (dx, dy) = (b[0] - a[0], b[1] - a[1]);
        let t = (((p[0] - a[0]) * dx + (p[1] - a[1]) * dy) / (dx * dx + dy * dy)).clamp(0.0, 1.0);
        near = near.min((p[0] - a[0] - t * dx).hypot(p[1] - a[1] - t * dy));
    }
    odd || near < buffer
}

/// Every waypoint segment, sampled every 5 cm, is outside every zone.
fn assert_clear(result: &Value, airspace: &Value) {
    let buffer = airspace["buffer_m"].as_f64().unwrap_or(0.0);
    let w: Vec<[f64; 3]> = result["waypoints"]
        .as_array()
        .unwrap()
        .iter()
        .map(xyz)
        .collect();
    for s in w.windows(2) {
        let n = ((s[1][0] - s[0][0]).hypot(s[1][1] - s[0][1]) / 0.05)
            .ceil()
            .max(1.0) as usize;
        for i in 0..=n {
            let t = i as f64 / n as f64;
            let p = [0, 1, 2].map(|k| s[0][k] + t * (s[1][k] - s[0][k]));
            for z in airspace["no_fly"].as_array().unwrap() {
                assert!(!inside(z, buffer, p), "{p:?} is inside {z}");
            }
        }
    }
}

/// The middle waypoint of the zone-free plan of `name`.
async fn best_route_middle(app: &TestApp, name: &str) -> [f64; 3] {
    let r = result(app, &scenario(name)).await;
    let w = r["waypoints"].as_array().unwrap();
    xyz(&w[w.len() / 2])
}

#[tokio::test]
async fn zones_across_the_best_route_of_paper_scenarios_are_avoided_and_the_path_verifies() {
    let app = spawn().await;
    for name in ["paper-s1", "paper-s2"] {
        let m = best_route_middle(&app, name).await;
        let cases = [
            // a cylinder without a ceiling
            json!({"no_fly": [{"kind": "cylinder", "center": [m[0], m[1]], "radius_m": 6, "name": "mast"}]}),
            // a prism with floor and ceiling: under the route's height, so it may be overflown
            json!({"no_fly": [{"kind": "polygon", "floor_m": 0, "ceiling_m": m[2] - 5.0,
                "vertices": [[m[0] - 8.0, m[1] - 8.0], [m[0] + 8.0, m[1] - 8.0], [m[0] + 8.0, m[1] + 8.0], [m[0] - 8.0, m[1] + 8.0]]}]}),
            // a buffer around a small polygon
            json!({"buffer_m": 4, "no_fly": [{"kind": "polygon",
                "vertices": [[m[0] - 2.0, m[1] - 2.0], [m[0] + 2.0, m[1] - 2.0], [m[0], m[1] + 3.0]]}]}),
        ];
        for airspace in cases {
            let mut body = scenario(name);
            body["airspace"] = airspace.clone();
            let r = result(&app, &body).await;
            assert_eq!(
                r["feasible"], true,
                "{name} {airspace}: {}",
                r["infeasible_reason"]
            );
            assert!(r["verification"]["zone_violation"].is_null());
            assert_clear(&r, &airspace);
            assert!(r["cost"]["zones"].is_number());
        }
    }
}

#[tokio::test]
async fn zones_that_wall_the_goal_off_finish_quickly_as_infeasible_with_a_reason() {
    let app = spawn().await;
    let mut body = scenario("paper-s1");
    // four overlapping full-height bars around the goal (80, 90), reaching beyond the box edge
    let rect = |x0: f64, y0: f64, x1: f64, y1: f64| json!({"kind": "polygon", "vertices": [[x0, y0], [x1, y0], [x1, y1], [x0, y1]]});
    let bars = vec![
        rect(66.0, 76.0, 74.0, 110.0),
        rect(86.0, 76.0, 94.0, 110.0),
        rect(66.0, 76.0, 94.0, 84.0),
        rect(66.0, 96.0, 94.0, 110.0),
    ];
    body["airspace"] = json!({ "no_fly": bars });
    let t = std::time::Instant::now();
    let r = result(&app, &body).await;
    assert!(t.elapsed() < Duration::from_secs(10), "{:?}", t.elapsed());
    assert_eq!(r["feasible"], false);
    assert!(
        r["infeasible_reason"]
            .as_str()
            .unwrap()
            .contains("wall the goal off"),
        "{r}"
    );
}

#[tokio::test]
async fn every_bad_zone_is_a_422_naming_its_field() {
    let app = spawn().await;
    let cases = [
        (
            json!({"no_fly": [{"kind": "cylinder", "center": [50, 50], "radius_m": -1}]}),
            "#/airspace/no_fly/0/radius_m",
            "must be greater than 0",
        ),
        (
            json!({"no_fly": [{"kind": "polygon", "vertices": [[0, 0], [5, 5]]}]}),
            "#/airspace/no_fly/0/vertices",
            "at least 3 vertices",
        ),
        (
            json!({"no_fly": [{"kind": "polygon", "vertices": [[0, 0], [10, 10], [10, 0], [0, 10]]}]}),
            "#/airspace/no_fly/0/vertices",
            "intersects itself",
        ),
        (
            json!({"no_fly": [{"kind": "cylinder", "center": [50, 50], "radius_m": 3, "floor_m": 90, "ceiling_m": 10}]}),
            "#/airspace/no_fly/0/floor_m",
            "must be below ceiling_m",
        ),
        (
            json!({"no_fly": [{"kind": "cylinder", "center": [12, 12], "radius_m": 5, "name": "shed"}]}),
            "#/mission/start",
            "inside no-fly zone 0 \"shed\"",
        ),
        (
            json!({"no_fly": [{"kind": "polygon", "vertices": [[70, 80], [90, 80], [90, 100], [70, 100]]}]}),
            "#/mission/goal",
            "inside no-fly zone 0",
        ),
        (
            json!({"geojson": {"type": "FeatureCollection", "features": []}}),
            "#/airspace/geojson",
            "geo-referenced terrain",
        ),
        (json!({"buffer_m": -2}), "#/airspace/buffer_m", "between 0"),
        (
            json!({"no_fly": [{"kind": "cylinder", "center": [50, "x"], "radius_m": 3}]}),
            "#/airspace/no_fly/0/center",
            "",
        ),
    ];
    for (airspace, pointer, detail) in cases {
        let mut body = scenario("paper-s1");
        body["airspace"] = airspace.clone();
        let (s, v) = status_json(app.post("/v1/plans").json(&body)).await;
        assert_eq!(s, 422, "{airspace}: {v}");
        let e = &v["errors"][0];
        assert!(
            e["pointer"].as_str().unwrap().starts_with(pointer),
            "{airspace}: {v}"
        );
        assert!(
            e["detail"].as_str().unwrap().contains(detail),
            "{airspace}: {v}"
        );
    }
}

#[tokio::test]
async fn a_replan_from_one_third_along_a_finished_path_avoids_a_new_zone_across_the_rest() {
    let app = spawn().await;
    let old = scenario("paper-s1");
    let done = app.plan(&old).await;
    let id = id_of(&done);
    let w = done["result"]["waypoints"].as_array().unwrap().clone();
    let from = xyz(&w[w.len() / 3]);
    let ahead = xyz(&w[2 * w.len() / 3]);
    let zone =
        json!({"kind": "cylinder", "center": [ahead[0], ahead[1]], "radius_m": 5, "name": "crane"});
    let body = json!({"from": from, "airspace": {"no_fly": [zone]}});
    let replan = format!("/v1/plans/{id}/replan");
    let send = |b: &Value, key: &str| app.post(&replan).header("Idempotency-Key", key).json(b);
    let r = send(&body, "replan-1").send().await.unwrap();
    let loc = r.headers()["location"].to_str().unwrap().to_string();
    let new_id = accepted_id(r).await;
    assert_eq!(loc, format!("/v1/plans/{new_id}"));
    assert_ne!(new_id, id);
    // the same key and body again: the same job
    let (_, again) = status_json(send(&body, "replan-1")).await;
    assert_eq!(again["id"], new_id.as_str());
    let res = &feasible_result(&app.wait_succeeded(&new_id).await);
    assert_eq!(xyz(&res["waypoints"][0]), from);
    let last = res["waypoints"].as_array().unwrap().last().unwrap().clone();
    assert_eq!(xyz(&last), xyz(&old["mission"]["goal"]));
    assert_clear(res, &json!({"no_fly": [zone]}));
}

#[tokio::test]
async fn a_bad_replan_names_the_field_of_its_own_body() {
    let app = spawn().await;
    let id = app.submit_id(&quick_s1(5)).await;
    app.wait_done(&id, PATIENCE).await;
    let replan = format!("/v1/plans/{id}/replan");
    let cases = [
        (json!({"from": [30, 30, 500]}), "#/from/2"),
        (
            json!({"from": [30, 30, 300], "airspace": {"no_fly": [{"kind": "cylinder", "center": [30, 30], "radius_m": 5}]}}),
            "#/from",
        ),
        (
            json!({"from": [30, 30, 300], "airspace": {"no_fly": [{"kind": "cylinder", "center": [60, 60], "radius_m": 0}]}}),
            "#/airspace/no_fly/0/radius_m",
        ),
    ];
    for (body, pointer) in cases {
        let (s, v) = status_json(app.post(&replan).json(&body)).await;
        assert_eq!(s, 422, "{body}: {v}");
        assert_eq!(v["errors"][0]["pointer"], pointer, "{body}: {v}");
    }
    let (s, _) = status_json(
        app.post("/v1/plans/no-such-job/replan")
            .json(&json!({"from": [30, 30, 300]})),
    )
    .await;
    assert_eq!(s, 404);
}

/// The turn (degrees) of the polyline at vertex `i`, from the waypoints themselves.
fn turn_at(w: &[[f64; 3]], i: usize) -> f64 {
    let (u, v) = (
        [0, 1, 2].map(|k| w[i][k] - w[i - 1][k]),
        [0, 1, 2].map(|k| w[i + 1][k] - w[i][k]),
    );
    let dot: f64 = (0..3).map(|k| u[k] * v[k]).sum();
    let n = |a: [f64; 3]| a.iter().map(|x| x * x).sum::<f64>().sqrt();
    (dot / (n(u) * n(v))).clamp(-1.0, 1.0).acos().to_degrees()
}

/// Indices of `via` among the vertices of `w` (each must be one, exactly).
fn via_vertices(w: &[[f64; 3]], via: &[[f64; 3]]) -> Vec<usize> {
    via.iter()
        .map(|p| {
            w.iter()
                .position(|q| q == p)
                .unwrap_or_else(|| panic!("via point {p:?} is not a vertex"))
        })
        .collect()
}

fn points(v: &Value) -> Vec<[f64; 3]> {
    v.as_array().unwrap().iter().map(xyz).collect()
}

#[tokio::test]
async fn a_via_mission_passes_every_via_point_exactly_in_order_within_the_turn_guarantee() {
    let app = spawn().await;
    let mut body = scenario("paper-s1");
    let via = [[20.0, 60.0, 150.0], [55.0, 85.0, 200.0]];
    body["mission"]["via"] = json!(via);
    let (id, res) = app.plan_feasible(&body).await;
    let w = points(&res["waypoints"]);
    assert_eq!(w[0], xyz(&body["mission"]["start"]));
    assert_eq!(*w.last().unwrap(), xyz(&body["mission"]["goal"]));
    let at = via_vertices(&w, &via);
    assert!(0 < at[0] && at[0] < at[1] && at[1] < w.len() - 1, "{at:?}");
    let reported: Vec<f64> = res["via_turn_deg"]
        .as_array()
        .unwrap()
        .iter()
        .map(|t| t.as_f64().unwrap())
        .collect();
    assert_eq!(reported.len(), 2);
    for (k, &i) in at.iter().enumerate() {
        let turn = turn_at(&w, i);
        assert!(turn <= 45.0, "turn {turn}° at via point {k}");
        assert!(
            (turn - reported[k]).abs() < 1e-6,
            "{turn} vs {}",
            reported[k]
        );
    }
    // a replan from one third along keeps the via points still ahead, exactly and in order
    let from = w[w.len() / 3];
    let ahead: Vec<[f64; 3]> = via
        .iter()
        .zip(&at)
        .filter(|(_, &i)| i > w.len() / 3)
        .map(|(p, _)| *p)
        .collect();
    let r = (app.post(&format!("/v1/plans/{id}/replan")))
        .json(&json!({"from": from}))
        .send();
    let (_, res) = app.follow_feasible(r.await.unwrap()).await;
    let w2 = points(&res["waypoints"]);
    assert_eq!(w2[0], from);
    let at2 = via_vertices(&w2, &ahead);
    assert!(at2.windows(2).all(|p| p[0] < p[1]), "{at2:?}");
    assert!(at2.iter().all(|&i| turn_at(&w2, i) <= 45.0));
}
