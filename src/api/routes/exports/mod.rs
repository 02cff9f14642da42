//! Exports of a finished plan: ground-station missions ([`missions`]: one file per sortie, and all of
//! them in a zip), GeoJSON/KML and SVG plots ([`views`]).
//!
//! Mission files are for flying, so they are served only for a verified plan (`feasible`, and the
//! simplified file verified again); otherwise 409 `infeasible_plan`, unless `?allow_infeasible=true`.
//! The views stay available for any result, marked when it is not verified.

pub mod missions;
pub mod views;

use crate::api::auth::Caller;
use crate::api::error::ApiError;
use crate::api::jobs::Job;
use crate::api::AppState;
use axum::http::{header, HeaderMap, HeaderName, HeaderValue};
use axum::response::{IntoResponse, Response};
use std::sync::Arc;
use uavplan_core::invalid::FieldError;
use uavplan_core::verify::Verification;
use uavplan_outputs::export::flight::{flight_path, Flight, FlightPath, Thinning};
use uavplan_outputs::export::Simplified;
use uavplan_planner::plan::coverage::SegmentKind;
use uavplan_planner::plan::PlanResult;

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

/// Runs `f` on the blocking pool: simplifying and verifying a large plan takes long enough to stall
/// the async workers that serve every other request.
async fn blocking<T: Send + 'static>(
    f: impl FnOnce() -> Result<T, ApiError> + Send + 'static,
) -> Result<T, ApiError> {
    (tokio::task::spawn_blocking(f).await).map_err(|e| ApiError::Internal(e.to_string()))?
}

/// Why the result is not verified, in words (None when it is): its `infeasible_reason`, else its
/// coverage note, else the verifier's verdict.
fn unverified(r: &PlanResult) -> Option<String> {
    if r.feasible {
        return None;
    }
    let note = r.coverage.as_ref().and_then(|c| c.note.clone());
    Some((r.infeasible_reason.clone().or(note)).unwrap_or_else(|| verdict(&r.verification)))
}

/// The verifier's verdict on a path it did not prove clear.
fn verdict(v: &Verification) -> String {
    match v.first_violation {
        Some(p) => format!(
            "the verifier found a violation at ({:.1}, {:.1}, {:.1}); least clearance {:.2} m",
            p[0], p[1], p[2], v.min_clearance_m
        ),
        None => format!(
            "the verifier could not prove the path clear; least clearance {:.2} m",
            v.min_clearance_m
        ),
    }
}

/// 409 `infeasible_plan` for a mission export of a plan that is not verified, unless `allow`.
fn flyable(id: &str, r: &PlanResult, allow: bool) -> Result<(), ApiError> {
    if let Some(why) = unverified(r).filter(|_| !allow) {
        return Err(ApiError::InfeasiblePlan(format!(
            "plan {id} is not verified safe to fly (feasible: false: {why}), so its mission files are withheld; add ?allow_infeasible=true to download them anyway"
        )));
    }
    Ok(())
}

/// 409 `conflict` for an ArduPilot mission file (`.waypoints`, or `firmware=ardupilot`) of a plan
/// whose spray segments have more than one rate when the request gave no `vehicle.pump`:
/// ArduPilot's `AC_Sprayer` meters one rate, set by a parameter, so flown as downloaded the file
/// would not apply the prescription. PX4 files set the pump level per segment and are served.
fn pumped(id: &str, job: &Job, r: &PlanResult, ardupilot: bool) -> Result<(), ApiError> {
    let spraying = job.spec.coverage.as_ref().and_then(|c| c.spraying.as_ref());
    if !ardupilot || spraying.is_some_and(|s| s.pump.is_some()) {
        return Ok(());
    }
    let mut rates: Vec<f64> = (r.segments.iter().flatten())
        .filter(|s| s.kind == SegmentKind::Spray)
        .filter_map(|s| s.rate_l_ha)
        .collect();
    rates.sort_by(f64::total_cmp);
    rates.dedup();
    if rates.len() > 1 {
        return Err(ApiError::Conflict(format!(
            "plan {id} sprays {} different rates ({} L/ha), and this ArduPilot file cannot set them: AC_Sprayer (DO_SPRAYER) meters the one rate its SPRAY_PUMP_RATE parameter sets, so flown as downloaded it would not apply the prescription. Give vehicle.pump {{servo, pwm_min, pwm_max}} (the pump's servo output) and plan again, and the file sets the pump with DO_SET_SERVO (183) at every rate change; or download mission.plan?firmware=px4, which sets it with DO_SET_ACTUATOR (187). path.geojson and path.kml carry each spray segment's rate_l_ha and speed_mps",
            rates.len(),
            rates.iter().map(|x| format!("{x}")).collect::<Vec<_>>().join(", ")
        )));
    }
    Ok(())
}

/// 409 `infeasible_plan` for a mission file that does not verify once simplified, unless `allow`.
fn verified(f: &FlightPath, what: &str, allow: bool) -> Result<(), ApiError> {
    let v = &f.simplified.verification;
    if v.feasible || allow {
        return Ok(());
    }
    Err(ApiError::InfeasiblePlan(format!(
        "{what} does not verify once simplified ({}), so it is withheld; ask for a smaller tolerance_m (0 keeps every waypoint) or a larger max_waypoints, or add ?allow_infeasible=true to download it anyway",
        verdict(v)
    )))
}

/// `tolerance_m` in [0, 10000] (0: no simplification) and `max_waypoints` at least 2, else 400.
fn checked(
    tolerance_m: Option<f64>,
    max_waypoints: Option<usize>,
) -> Result<(Option<f64>, Option<usize>), ApiError> {
    if let Some(t) = tolerance_m {
        if !(t.is_finite() && (0.0..=1e4).contains(&t)) {
            return Err(ApiError::BadParameter(format!(
                "tolerance_m = {t} must be in [0, 10000] (0 keeps every waypoint)"
            )));
        }
    }
    if max_waypoints.is_some_and(|n| n < 2) {
        return Err(ApiError::BadParameter(
            "max_waypoints must be at least 2".into(),
        ));
    }
    Ok((tolerance_m, max_waypoints))
}

/// Flight `f` of the job's result thinned as `t` asks; 422 naming `max_waypoints` (and `what`, the
/// file) when that thinning cannot be verified.
fn flight(
    job: &Job,
    r: &PlanResult,
    f: Flight,
    t: Thinning,
    what: &str,
) -> Result<FlightPath, ApiError> {
    flight_path(&job.spec, r, f, t).map_err(|e| {
        ApiError::Invalid(vec![FieldError::new(
            "?max_waypoints",
            format!("{what}: {e}"),
        )])
    })
}

fn origin(job: &Job) -> Result<&dyn uavplan_core::geo::Georef, ApiError> {
    job.spec.georef().ok_or_else(|| ApiError::Conflict("this export needs geo-referencing: submit the mission with `mission.origin` {lat, lon, alt_m}, or plan over a geo-referenced stored terrain".into()))
}

/// A download's headers: its type, its file name and whether what it holds is verified
/// (`X-Uavplan-Feasible`).
fn download(ctype: &'static str, name: &str, feasible: bool) -> HeaderMap {
    let mut h = HeaderMap::new();
    h.insert(header::CONTENT_TYPE, HeaderValue::from_static(ctype));
    if let Ok(v) = HeaderValue::from_str(&format!("attachment; filename=\"{name}\"")) {
        h.insert(header::CONTENT_DISPOSITION, v);
    }
    h.insert(
        feasible_header(),
        HeaderValue::from_static(yes_no(feasible)),
    );
    h
}

fn feasible_header() -> HeaderName {
    HeaderName::from_static("x-uavplan-feasible")
}

fn yes_no(b: bool) -> &'static str {
    if b {
        "true"
    } else {
        "false"
    }
}

/// One exported path: [`download`] plus how many waypoints it kept (`X-Uavplan-Waypoints`) at which
/// tolerance (`X-Uavplan-Tolerance-M`). Verified when the result and the simplified path both are.
fn file(
    body: impl IntoResponse,
    ctype: &'static str,
    name: String,
    r: &PlanResult,
    s: &Simplified,
) -> Response {
    let mut h = download(ctype, &name, r.feasible && s.verification.feasible);
    h.insert(
        HeaderName::from_static("x-uavplan-waypoints"),
        HeaderValue::from(s.points.len()),
    );
    if let Ok(v) = HeaderValue::from_str(&format!("{}", s.tolerance_m)) {
        h.insert(HeaderName::from_static("x-uavplan-tolerance-m"), v);
    }
    (h, body).into_response()
}
