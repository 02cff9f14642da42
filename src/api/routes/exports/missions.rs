//! Ground-station mission files: one flight each (a sortie of a mission split by
//! `vehicle.battery_wh`, else the whole plan), `.plan`, `.waypoints` and DJI WPML `.kmz`, and every
//! sortie's `.plan` and `.waypoints` in `sorties.zip`.

use super::{
    blocking, checked, download, file, finished, flight, flyable, origin, pumped, verified,
};
use crate::api::auth::Caller;
use crate::api::error::{ApiError, Problem};
use crate::api::extract::{ApiPath, ApiQuery};
use crate::api::jobs::Job;
use crate::api::AppState;
use axum::extract::State;
use axum::http::{HeaderName, HeaderValue};
use axum::response::{IntoResponse, Response};
use serde::Deserialize;
use uavplan_core::geo::Georef;
use uavplan_outputs::export::files::{kmz_file, plan_file, waypoints_file, zip};
use uavplan_outputs::export::flight::{flights, Flight, FlightPath, Thinning};
use uavplan_outputs::export::mission::{Firmware, MissionEnd};
use uavplan_planner::plan::PlanResult;

/// Declares a mission export's query: the route's own options, then those every mission file takes
/// (`max_waypoints`, `tolerance_m`, `end`, `allow_infeasible`), documented once here.
macro_rules! mission_query {
    ($(#[$meta:meta])* $name:ident { $($(#[$fmeta:meta])* $field:ident: $ty:ty,)* }) => {
        $(#[$meta])*
        #[derive(Debug, Default, Deserialize, utoipa::IntoParams)]
        #[into_params(parameter_in = Query)]
        #[serde(deny_unknown_fields)]
        pub struct $name {
            $($(#[$fmeta])* pub $field: $ty,)*
            /// At most this many waypoints per file, at least 2 (refused with 422 if no such
            /// simplification stays verified); wins over `tolerance_m`.
            #[param(minimum = 2)]
            pub max_waypoints: Option<usize>,
            /// Douglas–Peucker tolerance (m) in [0, 10000], default 0.5: the file keeps the verified
            /// clearance and every segment end (the tolerance is halved until the file verifies); 0
            /// keeps every waypoint.
            #[param(minimum = 0, maximum = 10000, default = 0.5)]
            pub tolerance_m: Option<f64>,
            /// After the last waypoint: `land` (default; `MAV_CMD_NAV_LAND` 21 where the flight
            /// ends, a vertical descent over its last verified waypoint), `rtl`
            /// (`MAV_CMD_NAV_RETURN_TO_LAUNCH` 20: the autopilot's own return, not checked against
            /// the terrain) or `none` (the vehicle holds over the last waypoint).
            #[param(inline)]
            pub end: Option<MissionEnd>,
            /// `true` exports a plan that is not verified (`feasible: false`), which is otherwise
            /// refused with 409 `infeasible_plan`; the download is then marked
            /// `X-Uavplan-Feasible: false`.
            #[param(default = false)]
            pub allow_infeasible: Option<bool>,
        }

        impl $name {
            /// The options every mission file takes, `tolerance_m` and `max_waypoints` checked.
            fn common(&self) -> Result<Common, ApiError> {
                Ok(Common {
                    thinning: checked(self.tolerance_m, self.max_waypoints)?,
                    end: self.end.unwrap_or_default(),
                    allow: self.allow_infeasible.unwrap_or(false),
                })
            }
        }
    };
}

/// The options every mission file takes: its thinning, its end and whether an unverified plan may
/// be exported.
#[derive(Clone, Copy)]
struct Common {
    thinning: (Option<f64>, Option<usize>),
    end: MissionEnd,
    allow: bool,
}

mission_query! {
    /// Options of `mission.waypoints`: which sortie, and those of every mission file.
    WaypointsQuery {
        /// The sortie, numbered from 1, of a mission split into sorties by `vehicle.battery_wh`
        /// (`result.sorties.list[k - 1]`): required when it has more than one (409 without); 1 is
        /// the whole plan for a plan that flies once.
        #[param(minimum = 1)]
        sortie: Option<usize>,
    }
}

mission_query! {
    /// Options of `mission.plan`: which sortie, the target autopilot, and those of every mission
    /// file.
    PlanQuery {
        /// The sortie, numbered from 1, as for `mission.waypoints`.
        #[param(minimum = 1)]
        sortie: Option<usize>,
        /// The autopilot, written as QGroundControl's `firmwareType`: `px4` (default, 12) or
        /// `ardupilot` (3). The items are the same for both but the sprayer command.
        #[param(inline)]
        firmware: Option<Firmware>,
    }
}

mission_query! {
    /// Options of `mission.kmz`: which sortie, and those of every mission file (`end` is WPML's
    /// `finishAction`: `land` = `autoLand`, `rtl` = `goHome`, `none` = `noAction`).
    KmzQuery {
        /// The sortie, numbered from 1, as for `mission.waypoints`.
        #[param(minimum = 1)]
        sortie: Option<usize>,
    }
}

mission_query! {
    /// Options of `sorties.zip`: the `.plan` files' autopilot, and those of every mission file
    /// (applied to each file).
    ZipQuery {
        /// The `.plan` files' autopilot: `px4` (default) or `ardupilot`.
        #[param(inline)]
        firmware: Option<Firmware>,
    }
}

/// The flight one mission file is for and the file's name (without extension): sortie `k`
/// (numbered from 1) when asked for, the whole plan when it flies once; 409 naming `sortie` and
/// the count for a mission of several sorties asked without it.
fn chosen(id: &str, r: &PlanResult, sortie: Option<usize>) -> Result<(Flight, String), ApiError> {
    let all = flights(r);
    let n = all.len();
    match sortie {
        None if n > 1 => Err(ApiError::Conflict(format!(
            "this mission has {n} sorties: ask for ?sortie=1..{n} (one file per sortie, numbered from 1), or sorties.zip for all of them"
        ))),
        None => Ok((all[0], id.to_string())),
        Some(k) if (1..=n).contains(&k) => Ok((all[k - 1], format!("{id}-sortie-{k}"))),
        Some(k) => Err(ApiError::BadParameter(format!(
            "sortie = {k} is out of range: sorties are numbered from 1, and this mission has {n}, so ask for sortie=1..{n}"
        ))),
    }
}

/// The geo-reference, the flight's verified path and the file name of a single mission file, or
/// why it is not served (`ardupilot`: an ArduPilot file, which needs one rate or `vehicle.pump`).
fn one_flight<'a>(
    id: &str,
    job: &'a Job,
    r: &PlanResult,
    sortie: Option<usize>,
    c: Common,
    ardupilot: bool,
) -> Result<(&'a dyn Georef, FlightPath, String), ApiError> {
    flyable(id, r, c.allow)?;
    pumped(id, job, r, ardupilot)?;
    let o = origin(job)?;
    let (f, name) = chosen(id, r, sortie)?;
    let what = label(r, sortie);
    let (t, n) = c.thinning;
    let fp = flight(job, r, f, Thinning::mission(t, n), &what)?;
    verified(&fp, &what, c.allow)?;
    Ok((o, fp, name))
}

/// "sortie k" for the problems about one sortie's file, "the mission file" otherwise.
fn label(r: &PlanResult, sortie: Option<usize>) -> String {
    match sortie {
        Some(k) if r.sorties.is_some() => format!("sortie {k}"),
        _ => "the mission file".into(),
    }
}

/// QGroundControl plan of one flight (`?sortie=k` of a mission with several sorties): takeoff at
/// its first waypoint, its waypoints, then the chosen end; absolute altitudes (frame 0), home on the
/// ground under its first waypoint; a coverage mission's sprayer on, off or to a new pump level
/// after the waypoint where that starts (`DO_SET_ACTUATOR` 187 at 2 × flow ÷ `max_flow_l_min` − 1
/// for PX4; `DO_SPRAYER` 216, or `DO_SET_SERVO` 183 with `vehicle.pump`, for ArduPilot);
/// the no-fly zones as `geoFence` exclusion polygons and circles (`buffer_m` applied; a zone with a
/// floor or ceiling that the flight enters horizontally is left out and named, by index, in
/// `X-Uavplan-Fence-Omitted`). Simplified to `tolerance_m` = 0.5 m by default and verified again.
/// Needs a geo-reference; served only for a verified plan (or with `allow_infeasible=true`).
#[utoipa::path(get, path = "/v1/plans/{id}/mission.plan", tag = "exports", params(("id" = String, Path, description = "Job id"), PlanQuery),
    responses((status = 200, description = "QGroundControl .plan JSON; with zones, header `X-Uavplan-Fence-Omitted` lists the zones (indices) not in the fence", content_type = "application/json", body = Object),
              (status = 404, body = Problem, content_type = "application/problem+json"),
              (status = 409, description = "No result yet; no geo-reference; a mission of several sorties asked without `sortie`; or `infeasible_plan`: the plan (or its simplified file) is not verified; or, for an ArduPilot file (`.waypoints`, `firmware=ardupilot`, the zip's `.waypoints`), a plan spraying several rates without `vehicle.pump`, whose pump that file could not set", body = Problem, content_type = "application/problem+json"),
              (status = 422, description = "Simplification refused", body = Problem, content_type = "application/problem+json")))]
pub async fn qgc_plan(
    State(st): State<AppState>,
    caller: Caller,
    ApiPath(id): ApiPath<String>,
    ApiQuery(q): ApiQuery<PlanQuery>,
) -> Result<Response, ApiError> {
    let ((job, r), c) = (finished(&st, &id, &caller).await?, q.common()?);
    blocking(move || {
        let fw = q.firmware.unwrap_or_default();
        let (o, fp, name) = one_flight(&id, &job, &r, q.sortie, c, fw == Firmware::Ardupilot)?;
        let (plan, omitted) = plan_file(&job.spec, o, &fp, c.end, fw);
        let body =
            serde_json::to_string_pretty(&plan).map_err(|e| ApiError::Internal(e.to_string()))?;
        let mut res = file(
            body,
            "application/json",
            format!("{name}.plan"),
            &r,
            &fp.simplified,
        );
        let names: Vec<String> = omitted.iter().map(|i| i.to_string()).collect();
        if let (false, Ok(v)) = (
            job.spec.airspace.is_empty(),
            HeaderValue::from_str(&names.join(",")),
        ) {
            res.headers_mut()
                .insert(HeaderName::from_static("x-uavplan-fence-omitted"), v);
        }
        Ok(res)
    })
    .await
}

/// Mission Planner / ArduPilot `QGC WPL 110` waypoints of one flight (`?sortie=k` of a mission with
/// several sorties): row 0 = home (the ground under its first waypoint), then takeoff, its waypoints
/// (a coverage mission's `DO_SPRAYER` 216 on/off after each of its spray segments' first/last
/// waypoint, or with `vehicle.pump` `DO_SET_SERVO` 183 at each pump level) and the chosen end, all frame 0 (AMSL) but RTL and the sprayer (frame 2). Simplified
/// to `tolerance_m` = 0.5 m by default and verified again. Needs a geo-reference; served only for a
/// verified plan (or with `allow_infeasible=true`).
#[utoipa::path(get, path = "/v1/plans/{id}/mission.waypoints", tag = "exports", params(("id" = String, Path, description = "Job id"), WaypointsQuery),
    responses((status = 200, description = "QGC WPL 110 text", content_type = "text/plain", body = String),
              (status = 404, body = Problem, content_type = "application/problem+json"),
              (status = 409, description = "No result yet; no geo-reference; a mission of several sorties asked without `sortie`; or `infeasible_plan`: the plan (or its simplified file) is not verified; or, for an ArduPilot file (`.waypoints`, `firmware=ardupilot`, the zip's `.waypoints`), a plan spraying several rates without `vehicle.pump`, whose pump that file could not set", body = Problem, content_type = "application/problem+json"),
              (status = 422, description = "Simplification refused", body = Problem, content_type = "application/problem+json")))]
pub async fn waypoints(
    State(st): State<AppState>,
    caller: Caller,
    ApiPath(id): ApiPath<String>,
    ApiQuery(q): ApiQuery<WaypointsQuery>,
) -> Result<Response, ApiError> {
    let what = ("text/plain; charset=utf-8", "waypoints", true);
    let write =
        |job: &Job, o: &dyn Georef, fp: &FlightPath, end| Ok(waypoints_file(&job.spec, o, fp, end));
    one_file(&st, &caller, id, (q.sortie, q.common()), what, write).await
}

/// DJI WPML of one flight (`?sortie=k` of a mission with several sorties), for DJI Pilot 2 and
/// FlightHub 2: a `.kmz` holding `wpmz/template.kml` and `wpmz/waylines.wpml` (namespace
/// `http://www.dji.com/wpmz/1.0.2`), one placemark per waypoint (WGS 84 lon/lat), heights
/// `relativeToStartPoint` (above the ground under the first waypoint, the take-off point), each
/// waypoint's speed, straight legs stopping at each waypoint; a mapping survey's imaging runs take a
/// photo every `coverage.camera.trigger_distance_m` (`multipleDistance` action groups from the run's
/// first to its last waypoint); no other action (a spray pump is not a WPML action). Aircraft:
/// Mavic 3M. Simplified to `tolerance_m` = 0.5 m by default and verified again. Needs a
/// geo-reference; served only for a verified plan (or with `allow_infeasible=true`).
#[utoipa::path(get, path = "/v1/plans/{id}/mission.kmz", tag = "exports", params(("id" = String, Path, description = "Job id"), KmzQuery),
    responses((status = 200, description = "A KMZ (zip) with `wpmz/template.kml` and `wpmz/waylines.wpml`", content_type = "application/vnd.google-earth.kmz", body = Binary),
              (status = 404, body = Problem, content_type = "application/problem+json"),
              (status = 409, description = "No result yet; no geo-reference; a mission of several sorties asked without `sortie`; or `infeasible_plan`: the plan (or its simplified file) is not verified", body = Problem, content_type = "application/problem+json"),
              (status = 422, description = "Simplification refused", body = Problem, content_type = "application/problem+json")))]
pub async fn kmz(
    State(st): State<AppState>,
    caller: Caller,
    ApiPath(id): ApiPath<String>,
    ApiQuery(q): ApiQuery<KmzQuery>,
) -> Result<Response, ApiError> {
    let what = ("application/vnd.google-earth.kmz", "kmz", false);
    let write = |job: &Job, o: &dyn Georef, fp: &FlightPath, end| {
        kmz_file(&job.spec, o, fp, end).map_err(ApiError::Internal)
    };
    one_file(&st, &caller, id, (q.sortie, q.common()), what, write).await
}

/// One flight's mission file: the sortie and the common options asked, (its content type, its
/// extension, whether it is an ArduPilot file: [`one_flight`]), its body written by `write` from the
/// flight.
async fn one_file<B: IntoResponse + Send + 'static>(
    st: &AppState,
    caller: &Caller,
    id: String,
    (sortie, common): (Option<usize>, Result<Common, ApiError>),
    (ctype, ext, ardupilot): (&'static str, &'static str, bool),
    write: impl FnOnce(&Job, &dyn Georef, &FlightPath, MissionEnd) -> Result<B, ApiError>
        + Send
        + 'static,
) -> Result<Response, ApiError> {
    let ((job, r), c) = (finished(st, &id, caller).await?, common?);
    blocking(move || {
        let (o, fp, name) = one_flight(&id, &job, &r, sortie, c, ardupilot)?;
        let body = write(&job, o, &fp, c.end)?;
        Ok(file(
            body,
            ctype,
            format!("{name}.{ext}"),
            &r,
            &fp.simplified,
        ))
    })
    .await
}

/// A binary file.
#[derive(utoipa::ToSchema)]
#[schema(value_type = String, format = Binary)]
pub struct Binary(pub Vec<u8>);

/// Every flight's mission files in one zip: `sortie-1.plan`, `sortie-1.waypoints`, `sortie-2.plan`, …
/// in flight order (a plan that flies once has `sortie-1.*` only), each exactly what
/// `mission.plan?sortie=k` and `mission.waypoints?sortie=k` give with the same options.
/// `X-Uavplan-Sorties` says how many. Needs a geo-reference; served only for a verified plan (or with
/// `allow_infeasible=true`).
#[utoipa::path(get, path = "/v1/plans/{id}/sorties.zip", tag = "exports", params(("id" = String, Path, description = "Job id"), ZipQuery),
    responses((status = 200, description = "A zip archive with a `.plan` and a `.waypoints` per sortie", content_type = "application/zip", body = Binary),
              (status = 404, body = Problem, content_type = "application/problem+json"),
              (status = 409, description = "No result yet; no geo-reference; or `infeasible_plan`: the plan (or a sortie's simplified file) is not verified; or, for an ArduPilot file (`.waypoints`, `firmware=ardupilot`, the zip's `.waypoints`), a plan spraying several rates without `vehicle.pump`, whose pump that file could not set", body = Problem, content_type = "application/problem+json"),
              (status = 422, description = "Simplification refused for a sortie", body = Problem, content_type = "application/problem+json")))]
pub async fn sorties_zip(
    State(st): State<AppState>,
    caller: Caller,
    ApiPath(id): ApiPath<String>,
    ApiQuery(q): ApiQuery<ZipQuery>,
) -> Result<Response, ApiError> {
    let ((job, r), c) = (finished(&st, &id, &caller).await?, q.common()?);
    blocking(move || {
        flyable(&id, &r, c.allow)?;
        pumped(&id, &job, &r, true)?;
        let (files, feasible) = sortie_files(&job, &r, q.firmware.unwrap_or_default(), c)?;
        let bytes = zip(&files).map_err(ApiError::Internal)?;
        let mut h = download("application/zip", &format!("{id}-sorties.zip"), feasible);
        h.insert(
            HeaderName::from_static("x-uavplan-sorties"),
            HeaderValue::from(files.len() / 2),
        );
        Ok((h, bytes).into_response())
    })
    .await
}

/// Files as `(name, contents)`.
type Files = Vec<(String, Vec<u8>)>;

/// Each flight's `.plan` and `.waypoints`, named `sortie-k.*`, and whether all of them verify.
fn sortie_files(
    job: &Job,
    r: &PlanResult,
    firmware: Firmware,
    c: Common,
) -> Result<(Files, bool), ApiError> {
    let o = origin(job)?;
    let ((t, n), end) = (c.thinning, c.end);
    let mut files = Vec::new();
    let mut feasible = r.feasible;
    for (k, f) in flights(r).into_iter().enumerate() {
        let what = format!("sortie {}", k + 1);
        let fp = flight(job, r, f, Thinning::mission(t, n), &what)?;
        verified(&fp, &what, c.allow)?;
        feasible &= fp.simplified.verification.feasible;
        let (plan, _) = plan_file(&job.spec, o, &fp, end, firmware);
        let plan =
            serde_json::to_vec_pretty(&plan).map_err(|e| ApiError::Internal(e.to_string()))?;
        files.push((format!("sortie-{}.plan", k + 1), plan));
        let wpl = waypoints_file(&job.spec, o, &fp, end);
        files.push((format!("sortie-{}.waypoints", k + 1), wpl.into_bytes()));
    }
    Ok((files, feasible))
}
