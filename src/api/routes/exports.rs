//! Exports of a finished plan: ground-station missions, GeoJSON/KML, and SVG plots.

use crate::api::auth::Caller;
use crate::api::error::{ApiError, Problem};
use crate::api::extract::{ApiPath, ApiQuery};
use crate::api::jobs::Job;
use crate::api::AppState;
use axum::extract::State;
use axum::http::{header, HeaderMap, HeaderName, HeaderValue};
use axum::response::{IntoResponse, Response};
use serde::Deserialize;
use std::sync::Arc;
use uavplan_core::invalid::FieldError;
use uavplan_core::verify::Band;
use uavplan_outputs::export;
use uavplan_outputs::export::mission::{Firmware, MissionEnd, MissionPath};
use uavplan_outputs::export::scene::Scene;
use uavplan_planner::plan::coverage::{Segment, SegmentKind};
use uavplan_planner::plan::PlanResult;

/// Waypoint simplification for exports (the simplified polyline is re-verified on the exact terrain).
#[derive(Debug, Default, Deserialize, utoipa::IntoParams)]
#[into_params(parameter_in = Query)]
#[serde(deny_unknown_fields)]
pub struct SimplifyQuery {
    /// At most this many waypoints, at least 2 (refused with 422 if no such simplification stays verified).
    #[param(minimum = 2)]
    pub max_waypoints: Option<usize>,
    /// Douglas–Peucker tolerance (m), in (0, 10000]; halved until the result verifies.
    #[param(exclusive_minimum = 0, maximum = 10000)]
    pub tolerance_m: Option<f64>,
}

/// Options of `mission.waypoints`: simplification and how the mission ends.
#[derive(Debug, Default, Deserialize, utoipa::IntoParams)]
#[into_params(parameter_in = Query)]
#[serde(deny_unknown_fields)]
pub struct WaypointsQuery {
    /// At most this many waypoints (refused with 422 if no such simplification stays verified).
    pub max_waypoints: Option<usize>,
    /// Douglas–Peucker tolerance (m); halved until the result verifies.
    pub tolerance_m: Option<f64>,
    /// After the last waypoint: `land` (default; `MAV_CMD_NAV_LAND` 21 at the goal, a vertical
    /// descent over the last verified waypoint), `rtl` (`MAV_CMD_NAV_RETURN_TO_LAUNCH` 20: the
    /// autopilot's own return, not checked against the terrain) or `none` (the vehicle holds over the goal).
    #[param(inline)]
    pub end: Option<MissionEnd>,
}

/// Options of `mission.plan`: simplification, how the mission ends, and the target autopilot.
#[derive(Debug, Default, Deserialize, utoipa::IntoParams)]
#[into_params(parameter_in = Query)]
#[serde(deny_unknown_fields)]
pub struct PlanQuery {
    /// At most this many waypoints (refused with 422 if no such simplification stays verified).
    pub max_waypoints: Option<usize>,
    /// Douglas–Peucker tolerance (m); halved until the result verifies.
    pub tolerance_m: Option<f64>,
    /// After the last waypoint: `land` (default; `MAV_CMD_NAV_LAND` 21 at the goal, a vertical
    /// descent over the last verified waypoint), `rtl` (`MAV_CMD_NAV_RETURN_TO_LAUNCH` 20: the
    /// autopilot's own return, not checked against the terrain) or `none` (the vehicle holds over the goal).
    #[param(inline)]
    pub end: Option<MissionEnd>,
    /// The autopilot, written as QGroundControl's `firmwareType`: `px4` (default, 12) or
    /// `ardupilot` (3). The items are the same for both.
    #[param(inline)]
    pub firmware: Option<Firmware>,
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
    max_waypoints: Option<usize>,
    tolerance_m: Option<f64>,
) -> Result<export::Simplified, ApiError> {
    if let Some(t) = tolerance_m {
        if !(t.is_finite() && t > 0.0 && t <= 1e4) {
            return Err(ApiError::BadParameter(format!(
                "tolerance_m = {t} must be in (0, 10000]"
            )));
        }
    }
    if max_waypoints.is_some_and(|n| n < 2) {
        return Err(ApiError::BadParameter(
            "max_waypoints must be at least 2".into(),
        ));
    }
    let bands = bands(job, r);
    export::simplify(
        &job.spec.terrain,
        &job.spec.mission,
        &job.spec.airspace,
        &r.waypoints,
        &bands,
        tolerance_m,
        max_waypoints,
    )
    .map_err(|e| ApiError::Invalid(vec![FieldError::new("?max_waypoints", e)]))
}

/// A coverage plan's segments as height bands (spray: `agl_m ± agl_tolerance_m`; turns and
/// approaches: at least its floor; transits: the mission's clearance), so a simplified export is
/// verified as the planner verified it; none for a plain plan.
fn bands(job: &Job, r: &PlanResult) -> Vec<Band> {
    let (Some(segs), Some(cov)) = (&r.segments, &job.spec.coverage) else {
        return Vec::new();
    };
    let m = &job.spec.mission;
    let (agl, tol) = (cov.band.agl_m, cov.band.tolerance_m);
    (segs.iter())
        .map(|g| {
            let (clearance, ceiling) = match g.kind {
                SegmentKind::Spray => (agl - tol, Some(agl + tol)),
                SegmentKind::Turn | SegmentKind::Approach => (agl - tol, None),
                SegmentKind::Transit => (m.min_clearance_m(), m.max_agl_m()),
            };
            Band {
                from: g.from,
                to: g.to,
                clearance,
                ceiling,
            }
        })
        .collect()
}

/// The result's segments as indices into the simplified waypoints (their ends are pinned, so each
/// is kept).
fn segments(r: &PlanResult, s: &export::Simplified) -> Vec<Segment> {
    let at = |i: usize| s.kept.binary_search(&i).unwrap_or_else(|k| k);
    (r.segments.iter().flatten())
        .map(|g| Segment {
            kind: g.kind,
            from: at(g.from),
            to: at(g.to),
        })
        .collect()
}

/// The spray segments' `(from, to)` waypoint indices.
fn spray(segs: &[Segment]) -> Vec<(usize, usize)> {
    (segs.iter())
        .filter(|g| g.kind == SegmentKind::Spray)
        .map(|g| (g.from, g.to))
        .collect()
}

/// What GeoJSON and KML draw beside the path.
fn scene<'a>(job: &'a Job, segs: &'a [Segment]) -> Scene<'a> {
    use uavplan_core::terrain::Terrain as _;
    Scene {
        airspace: &job.spec.airspace,
        via: &job.spec.via,
        segments: segs,
        field: job.spec.coverage.as_ref().map(|c| &c.region),
        top: job.spec.terrain.extent().z,
    }
}

/// The simplified path as a mission: home on the terrain under the start, ending as asked.
fn mission_path<'a>(
    job: &Job,
    o: &'a dyn uavplan_core::geo::Georef,
    s: &'a export::Simplified,
    end: Option<MissionEnd>,
    spray: &'a [(usize, usize)],
) -> MissionPath<'a> {
    use uavplan_core::terrain::Terrain as _;
    let start = s.points[0];
    MissionPath {
        origin: o,
        points: &s.points,
        ground_z: job.spec.terrain.height(start[0], start[1]),
        end: end.unwrap_or_default(),
        spray,
    }
}

fn origin(job: &Job) -> Result<&dyn uavplan_core::geo::Georef, ApiError> {
    job.spec.georef().ok_or_else(|| ApiError::Conflict("this export needs geo-referencing: submit the mission with `mission.origin` {lat, lon, alt_m}, or plan over a geo-referenced stored terrain".into()))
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

/// QGroundControl plan: takeoff, the waypoints, then the chosen end; absolute altitudes (frame 0),
/// home on the ground under the start; a coverage mission's sprayer on/off after each spray
/// segment's first/last waypoint (`DO_SPRAYER` 216 for ArduPilot, `DO_SET_ACTUATOR` 187 for PX4);
/// the no-fly zones as `geoFence` exclusion polygons and circles (`buffer_m` applied; a zone with a
/// floor or ceiling that the path enters horizontally is left out and named, by index, in
/// `X-Uavplan-Fence-Omitted`). Needs `mission.origin`.
#[utoipa::path(get, path = "/v1/plans/{id}/mission.plan", tag = "exports", params(("id" = String, Path, description = "Job id"), PlanQuery),
    responses((status = 200, description = "QGroundControl .plan JSON; with zones, header `X-Uavplan-Fence-Omitted` lists the zones (indices) not in the fence", content_type = "application/json", body = Object),
              (status = 404, body = Problem, content_type = "application/problem+json"), (status = 409, description = "No result yet, or no origin", body = Problem, content_type = "application/problem+json"),
              (status = 422, description = "Simplification refused", body = Problem, content_type = "application/problem+json")))]
pub async fn qgc_plan(
    State(st): State<AppState>,
    caller: Caller,
    ApiPath(id): ApiPath<String>,
    ApiQuery(q): ApiQuery<PlanQuery>,
) -> Result<Response, ApiError> {
    let (job, r) = finished(&st, &id, &caller).await?;
    let o = origin(&job)?;
    let s = simplified(&job, &r, q.max_waypoints, q.tolerance_m)?;
    let spray = spray(&segments(&r, &s));
    let m = mission_path(&job, o, &s, q.end, &spray);
    use uavplan_core::terrain::Terrain as _;
    let top = job.spec.terrain.extent().z;
    let (fence, omitted) = export::zones::geofence(o, &job.spec.airspace, top, &s.points);
    let plan = export::mission::qgc_plan(
        &m,
        q.firmware.unwrap_or_default(),
        job.spec.vehicle.cruise_speed_mps(),
        fence,
    );
    let body =
        serde_json::to_string_pretty(&plan).map_err(|e| ApiError::Internal(e.to_string()))?;
    let mut res = file(body, "application/json", format!("{id}.plan"), &s);
    let names: Vec<String> = omitted.iter().map(|i| i.to_string()).collect();
    if let (false, Ok(v)) = (
        job.spec.airspace.is_empty(),
        HeaderValue::from_str(&names.join(",")),
    ) {
        res.headers_mut()
            .insert(HeaderName::from_static("x-uavplan-fence-omitted"), v);
    }
    Ok(res)
}

/// Mission Planner / ArduPilot `QGC WPL 110` waypoints: row 0 = home (the ground under the start),
/// then takeoff, the waypoints (a coverage mission's `DO_SPRAYER` 216 on/off after each spray
/// segment's first/last waypoint) and the chosen end, all frame 0 (AMSL) but RTL and the sprayer
/// (frame 2). Needs `mission.origin`.
#[utoipa::path(get, path = "/v1/plans/{id}/mission.waypoints", tag = "exports", params(("id" = String, Path, description = "Job id"), WaypointsQuery),
    responses((status = 200, description = "QGC WPL 110 text", content_type = "text/plain", body = String),
              (status = 404, body = Problem, content_type = "application/problem+json"), (status = 409, body = Problem, content_type = "application/problem+json"),
              (status = 422, body = Problem, content_type = "application/problem+json")))]
pub async fn waypoints(
    State(st): State<AppState>,
    caller: Caller,
    ApiPath(id): ApiPath<String>,
    ApiQuery(q): ApiQuery<WaypointsQuery>,
) -> Result<Response, ApiError> {
    let (job, r) = finished(&st, &id, &caller).await?;
    let o = origin(&job)?;
    let s = simplified(&job, &r, q.max_waypoints, q.tolerance_m)?;
    let spray = spray(&segments(&r, &s));
    let text = export::mission::wpl(&mission_path(&job, o, &s, q.end, &spray));
    Ok(file(
        text,
        "text/plain; charset=utf-8",
        format!("{id}.waypoints"),
        &s,
    ))
}

/// GeoJSON Feature (3D LineString, cost and energy in properties); local coordinates, clearly marked,
/// when the mission has no origin. A plan with no-fly zones, via points or coverage is a
/// FeatureCollection: that Feature first, then the zones (Polygon; `name`, `floor_m`, `ceiling_m`;
/// cylinders with 64 vertices), the via points (Point), the segments (LineString with `kind`) and
/// the field (Polygon with its exclusions as holes); property `feature` says which.
#[utoipa::path(get, path = "/v1/plans/{id}/path.geojson", tag = "exports", params(("id" = String, Path, description = "Job id"), SimplifyQuery),
    responses((status = 200, description = "GeoJSON Feature, or FeatureCollection with zones, via points, segments and field", content_type = "application/geo+json", body = Object),
              (status = 404, body = Problem, content_type = "application/problem+json"), (status = 409, body = Problem, content_type = "application/problem+json"),
              (status = 422, body = Problem, content_type = "application/problem+json")))]
pub async fn geojson(
    State(st): State<AppState>,
    caller: Caller,
    ApiPath(id): ApiPath<String>,
    ApiQuery(q): ApiQuery<SimplifyQuery>,
) -> Result<Response, ApiError> {
    let (job, r) = finished(&st, &id, &caller).await?;
    let s = simplified(&job, &r, q.max_waypoints, q.tolerance_m)?;
    let props = serde_json::json!({"feature": "path", "plan_id": id, "algorithm": r.algorithm, "seed": r.seed, "length_m": r.length_m, "feasible": s.verification.feasible,
        "min_clearance_m": s.verification.min_clearance_m, "cost": r.cost, "energy": r.energy});
    let segs = segments(&r, &s);
    let g = export::scene::geojson_scene(job.spec.georef(), &s.points, props, &scene(&job, &segs));
    let body = serde_json::to_string(&g).map_err(|e| ApiError::Internal(e.to_string()))?;
    Ok(file(
        body,
        "application/geo+json",
        format!("{id}.geojson"),
        &s,
    ))
}

/// KML LineString, `altitudeMode absolute`, with folders for the no-fly zones (extruded polygons up
/// to `ceiling_m` or the terrain box's top, the floor as a second polygon), the via points, the spray
/// lines (styled LineStrings) and the field. Needs `mission.origin`.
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
    let s = simplified(&job, &r, q.max_waypoints, q.tolerance_m)?;
    let name = job
        .spec
        .name
        .clone()
        .unwrap_or_else(|| format!("uavplan {id}"));
    let segs = segments(&r, &s);
    Ok(file(
        export::scene::kml_scene(o, &s.points, &name, &scene(&job, &segs)),
        "application/vnd.google-earth.kml+xml",
        format!("{id}.kml"),
        &s,
    ))
}

/// The top view's zones, via points, field and spray lines.
fn overlay(job: &Job, r: &PlanResult) -> uavplan_outputs::plot::Overlay {
    let xy = |p: &[f64; 3]| [p[0], p[1]];
    let spray = spray(r.segments.as_deref().unwrap_or_default());
    uavplan_outputs::plot::Overlay {
        zones: job
            .spec
            .airspace
            .zones
            .iter()
            .map(export::zones::outline)
            .collect(),
        via: job.spec.via.iter().map(xy).collect(),
        field: (job.spec.coverage.iter())
            .flat_map(|c| c.region.rings().map(<[_]>::to_vec))
            .collect(),
        spray: (spray.iter())
            .map(|&(a, b)| r.waypoints[a..=b].iter().map(xy).collect())
            .collect(),
    }
}

/// A coverage mission's spray band over its spray segments.
fn agl_band(job: &Job, r: &PlanResult) -> Option<uavplan_outputs::plot::AglBand> {
    let b = job.spec.coverage.as_ref()?.band;
    Some(uavplan_outputs::plot::AglBand {
        lo: b.agl_m - b.tolerance_m,
        hi: b.agl_m + b.tolerance_m,
        spans: spray(r.segments.as_deref().unwrap_or_default()),
    })
}

/// Which plot.
#[derive(Debug, Deserialize, utoipa::IntoParams)]
#[into_params(parameter_in = Query)]
#[serde(deny_unknown_fields)]
pub struct PlotQuery {
    /// `top` (terrain contours with the path, no-fly zones hatched, via points, a coverage field and
    /// its spray lines), `profile` (altitude over the terrain under the path, with the clearance band
    /// and a coverage mission's spray band) or `convergence` (best cost per iteration).
    #[param(pattern = "^(top|profile|convergence)$")]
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
        "top" => uavplan_outputs::plot::top_view_with(
            &format!("{name}: top view"),
            &job.spec.terrain,
            &path,
            &overlay(&job, &r),
        )
        .map_err(ApiError::Internal),
        "profile" => uavplan_outputs::plot::profile_with(
            &format!("{name}: vertical profile"),
            &job.spec.terrain,
            &path,
            job.spec.mission.min_clearance_m(),
            uavplan_outputs::plot::profile_datum(&job.spec),
            agl_band(&job, &r).as_ref(),
        )
        .map_err(ApiError::Internal),
        "convergence" => {
            uavplan_outputs::plot::plan_convergence(&format!("{name}: convergence"), &r)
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
