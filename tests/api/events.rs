//! Server-Sent Events ids: strictly increasing within a job and across reconnects, nothing after the
//! terminal event, `Last-Event-ID` resumes without a duplicate. (Reading streams: tests/common/sse.rs.)

use crate::helpers::*;
use serde_json::Value;
use std::time::{Duration, Instant};

#[tokio::test]
async fn event_ids_of_a_long_job_strictly_increase_and_nothing_follows_the_result() {
    let app = spawn().await;
    // Progress is sent at most twice a second; this job plans for 4 s however fast the machine is.
    let id = app.submit_id(&running_for(4.0, 200)).await;
    let (code, evs) = app.events(&id, None).await;
    assert_eq!(code, 200);
    assert_well_formed(&evs, 0);
    assert!(
        progress_count(&evs) >= 3,
        "a long job reports progress: {} events",
        evs.len()
    );
    let v = app.job(&id).await;
    assert_eq!(v["status"], "succeeded");
    assert_eq!(evs.last().unwrap().data["result"], v["result"]);
    app.shutdown().await.unwrap();
}

#[tokio::test]
async fn a_reconnect_mid_run_gets_only_later_events_and_the_terminal_one() {
    let app = spawn().await;
    // The job runs until it is cancelled below, so it is still running at the reconnect however
    // fast or slow the machine is; the cancel ends it.
    let id = app.submit_id(&job_that_runs_until_cancelled()).await;
    let (_, r) = app.open_events(&id, None).await;
    let mut r = r.unwrap();
    let mut first = Vec::new();
    while progress_count(&first) < 3 {
        first.push(r.next().await.expect("progress before the end"));
    }
    drop(r);
    let n = first.last().unwrap().id;
    let (code, r) = app.open_events(&id, Some(n)).await;
    assert_eq!(code, 200, "the job is still running");
    let mut r = r.unwrap();
    // Nothing changed but the progress: the next event is a later progress, not a status again.
    let next = r.next().await.expect("an event while the job runs");
    assert_eq!(
        next.name, "progress",
        "the status did not change since {n}, the progress did: {next:?}"
    );
    assert_eq!(app.cancel(&id).await.status().as_u16(), 202);
    let evs: Vec<Ev> = std::iter::once(next).chain(r.rest().await).collect();
    assert_well_formed(&evs, n);
    let statuses: Vec<&Value> = evs
        .iter()
        .filter(|e| e.name == "status")
        .map(|e| &e.data["status"])
        .collect();
    assert_eq!(statuses, ["cancelled"], "no status the client had again");
    app.shutdown().await.unwrap();
}

#[tokio::test]
async fn a_reconnect_after_the_end_gets_exactly_the_events_it_missed_then_204() {
    let app = spawn().await;
    let id = app.submit_id(&quick_s1(30)).await;
    app.wait_done(&id, PATIENCE).await;
    let (_, all) = app.events(&id, None).await;
    assert_eq!(names(&all), ["progress", "status", "result"]);
    assert_well_formed(&all, 0);
    for (i, seen) in all.iter().enumerate() {
        let (code, rest) = app.events(&id, Some(seen.id)).await;
        let tail: Vec<String> = rest
            .iter()
            .map(|e| format!("{}:{}", e.name, e.id))
            .collect();
        let want: Vec<String> = all[i + 1..]
            .iter()
            .map(|e| format!("{}:{}", e.name, e.id))
            .collect();
        assert_eq!(tail, want, "resume after {}", seen.id);
        assert_eq!(code, if want.is_empty() { 204 } else { 200 });
    }
    let t = Instant::now();
    let (code, _) = app.open_events(&id, Some(all[2].id + 1000)).await;
    assert_eq!(code, 204, "an id past the end of a finished job");
    assert!(t.elapsed() < Duration::from_secs(5));
    app.shutdown().await.unwrap();
}

/// Plans `body` and checks that the last progress and the last `stage_convergence` point are
/// `chosen` with the result's `cost.total`, `length_m` and `feasible`; returns the result.
async fn plan_ending_at_the_result_cost(app: &TestApp, body: &Value) -> Value {
    let id = app.submit_id(body).await;
    let (_, evs) = app.events(&id, None).await;
    let v = app.job(&id).await;
    assert_eq!(v["status"], "succeeded");
    let res = v["result"].clone();
    let last = evs
        .iter()
        .rev()
        .find(|e| e.name == "progress")
        .expect("a progress event");
    let p = &last.data;
    assert_eq!(p["stage"], "chosen", "{p}");
    assert_eq!(
        p["best_cost"], res["cost"]["total"],
        "{p} vs {}",
        res["cost"]
    );
    assert_eq!(p["length_m"], res["length_m"]);
    assert_eq!(p["feasible"], res["feasible"]);
    let chosen = res["stage_convergence"]
        .as_array()
        .unwrap()
        .last()
        .expect("a stage point");
    assert_eq!(chosen["stage"], "chosen");
    assert_eq!(chosen["cost"], res["cost"]["total"]);
    assert_eq!(chosen["length_m"], res["length_m"]);
    assert_eq!(chosen["feasible"], res["feasible"]);
    res
}

/// The stage names of a result's `stage_convergence`.
fn stage_names(res: &Value) -> Vec<&str> {
    res["stage_convergence"]
        .as_array()
        .unwrap()
        .iter()
        .map(|s| s["stage"].as_str().unwrap())
        .collect()
}

#[tokio::test]
async fn the_last_progress_and_convergence_point_are_the_chosen_stage_and_match_the_result_cost() {
    let app = spawn().await;
    let res = plan_ending_at_the_result_cost(&app, &quick_s1(40)).await;
    // the convergence record goes on after the optimizer: the default pipeline's seed and polish
    assert_eq!(stage_names(&res), ["route_seed", "polish", "chosen"]);
    let picked = res["stages"]
        .as_array()
        .unwrap()
        .iter()
        .find(|s| s["stage"] == res["chosen"])
        .expect("the chosen stage is reported");
    assert_eq!(picked["length_m"], res["length_m"]);
    app.shutdown().await.unwrap();
}

#[tokio::test]
async fn a_via_plan_ends_its_progress_and_convergence_at_the_joined_paths_cost() {
    let app = spawn().await;
    let mut body = quick_s1(40);
    body["mission"]["via"] = serde_json::json!([[20, 60, 150], [55, 85, 200]]);
    let res = plan_ending_at_the_result_cost(&app, &body).await;
    assert_eq!(stage_names(&res), ["route_seed", "polish", "chosen"]);
    // the legs' points are summed like `convergence`: lengths and verdicts agree with the legs'
    // own stage reports
    let legs = res["stages"].as_array().unwrap();
    for (k, name) in ["route_seed", "polish"].iter().enumerate() {
        let of: Vec<&Value> = legs.iter().filter(|s| s["stage"] == *name).collect();
        assert_eq!(of.len(), 3, "one {name} per leg");
        let length: f64 = of.iter().map(|s| s["length_m"].as_f64().unwrap()).sum();
        let point = &res["stage_convergence"][k];
        let got = point["length_m"].as_f64().unwrap();
        assert!((got - length).abs() <= 1e-9 * length, "{point} vs {length}");
        let feasible = of.iter().all(|s| s["feasible"] == true);
        assert_eq!(point["feasible"], feasible, "{point}");
    }
    app.shutdown().await.unwrap();
}

#[tokio::test]
async fn a_coverage_plan_ends_its_progress_and_convergence_at_the_reported_total() {
    let app = spawn().await;
    let mut body = scenario("coverage-ridge");
    body["planner"]["iterations"] = serde_json::json!(20);
    let res = plan_ending_at_the_result_cost(&app, &body).await;
    assert_eq!(res["feasible"], true, "{}", res["infeasible_reason"]);
    let transits = res["stages"]
        .as_array()
        .unwrap()
        .iter()
        .filter(|s| s["stage"].as_str().unwrap().ends_with("/optimize"))
        .count();
    assert!(transits >= 2, "out and back: {}", res["stages"]);
    assert_eq!(stage_names(&res).last(), Some(&"chosen"));
    app.shutdown().await.unwrap();
}
