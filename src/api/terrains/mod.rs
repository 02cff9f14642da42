//! Stored terrains (`/v1/terrains`): DEM files uploaded once and planned over by id.
//!
//! A terrain is the uploaded file itself plus its metadata (see [`uavplan_core::terrain::raster::Metadata`]).
//! The id is the SHA-256 of the file (and of the `crs` given for an ASCII grid), so the same upload
//! gives the same id. Records belong to the tenant that uploaded them, exactly like jobs: another
//! tenant's terrain is a 404. Backends implement [`TerrainStore`] — [`memory::Memory`],
//! [`sqlite::Sqlite`] (`<data_dir>/terrains.sqlite`, beside the job file) and [`postgres::Postgres`]
//! (the job database, shared by every replica: chosen whenever `store = "postgres"`) — and every
//! backend runs the one conformance suite in `conformance.rs`.
//!
//! The trait is synchronous on purpose: every call is made from the blocking pool, next to the
//! hashing and parsing of a DEM file, which must stay off the async workers anyway; the PostgreSQL
//! backend bridges to its async client there. The quota is checked by the store inside the insert
//! (atomically, under one lock per tenant), so replicas sharing one database cannot together
//! exceed it.
//!
//! Parsed rasters are kept in a small cache ([`Terrains::raster`]), so planning over a stored
//! terrain does not parse its file again for every job.

#[cfg(test)]
mod conformance;
pub mod memory;
pub mod postgres;
pub mod sqlite;

use serde_json::Value;
use std::collections::VecDeque;
use std::sync::{Arc, Mutex};
use uavplan_core::dem::{read_dem, Crs, DemError, ReadOptions};
use uavplan_core::terrain::Raster;

/// A store failure (disk full, file locked, I/O).
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
#[error("terrain store: {0}")]
pub struct StoreError(pub String);

/// What an insert did.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Inserted {
    /// A new record.
    Created,
    /// `owner` already has this id (nothing written).
    Exists,
    /// The file would take `owner` past the quota (nothing written); `used` bytes are kept now.
    OverQuota {
        /// Bytes of `owner`'s live terrains.
        used: u64,
    },
}

/// Where terrain files and their metadata are kept. `owner` is the tenant ("" with auth off).
/// Blocking: call from a blocking thread (`spawn_blocking`), never from an async task.
pub trait TerrainStore: Send + Sync {
    /// Keeps a new record unless `owner` already has `id`, or unless the bytes of `owner`'s live
    /// terrains plus this file would pass `quota_bytes` (0 = no limit). Check and write are one
    /// atomic step for every writer of the store (other replicas included).
    fn insert(
        &self,
        owner: &str,
        id: &str,
        meta: &Value,
        file: &[u8],
        quota_bytes: u64,
    ) -> Result<Inserted, StoreError>;
    /// The metadata of `owner`'s terrain `id`.
    fn meta(&self, owner: &str, id: &str) -> Result<Option<Value>, StoreError>;
    /// The file of `owner`'s terrain `id`.
    fn file(&self, owner: &str, id: &str) -> Result<Option<Vec<u8>>, StoreError>;
    /// The metadata of all of `owner`'s terrains, oldest first.
    fn list(&self, owner: &str) -> Result<Vec<Value>, StoreError>;
    /// Deletes `owner`'s terrain `id` for the tenant (false when there was none): it leaves `meta`,
    /// `list`, `owner_bytes` and new plans at once, but its file stays readable through
    /// [`TerrainStore::file_any`] for `keep_ms`, so that jobs planned over it stay readable until
    /// they expire. Files deleted longer ago than that are purged.
    fn delete(&self, owner: &str, id: &str, keep_ms: u64) -> Result<bool, StoreError>;
    /// The metadata and file of terrain `id` of any tenant, deleted or not (ids are content
    /// hashes, so every copy is the same file): how accepted jobs find their terrain again.
    fn file_any(&self, id: &str) -> Result<Option<(Value, Vec<u8>)>, StoreError>;
    /// Bytes of all of `owner`'s live files (what the quota counts).
    fn owner_bytes(&self, owner: &str) -> Result<u64, StoreError>;
}

/// Limits of uploads.
#[derive(Clone, Copy, Debug)]
pub struct UploadLimits {
    /// Largest file and raster (`max_terrain_bytes`, `max_terrain_nodes`).
    pub dem: uavplan_core::dem::Limits,
    /// Most bytes of files one tenant may keep (`terrain_quota_mb`; 0 = no limit).
    pub quota_bytes: u64,
}

/// Why an upload or a lookup failed.
#[derive(Debug, thiserror::Error)]
pub enum TerrainError {
    /// The file does not parse, or breaks a size limit.
    #[error(transparent)]
    Dem(#[from] DemError),
    /// `crs` is not a supported `EPSG:NNNN`.
    #[error("{0}")]
    BadCrs(DemError),
    /// The tenant's `terrain_quota_mb` would be exceeded.
    #[error("{0}")]
    Quota(String),
    /// The store failed.
    #[error(transparent)]
    Store(#[from] StoreError),
}

/// Milliseconds since the Unix epoch.
pub(crate) fn now_ms() -> u64 {
    std::time::SystemTime::now()
        .duration_since(std::time::UNIX_EPOCH)
        .map_or(0, |d| d.as_millis() as u64)
}

/// Rasters parsed at most, kept in memory.
const CACHE_ENTRIES: usize = 4;

/// A parsed raster: terrain id (a content hash: every copy is the same file), ceiling bits, raster.
type CacheEntry = (String, u64, Arc<Raster>);

/// The terrain service: a store, upload limits and the raster cache.
pub struct Terrains {
    store: Arc<dyn TerrainStore>,
    limits: UploadLimits,
    /// How long a deleted terrain's file stays readable for the jobs over it (`job_ttl_s`).
    keep_deleted_ms: u64,
    cache: Mutex<VecDeque<CacheEntry>>,
}

/// The outcome of an upload: the record, and whether it was new.
pub struct Upload {
    /// Metadata as stored.
    pub meta: Value,
    /// False when the same file was uploaded before (same id, same record).
    pub created: bool,
}

impl Terrains {
    /// The service over `store`.
    pub fn new(store: Arc<dyn TerrainStore>, limits: UploadLimits, keep_deleted_ms: u64) -> Self {
        Self {
            store,
            limits,
            keep_deleted_ms,
            cache: Mutex::new(VecDeque::new()),
        }
    }

    /// Upload limits in force.
    pub fn limits(&self) -> UploadLimits {
        self.limits
    }

    /// Parses and keeps `file` for `owner` (blocking: call from a blocking thread).
    pub fn upload(
        &self,
        owner: &str,
        file: &[u8],
        crs: Option<&str>,
    ) -> Result<Upload, TerrainError> {
        let parsed_crs = crs
            .map(Crs::parse)
            .transpose()
            .map_err(TerrainError::BadCrs)?;
        let id = uavplan_core::dem::content_id(file, parsed_crs);
        if let Some(meta) = self.store.meta(owner, &id)? {
            return Ok(Upload {
                meta,
                created: false,
            });
        }
        let (meta, raster) = describe(file, parsed_crs, &self.limits.dem)?;
        let quota = self.limits.quota_bytes;
        match self.store.insert(owner, &id, &meta, file, quota)? {
            Inserted::Created => {
                // The raster just parsed is the one the first plan over it would parse again (same
                // file, the default ceiling): keep it.
                self.remember(&id, u64::MAX, raster);
                Ok(Upload {
                    meta,
                    created: true,
                })
            }
            Inserted::Exists => Ok(Upload {
                meta: self.store.meta(owner, &id)?.unwrap_or(meta),
                created: false,
            }),
            Inserted::OverQuota { used } => Err(TerrainError::Quota(format!(
                "this tenant keeps {used} bytes of terrains; {} more would exceed terrain_quota_mb = {} (delete terrains to make room)",
                file.len(),
                quota >> 20
            ))),
        }
    }

    /// The store.
    pub fn store(&self) -> &dyn TerrainStore {
        self.store.as_ref()
    }

    /// Deletes a terrain and drops it from the cache.
    pub fn delete(&self, owner: &str, id: &str) -> Result<bool, StoreError> {
        self.lock_cache().retain(|(i, _, _)| i != id);
        self.store.delete(owner, id, self.keep_deleted_ms)
    }

    /// `owner`'s terrain `id` as a raster under the box ceiling `ceiling_m` (None:
    /// [`DEFAULT_HEADROOM_M`] above its highest point), parsed once and then cached (blocking). None
    /// when there is no such terrain. With an owner the store is asked every time whether the
    /// record is still live (another replica may have deleted it); only the parse is cached.
    pub fn raster(
        &self,
        owner: Option<&str>,
        id: &str,
        ceiling_m: Option<f64>,
    ) -> Result<Option<Arc<Raster>>, TerrainError> {
        let key = ceiling_m.map_or(u64::MAX, f64::to_bits);
        let live = match owner {
            Some(o) => match self.store.meta(o, id)? {
                Some(meta) => Some(meta),
                None => return Ok(None),
            },
            None => None,
        };
        if let Some(r) = self.cached(id, key) {
            return Ok(Some(r));
        }
        let found = match (owner, live) {
            (Some(o), Some(meta)) => self.store.file(o, id)?.map(|f| (meta, f)),
            _ => self.store.file_any(id)?,
        };
        let Some((meta, file)) = found else {
            return Ok(None);
        };
        let top = meta["height_range_m"][1].as_f64().unwrap_or(0.0);
        let ceiling_m = ceiling_m.unwrap_or(top + DEFAULT_HEADROOM_M);
        let crs = meta
            .get("crs")
            .and_then(Value::as_str)
            .map(Crs::parse)
            .transpose()?;
        let crs = crs.filter(|_| meta.get("format").and_then(Value::as_str) == Some("esri_ascii"));
        let opts = ReadOptions {
            limits: self.limits.dem,
            crs,
        };
        let raster = Arc::new(Raster::new(read_dem(&file, &opts)?, ceiling_m)?);
        self.remember(id, key, raster.clone());
        Ok(Some(raster))
    }

    fn remember(&self, id: &str, key: u64, raster: Arc<Raster>) {
        let mut cache = self.lock_cache();
        cache.retain(|(i, k, _)| !(i == id && *k == key));
        if cache.len() >= CACHE_ENTRIES {
            cache.pop_front();
        }
        cache.push_back((id.into(), key, raster));
    }

    fn cached(&self, id: &str, key: u64) -> Option<Arc<Raster>> {
        let cache = self.lock_cache();
        cache
            .iter()
            .find(|(i, k, _)| i == id && *k == key)
            .map(|(_, _, r)| r.clone())
    }

    fn lock_cache(&self) -> std::sync::MutexGuard<'_, VecDeque<CacheEntry>> {
        self.cache.lock().unwrap_or_else(|p| p.into_inner())
    }
}

/// The stored terrains of one tenant (`owner`, "" with auth off), as the request parser looks them
/// up (blocking). `owner: None` finds a terrain of any tenant, deleted or not: for jobs already
/// accepted, whose terrain was checked at submit.
pub struct TenantTerrains<'a> {
    /// The service.
    pub terrains: &'a Terrains,
    /// The tenant, or None for accepted jobs.
    pub owner: Option<&'a str>,
}

impl uavplan_planner::scenario::TerrainLookup for TenantTerrains<'_> {
    fn raster(&self, id: &str, max_altitude_m: Option<f64>) -> Result<Arc<Raster>, String> {
        match self.terrains.raster(self.owner, id, max_altitude_m) {
            Ok(Some(r)) => Ok(r),
            Ok(None) => Err(format!(
                "no stored terrain {id} for this tenant (upload it with POST /v1/terrains)"
            )),
            Err(e) => Err(format!("stored terrain {id}: {e}")),
        }
    }
}

/// Reads `file` and describes it (the record's metadata; its `id` is the upload's), with its raster
/// under the default ceiling.
fn describe(
    file: &[u8],
    crs: Option<Crs>,
    limits: &uavplan_core::dem::Limits,
) -> Result<(Value, Arc<Raster>), TerrainError> {
    let opts = ReadOptions {
        limits: *limits,
        crs,
    };
    let dem = read_dem(file, &opts)?;
    let ceiling = dem.height_range()[1] + DEFAULT_HEADROOM_M;
    let raster = Raster::new(dem, ceiling)?;
    let meta = serde_json::to_value(raster.metadata())
        .map_err(|e| TerrainError::Store(StoreError(e.to_string())))?;
    Ok((meta, Arc::new(raster)))
}

/// Default box ceiling over a stored terrain: this much above its highest point (m), unless the
/// request's `terrain.max_altitude_m` says otherwise.
pub const DEFAULT_HEADROOM_M: f64 = 1000.0;

#[cfg(test)]
mod tests {
    use super::*;

    fn service() -> Terrains {
        let limits = UploadLimits {
            dem: uavplan_core::dem::Limits::default(),
            quota_bytes: 0,
        };
        Terrains::new(Arc::new(memory::Memory::default()), limits, 0)
    }

    const GRID: &str =
        "ncols 3\nnrows 3\nxllcorner 0\nyllcorner 0\ncellsize 10\n1 2 3\n4 5 6\n7 8 9\n";

    #[test]
    fn the_first_plan_after_an_upload_uses_the_raster_the_upload_parsed() {
        let t = service();
        let up = t.upload("a", GRID.as_bytes(), None).unwrap();
        let id = up.meta["id"].as_str().unwrap().to_string();
        let first = t.raster(Some("a"), &id, None).unwrap().unwrap();
        let again = t.raster(Some("a"), &id, None).unwrap().unwrap();
        let worker = t.raster(None, &id, None).unwrap().unwrap();
        assert!(Arc::ptr_eq(&first, &again) && Arc::ptr_eq(&first, &worker));
        // another ceiling is another raster, parsed from the stored file
        let other = t.raster(Some("a"), &id, Some(500.0)).unwrap().unwrap();
        assert!(!Arc::ptr_eq(&first, &other));
        assert_eq!(
            first.metadata().height_range_m,
            other.metadata().height_range_m
        );
    }
}
