//! The OpenAPI document, generated from the handlers' annotations and the DTOs' doc comments.
//! `openapi/openapi.json` is this document, committed; a test fails when they differ
//! (regenerate with `cargo run -- openapi > openapi/openapi.json`).

use super::error::Problem;
use super::jobs::{JobLinks, JobStatus, JobView, Progress};
use super::routes::{events, exports, meta, plans};
use crate::cost::{CostTerms, PenaltyMode};
use crate::energy::{Energy, Vehicle};
use crate::geo::Origin;
use crate::invalid::FieldError;
use crate::plan::{PlanResult, StageReport};
use crate::scenario::{
    CostDto, Limits, MissionDto, PeakDto, PipelineDto, PlanRequest, PlannerDto, TerrainDto,
};
use crate::verify::Verification;
use axum::Json;
use utoipa::OpenApi;

/// The API description.
#[derive(OpenApi)]
#[openapi(
    info(title = "uavplan", description = "3D path planning for agricultural UAVs over terrain: submit a mission, watch the optimizer converge, fetch a verified waypoint polyline with its cost and energy.", license(name = "MIT OR Apache-2.0")),
    paths(plans::submit, plans::get, plans::cancel, plans::delete, events::events, exports::qgc_plan, exports::waypoints, exports::geojson, exports::kml, exports::plot, meta::viewer, meta::examples, meta::algorithms, meta::limits, meta::livez, meta::readyz, meta::metrics),
    components(schemas(Origin, PlanRequest, TerrainDto, PeakDto, MissionDto, PlannerDto, PipelineDto, CostDto, PenaltyMode, Vehicle, JobView, JobStatus, JobLinks, Progress, PlanResult, StageReport, CostTerms, Energy, Verification, Problem, FieldError, Limits, meta::AlgorithmInfo, meta::LimitsView)),
    tags((name = "plans", description = "Planning jobs"), (name = "exports", description = "Ground-station missions, GeoJSON/KML and plots of a finished plan"), (name = "meta", description = "Discovery and operations"))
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
