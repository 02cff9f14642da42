//! The shared job store for many replicas: PostgreSQL through tokio-postgres and a deadpool pool.
//!
//! Why these crates: tokio-postgres is the asynchronous client the rest builds on (the service is
//! tokio already), speaks LISTEN/NOTIFY ([`crate::api::jobs::hub`]) and needs no database at build
//! time; deadpool-postgres adds a small pool that recycles broken connections, so the service
//! reconnects by itself after a database restart. sqlx's checked macros would need a database (or
//! an offline cache) to compile, and diesel is synchronous.
//!
//! The queue: [`JobStore::claim`] takes the oldest queued row with `FOR UPDATE SKIP LOCKED` in one
//! statement (its own short transaction: nothing is held while planning) and sets a lease in the
//! database's clock; heartbeats renew it; every worker write is fenced by (attempt, lease owner,
//! running); the reaper of any replica re-queues expired leases. Every change a client can see
//! NOTIFYs `uavplan_job` with `id:seq`; new and re-queued jobs NOTIFY `uavplan_queue`.

use super::{
    list_bounds, now_ms, progress_from, progress_json, status_index, Beat, Counts, Finish,
    Inserted, JobStore, Lease, ListQuery, NewJob, Record, StoreError, StoreResult, LOST_TOO_OFTEN,
};
use crate::api::jobs::{JobStatus, Progress};
use deadpool_postgres::{Manager, ManagerConfig, Pool, RecyclingMethod, Runtime};
use std::time::Duration;
use tokio_postgres::{NoTls, Row};

/// Migrations in the repository (`migrations/postgres/`), in order: (version, name, SQL).
const MIGRATIONS: &[(i32, &str, &str)] = &[
    (
        1,
        "0001_jobs",
        include_str!("../../../../migrations/postgres/0001_jobs.sql"),
    ),
    (
        2,
        "0002_terrains",
        include_str!("../../../../migrations/postgres/0002_terrains.sql"),
    ),
    (
        3,
        "0003_job_list",
        include_str!("../../../../migrations/postgres/0003_job_list.sql"),
    ),
];

/// Key of the advisory lock under which migrations run (any replica may start first).
const MIGRATION_LOCK: i64 = 0x7561_7670_6c61_6e01; // "uavplan" + 1

/// Key of the advisory lock that serializes inserts, so that replicas inserting at once cannot
/// together queue more than `queue_capacity` jobs (claims do not take it).
const QUEUE_LOCK: i64 = 0x7561_7670_6c61_6e02;

/// Channel of job changes (payload `id:seq`, `id:seq:cancel` when a cancel was asked).
pub const JOB_CHANNEL: &str = "uavplan_job";
/// Channel of queue changes (payload `q`).
pub const QUEUE_CHANNEL: &str = "uavplan_queue";

/// How long a call waits for a connection (or to make one) before it fails with 503.
const CONNECT_TIMEOUT: Duration = Duration::from_secs(2);

/// How many columns [`cols`] names (what a statement returns after them starts here).
const COL_COUNT: usize = 19;

fn cols(t: &str) -> String {
    ([
        "id",
        "owner",
        "idempotency_key",
        "fingerprint",
        "status",
        "attempts",
        "seq",
        "status_seq",
        "progress_seq",
        "progress",
        "result",
        "error",
        "cancel_requested",
        "submitted_at_ms",
        "started_at_ms",
        "finished_at_ms",
        "algorithm",
        "seed",
        "summary",
    ] as [&str; COL_COUNT])
        .map(|c| format!("{t}{c}"))
        .join(", ")
}

/// The fence of every worker write: `$1` id, `$2` attempt, `$3` lease owner.
const FENCE: &str = "id = $1 AND attempts = $2 AND lease_owner = $3 AND status = 'running'";

fn pe(x: impl std::fmt::Display) -> StoreError {
    StoreError(format!("PostgreSQL: {x}"))
}

fn record(r: &Row) -> StoreResult<Record> {
    let status: String = r.try_get(4).map_err(pe)?;
    let key: Option<String> = r.try_get(2).map_err(pe)?;
    let fp: Option<i64> = r.try_get(3).map_err(pe)?;
    let progress: String = r.try_get(9).map_err(pe)?;
    let u = |i: usize| r.try_get::<_, i64>(i).map(|v| v as u64).map_err(pe);
    Ok(Record {
        id: r.try_get(0).map_err(pe)?,
        owner: r.try_get(1).map_err(pe)?,
        key: key.zip(fp).map(|(k, f)| (k, f as u64)),
        status: JobStatus::parse(&status)
            .ok_or_else(|| StoreError(format!("unknown status {status:?}")))?,
        attempts: r.try_get::<_, i32>(5).map_err(pe)? as u32,
        seq: u(6)?,
        status_seq: u(7)?,
        progress_seq: u(8)?,
        progress: progress_from(Some(&progress)),
        result: r.try_get(10).map_err(pe)?,
        error: r.try_get(11).map_err(pe)?,
        cancel_requested: r.try_get(12).map_err(pe)?,
        submitted_at_ms: r.try_get(13).map_err(pe)?,
        started_at_ms: r.try_get(14).map_err(pe)?,
        finished_at_ms: r.try_get(15).map_err(pe)?,
        label: (r.try_get::<_, Option<String>>(16).map_err(pe)?)
            .zip(r.try_get::<_, Option<i64>>(17).map_err(pe)?)
            .map(|(a, s)| (a, s as u64)),
        summary: r.try_get(18).map_err(pe)?,
    })
}

/// The job list's query: `$1` owner, `$2`/`$3` the upper (time, id) pair, `$4` the lower time,
/// `$5` the status (compared only when `with_status`), `$6` the limit.
pub(super) fn list_sql(with_status: bool) -> String {
    format!(
        "SELECT {} FROM jobs WHERE coalesce(owner, '') = coalesce($1::text, '') {}
           AND (submitted_at_ms, id) < ($2::float8, $3::text) AND submitted_at_ms > $4::float8
         ORDER BY submitted_at_ms DESC, id DESC LIMIT $6::bigint",
        cols("").replace(", result,", ", NULL::text,"),
        if with_status {
            "AND status = $5::text"
        } else {
            "AND $5::text IS NULL"
        }
    )
}

/// The PostgreSQL job store.
pub struct Postgres {
    pool: Pool,
    config: tokio_postgres::Config,
}

impl Postgres {
    /// Connects to `url` (`postgres://user@host:port/db`), with at most `pool_size` connections, and
    /// applies pending migrations under an advisory lock.
    pub async fn connect(url: &str, pool_size: usize) -> Result<Self, String> {
        let mut config: tokio_postgres::Config = url
            .parse()
            .map_err(|e| format!("database_url is not a PostgreSQL URL: {e}"))?;
        config.connect_timeout(CONNECT_TIMEOUT);
        config.application_name("uavplan");
        let mgr = Manager::from_config(
            config.clone(),
            NoTls,
            ManagerConfig {
                recycling_method: RecyclingMethod::Fast,
            },
        );
        let pool = Pool::builder(mgr)
            .max_size(pool_size.max(2))
            .wait_timeout(Some(CONNECT_TIMEOUT))
            .create_timeout(Some(CONNECT_TIMEOUT))
            .recycle_timeout(Some(CONNECT_TIMEOUT))
            .runtime(Runtime::Tokio1)
            .build()
            .map_err(|e| e.to_string())?;
        let s = Self { pool, config };
        s.migrate()
            .await
            .map_err(|e| format!("database {url}: {e}"))?;
        Ok(s)
    }

    /// The connection pool (the terrain store and the rate limiter share it).
    pub fn pool(&self) -> Pool {
        self.pool.clone()
    }

    /// The connection settings (the LISTEN connection uses them).
    pub fn config(&self) -> &tokio_postgres::Config {
        &self.config
    }

    async fn client(&self) -> StoreResult<deadpool_postgres::Object> {
        self.pool.get().await.map_err(pe)
    }

    async fn migrate(&self) -> Result<(), String> {
        let mut c = self.client().await.map_err(|e| e.0)?;
        let s = |e: tokio_postgres::Error| e.to_string();
        c.execute("SELECT pg_advisory_lock($1)", &[&MIGRATION_LOCK])
            .await
            .map_err(s)?;
        let r = apply(&mut c).await;
        let _ = c
            .execute("SELECT pg_advisory_unlock($1)", &[&MIGRATION_LOCK])
            .await;
        r
    }

    async fn query_opt(
        &self,
        sql: &str,
        p: &[&(dyn tokio_postgres::types::ToSql + Sync)],
    ) -> StoreResult<Option<Row>> {
        let c = self.client().await?;
        let st = c.prepare_cached(sql).await.map_err(pe)?;
        c.query_opt(&st, p).await.map_err(pe)
    }

    async fn query(
        &self,
        sql: &str,
        p: &[&(dyn tokio_postgres::types::ToSql + Sync)],
    ) -> StoreResult<Vec<Row>> {
        let c = self.client().await?;
        let st = c.prepare_cached(sql).await.map_err(pe)?;
        c.query(&st, p).await.map_err(pe)
    }
}

async fn apply(c: &mut deadpool_postgres::Object) -> Result<(), String> {
    let s = |e: tokio_postgres::Error| e.to_string();
    c.batch_execute(
        "CREATE TABLE IF NOT EXISTS uavplan_migrations (version integer PRIMARY KEY, name text NOT NULL, applied_at timestamptz NOT NULL DEFAULT now())",
    )
    .await
    .map_err(s)?;
    let have: i32 = c
        .query_one(
            "SELECT coalesce(max(version), 0) FROM uavplan_migrations",
            &[],
        )
        .await
        .map_err(s)?
        .get(0);
    let known = MIGRATIONS.last().map_or(0, |m| m.0);
    if have > known {
        return Err(format!("the database has schema version {have}, newer than this build knows ({known}); use a newer uavplan"));
    }
    for (v, name, sql) in MIGRATIONS.iter().filter(|m| m.0 > have) {
        let tx = c.transaction().await.map_err(s)?;
        tx.batch_execute(sql)
            .await
            .map_err(|e| format!("migration {name}: {e}"))?;
        tx.execute(
            "INSERT INTO uavplan_migrations (version, name) VALUES ($1, $2)",
            &[v, name],
        )
        .await
        .map_err(s)?;
        tx.commit().await.map_err(s)?;
        tracing::info!(migration = name, "database migrated");
    }
    Ok(())
}

fn secs(d: Duration) -> f64 {
    d.as_secs_f64()
}

#[async_trait::async_trait]
impl JobStore for Postgres {
    fn kind(&self) -> &'static str {
        "postgres"
    }

    async fn insert(&self, j: &NewJob, queue_cap: usize) -> StoreResult<Inserted> {
        let owner_key =
            |r: Option<Row>| -> StoreResult<Option<Record>> { r.as_ref().map(record).transpose() };
        let by_key = format!("SELECT {} FROM jobs WHERE coalesce(owner, '') = coalesce($1, '') AND idempotency_key = $2", cols(""));
        if let Some((k, _)) = &j.key {
            if let Some(r) = owner_key(self.query_opt(&by_key, &[&j.owner, k]).await?)? {
                return Ok(Inserted::Existing(r));
            }
        }
        let sql = format!(
            "INSERT INTO jobs (id, owner, request, idempotency_key, fingerprint, status, attempts, progress, submitted_at_ms, algorithm, seed)
             SELECT $1::text, $2::text, $3::text, $4::text, $5::bigint, 'queued', 1, $6::text, $7::float8, $9::text, $10::bigint
             WHERE (SELECT count(*) FROM jobs WHERE status = 'queued') < $8::bigint
             ON CONFLICT DO NOTHING
             RETURNING {}, pg_notify('{QUEUE_CHANNEL}', 'q')::text",
            cols("")
        );
        let key = j.key.as_ref().map(|k| k.0.clone());
        let fp = j.key.as_ref().map(|k| k.1 as i64);
        let mut c = self.client().await?;
        let tx = c.transaction().await.map_err(pe)?;
        tx.execute("SELECT pg_advisory_xact_lock($1)", &[&QUEUE_LOCK])
            .await
            .map_err(pe)?;
        let st = tx.prepare_cached(&sql).await.map_err(pe)?;
        let row = tx
            .query_opt(
                &st,
                &[
                    &j.id,
                    &j.owner,
                    &j.request,
                    &key,
                    &fp,
                    &progress_json(&j.progress),
                    &j.submitted_at_ms,
                    &(queue_cap as i64),
                    &j.label.0,
                    &(j.label.1 as i64),
                ],
            )
            .await
            .map_err(pe)?;
        tx.commit().await.map_err(pe)?;
        drop(c);
        if let Some(r) = owner_key(row)? {
            return Ok(Inserted::New(r));
        }
        // Lost a race for the same key to another replica, or the queue is full.
        if let Some((k, _)) = &j.key {
            if let Some(r) = owner_key(self.query_opt(&by_key, &[&j.owner, k]).await?)? {
                return Ok(Inserted::Existing(r));
            }
        }
        Ok(Inserted::QueueFull)
    }

    async fn get(&self, id: &str) -> StoreResult<Option<Record>> {
        let sql = format!("SELECT {} FROM jobs WHERE id = $1", cols(""));
        self.query_opt(&sql, &[&id])
            .await?
            .as_ref()
            .map(record)
            .transpose()
    }

    async fn request(&self, id: &str) -> StoreResult<Option<String>> {
        let r = self
            .query_opt("SELECT request FROM jobs WHERE id = $1", &[&id])
            .await?;
        r.map(|r| r.try_get(0).map_err(pe)).transpose()
    }

    async fn claim_skipping(
        &self,
        owner: &str,
        lease: Duration,
        skip: &[String],
    ) -> StoreResult<Option<(Record, String)>> {
        let sql = format!(
            "UPDATE jobs j SET status = 'running', lease_owner = $1,
                lease_expires_at = now() + make_interval(secs => $2), started_at_ms = $3,
                seq = j.seq + 1, status_seq = j.seq + 1
             FROM (SELECT id FROM jobs WHERE status = 'queued' AND coalesce(owner, '') <> ALL($4::text[])
                   ORDER BY submitted_at_ms, id LIMIT 1 FOR UPDATE SKIP LOCKED) next
             WHERE j.id = next.id
             RETURNING {}, j.request, pg_notify('{JOB_CHANNEL}', j.id || ':' || j.seq)::text",
            cols("j.")
        );
        let row = self
            .query_opt(&sql, &[&owner, &secs(lease), &now_ms(), &skip])
            .await?;
        match row {
            Some(r) => Ok(Some((record(&r)?, r.try_get(COL_COUNT).map_err(pe)?))),
            None => Ok(None),
        }
    }

    async fn heartbeat(
        &self,
        l: &Lease,
        lease: Duration,
        progress: Option<&Progress>,
    ) -> StoreResult<Beat> {
        let attempt = l.attempt as i32;
        let row = match progress {
            Some(p) => {
                let sql = format!("UPDATE jobs SET lease_expires_at = now() + make_interval(secs => $4), progress = $5,
                    seq = seq + 1, progress_seq = seq + 1 WHERE {FENCE}
                    RETURNING cancel_requested, pg_notify('{JOB_CHANNEL}', id || ':' || seq)::text");
                self.query_opt(
                    &sql,
                    &[&l.id, &attempt, &l.owner, &secs(lease), &progress_json(p)],
                )
                .await?
            }
            None => {
                let sql = format!("UPDATE jobs SET lease_expires_at = now() + make_interval(secs => $4) WHERE {FENCE} RETURNING cancel_requested");
                self.query_opt(&sql, &[&l.id, &attempt, &l.owner, &secs(lease)])
                    .await?
            }
        };
        match row {
            Some(r) => Ok(Beat::Held {
                cancel: r.try_get(0).map_err(pe)?,
            }),
            None => Ok(Beat::Lost),
        }
    }

    async fn finish(&self, l: &Lease, end: &Finish) -> StoreResult<Option<u64>> {
        let sql = format!(
            "UPDATE jobs SET status = $4, result = $5, error = $6, progress = $7,
                progress_seq = CASE WHEN progress IS NOT DISTINCT FROM $7 THEN progress_seq ELSE seq + 1 END,
                seq = seq + 1, status_seq = seq + 1, finished_at_ms = $8, summary = $9,
                lease_owner = NULL, lease_expires_at = NULL
             WHERE {FENCE} RETURNING seq, pg_notify('{JOB_CHANNEL}', id || ':' || seq)::text"
        );
        let row = self
            .query_opt(
                &sql,
                &[
                    &l.id,
                    &(l.attempt as i32),
                    &l.owner,
                    &end.status.as_str(),
                    &end.result,
                    &end.error,
                    &progress_json(&end.progress),
                    &now_ms(),
                    &end.summary,
                ],
            )
            .await?;
        row.map(|r| r.try_get::<_, i64>(0).map(|s| s as u64).map_err(pe))
            .transpose()
    }

    async fn release(&self, l: &Lease) -> StoreResult<bool> {
        let sql = format!(
            "UPDATE jobs SET status = 'queued', attempts = attempts + 1, lease_owner = NULL,
                lease_expires_at = NULL, seq = seq + 1, status_seq = seq + 1 WHERE {FENCE}
             RETURNING pg_notify('{JOB_CHANNEL}', id || ':' || seq)::text, pg_notify('{QUEUE_CHANNEL}', 'q')::text"
        );
        Ok(self
            .query_opt(&sql, &[&l.id, &(l.attempt as i32), &l.owner])
            .await?
            .is_some())
    }

    async fn cancel(&self, id: &str) -> StoreResult<Option<Record>> {
        let sql = format!(
            "UPDATE jobs SET status = CASE WHEN status = 'queued' THEN 'cancelled' ELSE status END,
                cancel_requested = cancel_requested OR status = 'running',
                finished_at_ms = CASE WHEN status = 'queued' THEN $2 ELSE finished_at_ms END,
                seq = CASE WHEN status = 'queued' THEN seq + 1 ELSE seq END,
                status_seq = CASE WHEN status = 'queued' THEN seq + 1 ELSE status_seq END
             WHERE id = $1 RETURNING {}, pg_notify('{JOB_CHANNEL}', id || ':' || seq
                || CASE WHEN cancel_requested THEN ':cancel' ELSE '' END)::text",
            cols("")
        );
        self.query_opt(&sql, &[&id, &now_ms()])
            .await?
            .as_ref()
            .map(record)
            .transpose()
    }

    async fn reap(&self, max_attempts: u32) -> StoreResult<Vec<String>> {
        let sql = format!(
            "UPDATE jobs SET
                status = CASE WHEN cancel_requested THEN 'cancelled' WHEN attempts >= $1 THEN 'failed' ELSE 'queued' END,
                error = CASE WHEN cancel_requested THEN error WHEN attempts >= $1 THEN $2 ELSE error END,
                finished_at_ms = CASE WHEN cancel_requested OR attempts >= $1 THEN $3::float8 ELSE NULL END,
                attempts = CASE WHEN cancel_requested OR attempts >= $1 THEN attempts ELSE attempts + 1 END,
                lease_owner = NULL, lease_expires_at = NULL, seq = seq + 1, status_seq = seq + 1
             WHERE status = 'running' AND lease_expires_at < now()
             RETURNING id, pg_notify('{JOB_CHANNEL}', id || ':' || seq)::text, pg_notify('{QUEUE_CHANNEL}', 'q')::text"
        );
        let rows = self
            .query(&sql, &[&(max_attempts as i32), &LOST_TOO_OFTEN, &now_ms()])
            .await?;
        rows.iter().map(|r| r.try_get(0).map_err(pe)).collect()
    }

    async fn recover(&self) -> StoreResult<usize> {
        Ok(0)
    }

    async fn evict(&self, before_ms: f64) -> StoreResult<usize> {
        let rows = self
            .query("DELETE FROM jobs WHERE status IN ('succeeded', 'failed', 'cancelled') AND finished_at_ms < $1 RETURNING id", &[&before_ms])
            .await?;
        Ok(rows.len())
    }

    async fn counts(&self) -> StoreResult<Counts> {
        let rows = self
            .query("SELECT status, count(*) FROM jobs GROUP BY status", &[])
            .await?;
        let mut out = [0u64; 5];
        for r in rows {
            let s: String = r.try_get(0).map_err(pe)?;
            let n: i64 = r.try_get(1).map_err(pe)?;
            if let Some(s) = JobStatus::parse(&s) {
                out[status_index(s)] = n as u64;
            }
        }
        Ok(out)
    }

    async fn list(&self, q: &ListQuery) -> StoreResult<Vec<Record>> {
        let sql = list_sql(q.status.is_some());
        let ((hi, hi_id), lo) = list_bounds(q);
        let status = q.status.map(|s| s.as_str());
        let rows = self
            .query(
                &sql,
                &[&q.owner, &hi, &hi_id, &lo, &status, &(q.limit as i64)],
            )
            .await?;
        rows.iter().map(record).collect()
    }

    async fn healthy(&self, _bytes: usize) -> bool {
        let probe = async { self.query_opt("SELECT 1", &[]).await.is_ok() };
        tokio::time::timeout(CONNECT_TIMEOUT * 2, probe)
            .await
            .unwrap_or(false)
    }
}

pub use super::scratch::{
    create_scratch_database, drop_scratch_database, with_database, ScratchDb,
};
