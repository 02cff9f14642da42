//! A scratch PostgreSQL database for one test (the library's `ScratchDb`: dropped with
//! `DROP DATABASE … WITH (FORCE)` when the guard goes out of scope, also when the test panics).
//! Shared by the `api` test binary and `tests/pg_restart.rs`.

#![allow(dead_code)] // each test binary uses its own part of it

pub use uavplan::api::jobs::store::postgres::ScratchDb;
use uavplan::api::jobs::store::say_postgres_skipped;

/// A scratch database on `UAVPLAN_TEST_DATABASE_URL`, or None (skipped, and said so for `what`).
pub async fn scratch_db(what: &str) -> Option<ScratchDb> {
    let Ok(server) = std::env::var("UAVPLAN_TEST_DATABASE_URL") else {
        say_postgres_skipped(what);
        return None;
    };
    Some(
        ScratchDb::create(&server, "uavplan_test")
            .await
            .expect("create a test database"),
    )
}
