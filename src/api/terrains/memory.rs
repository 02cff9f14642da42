//! Terrains in memory (`store = "memory"`): gone with the process.

use super::{Inserted, StoreError, TerrainStore};
use serde_json::Value;
use std::collections::BTreeMap;
use std::sync::{Arc, Mutex};

/// One record: upload order, metadata, file, when it was deleted (ms since the epoch).
type Record = (u64, Value, Arc<Vec<u8>>, Option<u64>);

/// The upload counter and the records by (owner, id).
type Rows = (u64, BTreeMap<(String, String), Record>);

/// The in-memory backend.
#[derive(Default)]
pub struct Memory {
    rows: Mutex<Rows>,
}

impl Memory {
    fn with<T>(&self, f: impl FnOnce(&mut Rows) -> T) -> T {
        f(&mut self.rows.lock().unwrap_or_else(|p| p.into_inner()))
    }
}

fn live<'a>(
    m: &'a BTreeMap<(String, String), Record>,
    owner: &str,
    id: &str,
) -> Option<&'a Record> {
    m.get(&key(owner, id)).filter(|r| r.3.is_none())
}

fn key(owner: &str, id: &str) -> (String, String) {
    (owner.to_string(), id.to_string())
}

impl TerrainStore for Memory {
    fn insert(
        &self,
        owner: &str,
        id: &str,
        meta: &Value,
        file: &[u8],
        quota_bytes: u64,
    ) -> Result<Inserted, StoreError> {
        Ok(self.with(|(seq, m)| {
            if live(m, owner, id).is_some() {
                return Inserted::Exists;
            }
            let used = live_bytes(m, owner);
            if quota_bytes > 0 && used + file.len() as u64 > quota_bytes {
                return Inserted::OverQuota { used };
            }
            *seq += 1;
            let r = (*seq, meta.clone(), Arc::new(file.to_vec()), None);
            m.insert(key(owner, id), r);
            Inserted::Created
        }))
    }

    fn meta(&self, owner: &str, id: &str) -> Result<Option<Value>, StoreError> {
        Ok(self.with(|(_, m)| live(m, owner, id).map(|r| r.1.clone())))
    }

    fn file(&self, owner: &str, id: &str) -> Result<Option<Vec<u8>>, StoreError> {
        Ok(self.with(|(_, m)| live(m, owner, id).map(|r| r.2.to_vec())))
    }

    fn list(&self, owner: &str) -> Result<Vec<Value>, StoreError> {
        Ok(self.with(|(_, m)| {
            let mut rows: Vec<&Record> = m
                .iter()
                .filter(|((o, _), r)| o == owner && r.3.is_none())
                .map(|(_, r)| r)
                .collect();
            rows.sort_by_key(|r| r.0);
            rows.into_iter().map(|r| r.1.clone()).collect()
        }))
    }

    fn delete(&self, owner: &str, id: &str, keep_ms: u64) -> Result<bool, StoreError> {
        let now = super::now_ms();
        Ok(self.with(|(_, m)| {
            m.retain(|_, r| r.3.is_none_or(|d| d + keep_ms >= now));
            match m.get_mut(&key(owner, id)) {
                Some(r) if r.3.is_none() => {
                    r.3 = Some(now);
                    true
                }
                _ => false,
            }
        }))
    }

    fn file_any(&self, id: &str) -> Result<Option<(Value, Vec<u8>)>, StoreError> {
        Ok(self.with(|(_, m)| {
            m.iter()
                .find(|((_, i), _)| i == id)
                .map(|(_, r)| (r.1.clone(), r.2.to_vec()))
        }))
    }

    fn owner_bytes(&self, owner: &str) -> Result<u64, StoreError> {
        Ok(self.with(|(_, m)| live_bytes(m, owner)))
    }
}

fn live_bytes(m: &BTreeMap<(String, String), Record>, owner: &str) -> u64 {
    m.iter()
        .filter(|((o, _), r)| o == owner && r.3.is_none())
        .map(|(_, r)| r.2.len() as u64)
        .sum()
}
