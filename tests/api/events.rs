//! Server-Sent Events ids: strictly increasing within a job and across reconnects, nothing after the
//! terminal event, `Last-Event-ID` resumes without a duplicate.

use crate::helpers::*;
use crate::http_client;
use serde_json::Value;
use std::time::{Duration, Instant};

/// One event of a stream.
#[derive(Clone, Debug)]
pub struct Ev {
    pub name: String,
    pub id: u64,
    pub data: Value,
}

/// An event stream read incrementally.
pub struct SseReader {
    resp: http_client::Response,
    buf: String,
}

impl SseReader {
    /// Opens `base/v1/plans/{id}/events`: the status code, and the reader when it is 200.
    pub async fn open(base: &str, id: &str, last: Option<u64>) -> (u16, Option<Self>) {
        let mut req = http_client::Client::new().get(format!("{base}/v1/plans/{id}/events"));
        if let Some(n) = last {
            req = req.header("Last-Event-ID", n.to_string());
        }
        let resp = tokio::time::timeout(Duration::from_secs(30), req.send())
            .await
            .expect("stream opens in time")
            .expect("request");
        let code = resp.status().as_u16();
        let reader = (code == 200).then(|| Self {
            resp,
            buf: String::new(),
        });
        (code, reader)
    }

    /// The next event with a name (keep-alive comments skipped); None at the end of the stream.
    /// Panics on an event without a numeric id, except the id-less `shutting_down` status.
    pub async fn next(&mut self) -> Option<Ev> {
        loop {
            if let Some(end) = self.buf.find("\n\n") {
                let block: String = self.buf.drain(..end + 2).collect();
                if let Some(ev) = parse_block(&block) {
                    return Some(ev);
                }
                continue;
            }
            let chunk = tokio::time::timeout(Duration::from_secs(60), self.resp.chunk())
                .await
                .expect("an event or the end within 60 s")
                .expect("stream read");
            match chunk {
                Some(b) => self.buf.push_str(&String::from_utf8_lossy(&b)),
                None => return None,
            }
        }
    }

    /// Every remaining event, to the end of the stream.
    pub async fn rest(&mut self) -> Vec<Ev> {
        let mut v = Vec::new();
        while let Some(e) = self.next().await {
            v.push(e);
        }
        v
    }
}

fn parse_block(block: &str) -> Option<Ev> {
    let (mut name, mut id, mut data) = (None, None, String::new());
    for line in block.lines() {
        if let Some(v) = line.strip_prefix("event:") {
            name = Some(v.trim().to_string());
        } else if let Some(v) = line.strip_prefix("id:") {
            id = Some(v.trim().to_string());
        } else if let Some(v) = line.strip_prefix("data:") {
            data.push_str(v.trim());
        }
    }
    let name = name?;
    let id = id
        .unwrap_or_else(|| panic!("event {name} without an id: {block:?}"))
        .parse()
        .unwrap_or_else(|e| panic!("event id is not a number ({e}): {block:?}"));
    let data = serde_json::from_str(&data).unwrap_or(Value::Null);
    Some(Ev { name, id, data })
}

/// Checks the rules every stream keeps: ids strictly increase, are above `after`, and a stream ends
/// with exactly one terminal event, right after the terminal status.
pub fn assert_well_formed(evs: &[Ev], after: u64) {
    let ids: Vec<u64> = evs.iter().map(|e| e.id).collect();
    assert!(
        ids.windows(2).all(|w| w[0] < w[1]),
        "ids not strictly increasing: {ids:?}"
    );
    assert!(
        ids.iter().all(|&i| i > after),
        "an id ≤ Last-Event-ID {after}: {ids:?}"
    );
    let names: Vec<&str> = evs.iter().map(|e| e.name.as_str()).collect();
    let terminal = names
        .iter()
        .filter(|n| matches!(**n, "result" | "error"))
        .count();
    assert_eq!(terminal, 1, "one terminal event, at the end: {names:?}");
    assert!(
        matches!(names.last(), Some(&"result" | &"error")),
        "{names:?}"
    );
    if let Some(i) = names.iter().rposition(|n| *n == "status") {
        let st = evs[i].data["status"].as_str().unwrap_or_default();
        assert!(
            ["succeeded", "failed", "cancelled"].contains(&st),
            "the last status is terminal: {names:?}"
        );
        assert_eq!(
            i + 2,
            names.len(),
            "only the result follows the terminal status: {names:?}"
        );
    }
}

/// paper-s4 with a population of 200 for `iterations` (the shape of job the issue reported).
fn s4(iterations: u64) -> Value {
    let mut b = scenario("paper-s4");
    b["planner"] =
        serde_json::json!({ "iterations": iterations, "population": 200, "pipeline": "paper" });
    b
}

async fn submit_id(app: &TestApp, body: &Value) -> String {
    let v: Value = app.submit(body).await.json().await.unwrap();
    v["id"].as_str().expect("job id").to_string()
}

#[tokio::test]
async fn event_ids_of_a_long_job_strictly_increase_and_nothing_follows_the_result() {
    let app = spawn().await;
    // Progress is sent at most twice a second; 8000 iterations run for seconds even on a fast core.
    let id = submit_id(&app, &s4(8000)).await;
    let (code, r) = SseReader::open(&app.base, &id, None).await;
    assert_eq!(code, 200);
    let evs = r.unwrap().rest().await;
    assert_well_formed(&evs, 0);
    let progress = evs.iter().filter(|e| e.name == "progress").count();
    assert!(
        progress >= 3,
        "a long job reports progress: {} events",
        evs.len()
    );
    let (_, v) = app.get_json(&format!("/v1/plans/{id}")).await;
    assert_eq!(v["status"], "succeeded");
    assert_eq!(evs.last().unwrap().data["result"], v["result"]);
    app.shutdown().await.unwrap();
}

#[tokio::test]
async fn a_reconnect_mid_run_gets_only_later_events_and_the_terminal_one() {
    let app = spawn().await;
    // Long enough to be still running after three progress events (≥ 1 s at 2 Hz) and the pause
    // below on a fast quiet core: 3000 iterations (1.4 s there) ended before the reconnect.
    let id = submit_id(&app, &s4(10000)).await;
    let (_, r) = SseReader::open(&app.base, &id, None).await;
    let mut r = r.unwrap();
    let mut first = Vec::new();
    while first.iter().filter(|e: &&Ev| e.name == "progress").count() < 3 {
        first.push(r.next().await.expect("progress before the end"));
    }
    drop(r);
    let n = first.last().unwrap().id;
    tokio::time::sleep(Duration::from_millis(300)).await;
    let (code, r) = SseReader::open(&app.base, &id, Some(n)).await;
    assert_eq!(code, 200, "the job is still running");
    let evs = r.unwrap().rest().await;
    assert_well_formed(&evs, n);
    assert_eq!(
        evs[0].name, "progress",
        "the status did not change since {n}, the progress did: {evs:?}"
    );
    let statuses: Vec<&Value> = evs
        .iter()
        .filter(|e| e.name == "status")
        .map(|e| &e.data["status"])
        .collect();
    assert_eq!(statuses, ["succeeded"], "no status the client had again");
    app.shutdown().await.unwrap();
}

#[tokio::test]
async fn a_reconnect_after_the_end_gets_exactly_the_events_it_missed_then_204() {
    let app = spawn().await;
    let id = submit_id(&app, &quick_s1(30)).await;
    app.wait_done(&id, Duration::from_secs(60)).await;
    let (_, r) = SseReader::open(&app.base, &id, None).await;
    let all = r.unwrap().rest().await;
    let names: Vec<&str> = all.iter().map(|e| e.name.as_str()).collect();
    assert_eq!(names, ["progress", "status", "result"]);
    assert_well_formed(&all, 0);
    for (i, seen) in all.iter().enumerate() {
        let (code, r) = SseReader::open(&app.base, &id, Some(seen.id)).await;
        let tail: Vec<String> = match r {
            Some(mut r) => r
                .rest()
                .await
                .iter()
                .map(|e| format!("{}:{}", e.name, e.id))
                .collect(),
            None => vec![],
        };
        let want: Vec<String> = all[i + 1..]
            .iter()
            .map(|e| format!("{}:{}", e.name, e.id))
            .collect();
        assert_eq!(tail, want, "resume after {}", seen.id);
        assert_eq!(code, if want.is_empty() { 204 } else { 200 });
    }
    let t = Instant::now();
    let (code, _) = SseReader::open(&app.base, &id, Some(all[2].id + 1000)).await;
    assert_eq!(code, 204, "an id past the end of a finished job");
    assert!(t.elapsed() < Duration::from_secs(5));
    app.shutdown().await.unwrap();
}

/// Plans `body` and checks that the last progress and the last `stage_convergence` point are
/// `chosen` with the result's `cost.total`, `length_m` and `feasible`; returns the result.
async fn plan_ending_at_the_result_cost(app: &TestApp, body: &Value) -> Value {
    let id = submit_id(app, body).await;
    let (_, r) = SseReader::open(&app.base, &id, None).await;
    let evs = r.unwrap().rest().await;
    let (_, v) = app.get_json(&format!("/v1/plans/{id}")).await;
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
