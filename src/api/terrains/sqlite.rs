//! Terrains in an SQLite file, `<data_dir>/terrains.sqlite` (beside the job file, same directory,
//! same backup rules): one connection behind a mutex, WAL mode, schema versioned by
//! `PRAGMA user_version`. Files are kept as BLOBs.

use super::{Inserted, StoreError, TerrainStore};
use rusqlite::{params, Connection, OptionalExtension, Transaction, TransactionBehavior};
use serde_json::Value;
use std::path::Path;
use std::sync::Mutex;

/// Migrations, in order; `user_version` is the number applied.
const MIGRATIONS: &[&str] = &[
    "CREATE TABLE terrains (
        owner TEXT NOT NULL,
        id TEXT NOT NULL,
        meta TEXT NOT NULL,
        file BLOB NOT NULL,
        bytes INTEGER NOT NULL,
        created_at_ms INTEGER NOT NULL,
        PRIMARY KEY (owner, id)
    );",
    // 2: deletion keeps the file for the jobs over it until they expire.
    "ALTER TABLE terrains ADD COLUMN deleted_at_ms INTEGER;",
];

/// The SQLite backend.
pub struct Sqlite {
    conn: Mutex<Connection>,
}

fn err(e: impl std::fmt::Display) -> StoreError {
    StoreError(e.to_string())
}

impl Sqlite {
    /// Opens (creating if needed) `dir/terrains.sqlite` and applies pending migrations.
    pub fn open(dir: &Path) -> Result<Self, StoreError> {
        std::fs::create_dir_all(dir)
            .map_err(|e| err(format!("data directory {}: {e}", dir.display())))?;
        let conn = Connection::open(dir.join("terrains.sqlite")).map_err(err)?;
        conn.busy_timeout(std::time::Duration::from_millis(500))
            .map_err(err)?;
        conn.pragma_update(None, "journal_mode", "WAL")
            .map_err(err)?;
        let version: usize = conn
            .pragma_query_value(None, "user_version", |r| r.get(0))
            .map_err(err)?;
        for (i, m) in MIGRATIONS.iter().enumerate().skip(version) {
            let sql = format!("BEGIN; {m} PRAGMA user_version = {}; COMMIT;", i + 1);
            conn.execute_batch(&sql).map_err(err)?;
        }
        Ok(Self {
            conn: Mutex::new(conn),
        })
    }

    fn with<T>(&self, f: impl FnOnce(&Connection) -> rusqlite::Result<T>) -> Result<T, StoreError> {
        f(&self.conn.lock().unwrap_or_else(|p| p.into_inner())).map_err(err)
    }
}

fn now_ms() -> i64 {
    super::now_ms() as i64
}

fn parse(text: String) -> rusqlite::Result<Value> {
    serde_json::from_str(&text).map_err(|e| rusqlite::Error::ToSqlConversionFailure(Box::new(e)))
}

impl TerrainStore for Sqlite {
    fn insert(
        &self,
        owner: &str,
        id: &str,
        meta: &Value,
        file: &[u8],
        quota_bytes: u64,
    ) -> Result<Inserted, StoreError> {
        self.with(|c| {
            // IMMEDIATE: the write lock is taken before the quota is counted, so another process
            // on the same file cannot slip an upload in between.
            let tx = Transaction::new_unchecked(c, TransactionBehavior::Immediate)?;
            let (live, used): (i64, i64) = tx.query_row(
                "SELECT count(*) FILTER (WHERE id = ?2), coalesce(sum(bytes), 0) FROM terrains
                 WHERE owner = ?1 AND deleted_at_ms IS NULL",
                params![owner, id],
                |r| Ok((r.get(0)?, r.get(1)?)),
            )?;
            if live > 0 {
                return Ok(Inserted::Exists);
            }
            let used = used as u64;
            if quota_bytes > 0 && used + file.len() as u64 > quota_bytes {
                return Ok(Inserted::OverQuota { used });
            }
            tx.execute(
                "INSERT INTO terrains (owner, id, meta, file, bytes, created_at_ms) VALUES (?1, ?2, ?3, ?4, ?5, ?6)
                 ON CONFLICT (owner, id) DO UPDATE SET meta = ?3, file = ?4, bytes = ?5, created_at_ms = ?6,
                 deleted_at_ms = NULL",
                params![owner, id, meta.to_string(), file, file.len() as i64, now_ms()],
            )?;
            tx.commit()?;
            Ok(Inserted::Created)
        })
    }

    fn meta(&self, owner: &str, id: &str) -> Result<Option<Value>, StoreError> {
        let text: Option<String> = self.with(|c| {
            c.query_row(
                "SELECT meta FROM terrains WHERE owner = ?1 AND id = ?2 AND deleted_at_ms IS NULL",
                params![owner, id],
                |r| r.get(0),
            )
            .optional()
        })?;
        text.map(|t| serde_json::from_str(&t).map_err(err))
            .transpose()
    }

    fn file(&self, owner: &str, id: &str) -> Result<Option<Vec<u8>>, StoreError> {
        self.with(|c| {
            c.query_row(
                "SELECT file FROM terrains WHERE owner = ?1 AND id = ?2 AND deleted_at_ms IS NULL",
                params![owner, id],
                |r| r.get(0),
            )
            .optional()
        })
    }

    fn list(&self, owner: &str) -> Result<Vec<Value>, StoreError> {
        self.with(|c| {
            let mut q = c.prepare(
                "SELECT meta FROM terrains WHERE owner = ?1 AND deleted_at_ms IS NULL ORDER BY created_at_ms, rowid",
            )?;
            let rows = q.query_map(params![owner], |r| parse(r.get(0)?))?;
            rows.collect()
        })
    }

    fn delete(&self, owner: &str, id: &str, keep_ms: u64) -> Result<bool, StoreError> {
        let now = now_ms();
        let n = self.with(|c| {
            c.execute(
                "DELETE FROM terrains WHERE deleted_at_ms < ?1",
                params![now - keep_ms as i64],
            )?;
            c.execute(
                "UPDATE terrains SET deleted_at_ms = ?3 WHERE owner = ?1 AND id = ?2 AND deleted_at_ms IS NULL",
                params![owner, id, now],
            )
        })?;
        Ok(n == 1)
    }

    fn file_any(&self, id: &str) -> Result<Option<(Value, Vec<u8>)>, StoreError> {
        let row: Option<(String, Vec<u8>)> = self.with(|c| {
            c.query_row(
                "SELECT meta, file FROM terrains WHERE id = ?1 LIMIT 1",
                params![id],
                |r| Ok((r.get(0)?, r.get(1)?)),
            )
            .optional()
        })?;
        row.map(|(m, f)| Ok((serde_json::from_str(&m).map_err(err)?, f)))
            .transpose()
    }

    fn owner_bytes(&self, owner: &str) -> Result<u64, StoreError> {
        let n: i64 = self.with(|c| {
            c.query_row(
                "SELECT coalesce(sum(bytes), 0) FROM terrains WHERE owner = ?1 AND deleted_at_ms IS NULL",
                params![owner],
                |r| r.get(0),
            )
        })?;
        Ok(n as u64)
    }
}
