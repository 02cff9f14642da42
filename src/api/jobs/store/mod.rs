//! Where jobs live: one [`JobStore`] trait with an embedded SQLite implementation ([`sqlite`], also
//! in memory) and a PostgreSQL one ([`postgres`]) for many replicas, both held to the same contract
//! by one suite ([`conformance`]).
//!
//! The store is the source of truth for everything a client can see (status, attempts, progress,
//! result, idempotency keys); a replica keeps only the jobs it is running. The queue is in the store
//! too: a worker claims the oldest queued job with a lease, renews it by heartbeat, and every write
//! of its attempt is fenced by (attempt number, lease owner, status running), so a worker that lost
//! its lease cannot overwrite the attempt that replaced it. Every change a client can see bumps the
//! row's `seq` (and `status_seq` / `progress_seq`), from which SSE ids are derived ([`super::sse`]).
//!
//! Table design: one `jobs` table keyed by job id. Further kinds of stored objects (e.g. terrains)
//! get their own tables and migrations beside it; nothing here assumes `jobs` is the only table.

#[cfg(test)]
pub mod conformance;
pub mod postgres;
pub mod scratch;
pub mod sqlite;

use super::{JobStatus, Progress};
use std::time::{Duration, SystemTime, UNIX_EPOCH};

/// A job as stored, without its request (which [`JobStore::request`] reads).
#[derive(Clone, Debug, PartialEq)]
pub struct Record {
    /// Job id.
    pub id: String,
    /// Tenant that owns the job (None with auth off).
    pub owner: Option<String>,
    /// Idempotency key and request fingerprint.
    pub key: Option<(String, u64)>,
    /// Status.
    pub status: JobStatus,
    /// Times the job was started (1, +1 for every lost lease or restart).
    pub attempts: u32,
    /// Change sequence number: +1 on every change a client can see.
    pub seq: u64,
    /// `seq` of the change that set the status.
    pub status_seq: u64,
    /// `seq` of the change that set the progress.
    pub progress_seq: u64,
    /// Latest progress.
    pub progress: Progress,
    /// Result JSON (succeeded, or cancelled after starting).
    pub result: Option<String>,
    /// Failure reason.
    pub error: Option<String>,
    /// A client asked to cancel the running job.
    pub cancel_requested: bool,
    /// Submission time (ms since the Unix epoch).
    pub submitted_at_ms: f64,
    /// Start of the latest attempt.
    pub started_at_ms: Option<f64>,
    /// When it became terminal.
    pub finished_at_ms: Option<f64>,
    /// The planner's algorithm and seed, as the request resolved them (None: a job stored by a
    /// build before the job list, whose request tells).
    pub label: Option<(String, u64)>,
    /// The result without its arrays (see [`Finish::summary`]); None before the job ended.
    pub summary: Option<String>,
}

/// A job to add to the queue.
#[derive(Clone, Debug)]
pub struct NewJob {
    /// Job id.
    pub id: String,
    /// Owner tenant.
    pub owner: Option<String>,
    /// Canonical request JSON (kept for re-runs).
    pub request: String,
    /// Idempotency key and request fingerprint.
    pub key: Option<(String, u64)>,
    /// Initial progress (iteration 0 of the budget).
    pub progress: Progress,
    /// Submission time (ms since the Unix epoch).
    pub submitted_at_ms: f64,
    /// The planner's algorithm and seed (shown by the job list without parsing the request).
    pub label: (String, u64),
}

/// What an insert did.
#[derive(Clone, Debug, PartialEq)]
pub enum Inserted {
    /// Queued as a new job.
    New(Record),
    /// The owner's idempotency key already names this job (nothing was inserted).
    Existing(Record),
    /// `queue_capacity` queued jobs are waiting already.
    QueueFull,
}

/// The attempt a worker holds: every write it makes is fenced by these.
#[derive(Clone, Debug)]
pub struct Lease {
    /// Job id.
    pub id: String,
    /// Attempt number (the job's `attempts` when claimed).
    pub attempt: u32,
    /// Worker (replica) id.
    pub owner: String,
}

/// Answer to a heartbeat.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Beat {
    /// The lease holds (and was renewed); `cancel` = a client asked to cancel.
    Held {
        /// Cancel requested.
        cancel: bool,
    },
    /// The attempt is no longer this worker's (reaped, or finished elsewhere): stop, write nothing.
    Lost,
}

/// The end of an attempt.
#[derive(Clone, Debug)]
pub struct Finish {
    /// Succeeded, failed or cancelled.
    pub status: JobStatus,
    /// Result JSON.
    pub result: Option<String>,
    /// Failure reason.
    pub error: Option<String>,
    /// Final progress.
    pub progress: Progress,
    /// The result without its arrays, which the job list shows instead of the result.
    pub summary: Option<String>,
}

/// One page of one tenant's jobs, newest first (`GET /v1/plans`).
#[derive(Clone, Debug, Default, PartialEq)]
pub struct ListQuery {
    /// The tenant (None: jobs without one, as with auth off).
    pub owner: Option<String>,
    /// Only jobs with this status.
    pub status: Option<JobStatus>,
    /// Only jobs submitted strictly after / before these times (ms since the Unix epoch).
    pub after_ms: Option<f64>,
    /// See `after_ms`.
    pub before_ms: Option<f64>,
    /// Only jobs after this one in the order (submitted_at_ms, id) descending: the cursor.
    pub below: Option<(f64, String)>,
    /// At most this many.
    pub limit: usize,
}

/// A store failure: the database is unreachable, locked or full. Callers answer 503.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct StoreError(pub String);

impl std::fmt::Display for StoreError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(&self.0)
    }
}

/// Result of a store call.
pub type StoreResult<T> = Result<T, StoreError>;

/// Jobs by status: queued, running, succeeded, failed, cancelled.
pub type Counts = [u64; 5];

/// The job store. Every method is one short statement or transaction; none is held while planning.
#[async_trait::async_trait]
pub trait JobStore: Send + Sync {
    /// `sqlite`, `memory` or `postgres`.
    fn kind(&self) -> &'static str;
    /// Queues `job` unless the owner's idempotency key names a job already (then that one), or
    /// `queue_cap` jobs are queued.
    async fn insert(&self, job: &NewJob, queue_cap: usize) -> StoreResult<Inserted>;
    /// The job with this id.
    async fn get(&self, id: &str) -> StoreResult<Option<Record>>;
    /// The request JSON of a job.
    async fn request(&self, id: &str) -> StoreResult<Option<String>>;
    /// Claims the oldest queued job for `owner` with a lease of `lease`: (record, request).
    async fn claim(&self, owner: &str, lease: Duration) -> StoreResult<Option<(Record, String)>> {
        self.claim_skipping(owner, lease, &[]).await
    }
    /// [`JobStore::claim`], passing over the jobs of the tenants in `skip` (those at their
    /// `max_running_per_tenant` on this replica; `""` is the job without a tenant).
    async fn claim_skipping(
        &self,
        owner: &str,
        lease: Duration,
        skip: &[String],
    ) -> StoreResult<Option<(Record, String)>>;
    /// Renews the lease and, if given, records progress (bumping `seq`); fenced.
    async fn heartbeat(
        &self,
        l: &Lease,
        lease: Duration,
        progress: Option<&Progress>,
    ) -> StoreResult<Beat>;
    /// Ends the attempt; fenced: None when the lease was lost (nothing written), else the new `seq`.
    async fn finish(&self, l: &Lease, end: &Finish) -> StoreResult<Option<u64>>;
    /// Gives the attempt back to the queue (shutdown): queued again with `attempts` + 1; fenced.
    async fn release(&self, l: &Lease) -> StoreResult<bool>;
    /// Cancels: a queued job becomes cancelled at once, a running one gets `cancel_requested`.
    /// Returns the record after the change (None: no such job).
    async fn cancel(&self, id: &str) -> StoreResult<Option<Record>>;
    /// Returns running jobs whose lease expired to the queue (`attempts` + 1), or fails them once
    /// they had `max_attempts`, or cancels them if cancel was requested. Returns their ids.
    async fn reap(&self, max_attempts: u32) -> StoreResult<Vec<String>>;
    /// Re-queues every running job at start-up, for a store that only this process uses (SQLite);
    /// a shared store returns 0 and leaves it to the leases.
    async fn recover(&self) -> StoreResult<usize>;
    /// Deletes finished jobs that finished before `before_ms` (and their idempotency keys).
    async fn evict(&self, before_ms: f64) -> StoreResult<usize>;
    /// Jobs by status.
    async fn counts(&self) -> StoreResult<Counts>;
    /// One page of a tenant's jobs, newest first (by `submitted_at_ms`, then id), read through an
    /// index; their records carry the summary and no result.
    async fn list(&self, q: &ListQuery) -> StoreResult<Vec<Record>>;
    /// True when the store takes a write of `bytes` now (readiness).
    async fn healthy(&self, bytes: usize) -> bool;
    /// Bytes the store occupies on this machine (SQLite file + WAL), if it is local.
    fn file_bytes(&self) -> Option<u64> {
        None
    }
    /// Housekeeping after eviction (SQLite returns freed pages to the file system).
    async fn compact(&self) -> StoreResult<()> {
        Ok(())
    }
}

/// The bounds of a page as the stores query them: every job (submitted_at_ms, id) below the upper
/// pair and submitted after the lower time. `before_ms` alone is the pair (before_ms, ""), which
/// every id at that time is above.
pub fn list_bounds(q: &ListQuery) -> ((f64, String), f64) {
    let mut hi = (f64::MAX, String::new());
    if let Some(b) = q.before_ms {
        hi = (b, String::new());
    }
    if let Some((t, id)) = &q.below {
        if (*t, id.as_str()) < (hi.0, hi.1.as_str()) {
            hi = (*t, id.clone());
        }
    }
    (hi, q.after_ms.unwrap_or(f64::MIN))
}

/// Wall-clock now in ms since the Unix epoch.
pub fn now_ms() -> f64 {
    SystemTime::now()
        .duration_since(UNIX_EPOCH)
        .map_or(0.0, |d| d.as_secs_f64() * 1e3)
}

/// Index of a status in [`Counts`].
pub fn status_index(s: JobStatus) -> usize {
    match s {
        JobStatus::Queued => 0,
        JobStatus::Running => 1,
        JobStatus::Succeeded => 2,
        JobStatus::Failed => 3,
        JobStatus::Cancelled => 4,
    }
}

/// Progress as stored (JSON text: exact for f64, readable with any SQL client).
pub(crate) fn progress_json(p: &Progress) -> String {
    serde_json::to_string(p).unwrap_or_else(|_| "{}".into())
}

/// Progress from its stored text (a row from an older version may have none).
pub(crate) fn progress_from(s: Option<&str>) -> Progress {
    s.and_then(|t| serde_json::from_str(t).ok())
        .unwrap_or_default()
}

/// The error a job gets when it lost its worker `max_attempts` times.
pub(crate) const LOST_TOO_OFTEN: &str =
    "the job's worker stopped (lease expired) max_attempts times; not retried again";

/// Says once per process and suite, on the terminal (past the test harness's capture), that the
/// PostgreSQL tests of `what` are skipped and why.
pub fn say_postgres_skipped(what: &str) {
    static SAID: std::sync::Mutex<Vec<String>> = std::sync::Mutex::new(Vec::new());
    let mut said = SAID.lock().unwrap_or_else(|p| p.into_inner());
    if said.iter().any(|w| w == what) {
        return;
    }
    said.push(what.to_string());
    use std::io::Write;
    let _ = writeln!(
        std::io::stderr(),
        "SKIPPED: {what}: UAVPLAN_TEST_DATABASE_URL is not set (a PostgreSQL URL such as postgres://postgres@127.0.0.1:5432/postgres; .ci/run sets it)"
    );
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::sync::Arc;

    /// A store under test and what must outlive it (a scratch database, dropped after the case).
    type Made = Option<(Arc<dyn JobStore>, Option<postgres::ScratchDb>)>;

    async fn sqlite_file() -> Made {
        let dir = std::env::temp_dir().join(format!(
            "uavplan-conformance-{}",
            uuid::Uuid::new_v4().simple()
        ));
        Some((Arc::new(sqlite::Sqlite::open(&dir, 0).expect("open")), None))
    }

    async fn memory() -> Made {
        Some((Arc::new(sqlite::Sqlite::memory()), None))
    }

    /// A PostgreSQL store on a fresh database (dropped after the case), or None (skipped) without
    /// `UAVPLAN_TEST_DATABASE_URL`.
    async fn postgres() -> Made {
        let Ok(url) = std::env::var("UAVPLAN_TEST_DATABASE_URL") else {
            say_postgres_skipped("PostgreSQL job store conformance tests");
            return None;
        };
        let db = postgres::ScratchDb::create(&url, "uavplan_test")
            .await
            .expect("create a test database");
        let store = postgres::Postgres::connect(&db, 8).await.expect("connect");
        Some((Arc::new(store), Some(db)))
    }

    /// With the table too large to scan (sequential scans priced out, as on a big table), the list
    /// searches the tenant's index in order: no sort, no scan of the table.
    #[tokio::test(flavor = "multi_thread", worker_threads = 2)]
    async fn the_postgresql_job_list_searches_the_tenants_index_in_order() {
        let Ok(url) = std::env::var("UAVPLAN_TEST_DATABASE_URL") else {
            say_postgres_skipped("the PostgreSQL job list plan test");
            return;
        };
        let db = postgres::ScratchDb::create(&url, "uavplan_test")
            .await
            .expect("db");
        drop(postgres::Postgres::connect(&db, 1).await.expect("migrate"));
        let (c, conn) = tokio_postgres::connect(&db, tokio_postgres::NoTls)
            .await
            .expect("connect");
        tokio::spawn(conn);
        c.batch_execute("SET enable_seqscan = off").await.unwrap();
        for with_status in [false, true] {
            let sql = format!("EXPLAIN {}", postgres::list_sql(with_status));
            let status = with_status.then_some("queued");
            let p: &[&(dyn tokio_postgres::types::ToSql + Sync)] =
                &[&Some("t"), &1e300f64, &"", &-1e300f64, &status, &20i64];
            let plan: Vec<String> = (c.query(sql.as_str(), p).await.unwrap().iter())
                .map(|r| r.get(0))
                .collect();
            let text = plan.join("\n");
            assert!(
                // with a status, the planner may as well take the queue's partial index
                text.contains("Index Scan Backward using jobs_")
                    && !text.contains("Sort")
                    && !text.contains("Seq Scan"),
                "{text}"
            );
        }
    }

    crate::job_store_conformance!(sqlite_in_a_file, sqlite_file());
    crate::job_store_conformance!(sqlite_in_memory, memory());
    crate::job_store_conformance!(postgresql, postgres());
}
