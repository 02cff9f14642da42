//! A scratch PostgreSQL database for one test, dropped (`DROP DATABASE … WITH (FORCE)`) when the
//! guard goes out of scope, also when the test panics. Shared by the `api` test binary and
//! `tests/pg_restart.rs`.

#![allow(dead_code)] // each test binary uses its own part of it

use uavplan::api::jobs::store::{postgres, say_postgres_skipped};

/// A fresh database on the test server; derefs to its URL. Declare it before the servers that use
/// it, so that they are stopped first (FORCE ends any connection still open).
pub struct ScratchDb {
    url: String,
    server: String,
}

impl ScratchDb {
    /// Creates a database `uavplan_test_…` on the server of `server` (a PostgreSQL URL).
    pub async fn create(server: &str) -> ScratchDb {
        let url = postgres::create_scratch_database(server, "uavplan_test")
            .await
            .expect("create a test database");
        ScratchDb {
            url,
            server: server.to_string(),
        }
    }
}

/// A scratch database on `UAVPLAN_TEST_DATABASE_URL`, or None (skipped, and said so for `what`).
pub async fn scratch_db(what: &str) -> Option<ScratchDb> {
    let Ok(server) = std::env::var("UAVPLAN_TEST_DATABASE_URL") else {
        say_postgres_skipped(what);
        return None;
    };
    Some(ScratchDb::create(&server).await)
}

impl std::ops::Deref for ScratchDb {
    type Target = str;
    fn deref(&self) -> &str {
        &self.url
    }
}

impl std::fmt::Display for ScratchDb {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(&self.url)
    }
}

/// Drops the database on a thread of its own with its own runtime: `drop` may run inside the
/// test's runtime (which cannot be blocked on) or while it unwinds.
impl Drop for ScratchDb {
    fn drop(&mut self) {
        let (server, url) = (self.server.clone(), self.url.clone());
        let dropped = std::thread::spawn(move || {
            tokio::runtime::Builder::new_current_thread()
                .enable_all()
                .build()
                .expect("a runtime")
                .block_on(postgres::drop_scratch_database(&server, &url))
        })
        .join();
        if !matches!(dropped, Ok(Ok(()))) {
            eprintln!("could not drop the test database {}: {dropped:?}", self.url);
        }
    }
}
