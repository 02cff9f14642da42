//! Durable job records: an embedded SQLite file (rusqlite, bundled library) under the data directory,
//! WAL mode, one connection behind a mutex (one writer), schema versioned by `PRAGMA user_version`.
//! The live jobs stay in the in-memory [`super::MemoryStore`]; this module writes every state change
//! through and reads everything back at start-up ([`super::Jobs::recover`]).

use rusqlite::{params, Connection, OptionalExtension};
use std::path::Path;
use std::sync::Mutex;

/// Migrations, in order; `user_version` is the number applied.
const MIGRATIONS: &[&str] = &["CREATE TABLE jobs (
        id TEXT PRIMARY KEY,
        request TEXT NOT NULL,
        idempotency_key TEXT,
        fingerprint INTEGER,
        status TEXT NOT NULL,
        attempts INTEGER NOT NULL DEFAULT 1,
        submitted_at_ms REAL NOT NULL,
        result TEXT,
        error TEXT,
        progress TEXT
    );
    CREATE UNIQUE INDEX jobs_idempotency ON jobs(idempotency_key) WHERE idempotency_key IS NOT NULL;"];

/// One stored job.
#[derive(Clone, Debug, PartialEq)]
pub struct Row {
    /// Job id.
    pub id: String,
    /// The request as submitted (canonical JSON).
    pub request: String,
    /// Idempotency key and request fingerprint.
    pub key: Option<(String, u64)>,
    /// Last recorded status.
    pub status: String,
    /// Times the job was started (1 + restarts while running).
    pub attempts: u32,
    /// Submission time, ms since the Unix epoch.
    pub submitted_at_ms: f64,
    /// Result JSON, when finished with one.
    pub result: Option<String>,
    /// Failure reason.
    pub error: Option<String>,
    /// Last progress JSON.
    pub progress: Option<String>,
}

/// The SQLite job file.
pub struct Sqlite {
    conn: Mutex<Connection>,
}

fn e(x: rusqlite::Error) -> String {
    x.to_string()
}

impl Sqlite {
    /// Opens (creating if needed) `dir/uavplan.sqlite` and applies pending migrations.
    pub fn open(dir: &Path) -> Result<Self, String> {
        std::fs::create_dir_all(dir)
            .map_err(|x| format!("data directory {}: {x}", dir.display()))?;
        let conn = Connection::open(dir.join("uavplan.sqlite")).map_err(e)?;
        conn.pragma_update(None, "journal_mode", "WAL").map_err(e)?;
        conn.pragma_update(None, "synchronous", "NORMAL")
            .map_err(e)?;
        conn.busy_timeout(std::time::Duration::from_secs(5))
            .map_err(e)?;
        let v: i64 = conn
            .pragma_query_value(None, "user_version", |r| r.get(0))
            .map_err(e)?;
        if v == 0 {
            // Before the first table exists: lets `compact` return freed pages to the file system.
            conn.pragma_update(None, "auto_vacuum", "INCREMENTAL")
                .map_err(e)?;
        }
        for (i, m) in MIGRATIONS.iter().enumerate().skip(v as usize) {
            conn.execute_batch(m).map_err(e)?;
            conn.pragma_update(None, "user_version", (i + 1) as i64)
                .map_err(e)?;
        }
        Ok(Self {
            conn: Mutex::new(conn),
        })
    }

    fn with<R>(&self, f: impl FnOnce(&Connection) -> rusqlite::Result<R>) -> Result<R, String> {
        let c = self
            .conn
            .lock()
            .map_err(|_| "job store lock poisoned".to_string())?;
        f(&c).map_err(e)
    }

    /// Records a new job.
    pub fn insert(&self, r: &Row) -> Result<(), String> {
        self.with(|c| {
            c.execute(
                "INSERT INTO jobs (id, request, idempotency_key, fingerprint, status, attempts, submitted_at_ms) VALUES (?1, ?2, ?3, ?4, ?5, ?6, ?7)",
                params![r.id, r.request, r.key.as_ref().map(|k| k.0.clone()), r.key.as_ref().map(|k| k.1 as i64), r.status, r.attempts, r.submitted_at_ms],
            )
            .map(|_| ())
        })
    }

    /// Records a status change (and attempts).
    pub fn set_status(&self, id: &str, status: &str, attempts: u32) -> Result<(), String> {
        self.with(|c| {
            c.execute(
                "UPDATE jobs SET status = ?2, attempts = ?3 WHERE id = ?1",
                params![id, status, attempts],
            )
            .map(|_| ())
        })
    }

    /// Records the end of a job.
    pub fn finish(
        &self,
        id: &str,
        status: &str,
        result: Option<&str>,
        error: Option<&str>,
        progress: &str,
    ) -> Result<(), String> {
        self.with(|c| {
            c.execute(
                "UPDATE jobs SET status = ?2, result = ?3, error = ?4, progress = ?5 WHERE id = ?1",
                params![id, status, result, error, progress],
            )
            .map(|_| ())
        })
    }

    /// Forgets a job.
    pub fn remove(&self, id: &str) -> Result<(), String> {
        self.with(|c| {
            c.execute("DELETE FROM jobs WHERE id = ?1", params![id])
                .map(|_| ())
        })
    }

    /// Every stored job, oldest first.
    pub fn load(&self) -> Result<Vec<Row>, String> {
        self.with(|c| {
            let mut st = c.prepare("SELECT id, request, idempotency_key, fingerprint, status, attempts, submitted_at_ms, result, error, progress FROM jobs ORDER BY submitted_at_ms, id")?;
            let rows = st.query_map([], |r| {
                let key: Option<String> = r.get(2)?;
                let fp: Option<i64> = r.get(3)?;
                Ok(Row {
                    id: r.get(0)?,
                    request: r.get(1)?,
                    key: key.zip(fp).map(|(k, f)| (k, f as u64)),
                    status: r.get(4)?,
                    attempts: r.get(5)?,
                    submitted_at_ms: r.get(6)?,
                    result: r.get(7)?,
                    error: r.get(8)?,
                    progress: r.get(9)?,
                })
            })?;
            rows.collect()
        })
    }

    /// Returns the pages of deleted rows to the file system and truncates the write-ahead log, so that
    /// eviction keeps the file bounded (called after eviction).
    pub fn compact(&self) -> Result<(), String> {
        self.with(|c| {
            c.execute_batch("PRAGMA incremental_vacuum;")?;
            c.query_row("PRAGMA wal_checkpoint(TRUNCATE)", [], |_| Ok(()))
        })
    }

    /// True when the store answers (for readiness).
    pub fn healthy(&self) -> bool {
        self.with(|c| {
            c.query_row("SELECT 1", [], |r| r.get::<_, i64>(0))
                .optional()
        })
        .is_ok()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn rows_survive_reopening_and_migrations_run_once() {
        let dir = std::env::temp_dir().join(format!("uavplan-sqlite-{}", std::process::id()));
        let _ = std::fs::remove_dir_all(&dir);
        let row = Row {
            id: "a".into(),
            request: "{}".into(),
            key: Some(("k".into(), 42)),
            status: "queued".into(),
            attempts: 1,
            submitted_at_ms: 1.0,
            result: None,
            error: None,
            progress: None,
        };
        {
            let s = Sqlite::open(&dir).unwrap();
            s.insert(&row).unwrap();
            s.set_status("a", "running", 1).unwrap();
            assert!(
                s.insert(&Row {
                    id: "b".into(),
                    ..row.clone()
                })
                .is_err(),
                "an idempotency key is unique"
            );
        }
        let s = Sqlite::open(&dir).unwrap();
        let rows = s.load().unwrap();
        assert_eq!(rows.len(), 1);
        assert_eq!(
            (rows[0].status.as_str(), rows[0].key.clone()),
            ("running", Some(("k".to_string(), 42)))
        );
        s.finish("a", "succeeded", Some("{\"x\":1}"), None, "{}")
            .unwrap();
        assert_eq!(s.load().unwrap()[0].result.as_deref(), Some("{\"x\":1}"));
        s.remove("a").unwrap();
        s.compact().unwrap();
        assert!(s.load().unwrap().is_empty() && s.healthy());
        std::fs::remove_dir_all(&dir).ok();
    }
}
