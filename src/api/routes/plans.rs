//! `/v1/plans`: submit, read, cancel.

use super::find;
use crate::api::auth::Caller;
use crate::api::error::{ApiError, Problem};
use crate::api::extract::ApiJson;
use crate::api::extract::{ApiPath, ApiQuery, NoQuery};
use crate::api::jobs::list::{JobPage, ListParams};
use crate::api::jobs::JobView;
use crate::api::AppState;
use axum::extract::State;
use axum::http::{header, HeaderMap, HeaderValue, StatusCode};
use axum::response::{IntoResponse, Response};
use axum::Json;
use serde::Deserialize;
use std::time::Duration;
use uavplan_planner::scenario::PlanRequest;

/// Query of `POST /v1/plans`.
#[derive(Debug, Deserialize, utoipa::IntoParams)]
#[into_params(parameter_in = Query)]
#[serde(deny_unknown_fields)]
pub struct SubmitQuery {
    /// Wait up to this many seconds (0 to `max_wait_s`, see `GET /v1/limits`) for the job to finish:
    /// 200 with the finished job, else 202. Same as the header `Prefer: wait=N`.
    #[param(minimum = 0)]
    pub wait: Option<f64>,
}

fn wait_from(q: &SubmitQuery, headers: &HeaderMap, max: f64) -> Result<Option<Duration>, ApiError> {
    let from_header = headers
        .get_all("prefer")
        .iter()
        .filter_map(|v| v.to_str().ok())
        .flat_map(|v| v.split(','))
        .find_map(|p| p.trim().strip_prefix("wait=").map(|s| s.trim().to_string()));
    let w = match (q.wait, from_header) {
        (Some(w), _) => Some(w),
        (None, Some(s)) => Some(s.parse::<f64>().map_err(|_| {
            ApiError::BadParameter(format!("Prefer: wait={s} is not a number of seconds"))
        })?),
        _ => None,
    };
    match w {
        None => Ok(None),
        Some(w) if w.is_finite() && w >= 0.0 && w <= max => Ok(Some(Duration::from_secs_f64(w))),
        Some(w) => Err(ApiError::BadParameter(format!(
            "wait = {w} must be between 0 and max_wait_s = {max}"
        ))),
    }
}

/// Validates the request; over a stored terrain on the blocking pool, since its raster may have to
/// be parsed first.
async fn parse(
    st: &AppState,
    req: &PlanRequest,
    caller: &Caller,
) -> Result<
    Result<uavplan_planner::scenario::PlanSpec, uavplan_planner::scenario::Rejection>,
    ApiError,
> {
    let limits = st.jobs.settings().limits();
    if !matches!(
        req.terrain,
        uavplan_planner::scenario::TerrainDto::Stored { .. }
    ) {
        return Ok(req.into_spec(&limits));
    }
    let (terrains, req, owner) = (
        st.terrains.clone(),
        req.clone(),
        caller.tenant().unwrap_or("").to_string(),
    );
    tokio::task::spawn_blocking(move || {
        let lookup = crate::api::terrains::TenantTerrains {
            terrains: &terrains,
            owner: Some(&owner),
        };
        req.into_spec_with(&limits, &lookup)
    })
    .await
    .map_err(|e| ApiError::Internal(e.to_string()))
}

/// Submit a planning job.
///
/// The body is a scenario file as it is (`terrain` + `mission`), optionally with `planner`, `vehicle`
/// and `cost`. Everything is validated before the job is queued. Answers `202 Accepted` with the job
/// record and `Location`; with `?wait=N` (or `Prefer: wait=N`) it waits up to N s and answers `200`
/// with the finished job if it finished in time. With an `Idempotency-Key` header, a retry of the same
/// request returns the same job (200 when finished, else 202) instead of planning again; the same key
/// with a different request is refused (422 `idempotency_key_reused`). Keys expire with their job.
#[utoipa::path(post, path = "/v1/plans", tag = "plans", request_body = PlanRequest,
    params(SubmitQuery, ("Idempotency-Key" = Option<String>, Header, description = "Retry-safe submits: the same key and request return the same job")),
    responses(
        (status = 202, description = "Queued (or still running after `wait`)", body = JobView),
        (status = 200, description = "Finished within `wait`", body = JobView),
        (status = 400, description = "Malformed JSON (`malformed_json`, `errors` says where parsing stopped), or a `wait` that does not parse or is out of range (`bad_parameter`)", body = Problem, content_type = "application/problem+json"),
        (status = 413, description = "Body too large", body = Problem, content_type = "application/problem+json"),
        (status = 415, description = "Not JSON", body = Problem, content_type = "application/problem+json"),
        (status = 422, description = "JSON of the wrong shape or invalid values (`invalid_request`), a limit exceeded (`limit_exceeded`), both with `errors`; or an Idempotency-Key reused for another request", body = Problem, content_type = "application/problem+json"),
        (status = 429, description = "Submit rate per client exceeded (see Retry-After)", body = Problem, content_type = "application/problem+json"),
        (status = 503, description = "Queue full or shutting down (see Retry-After)", body = Problem, content_type = "application/problem+json"),
    ))]
pub async fn submit(
    State(st): State<AppState>,
    caller: Caller,
    ApiQuery(q): ApiQuery<SubmitQuery>,
    headers: HeaderMap,
    ApiJson(req): ApiJson<PlanRequest>,
) -> Result<Response, ApiError> {
    let wait = wait_from(&q, &headers, st.jobs.settings().max_wait_s)?;
    enqueue(&st, caller, &headers, req, wait, |p| p.to_string()).await
}

/// Validates `req` and [`queue`]s it (a submit; a replan validates its own request first).
async fn enqueue(
    st: &AppState,
    caller: Caller,
    headers: &HeaderMap,
    req: PlanRequest,
    wait: Option<Duration>,
    pointer: impl Fn(&str) -> String,
) -> Result<Response, ApiError> {
    let checked = parse(st, &req, &caller).await?.map(|spec| (req, spec));
    queue(st, caller, headers, checked, wait, pointer).await
}

/// Queues a validated request under the caller's tenant with the `Idempotency-Key` of `headers` and
/// waits up to `wait` (or answers its problems, pointers mapped by `pointer`): what submit and
/// replan share.
async fn queue(
    st: &AppState,
    caller: Caller,
    headers: &HeaderMap,
    checked: Result<
        (PlanRequest, uavplan_planner::scenario::PlanSpec),
        uavplan_planner::scenario::Rejection,
    >,
    wait: Option<Duration>,
    pointer: impl Fn(&str) -> String,
) -> Result<Response, ApiError> {
    let (req, spec) = checked.map_err(|mut r| {
        for e in &mut r.errors {
            e.pointer = pointer(&e.pointer);
        }
        st.jobs
            .metrics
            .rejected(if r.limit_exceeded { "limit" } else { "invalid" });
        if r.limit_exceeded {
            ApiError::LimitExceeded(r.errors)
        } else {
            ApiError::Invalid(r.errors)
        }
    })?;
    let canonical = serde_json::to_string(&req).map_err(|e| ApiError::Internal(e.to_string()))?;
    let key = idempotency_key(headers, &canonical)?;
    let (job, existing) = st
        .jobs
        .submit_idempotent(key, spec, canonical, caller.0)
        .await?;
    let job = match wait {
        Some(d) => st.jobs.wait_done(&job.id, d).await?.unwrap_or(job),
        None => job,
    };
    let view = job.view();
    let status = if view.job.done && (wait.is_some() || existing) {
        StatusCode::OK
    } else {
        StatusCode::ACCEPTED
    };
    let mut r = (status, Json(view)).into_response();
    let loc = HeaderValue::from_str(&format!("/v1/plans/{}", job.id))
        .map_err(|e| ApiError::Internal(e.to_string()))?;
    r.headers_mut().insert(header::LOCATION, loc);
    Ok(r)
}

/// FNV-1a, 64 bit: a request fingerprint that is stable across processes (unlike `DefaultHasher`).
fn fnv1a(bytes: &[u8]) -> u64 {
    bytes.iter().fold(0xcbf2_9ce4_8422_2325, |h, b| {
        (h ^ u64::from(*b)).wrapping_mul(0x0100_0000_01b3)
    })
}

/// The `Idempotency-Key` header (1–255 visible characters) with the fingerprint of the canonical request.
fn idempotency_key(
    headers: &HeaderMap,
    canonical: &str,
) -> Result<Option<(String, u64)>, ApiError> {
    let Some(v) = headers.get("idempotency-key") else {
        return Ok(None);
    };
    let key = v
        .to_str()
        .ok()
        .filter(|k| (1..=255).contains(&k.len()))
        .ok_or_else(|| {
            ApiError::BadParameter(
                "Idempotency-Key must be 1 to 255 visible ASCII characters".into(),
            )
        })?;
    Ok(Some((key.to_string(), fnv1a(canonical.as_bytes()))))
}

/// The caller's jobs, newest first, a page at a time (the cursor of the next page is `next`).
/// Items are job views with the result's summary (the result without its arrays) as `result`.
#[utoipa::path(get, path = "/v1/plans", tag = "plans", operation_id = "list_plans", params(ListParams),
    responses((status = 200, body = JobPage), (status = 400, description = "A parameter out of range or unparseable, named", body = Problem, content_type = "application/problem+json")))]
pub async fn list(
    State(st): State<AppState>,
    caller: Caller,
    ApiQuery(q): ApiQuery<ListParams>,
) -> Result<Json<JobPage>, ApiError> {
    Ok(Json(st.jobs.list(&caller, &q).await?))
}

/// Read a job: status, progress and, when finished, the result.
#[utoipa::path(get, path = "/v1/plans/{id}", tag = "plans", params(("id" = String, Path, description = "Job id")),
    responses((status = 200, body = JobView), (status = 400, description = "A query parameter: this route takes none", body = Problem, content_type = "application/problem+json"), (status = 404, body = Problem, content_type = "application/problem+json")))]
pub async fn get(
    State(st): State<AppState>,
    caller: Caller,
    ApiPath(id): ApiPath<String>,
    _: ApiQuery<NoQuery>,
) -> Result<Json<JobView>, ApiError> {
    Ok(Json(find(&st, &id, &caller).await?.view()))
}

/// Cancel a job (best effort, idempotent). A queued job ends `cancelled` at once; a running one within
/// one iteration, keeping its best path so far (`result.stop_reason = "cancelled"`). `DELETE` does the same.
#[utoipa::path(post, path = "/v1/plans/{id}/cancel", tag = "plans", params(("id" = String, Path, description = "Job id")),
    responses((status = 202, description = "Cancellation requested; the record as it is now", body = JobView), (status = 400, description = "A query parameter: this route takes none", body = Problem, content_type = "application/problem+json"), (status = 404, body = Problem, content_type = "application/problem+json")))]
pub async fn cancel(
    State(st): State<AppState>,
    caller: Caller,
    ApiPath(id): ApiPath<String>,
    _: ApiQuery<NoQuery>,
) -> Result<(StatusCode, Json<JobView>), ApiError> {
    find(&st, &id, &caller).await?;
    let job = st
        .jobs
        .cancel(&id, &caller)
        .await?
        .ok_or_else(|| ApiError::NotFound(format!("no job {id}")))?;
    Ok((StatusCode::ACCEPTED, Json(job.view())))
}

/// Same as `POST /v1/plans/{id}/cancel`.
#[utoipa::path(delete, path = "/v1/plans/{id}", tag = "plans", params(("id" = String, Path, description = "Job id")),
    responses((status = 202, body = JobView), (status = 400, description = "A query parameter: this route takes none", body = Problem, content_type = "application/problem+json"), (status = 404, body = Problem, content_type = "application/problem+json")))]
pub async fn delete(
    st: State<AppState>,
    caller: Caller,
    id: ApiPath<String>,
    q: ApiQuery<NoQuery>,
) -> Result<(StatusCode, Json<JobView>), ApiError> {
    cancel(st, caller, id, q).await
}

/// Replan from the vehicle's current position.
///
/// A new job (202 + `Location`) from `from` to the job's goal through its via points not yet passed
/// (those before the point of the finished path nearest to `from`), over the same terrain with the
/// same planner, vehicle and cost, keeping out of the job's zones and the new ones in `airspace`
/// (one `buffer_m` for all: the larger). The same rules as a submit: the caller's tenant only,
/// `Idempotency-Key`, limits; problems in `from` or the new zones point into this body.
#[utoipa::path(post, path = "/v1/plans/{id}/replan", tag = "plans", request_body = uavplan_planner::scenario::replan::ReplanRequest,
    params(("id" = String, Path, description = "Job id of the path being flown"), SubmitQuery, ("Idempotency-Key" = Option<String>, Header, description = "Retry-safe replans")),
    responses(
        (status = 202, description = "Queued", body = JobView),
        (status = 200, description = "Finished within `wait`, or the same Idempotency-Key and request again: the job", body = JobView),
        (status = 400, description = "Malformed JSON (`malformed_json`), or a bad or unknown query parameter or header (`bad_parameter`)", body = Problem, content_type = "application/problem+json"),
        (status = 404, description = "No such job (or another tenant's)", body = Problem, content_type = "application/problem+json"),
        (status = 409, description = "The job has no finished path to replan from", body = Problem, content_type = "application/problem+json"),
        (status = 413, description = "Body too large", body = Problem, content_type = "application/problem+json"),
        (status = 415, description = "Not JSON", body = Problem, content_type = "application/problem+json"),
        (status = 422, description = "Invalid `from` or zones, or a limit exceeded, with `errors`", body = Problem, content_type = "application/problem+json"),
        (status = 429, description = "Submit rate per client exceeded (see Retry-After)", body = Problem, content_type = "application/problem+json"),
        (status = 503, description = "Queue full or shutting down (see Retry-After)", body = Problem, content_type = "application/problem+json"),
    ))]
pub async fn replan(
    State(st): State<AppState>,
    caller: Caller,
    ApiPath(id): ApiPath<String>,
    ApiQuery(q): ApiQuery<SubmitQuery>,
    headers: HeaderMap,
    ApiJson(body): ApiJson<uavplan_planner::scenario::replan::ReplanRequest>,
) -> Result<Response, ApiError> {
    use uavplan_planner::scenario::replan::{body_pointer, finish, replanned};
    let wait = wait_from(&q, &headers, st.jobs.settings().max_wait_s)?;
    let job = super::find(&st, &id, &caller).await?;
    let result = job.view().result.ok_or_else(|| {
        ApiError::Conflict(format!("job {id} has no finished path yet to replan from"))
    })?;
    let text = st
        .jobs
        .request_of(&id)
        .await?
        .ok_or_else(|| ApiError::NotFound(format!("no job {id}")))?;
    let old = uavplan_planner::scenario::parse_request(&text).map_err(ApiError::Internal)?;
    let all = replanned(&old, &body);
    let parsed = parse(&st, &all, &caller).await?;
    let old_zones = job.spec.airspace.zones.len();
    let checked = finish(all, parsed, &result.waypoints, &job.spec.via);
    queue(&st, caller, &headers, checked, wait, |p| {
        body_pointer(p, old_zones)
    })
    .await
}
