//! Where jobs live. In memory now; a persistent backend implements the same trait without touching
//! handlers or the queue.

use super::Job;
use std::collections::HashMap;
use std::sync::{Arc, RwLock};

/// A job store.
pub trait JobStore: Send + Sync {
    /// Adds a job.
    fn insert(&self, job: Arc<Job>);
    /// Looks a job up.
    fn get(&self, id: &str) -> Option<Arc<Job>>;
    /// Forgets a job.
    fn remove(&self, id: &str);
    /// All jobs.
    fn all(&self) -> Vec<Arc<Job>>;
}

/// Jobs in a hash map.
#[derive(Default)]
pub struct MemoryStore {
    jobs: RwLock<HashMap<String, Arc<Job>>>,
}

impl JobStore for MemoryStore {
    fn insert(&self, job: Arc<Job>) {
        self.jobs
            .write()
            .expect("store lock")
            .insert(job.id.clone(), job);
    }
    fn get(&self, id: &str) -> Option<Arc<Job>> {
        self.jobs.read().expect("store lock").get(id).cloned()
    }
    fn remove(&self, id: &str) {
        self.jobs.write().expect("store lock").remove(id);
    }
    fn all(&self) -> Vec<Arc<Job>> {
        self.jobs
            .read()
            .expect("store lock")
            .values()
            .cloned()
            .collect()
    }
}
