//! The OpenAPI document, generated from the handlers' annotations and the DTOs' doc comments.
//! `openapi/openapi.json` is this document, committed; a test fails when they differ
//! (regenerate with `cargo run -- openapi > openapi/openapi.json`).

use super::error::Problem;
use super::jobs::{JobLinks, JobStatus, JobView, Progress};
use super::routes::{events, exports, meta, plans, terrains};
use axum::Json;
use uavplan_core::cost::{CostTerms, PenaltyMode};
use uavplan_core::energy::Energy;
use uavplan_core::geo::Origin;
use uavplan_core::invalid::FieldError;
use uavplan_core::verify::Verification;
use uavplan_planner::plan::{PlanResult, StageReport};
use uavplan_planner::scenario::airspace::LonLat;
use uavplan_planner::scenario::{
    AirspaceDto, CostDto, GeoPoint, Limits, MissionDto, MissionPoint, PeakDto, PipelineDto,
    PlanRequest, PlanePoint, PlannerDto, TerrainDto, VehicleDto, VehicleKind, ZoneDto, ZoneKind,
};
use utoipa::openapi::extensions::Extensions;
use utoipa::openapi::link::LinkBuilder;
use utoipa::openapi::path::ParameterIn;
use utoipa::openapi::security::{HttpAuthScheme, HttpBuilder, SecurityRequirement, SecurityScheme};
use utoipa::openapi::{ContentBuilder, Ref, RefOr, ResponseBuilder};
use utoipa::{Modify, OpenApi};

/// API keys: a bearer scheme for the whole API, also allowed without a key (`{}`) because auth is off
/// by default; every `/v1/…` operation and `/metrics` documents the 401 it gives when auth is on, the
/// others need no key (`security: []`).
struct Security;

impl Modify for Security {
    fn modify(&self, api: &mut utoipa::openapi::OpenApi) {
        let comps = api.components.get_or_insert_with(Default::default);
        comps.add_security_scheme(
            "bearer",
            SecurityScheme::Http(
                HttpBuilder::new()
                    .scheme(HttpAuthScheme::Bearer)
                    .description(Some("API key (`uavplan keygen`), needed when the service runs with `auth = \"api_key\"`. The events route also takes it as `?access_token=`."))
                    .build(),
            ),
        );
        // Declared once for the whole API, so that generators type every operation's client as
        // "with or without a key" (openapi-python-client types an operation that lists its own
        // `security` as needing an authenticated client, even when `{}` is one of the options).
        api.security = Some(vec![
            SecurityRequirement::default(),
            SecurityRequirement::new("bearer", Vec::<String>::new()),
        ]);
        for (path, item) in api.paths.paths.iter_mut() {
            let ops = [&mut item.get, &mut item.post, &mut item.delete];
            if !(path.starts_with("/v1/") || path == "/metrics") {
                // Probes, the viewer and the spec never take a key.
                ops.into_iter()
                    .flatten()
                    .for_each(|op| op.security = Some(Vec::new()));
                continue;
            }
            for op in ops.into_iter().flatten() {
                let problem = ContentBuilder::new()
                    .schema(Some(Ref::from_schema_name("Problem")))
                    .build();
                let has_params = path.contains('{')
                    || op.parameters.as_ref().is_some_and(|p| {
                        p.iter()
                            .any(|p| matches!(p.parameter_in, ParameterIn::Query))
                    });
                if has_params {
                    op.responses
                        .responses
                        .entry("400".into())
                        .or_insert_with(|| {
                            RefOr::T(
                                ResponseBuilder::new()
                                    .description("A path or query parameter that does not parse, or a query value out of its documented range (`bad_parameter`)")
                                    .content("application/problem+json", problem.clone())
                                    .build(),
                            )
                        });
                }
                op.responses.responses.insert(
                    "401".into(),
                    RefOr::T(
                        ResponseBuilder::new()
                            .description(
                                "API key missing or not valid (only with `auth = \"api_key\"`)",
                            )
                            .content("application/problem+json", problem)
                            .build(),
                    ),
                );
            }
        }
    }
}

/// Every KML, KMZ, SVG and zip response also as `application/octet-stream` (second, so that the file's
/// own type stays first): what `Accept: application/octet-stream` gets ([`super::media`]).
struct FileBytes;

impl Modify for FileBytes {
    fn modify(&self, api: &mut utoipa::openapi::OpenApi) {
        let bytes = ContentBuilder::new()
            .schema(Some(Ref::from_schema_name("Binary")))
            .build();
        for item in api.paths.paths.values_mut() {
            for op in [&mut item.get, &mut item.post].into_iter().flatten() {
                for r in op.responses.responses.values_mut() {
                    let RefOr::T(r) = r else { continue };
                    if r.content
                        .keys()
                        .any(|k| super::media::FILE_TYPES.contains(&k.as_str()))
                    {
                        r.content.insert(super::media::BYTES.into(), bytes.clone());
                    }
                }
            }
        }
    }
}

/// OpenAPI links from a submit's answer (200 or 202) to every operation on the job, with `id` taken
/// from the answer's body: what lets a client (and schemathesis's stateful phase) follow a submit.
struct Links;

impl Modify for Links {
    fn modify(&self, api: &mut utoipa::openapi::OpenApi) {
        let targets = [
            ("get", "Read the job"),
            ("cancel", "Cancel the job"),
            ("delete", "Cancel the job"),
            ("events", "Follow the job's progress"),
            ("geojson", "The path as GeoJSON"),
            ("kml", "The path as KML"),
            ("qgc_plan", "The QGroundControl mission"),
            ("waypoints", "The Mission Planner waypoints"),
            ("kmz", "The DJI WPML mission"),
            ("sorties_zip", "Every sortie's mission files in a zip"),
            ("plot", "An SVG plot"),
        ];
        let Some(submit) = api
            .paths
            .paths
            .get_mut("/v1/plans")
            .and_then(|p| p.post.as_mut())
        else {
            return;
        };
        for status in ["200", "202"] {
            let Some(RefOr::T(r)) = submit.responses.responses.get_mut(status) else {
                continue;
            };
            for (op, what) in targets {
                // utoipa 5.5 serialises `Link::operation_id` as `operation_id` (its `Link` lacks the
                // camelCase renaming), which is no Link Object field: `operationId` goes in through
                // the link's flattened extension map instead.
                let mut id = Extensions::default();
                id.insert("operationId".into(), op.into());
                let link = LinkBuilder::new()
                    .parameter("id", "$response.body#/id")
                    .description(what)
                    .extensions(Some(id))
                    .build();
                r.links.insert(op.to_string(), RefOr::T(link));
            }
        }
    }
}

/// The API description.
#[derive(OpenApi)]
#[openapi(
    info(title = "uavplan", description = "3D path planning for agricultural UAVs over terrain: submit a mission, watch the optimizer converge, fetch a verified waypoint polyline with its cost and energy.", license(name = "MIT OR Apache-2.0")),
    paths(plans::submit, plans::list, plans::get, plans::cancel, plans::replan, plans::delete, events::events, exports::missions::qgc_plan, exports::missions::waypoints, exports::missions::kmz, exports::missions::sorties_zip, exports::views::geojson, exports::views::kml, exports::views::plot, terrains::upload, terrains::list, terrains::get, terrains::delete, terrains::plot, meta::viewer, meta::examples, meta::algorithms, meta::limits, meta::livez, meta::readyz, meta::metrics),
    components(schemas(Origin, PlanRequest, TerrainDto, PeakDto, MissionDto, MissionPoint, GeoPoint, AirspaceDto, ZoneDto, ZoneKind, PlanePoint, LonLat, uavplan_planner::scenario::replan::ReplanRequest, uavplan_core::verify::ZoneViolation, PlannerDto, PipelineDto, CostDto, PenaltyMode, uavplan_core::cost::Collision, VehicleDto, VehicleKind, JobView, super::jobs::JobFields, super::jobs::list::JobListItem, super::jobs::list::JobPage, JobStatus, JobLinks, Progress, super::jobs::ProgressStage, PlanResult, StageReport, uavplan_planner::plan::StagePoint, CostTerms, Energy, Verification, Problem, FieldError, Limits, meta::AlgorithmInfo, meta::LimitsView, uavplan_planner::scenario::coverage::CoverageDto, uavplan_planner::scenario::spraying::WindDto, uavplan_planner::scenario::coverage::PolygonDto, uavplan_planner::scenario::coverage::LonLat, uavplan_planner::scenario::coverage::GeoJsonPolygon, uavplan_core::coverage::Pattern, uavplan_planner::plan::coverage::Segment, uavplan_planner::plan::coverage::SegmentKind, uavplan_planner::plan::coverage::CoverageReport, uavplan_planner::plan::coverage::Sortie, uavplan_planner::plan::coverage::SortieReport, super::routes::events::StreamEvent, uavplan_planner::plan::coverage::GeoPosition, exports::missions::Binary, uavplan_core::terrain::raster::Metadata, uavplan_core::dem::Format, terrains::TerrainList)),
    modifiers(&Security, &Links, &FileBytes),
    tags((name = "plans", description = "Planning jobs"), (name = "exports", description = "Ground-station missions, GeoJSON/KML and plots of a finished plan"), (name = "terrains", description = "Stored DEM files (GeoTIFF, Esri ASCII) to plan over"), (name = "meta", description = "Discovery and operations"))
)]
pub struct ApiDoc;

/// The document as pretty JSON (what `openapi/openapi.json` holds).
pub fn document() -> String {
    ApiDoc::openapi()
        .to_pretty_json()
        .expect("the OpenAPI document serialises")
        + "\n"
}

/// `GET /openapi.json`.
pub async fn spec() -> Json<utoipa::openapi::OpenApi> {
    Json(ApiDoc::openapi())
}

#[cfg(test)]
mod tests {
    #[test]
    fn the_committed_openapi_file_is_what_the_code_generates() {
        let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("openapi/openapi.json");
        let committed = std::fs::read_to_string(&path).unwrap_or_default();
        assert!(
            committed == super::document(),
            "openapi/openapi.json is stale: run `cargo run -- openapi > openapi/openapi.json`"
        );
    }
}
