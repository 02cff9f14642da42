//! Every error class with its status and problem body.

use crate::helpers::*;
use crate::http_client;
use serde_json::Value;

async fn problem(r: http_client::Response) -> (u16, Value) {
    let s = r.status().as_u16();
    assert_eq!(
        r.headers()
            .get("content-type")
            .map(|v| v.to_str().unwrap().to_string())
            .as_deref(),
        Some("application/problem+json"),
        "status {s}"
    );
    let v: Value = r.json().await.unwrap();
    assert_eq!(v["status"].as_u64(), Some(s as u64));
    assert!(
        v["title"].is_string()
            && v["detail"].is_string()
            && v["code"].is_string()
            && v["request_id"].is_string(),
        "{v}"
    );
    (s, v)
}

#[tokio::test]
async fn malformed_json_is_400() {
    let app = spawn().await;
    let r = app
        .post_raw("/v1/plans", "application/json", "{not json")
        .await;
    let (s, v) = problem(r).await;
    assert_eq!((s, v["code"].as_str()), (400, Some("malformed_json")));
}

#[tokio::test]
async fn a_wrong_content_type_is_415() {
    let app = spawn().await;
    let r = app.post_raw("/v1/plans", "text/plain", "{}").await;
    assert_eq!(problem(r).await.0, 415);
}

#[tokio::test]
async fn curl_dash_d_with_its_default_form_content_type_is_accepted_as_json() {
    let app = spawn().await;
    let body = serde_json::to_vec(&quick_s1(5)).unwrap();
    let r = (app.post_raw("/v1/plans", "application/x-www-form-urlencoded", body)).await;
    assert_eq!(r.status().as_u16(), 202);
}

#[tokio::test]
async fn a_body_over_the_limit_is_413_naming_the_limit() {
    let app = spawn_with(|s| s.max_body_bytes = 2000).await;
    let r = app.submit(&scenario("paper-s4")).await;
    let (s, v) = problem(r).await;
    assert_eq!(s, 413);
    assert!(
        v["detail"]
            .as_str()
            .unwrap()
            .contains("max_body_bytes = 2000"),
        "{v}"
    );
}

#[tokio::test]
async fn a_start_under_the_terrain_is_422_with_a_pointer_and_the_ground_height() {
    let app = spawn().await;
    let mut b = scenario("paper-s1");
    b["mission"]["start"] = serde_json::json!([40.0, 52.0, 10.0]);
    let (s, v) = problem(app.submit(&b).await).await;
    assert_eq!(s, 422);
    assert_eq!(v["errors"][0]["pointer"], "#/mission/start/2");
    assert!(
        v["errors"][0]["detail"]
            .as_str()
            .unwrap()
            .contains("below terrain (ground"),
        "{v}"
    );
}

#[tokio::test]
async fn hostile_values_are_422_never_500() {
    let app = spawn().await;
    let cases: Vec<(&str, Value)> = vec![
        ("nan as string", serde_json::json!({"terrain": {"kind": "peaks", "size": ["NaN", 1, 1], "peaks": []}, "mission": {"start": [0,0,0], "goal": [1,1,1]}})),
        ("negative size", serde_json::json!({"terrain": {"kind": "peaks", "size": [-100, 100, 400], "peaks": [{"center":[1,1],"height":1,"spread":[1,1]}]}, "mission": {"start": [0,0,10], "goal": [1,1,10]}})),
        ("empty peaks", serde_json::json!({"terrain": {"kind": "peaks", "size": [100, 100, 400], "peaks": []}, "mission": {"start": [0,0,10], "goal": [1,1,10]}})),
        ("start == goal", serde_json::json!({"terrain": {"kind": "peaks", "size": [100, 100, 400], "peaks": [{"center":[50,50],"height":1,"spread":[1,1]}]}, "mission": {"start": [5,5,10], "goal": [5,5,10]}})),
        ("outside the box", serde_json::json!({"terrain": {"kind": "peaks", "size": [100, 100, 400], "peaks": [{"center":[50,50],"height":1,"spread":[1,1]}]}, "mission": {"start": [500,5,10], "goal": [5,5,1000]}})),
        ("ragged grid", serde_json::json!({"terrain": {"kind": "grid", "cell_size_m": 1, "max_altitude_m": 10, "heights": [[0,0],[0]]}, "mission": {"start": [0,0,1], "goal": [1,1,1]}})),
        ("unknown algorithm", { let mut b = scenario("paper-s1"); b["planner"] = serde_json::json!({"algorithm": "pso"}); b }),
        ("unknown parameter", { let mut b = scenario("paper-s1"); b["planner"] = serde_json::json!({"params": {"kk": 1}}); b }),
        ("absurd budget", { let mut b = scenario("paper-s1"); b["planner"] = serde_json::json!({"population": 1000, "iterations": 20000}); b }),
        ("huge number", serde_json::from_str::<Value>(r#"{"terrain": {"kind": "peaks", "size": [1e308, 100, 400], "peaks": [{"center":[50,50],"height":1,"spread":[1,1]}]}, "mission": {"start": [0,0,10], "goal": [1,1,10]}}"#).unwrap()),
        ("unknown field", { let mut b = scenario("paper-s1"); b["mission"]["speed"] = 3.into(); b }),
    ];
    for (what, body) in cases {
        let r = app.submit(&body).await;
        let (s, v) = problem(r).await;
        assert_eq!(s, 422, "{what}: {v}");
    }
    // 1e400 does not even parse as a JSON number: malformed.
    let r = app
        .post_raw(
            "/v1/plans",
            "application/json",
            r#"{"terrain": {"kind": "peaks", "size": [1e400, 1, 1], "peaks": []}}"#,
        )
        .await;
    let (s, _) = problem(r).await;
    assert!(s == 400 || s == 422, "{s}");
}

#[tokio::test]
async fn a_limit_breach_names_the_limit_and_the_value() {
    let app = spawn().await;
    let mut b = scenario("paper-s1");
    b["planner"] = serde_json::json!({"iterations": 50000});
    let (s, v) = problem(app.submit(&b).await).await;
    assert_eq!((s, v["code"].as_str()), (422, Some("limit_exceeded")));
    assert!(
        v["errors"][0]["detail"]
            .as_str()
            .unwrap()
            .contains("50000 exceeds the limit max_iterations = 20000"),
        "{v}"
    );
}

#[tokio::test]
async fn an_unknown_job_is_404_in_every_endpoint() {
    let app = spawn().await;
    for (m, p) in [
        ("GET", "/v1/plans/nope"),
        ("GET", "/v1/plans/nope/events"),
        ("POST", "/v1/plans/nope/cancel"),
        ("DELETE", "/v1/plans/nope"),
    ] {
        let r = (app.client.request(m.parse().unwrap(), app.url(p)))
            .send()
            .await
            .unwrap();
        assert_eq!(problem(r).await.0, 404, "{m} {p}");
    }
}

#[tokio::test]
async fn discovery_and_operations_endpoints_answer() {
    let app = spawn().await;
    assert_eq!(app.status_of("/livez").await, 200);
    assert_eq!(app.status_of("/readyz").await, 200);
    let (_, l) = app.get_json("/v1/limits").await;
    assert_eq!(l["limits"]["max_iterations"], 20000);
    let (_, o) = app.get_json("/openapi.json").await;
    assert!(o["paths"]["/v1/plans"].is_object());
    assert_eq!(app.status_of("/docs/").await, 200);
    app.submit(&quick_s1(5)).await;
    let m = app.metrics().await;
    for k in [
        "uavplan_jobs{status=\"queued\"}",
        "uavplan_queue_depth",
        "uavplan_job_run_seconds_bucket",
        "uavplan_http_requests_total{",
    ] {
        assert!(m.contains(k), "metrics lack {k}:\n{m}");
    }
}

#[tokio::test]
async fn submits_beyond_the_per_client_rate_get_429_with_retry_after() {
    let app = spawn_with(|s| {
        s.rate_limit_per_minute = 6;
        s.rate_limit_burst = 2;
    })
    .await;
    for _ in 0..2 {
        assert_eq!(app.submit(&quick_s1(5)).await.status().as_u16(), 202);
    }
    let r = app.submit(&quick_s1(5)).await;
    assert!(r.headers().get("retry-after").is_some());
    let (s, v) = problem(r).await;
    assert_eq!((s, v["code"].as_str()), (429, Some("rate_limited")));
    assert_eq!(
        app.status_of("/livez").await,
        200,
        "only submits are limited"
    );
}

#[tokio::test]
async fn a_compressed_problem_is_still_a_valid_problem_with_its_request_id() {
    let app = spawn().await;
    // A client that does not decompress, to see what goes over the wire.
    let raw = http_client::Client::builder().no_gzip().build().unwrap();
    let url = app.url("/v1/plans/no-such-job/path.geojson");
    let r = raw
        .get(&url)
        .header("accept-encoding", "gzip")
        .send()
        .await
        .unwrap();
    assert_eq!(
        r.headers()["content-encoding"],
        "gzip",
        "problems are compressed when asked"
    );
    // The default test client decompresses: the body must be the problem, not bytes broken by a
    // rewrite of the compressed body.
    let (s, v) = problem(app.client.get(&url).send().await.unwrap()).await;
    assert_eq!((s, v["code"].as_str()), (404, Some("not_found")));
    app.shutdown().await.unwrap();
}

#[tokio::test]
async fn a_query_or_path_parameter_that_does_not_parse_is_a_400_problem_naming_it() {
    let app = spawn().await;
    let r = app.post("/v1/plans?wait=soon").json(&quick_s1(3)).send();
    let (s, v) = problem(r.await.unwrap()).await;
    assert_eq!((s, v["code"].as_str()), (400, Some("bad_parameter")));
    assert!(v["detail"].as_str().unwrap().contains("wait"), "{v}");
    let r = app.fetch("/v1/plans/x/path.kml?tolerance_m=null").await;
    let (s, v) = problem(r).await;
    assert_eq!(s, 400);
    assert!(v["detail"].as_str().unwrap().contains("tolerance_m"), "{v}");
    let r = app.fetch("/v1/plans/%FF").await;
    assert_eq!(problem(r).await.0, 400, "a path that is not UTF-8");
    app.shutdown().await.unwrap();
}

/// Posts `body` as JSON text: the problem's status, the whole document, and its one field error.
async fn body_problem(app: &TestApp, body: &str) -> (u16, Value, (String, String)) {
    let r = app.post_raw("/v1/plans", "application/json", body).await;
    let (s, v) = problem(r).await;
    let errors = v["errors"].as_array().cloned().unwrap_or_default();
    assert_eq!(errors.len(), 1, "one {{pointer, detail}}: {v}");
    let e = (
        errors[0]["pointer"].as_str().unwrap().to_string(),
        errors[0]["detail"].as_str().unwrap().to_string(),
    );
    // the request id is a random UUID, which may well contain "f64"
    let mut text = v.clone();
    text.as_object_mut().map(|o| o.remove("request_id"));
    let text = text.to_string();
    for rust in [
        "PlanRequest",
        "MissionDto",
        "TerrainDto",
        "struct",
        "f64",
        "usize",
        "sequence",
    ] {
        assert!(!text.contains(rust), "a Rust name ({rust}) in {v}");
    }
    (s, v, e)
}

#[tokio::test]
async fn an_empty_object_is_422_pointing_at_the_first_missing_member() {
    let app = spawn().await;
    let (s, v, e) = body_problem(&app, "{}").await;
    assert_eq!((s, v["code"].as_str()), (422, Some("invalid_request")));
    assert_eq!(e, ("#/terrain".into(), "terrain is required".into()));
}

#[tokio::test]
async fn an_array_body_is_422_saying_the_body_must_be_a_json_object() {
    let app = spawn().await;
    for body in ["[]", "[1, 2]", "7", "\"plan\""] {
        let (s, _, e) = body_problem(&app, body).await;
        assert_eq!(s, 422, "{body}");
        assert_eq!(
            e,
            ("#".into(), "the request body must be a JSON object".into()),
            "{body}"
        );
    }
}

#[tokio::test]
async fn a_wrong_type_deep_inside_is_422_pointing_at_the_element() {
    let app = spawn().await;
    let mut b = scenario("paper-s1");
    b["mission"]["start"][2] = "high".into();
    let (s, _, e) = body_problem(&app, &b.to_string()).await;
    assert_eq!((s, e.0.as_str()), (422, "#/mission/start/2"));
    assert!(e.1.contains("expected a number"), "{e:?}");
    let mut b = scenario("paper-s1");
    b["planner"] = serde_json::json!({"iterations": -5});
    let (s, _, e) = body_problem(&app, &b.to_string()).await;
    assert_eq!((s, e.0.as_str()), (422, "#/planner/iterations"));
    assert!(e.1.contains("expected a non-negative integer"), "{e:?}");
}

#[tokio::test]
async fn an_unknown_member_is_422_pointing_at_it() {
    let app = spawn().await;
    let mut b = scenario("paper-s1");
    b["mission"]["speed"] = 3.into();
    let (s, _, e) = body_problem(&app, &b.to_string()).await;
    assert_eq!((s, e.0.as_str()), (422, "#/mission/speed"));
    assert!(
        e.1.starts_with("unknown field `speed`, expected one of"),
        "{e:?}"
    );
}

#[tokio::test]
async fn malformed_and_oversized_bodies_carry_the_errors_list_too() {
    let app = spawn_with(|s| s.max_body_bytes = 2000).await;
    let (s, v, e) = body_problem(&app, r#"{"mission": {"start": [1, 2,"#).await;
    assert_eq!((s, v["code"].as_str()), (400, Some("malformed_json")));
    assert_eq!(e.0, "#/mission/start", "where parsing stopped");
    let (s, _, e) = body_problem(&app, &scenario("paper-s4").to_string()).await;
    assert_eq!((s, e.0.as_str()), (413, "#"));
    assert!(e.1.contains("max_body_bytes = 2000"), "{e:?}");
}

/// GET or POST `path`: (status, code, detail).
async fn query_problem(app: &TestApp, post: bool, path: &str) -> (u16, String, String) {
    let req = if post {
        app.post(path).json(&quick_s1(3))
    } else {
        app.get(path)
    };
    let (s, v) = problem(req.send().await.unwrap()).await;
    (
        s,
        v["code"].as_str().unwrap().into(),
        v["detail"].as_str().unwrap().into(),
    )
}

#[tokio::test]
async fn every_query_parameter_out_of_range_or_unparseable_is_400_bad_parameter_naming_it() {
    let app = spawn_with(|s| s.max_wait_s = 5.0).await;
    // wait = max_wait_s is allowed
    let (_, job) = status_json(app.post("/v1/plans?wait=5").json(&quick_s1(3))).await;
    let id = id_of(&job);
    app.wait_done(&id, PATIENCE).await;
    let (geo, plot) = (
        format!("/v1/plans/{id}/path.geojson"),
        format!("/v1/plans/{id}/plot.svg"),
    );
    let cases: Vec<(bool, String, &str)> = vec![
        (true, "/v1/plans?wait=-1".into(), "wait"),
        (true, "/v1/plans?wait=6".into(), "max_wait_s = 5"),
        (true, "/v1/plans?wait=soon".into(), "wait"),
        (true, "/v1/plans?wait=NaN".into(), "wait"),
        (false, format!("{geo}?max_waypoints=0"), "max_waypoints"),
        (false, format!("{geo}?max_waypoints=1"), "max_waypoints"),
        (false, format!("{geo}?max_waypoints=-3"), "max_waypoints"),
        (false, format!("{geo}?max_waypoints=many"), "max_waypoints"),
        (false, format!("{geo}?tolerance_m=-0.001"), "tolerance_m"),
        (
            false,
            format!("/v1/plans/{id}/mission.plan?sortie=first"),
            "sortie",
        ),
        (
            false,
            format!("/v1/plans/{id}/sorties.zip?allow_infeasible=yes"),
            "allow_infeasible",
        ),
        (false, format!("{geo}?tolerance_m=-1"), "tolerance_m"),
        (false, format!("{geo}?tolerance_m=20000"), "tolerance_m"),
        (false, format!("{geo}?tolerance_m=inf"), "tolerance_m"),
        (false, format!("{geo}?tolerance_m=x"), "tolerance_m"),
        (false, format!("{plot}?view=side"), "view"),
        (false, format!("{geo}?colour=red"), "colour"),
    ];
    for (post, path, names) in cases {
        let (s, code, detail) = query_problem(&app, post, &path).await;
        assert_eq!(
            (s, code.as_str()),
            (400, "bad_parameter"),
            "{path}: {detail}"
        );
        assert!(detail.contains(names), "{path}: {detail}");
        assert!(
            !detail.contains("f64") && !detail.contains("usize"),
            "{path}: {detail}"
        );
    }
    app.shutdown().await.unwrap();
}

#[tokio::test]
async fn an_unknown_collision_mode_is_422_at_cost_collision() {
    let app = spawn().await;
    let mut b = scenario("paper-s1");
    b["cost"] = serde_json::json!({"collision": "between"});
    let (s, _, e) = body_problem(&app, &b.to_string()).await;
    assert_eq!((s, e.0.as_str()), (422, "#/cost/collision"), "{e:?}");
    assert!(e.1.contains("samples") && e.1.contains("segments"), "{e:?}");
    app.shutdown().await.unwrap();
}

#[tokio::test]
async fn a_known_route_with_a_method_it_lacks_is_a_405_problem_listing_the_allowed_methods() {
    let app = spawn().await;
    for (method, path) in [
        ("PUT", "/v1/plans"),
        ("PATCH", "/v1/plans/x"),
        ("POST", "/v1/limits"),
    ] {
        let req = app
            .api
            .client
            .request(method.parse().unwrap(), app.url(path));
        let r = req.send().await.unwrap();
        let allow = r
            .headers()
            .get("allow")
            .map(|v| v.to_str().unwrap().to_string());
        let (s, v) = problem(r).await;
        assert_eq!(
            (s, v["code"].as_str()),
            (405, Some("method_not_allowed")),
            "{method} {path}"
        );
        let allow = allow.expect("an Allow header");
        assert!(
            !allow.is_empty() && !allow.contains(method),
            "{method} {path}: Allow: {allow}"
        );
        let detail = v["detail"].as_str().unwrap();
        assert!(detail.contains(method) && detail.contains(path), "{v}");
    }
}

#[tokio::test]
async fn every_v1_route_that_takes_no_query_parameters_answers_one_with_a_400_naming_it() {
    let app = spawn().await;
    let id = app.submit_id(&quick_s1(5)).await;
    app.wait_done(&id, PATIENCE).await;
    let routes = [
        ("GET", format!("/v1/plans/{id}?verbose=1")),
        ("POST", format!("/v1/plans/{id}/cancel?verbose=1")),
        ("DELETE", format!("/v1/plans/{id}?verbose=1")),
        ("GET", format!("/v1/plans/{id}/events?verbose=1")),
        ("GET", "/v1/terrains?verbose=1".to_string()),
        ("GET", "/v1/algorithms?verbose=1".to_string()),
        ("GET", "/v1/limits?verbose=1".to_string()),
        ("GET", "/v1/examples?verbose=1".to_string()),
    ];
    for (method, path) in routes {
        let req = app
            .api
            .client
            .request(method.parse().unwrap(), app.url(&path));
        let (s, v) = problem(req.send().await.unwrap()).await;
        assert_eq!(
            (s, v["code"].as_str()),
            (400, Some("bad_parameter")),
            "{method} {path}"
        );
        assert!(
            v["detail"].as_str().unwrap().contains("verbose"),
            "{method} {path}: {v}"
        );
    }
}

#[tokio::test]
async fn a_replan_waits_like_a_submit_and_refuses_an_unknown_parameter() {
    let app = spawn().await;
    let done = app.plan(&quick_s1(5)).await;
    let w = done["result"]["waypoints"].as_array().unwrap();
    let body = serde_json::json!({"from": w[w.len() / 2]});
    let replan = format!("/v1/plans/{}/replan", id_of(&done));
    let (s, job) = status_json(app.post(&format!("{replan}?wait=30")).json(&body)).await;
    assert_eq!(
        (s, job["status"].as_str()),
        (200, Some("succeeded")),
        "{job}"
    );
    let (s, v) = status_json(app.post(&format!("{replan}?verbose=1")).json(&body)).await;
    assert_eq!((s, v["code"].as_str()), (400, Some("bad_parameter")), "{v}");
}
