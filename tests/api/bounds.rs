//! Bounded work: the limits in `/v1/limits` (`max_via_points`, `max_result_waypoints`,
//! `max_running_per_tenant`, `max_duration_s` capped at `job_timeout_s`), the whole job's budget,
//! and the refusals, each a 422 `limit_exceeded` naming its limit or a `failed` job saying why.

use crate::helpers::*;
use serde_json::{json, Value};

const KEY_A: &str = "uvp_test_key_of_farm_a_0123456789";
const KEY_B: &str = "uvp_test_key_of_farm_b_0123456789";

/// A 422 `limit_exceeded` whose first error names `limit`.
async fn refused_by(app: &TestApp, body: &Value, limit: &str) -> Value {
    let (s, v) = status_json(app.post("/v1/plans").json(body)).await;
    assert_eq!(
        (s, v["code"].as_str()),
        (422, Some("limit_exceeded")),
        "{v}"
    );
    let detail = v["errors"][0]["detail"].as_str().unwrap_or_default();
    assert!(detail.contains(limit), "names {limit}: {v}");
    v
}

/// paper-s1 (100 × 100 m, peaks below 190 m) through `n` via points 300 m up, zigzagging
/// across the field.
fn through_via_points(n: usize) -> Value {
    let via: Vec<Value> = (0..n)
        .map(|i| {
            let x = if i % 2 == 0 { 20.0 } else { 80.0 };
            json!([x, 12.0 + 76.0 * i as f64 / n as f64, 300.0])
        })
        .collect();
    let mut b = quick_s1(60);
    b["mission"]["via"] = json!(via);
    b
}

#[tokio::test]
async fn the_limits_name_every_bound_and_cap_the_optimizer_budget_at_the_job_timeout() {
    let app = spawn_with(|s| s.job_timeout_s = 20.0).await;
    let (s, v) = app.get_json("/v1/limits").await;
    assert_eq!(s, 200);
    assert_eq!(v["job_timeout_s"], 20.0);
    assert_eq!(v["limits"]["max_duration_s"], 20.0, "{v}");
    assert_eq!(v["limits"]["max_via_points"], 100);
    assert_eq!(v["limits"]["max_result_waypoints"], 100_000);
    assert_eq!(v["max_running_per_tenant"], 0, "no cap without API keys");
    let mut b = quick_s1(5);
    b["planner"]["max_duration_s"] = json!(21.0);
    let v = refused_by(&app, &b, "max_duration_s").await;
    assert_eq!(v["errors"][0]["pointer"], "#/planner/max_duration_s");
    app.shutdown().await.unwrap();
}

#[tokio::test]
async fn more_via_points_than_max_via_points_are_refused_before_any_work() {
    let app = spawn().await;
    let v = refused_by(&app, &through_via_points(101), "max_via_points = 100").await;
    assert_eq!(v["errors"][0]["pointer"], "#/mission/via");
    assert!(v["errors"][0]["detail"]
        .as_str()
        .unwrap()
        .starts_with("101 via points"));
    let (s, _) = status_json(app.post("/v1/plans").json(&through_via_points(3))).await;
    assert_eq!(s, 202, "three via points are fine");
    app.shutdown().await.unwrap();
}

#[tokio::test]
async fn a_request_whose_straight_legs_alone_need_more_than_max_result_waypoints_is_refused() {
    let app = spawn_with(|s| s.limits.max_result_waypoints = 1000).await;
    let mut b = through_via_points(40); // about 40 legs of 60 m: 2 400 m at least
    b["planner"]["waypoint_spacing_m"] = json!(1.0);
    let v = refused_by(&app, &b, "max_result_waypoints = 1000").await;
    assert_eq!(v["errors"][0]["pointer"], "#/planner/waypoint_spacing_m");
    b["planner"]["waypoint_spacing_m"] = json!(5.0);
    let (s, _) = status_json(app.post("/v1/plans").json(&b)).await;
    assert_eq!(s, 202, "at 5 m spacing the straight legs fit");
    app.shutdown().await.unwrap();
}

#[tokio::test]
async fn a_result_of_more_than_max_result_waypoints_fails_and_is_not_stored() {
    // paper-s3: start to goal is 649.4 m in a straight line, so 651 waypoints at 1 m pass the
    // check at submit; the flown path, over and around the peaks, is about 667 m.
    let app = spawn_with(|s| s.limits.max_result_waypoints = 660).await;
    let mut b = scenario("paper-s3");
    b["planner"]["waypoint_spacing_m"] = json!(1.0);
    let id = app.submit_id(&b).await;
    let job = app.wait_done(&id, PATIENCE).await;
    assert_eq!(job["status"], "failed", "{}", job["result"]["length_m"]);
    let why = job["error"].as_str().unwrap();
    assert!(
        why.contains("more than the limit max_result_waypoints = 660")
            && why.contains("not stored"),
        "{why}"
    );
    assert!(job["result"].is_null(), "nothing stored: {job}");
    app.shutdown().await.unwrap();
}

#[tokio::test]
async fn a_job_still_running_at_job_timeout_s_is_stopped_and_fails_saying_so() {
    // 99 via points: 100 legs, each its own optimizer run and polish, far more than 1 s of work.
    let app = spawn_with(|s| s.job_timeout_s = 1.0).await;
    let id = app.submit_id(&through_via_points(99)).await;
    let job = app.wait_done(&id, PATIENCE).await;
    assert_eq!(job["status"], "failed", "{job}");
    let why = job["error"].as_str().unwrap();
    assert!(
        why.contains("ran past job_timeout_s = 1 s") && why.contains("every leg"),
        "{why}"
    );
    app.shutdown().await.unwrap();
}

#[tokio::test]
async fn with_api_keys_a_tenant_at_its_cap_waits_while_another_tenants_job_runs() {
    let app = spawn_with(|s| with_api_keys(s, &[("farm-a", KEY_A), ("farm-b", KEY_B)])).await;
    let (s, v) = status_json(app.get("/v1/limits").bearer_auth(KEY_A)).await;
    assert_eq!(
        (s, v["max_running_per_tenant"].as_u64()),
        (200, Some(1)),
        "half of 2 workers"
    );
    let a = app.with_client(keyed_client(KEY_A));
    let b = app.with_client(keyed_client(KEY_B));
    let a1 = a.submit_id(&job_that_runs_until_cancelled()).await;
    a.wait_until_running(&a1).await;
    let a2 = a.submit_id(&job_that_runs_until_cancelled()).await;
    let done = b.plan(&quick_s1(10)).await;
    assert_eq!(done["status"], "succeeded");
    assert_eq!(
        a.job(&a2).await["status"],
        "queued",
        "farm-a's second job waited for its first while farm-b's ran on the other worker"
    );
    a.cancel(&a1).await;
    a.wait_until_running(&a2).await;
    a.cancel(&a2).await;
    a.wait_done(&a2, PATIENCE).await;
    app.shutdown().await.unwrap();
}
