//! The scale-out benchmark behind docs/scale-out.md (ignored by default; needs PostgreSQL):
//! `cargo test --release --locked --test api -- --ignored --nocapture scale_out_benchmark`
//! 1. claim throughput of the queue itself, trivial jobs, 1 vs 3 "replicas" (separate pools);
//! 2. progress write → SSE event delay across replicas (p50/p99/max);
//! 3. jobs/s of the real binaries with trivial planning jobs, 1, 2 and 3 replicas.

use crate::helpers::*;
use crate::replicas::{replica, s4, scratch_db};
use std::sync::Arc;
use std::time::{Duration, Instant};
use uavplan::api::jobs::store::postgres::Postgres;
use uavplan::api::jobs::store::{now_ms, Beat, Finish, Inserted, JobStore, Lease, NewJob};
use uavplan::api::jobs::{JobStatus, Progress};

fn new_job(id: String, request: String) -> NewJob {
    NewJob {
        id,
        owner: None,
        request,
        key: None,
        progress: Progress::default(),
        submitted_at_ms: now_ms(),
        label: ("hmsdbo".into(), 1),
    }
}

async fn fill(store: &Arc<dyn JobStore>, n: usize) {
    let tasks: Vec<_> = (0..8)
        .map(|t| {
            let s = store.clone();
            tokio::spawn(async move {
                for i in (t..n).step_by(8) {
                    let r = s
                        .insert(&new_job(format!("j{i:06}"), "{}".into()), usize::MAX >> 1)
                        .await
                        .unwrap();
                    assert!(matches!(r, Inserted::New(_)));
                }
            })
        })
        .collect();
    for t in tasks {
        t.await.unwrap();
    }
}

/// Claims and finishes every queued job with `replicas` pools × `per` workers: jobs/s.
async fn drain_rate(db: &str, replicas: usize, per: usize, n: usize) -> f64 {
    let stores: Vec<Arc<dyn JobStore>> = {
        let mut v: Vec<Arc<dyn JobStore>> = Vec::new();
        for _ in 0..replicas {
            v.push(Arc::new(Postgres::connect(db, per + 1).await.unwrap()));
        }
        v
    };
    fill(&stores[0], n).await;
    let t = Instant::now();
    let mut tasks = Vec::new();
    for (r, s) in stores.iter().enumerate() {
        for w in 0..per {
            let s = s.clone();
            tasks.push(tokio::spawn(async move {
                let owner = format!("r{r}w{w}");
                let mut done = 0usize;
                while let Some((rec, _)) = s.claim(&owner, Duration::from_secs(30)).await.unwrap() {
                    let l = Lease {
                        id: rec.id,
                        attempt: rec.attempts,
                        owner: owner.clone(),
                    };
                    let end = Finish {
                        status: JobStatus::Succeeded,
                        result: Some("{}".into()),
                        error: None,
                        progress: Progress::default(),
                        summary: None,
                    };
                    assert!(s.finish(&l, &end).await.unwrap().is_some());
                    done += 1;
                }
                done
            }));
        }
    }
    let mut total = 0;
    for t in tasks {
        total += t.await.unwrap();
    }
    assert_eq!(total, n, "every job claimed exactly once");
    n as f64 / t.elapsed().as_secs_f64()
}

fn pct(v: &mut [f64], p: f64) -> f64 {
    v.sort_by(f64::total_cmp);
    v[((v.len() as f64 - 1.0) * p).round() as usize]
}

/// Progress written by a worker outside replica B, as seen on B's event stream.
async fn sse_delay(db: &str, samples: u64) -> Vec<f64> {
    let b = replica(db, 1, &[("UAVPLAN_SSE_PROGRESS_INTERVAL_MS", "0")]).await;
    let busy_id = b.submit_id(&s4(20_000, 1)).await; // keeps B's only worker busy
    b.wait_until_running(&busy_id).await;
    let store = Postgres::connect(db, 2).await.unwrap();
    let request = serde_json::to_string(&quick_s1(5)).unwrap();
    store
        .insert(&new_job("probe".into(), request), 1000)
        .await
        .unwrap();
    let (rec, _) = store
        .claim("bench-worker", Duration::from_secs(60))
        .await
        .unwrap()
        .expect("the probe job");
    assert_eq!(rec.id, "probe");
    let lease = Lease {
        id: rec.id.clone(),
        attempt: rec.attempts,
        owner: "bench-worker".into(),
    };
    let (_, r) = b.open_events("probe", None).await;
    let mut r = r.expect("stream");
    let mut out = Vec::new();
    for i in 1..=samples {
        let p = Progress {
            iteration: i,
            of: samples,
            ..Progress::default()
        };
        let t0 = Instant::now();
        assert_eq!(
            store
                .heartbeat(&lease, Duration::from_secs(60), Some(&p))
                .await
                .unwrap(),
            Beat::Held { cancel: false }
        );
        loop {
            let e = r.next().await.expect("an event");
            if e.name == "progress" && e.data["iteration"] == i {
                break;
            }
        }
        out.push(t0.elapsed().as_secs_f64() * 1e3);
        tokio::time::sleep(Duration::from_millis(20)).await;
    }
    b.cancel(&busy_id).await;
    out
}

/// Jobs/s of `n` replicas (1 worker each) planning `jobs` trivial jobs submitted round-robin.
async fn binary_rate(db: &str, n: usize, jobs: usize) -> f64 {
    let mut reps = Vec::new();
    for _ in 0..n {
        reps.push(replica(db, 1, &[("UAVPLAN_QUEUE_CAPACITY", "100000")]).await);
    }
    let body = quick_s1(1);
    let t = Instant::now();
    let mut ids = Vec::new();
    for i in 0..jobs {
        ids.push(reps[i % n].submit_id(&body).await);
    }
    for (i, id) in ids.iter().enumerate() {
        reps[i % n].wait_done(id, Duration::from_secs(300)).await;
    }
    jobs as f64 / t.elapsed().as_secs_f64()
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
#[ignore = "benchmark: run with --ignored --nocapture (needs UAVPLAN_TEST_DATABASE_URL)"]
async fn scale_out_benchmark() {
    let Some(_) = scratch_db().await else { return };
    let n = 3000;
    println!("| queue drain (claim + finish, no-op jobs, {n} jobs) | jobs/s |\n| --- | --- |");
    for (replicas, per) in [(1, 4), (3, 4)] {
        for sync in ["on", "off"] {
            let db = scratch_db().await.unwrap();
            // synchronous_commit = off: commits do not wait for the WAL flush (what it costs here).
            let url = format!("{db}?options=-c%20synchronous_commit%3D{sync}");
            let rate = drain_rate(&url, replicas, per, n).await;
            println!("| {replicas} replica(s) × {per} workers, synchronous_commit = {sync} | {rate:.0} |");
        }
    }
    let db = scratch_db().await.unwrap();
    let mut d = sse_delay(&db, 200).await;
    let (p50, p99, max) = (pct(&mut d, 0.5), pct(&mut d, 0.99), pct(&mut d, 1.0));
    println!("\nprogress write → SSE event on another replica, {} samples: p50 {p50:.1} ms, p99 {p99:.1} ms, max {max:.1} ms", d.len());
    println!("\n| replicas (1 worker each) | trivial planning jobs/s |\n| --- | --- |");
    for r in 1..=3 {
        let db = scratch_db().await.unwrap();
        println!("| {r} | {:.1} |", binary_rate(&db, r, 200).await);
    }
}
