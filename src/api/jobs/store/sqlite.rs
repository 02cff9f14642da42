//! The embedded job store: a SQLite file under the data directory (rusqlite, bundled library), WAL
//! mode, one connection behind a mutex (one writer), schema versioned by `PRAGMA user_version`; or
//! the same schema in memory (`store = "memory"`). Only this process uses the file, so at start-up
//! every job that was running is re-queued at once ([`JobStore::recover`]); leases and the reaper
//! still work as with PostgreSQL (they matter when a worker task dies without finishing).

use super::{
    list_bounds, now_ms, progress_from, progress_json, status_index, Beat, Counts, Finish,
    Inserted, JobStore, Lease, ListQuery, NewJob, Record, StoreError, StoreResult, LOST_TOO_OFTEN,
};
use crate::api::jobs::{JobStatus, Progress};
use rusqlite::{params, Connection, OptionalExtension, Row};
use std::path::{Path, PathBuf};
use std::sync::Mutex;
use std::time::Duration;

/// Migrations, in order; `user_version` is the number applied.
const MIGRATIONS: &[&str] = &[
    "CREATE TABLE jobs (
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
    CREATE TABLE health (k INTEGER PRIMARY KEY, pad BLOB);",
    // 3: the store is the source of truth: change sequence numbers (SSE ids), leases, cancel
    // requests, times; the queue reads an index.
    "ALTER TABLE jobs ADD COLUMN seq INTEGER NOT NULL DEFAULT 1;
    ALTER TABLE jobs ADD COLUMN status_seq INTEGER NOT NULL DEFAULT 1;
    ALTER TABLE jobs ADD COLUMN progress_seq INTEGER NOT NULL DEFAULT 1;
    ALTER TABLE jobs ADD COLUMN cancel_requested INTEGER NOT NULL DEFAULT 0;
    ALTER TABLE jobs ADD COLUMN started_at_ms REAL;
    ALTER TABLE jobs ADD COLUMN finished_at_ms REAL;
    ALTER TABLE jobs ADD COLUMN lease_owner TEXT;
    ALTER TABLE jobs ADD COLUMN lease_expires_at_ms REAL;
    UPDATE jobs SET finished_at_ms = (julianday('now') - 2440587.5) * 86400000.0
        WHERE status IN ('succeeded', 'failed', 'cancelled');
    CREATE INDEX jobs_queue ON jobs(submitted_at_ms, id) WHERE status = 'queued';
    CREATE INDEX jobs_finished ON jobs(finished_at_ms) WHERE finished_at_ms IS NOT NULL;",
    // 4: the job list: each tenant's jobs newest first through an index, with the algorithm, seed
    // and result summary it shows (older rows have none: their request and result tell).
    "ALTER TABLE jobs ADD COLUMN algorithm TEXT;
    ALTER TABLE jobs ADD COLUMN seed INTEGER;
    ALTER TABLE jobs ADD COLUMN summary TEXT;
    CREATE INDEX jobs_by_owner ON jobs(coalesce(owner, ''), submitted_at_ms, id);",
];

/// How long a write waits for a lock held by another process (a backup, the sqlite3 shell) before it
/// fails with 503. Short, because the write runs on a request's thread; this service is the only
/// writer, so in normal operation there is no wait at all.
const BUSY_TIMEOUT_MS: u64 = 500;

/// Bytes the readiness probe writes (and deletes again) when a write has failed.
const PROBE_BYTES: i64 = 64 * 1024;

/// With a `store_max_mb` cap, room a queued or running job may still need for its result (waypoints,
/// stages, verification: 10–40 KB measured) …
const RESULT_ROOM: i64 = 64 * 1024;
/// … and for its convergence curve, one number an iteration (≈ 23 B measured).
const RESULT_ROOM_PER_ITERATION: i64 = 32;
/// The iteration budget the readiness probe assumes for the submit it stands for (the default).
const PROBE_ITERATIONS: u64 = 200;

/// Columns of a [`Record`], in [`record`]'s order.
const COLS: &str = "id, owner, idempotency_key, fingerprint, status, attempts, seq, status_seq, progress_seq, progress, result, error, cancel_requested, submitted_at_ms, started_at_ms, finished_at_ms, algorithm, seed, summary";

/// The fence of every worker write: `?1` id, `?2` attempt, `?3` lease owner.
const FENCE: &str = "id = ?1 AND attempts = ?2 AND lease_owner = ?3 AND status = 'running'";

/// The job list's query: `?1` owner, `?2`/`?3` the upper (time, id) pair, `?4` the lower time,
/// `?5` the status (compared only when `with_status`), `?6` the limit.
fn list_sql(with_status: bool) -> String {
    format!(
        "SELECT {} FROM jobs WHERE coalesce(owner, '') = coalesce(?1, '') {}
           AND (submitted_at_ms, id) < (?2, ?3) AND submitted_at_ms > ?4
         ORDER BY submitted_at_ms DESC, id DESC LIMIT ?6",
        COLS.replace(", result,", ", NULL,"),
        if with_status {
            "AND status = ?5"
        } else {
            "AND ?5 IS NULL"
        }
    )
}

/// The SQLite job store.
pub struct Sqlite {
    conn: Mutex<Connection>,
    /// The data directory (None in memory).
    dir: Option<PathBuf>,
    /// `max_page_count` when `store_max_mb` caps the file.
    max_pages: Option<i64>,
}

fn e(x: rusqlite::Error) -> StoreError {
    StoreError(x.to_string())
}

fn record(r: &Row<'_>) -> rusqlite::Result<Record> {
    let key: Option<String> = r.get(2)?;
    let fp: Option<i64> = r.get(3)?;
    let status: String = r.get(4)?;
    let progress: Option<String> = r.get(9)?;
    Ok(Record {
        id: r.get(0)?,
        owner: r.get(1)?,
        key: key.zip(fp).map(|(k, f)| (k, f as u64)),
        status: JobStatus::parse(&status).ok_or_else(|| {
            rusqlite::Error::FromSqlConversionFailure(
                4,
                rusqlite::types::Type::Text,
                format!("unknown status {status:?}").into(),
            )
        })?,
        attempts: r.get(5)?,
        seq: r.get::<_, i64>(6)? as u64,
        status_seq: r.get::<_, i64>(7)? as u64,
        progress_seq: r.get::<_, i64>(8)? as u64,
        progress: progress_from(progress.as_deref()),
        result: r.get(10)?,
        error: r.get(11)?,
        cancel_requested: r.get(12)?,
        submitted_at_ms: r.get(13)?,
        started_at_ms: r.get(14)?,
        finished_at_ms: r.get(15)?,
        label: (r.get::<_, Option<String>>(16)?)
            .zip(r.get::<_, Option<i64>>(17)?)
            .map(|(a, s)| (a, s as u64)),
        summary: r.get(18)?,
    })
}

fn migrate(conn: &Connection) -> Result<(), String> {
    let v: i64 = conn
        .pragma_query_value(None, "user_version", |r| r.get(0))
        .map_err(|x| x.to_string())?;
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
    Ok(())
}

impl Sqlite {
    /// Opens (creating if needed) `dir/uavplan.sqlite` and applies pending migrations, each in one
    /// transaction with its version. `max_mb` > 0 caps the file (writes beyond fail as on a full disk).
    pub fn open(dir: &Path, max_mb: u64) -> Result<Self, String> {
        std::fs::create_dir_all(dir)
            .map_err(|x| format!("data directory {}: {x}", dir.display()))?;
        let conn = Connection::open(dir.join("uavplan.sqlite")).map_err(|x| x.to_string())?;
        let s = |x: rusqlite::Error| x.to_string();
        // Before anything writes the header (journal_mode = WAL does): on a new file this is what
        // lets `compact` return freed pages to the file system.
        conn.pragma_update(None, "auto_vacuum", "INCREMENTAL")
            .map_err(s)?;
        conn.busy_timeout(Duration::from_millis(BUSY_TIMEOUT_MS))
            .map_err(s)?;
        let mode: i64 = conn
            .pragma_query_value(None, "auto_vacuum", |r| r.get(0))
            .map_err(s)?;
        if mode != 2 {
            // A file made without it (by a build before this was fixed): one VACUUM converts it.
            conn.execute_batch("VACUUM")
                .map_err(|x| format!("converting the job file to incremental auto-vacuum: {x}"))?;
        }
        conn.pragma_update(None, "journal_mode", "WAL").map_err(s)?;
        conn.pragma_update(None, "synchronous", "NORMAL")
            .map_err(s)?;
        migrate(&conn)?;
        let mut max_pages = None;
        if max_mb > 0 {
            let page: i64 = conn
                .pragma_query_value(None, "page_size", |r| r.get(0))
                .map_err(s)?;
            let pages = (max_mb as i64).saturating_mul(1 << 20) / page.max(512);
            conn.pragma_update(None, "max_page_count", pages)
                .map_err(s)?;
            max_pages = Some(pages);
        }
        Ok(Self {
            conn: Mutex::new(conn),
            dir: Some(dir.to_path_buf()),
            max_pages,
        })
    }

    /// The same schema in memory: nothing survives the process.
    pub fn memory() -> Self {
        let conn = Connection::open_in_memory().expect("an in-memory SQLite database");
        migrate(&conn).expect("migrations apply to an empty database");
        Self {
            conn: Mutex::new(conn),
            dir: None,
            max_pages: None,
        }
    }

    /// With a `store_max_mb` cap: fails as a full store unless the file has room for a new row of
    /// `bytes` (a job planning `iterations`) and, after it, for every write the jobs queued or running
    /// (and the new one) still make until they are done. SQLite writes the new version of an updated
    /// row before it frees the old one, so a claim, heartbeat, finish or re-queue of a job needs room
    /// for a second copy of its row (its request is in it) for a moment, and a finish keeps its result.
    /// Without this room an accepted job could never be claimed or finished in a full file, nothing
    /// could be evicted, and the store stayed full: the service stalled (issue #29).
    fn room_for(&self, c: &Connection, bytes: usize, iterations: u64) -> rusqlite::Result<()> {
        let Some(max) = self.max_pages else {
            return Ok(());
        };
        let pragma = |name: &str| c.pragma_query_value(None, name, |r| r.get::<_, i64>(0));
        let (page, pages, free) = (
            pragma("page_size")?,
            pragma("page_count")?,
            pragma("freelist_count")?,
        );
        let (open, largest, budget): (i64, i64, i64) = c.query_row(
            "SELECT count(*), coalesce(max(octet_length(request)), 0),
                coalesce(sum(json_extract(progress, '$.of')), 0)
             FROM jobs WHERE status IN ('queued', 'running')",
            [],
            |r| Ok((r.get(0)?, r.get(1)?, r.get(2)?)),
        )?;
        let (bytes, open) = (bytes as i64, open + 1);
        let need = bytes
            + largest.max(bytes)
            + open * RESULT_ROOM
            + (budget + iterations as i64) * RESULT_ROOM_PER_ITERATION;
        // A page holds page_size − 4 bytes of an overflowing row; a few more pages a job for the
        // leaf and index pages its rows split.
        let need_pages = need / (page - 64).max(64) + 4 * (open + 1);
        let room = max - pages + free;
        if room >= need_pages {
            return Ok(());
        }
        Err(rusqlite::Error::SqliteFailure(
            rusqlite::ffi::Error::new(rusqlite::ffi::SQLITE_FULL),
            Some(format!(
                "database or disk is full: store_max_mb leaves {} KiB, and {} KiB are kept for the {} job(s) queued or running and this one to finish",
                room * page / 1024,
                need_pages * page / 1024,
                open
            )),
        ))
    }

    fn with<R>(&self, f: impl FnOnce(&Connection) -> rusqlite::Result<R>) -> StoreResult<R> {
        let c = self
            .conn
            .lock()
            .map_err(|_| StoreError("job store lock poisoned".into()))?;
        f(&c).map_err(e)
    }

    fn get_sync(&self, c: &Connection, id: &str) -> rusqlite::Result<Option<Record>> {
        c.query_row(
            &format!("SELECT {COLS} FROM jobs WHERE id = ?1"),
            [id],
            record,
        )
        .optional()
    }

    fn by_key(
        &self,
        c: &Connection,
        owner: &Option<String>,
        key: &str,
    ) -> rusqlite::Result<Option<Record>> {
        c.query_row(
            &format!("SELECT {COLS} FROM jobs WHERE coalesce(owner, '') = coalesce(?1, '') AND idempotency_key = ?2"),
            params![owner, key],
            record,
        )
        .optional()
    }
}

fn ms(d: Duration) -> f64 {
    d.as_secs_f64() * 1e3
}

#[async_trait::async_trait]
impl JobStore for Sqlite {
    fn kind(&self) -> &'static str {
        if self.dir.is_some() {
            "sqlite"
        } else {
            "memory"
        }
    }

    async fn insert(&self, j: &NewJob, queue_cap: usize) -> StoreResult<Inserted> {
        self.with(|c| {
            if let Some((k, _)) = &j.key {
                if let Some(r) = self.by_key(c, &j.owner, k)? {
                    return Ok(Inserted::Existing(r));
                }
            }
            self.room_for(c, j.request.len(), j.progress.of)?;
            let n = c.execute(
                "INSERT INTO jobs (id, owner, request, idempotency_key, fingerprint, status, attempts, progress, submitted_at_ms, algorithm, seed)
                 SELECT ?1, ?2, ?3, ?4, ?5, 'queued', 1, ?6, ?7, ?9, ?10
                 WHERE (SELECT count(*) FROM jobs WHERE status = 'queued') < ?8",
                params![j.id, j.owner, j.request, j.key.as_ref().map(|k| k.0.clone()), j.key.as_ref().map(|k| k.1 as i64), progress_json(&j.progress), j.submitted_at_ms, queue_cap as i64, j.label.0, j.label.1 as i64],
            )?;
            if n == 0 {
                return Ok(Inserted::QueueFull);
            }
            Ok(self.get_sync(c, &j.id)?.map_or(Inserted::QueueFull, Inserted::New))
        })
    }

    async fn get(&self, id: &str) -> StoreResult<Option<Record>> {
        self.with(|c| self.get_sync(c, id))
    }

    async fn request(&self, id: &str) -> StoreResult<Option<String>> {
        self.with(|c| {
            c.query_row("SELECT request FROM jobs WHERE id = ?1", [id], |r| r.get(0))
                .optional()
        })
    }

    async fn claim_skipping(
        &self,
        owner: &str,
        lease: Duration,
        skip: &[String],
    ) -> StoreResult<Option<(Record, String)>> {
        let now = now_ms();
        let skip = serde_json::to_string(skip).unwrap_or_else(|_| "[]".into());
        self.with(|c| {
            let id: Option<String> = c
                .query_row(
                    "UPDATE jobs SET status = 'running', lease_owner = ?1, lease_expires_at_ms = ?2,
                        started_at_ms = ?3, seq = seq + 1, status_seq = seq + 1
                     WHERE id = (SELECT id FROM jobs WHERE status = 'queued'
                                   AND coalesce(owner, '') NOT IN (SELECT value FROM json_each(?4))
                                 ORDER BY submitted_at_ms, id LIMIT 1)
                     RETURNING id",
                    params![owner, now + ms(lease), now, skip],
                    |r| r.get(0),
                )
                .optional()?;
            let Some(id) = id else { return Ok(None) };
            let rec = self.get_sync(c, &id)?;
            let req: String =
                c.query_row("SELECT request FROM jobs WHERE id = ?1", [&id], |r| {
                    r.get(0)
                })?;
            Ok(rec.map(|r| (r, req)))
        })
    }

    async fn heartbeat(
        &self,
        l: &Lease,
        lease: Duration,
        progress: Option<&Progress>,
    ) -> StoreResult<Beat> {
        let until = now_ms() + ms(lease);
        self.with(|c| {
            let cancel: Option<bool> = match progress {
                Some(p) => c.query_row(
                    &format!("UPDATE jobs SET lease_expires_at_ms = ?4, progress = ?5, seq = seq + 1, progress_seq = seq + 1 WHERE {FENCE} RETURNING cancel_requested"),
                    params![l.id, l.attempt, l.owner, until, progress_json(p)],
                    |r| r.get(0),
                ),
                None => c.query_row(
                    &format!("UPDATE jobs SET lease_expires_at_ms = ?4 WHERE {FENCE} RETURNING cancel_requested"),
                    params![l.id, l.attempt, l.owner, until],
                    |r| r.get(0),
                ),
            }
            .optional()?;
            Ok(cancel.map_or(Beat::Lost, |cancel| Beat::Held { cancel }))
        })
    }

    async fn finish(&self, l: &Lease, end: &Finish) -> StoreResult<Option<u64>> {
        let p = progress_json(&end.progress);
        self.with(|c| {
            c.query_row(
                &format!(
                    "UPDATE jobs SET status = ?4, result = ?5, error = ?6, progress = ?7,
                    progress_seq = CASE WHEN progress IS ?7 THEN progress_seq ELSE seq + 1 END,
                    seq = seq + 1, status_seq = seq + 1, finished_at_ms = ?8, summary = ?9,
                    lease_owner = NULL, lease_expires_at_ms = NULL
                 WHERE {FENCE} RETURNING seq"
                ),
                params![
                    l.id,
                    l.attempt,
                    l.owner,
                    end.status.as_str(),
                    end.result,
                    end.error,
                    p,
                    now_ms(),
                    end.summary
                ],
                |r| r.get::<_, i64>(0),
            )
            .optional()
            .map(|s| s.map(|s| s as u64))
        })
    }

    async fn release(&self, l: &Lease) -> StoreResult<bool> {
        self.with(|c| {
            c.execute(
                &format!("UPDATE jobs SET status = 'queued', attempts = attempts + 1, lease_owner = NULL,
                    lease_expires_at_ms = NULL, seq = seq + 1, status_seq = seq + 1 WHERE {FENCE}"),
                params![l.id, l.attempt, l.owner],
            )
            .map(|n| n == 1)
        })
    }

    async fn cancel(&self, id: &str) -> StoreResult<Option<Record>> {
        let now = now_ms();
        self.with(|c| {
            c.execute(
                "UPDATE jobs SET status = 'cancelled', finished_at_ms = ?2, seq = seq + 1, status_seq = seq + 1
                 WHERE id = ?1 AND status = 'queued'",
                params![id, now],
            )?;
            c.execute(
                "UPDATE jobs SET cancel_requested = 1 WHERE id = ?1 AND status = 'running'",
                [id],
            )?;
            self.get_sync(c, id)
        })
    }

    async fn reap(&self, max_attempts: u32) -> StoreResult<Vec<String>> {
        let now = now_ms();
        self.with(|c| {
            let mut st = c.prepare(
                "UPDATE jobs SET
                    status = CASE WHEN cancel_requested THEN 'cancelled' WHEN attempts >= ?2 THEN 'failed' ELSE 'queued' END,
                    error = CASE WHEN cancel_requested THEN error WHEN attempts >= ?2 THEN ?3 ELSE error END,
                    finished_at_ms = CASE WHEN cancel_requested OR attempts >= ?2 THEN ?1 ELSE NULL END,
                    attempts = CASE WHEN cancel_requested OR attempts >= ?2 THEN attempts ELSE attempts + 1 END,
                    lease_owner = NULL, lease_expires_at_ms = NULL, seq = seq + 1, status_seq = seq + 1
                 WHERE status = 'running' AND lease_expires_at_ms < ?1 RETURNING id",
            )?;
            let ids = st.query_map(params![now, max_attempts, LOST_TOO_OFTEN], |r| r.get(0))?;
            ids.collect()
        })
    }

    async fn recover(&self) -> StoreResult<usize> {
        self.with(|c| {
            c.execute(
                "UPDATE jobs SET status = 'queued', attempts = attempts + 1, lease_owner = NULL,
                    lease_expires_at_ms = NULL, seq = seq + 1, status_seq = seq + 1 WHERE status = 'running'",
                [],
            )
        })
    }

    async fn evict(&self, before_ms: f64) -> StoreResult<usize> {
        self.with(|c| {
            c.execute(
                "DELETE FROM jobs WHERE status IN ('succeeded', 'failed', 'cancelled') AND finished_at_ms < ?1",
                [before_ms],
            )
        })
    }

    async fn counts(&self) -> StoreResult<Counts> {
        self.with(|c| {
            let mut out = [0u64; 5];
            let mut st = c.prepare("SELECT status, count(*) FROM jobs GROUP BY status")?;
            let rows = st.query_map([], |r| Ok((r.get::<_, String>(0)?, r.get::<_, i64>(1)?)))?;
            for row in rows {
                let (s, n) = row?;
                if let Some(s) = JobStatus::parse(&s) {
                    out[status_index(s)] = n as u64;
                }
            }
            Ok(out)
        })
    }

    async fn list(&self, q: &ListQuery) -> StoreResult<Vec<Record>> {
        let sql = list_sql(q.status.is_some());
        let ((hi, hi_id), lo) = list_bounds(q);
        self.with(|c| {
            let mut st = c.prepare_cached(&sql)?;
            let rows = st.query_map(
                params![
                    q.owner,
                    hi,
                    hi_id,
                    lo,
                    q.status.map(|s| s.as_str()),
                    q.limit as i64
                ],
                record,
            )?;
            rows.collect()
        })
    }

    /// Writes and deletes a row of at least 64 KiB (or `bytes`), which fails on a full disk, a full
    /// `store_max_mb` quota (also one whose room is kept for the jobs queued or running: a submit of
    /// `bytes` would be refused) or a lock held elsewhere.
    async fn healthy(&self, bytes: usize) -> bool {
        let n = PROBE_BYTES.max(bytes as i64);
        self.with(|c| {
            self.room_for(c, n as usize, PROBE_ITERATIONS)?;
            c.execute(
                "INSERT OR REPLACE INTO health (k, pad) VALUES (1, zeroblob(?1))",
                params![n],
            )?;
            c.execute("DELETE FROM health", []).map(|_| ())
        })
        .is_ok()
    }

    fn file_bytes(&self) -> Option<u64> {
        let dir = self.dir.as_ref()?;
        Some(
            ["uavplan.sqlite", "uavplan.sqlite-wal"]
                .iter()
                .filter_map(|f| std::fs::metadata(dir.join(f)).ok())
                .map(|m| m.len())
                .sum(),
        )
    }

    /// Returns the pages of deleted rows to the file system and truncates the write-ahead log, so that
    /// eviction keeps the file bounded.
    async fn compact(&self) -> StoreResult<()> {
        if self.dir.is_none() {
            return Ok(());
        }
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
}

#[cfg(test)]
#[path = "sqlite_tests.rs"]
mod tests;
