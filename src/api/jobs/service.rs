//! [`Jobs`]: the job service of one replica. Submits, reads and cancels go to the store (the source
//! of truth); this replica keeps only the cancel flags of the attempts it runs, parsed requests (a
//! cache), and the wake-ups of its event streams ([`super::hub`]).

use super::hub::Hub;
use super::store::{now_ms, Counts, Inserted, JobStore, NewJob, StoreError};
use super::{runner, Job, JobStatus, Progress};
use crate::api::auth::Caller;
use crate::api::config::Settings;
use crate::api::error::ApiError;
use crate::api::metrics::Metrics;
use std::collections::HashMap;
use std::sync::atomic::{AtomicBool, AtomicUsize, Ordering};
use std::sync::{Arc, Mutex};
use std::time::Duration;
use tokio::sync::watch;
use uavplan_planner::scenario::PlanSpec;

/// Parsed requests kept at most (a request is parsed once per replica, not once per read).
const SPEC_CACHE: usize = 512;

/// The job service.
pub struct Jobs {
    pub(super) store: Arc<dyn JobStore>,
    settings: Settings,
    /// This replica's id: the lease owner of the attempts it runs.
    pub(super) worker_id: String,
    pub(super) hub: Arc<Hub>,
    /// Running jobs per tenant on this replica, for `max_running_per_tenant`.
    pub(super) tenants: super::tenants::TenantSlots,
    /// PostgreSQL connection settings for the LISTEN connection (None: a local store).
    listen: Option<tokio_postgres::Config>,
    specs: Mutex<HashMap<String, Arc<PlanSpec>>>,
    /// Stored terrains, for requests over `terrain.kind = "stored"`.
    terrains: std::sync::OnceLock<Arc<crate::api::terrains::Terrains>>,
    worker_count: usize,
    /// Claims in flight: a claimed job becomes visible as running in the store before this replica
    /// registers it, so a drain waits for these too.
    pub(super) claiming: AtomicUsize,
    draining: AtomicBool,
    shutdown: watch::Sender<bool>,
    /// False after a store error, until a probe shows the store takes writes again (readiness).
    store_ok: AtomicBool,
    /// Size of the largest job a full store refused (the readiness probe writes as much).
    failed_bytes: AtomicUsize,
    /// Service metrics.
    pub metrics: Arc<Metrics>,
}

fn unavailable(detail: impl Into<String>, retry_after_s: u64) -> ApiError {
    ApiError::Unavailable {
        detail: detail.into(),
        retry_after_s,
    }
}

/// Caps the planner's wall-clock budget at `job_timeout_s`.
fn clamp_budget(job_timeout_s: f64, spec: &mut PlanSpec) {
    let limit = Duration::from_secs_f64(job_timeout_s);
    spec.planner.max_duration = Some(spec.planner.max_duration.map_or(limit, |d| d.min(limit)));
}

/// Parses a stored request into its problem again (blocking: it may read a stored DEM).
fn parse_stored(
    request: &str,
    limits: &uavplan_planner::scenario::Limits,
    terrains: Option<&crate::api::terrains::Terrains>,
    job_timeout_s: f64,
) -> Result<PlanSpec, String> {
    let req = uavplan_planner::scenario::parse_request(request).map_err(|e| e.to_string())?;
    let mut spec = match terrains {
        // The terrain was checked against the tenant at submit; any copy of its id is the same file.
        Some(terrains) => req.into_spec_with(
            limits,
            &crate::api::terrains::TenantTerrains {
                terrains,
                owner: None,
            },
        ),
        None => req.into_spec(limits),
    }
    .map_err(|r| format!("{:?}", r.errors))?;
    clamp_budget(job_timeout_s, &mut spec);
    Ok(spec)
}

pub(super) fn store_down() -> ApiError {
    unavailable(
        "the job store is unavailable (database unreachable, disk full or locked); retry later",
        5,
    )
}

impl Jobs {
    /// A job service over `store`; `listen` = PostgreSQL settings for change notifications.
    pub fn new(
        settings: Settings,
        store: Arc<dyn JobStore>,
        listen: Option<tokio_postgres::Config>,
        metrics: Arc<Metrics>,
    ) -> Arc<Self> {
        let (shutdown, _) = watch::channel(false);
        Arc::new(Self {
            store,
            worker_count: settings.worker_count(),
            tenants: super::tenants::TenantSlots::new(settings.running_per_tenant()),
            settings,
            worker_id: format!("{}-{}", std::process::id(), uuid::Uuid::new_v4()),
            hub: Arc::new(Hub::default()),
            listen,
            specs: Mutex::default(),
            terrains: std::sync::OnceLock::new(),
            claiming: AtomicUsize::new(0),
            draining: AtomicBool::new(false),
            shutdown,
            store_ok: AtomicBool::new(true),
            failed_bytes: AtomicUsize::new(0),
            metrics,
        })
    }

    /// Where requests over stored terrains find them (set once, when the state is built).
    pub fn set_terrains(&self, terrains: Arc<crate::api::terrains::Terrains>) {
        let _ = self.terrains.set(terrains);
    }

    /// Starts this replica's workers, reaper, evictor and (with PostgreSQL) the change listener.
    pub fn start(self: &Arc<Self>) -> Vec<tokio::task::JoinHandle<()>> {
        let mut tasks: Vec<_> = (0..self.worker_count)
            .map(|_| tokio::spawn(runner::worker_loop(self.clone())))
            .collect();
        tasks.push(tokio::spawn(runner::housekeeping(self.clone())));
        if let Some(c) = &self.listen {
            tasks.push(super::hub::spawn_listener(self.hub.clone(), c.clone()));
        }
        tasks
    }

    /// Settings in force.
    pub fn settings(&self) -> &Settings {
        &self.settings
    }
    /// Lease of a claimed attempt.
    pub fn lease(&self) -> Duration {
        Duration::from_secs_f64(self.settings.lease_s)
    }
    /// Jobs planning on this replica now.
    pub fn running(&self) -> usize {
        self.hub.local().len()
    }
    /// Worker slots of this replica.
    pub fn worker_count(&self) -> usize {
        self.worker_count
    }
    /// True after shutdown began.
    pub fn is_draining(&self) -> bool {
        self.draining.load(Ordering::SeqCst)
    }
    /// Wakes when shutdown begins (SSE streams end on it).
    pub fn shutdown_signal(&self) -> watch::Receiver<bool> {
        self.shutdown.subscribe()
    }
    /// A receiver that changes whenever job `id` may have changed (on any replica).
    pub fn subscribe(&self, id: &str) -> watch::Receiver<u64> {
        self.hub.subscribe(id)
    }
    /// Notifications received from other replicas.
    pub fn notifications_received(&self) -> u64 {
        self.hub.received.load(Ordering::Relaxed)
    }
    /// Store kind: `sqlite`, `memory` or `postgres`.
    pub fn store_kind(&self) -> &'static str {
        self.store.kind()
    }

    /// Records a store failure: logged as an error when the store was healthy until now, then at
    /// debug level until it recovers (an outage does not flood the log from every worker and stream).
    pub(super) fn store_failed(&self, what: &str, e: &StoreError, bytes: usize) {
        self.failed_bytes.fetch_max(bytes, Ordering::SeqCst);
        if self.store_ok.swap(false, Ordering::SeqCst) {
            tracing::error!(error = %e, "job store: {what} failed; answering 503 until it recovers");
        } else {
            tracing::debug!(error = %e, "job store: {what} failed");
        }
    }

    /// Readiness: false while the store is unreachable (PostgreSQL is probed every time), or after a
    /// failed write until a probe shows the store would take it (a retried submit would succeed).
    pub async fn store_ok(&self) -> bool {
        if self.store.kind() != "postgres" && self.store_ok.load(Ordering::SeqCst) {
            return true;
        }
        let ok = self
            .store
            .healthy(self.failed_bytes.load(Ordering::SeqCst))
            .await;
        if ok {
            self.failed_bytes.store(0, Ordering::SeqCst);
            if !self.store_ok.swap(true, Ordering::SeqCst) {
                tracing::info!("job store reachable again");
            }
        } else {
            self.store_ok.store(false, Ordering::SeqCst);
        }
        ok
    }

    /// The last known store health, without probing (metrics).
    pub fn store_ok_cached(&self) -> bool {
        self.store_ok.load(Ordering::SeqCst)
    }

    /// Size of the SQLite job file + WAL (None for other stores).
    pub fn store_bytes(&self) -> Option<u64> {
        self.store.file_bytes()
    }

    /// Jobs in the store by status (queued, running, succeeded, failed, cancelled).
    pub async fn counts(&self) -> Result<Counts, ApiError> {
        self.store.counts().await.map_err(|e| {
            self.store_failed("count", &e, 0);
            store_down()
        })
    }

    fn clamp_budget(&self, spec: &mut PlanSpec) {
        clamp_budget(self.settings.job_timeout_s, spec);
    }

    fn cache_spec(&self, id: &str, spec: Arc<PlanSpec>) {
        let mut m = self.specs.lock().expect("spec cache lock");
        if m.len() >= SPEC_CACHE {
            m.clear();
        }
        m.insert(id.to_string(), spec);
    }

    /// The validated problem of a stored request (cached). On a miss the request is parsed again on
    /// the blocking pool: over a stored terrain that reads and parses the DEM file (up to
    /// `max_terrain_bytes`), and a `grid` request carries up to 8 MiB of heights.
    pub(super) async fn spec_from_request(
        &self,
        id: &str,
        request: &str,
    ) -> Result<Arc<PlanSpec>, String> {
        if let Some(s) = self.specs.lock().expect("spec cache lock").get(id) {
            return Ok(s.clone());
        }
        let (limits, timeout_s) = (self.settings.limits(), self.settings.job_timeout_s);
        let terrains = self.terrains.get().cloned();
        let request = request.to_string();
        let spec = tokio::task::spawn_blocking(move || {
            parse_stored(&request, &limits, terrains.as_deref(), timeout_s)
        })
        .await
        .map_err(|e| format!("the request parser failed: {e}"))??;
        let spec = Arc::new(spec);
        self.cache_spec(id, spec.clone());
        Ok(spec)
    }

    /// The canonical request JSON a job was submitted with (None: no such job in the store).
    pub async fn request_of(&self, id: &str) -> Result<Option<String>, ApiError> {
        self.store.request(id).await.map_err(|_| store_down())
    }

    pub(super) async fn spec_of(&self, id: &str) -> Result<Option<Arc<PlanSpec>>, ApiError> {
        if let Some(s) = self.specs.lock().expect("spec cache lock").get(id) {
            return Ok(Some(s.clone()));
        }
        let Some(req) = self.store.request(id).await.map_err(|_| store_down())? else {
            return Ok(None);
        };
        self.spec_from_request(id, &req)
            .await
            .map(Some)
            .map_err(|e| {
                ApiError::Internal(format!("job {id}: stored request no longer valid: {e}"))
            })
    }

    /// Queues a validated job for `owner` (with an optional `Idempotency-Key` and the request's
    /// fingerprint: the same key with the same request returns the existing job, `true`; with another
    /// request it is refused). Refuses with 503 when the queue is full, the service is draining or
    /// the store cannot record it. `request` is the canonical request JSON (kept for re-runs).
    pub async fn submit_idempotent(
        &self,
        key: Option<(String, u64)>,
        mut spec: PlanSpec,
        request: String,
        owner: Option<String>,
    ) -> Result<(Job, bool), ApiError> {
        if self.is_draining() {
            return Err(unavailable(
                "the service is shutting down; retry on another instance",
                5,
            ));
        }
        self.clamp_budget(&mut spec);
        let new = NewJob {
            id: uuid::Uuid::new_v4().to_string(),
            owner,
            key: key.clone(),
            progress: Progress {
                of: spec.planner.iterations,
                ..Progress::default()
            },
            submitted_at_ms: now_ms(),
            request,
            label: (
                spec.planner.algorithm.algorithm.name().to_string(),
                spec.planner.seed,
            ),
        };
        let spec = Arc::new(spec);
        let cap = self.settings.queue_capacity;
        match self.store.insert(&new, cap).await {
            Ok(Inserted::New(rec)) => {
                self.store_ok.store(true, Ordering::SeqCst);
                self.metrics.submitted();
                self.cache_spec(&rec.id, spec.clone());
                self.hub.queue_changed();
                Ok((Job::from_record(rec, spec), false))
            }
            Ok(Inserted::Existing(rec)) => {
                let (k, fp) = key.unwrap_or_default();
                if rec.key.as_ref().map(|x| x.1) != Some(fp) {
                    return Err(ApiError::IdempotencyKeyReused(format!("Idempotency-Key {k:?} was used for a different request (job {}); use a new key for a new request", rec.id)));
                }
                Ok((Job::from_record(rec, spec), true))
            }
            Ok(Inserted::QueueFull) => Err(self.queue_full(cap)),
            Err(e) => {
                self.store_failed("insert", &e, new.request.len());
                Err(store_down())
            }
        }
    }

    fn queue_full(&self, cap: usize) -> ApiError {
        self.metrics.rejected("queue_full");
        let per_job = self.metrics.mean_run_s().max(0.05);
        let retry = ((cap as f64 * per_job / self.worker_count as f64).ceil() as u64).clamp(1, 300);
        unavailable(
            format!("the job queue is full (queue_capacity = {cap}); retry after {retry} s"),
            retry,
        )
    }

    /// The job with this id, as stored now, whoever owns it (event streams that checked already).
    pub async fn load(&self, id: &str) -> Result<Option<Job>, ApiError> {
        let rec = self.store.get(id).await.map_err(|e| {
            self.store_failed("read", &e, 0);
            store_down()
        })?;
        let Some(rec) = rec else { return Ok(None) };
        let Some(spec) = self.spec_of(id).await? else {
            return Ok(None);
        };
        Ok(Some(Job::from_record(rec, spec)))
    }

    /// The job with this id, if `caller` owns it (another tenant's job is as absent as a missing one).
    pub async fn get(&self, id: &str, caller: &Caller) -> Result<Option<Job>, ApiError> {
        Ok(self
            .load(id)
            .await?
            .filter(|j| caller.owns(j.owner.as_deref())))
    }

    /// Best-effort cancel of `caller`'s job, from any replica: a queued job ends at once; a running
    /// one within one iteration here, or within a heartbeat on another replica.
    pub async fn cancel(&self, id: &str, caller: &Caller) -> Result<Option<Job>, ApiError> {
        if self.get(id, caller).await?.is_none() {
            return Ok(None);
        }
        if let Some(flag) = self.hub.local().get(id) {
            flag.store(true, Ordering::SeqCst);
        }
        let rec = self.store.cancel(id).await.map_err(|e| {
            self.store_failed("cancel", &e, 0);
            store_down()
        })?;
        self.hub.changed(id);
        match rec {
            Some(r) => {
                let spec = self.spec_of(id).await?;
                Ok(spec.map(|s| Job::from_record(r, s)))
            }
            None => Ok(None),
        }
    }

    /// Waits up to `d` for job `id` to finish; returns it as it is then.
    pub async fn wait_done(&self, id: &str, d: Duration) -> Result<Option<Job>, ApiError> {
        let mut rx = self.subscribe(id);
        let deadline = tokio::time::Instant::now() + d;
        loop {
            rx.borrow_and_update();
            let job = self.load(id).await?;
            let done = job.as_ref().is_none_or(|j| j.state.status.is_terminal());
            if done || tokio::time::Instant::now() >= deadline {
                return Ok(job);
            }
            let _ = tokio::time::timeout_at(
                deadline.min(tokio::time::Instant::now() + Duration::from_secs(1)),
                rx.changed(),
            )
            .await;
        }
    }

    pub(super) fn local_started(&self, id: &str, cancel: Arc<AtomicBool>) {
        self.hub.local().insert(id.to_string(), cancel);
    }

    pub(super) fn local_finished(&self, id: &str) {
        self.hub.local().remove(id);
    }

    /// Removes finished jobs older than the configured time to live.
    pub async fn evict(&self) -> usize {
        let before = now_ms() - self.settings.job_ttl_s as f64 * 1e3;
        match self.store.evict(before).await {
            Ok(n) => {
                if n > 0 {
                    self.specs.lock().expect("spec cache lock").clear();
                    if let Err(e) = self.store.compact().await {
                        self.store_failed("compact", &e, 0);
                    }
                }
                n
            }
            Err(e) => {
                self.store_failed("evict", &e, 0);
                0
            }
        }
    }

    /// Shutdown: refuse new jobs, stop claiming, end event streams, give running jobs `grace` to
    /// finish, then cancel them (they go back to the queue for another replica or the next start)
    /// and wait for the workers to notice (within one iteration).
    pub async fn drain(&self, grace: Duration) {
        self.draining.store(true, Ordering::SeqCst);
        self.shutdown.send_replace(true);
        let deadline = std::time::Instant::now() + grace;
        while self.busy() && std::time::Instant::now() < deadline {
            tokio::time::sleep(Duration::from_millis(20)).await;
        }
        // Cancel on every pass: a claim in flight at the first one registers its job later.
        let hard = std::time::Instant::now() + Duration::from_secs(5);
        while self.busy() && std::time::Instant::now() < hard {
            for flag in self.hub.local().values() {
                flag.store(true, Ordering::SeqCst);
            }
            tokio::time::sleep(Duration::from_millis(10)).await;
        }
        // Give the release/finish writes of the cancelled attempts a moment to land.
        tokio::time::sleep(Duration::from_millis(50)).await;
    }

    /// A job runs here, or a claim that may return one is in flight.
    fn busy(&self) -> bool {
        self.running() > 0 || self.claiming.load(Ordering::SeqCst) > 0
    }
}

/// A terminal status's name in metrics.
pub fn status_name(i: usize) -> &'static str {
    [
        JobStatus::Queued,
        JobStatus::Running,
        JobStatus::Succeeded,
        JobStatus::Failed,
        JobStatus::Cancelled,
    ][i]
        .as_str()
}
