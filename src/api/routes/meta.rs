//! Discovery and operations: algorithms, limits, health, metrics.

use crate::api::error::Problem;
use crate::api::extract::{ApiQuery, NoQuery};
use crate::api::jobs::JobStatus;
use crate::api::AppState;
use axum::extract::State;
use axum::http::{header, StatusCode};
use axum::response::IntoResponse;
use axum::Json;
use serde::Serialize;
use std::collections::BTreeMap;
use uavplan_optim::params::ParamInfo;
use uavplan_optim::Algorithm;
use uavplan_planner::scenario::Limits;
use utoipa::ToSchema;

/// One algorithm and its parameters.
#[derive(Serialize, ToSchema)]
pub struct AlgorithmInfo {
    /// Registry name, used as `planner.algorithm`.
    pub name: &'static str,
    /// What it is.
    pub summary: &'static str,
    /// True when the paper's source could not be found and the algorithm was reconstructed.
    pub reconstructed: bool,
    /// Parameters for `planner.params`, with type, range and default.
    #[schema(value_type = Vec<Object>)]
    pub params: &'static [ParamInfo],
}

/// List the algorithms with their parameters, defaults and ranges.
#[utoipa::path(get, path = "/v1/algorithms", tag = "meta", responses((status = 200, body = [AlgorithmInfo]), (status = 400, description = "A query parameter: this route takes none", body = Problem, content_type = "application/problem+json")))]
pub async fn algorithms(_: ApiQuery<NoQuery>) -> Json<Vec<AlgorithmInfo>> {
    Json(
        Algorithm::ALL
            .iter()
            .map(|a| AlgorithmInfo {
                name: a.name(),
                summary: a.summary(),
                reconstructed: a.reconstructed(),
                params: a.params(),
            })
            .collect(),
    )
}

/// Service limits in force.
#[derive(Serialize, ToSchema)]
pub struct LimitsView {
    /// Request limits (422 `limit_exceeded` beyond).
    pub limits: Limits,
    /// Largest request body (413 beyond).
    pub max_body_bytes: usize,
    /// Jobs that may wait for a worker (503 beyond).
    pub queue_capacity: usize,
    /// Jobs that run at once.
    pub workers: usize,
    /// Wall-clock budget of a whole job (s): every leg, transit and sortie together; the
    /// optimizers stop by 90 % of it, and a job still running at 100 % ends `failed`.
    pub job_timeout_s: f64,
    /// Jobs of one tenant a replica runs at once (0 = no cap); the others wait in the queue.
    pub max_running_per_tenant: usize,
    /// Longest `wait` on submit (s).
    pub max_wait_s: f64,
    /// Seconds a finished job stays readable.
    pub job_ttl_s: u64,
}

/// The limits requests are checked against.
#[utoipa::path(get, path = "/v1/limits", tag = "meta", responses((status = 200, body = LimitsView), (status = 400, description = "A query parameter: this route takes none", body = Problem, content_type = "application/problem+json")))]
pub async fn limits(State(st): State<AppState>, _: ApiQuery<NoQuery>) -> Json<LimitsView> {
    let s = st.jobs.settings();
    Json(LimitsView {
        limits: s.limits(),
        max_body_bytes: s.max_body_bytes,
        queue_capacity: s.queue_capacity,
        workers: st.jobs.worker_count(),
        job_timeout_s: s.job_timeout_s,
        max_running_per_tenant: s.running_per_tenant(),
        max_wait_s: s.max_wait_s,
        job_ttl_s: s.job_ttl_s,
    })
}

/// Liveness: the process answers.
#[utoipa::path(get, path = "/livez", tag = "meta", responses((status = 200, body = String)))]
pub async fn livez() -> &'static str {
    "ok"
}

/// Readiness: accepting jobs (503 while shutting down or while the job store fails).
#[utoipa::path(get, path = "/readyz", tag = "meta", responses((status = 200, body = String), (status = 503, body = String)))]
pub async fn readyz(State(st): State<AppState>) -> (StatusCode, &'static str) {
    if st.jobs.is_draining() {
        (StatusCode::SERVICE_UNAVAILABLE, "draining")
    } else if !st.jobs.store_ok().await {
        (StatusCode::SERVICE_UNAVAILABLE, "job store unavailable")
    } else {
        (StatusCode::OK, "ready")
    }
}

/// Prometheus metrics: jobs by status, queue depth, run-time histogram, HTTP requests.
#[utoipa::path(get, path = "/metrics", tag = "meta", responses((status = 200, body = String, content_type = "text/plain")))]
pub async fn metrics(State(st): State<AppState>) -> impl IntoResponse {
    let mut by: BTreeMap<&'static str, u64> = [
        JobStatus::Queued,
        JobStatus::Running,
        JobStatus::Succeeded,
        JobStatus::Failed,
        JobStatus::Cancelled,
    ]
    .iter()
    .map(|s| (s.as_str(), 0))
    .collect();
    let counts = st.jobs.counts().await.ok();
    for (i, n) in counts.unwrap_or_default().iter().enumerate() {
        by.insert(crate::api::jobs::service::status_name(i), *n);
    }
    (
        [(header::CONTENT_TYPE, "text/plain; version=0.0.4")],
        st.jobs.metrics.render(
            &by,
            counts.map_or(0, |c| c[0] as usize),
            st.jobs.running(),
            crate::api::metrics::Store {
                ok: counts.is_some() && st.jobs.store_ok_cached(),
                file_bytes: st.jobs.store_bytes(),
            },
        ),
    )
}

/// The viewer page: pick or paste a mission, run it, watch it converge, see and download the result.
/// Self-contained (no CDN).
#[utoipa::path(get, path = "/", tag = "meta", responses((status = 200, description = "HTML page", content_type = "text/html", body = String)))]
pub async fn viewer() -> impl IntoResponse {
    (
        [(header::CONTENT_TYPE, "text/html; charset=utf-8")],
        include_str!("../viewer.html"),
    )
}

/// The bundled example scenarios, by name, for the viewer.
#[utoipa::path(get, path = "/v1/examples", tag = "meta", responses((status = 200, description = "Example requests by name", body = Object), (status = 400, description = "A query parameter: this route takes none", body = Problem, content_type = "application/problem+json")))]
pub async fn examples(_: ApiQuery<NoQuery>) -> Json<serde_json::Map<String, serde_json::Value>> {
    let mut m = serde_json::Map::new();
    for (name, text) in uavplan_planner::scenario::PAPER_SCENARIOS
        .iter()
        .chain(uavplan_planner::scenario::EXTRA_EXAMPLES.iter())
    {
        if let Ok(v) = serde_json::from_str(text) {
            m.insert((*name).to_string(), v);
        }
    }
    Json(m)
}
