//! The contract of a [`JobStore`], as one suite of generic checks run against every
//! implementation (SQLite file, SQLite in memory, PostgreSQL), in the spirit of
//! `optim::conformance`. PostgreSQL runs get a fresh database each (`UAVPLAN_TEST_DATABASE_URL`
//! names the server); without it they are skipped, and say so on the terminal.

// Each check is named by the sentence it proves.
#![allow(missing_docs)]

use super::*;
use crate::api::jobs::sse;
use std::collections::HashSet;
use std::sync::Arc;

fn new_job(id: &str, at: f64, key: Option<(&str, u64)>, owner: Option<&str>) -> NewJob {
    NewJob {
        id: id.into(),
        owner: owner.map(Into::into),
        request: format!("{{\"job\":\"{id}\"}}"),
        key: key.map(|(k, f)| (k.into(), f)),
        progress: Progress {
            of: 100,
            ..Progress::default()
        },
        submitted_at_ms: at,
        label: ("hmsdbo".into(), 7),
    }
}

async fn put(s: &dyn JobStore, id: &str, at: f64) -> Record {
    match s.insert(&new_job(id, at, None, None), 1000).await.unwrap() {
        Inserted::New(r) => r,
        other => panic!("insert {id}: {other:?}"),
    }
}

fn lease_of(r: &Record, owner: &str) -> Lease {
    Lease {
        id: r.id.clone(),
        attempt: r.attempts,
        owner: owner.into(),
    }
}

const LONG: Duration = Duration::from_secs(60);

fn progress(i: u64) -> Progress {
    Progress {
        iteration: i,
        of: 100,
        evaluations: i * 10,
        best_cost: Some(100.0 / i as f64),
        mean_cost: None,
        elapsed_ms: i as f64,
        ..Progress::default()
    }
}

pub async fn inserted_jobs_read_back_queued_with_their_request(s: Arc<dyn JobStore>) {
    let s = &*s;
    let r = put(s, "a", 1.0).await;
    assert_eq!(
        (r.status, r.attempts, r.seq, r.status_seq),
        (JobStatus::Queued, 1, 1, 1)
    );
    assert_eq!(s.get("a").await.unwrap(), Some(r.clone()));
    assert_eq!(r.progress.of, 100);
    assert_eq!(
        s.request("a").await.unwrap().as_deref(),
        Some("{\"job\":\"a\"}")
    );
    assert_eq!(s.get("nope").await.unwrap(), None);
    assert_eq!(s.request("nope").await.unwrap(), None);
}

pub async fn an_owners_idempotency_key_finds_its_job_and_another_owner_may_reuse_it(
    s: Arc<dyn JobStore>,
) {
    let s = &*s;
    let a = s
        .insert(&new_job("a", 1.0, Some(("k", 7)), Some("farm-a")), 10)
        .await
        .unwrap();
    assert!(matches!(a, Inserted::New(_)), "{a:?}");
    let again = s
        .insert(&new_job("a2", 2.0, Some(("k", 8)), Some("farm-a")), 10)
        .await
        .unwrap();
    match again {
        Inserted::Existing(r) => assert_eq!((r.id.as_str(), r.key), ("a", Some(("k".into(), 7)))),
        other => panic!("{other:?}"),
    }
    let b = s
        .insert(&new_job("b", 3.0, Some(("k", 7)), Some("farm-b")), 10)
        .await
        .unwrap();
    assert!(
        matches!(b, Inserted::New(_)),
        "another tenant's key is its own: {b:?}"
    );
    let none = s
        .insert(&new_job("c", 4.0, Some(("k", 7)), None), 10)
        .await
        .unwrap();
    assert!(
        matches!(none, Inserted::New(_)),
        "no owner is an owner of its own: {none:?}"
    );
    assert!(
        s.get("a2").await.unwrap().is_none(),
        "nothing was inserted for the retry"
    );
}

pub async fn a_full_queue_refuses_new_jobs_but_still_finds_an_existing_key(s: Arc<dyn JobStore>) {
    let s = &*s;
    let k = s
        .insert(&new_job("a", 1.0, Some(("k", 1)), None), 2)
        .await
        .unwrap();
    assert!(matches!(k, Inserted::New(_)));
    put(s, "b", 2.0).await;
    let full = s.insert(&new_job("c", 3.0, None, None), 2).await.unwrap();
    assert_eq!(full, Inserted::QueueFull);
    let retry = s
        .insert(&new_job("a-again", 4.0, Some(("k", 1)), None), 2)
        .await
        .unwrap();
    assert!(
        matches!(retry, Inserted::Existing(ref r) if r.id == "a"),
        "{retry:?}"
    );
    s.claim("w", LONG).await.unwrap().expect("a queued job");
    assert!(
        matches!(
            s.insert(&new_job("c", 5.0, None, None), 2).await.unwrap(),
            Inserted::New(_)
        ),
        "room again after a claim"
    );
}

pub async fn claims_take_the_oldest_queued_job_and_each_job_once_even_when_concurrent(
    s: Arc<dyn JobStore>,
) {
    put(&*s, "late", 5.0).await;
    put(&*s, "early", 1.0).await;
    let (r, req) = s.claim("w1", LONG).await.unwrap().expect("a job");
    assert_eq!(
        (r.id.as_str(), r.status, r.attempts),
        ("early", JobStatus::Running, 1)
    );
    assert_eq!(req, "{\"job\":\"early\"}");
    assert!(r.seq > 1 && r.status_seq == r.seq && r.started_at_ms.is_some());
    assert_eq!(s.claim("w2", LONG).await.unwrap().unwrap().0.id, "late");
    assert!(s.claim("w3", LONG).await.unwrap().is_none(), "nothing left");
    for i in 0..24 {
        put(&*s, &format!("j{i:02}"), 10.0 + i as f64).await;
    }
    let tasks: Vec<_> = (0..6)
        .map(|w| {
            let s = s.clone();
            tokio::spawn(async move {
                let mut got = Vec::new();
                while let Some((r, _)) = s.claim(&format!("c{w}"), LONG).await.unwrap() {
                    got.push(r.id);
                }
                got
            })
        })
        .collect();
    let mut all = Vec::new();
    for t in tasks {
        all.extend(t.await.unwrap());
    }
    let distinct: HashSet<&String> = all.iter().collect();
    assert_eq!(
        (all.len(), distinct.len()),
        (24, 24),
        "every job claimed exactly once: {all:?}"
    );
}

pub async fn a_claim_passes_over_the_tenants_it_is_told_to_skip_and_keeps_their_order(
    s: Arc<dyn JobStore>,
) {
    for (id, at, owner) in [
        ("a1", 1.0, Some("farm-a")),
        ("n1", 2.0, None),
        ("a2", 3.0, Some("farm-a")),
        ("b1", 4.0, Some("farm-b")),
    ] {
        s.insert(&new_job(id, at, None, owner), 1000).await.unwrap();
    }
    let skip = |t: &[&str]| t.iter().map(|t| t.to_string()).collect::<Vec<_>>();
    let next = |t: Vec<String>| {
        let s = s.clone();
        async move {
            s.claim_skipping("w", LONG, &t)
                .await
                .unwrap()
                .map(|(r, _)| r.id)
        }
    };
    assert_eq!(next(skip(&["farm-a", ""])).await.as_deref(), Some("b1"));
    assert_eq!(
        next(skip(&["farm-a"])).await.as_deref(),
        Some("n1"),
        "\"\" is the job without a tenant"
    );
    assert_eq!(
        next(skip(&["farm-a"])).await,
        None,
        "only farm-a's jobs are left"
    );
    assert_eq!(
        next(skip(&[])).await.as_deref(),
        Some("a1"),
        "oldest first again"
    );
    assert_eq!(next(skip(&["farm-b"])).await.as_deref(), Some("a2"));
}

pub async fn heartbeats_renew_the_lease_record_progress_and_report_cancel_requests(
    s: Arc<dyn JobStore>,
) {
    let s = &*s;
    put(s, "a", 1.0).await;
    let (r, _) = s.claim("w", LONG).await.unwrap().unwrap();
    let l = lease_of(&r, "w");
    assert_eq!(
        s.heartbeat(&l, LONG, None).await.unwrap(),
        Beat::Held { cancel: false }
    );
    assert_eq!(
        s.get("a").await.unwrap().unwrap().seq,
        r.seq,
        "a bare heartbeat is no visible change"
    );
    assert_eq!(
        s.heartbeat(&l, LONG, Some(&progress(3))).await.unwrap(),
        Beat::Held { cancel: false }
    );
    let after = s.get("a").await.unwrap().unwrap();
    assert_eq!(after.progress, progress(3), "progress is stored exactly");
    assert_eq!(
        (after.seq, after.progress_seq, after.status_seq),
        (r.seq + 1, r.seq + 1, r.status_seq)
    );
    let other = Lease {
        owner: "intruder".into(),
        ..l.clone()
    };
    assert_eq!(
        s.heartbeat(&other, LONG, Some(&progress(9))).await.unwrap(),
        Beat::Lost,
        "fenced by owner"
    );
    let c = s.cancel("a").await.unwrap().unwrap();
    assert!(c.cancel_requested && c.status == JobStatus::Running);
    assert_eq!(
        s.heartbeat(&l, LONG, None).await.unwrap(),
        Beat::Held { cancel: true }
    );
}

pub async fn an_expired_lease_is_reaped_to_the_queue_and_the_old_attempt_is_fenced_out(
    s: Arc<dyn JobStore>,
) {
    let s = &*s;
    put(s, "a", 1.0).await;
    let (r, _) = s
        .claim("dead", Duration::from_millis(1))
        .await
        .unwrap()
        .unwrap();
    let old = lease_of(&r, "dead");
    tokio::time::sleep(Duration::from_millis(30)).await;
    assert_eq!(s.reap(3).await.unwrap(), vec!["a".to_string()]);
    let q = s.get("a").await.unwrap().unwrap();
    assert_eq!((q.status, q.attempts), (JobStatus::Queued, 2));
    assert!(q.status_seq > r.status_seq);
    assert!(s.reap(3).await.unwrap().is_empty(), "reaped once");
    let (r2, _) = s.claim("alive", LONG).await.unwrap().unwrap();
    assert_eq!(r2.attempts, 2);
    assert_eq!(
        s.heartbeat(&old, LONG, Some(&progress(5))).await.unwrap(),
        Beat::Lost
    );
    let end = Finish {
        status: JobStatus::Succeeded,
        result: Some("{\"old\":1}".into()),
        error: None,
        progress: progress(5),
        summary: None,
    };
    assert_eq!(
        s.finish(&old, &end).await.unwrap(),
        None,
        "the lost attempt writes nothing"
    );
    assert!(!s.release(&old).await.unwrap());
    let new = lease_of(&r2, "alive");
    let fin = Finish {
        result: Some("{\"new\":2}".into()),
        ..end
    };
    assert!(s.finish(&new, &fin).await.unwrap().is_some());
    let done = s.get("a").await.unwrap().unwrap();
    assert_eq!(
        (done.status, done.result.as_deref(), done.attempts),
        (JobStatus::Succeeded, Some("{\"new\":2}"), 2)
    );
    assert!(done.finished_at_ms.is_some());
    assert_eq!(
        s.finish(&new, &fin).await.unwrap(),
        None,
        "an attempt ends once"
    );
}

pub async fn a_job_that_lost_its_lease_max_attempts_times_fails_and_a_cancelled_one_ends_cancelled(
    s: Arc<dyn JobStore>,
) {
    let s = &*s;
    put(s, "a", 1.0).await;
    for attempt in 1..=2 {
        let (r, _) = s
            .claim("w", Duration::from_millis(1))
            .await
            .unwrap()
            .unwrap();
        assert_eq!(r.attempts, attempt);
        tokio::time::sleep(Duration::from_millis(30)).await;
        s.reap(2).await.unwrap();
    }
    let f = s.get("a").await.unwrap().unwrap();
    assert_eq!((f.status, f.attempts), (JobStatus::Failed, 2));
    assert!(
        f.error
            .as_deref()
            .is_some_and(|e| e.contains("max_attempts")),
        "{f:?}"
    );
    assert!(s.claim("w", LONG).await.unwrap().is_none());
    put(s, "b", 2.0).await;
    s.claim("w", Duration::from_millis(1))
        .await
        .unwrap()
        .unwrap();
    s.cancel("b").await.unwrap();
    tokio::time::sleep(Duration::from_millis(30)).await;
    s.reap(5).await.unwrap();
    assert_eq!(
        s.get("b").await.unwrap().unwrap().status,
        JobStatus::Cancelled
    );
}

pub async fn cancel_ends_a_queued_job_at_once_and_leaves_finished_ones_alone(s: Arc<dyn JobStore>) {
    let s = &*s;
    let r = put(s, "a", 1.0).await;
    let c = s.cancel("a").await.unwrap().unwrap();
    assert_eq!(c.status, JobStatus::Cancelled);
    assert!(c.seq > r.seq && c.status_seq == c.seq && c.finished_at_ms.is_some());
    assert!(
        s.claim("w", LONG).await.unwrap().is_none(),
        "a cancelled job is not claimed"
    );
    let again = s.cancel("a").await.unwrap().unwrap();
    assert_eq!(
        again.seq, c.seq,
        "cancelling a finished job changes nothing"
    );
    assert!(s.cancel("nope").await.unwrap().is_none());
}

pub async fn the_final_write_orders_progress_before_status_in_event_ids(s: Arc<dyn JobStore>) {
    let s = &*s;
    put(s, "a", 1.0).await;
    let (r, _) = s.claim("w", LONG).await.unwrap().unwrap();
    let l = lease_of(&r, "w");
    s.heartbeat(&l, LONG, Some(&progress(50))).await.unwrap();
    let mid = s.get("a").await.unwrap().unwrap();
    let end = Finish {
        status: JobStatus::Succeeded,
        result: Some("{}".into()),
        error: None,
        progress: progress(100),
        summary: None,
    };
    let seq = s.finish(&l, &end).await.unwrap().unwrap();
    let done = s.get("a").await.unwrap().unwrap();
    assert_eq!(
        (done.seq, done.status_seq, done.progress_seq),
        (seq, seq, seq)
    );
    let marks = sse::Marks {
        status: done.status,
        status_seq: done.status_seq,
        has_progress: true,
        progress_seq: done.progress_seq,
    };
    let ids: Vec<u64> = sse::due(marks, 0).iter().map(|x| x.0).collect();
    assert!(
        ids.windows(2).all(|w| w[0] < w[1]) && ids[0] > sse::event_id(mid.seq, sse::Kind::Terminal),
        "{ids:?}"
    );
    // A final progress equal to the last one keeps its sequence number (no repeated progress event).
    put(s, "b", 2.0).await;
    let (r, _) = s.claim("w", LONG).await.unwrap().unwrap();
    let l = lease_of(&r, "w");
    s.heartbeat(&l, LONG, Some(&progress(7))).await.unwrap();
    let p_seq = s.get("b").await.unwrap().unwrap().progress_seq;
    let same = Finish {
        progress: progress(7),
        ..end
    };
    s.finish(&l, &same).await.unwrap().unwrap();
    let b = s.get("b").await.unwrap().unwrap();
    assert_eq!(b.progress_seq, p_seq);
    assert!(b.status_seq > p_seq);
}

pub async fn release_requeues_with_one_more_attempt(s: Arc<dyn JobStore>) {
    let s = &*s;
    put(s, "a", 1.0).await;
    let (r, _) = s.claim("w", LONG).await.unwrap().unwrap();
    assert!(s.release(&lease_of(&r, "w")).await.unwrap());
    let q = s.get("a").await.unwrap().unwrap();
    assert_eq!((q.status, q.attempts), (JobStatus::Queued, 2));
    assert_eq!(s.claim("v", LONG).await.unwrap().unwrap().0.attempts, 2);
}

pub async fn eviction_deletes_only_jobs_finished_before_the_cutoff_and_frees_their_keys(
    s: Arc<dyn JobStore>,
) {
    let s = &*s;
    let k = s
        .insert(&new_job("old", 1.0, Some(("k", 1)), None), 10)
        .await
        .unwrap();
    assert!(matches!(k, Inserted::New(_)));
    put(s, "queued", 2.0).await;
    s.cancel("old").await.unwrap();
    let cut = now_ms() + 1000.0;
    assert_eq!(
        s.evict(now_ms() - 60_000.0).await.unwrap(),
        0,
        "finished just now"
    );
    assert_eq!(s.evict(cut).await.unwrap(), 1);
    assert!(s.get("old").await.unwrap().is_none());
    assert!(
        s.get("queued").await.unwrap().is_some(),
        "unfinished jobs stay"
    );
    let fresh = s
        .insert(&new_job("new", 3.0, Some(("k", 2)), None), 10)
        .await
        .unwrap();
    assert!(
        matches!(fresh, Inserted::New(_)),
        "the key died with its job"
    );
    s.compact().await.unwrap();
}

pub async fn counts_and_health_reflect_the_store(s: Arc<dyn JobStore>) {
    let s = &*s;
    put(s, "a", 1.0).await;
    put(s, "b", 2.0).await;
    put(s, "c", 3.0).await;
    s.claim("w", LONG).await.unwrap();
    s.cancel("c").await.unwrap();
    assert_eq!(s.counts().await.unwrap(), [1, 1, 0, 0, 1]);
    assert!(s.healthy(1 << 16).await);
}

pub async fn the_list_pages_a_tenants_jobs_newest_first_by_time_then_id_with_summaries_not_results(
    s: Arc<dyn JobStore>,
) {
    let s = &*s;
    for (id, at, owner) in [
        ("j1", 1.0, Some("t1")),
        ("j2", 2.0, Some("t1")),
        ("j3", 3.0, Some("t1")),
        ("x3", 3.0, Some("t2")),
        ("j4a", 4.0, Some("t1")),
        ("j4b", 4.0, Some("t1")),
        ("n4", 4.0, None),
        ("j5", 5.0, Some("t1")),
    ] {
        s.insert(&new_job(id, at, None, owner), 1000).await.unwrap();
    }
    let (r, _) = s.claim("w", LONG).await.unwrap().unwrap();
    assert_eq!(r.id, "j1");
    let end = Finish {
        status: JobStatus::Succeeded,
        result: Some("{\"waypoints\":[[0,0,0]],\"length_m\":1}".into()),
        error: None,
        progress: progress(100),
        summary: Some("{\"length_m\":1}".into()),
    };
    s.finish(&lease_of(&r, "w"), &end).await.unwrap().unwrap();
    let page = |q: ListQuery| async move {
        let rows = s.list(&q).await.unwrap();
        assert!(
            rows.iter().all(|r| r.result.is_none()),
            "no result in a list"
        );
        rows.into_iter().map(|r| r.id).collect::<Vec<_>>()
    };
    let t1 = |limit| ListQuery {
        owner: Some("t1".into()),
        limit,
        ..ListQuery::default()
    };
    assert_eq!(page(t1(10)).await, ["j5", "j4b", "j4a", "j3", "j2", "j1"]);
    assert_eq!(page(t1(2)).await, ["j5", "j4b"]);
    let after = |t: f64, id: &str| ListQuery {
        below: Some((t, id.into())),
        ..t1(2)
    };
    assert_eq!(page(after(4.0, "j4b")).await, ["j4a", "j3"]);
    assert_eq!(page(after(3.0, "j3")).await, ["j2", "j1"]);
    assert_eq!(page(after(1.0, "j1")).await, Vec::<String>::new());
    let window = ListQuery {
        after_ms: Some(2.0),
        before_ms: Some(5.0),
        ..t1(10)
    };
    assert_eq!(page(window.clone()).await, ["j4b", "j4a", "j3"]);
    let window_below = ListQuery {
        below: Some((4.0, "j4a".into())),
        ..window
    };
    assert_eq!(page(window_below).await, ["j3"]);
    let status = |st| ListQuery {
        status: Some(st),
        ..t1(10)
    };
    assert_eq!(page(status(JobStatus::Succeeded)).await, ["j1"]);
    assert_eq!(page(status(JobStatus::Running)).await, Vec::<String>::new());
    assert_eq!(page(status(JobStatus::Queued)).await.len(), 5);
    let other = |owner: Option<&str>| ListQuery {
        owner: owner.map(Into::into),
        limit: 10,
        ..ListQuery::default()
    };
    assert_eq!(page(other(Some("t2"))).await, ["x3"]);
    assert_eq!(
        page(other(None)).await,
        ["n4"],
        "jobs without a tenant are their own list"
    );
    let done = s
        .list(&status(JobStatus::Succeeded))
        .await
        .unwrap()
        .remove(0);
    assert_eq!(
        (done.summary.as_deref(), done.label),
        (Some("{\"length_m\":1}"), Some(("hmsdbo".to_string(), 7)))
    );
}

/// The suite as tests for one store: `$make` is an async expression giving
/// `Option<Arc<dyn JobStore>>` (None = skipped).
#[macro_export]
macro_rules! job_store_conformance {
    ($name:ident, $make:expr) => {
        $crate::job_store_conformance!(@cases $name, $make, [
            inserted_jobs_read_back_queued_with_their_request,
            an_owners_idempotency_key_finds_its_job_and_another_owner_may_reuse_it,
            a_full_queue_refuses_new_jobs_but_still_finds_an_existing_key,
            claims_take_the_oldest_queued_job_and_each_job_once_even_when_concurrent,
            a_claim_passes_over_the_tenants_it_is_told_to_skip_and_keeps_their_order,
            heartbeats_renew_the_lease_record_progress_and_report_cancel_requests,
            an_expired_lease_is_reaped_to_the_queue_and_the_old_attempt_is_fenced_out,
            a_job_that_lost_its_lease_max_attempts_times_fails_and_a_cancelled_one_ends_cancelled,
            cancel_ends_a_queued_job_at_once_and_leaves_finished_ones_alone,
            the_final_write_orders_progress_before_status_in_event_ids,
            release_requeues_with_one_more_attempt,
            eviction_deletes_only_jobs_finished_before_the_cutoff_and_frees_their_keys,
            counts_and_health_reflect_the_store,
            the_list_pages_a_tenants_jobs_newest_first_by_time_then_id_with_summaries_not_results
        ]);
    };
    (@cases $name:ident, $make:expr, [$($case:ident),* $(,)?]) => {
        mod $name {
            use super::*;
            $(
                #[tokio::test(flavor = "multi_thread", worker_threads = 2)]
                async fn $case() {
                    // The guard (a scratch database) outlives the store it served.
                    if let Some((s, _guard)) = $make.await {
                        $crate::api::jobs::store::conformance::$case(s).await;
                    }
                }
            )*
        }
    };
}
