//! One conformance suite for every [`TerrainStore`] backend (in the spirit of
//! `optim/conformance.rs`): each test runs against memory, SQLite and — with
//! `UAVPLAN_TEST_DATABASE_URL` set, else skipped and said so — PostgreSQL (a fresh database per
//! test).

use super::memory::Memory;
use super::sqlite::Sqlite;
use super::{Inserted, TerrainStore};
use serde_json::json;
use std::sync::OnceLock;

/// A backend under test and how to clean up after it.
type Backend = (&'static str, Box<dyn TerrainStore>, Box<dyn FnOnce()>);

/// The runtime that drives the PostgreSQL backend's client (the tests call it from plain threads,
/// as the service does from its blocking pool).
fn runtime() -> &'static tokio::runtime::Runtime {
    static RT: OnceLock<tokio::runtime::Runtime> = OnceLock::new();
    RT.get_or_init(|| {
        tokio::runtime::Builder::new_multi_thread()
            .worker_threads(2)
            .enable_all()
            .build()
            .expect("a runtime")
    })
}

fn postgres() -> Option<Backend> {
    use crate::api::jobs::store::postgres as pg;
    let Ok(url) = std::env::var("UAVPLAN_TEST_DATABASE_URL") else {
        crate::api::jobs::store::say_postgres_skipped("PostgreSQL terrain store conformance tests");
        return None;
    };
    let rt = runtime();
    let db = rt
        .block_on(pg::create_scratch_database(&url, "uavplan_test"))
        .expect("create a test database");
    let jobs = rt
        .block_on(pg::Postgres::connect(&db, 8))
        .expect("connect and migrate");
    let store = super::postgres::Postgres::new(jobs.pool(), rt.handle().clone());
    let cleanup = move || {
        drop(jobs);
        let _ = rt.block_on(pg::drop_scratch_database(&url, &db));
    };
    Some(("postgres", Box::new(store), Box::new(cleanup)))
}

fn backends() -> Vec<Backend> {
    let dir = std::env::temp_dir().join(format!("uavplan-terrains-{}", uuid::Uuid::new_v4()));
    let sqlite = Sqlite::open(&dir).expect("open sqlite");
    let mut all: Vec<Backend> = vec![
        ("memory", Box::new(Memory::default()), Box::new(|| {})),
        (
            "sqlite",
            Box::new(sqlite),
            Box::new(move || {
                let _ = std::fs::remove_dir_all(dir);
            }),
        ),
    ];
    all.extend(postgres());
    all
}

fn each(test: impl Fn(&str, &dyn TerrainStore)) {
    for (name, store, cleanup) in backends() {
        test(name, store.as_ref());
        drop(store);
        cleanup();
    }
}

/// Inserts with no quota; true when a new record was made.
fn put(s: &dyn TerrainStore, owner: &str, id: &str, meta: serde_json::Value, file: &[u8]) -> bool {
    s.insert(owner, id, &meta, file, 0).expect("insert") == Inserted::Created
}

#[test]
fn a_stored_terrain_reads_back_with_its_file_and_metadata() {
    each(|name, s| {
        assert!(
            put(s, "a", "t1", json!({"id": "t1", "rows": 2}), b"file-1"),
            "{name}"
        );
        assert_eq!(
            s.meta("a", "t1").unwrap(),
            Some(json!({"id": "t1", "rows": 2})),
            "{name}"
        );
        assert_eq!(
            s.file("a", "t1").unwrap().as_deref(),
            Some(&b"file-1"[..]),
            "{name}"
        );
    });
}

#[test]
fn inserting_the_same_id_twice_keeps_the_first_record() {
    each(|name, s| {
        assert!(put(s, "a", "t1", json!({"v": 1}), b"x"));
        assert!(!put(s, "a", "t1", json!({"v": 2}), b"yy"), "{name}");
        assert_eq!(s.meta("a", "t1").unwrap(), Some(json!({"v": 1})), "{name}");
        assert_eq!(s.owner_bytes("a").unwrap(), 1, "{name}");
    });
}

#[test]
fn another_tenant_sees_nothing_of_a_terrain() {
    each(|name, s| {
        put(s, "a", "t1", json!({}), b"abc");
        assert_eq!(s.meta("b", "t1").unwrap(), None, "{name}");
        assert_eq!(s.file("b", "t1").unwrap(), None, "{name}");
        assert!(s.list("b").unwrap().is_empty(), "{name}");
        assert!(!s.delete("b", "t1", 0).unwrap(), "{name}");
        assert_eq!(s.owner_bytes("b").unwrap(), 0, "{name}");
        assert!(s.meta("a", "t1").unwrap().is_some(), "{name}");
    });
}

#[test]
fn the_list_is_in_upload_order_and_bytes_add_up() {
    each(|name, s| {
        for (i, id) in ["z", "m", "a"].iter().enumerate() {
            put(s, "a", id, json!({"id": id}), &vec![0u8; i + 1]);
        }
        let ids: Vec<_> = s
            .list("a")
            .unwrap()
            .iter()
            .map(|v| v["id"].clone())
            .collect();
        assert_eq!(ids, vec![json!("z"), json!("m"), json!("a")], "{name}");
        assert_eq!(s.owner_bytes("a").unwrap(), 6, "{name}");
    });
}

#[test]
fn a_deleted_terrain_is_gone_and_frees_its_bytes() {
    each(|name, s| {
        put(s, "a", "t1", json!({}), b"abcd");
        assert!(s.delete("a", "t1", 60_000).unwrap(), "{name}");
        assert!(!s.delete("a", "t1", 60_000).unwrap(), "{name}");
        assert_eq!(s.meta("a", "t1").unwrap(), None, "{name}");
        assert!(s.list("a").unwrap().is_empty(), "{name}");
        assert_eq!(s.owner_bytes("a").unwrap(), 0, "{name}");
    });
}

#[test]
fn a_deleted_terrain_stays_readable_for_accepted_jobs_until_it_is_purged() {
    each(|name, s| {
        put(s, "a", "t1", json!({"k": 1}), b"abcd");
        s.delete("a", "t1", 60_000).unwrap();
        assert_eq!(
            s.file_any("t1").unwrap(),
            Some((json!({"k": 1}), b"abcd".to_vec())),
            "{name}"
        );
        std::thread::sleep(std::time::Duration::from_millis(5));
        // Another deletion with a shorter keep purges it.
        put(s, "a", "t2", json!({}), b"x");
        s.delete("a", "t2", 1).unwrap();
        assert_eq!(s.file_any("t1").unwrap(), None, "{name}");
    });
}

#[test]
fn a_terrain_uploaded_again_after_deletion_is_live_again() {
    each(|name, s| {
        put(s, "a", "t1", json!({}), b"abcd");
        s.delete("a", "t1", 60_000).unwrap();
        assert!(put(s, "a", "t1", json!({"v": 2}), b"abcd"), "{name}");
        assert_eq!(s.meta("a", "t1").unwrap(), Some(json!({"v": 2})), "{name}");
        assert_eq!(s.owner_bytes("a").unwrap(), 4, "{name}");
    });
}

#[test]
fn an_upload_past_the_quota_is_refused_and_writes_nothing() {
    each(|name, s| {
        let ins = |o: &str, id: &str, f: &[u8], q: u64| s.insert(o, id, &json!({}), f, q).unwrap();
        assert_eq!(ins("a", "t1", b"abcd", 6), Inserted::Created, "{name}");
        assert_eq!(
            ins("a", "t2", b"xyz", 6),
            Inserted::OverQuota { used: 4 },
            "{name}"
        );
        assert_eq!(s.meta("a", "t2").unwrap(), None, "{name}");
        assert_eq!(s.owner_bytes("a").unwrap(), 4, "{name}");
        assert_eq!(
            ins("a", "t1", b"abcd", 1),
            Inserted::Exists,
            "{name}: a repeat is no new byte"
        );
        assert_eq!(
            ins("b", "t2", b"xyz", 6),
            Inserted::Created,
            "{name}: the quota is per tenant"
        );
        assert_eq!(
            ins("a", "t3", b"xy", 6),
            Inserted::Created,
            "{name}: exactly up to it"
        );
        s.delete("a", "t1", 60_000).unwrap();
        assert_eq!(
            ins("a", "t2", b"xyz", 6),
            Inserted::Created,
            "{name}: a deletion frees room"
        );
    });
}

#[test]
fn concurrent_uploads_of_one_tenant_never_pass_the_quota_together() {
    each(|name, s| {
        let made = std::sync::atomic::AtomicUsize::new(0);
        std::thread::scope(|sc| {
            for i in 0..8 {
                let made = &made;
                sc.spawn(move || {
                    let id = format!("t{i}");
                    if s.insert("a", &id, &json!({}), &[0u8; 10], 35).unwrap() == Inserted::Created
                    {
                        made.fetch_add(1, std::sync::atomic::Ordering::SeqCst);
                    }
                });
            }
        });
        assert_eq!(made.into_inner(), 3, "{name}");
        assert_eq!(s.owner_bytes("a").unwrap(), 30, "{name}");
    });
}

#[test]
fn an_sqlite_store_keeps_terrains_across_a_reopen() {
    let dir = std::env::temp_dir().join(format!("uavplan-terrains-{}", uuid::Uuid::new_v4()));
    put(
        &Sqlite::open(&dir).unwrap(),
        "",
        "t1",
        json!({"k": 1}),
        b"f",
    );
    let again = Sqlite::open(&dir).unwrap();
    assert_eq!(again.meta("", "t1").unwrap(), Some(json!({"k": 1})));
    let _ = std::fs::remove_dir_all(dir);
}
