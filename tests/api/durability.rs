//! Fault tests on the real binary: SIGKILL and SIGTERM with jobs queued and running, restart on the
//! same data directory, every accepted job finishes with the result a clean run gives; a full and a
//! locked store give 503 and failing readiness, then recover; tenants stay isolated across restarts.

use crate::helpers::*;
use serde_json::Value;

fn slow_job(seed: u64) -> Value {
    paper_s4(8000, None, Some(seed))
}

/// A flat-grid request of about 300 KB (the store keeps the request with the job).
fn big_job(i: u64) -> Value {
    let n = 250;
    let heights: Vec<Vec<f64>> = vec![vec![0.0; n]; n];
    serde_json::json!({
        "terrain": { "kind": "grid", "cell_size_m": 2.4, "max_altitude_m": 300.0, "heights": heights },
        "mission": { "start": [30.0, 40.0, 50.0], "goal": [560.0, 540.0, 40.0], "min_clearance_m": 15.0, "max_agl_m": 120.0 },
        "planner": { "iterations": 5, "population": 10, "seed": i }
    })
}

/// Submits 300 KB requests until the 2 MiB store refuses one (within 40): the ids it accepted and
/// the refusal, a 503 with Retry-After.
async fn fill_the_store(s: &Service) -> (Vec<String>, Value) {
    let mut accepted = Vec::new();
    for i in 0..40 {
        let r = s.submit(&big_job(i)).await;
        match r.status().as_u16() {
            202 => accepted.push(accepted_id(r).await),
            503 => {
                assert!(r.headers().contains_key("retry-after"));
                return (accepted, r.json().await.unwrap());
            }
            other => panic!("submit {i}: unexpected status {other}"),
        }
    }
    panic!("the 2 MiB store fills up within 40 requests of 300 KB");
}

/// The value of the gauge `name` in Prometheus text.
fn gauge(metrics: &str, name: &str) -> f64 {
    metrics
        .lines()
        .find_map(|l| l.strip_prefix(name)?.strip_prefix(' '))
        .unwrap_or_else(|| panic!("no gauge {name}"))
        .parse()
        .unwrap()
}

fn statuses(jobs: &[Value]) -> Vec<&Value> {
    jobs.iter().map(|v| &v["status"]).collect()
}

#[tokio::test]
async fn after_sigkill_and_restart_every_accepted_job_succeeds_with_the_clean_result() {
    let mut s = OnDisk::start(&[]).await;
    // one finished job, then one running and two queued
    let done = s.submit_id(&quick_s1(10)).await;
    s.wait_done(&done, PATIENCE).await;
    let bodies = [slow_job(1), slow_job(2), slow_job(3)];
    let ids = s.submit_all(&bodies).await;
    s.wait_until_running(&ids[0]).await;
    s.kill(); // SIGKILL
    s.restart().await;
    let before = s.job(&done).await;
    assert_eq!(
        before["status"], "succeeded",
        "finished jobs stay readable across a restart"
    );
    assert!(before["result"]["waypoints"]
        .as_array()
        .is_some_and(|w| w.len() > 2));
    let finished = s.wait_all_done(&ids, PATIENCE).await;
    assert!(
        finished.iter().all(|v| v["status"] == "succeeded"),
        "{:?}",
        statuses(&finished)
    );
    assert_eq!(
        finished[0]["attempts"], 2,
        "the job that was running is re-run and says so"
    );
    assert_eq!(finished[1]["attempts"], 1);
    assert_eq!(
        serde_json::to_string(&finished[0]["result"]["waypoints"]).unwrap(),
        serde_json::to_string(&clean_run_waypoints(&bodies[0]).await).unwrap(),
        "a re-run gives the clean run's result"
    );
}

#[tokio::test]
async fn sigterm_during_load_loses_no_accepted_job_and_exits_zero() {
    let mut s = OnDisk::start(&[]).await;
    let ids = s.submit_all(&[slow_job(4), slow_job(5), quick_s1(5)]).await;
    s.wait_until_running(&ids[0]).await;
    let status = s.terminate();
    assert!(status.success(), "exit status {status:?}");
    s.restart().await;
    let finished = s.wait_all_done(&ids, PATIENCE).await;
    assert!(
        finished.iter().all(|v| v["status"] == "succeeded"),
        "{:?}",
        statuses(&finished)
    );
}

#[tokio::test]
async fn an_idle_server_exits_within_two_seconds_of_sigterm_with_a_connection_open() {
    let mut s = OnDisk::start(&[]).await;
    let id = s.submit_id(&quick_s1(10)).await;
    s.wait_done(&id, PATIENCE).await; // the client keeps its connection open
    let (code, _events) = s.open_events(&id, None).await;
    assert_eq!(code, 200);
    let t = std::time::Instant::now();
    let status = s.terminate();
    let took = t.elapsed();
    assert!(status.success(), "exit status {status:?}");
    assert!(
        took < std::time::Duration::from_secs(2),
        "exited {took:?} after SIGTERM"
    );
}

#[tokio::test]
async fn sigterm_gives_a_running_job_its_grace_then_hands_it_back_and_the_restart_finishes_it() {
    let grace = 2.0;
    let mut s = OnDisk::start(&[("UAVPLAN_SHUTDOWN_GRACE_S", "2")]).await;
    // 20 000 × 200 at 4 096 samples: over 30 s on any machine, so `max_duration_s` ends it, not
    // the iterations (20 000 × 40 at the default samples took 2.2 s: CI's runs then finished it
    // within the grace, and the drain rightly ended early).
    let id = s.submit_id(&running_for(8.0, 200)).await;
    s.wait_until_running(&id).await;
    let t = std::time::Instant::now();
    let status = s.terminate();
    let took = t.elapsed().as_secs_f64();
    assert!(status.success(), "exit status {status:?}");
    assert!(
        took >= grace,
        "the running job had its {grace} s of grace: {took:.2} s"
    );
    // then it is cancelled within an iteration and given back (at most 5 s), and connections close
    assert!(took < grace + 10.0, "exited {took:.2} s after SIGTERM");
    s.restart().await;
    let job = s.wait_done(&id, PATIENCE).await;
    assert_eq!(
        (job["status"].as_str(), job["attempts"].as_u64()),
        (Some("succeeded"), Some(2)),
        "handed back, not lost: {job}"
    );
}

#[tokio::test]
async fn a_full_store_answers_503_fails_readiness_and_recovers_after_eviction() {
    let s = OnDisk::start(&[("UAVPLAN_STORE_MAX_MB", "2"), ("UAVPLAN_JOB_TTL_S", "3")]).await;
    // The only worker is busy while the store fills, so every accepted job is still to run when
    // the store refuses more (on a loaded machine that happened by itself, and the jobs never ran).
    let blocker = s.submit_id(&job_that_runs_until_cancelled()).await;
    s.wait_until_running(&blocker).await;
    let (accepted, refused) = fill_the_store(&s).await;
    assert_eq!(refused["code"], "unavailable");
    assert!(
        refused["detail"].as_str().unwrap().contains("job store"),
        "{refused}"
    );
    assert!(!accepted.is_empty());
    assert_eq!(
        s.status_of("/readyz").await,
        503,
        "readiness fails while the store is full"
    );
    let metrics = s.metrics().await;
    assert!(metrics.contains("uavplan_store_ok 0\n"), "{metrics}");
    let bytes = gauge(&metrics, "uavplan_store_file_bytes");
    assert!(
        bytes > accepted.len() as f64 * 250_000.0,
        "the file holds the {} accepted requests of 250 kB: {bytes}",
        accepted.len()
    );
    assert_eq!(s.status_of("/livez").await, 200, "the process lives");
    assert_eq!(s.cancel(&blocker).await.status().as_u16(), 202);
    let done = s.wait_all_done(&accepted, PATIENCE).await;
    assert!(
        done.iter().all(|v| v["status"] == "succeeded"),
        "accepted jobs still finish: {:?}",
        statuses(&done)
    );
    // Finished jobs are evicted after job_ttl_s = 3 s; that frees room and readiness comes back.
    for id in &accepted {
        s.wait_until_gone(id, PATIENCE).await;
    }
    s.wait_until_status("/readyz", 200, PATIENCE).await;
    assert_eq!(
        s.submit(&big_job(99)).await.status().as_u16(),
        202,
        "submits are accepted again"
    );
}

#[tokio::test]
async fn a_store_locked_by_another_process_answers_503_then_recovers() {
    let s = OnDisk::start(&[]).await;
    let body = quick_s1(3);
    let submit = || s.submit(&body);
    assert_eq!(submit().await.status().as_u16(), 202);
    let locker = rusqlite::Connection::open(s.dir.path().join("uavplan.sqlite")).unwrap();
    locker.execute_batch("BEGIN EXCLUSIVE").unwrap();
    let r = submit().await;
    assert_eq!(
        r.status().as_u16(),
        503,
        "a locked store refuses the submit"
    );
    let v: Value = r.json().await.unwrap();
    assert!(v["detail"].as_str().unwrap().contains("locked"), "{v}");
    assert_eq!(s.status_of("/readyz").await, 503);
    locker.execute_batch("COMMIT").unwrap();
    drop(locker);
    assert_eq!(s.status_of("/readyz").await, 200);
    assert_eq!(submit().await.status().as_u16(), 202);
}

#[tokio::test]
async fn tenants_and_their_idempotency_keys_survive_a_restart() {
    let (ka, kb) = ("key-of-farm-a-0123456789", "key-of-farm-b-0123456789");
    let mut s = OnDisk::start(&[
        ("UAVPLAN_AUTH", "api_key"),
        (
            "UAVPLAN_API_KEYS",
            "farm-a:key-of-farm-a-0123456789,farm-b:key-of-farm-b-0123456789",
        ),
    ])
    .await;
    let submit = |s: &Service, key: &str| {
        s.post("/v1/plans?wait=30")
            .bearer_auth(key)
            .header("idempotency-key", "field-7")
            .json(&quick_s1(5))
            .send()
    };
    let a: Value = submit(&s, ka).await.unwrap().json().await.unwrap();
    assert_eq!(a["status"], "succeeded", "{a}");
    s.kill();
    s.restart().await;
    let job = format!("/v1/plans/{}", id_of(&a));
    let own = s.get(&job).bearer_auth(ka).send().await.unwrap();
    assert_eq!(own.status().as_u16(), 200);
    let other = s.get(&job).bearer_auth(kb).send().await.unwrap();
    assert_eq!(other.status().as_u16(), 404, "B still cannot see A's job");
    let retry = submit(&s, ka).await.unwrap();
    assert_eq!(retry.status().as_u16(), 200);
    assert_eq!(
        retry.json::<Value>().await.unwrap()["id"],
        a["id"],
        "A's key still finds A's job"
    );
    let b: Value = submit(&s, kb).await.unwrap().json().await.unwrap();
    assert_ne!(b["id"], a["id"], "B's same key is B's own");
}
