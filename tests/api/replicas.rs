//! Many replicas on one PostgreSQL database, as the real binary: a job submitted to one replica is
//! read, streamed, exported and cancelled from the others; idempotency keys hold across them; a
//! SIGKILLed replica's running and queued jobs finish on the others with the clean result.
//! Skipped (and said so) without `UAVPLAN_TEST_DATABASE_URL`.

use crate::events::{assert_well_formed, SseReader};
use crate::helpers::*;
use crate::http_client;
use crate::scratch_db::ScratchDb;
use crate::server::{free_port, Server};
use serde_json::Value;
use std::time::{Duration, Instant};

/// A replica: the binary serving on a free loopback port, killed when dropped.
pub type Replica = Server;

/// A fresh database on the test server, dropped with the guard, or None (skipped, and said so).
pub async fn scratch_db() -> Option<ScratchDb> {
    crate::scratch_db::scratch_db("multi-replica PostgreSQL tests").await
}

/// Starts a replica on `db` with `workers` workers and a lease of 3 s, and waits for /readyz.
pub async fn replica(db: &str, workers: usize, env: &[(&str, &str)]) -> Replica {
    let env: Vec<_> = [
        ("UAVPLAN_LEASE_S", "3"),
        ("UAVPLAN_SHUTDOWN_GRACE_S", "0.3"),
    ]
    .into_iter()
    .chain(env.iter().copied())
    .collect();
    let workers = workers.to_string();
    let args = [
        "--workers",
        &workers,
        "--store",
        "postgres",
        "--database-url",
        db,
    ];
    let r = Server::spawn(free_port(), args, &env);
    r.wait_for("/readyz", Duration::from_secs(30)).await;
    r
}

pub fn s4(iterations: u64, seed: u64) -> Value {
    let mut b = scenario("paper-s4");
    b["planner"] = serde_json::json!({ "iterations": iterations, "population": 100, "pipeline": "paper", "seed": seed });
    b
}

pub async fn post(base: &str, body: &Value, key: Option<&str>) -> (u16, Value) {
    let mut r = http_client::Client::new()
        .post(format!("{base}/v1/plans"))
        .json(body);
    if let Some(k) = key {
        r = r.header("Idempotency-Key", k);
    }
    status_json(r).await
}

pub async fn get(base: &str, id: &str) -> Value {
    status_json(http_client::Client::new().get(format!("{base}/v1/plans/{id}")))
        .await
        .1
}

/// Polls `base` until job `id` is done (panics after `limit`).
pub async fn wait_done_at(base: &str, id: &str, limit: Duration) -> Value {
    let t = Instant::now();
    loop {
        let v = get(base, id).await;
        if v["done"] == true {
            return v;
        }
        assert!(
            t.elapsed() < limit,
            "job {id} not done after {limit:?}: {v}"
        );
        tokio::time::sleep(Duration::from_millis(50)).await;
    }
}

#[tokio::test]
async fn a_job_submitted_to_one_replica_is_read_from_a_second_and_streamed_from_a_third() {
    let Some(db) = scratch_db().await else { return };
    let (a, b, c) = (
        replica(&db, 1, &[]).await,
        replica(&db, 1, &[]).await,
        replica(&db, 1, &[]).await,
    );
    // Long enough (seconds even on a fast core) for several progress rows at ≤ 2 Hz.
    let (code, job) = post(&a.base, &s4(8000, 5), None).await;
    assert_eq!(code, 202, "{job}");
    let id = job["id"].as_str().unwrap().to_string();
    let seen = get(&b.base, &id).await;
    assert_eq!(seen["id"], job["id"], "B reads A's job: {seen}");
    let (code, r) = SseReader::open(&c.base, &id, None).await;
    assert_eq!(code, 200);
    let evs = r.unwrap().rest().await;
    assert_well_formed(&evs, 0);
    let progress = evs.iter().filter(|e| e.name == "progress").count();
    assert!(
        progress >= 2,
        "C streams the progress of a job running elsewhere: {} events",
        evs.len()
    );
    let done = get(&b.base, &id).await;
    assert_eq!(done["status"], "succeeded");
    assert_eq!(evs.last().unwrap().data["result"], done["result"]);
    assert_eq!(
        get(&c.base, &id).await["result"],
        done["result"],
        "every replica gives the same result"
    );
    let geo = http_client::get(format!("{}/v1/plans/{id}/path.geojson", c.base))
        .await
        .unwrap();
    assert_eq!(geo.status().as_u16(), 200, "exports from any replica");
    // A resume on another replica, after the end, with the id of the progress before the result.
    let n = evs[evs.len() - 3].id;
    let (code, r) = SseReader::open(&a.base, &id, Some(n)).await;
    assert_eq!(code, 200);
    let tail = r.unwrap().rest().await;
    assert_eq!(
        tail.iter().map(|e| e.id).collect::<Vec<_>>(),
        evs[evs.len() - 2..]
            .iter()
            .map(|e| e.id)
            .collect::<Vec<_>>()
    );
    let (code, _) = SseReader::open(&b.base, &id, Some(evs.last().unwrap().id)).await;
    assert_eq!(code, 204);
}

#[tokio::test]
async fn a_running_job_is_cancelled_through_another_replica_within_a_second() {
    let Some(db) = scratch_db().await else { return };
    // A is the only replica when the job is submitted, so A's worker runs it; B comes up after.
    let a = replica(&db, 1, &[]).await;
    let (_, job) = post(&a.base, &s4(20000, 1), None).await;
    let id = job["id"].as_str().unwrap().to_string();
    let t = Instant::now();
    while get(&a.base, &id).await["progress"]["iteration"]
        .as_u64()
        .unwrap_or(0)
        < 2
    {
        assert!(
            t.elapsed() < Duration::from_secs(30),
            "the job never progressed"
        );
        tokio::time::sleep(Duration::from_millis(50)).await;
    }
    let b = replica(&db, 1, &[]).await;
    assert_eq!(get(&b.base, &id).await["status"], "running");
    let asked = Instant::now();
    let r = http_client::Client::new()
        .post(format!("{}/v1/plans/{id}/cancel", b.base))
        .send()
        .await
        .unwrap();
    assert_eq!(r.status().as_u16(), 202);
    let done = wait_done_at(&b.base, &id, Duration::from_secs(10)).await;
    let took = asked.elapsed();
    assert_eq!(done["status"], "cancelled", "{done}");
    assert_eq!(done["result"]["stop_reason"], "cancelled");
    // From the cancel on B to the cancelled result read back on B: A's worker saw the flag, stopped
    // and wrote its result within this.
    eprintln!("cross-replica cancel: {took:?} from the request to the cancelled result");
    assert!(took < Duration::from_secs(1), "cancel took {took:?}");
}

#[tokio::test]
async fn an_idempotency_key_names_one_job_across_replicas() {
    let Some(db) = scratch_db().await else { return };
    let reps = [
        replica(&db, 1, &[]).await,
        replica(&db, 1, &[]).await,
        replica(&db, 1, &[]).await,
    ];
    let body = quick_s1(10);
    let (c1, first) = post(&reps[0].base, &body, Some("field-9")).await;
    let (c2, again) = post(&reps[1].base, &body, Some("field-9")).await;
    assert_eq!(
        (c1, first["id"].clone()),
        (202, again["id"].clone()),
        "{c2} {again}"
    );
    let mut other = body.clone();
    other["planner"]["seed"] = 77.into();
    let (c3, p) = post(&reps[2].base, &other, Some("field-9")).await;
    assert_eq!(
        (c3, p["code"].as_str()),
        (422, Some("idempotency_key_reused")),
        "{p}"
    );
}

#[tokio::test]
async fn a_sigkilled_replicas_running_and_queued_jobs_finish_on_the_others_with_the_clean_result() {
    let Some(db) = scratch_db().await else { return };
    let mut a = replica(&db, 2, &[]).await;
    let bodies: Vec<Value> = (0..5).map(|i| s4(1500, 10 + i % 2)).collect();
    let mut ids = Vec::new();
    for b in &bodies {
        let (code, v) = post(&a.base, b, None).await;
        assert_eq!(code, 202, "{v}");
        ids.push(v["id"].as_str().unwrap().to_string());
    }
    let t = Instant::now();
    while get(&a.base, &ids[1]).await["status"] != "running" {
        assert!(t.elapsed() < Duration::from_secs(30));
        tokio::time::sleep(Duration::from_millis(20)).await;
    }
    a.child.kill().unwrap(); // SIGKILL: two running (leases lost), three queued
    a.child.wait().unwrap();
    let killed = Instant::now();
    let (b, c) = (replica(&db, 1, &[]).await, replica(&db, 1, &[]).await);
    let mut finished = Vec::new();
    for id in &ids {
        finished.push(
            wait_done_at(
                &c.base,
                id,
                Duration::from_secs(45).saturating_sub(killed.elapsed()),
            )
            .await,
        );
    }
    assert!(killed.elapsed() < Duration::from_secs(45));
    assert!(
        finished.iter().all(|v| v["status"] == "succeeded"),
        "{:?}",
        finished.iter().map(|v| &v["status"]).collect::<Vec<_>>()
    );
    assert!(
        finished[0]["attempts"].as_u64() >= Some(2) && finished[1]["attempts"].as_u64() >= Some(2),
        "the jobs that were running say they ran again"
    );
    assert_eq!(finished[4]["attempts"], 1, "a queued job ran once");
    // Same seed ⇒ same path, bit for bit, whichever replica and attempt produced it.
    let clean = [
        get(&b.base, &ids[0]).await["result"]["waypoints"].clone(),
        get(&b.base, &ids[1]).await["result"]["waypoints"].clone(),
    ];
    for (i, v) in finished.iter().enumerate() {
        assert_eq!(v["result"]["waypoints"], clean[i % 2], "job {i}");
    }
    let app = spawn().await; // a clean in-process run of seed 10
    let (_, local) = status_json(
        app.client
            .post(app.url("/v1/plans?wait=60"))
            .json(&bodies[0]),
    )
    .await;
    assert_eq!(
        local["result"]["waypoints"], clean[0],
        "a re-run gives the clean run's result"
    );
    app.shutdown().await.unwrap();
}
