//! Planning jobs: the record as clients see it, the store behind a trait (the source of truth, shared
//! by every replica with PostgreSQL), and the queue in it that the workers of every replica claim
//! from. Handlers talk to [`Jobs`] only; [`worker`] is the only code that plans.
//!
//! Map: [`store`] the trait, SQLite and PostgreSQL · [`service`] [`Jobs`] · [`runner`] worker loops,
//! leases and the reaper · [`hub`] change fan-out (LISTEN/NOTIFY) · [`sse`] event ids · [`worker`].

pub mod hub;
pub mod list;
pub mod runner;
pub mod service;
pub mod sse;
pub mod store;
pub mod tenants;
pub mod worker;

use serde::Serialize;
pub use service::Jobs;
use std::sync::Arc;
pub use store::JobStore;
use uavplan_planner::plan::PlanResult;
use uavplan_planner::scenario::PlanSpec;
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
    /// The status named `s` (its lower-case name).
    pub fn parse(s: &str) -> Option<Self> {
        [
            Self::Queued,
            Self::Running,
            Self::Succeeded,
            Self::Failed,
            Self::Cancelled,
        ]
        .into_iter()
        .find(|x| x.as_str() == s)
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

/// The pipeline stage a progress value is of.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, serde::Deserialize, ToSchema)]
#[serde(rename_all = "snake_case")]
pub enum ProgressStage {
    /// The optimizer's iterations.
    Optimize,
    /// The route seed, costed and verified.
    RouteSeed,
    /// The polished path, costed and verified.
    Polish,
    /// The returned candidate: its `best_cost` is the result's `cost.total`.
    Chosen,
}

impl ProgressStage {
    fn of(name: &str) -> Self {
        match name {
            "route_seed" => Self::RouteSeed,
            "polish" => Self::Polish,
            "chosen" => Self::Chosen,
            _ => Self::Optimize,
        }
    }
}

/// Progress of a running job: the optimizer's iterations, then each later stage.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, serde::Deserialize, ToSchema)]
pub struct Progress {
    /// Iterations completed (counted on across the legs of a via or coverage plan).
    pub iteration: u64,
    /// Iteration budget (a via plan: every leg's; coverage: the legs so far and the current one's).
    pub of: u64,
    /// Cost evaluations so far.
    pub evaluations: u64,
    /// Best cost so far while `stage` is `optimize` (never increases there); then the cost of the
    /// stage's path; with `stage: "chosen"` (the last progress of every plan) the result's
    /// `cost.total`.
    pub best_cost: Option<f64>,
    /// Mean cost of the current population.
    pub mean_cost: Option<f64>,
    /// Optimizer time so far (ms).
    pub elapsed_ms: f64,
    /// Which stage the values are of (absent: `optimize`).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub stage: Option<ProgressStage>,
    /// After the optimizer: the verified length of the stage's path (m).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub length_m: Option<f64>,
    /// After the optimizer: whether the stage's path verified feasible.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub feasible: Option<bool>,
}

impl Progress {
    /// The progress after stage `s` (the iteration counts stay).
    pub fn after_stage(self, s: &uavplan_optim::StageSnapshot) -> Self {
        Self {
            best_cost: s.cost.is_finite().then_some(s.cost),
            mean_cost: None,
            stage: Some(ProgressStage::of(s.stage)),
            length_m: Some(s.length_m),
            feasible: Some(s.feasible),
            ..self
        }
    }
}

/// A job's state as last read from the store.
#[derive(Clone, Debug)]
pub struct JobState {
    /// Status.
    pub status: JobStatus,
    /// Times the job was started: 1, or more when a lost worker or a restart made it run again.
    pub attempts: u32,
    /// Latest progress.
    pub progress: Progress,
    /// Result (succeeded, or cancelled after it started).
    pub result: Option<Arc<PlanResult>>,
    /// Failure reason.
    pub error: Option<String>,
    /// Change sequence number: grows with every change a client can see.
    pub seq: u64,
    /// `seq` of the change that set the current status.
    pub status_seq: u64,
    /// `seq` of the change that set the current progress.
    pub progress_seq: u64,
    /// Submission time (ms since the Unix epoch).
    pub submitted_at_ms: f64,
    /// Start of the latest attempt.
    pub started_at_ms: Option<f64>,
    /// When it became terminal.
    pub finished_at_ms: Option<f64>,
}

impl JobState {
    /// The state a stored record holds, without its result (which only a job's own view parses).
    pub fn of(r: &store::Record) -> Self {
        Self {
            status: r.status,
            attempts: r.attempts,
            progress: r.progress,
            result: None,
            error: r.error.clone(),
            seq: r.seq,
            status_seq: r.status_seq,
            progress_seq: r.progress_seq,
            submitted_at_ms: r.submitted_at_ms,
            started_at_ms: r.started_at_ms,
            finished_at_ms: r.finished_at_ms,
        }
    }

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

/// One planning job as read from the store: its validated problem and its state.
#[derive(Clone, Debug)]
pub struct Job {
    /// Job id (UUID v4).
    pub id: String,
    /// Tenant of the API key that created it (None with auth off); only that tenant sees the job.
    pub owner: Option<String>,
    /// The validated problem.
    pub spec: Arc<PlanSpec>,
    state: JobState,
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

/// What the API shows of every job, in its own view and in the job list.
#[derive(Clone, Debug, Serialize, ToSchema)]
pub struct JobFields {
    /// Job id.
    pub id: String,
    /// Status.
    pub status: JobStatus,
    /// True once terminal.
    pub done: bool,
    /// Algorithm.
    pub algorithm: String,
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
    /// Why it failed.
    pub error: Option<String>,
    /// Related resources.
    pub links: JobLinks,
}

impl JobFields {
    /// The fields of job `id` in `state`, planned by `algorithm` with `seed`.
    pub fn of(id: &str, state: &JobState, algorithm: &str, seed: u64) -> Self {
        let s = state;
        let now = store::now_ms();
        let queued_ms = match (s.started_at_ms, s.status) {
            (Some(t), _) => Some((t - s.submitted_at_ms).max(0.0)),
            (None, JobStatus::Queued) => Some((now - s.submitted_at_ms).max(0.0)),
            _ => None,
        };
        let run_ms = s
            .started_at_ms
            .map(|t| (s.finished_at_ms.unwrap_or(now) - t).max(0.0));
        let base = format!("/v1/plans/{id}");
        Self {
            id: id.to_string(),
            status: s.status,
            done: s.status.is_terminal(),
            algorithm: algorithm.to_string(),
            seed,
            progress: s.progress,
            attempts: s.attempts,
            submitted_at_ms: s.submitted_at_ms,
            queued_ms,
            run_ms,
            error: s.error.clone(),
            links: JobLinks {
                events: format!("{base}/events"),
                cancel: format!("{base}/cancel"),
                self_: base,
            },
        }
    }
}

/// The job record as the API shows it.
#[derive(Clone, Debug, Serialize, ToSchema)]
pub struct JobView {
    /// The job.
    #[serde(flatten)]
    pub job: JobFields,
    /// The result, once succeeded (or cancelled after starting; then `result.stop_reason = "cancelled"`).
    #[schema(value_type = Option<PlanResult>)]
    pub result: Option<Arc<PlanResult>>,
}

impl Job {
    /// The job from its stored record and its (parsed) request.
    pub fn from_record(r: store::Record, spec: Arc<PlanSpec>) -> Self {
        let result = r
            .result
            .as_deref()
            .and_then(|t| serde_json::from_str::<PlanResult>(t).ok())
            .map(Arc::new);
        let mut state = JobState::of(&r);
        state.result = result;
        Self {
            id: r.id,
            owner: r.owner,
            spec,
            state,
        }
    }

    /// The state.
    pub fn state(&self) -> JobState {
        self.state.clone()
    }

    /// The API view.
    pub fn view(&self) -> JobView {
        let p = &self.spec.planner;
        JobView {
            job: JobFields::of(&self.id, &self.state, p.algorithm.algorithm.name(), p.seed),
            result: self.state.result.clone(),
        }
    }
}
