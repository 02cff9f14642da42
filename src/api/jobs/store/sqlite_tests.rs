//! SQLite-only behaviour: migrations of old files, recovery at start-up, compaction, the room a
//! capped file keeps for the jobs it accepted.

use super::*;

fn dir(tag: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!(
        "uavplan-sqlite-{tag}-{}",
        uuid::Uuid::new_v4().simple()
    ));
    let _ = std::fs::remove_dir_all(&d);
    d
}

#[tokio::test]
async fn a_version_1_file_is_migrated_its_jobs_have_no_owner_and_a_newer_file_is_refused() {
    let d = dir("v1");
    std::fs::create_dir_all(&d).unwrap();
    {
        let c = Connection::open(d.join("uavplan.sqlite")).unwrap();
        c.pragma_update(None, "journal_mode", "WAL").unwrap(); // and no auto_vacuum, as v1 files were
        c.execute_batch(MIGRATIONS[0]).unwrap();
        c.pragma_update(None, "user_version", 1).unwrap();
        c.execute("INSERT INTO jobs (id, request, idempotency_key, fingerprint, status, submitted_at_ms, progress) VALUES ('old', '{}', 'k', 7, 'succeeded', 1.0, NULL)", []).unwrap();
    }
    let s = Sqlite::open(&d, 0).unwrap();
    let r = s.get("old").await.unwrap().unwrap();
    assert_eq!(
        (r.owner, r.status, r.key),
        (None, JobStatus::Succeeded, Some(("k".into(), 7)))
    );
    assert!(
        r.finished_at_ms.is_some(),
        "finished rows get a finish time (for eviction)"
    );
    let mode: i64 = s
        .with(|c| c.pragma_query_value(None, "auto_vacuum", |r| r.get(0)))
        .unwrap();
    assert_eq!(mode, 2, "converted to incremental auto-vacuum");
    assert!(s.healthy(1 << 20).await);
    drop(s);
    let c = Connection::open(d.join("uavplan.sqlite")).unwrap();
    c.pragma_update(None, "user_version", 99).unwrap();
    let err = Sqlite::open(&d, 0).err().unwrap();
    assert!(err.contains("schema version 99"), "{err}");
    std::fs::remove_dir_all(&d).ok();
}

#[tokio::test]
async fn jobs_running_when_the_process_stopped_are_requeued_with_one_more_attempt_on_reopening() {
    let d = dir("recover");
    {
        let s = Sqlite::open(&d, 0).unwrap();
        let j = NewJob {
            id: "a".into(),
            owner: None,
            request: "{}".into(),
            key: None,
            progress: Progress::default(),
            submitted_at_ms: 1.0,
            label: ("hmsdbo".into(), 7),
        };
        s.insert(&j, 10).await.unwrap();
        s.claim("gone", Duration::from_secs(60))
            .await
            .unwrap()
            .unwrap();
    }
    let s = Sqlite::open(&d, 0).unwrap();
    assert_eq!(s.recover().await.unwrap(), 1);
    let r = s.get("a").await.unwrap().unwrap();
    assert_eq!((r.status, r.attempts), (JobStatus::Queued, 2));
    std::fs::remove_dir_all(&d).ok();
}

#[tokio::test]
async fn compacting_after_evicting_every_job_returns_the_space_to_the_file_system() {
    let d = dir("vac");
    let s = Sqlite::open(&d, 0).unwrap();
    s.compact().await.unwrap();
    let empty = s.file_bytes().unwrap();
    let big = "x".repeat(100_000);
    for i in 0..100 {
        let j = NewJob {
            id: format!("j{i}"),
            owner: None,
            request: big.clone(),
            key: None,
            progress: Progress::default(),
            submitted_at_ms: 1.0,
            label: ("hmsdbo".into(), 7),
        };
        s.insert(&j, 1000).await.unwrap();
        s.cancel(&j.id).await.unwrap();
    }
    s.compact().await.unwrap();
    let full = s.file_bytes().unwrap();
    assert_eq!(s.evict(now_ms() + 1000.0).await.unwrap(), 100);
    s.compact().await.unwrap();
    let after = s.file_bytes().unwrap();
    assert!(full > 10_000_000, "{full}");
    assert!(
        after < empty + 200_000,
        "file {after} B after deleting everything (empty {empty} B, full {full} B)"
    );
    std::fs::remove_dir_all(&d).ok();
}

#[tokio::test]
async fn a_capped_store_refuses_submits_before_the_jobs_it_accepted_could_no_longer_finish() {
    let d = dir("cap");
    let s = Sqlite::open(&d, 2).unwrap();
    let big = format!("{{\"pad\": \"{}\"}}", "x".repeat(250_000));
    let job = |i: usize| NewJob {
        id: format!("j{i}"),
        owner: None,
        request: big.clone(),
        key: None,
        progress: Progress {
            of: 5,
            ..Progress::default()
        },
        submitted_at_ms: i as f64,
        label: ("hmsdbo".into(), 7),
    };
    // Nothing runs: every accepted job stays queued until the store refuses one.
    let mut accepted = 0;
    let refusal = loop {
        match s.insert(&job(accepted), 100).await {
            Ok(Inserted::New(_)) => accepted += 1,
            Ok(other) => panic!("{other:?}"),
            Err(e) => break e,
        }
        assert!(accepted < 20, "a 2 MiB store takes 20 rows of 250 kB");
    };
    assert!(refusal.0.contains("full"), "{refusal}");
    assert!(accepted >= 3, "{accepted}: {refusal}");
    assert!(!s.healthy(big.len()).await, "readiness fails with it");
    // Every accepted job can still be claimed, report progress and finish with a result.
    let result = "r".repeat(30_000);
    for _ in 0..accepted {
        let (rec, _) = s
            .claim("w", Duration::from_secs(60))
            .await
            .unwrap()
            .expect("a queued job");
        let l = Lease {
            id: rec.id.clone(),
            attempt: rec.attempts,
            owner: "w".into(),
        };
        let p = Progress {
            iteration: 3,
            of: 5,
            best_cost: Some(123.456789),
            ..Progress::default()
        };
        assert_eq!(
            s.heartbeat(&l, Duration::from_secs(60), Some(&p))
                .await
                .unwrap(),
            Beat::Held { cancel: false }
        );
        let end = Finish {
            status: JobStatus::Succeeded,
            result: Some(result.clone()),
            error: None,
            progress: Progress { iteration: 5, ..p },
            summary: None,
        };
        assert!(s.finish(&l, &end).await.unwrap().is_some(), "{}", rec.id);
    }
    // Evicting the finished jobs gives the room back.
    assert_eq!(s.evict(now_ms() + 1000.0).await.unwrap(), accepted);
    s.compact().await.unwrap();
    assert!(s.healthy(big.len()).await);
    assert!(matches!(
        s.insert(&job(99), 100).await,
        Ok(Inserted::New(_))
    ));
    std::fs::remove_dir_all(&d).ok();
}

#[test]
fn the_job_list_searches_the_tenants_index_in_order_with_and_without_a_status() {
    let s = Sqlite::memory();
    let c = s.conn.lock().unwrap();
    for with_status in [false, true] {
        let sql = format!("EXPLAIN QUERY PLAN {}", list_sql(with_status));
        let mut st = c.prepare(&sql).unwrap();
        let plan: Vec<String> = st
            .query_map(
                rusqlite::params!["t", 1.0, "x", 0.0, with_status.then_some("queued"), 20],
                |r| r.get::<_, String>(3),
            )
            .unwrap()
            .map(Result::unwrap)
            .collect();
        assert!(
            plan.iter()
                .any(|l| l.contains("USING INDEX jobs_by_owner ("))
                && !plan
                    .iter()
                    .any(|l| l.starts_with("SCAN") || l.contains("TEMP B-TREE")),
            "{plan:?}"
        );
    }
}
