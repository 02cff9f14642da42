//! One conformance suite for every [`TerrainStore`] backend (in the spirit of
//! `optim/conformance.rs`): each test runs against memory and SQLite.

use super::memory::Memory;
use super::sqlite::Sqlite;
use super::TerrainStore;
use serde_json::json;

fn backends() -> Vec<(
    &'static str,
    Box<dyn TerrainStore>,
    Option<std::path::PathBuf>,
)> {
    let dir = std::env::temp_dir().join(format!("uavplan-terrains-{}", uuid::Uuid::new_v4()));
    let sqlite = Sqlite::open(&dir).expect("open sqlite");
    vec![
        ("memory", Box::new(Memory::default()), None),
        ("sqlite", Box::new(sqlite), Some(dir)),
    ]
}

fn each(test: impl Fn(&str, &dyn TerrainStore)) {
    for (name, store, dir) in backends() {
        test(name, store.as_ref());
        if let Some(d) = dir {
            let _ = std::fs::remove_dir_all(d);
        }
    }
}

#[test]
fn a_stored_terrain_reads_back_with_its_file_and_metadata() {
    each(|name, s| {
        assert!(
            s.insert("a", "t1", &json!({"id": "t1", "rows": 2}), b"file-1")
                .unwrap(),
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
        assert!(s.insert("a", "t1", &json!({"v": 1}), b"x").unwrap());
        assert!(
            !s.insert("a", "t1", &json!({"v": 2}), b"yy").unwrap(),
            "{name}"
        );
        assert_eq!(s.meta("a", "t1").unwrap(), Some(json!({"v": 1})), "{name}");
        assert_eq!(s.owner_bytes("a").unwrap(), 1, "{name}");
    });
}

#[test]
fn another_tenant_sees_nothing_of_a_terrain() {
    each(|name, s| {
        s.insert("a", "t1", &json!({}), b"abc").unwrap();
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
            s.insert("a", id, &json!({"id": id}), &vec![0u8; i + 1])
                .unwrap();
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
        s.insert("a", "t1", &json!({}), b"abcd").unwrap();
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
        s.insert("a", "t1", &json!({"k": 1}), b"abcd").unwrap();
        s.delete("a", "t1", 60_000).unwrap();
        assert_eq!(
            s.file_any("t1").unwrap(),
            Some((json!({"k": 1}), b"abcd".to_vec())),
            "{name}"
        );
        std::thread::sleep(std::time::Duration::from_millis(5));
        // Another deletion with a shorter keep purges it.
        s.insert("a", "t2", &json!({}), b"x").unwrap();
        s.delete("a", "t2", 1).unwrap();
        assert_eq!(s.file_any("t1").unwrap(), None, "{name}");
    });
}

#[test]
fn a_terrain_uploaded_again_after_deletion_is_live_again() {
    each(|name, s| {
        s.insert("a", "t1", &json!({}), b"abcd").unwrap();
        s.delete("a", "t1", 60_000).unwrap();
        assert!(
            s.insert("a", "t1", &json!({"v": 2}), b"abcd").unwrap(),
            "{name}"
        );
        assert_eq!(s.meta("a", "t1").unwrap(), Some(json!({"v": 2})), "{name}");
        assert_eq!(s.owner_bytes("a").unwrap(), 4, "{name}");
    });
}

#[test]
fn an_sqlite_store_keeps_terrains_across_a_reopen() {
    let dir = std::env::temp_dir().join(format!("uavplan-terrains-{}", uuid::Uuid::new_v4()));
    Sqlite::open(&dir)
        .unwrap()
        .insert("", "t1", &json!({"k": 1}), b"f")
        .unwrap();
    let again = Sqlite::open(&dir).unwrap();
    assert_eq!(again.meta("", "t1").unwrap(), Some(json!({"k": 1})));
    let _ = std::fs::remove_dir_all(dir);
}
