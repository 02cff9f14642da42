//! Planning jobs: the record, the store behind a trait, and the bounded queue in front of the
//! blocking-pool workers. Handlers talk to [`Jobs`] only; [`worker`] is the only code that plans.

pub mod persist;
pub mod sse;
pub mod store;
pub mod worker;

use super::auth::Caller;
use super::config::Settings;
use super::error::ApiError;
use super::metrics::Metrics;
use crate::plan::PlanResult;
use crate::scenario::PlanSpec;
use serde::Serialize;
use std::sync::atomic::{AtomicBool, AtomicUsize, Ordering};
use std::sync::{Arc, Mutex};
use std::time::{Duration, Instant, SystemTime, UNIX_EPOCH};
pub use store::{JobStore, MemoryStore};
use tokio::sync::{watch, Semaphore};
use utoipa::ToSchema;

/// Lifecycle of a job.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, ToSchema)]
#[serde(rename_all = "lowercase")]
pub enum JobStatus {
    /// Waiting for a worker.
    Queued,
    /// Planning.
    Running,
    /// Finished; `result` holds the path.
    Succeeded,
    /// Finished without a result; `error` says why.
    Failed,
    /// Stopped on request; `result` holds the best path found so far (if it started).
    Cancelled,
}

impl JobStatus {
    /// True for succeeded, failed and cancelled.
    pub fn is_terminal(self) -> bool {
        matches!(self, Self::Succeeded | Self::Failed | Self::Cancelled)
    }
    /// Lower-case name.
    pub fn as_str(self) -> &'static str {
        match self {
            Self::Queued => "queued",
            Self::Running => "running",
            Self::Succeeded => "succeeded",
            Self::Failed => "failed",
            Self::Cancelled => "cancelled",
        }
    }
}

/// Optimizer progress of a running job.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, serde::Deserialize, ToSchema)]
pub struct Progress {
    /// Iterations completed.
    pub iteration: u64,
    /// Iteration budget.
    pub of: u64,
    /// Cost evaluations so far.
    pub evaluations: u64,
    /// Best cost so far (never increases).
    pub best_cost: Option<f64>,
    /// Mean cost of the current population.
    pub mean_cost: Option<f64>,
    /// Optimizer time so far (ms).
    pub elapsed_ms: f64,
}

/// Mutable part of a job.
#[derive(Clone, Debug)]
pub struct JobState {
    /// Status.
    pub status: JobStatus,
    /// Times the job was started: 1, or more when a restart of the service re-ran it.
    pub attempts: u32,
    /// Latest progress.
    pub progress: Progress,
    /// Result (succeeded, or cancelled after it started).
    pub result: Option<Arc<PlanResult>>,
    /// Failure reason.
    pub error: Option<String>,
    /// Change sequence number: grows by one with every change of the state.
    pub seq: u64,
    /// `seq` of the change that set the current status.
    pub status_seq: u64,
    /// `seq` of the change that set the current progress.
    pub progress_seq: u64,
    /// Submission time.
    pub submitted_at: SystemTime,
    submitted: Instant,
    started: Option<Instant>,
    finished: Option<Instant>,
    /// When it reached a terminal status (for eviction).
    pub finished_at: Option<Instant>,
}

impl JobState {
    /// What the job's event ids are derived from (see [`sse`]).
    pub fn marks(&self) -> sse::Marks {
        sse::Marks {
            status: self.status,
            status_seq: self.status_seq,
            has_progress: self.progress.iteration > 0,
            progress_seq: self.progress_seq,
        }
    }
}

/// One planning job.
pub struct Job {
    /// Job id (UUID v4).
    pub id: String,
    /// Tenant of the API key that created it (None with auth off); only that tenant sees the job.
    pub owner: Option<String>,
    /// The validated problem.
    pub spec: PlanSpec,
    /// Set to stop the optimizer within one iteration.
    pub cancel: AtomicBool,
    /// Set when a client (not a shutdown) cancelled the job.
    pub user_cancelled: AtomicBool,
    state: Mutex<JobState>,
    tx: watch::Sender<u64>,
}

/// Links of a job resource.
#[derive(Clone, Debug, Serialize, ToSchema)]
pub struct JobLinks {
    /// This record.
    #[serde(rename = "self")]
    pub self_: String,
    /// Server-Sent Events stream.
    pub events: String,
    /// Cancel endpoint.
    pub cancel: String,
}

/// The job record as the API shows it.
#[derive(Clone, Debug, Serialize, ToSchema)]
pub struct JobView {
    /// Job id.
    pub id: String,
    /// Status.
    pub status: JobStatus,
    /// True once terminal.
    pub done: bool,
    /// Algorithm.
    pub algorithm: &'static str,
    /// Seed.
    pub seed: u64,
    /// Latest progress.
    pub progress: Progress,
    /// Times the job was started (more than 1 after a service restart re-ran it from the start).
    pub attempts: u32,
    /// Submission time (ms since the Unix epoch).
    pub submitted_at_ms: f64,
    /// Time spent queued (ms).
    pub queued_ms: Option<f64>,
    /// Time spent running (ms).
    pub run_ms: Option<f64>,
    /// The result, once succeeded (or cancelled after starting; then `result.stop_reason = "cancelled"`).
    #[schema(value_type = Option<PlanResult>)]
    pub result: Option<Arc<PlanResult>>,
    /// Why it failed.
    pub error: Option<String>,
    /// Related resources.
    pub links: JobLinks,
}

/// Idempotency keys are per tenant.
type IdemKey = (Option<String>, String);

fn ms(d: Duration) -> f64 {
    d.as_secs_f64() * 1e3
}

impl Job {
    /// A queued job.
    pub fn new(id: String, spec: PlanSpec, owner: Option<String>) -> Self {
        let (tx, _) = watch::channel(0);
        let now = Instant::now();
        let state = JobState {
            status: JobStatus::Queued,
            attempts: 1,
            progress: Progress {
                of: spec.planner.iterations,
                ..Progress::default()
            },
            result: None,
            error: None,
            seq: 1,
            status_seq: 1,
            progress_seq: 1,
            submitted_at: SystemTime::now(),
            submitted: now,
            started: None,
            finished: None,
            finished_at: None,
        };
        Self {
            id,
            owner,
            spec,
            cancel: AtomicBool::new(false),
            user_cancelled: AtomicBool::new(false),
            state: Mutex::new(state),
            tx,
        }
    }

    /// A copy of the current state.
    pub fn state(&self) -> JobState {
        self.state.lock().expect("job state lock").clone()
    }

    /// Applies `f` to the state, bumps the sequence number and wakes subscribers.
    pub fn update(&self, f: impl FnOnce(&mut JobState)) {
        let seq = {
            let mut s = self.state.lock().expect("job state lock");
            let (before, progress) = (s.status, s.progress);
            f(&mut s);
            s.seq += 1;
            if s.status != before {
                s.status_seq = s.seq;
            }
            if s.progress != progress {
                s.progress_seq = s.seq;
            }
            if s.status == JobStatus::Running && before == JobStatus::Queued {
                s.started = Some(Instant::now());
            }
            if s.status.is_terminal() && !before.is_terminal() {
                s.finished = Some(Instant::now());
                s.finished_at = s.finished;
            }
            s.seq
        };
        self.tx.send_replace(seq);
    }

    /// A receiver that wakes on every change.
    pub fn subscribe(&self) -> watch::Receiver<u64> {
        self.tx.subscribe()
    }

    /// The API view.
    pub fn view(&self) -> JobView {
        let s = self.state();
        let queued_ms = s.started.map(|t| ms(t - s.submitted)).or_else(|| {
            if s.status == JobStatus::Queued {
                Some(ms(s.submitted.elapsed()))
            } else {
                None
            }
        });
        let run_ms = s
            .started
            .map(|t| ms(s.finished.unwrap_or_else(Instant::now) - t));
        let base = format!("/v1/plans/{}", self.id);
        JobView {
            id: self.id.clone(),
            status: s.status,
            done: s.status.is_terminal(),
            algorithm: self.spec.planner.algorithm.algorithm.name(),
            seed: self.spec.planner.seed,
            progress: s.progress,
            attempts: s.attempts,
            submitted_at_ms: s.submitted_at.duration_since(UNIX_EPOCH).map_or(0.0, ms),
            queued_ms,
            run_ms,
            result: s.result.clone(),
            error: s.error.clone(),
            links: JobLinks {
                events: format!("{base}/events"),
                cancel: format!("{base}/cancel"),
                self_: base,
            },
        }
    }
}

/// The job service: store, bounded queue, workers, shutdown.
pub struct Jobs {
    store: Arc<dyn JobStore>,
    settings: Settings,
    workers: Arc<Semaphore>,
    worker_count: usize,
    queued: AtomicUsize,
    running: AtomicUsize,
    draining: AtomicBool,
    shutdown: watch::Sender<bool>,
    /// The durable record of every job (None = memory only).
    persist: Option<Arc<persist::Sqlite>>,
    /// False after a store error, until a write succeeds again (readiness).
    store_ok: AtomicBool,
    /// Size of the largest job a full store refused (the readiness probe writes as much).
    failed_bytes: AtomicUsize,
    /// (tenant, `Idempotency-Key`) → (request fingerprint, job id); a key lives as long as its job.
    idempotency: std::sync::Mutex<std::collections::HashMap<IdemKey, (u64, String)>>,
    /// Service metrics.
    pub metrics: Arc<Metrics>,
}

impl Jobs {
    /// A job service over `store`.
    pub fn new(settings: Settings, store: Arc<dyn JobStore>, metrics: Arc<Metrics>) -> Arc<Self> {
        let n = settings.worker_count();
        let (shutdown, _) = watch::channel(false);
        Arc::new(Self {
            store,
            settings,
            workers: Arc::new(Semaphore::new(n)),
            worker_count: n,
            queued: AtomicUsize::new(0),
            running: AtomicUsize::new(0),
            draining: AtomicBool::new(false),
            shutdown,
            persist: None,
            store_ok: AtomicBool::new(true),
            failed_bytes: AtomicUsize::new(0),
            idempotency: Default::default(),
            metrics,
        })
    }

    /// Settings in force.
    pub fn settings(&self) -> &Settings {
        &self.settings
    }
    /// Jobs waiting for a worker.
    pub fn queue_depth(&self) -> usize {
        self.queued.load(Ordering::SeqCst)
    }
    /// Jobs planning now.
    pub fn running(&self) -> usize {
        self.running.load(Ordering::SeqCst)
    }
    /// Worker slots.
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
    /// Every job in the store.
    pub fn all(&self) -> Vec<Arc<Job>> {
        self.store.all()
    }

    /// Adds durable storage (call before any submit, then [`Jobs::recover`]).
    pub fn with_persistence(mut self: Arc<Self>, p: persist::Sqlite) -> Arc<Self> {
        Arc::get_mut(&mut self)
            .expect("persistence is attached before the job service is shared")
            .persist = Some(Arc::new(p));
        self
    }

    /// False after a store error, until a probe shows the store would take the write that failed
    /// (readiness): a retried submit would then succeed.
    pub fn store_ok(&self) -> bool {
        match &self.persist {
            Some(p) if !self.store_ok.load(Ordering::SeqCst) => {
                let ok = p.healthy(self.failed_bytes.load(Ordering::SeqCst));
                if ok {
                    self.failed_bytes.store(0, Ordering::SeqCst);
                }
                self.store_ok.store(ok, Ordering::SeqCst);
                ok
            }
            _ => true,
        }
    }

    /// Size of the SQLite job file + WAL (None with the memory store).
    pub fn store_bytes(&self) -> Option<u64> {
        self.persist.as_ref().map(|p| p.file_bytes())
    }

    fn persist(
        &self,
        what: &str,
        f: impl FnOnce(&persist::Sqlite) -> Result<(), String>,
    ) -> Result<(), String> {
        let Some(p) = &self.persist else {
            return Ok(());
        };
        let r = f(p);
        if let Err(e) = &r {
            tracing::error!(error = %e, "job store: {what} failed");
            self.store_ok.store(false, Ordering::SeqCst);
        } else if what == "insert" {
            // Only a new job proves the store takes new jobs again; smaller writes (status, removal)
            // may succeed on a store that is still too full for one.
            self.failed_bytes.store(0, Ordering::SeqCst);
            self.store_ok.store(true, Ordering::SeqCst);
        }
        r
    }

    fn clamp_budget(&self, spec: &mut PlanSpec) {
        let limit = Duration::from_secs_f64(self.settings.job_timeout_s);
        spec.planner.max_duration = Some(spec.planner.max_duration.map_or(limit, |d| d.min(limit)));
    }

    /// Queues a validated job for `owner`, or refuses with 503 when the queue is full, the service is
    /// draining or the store cannot record it. `request` is the canonical request JSON (kept for
    /// restarts).
    pub fn submit(
        self: &Arc<Self>,
        mut spec: PlanSpec,
        request: String,
        key: Option<(String, u64)>,
        owner: Option<String>,
    ) -> Result<Arc<Job>, ApiError> {
        if self.is_draining() {
            return Err(ApiError::Unavailable {
                detail: "the service is shutting down; retry on another instance".into(),
                retry_after_s: 5,
            });
        }
        let cap = self.settings.queue_capacity;
        let reserved = self
            .queued
            .fetch_update(Ordering::SeqCst, Ordering::SeqCst, |q| {
                (q < cap).then_some(q + 1)
            });
        if reserved.is_err() {
            self.metrics.rejected("queue_full");
            let per_job = self.metrics.mean_run_s().max(0.05);
            let retry =
                ((cap as f64 * per_job / self.worker_count as f64).ceil() as u64).clamp(1, 300);
            return Err(ApiError::Unavailable {
                detail: format!(
                    "the job queue is full (queue_capacity = {cap}); retry after {retry} s"
                ),
                retry_after_s: retry,
            });
        }
        self.clamp_budget(&mut spec);
        let job = Arc::new(Job::new(uuid::Uuid::new_v4().to_string(), spec, owner));
        let row = persist::Row {
            id: job.id.clone(),
            owner: job.owner.clone(),
            request,
            key,
            status: "queued".into(),
            attempts: 1,
            submitted_at_ms: job.view().submitted_at_ms,
            result: None,
            error: None,
            progress: None,
        };
        if self.persist("insert", |p| p.insert(&row)).is_err() {
            self.failed_bytes
                .fetch_max(row.request.len(), Ordering::SeqCst);
            self.queued.fetch_sub(1, Ordering::SeqCst);
            return Err(ApiError::Unavailable {
                detail: "the job store is unavailable (disk full or locked); retry later".into(),
                retry_after_s: 5,
            });
        }
        self.store.insert(job.clone());
        self.metrics.submitted();
        self.enqueue(job.clone());
        Ok(job)
    }

    /// Runs `job` when a worker is free (the caller has counted it in `queued`).
    fn enqueue(self: &Arc<Self>, job: Arc<Job>) {
        let (jobs, j) = (self.clone(), job);
        tokio::spawn(async move {
            let permit = jobs.workers.clone().acquire_owned().await;
            jobs.queued.fetch_sub(1, Ordering::SeqCst);
            let Ok(_permit) = permit else { return };
            if j.cancel.load(Ordering::SeqCst) {
                return; // cancelled while queued: already marked
            }
            jobs.running.fetch_add(1, Ordering::SeqCst);
            let _ = jobs.persist("status", |p| {
                p.set_status(&j.id, "running", j.state().attempts)
            });
            let span = tracing::info_span!("job", job_id = %j.id, algorithm = j.spec.planner.algorithm.algorithm.name(), seed = j.spec.planner.seed);
            let jj = j.clone();
            let started = Instant::now();
            let outcome =
                tokio::task::spawn_blocking(move || span.in_scope(|| worker::run(&jj))).await;
            if outcome.is_err() {
                j.update(|s| {
                    s.status = JobStatus::Failed;
                    s.error = Some("the planner stopped unexpectedly".into());
                });
            }
            let st = j.state();
            // A job stopped by a shutdown (not by its client) stays "running" in the store, so that
            // the next start re-runs it: an accepted job is never lost.
            let by_shutdown = st.status == JobStatus::Cancelled
                && !j.user_cancelled.load(Ordering::SeqCst)
                && jobs.is_draining();
            if !by_shutdown {
                jobs.persist_end(&j, &st);
            }
            jobs.metrics
                .job_finished(st.status.as_str(), started.elapsed().as_secs_f64());
            jobs.running.fetch_sub(1, Ordering::SeqCst);
        });
    }

    fn persist_end(&self, j: &Job, st: &JobState) {
        let result = st
            .result
            .as_ref()
            .and_then(|r| serde_json::to_string(&**r).ok());
        let progress = serde_json::to_string(&st.progress).unwrap_or_default();
        let _ = self.persist("finish", |p| {
            p.finish(
                &j.id,
                st.status.as_str(),
                result.as_deref(),
                st.error.as_deref(),
                &progress,
            )
        });
    }

    /// Reloads the store at start-up: finished jobs become readable again; queued jobs are queued;
    /// jobs that were running are re-run from the start (same request and seed, so the same result)
    /// with `attempts` + 1. Returns how many jobs were restored.
    pub fn recover(self: &Arc<Self>) -> Result<usize, String> {
        let Some(p) = self.persist.clone() else {
            return Ok(0);
        };
        let rows = p.load()?;
        let n = rows.len();
        for row in rows {
            let parsed = crate::scenario::parse_request(&row.request)
                .map_err(|e| e.to_string())
                .and_then(|r| {
                    r.into_spec(&self.settings.limits)
                        .map_err(|r| format!("{:?}", r.errors))
                });
            let mut spec = match parsed {
                Ok(s) => s,
                Err(e) => {
                    tracing::warn!(job_id = %row.id, error = %e, "stored job no longer valid; dropped");
                    let _ = p.remove(&row.id);
                    continue;
                }
            };
            self.clamp_budget(&mut spec);
            let job = Arc::new(Job::new(row.id.clone(), spec, row.owner.clone()));
            let status = match row.status.as_str() {
                "succeeded" => Some(JobStatus::Succeeded),
                "failed" => Some(JobStatus::Failed),
                "cancelled" => Some(JobStatus::Cancelled),
                _ => None,
            };
            if let Some(k) = &row.key {
                self.idempotency
                    .lock()
                    .expect("idempotency lock")
                    .insert((row.owner.clone(), k.0.clone()), (k.1, row.id.clone()));
            }
            match status {
                Some(st) => {
                    let result: Option<Arc<PlanResult>> = row
                        .result
                        .as_deref()
                        .and_then(|r| serde_json::from_str(r).ok())
                        .map(Arc::new);
                    let progress: Progress = row
                        .progress
                        .as_deref()
                        .and_then(|r| serde_json::from_str(r).ok())
                        .unwrap_or_default();
                    job.update(|s| {
                        s.status = st;
                        s.attempts = row.attempts;
                        s.result = result;
                        s.error = row.error.clone();
                        s.progress = progress;
                    });
                    self.store.insert(job);
                }
                None => {
                    let attempts = row.attempts + u32::from(row.status == "running");
                    job.update(|s| s.attempts = attempts);
                    let _ = p.set_status(&row.id, "queued", attempts);
                    self.store.insert(job.clone());
                    self.queued.fetch_add(1, Ordering::SeqCst);
                    self.enqueue(job);
                }
            }
        }
        Ok(n)
    }

    /// Like [`Jobs::submit`], with an optional `Idempotency-Key` and the request's fingerprint: the same
    /// key with the same request returns the existing job (`true`), with another request it is refused.
    /// Keys are scoped to the tenant: two tenants may use the same key without meeting.
    pub fn submit_idempotent(
        self: &Arc<Self>,
        key: Option<(String, u64)>,
        spec: PlanSpec,
        request: String,
        owner: Option<String>,
    ) -> Result<(Arc<Job>, bool), ApiError> {
        let Some((key, fingerprint)) = key else {
            return Ok((self.submit(spec, request, None, owner)?, false));
        };
        let mut keys = self.idempotency.lock().expect("idempotency lock");
        let scoped = (owner.clone(), key.clone());
        if let Some((fp, id)) = keys.get(&scoped).cloned() {
            match self.store.get(&id) {
                Some(job) if fp == fingerprint => return Ok((job, true)),
                Some(_) => return Err(ApiError::IdempotencyKeyReused(format!("Idempotency-Key {key:?} was used for a different request (job {id}); use a new key for a new request"))),
                None => {
                    keys.remove(&scoped);
                }
            }
        }
        let job = self.submit(spec, request, Some((key, fingerprint)), owner)?;
        keys.insert(scoped, (fingerprint, job.id.clone()));
        Ok((job, false))
    }

    /// The job with this id, if `caller` owns it (another tenant's job is as absent as a missing one).
    pub fn get(&self, id: &str, caller: &Caller) -> Option<Arc<Job>> {
        self.store
            .get(id)
            .filter(|j| caller.owns(j.owner.as_deref()))
    }

    /// Best-effort cancel of `caller`'s job: a queued job ends at once; a running one within one
    /// iteration.
    pub fn cancel(&self, id: &str, caller: &Caller) -> Option<Arc<Job>> {
        let job = self.get(id, caller)?;
        job.user_cancelled.store(true, Ordering::SeqCst);
        job.cancel.store(true, Ordering::SeqCst);
        if job.state().status == JobStatus::Queued {
            job.update(|s| {
                if s.status == JobStatus::Queued {
                    s.status = JobStatus::Cancelled;
                }
            });
            self.persist_end(&job, &job.state());
        }
        Some(job)
    }

    /// Removes finished jobs older than the configured time to live.
    pub fn evict(&self) -> usize {
        let ttl = Duration::from_secs(self.settings.job_ttl_s);
        let mut n = 0;
        for j in self.store.all() {
            if j.state().finished_at.is_some_and(|t| t.elapsed() >= ttl) {
                self.store.remove(&j.id);
                let _ = self.persist("remove", |p| p.remove(&j.id));
                n += 1;
            }
        }
        if n > 0 {
            self.idempotency
                .lock()
                .expect("idempotency lock")
                .retain(|_, (_, id)| self.store.get(id).is_some());
            let _ = self.persist("compact", |p| p.compact());
        }
        n
    }

    /// Shutdown: refuse new jobs, end event streams, give running jobs `grace` to finish, then cancel
    /// everything and wait for the workers to notice (within one iteration).
    pub async fn drain(&self, grace: Duration) {
        self.draining.store(true, Ordering::SeqCst);
        self.shutdown.send_replace(true);
        let deadline = Instant::now() + grace;
        while (self.running() > 0 || self.queue_depth() > 0) && Instant::now() < deadline {
            tokio::time::sleep(Duration::from_millis(20)).await;
        }
        for j in self.store.all() {
            if !j.state().status.is_terminal() {
                j.cancel.store(true, Ordering::SeqCst);
                if j.state().status == JobStatus::Queued {
                    j.update(|s| s.status = JobStatus::Cancelled);
                }
            }
        }
        let hard = Instant::now() + Duration::from_secs(5);
        while self.running() > 0 && Instant::now() < hard {
            tokio::time::sleep(Duration::from_millis(10)).await;
        }
    }
}
