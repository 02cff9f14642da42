//! Planning jobs: the record, the store behind a trait, and the bounded queue in front of the
//! blocking-pool workers. Handlers talk to [`Jobs`] only; [`worker`] is the only code that plans.

pub mod store;
pub mod worker;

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
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, ToSchema)]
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
    /// Latest progress.
    pub progress: Progress,
    /// Result (succeeded, or cancelled after it started).
    pub result: Option<Arc<PlanResult>>,
    /// Failure reason.
    pub error: Option<String>,
    /// Event sequence number: grows with every change (SSE ids).
    pub seq: u64,
    /// Submission time.
    pub submitted_at: SystemTime,
    submitted: Instant,
    started: Option<Instant>,
    finished: Option<Instant>,
    /// When it reached a terminal status (for eviction).
    pub finished_at: Option<Instant>,
}

/// One planning job.
pub struct Job {
    /// Job id (UUID v4).
    pub id: String,
    /// The validated problem.
    pub spec: PlanSpec,
    /// Set to stop the optimizer within one iteration.
    pub cancel: AtomicBool,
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

fn ms(d: Duration) -> f64 {
    d.as_secs_f64() * 1e3
}

impl Job {
    /// A queued job.
    pub fn new(id: String, spec: PlanSpec) -> Self {
        let (tx, _) = watch::channel(0);
        let now = Instant::now();
        let state = JobState {
            status: JobStatus::Queued,
            progress: Progress {
                of: spec.planner.iterations,
                ..Progress::default()
            },
            result: None,
            error: None,
            seq: 1,
            submitted_at: SystemTime::now(),
            submitted: now,
            started: None,
            finished: None,
            finished_at: None,
        };
        Self {
            id,
            spec,
            cancel: AtomicBool::new(false),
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
            let before = s.status;
            f(&mut s);
            if s.status == JobStatus::Running && before == JobStatus::Queued {
                s.started = Some(Instant::now());
            }
            if s.status.is_terminal() && !before.is_terminal() {
                s.finished = Some(Instant::now());
                s.finished_at = s.finished;
            }
            s.seq += 1;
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
    /// `Idempotency-Key` → (request fingerprint, job id); a key lives as long as its job.
    idempotency: std::sync::Mutex<std::collections::HashMap<String, (u64, String)>>,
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

    /// Queues a validated job, or refuses with 503 when the queue is full or the service is draining.
    pub fn submit(self: &Arc<Self>, mut spec: PlanSpec) -> Result<Arc<Job>, ApiError> {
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
        let limit = Duration::from_secs_f64(self.settings.job_timeout_s);
        spec.planner.max_duration = Some(spec.planner.max_duration.map_or(limit, |d| d.min(limit)));
        let job = Arc::new(Job::new(uuid::Uuid::new_v4().to_string(), spec));
        self.store.insert(job.clone());
        self.metrics.submitted();
        let (jobs, j) = (self.clone(), job.clone());
        tokio::spawn(async move {
            let permit = jobs.workers.clone().acquire_owned().await;
            jobs.queued.fetch_sub(1, Ordering::SeqCst);
            let Ok(_permit) = permit else { return };
            if j.cancel.load(Ordering::SeqCst) {
                return; // cancelled while queued: already marked
            }
            jobs.running.fetch_add(1, Ordering::SeqCst);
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
            jobs.metrics
                .job_finished(j.state().status.as_str(), started.elapsed().as_secs_f64());
            jobs.running.fetch_sub(1, Ordering::SeqCst);
        });
        Ok(job)
    }

    /// Like [`Jobs::submit`], with an optional `Idempotency-Key` and the request's fingerprint: the same
    /// key with the same request returns the existing job (`true`), with another request it is refused.
    pub fn submit_idempotent(
        self: &Arc<Self>,
        key: Option<(String, u64)>,
        spec: PlanSpec,
    ) -> Result<(Arc<Job>, bool), ApiError> {
        let Some((key, fingerprint)) = key else {
            return Ok((self.submit(spec)?, false));
        };
        let mut keys = self.idempotency.lock().expect("idempotency lock");
        if let Some((fp, id)) = keys.get(&key).cloned() {
            match self.store.get(&id) {
                Some(job) if fp == fingerprint => return Ok((job, true)),
                Some(_) => return Err(ApiError::IdempotencyKeyReused(format!("Idempotency-Key {key:?} was used for a different request (job {id}); use a new key for a new request"))),
                None => {
                    keys.remove(&key);
                }
            }
        }
        let job = self.submit(spec)?;
        keys.insert(key, (fingerprint, job.id.clone()));
        Ok((job, false))
    }

    /// The job with this id.
    pub fn get(&self, id: &str) -> Option<Arc<Job>> {
        self.store.get(id)
    }

    /// Best-effort cancel: a queued job ends at once; a running one within one iteration.
    pub fn cancel(&self, id: &str) -> Option<Arc<Job>> {
        let job = self.store.get(id)?;
        job.cancel.store(true, Ordering::SeqCst);
        if job.state().status == JobStatus::Queued {
            job.update(|s| {
                if s.status == JobStatus::Queued {
                    s.status = JobStatus::Cancelled;
                }
            });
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
                n += 1;
            }
        }
        if n > 0 {
            self.idempotency
                .lock()
                .expect("idempotency lock")
                .retain(|_, (_, id)| self.store.get(id).is_some());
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
