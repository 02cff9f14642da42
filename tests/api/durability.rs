//! Fault tests on the real binary: SIGKILL and SIGTERM with jobs queued and running, restart on the
//! same data directory, every accepted job finishes with the result a clean run gives.

use crate::helpers::*;
use serde_json::Value;
use std::process::{Child, Command, Stdio};
use std::time::{Duration, Instant};

struct Server {
    child: Child,
    base: String,
}

fn free_port() -> u16 {
    std::net::TcpListener::bind("127.0.0.1:0")
        .unwrap()
        .local_addr()
        .unwrap()
        .port()
}

async fn start(dir: &std::path::Path, port: u16) -> Server {
    let child = Command::new(env!("CARGO_BIN_EXE_uavplan"))
        .args([
            "serve",
            "--bind",
            &format!("127.0.0.1:{port}"),
            "--workers",
            "1",
            "--data-dir",
        ])
        .arg(dir)
        .env("UAVPLAN_SHUTDOWN_GRACE_S", "0.3")
        .env("UAVPLAN_LOG_FILTER", "warn")
        .stdout(Stdio::null())
        .stderr(Stdio::null())
        .spawn()
        .expect("start the binary");
    let base = format!("http://127.0.0.1:{port}");
    let client = reqwest::Client::new();
    let t = Instant::now();
    while client.get(format!("{base}/livez")).send().await.is_err() {
        assert!(
            t.elapsed() < Duration::from_secs(20),
            "server did not start"
        );
        tokio::time::sleep(Duration::from_millis(20)).await;
    }
    Server { child, base }
}

fn slow_job(seed: u64) -> Value {
    let mut b = scenario("paper-s4");
    b["planner"] = serde_json::json!({ "pipeline": "paper", "iterations": 8000, "seed": seed });
    b
}

async fn wait_all(client: &reqwest::Client, base: &str, ids: &[String]) -> Vec<Value> {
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

async fn submit_all(client: &reqwest::Client, base: &str, bodies: &[Value]) -> Vec<String> {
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
    let client = reqwest::Client::new();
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
    let mut s2 = s2;
    s2.child.kill().unwrap();
    s2.child.wait().unwrap();
    std::fs::remove_dir_all(&dir).ok();
}

#[tokio::test]
async fn sigterm_during_load_loses_no_accepted_job_and_exits_zero() {
    let dir = std::env::temp_dir().join(format!("uavplan-term-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    let port = free_port();
    let client = reqwest::Client::new();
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
    let mut s2 = start(&dir, port).await;
    let finished = wait_all(&client, &s2.base, &ids).await;
    assert!(
        finished.iter().all(|v| v["status"] == "succeeded"),
        "{:?}",
        finished.iter().map(|v| &v["status"]).collect::<Vec<_>>()
    );
    s2.child.kill().unwrap();
    s2.child.wait().unwrap();
    std::fs::remove_dir_all(&dir).ok();
}
