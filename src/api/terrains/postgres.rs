//! Terrains in the PostgreSQL job database (`store = "postgres"`), shared by every replica:
//! migration `migrations/postgres/0002_terrains.sql` (which says why the file is a bytea and not a
//! large object). It uses the job store's connection pool; the trait is synchronous (its callers
//! are on the blocking pool, beside the DEM parser), so each call drives the async client with
//! [`tokio::runtime::Handle::block_on`] on that blocking thread.
//!
//! The quota: an insert runs in one transaction that first takes a transaction-scoped advisory
//! lock on the tenant, then counts the tenant's live bytes and writes; two replicas uploading for
//! the same tenant at once are serialized there, so together they cannot pass `terrain_quota_mb`.
//! Times (deletion, purge) are the database's clock, the same for every replica.

use super::{Inserted, StoreError, TerrainStore};
use deadpool_postgres::Pool;
use serde_json::Value;
use std::future::Future;
use tokio::runtime::Handle;

/// The PostgreSQL backend.
pub struct Postgres {
    pool: Pool,
    rt: Handle,
}

fn pe(e: impl std::fmt::Display) -> StoreError {
    StoreError(format!("PostgreSQL: {e}"))
}

fn parse(text: &str) -> Result<Value, StoreError> {
    serde_json::from_str(text).map_err(pe)
}

/// Namespace of the per-tenant advisory locks (mixed into the hash of the tenant name).
const QUOTA_LOCK_SEED: i64 = 0x7465_7272; // "terr"

impl Postgres {
    /// The backend over `pool` (whose database the job store has migrated), driven on `rt`.
    pub fn new(pool: Pool, rt: Handle) -> Self {
        Self { pool, rt }
    }

    /// Drives `f` to its end on this (blocking) thread.
    fn run<T>(&self, f: impl Future<Output = Result<T, StoreError>>) -> Result<T, StoreError> {
        self.rt.block_on(f)
    }

    fn one<T>(
        &self,
        sql: &'static str,
        p: &[&(dyn tokio_postgres::types::ToSql + Sync)],
        f: impl Fn(&tokio_postgres::Row) -> Result<T, StoreError>,
    ) -> Result<Option<T>, StoreError> {
        self.run(async {
            let c = self.pool.get().await.map_err(pe)?;
            let st = c.prepare_cached(sql).await.map_err(pe)?;
            c.query_opt(&st, p)
                .await
                .map_err(pe)?
                .as_ref()
                .map(f)
                .transpose()
        })
    }
}

impl TerrainStore for Postgres {
    fn insert(
        &self,
        owner: &str,
        id: &str,
        meta: &Value,
        file: &[u8],
        quota_bytes: u64,
    ) -> Result<Inserted, StoreError> {
        let meta = meta.to_string();
        let (bytes, quota) = (file.len() as i64, quota_bytes as i64);
        self.run(async {
                let mut c = self.pool.get().await.map_err(pe)?;
                let tx = c.transaction().await.map_err(pe)?;
                tx.execute(
                    "SELECT pg_advisory_xact_lock(hashtextextended($1, $2))",
                    &[&owner, &QUOTA_LOCK_SEED],
                )
                .await
                .map_err(pe)?;
                let r = tx
                    .query_one(
                        "SELECT count(*) FILTER (WHERE id = $2), coalesce(sum(bytes), 0)::bigint
                         FROM terrains WHERE owner = $1 AND deleted_at IS NULL",
                        &[&owner, &id],
                    )
                    .await
                    .map_err(pe)?;
                let (live, used): (i64, i64) = (r.get(0), r.get(1));
                if live > 0 {
                    return Ok(Inserted::Exists);
                }
                if quota > 0 && used + bytes > quota {
                    return Ok(Inserted::OverQuota { used: used as u64 });
                }
                tx.execute(
                    "INSERT INTO terrains (owner, id, meta, file, bytes) VALUES ($1, $2, $3, $4, $5)
                     ON CONFLICT (owner, id) DO UPDATE SET meta = excluded.meta, file = excluded.file,
                        bytes = excluded.bytes, upload_seq = nextval('terrains_upload_seq'),
                        created_at = now(), deleted_at = NULL",
                    &[&owner, &id, &meta, &file, &bytes],
                )
                .await
                .map_err(pe)?;
                tx.commit().await.map_err(pe)?;
                Ok(Inserted::Created)
        })
    }

    fn meta(&self, owner: &str, id: &str) -> Result<Option<Value>, StoreError> {
        self.one(
            "SELECT meta FROM terrains WHERE owner = $1 AND id = $2 AND deleted_at IS NULL",
            &[&owner, &id],
            |r| parse(r.try_get(0).map_err(pe)?),
        )
    }

    fn file(&self, owner: &str, id: &str) -> Result<Option<Vec<u8>>, StoreError> {
        self.one(
            "SELECT file FROM terrains WHERE owner = $1 AND id = $2 AND deleted_at IS NULL",
            &[&owner, &id],
            |r| r.try_get(0).map_err(pe),
        )
    }

    fn list(&self, owner: &str) -> Result<Vec<Value>, StoreError> {
        self.run(async {
                let c = self.pool.get().await.map_err(pe)?;
                let rows = c
                    .query(
                        "SELECT meta FROM terrains WHERE owner = $1 AND deleted_at IS NULL ORDER BY upload_seq",
                        &[&owner],
                    )
                    .await
                    .map_err(pe)?;
                rows.iter()
                    .map(|r| parse(r.try_get(0).map_err(pe)?))
                    .collect()
        })
    }

    fn delete(&self, owner: &str, id: &str, keep_ms: u64) -> Result<bool, StoreError> {
        let keep_s = keep_ms as f64 / 1e3;
        self.run(async {
                let c = self.pool.get().await.map_err(pe)?;
                c.execute(
                    "DELETE FROM terrains WHERE deleted_at < now() - make_interval(secs => $1)",
                    &[&keep_s],
                )
                .await
                .map_err(pe)?;
                let n = c
                    .execute(
                        "UPDATE terrains SET deleted_at = now() WHERE owner = $1 AND id = $2 AND deleted_at IS NULL",
                        &[&owner, &id],
                    )
                    .await
                    .map_err(pe)?;
                Ok(n == 1)
        })
    }

    fn file_any(&self, id: &str) -> Result<Option<(Value, Vec<u8>)>, StoreError> {
        self.one(
            "SELECT meta, file FROM terrains WHERE id = $1 ORDER BY deleted_at IS NOT NULL LIMIT 1",
            &[&id],
            |r| Ok((parse(r.try_get(0).map_err(pe)?)?, r.try_get(1).map_err(pe)?)),
        )
    }

    fn owner_bytes(&self, owner: &str) -> Result<u64, StoreError> {
        let n = self.one(
            "SELECT coalesce(sum(bytes), 0)::bigint FROM terrains WHERE owner = $1 AND deleted_at IS NULL",
            &[&owner],
            |r| r.try_get::<_, i64>(0).map_err(pe),
        )?;
        Ok(n.unwrap_or(0) as u64)
    }
}
