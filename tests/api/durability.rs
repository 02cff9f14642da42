//! Fault tests on the real binary: SIGKILL and SIGTERM with jobs queued and running, restart on the
//! same data directory, every accepted job finishes with the result a clean run gives; a full and a
//! locked store give 503 and failing readiness, then recover; tenants stay isolated across restarts.

use crate::helpers::*;
use crate::http_client;
use crate::server::{free_port, Server};
use serde_json::Value;
use std::process::Command;
use std::time::{Duration, Instant};

async fn start(dir: &std::path::Path, port: u16) -> Server {
    start_with(dir, port, &[]).await
}

/// Starts the binary on `dir` with extra `UAVPLAN_…` environment variables; waits for /livez.
async fn start_with(dir: &std::path::Path, port: u16, env: &[(&str, &str)]) -> Server {
    let env: Vec<_> = [("UAVPLAN_SHUTDOWN_GRACE_S", "0.3")]
        .into_iter()
        .chain(env.iter().copied())
        .collect();
    let args: [&std::ffi::OsStr; 4] = [
        "--workers".as_ref(),
        "1".as_ref(),
        "--data-dir".as_ref(),
        dir.as_os_str(),
    ];
    let s = Server::spawn(port, args, &env);
    s.wait_for("/livez", Duration::from_secs(20)).await;
    s
}

fn slow_job(seed: u64) -> Value {
    let mut b = scenario("paper-s4");
    b["planner"] = serde_json::json!({ "pipeline": "paper", "iterations": 8000, "seed": seed });
    b
}

async fn wait_all(client: &http_client::Client, base: &str, ids: &[String]) -> Vec<Value> {
    let t = Instant::now();
    let mut out = Vec::new();
    for id in ids {
        loop {
            let v: Value = client
                .get(format!("{base}/v1/plans/{id}"))
                .send()
                .await
                .unwrap()
                .json()
                .await
                .unwrap();
            if v["done"] == true {
                out.push(v);
                break;
            }
            assert!(
                t.elapsed() < Duration::from_secs(120),
                "job {id} did not finish: {v}"
            );
            tokio::time::sleep(Duration::from_millis(50)).await;
        }
    }
    out
}

async fn submit_all(client: &http_client::Client, base: &str, bodies: &[Value]) -> Vec<String> {
    let mut ids = Vec::new();
    for b in bodies {
        let r = client
            .post(format!("{base}/v1/plans"))
            .json(b)
            .send()
            .await
            .unwrap();
        assert_eq!(r.status().as_u16(), 202);
        ids.push(
            r.json::<Value>().await.unwrap()["id"]
                .as_str()
                .unwrap()
                .to_string(),
        );
    }
    ids
}

/// The waypoints a clean run (in-process, memory store) gives for `body`.
async fn clean_waypoints(body: &Value) -> String {
    let app = spawn().await;
    let v: Value = app
        .client
        .post(app.url("/v1/plans?wait=60"))
        .json(body)
        .send()
        .await
        .unwrap()
        .json()
        .await
        .unwrap();
    app.shutdown().await.unwrap();
    serde_json::to_string(&v["result"]["waypoints"]).unwrap()
}

#[tokio::test]
async fn after_sigkill_and_restart_every_accepted_job_succeeds_with_the_clean_result() {
    let dir = std::env::temp_dir().join(format!("uavplan-kill-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    let port = free_port();
    let client = http_client::Client::new();
    let mut s = start(&dir, port).await;
    // one finished job, then one running and two queued
    let done = submit_all(&client, &s.base, &[quick_s1(10)]).await;
    wait_all(&client, &s.base, &done).await;
    let bodies = [slow_job(1), slow_job(2), slow_job(3)];
    let ids = submit_all(&client, &s.base, &bodies).await;
    let t = Instant::now();
    loop {
        let v: Value = client
            .get(format!("{}/v1/plans/{}", s.base, ids[0]))
            .send()
            .await
            .unwrap()
            .json()
            .await
            .unwrap();
        if v["status"] == "running" {
            break;
        }
        assert!(t.elapsed() < Duration::from_secs(20));
        tokio::time::sleep(Duration::from_millis(10)).await;
    }
    s.child.kill().unwrap(); // SIGKILL
    s.child.wait().unwrap();
    let s2 = start(&dir, port).await;
    let before: Value = client
        .get(format!("{}/v1/plans/{}", s2.base, done[0]))
        .send()
        .await
        .unwrap()
        .json()
        .await
        .unwrap();
    assert_eq!(
        before["status"], "succeeded",
        "finished jobs stay readable across a restart"
    );
    assert!(before["result"]["waypoints"]
        .as_array()
        .is_some_and(|w| w.len() > 2));
    let finished = wait_all(&client, &s2.base, &ids).await;
    assert!(
        finished.iter().all(|v| v["status"] == "succeeded"),
        "{:?}",
        finished.iter().map(|v| &v["status"]).collect::<Vec<_>>()
    );
    assert_eq!(
        finished[0]["attempts"], 2,
        "the job that was running is re-run and says so"
    );
    assert_eq!(finished[1]["attempts"], 1);
    let recovered = serde_json::to_string(&finished[0]["result"]["waypoints"]).unwrap();
    assert_eq!(
        recovered,
        clean_waypoints(&bodies[0]).await,
        "a re-run gives the clean run's result"
    );
    drop(s2); // kills it
    std::fs::remove_dir_all(&dir).ok();
}

#[tokio::test]
async fn sigterm_during_load_loses_no_accepted_job_and_exits_zero() {
    let dir = std::env::temp_dir().join(format!("uavplan-term-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    let port = free_port();
    let client = http_client::Client::new();
    let mut s = start(&dir, port).await;
    let ids = submit_all(&client, &s.base, &[slow_job(4), slow_job(5), quick_s1(5)]).await;
    tokio::time::sleep(Duration::from_millis(300)).await;
    let ok = Command::new("kill")
        .args(["-TERM", &s.child.id().to_string()])
        .status()
        .unwrap();
    assert!(ok.success());
    let status = s.child.wait().unwrap();
    assert!(status.success(), "exit status {status:?}");
    let s2 = start(&dir, port).await;
    let finished = wait_all(&client, &s2.base, &ids).await;
    assert!(
        finished.iter().all(|v| v["status"] == "succeeded"),
        "{:?}",
        finished.iter().map(|v| &v["status"]).collect::<Vec<_>>()
    );
    drop(s2); // kills it
    std::fs::remove_dir_all(&dir).ok();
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

#[tokio::test]
async fn a_full_store_answers_503_fails_readiness_and_recovers_after_eviction() {
    let dir = std::env::temp_dir().join(format!("uavplan-full-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    let port = free_port();
    let client = http_client::Client::new();
    let env = [("UAVPLAN_STORE_MAX_MB", "2"), ("UAVPLAN_JOB_TTL_S", "3")];
    let s = start_with(&dir, port, &env).await;
    let mut accepted = Vec::new();
    let mut refused = None;
    for i in 0..40 {
        let r = client
            .post(format!("{}/v1/plans", s.base))
            .json(&big_job(i))
            .send()
            .await
            .unwrap();
        match r.status().as_u16() {
            202 => accepted.push(
                r.json::<Value>().await.unwrap()["id"]
                    .as_str()
                    .unwrap()
                    .to_string(),
            ),
            503 => {
                assert!(r.headers().contains_key("retry-after"));
                refused = Some(r.json::<Value>().await.unwrap());
                break;
            }
            other => panic!("submit {i}: unexpected status {other}"),
        }
    }
    let refused = refused.expect("the 2 MiB store fills up within 40 requests of 300 KB");
    assert_eq!(refused["code"], "unavailable");
    assert!(
        refused["detail"].as_str().unwrap().contains("job store"),
        "{refused}"
    );
    assert!(!accepted.is_empty());
    let (ready, _) = status_json(client.get(format!("{}/readyz", s.base))).await;
    assert_eq!(ready, 503, "readiness fails while the store is full");
    let metrics = client
        .get(format!("{}/metrics", s.base))
        .send()
        .await
        .unwrap()
        .text()
        .await
        .unwrap();
    assert!(metrics.contains("uavplan_store_ok 0\n"), "{metrics}");
    let bytes: f64 = metrics
        .lines()
        .find_map(|l| l.strip_prefix("uavplan_store_file_bytes "))
        .expect("a file size gauge")
        .parse()
        .unwrap();
    assert!(
        bytes > 1.5 * 1024.0 * 1024.0,
        "the file is near its 2 MiB cap: {bytes}"
    );
    assert_eq!(
        status_json(client.get(format!("{}/livez", s.base))).await.0,
        200,
        "the process lives"
    );
    let done = wait_all(&client, &s.base, &accepted).await;
    assert!(
        done.iter().all(|v| v["status"] == "succeeded"),
        "accepted jobs still finish"
    );
    // Finished jobs are evicted after job_ttl_s = 3 s; that frees room and readiness comes back.
    let t = Instant::now();
    loop {
        if status_json(client.get(format!("{}/readyz", s.base)))
            .await
            .0
            == 200
        {
            break;
        }
        assert!(
            t.elapsed() < Duration::from_secs(30),
            "readiness did not recover"
        );
        tokio::time::sleep(Duration::from_millis(200)).await;
    }
    let r = client
        .post(format!("{}/v1/plans", s.base))
        .json(&big_job(99))
        .send()
        .await
        .unwrap();
    assert_eq!(r.status().as_u16(), 202, "submits are accepted again");
    drop(s); // kills it
    std::fs::remove_dir_all(&dir).ok();
}

#[tokio::test]
async fn a_store_locked_by_another_process_answers_503_then_recovers() {
    let dir = std::env::temp_dir().join(format!("uavplan-lock-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    let port = free_port();
    let client = http_client::Client::new();
    let s = start(&dir, port).await;
    let post = || {
        client
            .post(format!("{}/v1/plans", s.base))
            .json(&quick_s1(3))
    };
    assert_eq!(post().send().await.unwrap().status().as_u16(), 202);
    let locker = rusqlite::Connection::open(dir.join("uavplan.sqlite")).unwrap();
    locker.execute_batch("BEGIN EXCLUSIVE").unwrap();
    let r = post().send().await.unwrap();
    assert_eq!(
        r.status().as_u16(),
        503,
        "a locked store refuses the submit"
    );
    let v: Value = r.json().await.unwrap();
    assert!(v["detail"].as_str().unwrap().contains("locked"), "{v}");
    assert_eq!(
        status_json(client.get(format!("{}/readyz", s.base)))
            .await
            .0,
        503
    );
    locker.execute_batch("COMMIT").unwrap();
    drop(locker);
    assert_eq!(
        status_json(client.get(format!("{}/readyz", s.base)))
            .await
            .0,
        200
    );
    assert_eq!(post().send().await.unwrap().status().as_u16(), 202);
    drop(s); // kills it
    std::fs::remove_dir_all(&dir).ok();
}

#[tokio::test]
async fn tenants_and_their_idempotency_keys_survive_a_restart() {
    let dir = std::env::temp_dir().join(format!("uavplan-tenant-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    let port = free_port();
    let client = http_client::Client::new();
    let (ka, kb) = ("key-of-farm-a-0123456789", "key-of-farm-b-0123456789");
    let env = [
        ("UAVPLAN_AUTH", "api_key"),
        (
            "UAVPLAN_API_KEYS",
            "farm-a:key-of-farm-a-0123456789,farm-b:key-of-farm-b-0123456789",
        ),
    ];
    let mut s = start_with(&dir, port, &env).await;
    let submit = |base: String, key: &'static str| {
        client
            .post(format!("{base}/v1/plans?wait=30"))
            .bearer_auth(key)
            .header("idempotency-key", "field-7")
            .json(&quick_s1(5))
            .send()
    };
    let a: Value = submit(s.base.clone(), ka)
        .await
        .unwrap()
        .json()
        .await
        .unwrap();
    assert_eq!(a["status"], "succeeded", "{a}");
    s.child.kill().unwrap();
    s.child.wait().unwrap();
    let s2 = start_with(&dir, port, &env).await;
    let url = format!("{}/v1/plans/{}", s2.base, a["id"].as_str().unwrap());
    let own = client.get(&url).bearer_auth(ka).send().await.unwrap();
    assert_eq!(own.status().as_u16(), 200);
    let other = client.get(&url).bearer_auth(kb).send().await.unwrap();
    assert_eq!(other.status().as_u16(), 404, "B still cannot see A's job");
    let retry = submit(s2.base.clone(), ka).await.unwrap();
    assert_eq!(retry.status().as_u16(), 200);
    assert_eq!(
        retry.json::<Value>().await.unwrap()["id"],
        a["id"],
        "A's key still finds A's job"
    );
    let b: Value = submit(s2.base.clone(), kb)
        .await
        .unwrap()
        .json()
        .await
        .unwrap();
    assert_ne!(b["id"], a["id"], "B's same key is B's own");
    drop(s2); // kills it
    std::fs::remove_dir_all(&dir).ok();
}
