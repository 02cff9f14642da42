//! Durable job records: an embedded SQLite file (rusqlite, bundled library) under the data directory,
//! WAL mode, one connection behind a mutex (one writer), schema versioned by `PRAGMA user_version`.
//! The live jobs stay in the in-memory [`super::MemoryStore`]; this module writes every state change
//! through and reads everything back at start-up ([`super::Jobs::recover`]).

use rusqlite::{params, Connection};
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
    CREATE UNIQUE INDEX jobs_idempotency ON jobs(idempotency_key) WHERE idempotency_key IS NOT NULL;",
    // 2: jobs belong to a tenant (API keys); idempotency keys are unique per tenant; a table for the
    // readiness write probe.
    "ALTER TABLE jobs ADD COLUMN owner TEXT;
    DROP INDEX jobs_idempotency;
    CREATE UNIQUE INDEX jobs_idempotency_by_owner ON jobs(coalesce(owner, ''), idempotency_key)
        WHERE idempotency_key IS NOT NULL;
    CREATE TABLE health (k INTEGER PRIMARY KEY, pad BLOB);"];

/// How long a write waits for a lock held by another process (a backup, the sqlite3 shell) before it
/// fails with 503. Short, because the write runs on a request's thread; this service is the only
/// writer, so in normal operation there is no wait at all.
const BUSY_TIMEOUT_MS: u64 = 500;

/// Bytes the readiness probe writes (and deletes again) when a write has failed.
const PROBE_BYTES: i64 = 64 * 1024;

/// One stored job.
#[derive(Clone, Debug, PartialEq)]
pub struct Row {
    /// Job id.
    pub id: String,
    /// Tenant that owns the job (None with auth off).
    pub owner: Option<String>,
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
    dir: std::path::PathBuf,
}

fn e(x: rusqlite::Error) -> String {
    x.to_string()
}

impl Sqlite {
    /// Opens (creating if needed) `dir/uavplan.sqlite` and applies pending migrations, each in one
    /// transaction with its version. `max_mb` > 0 caps the file (writes beyond fail as on a full disk).
    pub fn open(dir: &Path, max_mb: u64) -> Result<Self, String> {
        std::fs::create_dir_all(dir)
            .map_err(|x| format!("data directory {}: {x}", dir.display()))?;
        let conn = Connection::open(dir.join("uavplan.sqlite")).map_err(e)?;
        // Before anything writes the header (journal_mode = WAL does): on a new file this is what
        // lets `compact` return freed pages to the file system.
        conn.pragma_update(None, "auto_vacuum", "INCREMENTAL")
            .map_err(e)?;
        conn.busy_timeout(std::time::Duration::from_millis(BUSY_TIMEOUT_MS))
            .map_err(e)?;
        let mode: i64 = conn
            .pragma_query_value(None, "auto_vacuum", |r| r.get(0))
            .map_err(e)?;
        if mode != 2 {
            // A file made without it (by a build before this was fixed): one VACUUM converts it.
            conn.execute_batch("VACUUM")
                .map_err(|x| format!("converting the job file to incremental auto-vacuum: {x}"))?;
        }
        conn.pragma_update(None, "journal_mode", "WAL").map_err(e)?;
        conn.pragma_update(None, "synchronous", "NORMAL")
            .map_err(e)?;
        let v: i64 = conn
            .pragma_query_value(None, "user_version", |r| r.get(0))
            .map_err(e)?;
        if v as usize > MIGRATIONS.len() {
            return Err(format!(
                "the job file has schema version {v}, newer than this build knows ({}); use a newer uavplan",
                MIGRATIONS.len()
            ));
        }
        for (i, m) in MIGRATIONS.iter().enumerate().skip(v as usize) {
            conn.execute_batch(&format!(
                "BEGIN IMMEDIATE; {m}; PRAGMA user_version = {}; COMMIT;",
                i + 1
            ))
            .map_err(|x| format!("migration {}: {x}", i + 1))?;
        }
        if max_mb > 0 {
            let page: i64 = conn
                .pragma_query_value(None, "page_size", |r| r.get(0))
                .map_err(e)?;
            let pages = (max_mb as i64).saturating_mul(1 << 20) / page.max(512);
            conn.pragma_update(None, "max_page_count", pages)
                .map_err(e)?;
        }
        Ok(Self {
            conn: Mutex::new(conn),
            dir: dir.to_path_buf(),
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
                "INSERT INTO jobs (id, request, idempotency_key, fingerprint, status, attempts, submitted_at_ms, owner) VALUES (?1, ?2, ?3, ?4, ?5, ?6, ?7, ?8)",
                params![r.id, r.request, r.key.as_ref().map(|k| k.0.clone()), r.key.as_ref().map(|k| k.1 as i64), r.status, r.attempts, r.submitted_at_ms, r.owner],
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
            let mut st = c.prepare("SELECT id, request, idempotency_key, fingerprint, status, attempts, submitted_at_ms, result, error, progress, owner FROM jobs ORDER BY submitted_at_ms, id")?;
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
                    owner: r.get(10)?,
                })
            })?;
            rows.collect()
        })
    }

    /// Returns the pages of deleted rows to the file system and truncates the write-ahead log, so that
    /// eviction keeps the file bounded (called after eviction).
    pub fn compact(&self) -> Result<(), String> {
        self.with(|c| {
            // Frees one page per step: run it to the end (`execute_batch` would stop after one).
            let mut st = c.prepare("PRAGMA incremental_vacuum")?;
            let mut rows = st.query([])?;
            while rows.next()?.is_some() {}
            drop(rows);
            drop(st);
            c.query_row("PRAGMA wal_checkpoint(TRUNCATE)", [], |_| Ok(()))
        })
    }

    /// True when the store takes a write of `bytes` again (readiness after a failed write): writes
    /// and deletes a row of at least 64 KiB, which fails on a full disk, a full `store_max_mb` quota
    /// or a lock held elsewhere.
    pub fn healthy(&self, bytes: usize) -> bool {
        let n = PROBE_BYTES.max(bytes as i64);
        self.with(|c| {
            c.execute(
                "INSERT OR REPLACE INTO health (k, pad) VALUES (1, zeroblob(?1))",
                params![n],
            )?;
            c.execute("DELETE FROM health", []).map(|_| ())
        })
        .is_ok()
    }

    /// Size of the job file and its write-ahead log, in bytes.
    pub fn file_bytes(&self) -> u64 {
        ["uavplan.sqlite", "uavplan.sqlite-wal"]
            .iter()
            .filter_map(|f| std::fs::metadata(self.dir.join(f)).ok())
            .map(|m| m.len())
            .sum()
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
            owner: Some("farm-a".into()),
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
            let s = Sqlite::open(&dir, 0).unwrap();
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
        let s = Sqlite::open(&dir, 0).unwrap();
        let rows = s.load().unwrap();
        assert_eq!(rows.len(), 1);
        assert_eq!(
            (rows[0].status.as_str(), rows[0].key.clone()),
            ("running", Some(("k".to_string(), 42)))
        );
        s.finish("a", "succeeded", Some("{\"x\":1}"), None, "{}")
            .unwrap();
        assert_eq!(s.load().unwrap()[0].result.as_deref(), Some("{\"x\":1}"));
        assert_eq!(rows[0].owner.as_deref(), Some("farm-a"));
        s.insert(&Row {
            id: "c".into(),
            owner: Some("farm-b".into()),
            ..row.clone()
        })
        .expect("another tenant may use the same idempotency key");
        s.remove("c").unwrap();
        s.remove("a").unwrap();
        s.compact().unwrap();
        assert!(s.load().unwrap().is_empty() && s.healthy(0));
        std::fs::remove_dir_all(&dir).ok();
    }

    #[test]
    fn a_version_1_file_is_migrated_and_its_jobs_have_no_owner() {
        let dir = std::env::temp_dir().join(format!("uavplan-sqlite-v1-{}", std::process::id()));
        let _ = std::fs::remove_dir_all(&dir);
        std::fs::create_dir_all(&dir).unwrap();
        {
            let c = Connection::open(dir.join("uavplan.sqlite")).unwrap();
            c.pragma_update(None, "journal_mode", "WAL").unwrap(); // and no auto_vacuum, as v1 files were
            c.execute_batch(MIGRATIONS[0]).unwrap();
            c.pragma_update(None, "user_version", 1).unwrap();
            c.execute("INSERT INTO jobs (id, request, idempotency_key, fingerprint, status, submitted_at_ms) VALUES ('old', '{}', 'k', 7, 'succeeded', 1.0)", []).unwrap();
        }
        let s = Sqlite::open(&dir, 0).unwrap();
        let rows = s.load().unwrap();
        assert_eq!((rows[0].id.as_str(), rows[0].owner.clone()), ("old", None));
        let mode: i64 = s
            .with(|c| c.pragma_query_value(None, "auto_vacuum", |r| r.get(0)))
            .unwrap();
        assert_eq!(mode, 2, "converted to incremental auto-vacuum");
        assert!(s.healthy(1 << 20));
        drop(s);
        let c = Connection::open(dir.join("uavplan.sqlite")).unwrap();
        c.pragma_update(None, "user_version", 99).unwrap();
        let err = Sqlite::open(&dir, 0).err().unwrap();
        assert!(err.contains("schema version 99"), "{err}");
        std::fs::remove_dir_all(&dir).ok();
    }

    #[test]
    fn compacting_after_deleting_every_job_returns_the_space_to_the_file_system() {
        let dir = std::env::temp_dir().join(format!("uavplan-sqlite-vac-{}", std::process::id()));
        let _ = std::fs::remove_dir_all(&dir);
        let s = Sqlite::open(&dir, 0).unwrap();
        s.compact().unwrap();
        let empty = s.file_bytes();
        let big = "x".repeat(100_000);
        for i in 0..100 {
            let row = Row {
                id: format!("j{i}"),
                owner: None,
                request: big.clone(),
                key: None,
                status: "succeeded".into(),
                attempts: 1,
                submitted_at_ms: 1.0,
                result: Some(big.clone()),
                error: None,
                progress: None,
            };
            s.insert(&row).unwrap();
        }
        s.compact().unwrap();
        let full = s.file_bytes();
        for i in 0..100 {
            s.remove(&format!("j{i}")).unwrap();
        }
        s.compact().unwrap();
        let after = s.file_bytes();
        assert!(full > 10_000_000, "{full}");
        assert!(
            after < empty + 200_000,
            "file {after} B after deleting everything (empty {empty} B, full {full} B)"
        );
        std::fs::remove_dir_all(&dir).ok();
    }
}
