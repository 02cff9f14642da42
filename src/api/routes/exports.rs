//! Exports of a finished plan: ground-station missions, GeoJSON/KML, and SVG plots.

use crate::api::auth::Caller;
use crate::api::error::{ApiError, Problem};
use crate::api::extract::{ApiPath, ApiQuery};
use crate::api::jobs::Job;
use crate::api::AppState;
use crate::export;
use crate::invalid::FieldError;
use crate::plan::PlanResult;
use axum::extract::State;
use axum::http::{header, HeaderMap, HeaderName, HeaderValue};
use axum::response::{IntoResponse, Response};
use serde::Deserialize;
use std::sync::Arc;

/// Waypoint simplification for exports (the simplified polyline is re-verified on the exact terrain).
#[derive(Debug, Default, Deserialize, utoipa::IntoParams)]
#[serde(deny_unknown_fields)]
pub struct SimplifyQuery {
    /// At most this many waypoints (refused with 422 if no such simplification stays verified).
    pub max_waypoints: Option<usize>,
    /// Douglas–Peucker tolerance (m); halved until the result verifies.
    pub tolerance_m: Option<f64>,
}

async fn finished(
    st: &AppState,
    id: &str,
    caller: &Caller,
) -> Result<(Arc<Job>, Arc<PlanResult>), ApiError> {
    let job = super::find(st, id, caller).await?;
    let r = job.state().result.ok_or_else(|| {
        ApiError::Conflict(format!(
            "job {id} has no result yet (status {})",
            job.state().status.as_str()
        ))
    })?;
    Ok((job, r))
}

fn simplified(
    job: &Job,
    r: &PlanResult,
    q: &SimplifyQuery,
) -> Result<export::Simplified, ApiError> {
    if let Some(t) = q.tolerance_m {
        if !(t.is_finite() && t > 0.0 && t <= 1e4) {
            return Err(ApiError::Invalid(vec![FieldError::new(
                "?tolerance_m",
                format!("tolerance_m = {t} must be in (0, 10000]"),
            )]));
        }
    }
    if q.max_waypoints.is_some_and(|n| n < 2) {
        return Err(ApiError::Invalid(vec![FieldError::new(
            "?max_waypoints",
            "max_waypoints must be at least 2",
        )]));
    }
    export::simplify(
        &job.spec.terrain,
        &job.spec.mission,
        &r.waypoints,
        q.tolerance_m,
        q.max_waypoints,
    )
    .map_err(|e| ApiError::Invalid(vec![FieldError::new("?max_waypoints", e)]))
}

fn origin(job: &Job) -> Result<crate::geo::Origin, ApiError> {
    job.spec.origin.ok_or_else(|| ApiError::Conflict("this export needs geo-referencing: submit the mission with `mission.origin` {lat, lon, alt_m}".into()))
}

fn file(body: String, ctype: &'static str, name: String, s: &export::Simplified) -> Response {
    let mut h = HeaderMap::new();
    h.insert(header::CONTENT_TYPE, HeaderValue::from_static(ctype));
    if let Ok(v) = HeaderValue::from_str(&format!("attachment; filename=\"{name}\"")) {
        h.insert(header::CONTENT_DISPOSITION, v);
    }
    h.insert(
        HeaderName::from_static("x-uavplan-feasible"),
        HeaderValue::from_static(if s.verification.feasible {
            "true"
        } else {
            "false"
        }),
    );
    h.insert(
        HeaderName::from_static("x-uavplan-waypoints"),
        HeaderValue::from(s.points.len()),
    );
    if let Ok(v) = HeaderValue::from_str(&format!("{}", s.tolerance_m)) {
        h.insert(HeaderName::from_static("x-uavplan-tolerance-m"), v);
    }
    (h, body).into_response()
}

/// QGroundControl plan (absolute altitudes, home = start). Needs `mission.origin`.
#[utoipa::path(get, path = "/v1/plans/{id}/mission.plan", tag = "exports", params(("id" = String, Path, description = "Job id"), SimplifyQuery),
    responses((status = 200, description = "QGroundControl .plan JSON", content_type = "application/json", body = Object),
              (status = 404, body = Problem, content_type = "application/problem+json"), (status = 409, description = "No result yet, or no origin", body = Problem, content_type = "application/problem+json"),
              (status = 422, description = "Simplification refused", body = Problem, content_type = "application/problem+json")))]
pub async fn qgc_plan(
    State(st): State<AppState>,
    caller: Caller,
    ApiPath(id): ApiPath<String>,
    ApiQuery(q): ApiQuery<SimplifyQuery>,
) -> Result<Response, ApiError> {
    let (job, r) = finished(&st, &id, &caller).await?;
    let o = origin(&job)?;
    let s = simplified(&job, &r, &q)?;
    let body =
        serde_json::to_string_pretty(&export::qgc_plan(&o, &s.points, job.spec.vehicle.speed_mps))
            .map_err(|e| ApiError::Internal(e.to_string()))?;
    Ok(file(body, "application/json", format!("{id}.plan"), &s))
}

/// Mission Planner / ArduPilot `QGC WPL 110` waypoints (row 0 = home). Needs `mission.origin`.
#[utoipa::path(get, path = "/v1/plans/{id}/mission.waypoints", tag = "exports", params(("id" = String, Path, description = "Job id"), SimplifyQuery),
    responses((status = 200, description = "QGC WPL 110 text", content_type = "text/plain", body = String),
              (status = 404, body = Problem, content_type = "application/problem+json"), (status = 409, body = Problem, content_type = "application/problem+json"),
              (status = 422, body = Problem, content_type = "application/problem+json")))]
pub async fn waypoints(
    State(st): State<AppState>,
    caller: Caller,
    ApiPath(id): ApiPath<String>,
    ApiQuery(q): ApiQuery<SimplifyQuery>,
) -> Result<Response, ApiError> {
    let (job, r) = finished(&st, &id, &caller).await?;
    let o = origin(&job)?;
    let s = simplified(&job, &r, &q)?;
    Ok(file(
        export::wpl(&o, &s.points),
        "text/plain; charset=utf-8",
        format!("{id}.waypoints"),
        &s,
    ))
}

/// GeoJSON Feature (3D LineString, cost and energy in properties); local coordinates, clearly marked,
/// when the mission has no origin.
#[utoipa::path(get, path = "/v1/plans/{id}/path.geojson", tag = "exports", params(("id" = String, Path, description = "Job id"), SimplifyQuery),
    responses((status = 200, description = "GeoJSON Feature", content_type = "application/geo+json", body = Object),
              (status = 404, body = Problem, content_type = "application/problem+json"), (status = 409, body = Problem, content_type = "application/problem+json"),
              (status = 422, body = Problem, content_type = "application/problem+json")))]
pub async fn geojson(
    State(st): State<AppState>,
    caller: Caller,
    ApiPath(id): ApiPath<String>,
    ApiQuery(q): ApiQuery<SimplifyQuery>,
) -> Result<Response, ApiError> {
    let (job, r) = finished(&st, &id, &caller).await?;
    let s = simplified(&job, &r, &q)?;
    let props = serde_json::json!({"plan_id": id, "algorithm": r.algorithm, "seed": r.seed, "length_m": r.length_m, "feasible": s.verification.feasible,
        "min_clearance_m": s.verification.min_clearance_m, "cost": r.cost, "energy": r.energy});
    let body = serde_json::to_string(&export::geojson(job.spec.origin.as_ref(), &s.points, props))
        .map_err(|e| ApiError::Internal(e.to_string()))?;
    Ok(file(
        body,
        "application/geo+json",
        format!("{id}.geojson"),
        &s,
    ))
}

/// KML LineString, `altitudeMode absolute`. Needs `mission.origin`.
#[utoipa::path(get, path = "/v1/plans/{id}/path.kml", tag = "exports", params(("id" = String, Path, description = "Job id"), SimplifyQuery),
    responses((status = 200, description = "KML document", content_type = "application/vnd.google-earth.kml+xml", body = String),
              (status = 404, body = Problem, content_type = "application/problem+json"), (status = 409, body = Problem, content_type = "application/problem+json"),
              (status = 422, body = Problem, content_type = "application/problem+json")))]
pub async fn kml(
    State(st): State<AppState>,
    caller: Caller,
    ApiPath(id): ApiPath<String>,
    ApiQuery(q): ApiQuery<SimplifyQuery>,
) -> Result<Response, ApiError> {
    let (job, r) = finished(&st, &id, &caller).await?;
    let o = origin(&job)?;
    let s = simplified(&job, &r, &q)?;
    let name = job
        .spec
        .name
        .clone()
        .unwrap_or_else(|| format!("uavplan {id}"));
    Ok(file(
        export::kml(&o, &s.points, &name),
        "application/vnd.google-earth.kml+xml",
        format!("{id}.kml"),
        &s,
    ))
}

/// Which plot.
#[derive(Debug, Deserialize, utoipa::IntoParams)]
#[serde(deny_unknown_fields)]
pub struct PlotQuery {
    /// `top` (terrain contours with the path), `profile` (altitude over the terrain under the path,
    /// with the clearance band) or `convergence` (best cost per iteration).
    pub view: Option<String>,
}

/// An SVG plot of the result.
#[utoipa::path(get, path = "/v1/plans/{id}/plot.svg", tag = "exports", params(("id" = String, Path, description = "Job id"), PlotQuery),
    responses((status = 200, description = "SVG image", content_type = "image/svg+xml", body = String),
              (status = 400, body = Problem, content_type = "application/problem+json"),
              (status = 404, body = Problem, content_type = "application/problem+json"), (status = 409, body = Problem, content_type = "application/problem+json")))]
pub async fn plot(
    State(st): State<AppState>,
    caller: Caller,
    ApiPath(id): ApiPath<String>,
    ApiQuery(q): ApiQuery<PlotQuery>,
) -> Result<Response, ApiError> {
    let (job, r) = finished(&st, &id, &caller).await?;
    let view = q.view.unwrap_or_else(|| "top".into());
    let name = job.spec.name.clone().unwrap_or_else(|| "plan".into());
    let path = vec![(
        format!("{} ({:.1} m)", r.algorithm, r.length_m),
        r.waypoints.clone(),
    )];
    let svg = tokio::task::spawn_blocking(move || match view.as_str() {
        "top" => crate::plot::top_view(&format!("{name}: top view"), &job.spec.terrain, &path)
            .map_err(ApiError::Internal),
        "profile" => crate::plot::profile(
            &format!("{name}: vertical profile"),
            &job.spec.terrain,
            &path,
            job.spec.mission.min_clearance_m(),
        )
        .map_err(ApiError::Internal),
        "convergence" => {
            let pts: Vec<(f64, f64)> = r
                .convergence
                .iter()
                .enumerate()
                .filter(|(_, c)| c.is_finite())
                .map(|(i, c)| (i as f64, *c))
                .collect();
            crate::plot::lines(
                &format!("{name}: convergence"),
                "iteration",
                "best cost",
                &[(r.algorithm.to_string(), pts)],
            )
            .map_err(ApiError::Internal)
        }
        other => Err(ApiError::BadParameter(format!(
            "view = {other:?} must be top, profile or convergence"
        ))),
    })
    .await
    .map_err(|e| ApiError::Internal(e.to_string()))??;
    Ok(([(header::CONTENT_TYPE, "image/svg+xml")], svg).into_response())
}
