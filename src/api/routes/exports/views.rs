//! Views of a result for people and GIS: GeoJSON, KML and SVG plots. They are served for any result;
//! one that is not verified is marked (`X-Uavplan-Feasible: false`, GeoJSON `feasible: false` with
//! `infeasible_reason`, KML "NOT VERIFIED", plot titles "NOT VERIFIED").

use super::{
    blocking, checked, feasible_header, file, finished, flight, origin, unverified, yes_no,
};
use crate::api::auth::Caller;
use crate::api::error::{ApiError, Problem};
use crate::api::extract::{ApiPath, ApiQuery};
use crate::api::jobs::Job;
use crate::api::AppState;
use axum::extract::State;
use axum::http::{header, HeaderValue};
use axum::response::{IntoResponse, Response};
use serde::Deserialize;
use uavplan_outputs::export;
use uavplan_outputs::export::flight::{spray, whole, FlightPath, Thinning};
use uavplan_outputs::export::scene::Scene;
use uavplan_outputs::plot::SortieLines;
use uavplan_planner::plan::PlanResult;

/// Waypoint simplification for exports (the simplified polyline is re-verified on the exact terrain).
#[derive(Debug, Default, Deserialize, utoipa::IntoParams)]
#[into_params(parameter_in = Query)]
#[serde(deny_unknown_fields)]
pub struct SimplifyQuery {
    /// At most this many waypoints, at least 2 (refused with 422 if no such simplification stays verified).
    #[param(minimum = 2)]
    pub max_waypoints: Option<usize>,
    /// Douglas–Peucker tolerance (m) in [0, 10000], halved until the result verifies; none by
    /// default (every waypoint), and 0 is none.
    #[param(minimum = 0, maximum = 10000)]
    pub tolerance_m: Option<f64>,
}

/// The whole path thinned as the query asks (none by default).
fn thinned(job: &Job, r: &PlanResult, q: &SimplifyQuery) -> Result<FlightPath, ApiError> {
    let (tolerance_m, max_waypoints) = checked(q.tolerance_m, q.max_waypoints)?;
    let t = Thinning {
        tolerance_m,
        max_waypoints,
    };
    flight(job, r, whole(r), t, "the path")
}

/// Why the exported path is not verified (None when it is): the result's reason, or the
/// simplified path's.
fn not_verified(r: &PlanResult, f: &FlightPath) -> Option<String> {
    unverified(r).or_else(|| {
        (!f.simplified.verification.feasible).then(|| super::verdict(&f.simplified.verification))
    })
}

/// What GeoJSON and KML draw beside the path.
fn scene<'a>(
    job: &'a Job,
    f: &'a FlightPath,
    sortie_of: &'a [usize],
    why: Option<&'a str>,
) -> Scene<'a> {
    use uavplan_core::terrain::Terrain as _;
    Scene {
        airspace: &job.spec.airspace,
        via: &job.spec.via,
        segments: &f.segments,
        sortie_of,
        field: job.spec.coverage.as_ref().map(|c| &c.region),
        top: job.spec.terrain.extent().z,
        unverified: why,
    }
}

/// GeoJSON Feature (3D LineString, cost and energy in properties; `feasible: false` and
/// `infeasible_reason` when the plan is not verified); local coordinates, clearly marked, when the
/// mission has no origin. A plan with no-fly zones, via points or coverage is a FeatureCollection:
/// that Feature first, then the zones (Polygon; `name`, `floor_m`, `ceiling_m`; cylinders with 64
/// vertices), the via points (Point), the segments (LineString with `kind`) and the field (Polygon
/// with its exclusions as holes); property `feature` says which.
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
    blocking(move || {
        let f = thinned(&job, &r, &q)?;
        let s = &f.simplified;
        let why = not_verified(&r, &f);
        let mut props = serde_json::json!({"feature": "path", "plan_id": id, "algorithm": r.algorithm, "seed": r.seed, "length_m": r.length_m, "feasible": why.is_none(),
            "min_clearance_m": s.verification.min_clearance_m, "cost": r.cost, "energy": r.energy});
        if let Some(w) = &why {
            props["infeasible_reason"] = w.as_str().into();
        }
        let nums = export::scene::sortie_numbers(&r);
        let sc = scene(&job, &f, &nums, None);
        let g = export::scene::geojson_scene(job.spec.georef(), &s.points, props, &sc);
        let body = serde_json::to_string(&g).map_err(|e| ApiError::Internal(e.to_string()))?;
        let name = format!("{id}.geojson");
        Ok(file(body, "application/geo+json", name, &r, s))
    })
    .await
}

/// KML LineString, `altitudeMode absolute`, with folders for the no-fly zones (extruded polygons up
/// to `ceiling_m` or the terrain box's top, the floor as a second polygon), the via points, the spray
/// lines (styled LineStrings) and the field; a plan that is not verified is named "NOT VERIFIED: …"
/// with the reason as its description. Needs a geo-reference.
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
    blocking(move || {
        let o = origin(&job)?;
        let f = thinned(&job, &r, &q)?;
        let name = (job.spec.name.clone()).unwrap_or_else(|| format!("uavplan {id}"));
        let why = not_verified(&r, &f);
        let nums = export::scene::sortie_numbers(&r);
        let sc = scene(&job, &f, &nums, why.as_deref());
        let text = export::scene::kml_scene(o, f.points(), &name, &sc);
        let ctype = "application/vnd.google-earth.kml+xml";
        Ok(file(text, ctype, format!("{id}.kml"), &r, &f.simplified))
    })
    .await
}

/// The top view's zones, via points, field, spray lines, prescription and sorties (whose turn
/// colours then draw the spray lines).
fn overlay(job: &Job, r: &PlanResult) -> uavplan_outputs::plot::Overlay {
    let xy = |p: &[f64; 3]| [p[0], p[1]];
    let spans = spray(r.segments.as_deref().unwrap_or_default());
    let sorties: Vec<SortieLines> = (r.sorties.iter().flat_map(|s| &s.list))
        .map(|s| SortieLines::cut(&r.waypoints, (s.from, s.to), &spans))
        .collect();
    let coverage = job.spec.coverage.as_ref();
    uavplan_outputs::plot::Overlay {
        zones: (job.spec.airspace.zones.iter())
            .map(export::zones::outline)
            .collect(),
        via: job.spec.via.iter().map(xy).collect(),
        field: (coverage.iter())
            .flat_map(|c| c.region.rings().map(<[_]>::to_vec))
            .collect(),
        spray: match sorties.is_empty() {
            true => (spans.iter())
                .map(|&(a, b)| r.waypoints[a..=b].iter().map(xy).collect())
                .collect(),
            false => Vec::new(),
        },
        rates: coverage.and_then(|c| c.spraying.as_ref()?.prescription.clone()),
        sorties,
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
    /// its spray lines, a prescription's zones shaded by rate, each sortie in its own colour),
    /// `profile` (altitude over the terrain under the path, with the clearance band and a coverage
    /// mission's spray band) or `convergence` (best cost per iteration).
    #[param(pattern = "^(top|profile|convergence)$")]
    pub view: Option<String>,
}

/// The SVG of `view` (titled with `name`).
fn draw(job: &Job, r: &PlanResult, view: &str, name: &str) -> Result<String, ApiError> {
    let path = vec![(
        format!("{} ({:.1} m)", r.algorithm, r.length_m),
        r.waypoints.clone(),
    )];
    let spec = &job.spec;
    match view {
        "top" => uavplan_outputs::plot::top_view_with(
            &format!("{name}: top view"),
            &spec.terrain,
            &path,
            &overlay(job, r),
        ),
        "profile" => uavplan_outputs::plot::profile_with(
            &format!("{name}: vertical profile"),
            &spec.terrain,
            &path,
            spec.mission.min_clearance_m(),
            uavplan_outputs::plot::profile_datum(spec),
            agl_band(job, r).as_ref(),
        ),
        "convergence" => {
            uavplan_outputs::plot::plan_convergence(&format!("{name}: convergence"), r)
        }
        other => {
            return Err(ApiError::BadParameter(format!(
                "view = {other:?} must be top, profile or convergence"
            )))
        }
    }
    .map_err(ApiError::Internal)
}

/// An SVG plot of the result; a plan that is not verified has "NOT VERIFIED" in the title and
/// `X-Uavplan-Feasible: false`.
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
    let name = if r.feasible {
        name
    } else {
        format!("{name} (NOT VERIFIED)")
    };
    let feasible = r.feasible;
    let svg = tokio::task::spawn_blocking(move || draw(&job, &r, &view, &name))
        .await
        .map_err(|e| ApiError::Internal(e.to_string()))??;
    let h = [
        (
            header::CONTENT_TYPE,
            HeaderValue::from_static("image/svg+xml"),
        ),
        (
            feasible_header(),
            HeaderValue::from_static(yes_no(feasible)),
        ),
    ];
    Ok((h, svg).into_response())
}
