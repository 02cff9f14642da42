//! Terrains in memory (`store = "memory"`): gone with the process.

use super::{StoreError, TerrainStore};
use serde_json::Value;
use std::collections::BTreeMap;
use std::sync::{Arc, Mutex};

/// One record: upload order, metadata, file.
type Record = (u64, Value, Arc<Vec<u8>>);

/// The in-memory backend.
#[derive(Default)]
pub struct Memory {
    rows: Mutex<(u64, BTreeMap<(String, String), Record>)>,
}

impl Memory {
    fn with<T>(&self, f: impl FnOnce(&mut (u64, BTreeMap<(String, String), Record>)) -> T) -> T {
        f(&mut self.rows.lock().unwrap_or_else(|p| p.into_inner()))
    }
}

fn key(owner: &str, id: &str) -> (String, String) {
    (owner.to_string(), id.to_string())
}

impl TerrainStore for Memory {
    fn insert(&self, owner: &str, id: &str, meta: &Value, file: &[u8]) -> Result<bool, StoreError> {
        Ok(self.with(|(seq, m)| {
            if m.contains_key(&key(owner, id)) {
                return false;
            }
            *seq += 1;
            m.insert(
                key(owner, id),
                (*seq, meta.clone(), Arc::new(file.to_vec())),
            );
            true
        }))
    }

    fn meta(&self, owner: &str, id: &str) -> Result<Option<Value>, StoreError> {
        Ok(self.with(|(_, m)| m.get(&key(owner, id)).map(|r| r.1.clone())))
    }

    fn file(&self, owner: &str, id: &str) -> Result<Option<Vec<u8>>, StoreError> {
        Ok(self.with(|(_, m)| m.get(&key(owner, id)).map(|r| r.2.to_vec())))
    }

    fn list(&self, owner: &str) -> Result<Vec<Value>, StoreError> {
        Ok(self.with(|(_, m)| {
            let mut rows: Vec<&Record> = m
                .iter()
                .filter(|((o, _), _)| o == owner)
                .map(|(_, r)| r)
                .collect();
            rows.sort_by_key(|r| r.0);
            rows.into_iter().map(|r| r.1.clone()).collect()
        }))
    }

    fn delete(&self, owner: &str, id: &str) -> Result<bool, StoreError> {
        Ok(self.with(|(_, m)| m.remove(&key(owner, id)).is_some()))
    }

    fn owner_bytes(&self, owner: &str) -> Result<u64, StoreError> {
        Ok(self.with(|(_, m)| {
            m.iter()
                .filter(|((o, _), _)| o == owner)
                .map(|(_, r)| r.2.len() as u64)
                .sum()
        }))
    }
}
