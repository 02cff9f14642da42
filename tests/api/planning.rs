//! Submit → stream → fetch, with the returned path judged independently on the exact terrain.

use crate::helpers::*;
use serde_json::Value;

/// Exact Eq. 1 from the scenario JSON, independent of the crate.
pub(crate) fn ground(terrain: &Value, x: f64, y: f64) -> f64 {
    terrain["peaks"]
        .as_array()
        .unwrap()
        .iter()
        .map(|p| {
            let (cx, cy) = (
                p["center"][0].as_f64().unwrap(),
                p["center"][1].as_f64().unwrap(),
            );
            let (sx, sy) = (
                p["spread"][0].as_f64().unwrap(),
                p["spread"][1].as_f64().unwrap(),
            );
            p["height"].as_f64().unwrap()
                * (-((x - cx) / sx).powi(2) - ((y - cy) / sy).powi(2)).exp()
        })
        .sum()
}

#[tokio::test]
async fn a_submitted_scenario_streams_monotone_progress_then_a_result_whose_polyline_clears_the_exact_terrain(
) {
    let app = spawn().await;
    let body = scenario("paper-s1");
    let r = app.submit(&body).await;
    assert_eq!(r.status().as_u16(), 202);
    let loc = r
        .headers()
        .get("location")
        .unwrap()
        .to_str()
        .unwrap()
        .to_string();
    let job: Value = r.json().await.unwrap();
    assert_eq!(loc, format!("/v1/plans/{}", job["id"].as_str().unwrap()));
    let id = id_of(&job);
    let (status, events) = app.events(&id, None).await;
    assert_eq!(status, 200);
    let names = names(&events);
    assert_eq!(names.first(), Some(&"status"), "{names:?}");
    assert_eq!(names.last(), Some(&"result"), "{names:?}");
    let best: Vec<f64> = events
        .iter()
        .filter(|e| e.name == "progress")
        .filter_map(|e| e.data["best_cost"].as_f64())
        .collect();
    assert!(!best.is_empty(), "no progress events: {names:?}");
    assert!(
        best.windows(2).all(|w| w[1] <= w[0]),
        "best cost increased: {best:?}"
    );
    let ids: Vec<u64> = events.iter().map(|e| e.id).collect();
    assert!(
        ids.windows(2).all(|w| w[1] > w[0]),
        "event ids not strictly increasing: {ids:?}"
    );

    let (code, done) = app.get_json(&loc).await;
    assert_eq!(code, 200);
    assert_eq!(done["status"], "succeeded");
    let res = &done["result"];
    assert_eq!(res["feasible"], true);
    let wps: Vec<[f64; 3]> = serde_json::from_value(res["waypoints"].clone()).unwrap();
    let start: [f64; 3] = serde_json::from_value(body["mission"]["start"].clone()).unwrap();
    let goal: [f64; 3] = serde_json::from_value(body["mission"]["goal"].clone()).unwrap();
    assert_eq!((wps[0], *wps.last().unwrap()), (start, goal));
    // Independent judgement: every segment sampled every 5 cm against Eq. 1 computed here.
    let terrain = &body["terrain"];
    let mut length = 0.0;
    let mut min_clear = f64::INFINITY;
    for w in wps.windows(2) {
        let (a, b) = (w[0], w[1]);
        let l = ((b[0] - a[0]).powi(2) + (b[1] - a[1]).powi(2) + (b[2] - a[2]).powi(2)).sqrt();
        length += l;
        let k = (l / 0.05).ceil() as usize + 1;
        for i in 0..=k {
            let s = i as f64 / k as f64;
            let p = [
                a[0] + (b[0] - a[0]) * s,
                a[1] + (b[1] - a[1]) * s,
                a[2] + (b[2] - a[2]) * s,
            ];
            assert!(
                (0.0..=100.0).contains(&p[0])
                    && (0.0..=100.0).contains(&p[1])
                    && (0.0..=400.0).contains(&p[2]),
                "outside the box at {p:?}"
            );
            min_clear = min_clear.min(p[2] - ground(terrain, p[0], p[1]));
        }
    }
    assert!(
        min_clear >= -1e-6,
        "the polyline dips {min_clear} m into the terrain"
    );
    assert!((length - res["length_m"].as_f64().unwrap()).abs() < 1e-6);
    assert!(
        (160.312..160.312 * 1.02).contains(&length),
        "length {length}"
    );
    for k in ["length", "terrain", "boundary", "energy", "total"] {
        assert!(res["cost"][k].is_number(), "cost.{k}");
    }
    for k in [
        "total_j",
        "total_wh",
        "flight_time_s",
        "cruise_j",
        "vertical_j",
        "climb_j",
    ] {
        assert!(res["energy"][k].as_f64().unwrap() >= 0.0, "energy.{k}");
    }
    assert_eq!(res["convergence"].as_array().unwrap().len(), 201);
    app.shutdown().await.unwrap();
}

#[tokio::test]
async fn the_same_request_and_seed_return_the_same_path_bit_for_bit() {
    let app = spawn().await;
    let mut body = quick_s1(40);
    body["planner"]["seed"] = 1234.into();
    let mut paths = Vec::new();
    for _ in 0..2 {
        let v = app.plan_now(&body).await;
        paths.push(serde_json::to_string(&v["result"]["waypoints"]).unwrap());
    }
    assert_eq!(paths[0], paths[1]);
    app.shutdown().await.unwrap();
}

#[tokio::test]
async fn prefer_wait_returns_the_finished_job_in_one_call() {
    let app = spawn().await;
    let r = (app.post("/v1/plans").header("Prefer", "wait=60"))
        .json(&quick_s1(30))
        .send()
        .await
        .unwrap();
    assert_eq!(r.status().as_u16(), 200);
    let v: Value = r.json().await.unwrap();
    assert_eq!(v["status"], "succeeded");
    assert!(v["result"]["waypoints"].as_array().unwrap().len() > 2);
    app.shutdown().await.unwrap();
}

#[tokio::test]
async fn every_algorithm_runs_through_the_service() {
    let app = spawn().await;
    let (_, algs) = app.get_json("/v1/algorithms").await;
    let names: Vec<String> = algs
        .as_array()
        .unwrap()
        .iter()
        .map(|a| a["name"].as_str().unwrap().to_string())
        .collect();
    assert_eq!(names.len(), 9);
    for name in names {
        let mut b = quick_s1(10);
        b["planner"]["algorithm"] = name.clone().into();
        b["planner"]["pipeline"] = "paper".into();
        let (s, v) = status_json(app.post("/v1/plans?wait=60").json(&b)).await;
        assert_eq!(s, 200, "{name}");
        assert_eq!(v["result"]["algorithm"], name.as_str());
    }
    app.shutdown().await.unwrap();
}
