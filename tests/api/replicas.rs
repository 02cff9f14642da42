//! Many replicas on one PostgreSQL database, as the real binary: a job submitted to one replica is
//! read, streamed, exported and cancelled from the others; idempotency keys hold across them; a
//! SIGKILLed replica's running and queued jobs finish on the others with the clean result.
//! Skipped (and said so) without `UAVPLAN_TEST_DATABASE_URL`.

use crate::helpers::*;
use crate::scratch_db::ScratchDb;
use crate::server::free_port;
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
    paper_s4(iterations, Some(100), Some(seed))
}

/// Submits `body` to `r` under the Idempotency-Key `key`: the status and the body.
pub async fn post_keyed(r: &Service, body: &Value, key: &str) -> (u16, Value) {
    status_json(
        r.post("/v1/plans")
            .header("Idempotency-Key", key)
            .json(body),
    )
    .await
}

#[tokio::test]
async fn a_job_submitted_to_one_replica_is_read_from_a_second_and_streamed_from_a_third() {
    let Some(db) = scratch_db().await else { return };
    let (a, b, c) = (
        replica(&db, 1, &[]).await,
        replica(&db, 1, &[]).await,
        replica(&db, 1, &[]).await,
    );
    // Plans for 4 s on any machine: several progress rows at ≤ 2 Hz.
    let id = a.submit_id(&running_for(4.0, 200)).await;
    let seen = b.job(&id).await;
    assert_eq!(seen["id"], id.as_str(), "B reads A's job: {seen}");
    let (code, evs) = c.events(&id, None).await;
    assert_eq!(code, 200);
    assert_well_formed(&evs, 0);
    assert!(
        progress_count(&evs) >= 2,
        "C streams the progress of a job running elsewhere: {} events",
        evs.len()
    );
    let done = b.job(&id).await;
    assert_eq!(done["status"], "succeeded");
    assert_eq!(evs.last().unwrap().data["result"], done["result"]);
    assert_eq!(
        c.job(&id).await["result"],
        done["result"],
        "every replica gives the same result"
    );
    let geo = c.export(&id, "path.geojson").await;
    assert_eq!(geo.status().as_u16(), 200, "exports from any replica");
    // A resume on another replica, after the end, with the id of the progress before the result.
    let n = evs[evs.len() - 3].id;
    let (code, tail) = a.events(&id, Some(n)).await;
    assert_eq!(code, 200);
    assert_eq!(
        tail.iter().map(|e| e.id).collect::<Vec<_>>(),
        evs[evs.len() - 2..]
            .iter()
            .map(|e| e.id)
            .collect::<Vec<_>>()
    );
    let (code, _) = b.open_events(&id, Some(evs.last().unwrap().id)).await;
    assert_eq!(code, 204);
}

#[tokio::test]
async fn a_running_job_is_cancelled_through_another_replica_within_a_second() {
    let Some(db) = scratch_db().await else { return };
    // A is the only replica when the job is submitted, so A's worker runs it; B comes up after.
    let a = replica(&db, 1, &[]).await;
    let id = a.submit_id(&s4(20000, 1)).await;
    a.wait_until_iteration(&id, 2).await;
    let b = replica(&db, 1, &[]).await;
    assert_eq!(b.job(&id).await["status"], "running");
    let asked = Instant::now();
    assert_eq!(b.cancel(&id).await.status().as_u16(), 202);
    let done = b.wait_done(&id, Duration::from_secs(10)).await;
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
    let (c1, first) = post_keyed(&reps[0], &body, "field-9").await;
    let (c2, again) = post_keyed(&reps[1], &body, "field-9").await;
    assert_eq!(
        (c1, first["id"].clone()),
        (202, again["id"].clone()),
        "{c2} {again}"
    );
    let mut other = body.clone();
    other["planner"]["seed"] = 77.into();
    let (c3, p) = post_keyed(&reps[2], &other, "field-9").await;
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
    let ids = a.submit_all(&bodies).await;
    a.wait_until_running(&ids[1]).await;
    a.kill(); // SIGKILL: two running (leases lost), three queued
    let killed = Instant::now();
    let (b, c) = (replica(&db, 1, &[]).await, replica(&db, 1, &[]).await);
    let finished = (c.wait_all_done(&ids, Duration::from_secs(45))).await;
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
        b.job(&ids[0]).await["result"]["waypoints"].clone(),
        b.job(&ids[1]).await["result"]["waypoints"].clone(),
    ];
    for (i, v) in finished.iter().enumerate() {
        assert_eq!(v["result"]["waypoints"], clean[i % 2], "job {i}");
    }
    assert_eq!(
        clean_run_waypoints(&bodies[0]).await, // a clean in-process run of seed 10
        clean[0],
        "a re-run gives the clean run's result"
    );
}
