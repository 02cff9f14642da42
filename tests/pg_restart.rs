//! A PostgreSQL restart under load, against two replicas of the real binary: while the database is
//! down, submits answer 503 with Retry-After and /readyz fails; after it is back, both recover by
//! themselves and every job accepted before, during (none) and after the outage succeeds.
//!
//! It stops the database server, so it runs only when asked: `UAVPLAN_TEST_PG_RESTART=<version>/<cluster>`
//! (e.g. `15/main`, as `pg_lsclusters` names it) and `UAVPLAN_TEST_DATABASE_URL`; it is its own test
//! binary, so no other test shares the outage. Otherwise it says it was skipped and why.

#[path = "common/http_client.rs"]
mod http_client;
#[path = "common/scratch_db.rs"]
mod scratch_db;
#[path = "common/server.rs"]
mod server;
#[path = "common/service.rs"]
mod service;
#[path = "common/sse.rs"]
mod sse;

use scratch_db::ScratchDb;
use serde_json::Value;
use server::{free_port, Server};
use service::{accepted_id, scenario_with_planner, Service};
use std::process::Command;
use std::time::{Duration, Instant};

fn say_skipped(why: &str) {
    use std::io::Write;
    let _ = writeln!(std::io::stderr(), "SKIPPED: PostgreSQL restart test: {why}");
}

fn pg_ctl(cluster: &str, action: &str) {
    let (version, name) = cluster
        .split_once('/')
        .expect("UAVPLAN_TEST_PG_RESTART is VERSION/CLUSTER");
    let mut cmd = Command::new("pg_ctlcluster");
    cmd.args(["--skip-systemctl-redirect", version, name, action]);
    if action == "stop" {
        cmd.args(["-m", "fast"]);
    }
    let ok = cmd.status().expect("run pg_ctlcluster");
    assert!(ok.success(), "pg_ctlcluster {cluster} {action}: {ok:?}");
}

/// A replica of the binary on `db` with one worker and a lease of 3 s, ready.
async fn replica(db: &str) -> Server {
    let args = [
        "--workers",
        "1",
        "--store",
        "postgres",
        "--database-url",
        db,
    ];
    let r = Server::spawn(free_port(), args, &[("UAVPLAN_LEASE_S", "3")]);
    r.wait_for("/readyz", Duration::from_secs(30)).await;
    r
}

fn job(seed: u64) -> Value {
    scenario_with_planner(
        "paper-s4",
        serde_json::json!({ "iterations": 1500, "population": 100, "pipeline": "paper", "seed": seed }),
    )
}

async fn submit(r: &Service, seed: u64) -> http_client::Response {
    r.submit(&job(seed)).await
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn a_database_restart_under_load_gives_503s_then_recovers_without_losing_an_accepted_job() {
    let (Ok(url), Ok(cluster)) = (
        std::env::var("UAVPLAN_TEST_DATABASE_URL"),
        std::env::var("UAVPLAN_TEST_PG_RESTART"),
    ) else {
        say_skipped("needs UAVPLAN_TEST_DATABASE_URL and UAVPLAN_TEST_PG_RESTART=VERSION/CLUSTER (it stops the server)");
        return;
    };
    let db = ScratchDb::create(&url, "uavplan_test")
        .await
        .expect("create a test database");
    let (a, b) = (replica(&db).await, replica(&db).await);
    let mut ids = Vec::new();
    for seed in 0..4 {
        let r = submit(if seed % 2 == 0 { &a } else { &b }, seed).await;
        ids.push(accepted_id(r).await);
    }
    // under load: the first job has left the queue when the database goes
    service::eventually("the first job started", Duration::from_secs(60), || async {
        let v = a.job(&ids[0]).await;
        if v["status"] == "queued" {
            Err(v.to_string())
        } else {
            Ok(())
        }
    })
    .await;
    pg_ctl(&cluster, "stop");
    let down = Instant::now();
    for r in [&a, &b] {
        let refused = submit(r, 9).await;
        assert_eq!(
            refused.status().as_u16(),
            503,
            "a submit while the database is down"
        );
        assert!(refused.headers().contains_key("retry-after"));
        let p: Value = refused.json().await.unwrap();
        assert!(
            p["detail"]
                .as_str()
                .unwrap_or_default()
                .contains("job store"),
            "{p}"
        );
        assert_eq!(server::status_of(r.get("/readyz")).await, 503);
    }
    tokio::time::sleep(Duration::from_secs(2)).await;
    pg_ctl(&cluster, "start");
    let outage = down.elapsed();
    for r in [&a, &b] {
        r.wait_for("/readyz", Duration::from_secs(30)).await;
    }
    let r = submit(&b, 5).await;
    assert_eq!(r.status().as_u16(), 202, "submits are accepted again");
    ids.push(accepted_id(r).await);
    for v in a.wait_all_done(&ids, Duration::from_secs(120)).await {
        assert_eq!(v["status"], "succeeded", "{v}");
    }
    eprintln!(
        "database down for {outage:?}; all {} accepted jobs succeeded",
        ids.len()
    );
}
