//! The request/scenario JSON (the shape of `examples/scenarios/*.json`) and its parsing into validated
//! core types. Parse at the edge: [`PlanRequest::into_spec`] is the only way to a [`PlanSpec`], and
//! every rejection names its field with a JSON pointer and the limit it broke.
//!
//! One module per concern: [`terrain`] (terrain sources), [`mission`] (mission points and the safety
//! envelope), [`planner`] (planner and cost settings), [`vehicle`] (the vehicle and its kind),
//! [`limits`]; `checks` is the error accumulator they share.

pub mod airspace;
pub mod camera;
mod checks;
pub mod corridor;
pub mod coverage;
pub mod generate;
pub mod limits;
mod misread;
pub mod mission;
mod place;
pub mod planner;
pub mod prescription;
pub mod replan;
pub mod spraying;
pub mod terrain;
#[cfg(test)]
mod tests;
pub mod vehicle;

pub use airspace::{AirspaceDto, PlanePoint, ZoneDto, ZoneKind};
pub use limits::Limits;
pub use mission::{GeoPoint, MissionDto, MissionPoint};
pub use planner::{
    CostDto, PipelineDto, PlannerConfig, PlannerDto, Stages, DEFAULT_CONTROL_POINTS,
    DEFAULT_ITERATIONS, DEFAULT_POPULATION, DEFAULT_SEED, DEFAULT_SPACING_M, PAPER_CONTROL_POINTS,
};
pub use terrain::{NoStoredTerrains, PeakDto, TerrainDto, TerrainLookup};
pub use vehicle::{VehicleDto, VehicleKind};

use checks::Errors;
use serde::{Deserialize, Serialize};
use uavplan_core::cost::CostWeights;
use uavplan_core::energy::Vehicle;
use uavplan_core::geo::Origin;
use uavplan_core::invalid::FieldError;
use uavplan_core::mission::Mission;
use uavplan_core::terrain::TerrainModel;
use utoipa::ToSchema;

#[cfg(test)]
use uavplan_optim::Algorithm;

/// A planning request: terrain and mission exactly as in the scenario files, plus optional planner,
/// vehicle and cost settings.
#[derive(Clone, Debug, Deserialize, Serialize, ToSchema)]
#[serde(deny_unknown_fields)]
pub struct PlanRequest {
    /// Free-form scenario name (echoed).
    #[serde(default)]
    pub name: Option<String>,
    /// Free-form description (ignored).
    #[serde(default)]
    pub description: Option<String>,
    /// The terrain.
    pub terrain: TerrainDto,
    /// Start, goal and safety envelope.
    pub mission: MissionDto,
    /// Algorithm, budget and pipeline (all optional).
    #[serde(default)]
    pub planner: Option<PlannerDto>,
    /// Vehicle for the energy model (default: the paper's 120 kg fixed-wing aircraft).
    #[serde(default)]
    pub vehicle: Option<VehicleDto>,
    /// Cost weighting.
    #[serde(default)]
    pub cost: Option<CostDto>,
    /// No-fly zones the path must keep out of.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub airspace: Option<AirspaceDto>,
}

/// A fully validated planning problem.
#[derive(Clone, Debug)]
pub struct PlanSpec {
    /// Scenario name, if given.
    pub name: Option<String>,
    /// Terrain.
    pub terrain: TerrainModel,
    /// Mission.
    pub mission: Mission,
    /// Geo-reference of the local frame, if given (`mission.origin`; a geo-referenced stored
    /// terrain carries its own frame instead).
    pub origin: Option<Origin>,
    /// Vehicle.
    pub vehicle: Vehicle,
    /// Cost weights.
    pub weights: CostWeights,
    /// Planner.
    pub planner: PlannerConfig,
    /// No-fly zones (empty without `airspace`).
    pub airspace: uavplan_core::airspace::Airspace,
    /// Via points between start and goal (`mission.via`), in order.
    pub via: Vec<[f64; 3]>,
    /// Tangent constraints at the ends when this spec is one leg of a via mission (none otherwise).
    pub joints: uavplan_core::via::Joints,
    /// A field to cover between start and goal (`mission.coverage`).
    pub coverage: Option<coverage::CoverageSpec>,
}

/// Why a request was refused.
#[derive(Clone, Debug, PartialEq)]
pub struct Rejection {
    /// True when (only) configured limits were exceeded.
    pub limit_exceeded: bool,
    /// Every invalid field.
    pub errors: Vec<FieldError>,
}

impl PlanSpec {
    /// How the local frame lies on WGS 84: a geo-referenced stored terrain's own frame, else
    /// `mission.origin`; None when neither is given.
    pub fn georef(&self) -> Option<&dyn uavplan_core::geo::Georef> {
        match &self.terrain {
            TerrainModel::Raster(r) if r.projector().frame().crs.epsg().is_some() => {
                Some(r.projector())
            }
            _ => self
                .origin
                .as_ref()
                .map(|o| o as &dyn uavplan_core::geo::Georef),
        }
    }
}

impl PlanRequest {
    /// Validates everything and builds the planning problem, or names every bad field. A request
    /// over a stored terrain needs [`PlanRequest::into_spec_with`].
    pub fn into_spec(&self, limits: &Limits) -> Result<PlanSpec, Rejection> {
        self.into_spec_with(limits, &NoStoredTerrains)
    }

    /// [`PlanRequest::into_spec`], with stored terrains found by `lookup`.
    pub fn into_spec_with(
        &self,
        limits: &Limits,
        lookup: &dyn TerrainLookup,
    ) -> Result<PlanSpec, Rejection> {
        let mut errs = Errors::default();
        let terrain = self.terrain.parse(limits, lookup, &mut errs);
        let planner = self
            .planner
            .clone()
            .unwrap_or_default()
            .parse(limits, &mut errs);
        let vehicle = self.vehicle.clone().unwrap_or_default().parse(&mut errs);
        let pipeline = self.planner.as_ref().and_then(|p| p.pipeline);
        let weights = self
            .cost
            .clone()
            .unwrap_or_default()
            .parse(pipeline, &mut errs);
        self.mission.check_origin(&mut errs);
        let place = terrain
            .as_ref()
            .map(|t| place::Place::new(t, self.mission.origin));
        let place = place.as_ref();
        let misread = place.is_some_and(|p| self.mission.misread(p, &mut errs));
        let mission = place
            .filter(|_| !misread)
            .and_then(|p| self.mission.parse(p, &mut errs));
        let zones = place.and_then(|p| {
            let dto = self.airspace.clone().unwrap_or_default();
            dto.parse(p, &mut errs)
        });
        let via = match (place, &mission) {
            (Some(p), Some(m)) if limits.check_via_count(self.mission.via.len(), &mut errs) => {
                self.mission.parse_via(p, m, &mut errs)
            }
            _ => None,
        };
        if let (Some(m), Some(p), Some(via)) = (&mission, &planner, &via) {
            let mut pts = vec![m.start()];
            pts.extend(via.iter().copied());
            pts.push(m.goal());
            limits.check_result_size(&pts, p.waypoint_spacing_m, &mut errs);
        }
        if let (Some(m), Some(z), Some(via)) = (&mission, &zones, &via) {
            z.check_points(&self.mission.named_points(m, via), &mut errs);
        }
        let coverage = match (place, &self.mission.coverage) {
            (Some(p), Some(c)) => c.parse(p, &mut errs),
            _ => None,
        };
        let spraying = spraying::parse(
            &self.mission,
            (self.vehicle.as_ref(), &vehicle),
            coverage.as_ref(),
            place,
            &mut errs,
        );
        let coverage = coverage.map(|c| coverage::CoverageSpec { spraying, ..c });
        if self.mission.coverage.is_some() && !self.mission.via.is_empty() {
            // Where via points would go relative to the field (before it, after it, between
            // sorties) is not defined by the API, so the combination is refused.
            errs.push(
                "#/mission/via",
                "via points cannot be combined with mission.coverage (the order of via points and the field is not defined; plan them as separate requests)",
            );
        }
        match (terrain, mission, planner, zones, via) {
            (Some(terrain), Some(mission), Some(planner), Some(zones), Some(via))
                if errs.list.is_empty() =>
            {
                Ok(PlanSpec {
                    via,
                    joints: Default::default(),
                    airspace: zones.airspace,
                    name: self.name.clone(),
                    terrain,
                    mission,
                    origin: self.mission.origin,
                    vehicle,
                    weights,
                    planner,
                    coverage,
                })
            }
            _ => Err(Rejection {
                limit_exceeded: errs.limit_exceeded,
                errors: errs.list,
            }),
        }
    }
}

/// The paper's four scenarios (Table 3) as bundled in `examples/scenarios/`, compiled into the binary so
/// that `uavplan bench` and `uavplan experiment` work from any directory.
pub const PAPER_SCENARIOS: [(&str, &str); 4] = [
    (
        "paper-s1",
        include_str!("../../../../examples/scenarios/paper-s1.json"),
    ),
    (
        "paper-s2",
        include_str!("../../../../examples/scenarios/paper-s2.json"),
    ),
    (
        "paper-s3",
        include_str!("../../../../examples/scenarios/paper-s3.json"),
    ),
    (
        "paper-s4",
        include_str!("../../../../examples/scenarios/paper-s4.json"),
    ),
];

/// Further bundled examples (served by the viewer): a geo-referenced mission over a farmland grid,
/// paper-s1 with no-fly zones, a field to spray over a ridge, the same field as a constant-rate
/// spraying job with a 40 L multirotor, a field sprayed by a three-rate prescription map, the
/// ridge field as a mapping survey with a camera, and a corridor scan along a bending hedge.
pub const EXTRA_EXAMPLES: [(&str, &str); 7] = [
    (
        "farm-grid",
        include_str!("../../../../examples/scenarios/farm-grid.json"),
    ),
    (
        "paper-s1-airspace",
        include_str!("../../../../examples/scenarios/paper-s1-airspace.json"),
    ),
    (
        "coverage-ridge",
        include_str!("../../../../examples/scenarios/coverage-ridge.json"),
    ),
    (
        "spray-rate",
        include_str!("../../../../examples/scenarios/spray-rate.json"),
    ),
    (
        "spray-prescription",
        include_str!("../../../../examples/scenarios/spray-prescription.json"),
    ),
    (
        "survey-ridge",
        include_str!("../../../../examples/scenarios/survey-ridge.json"),
    ),
    (
        "corridor-hedge",
        include_str!("../../../../examples/scenarios/corridor-hedge.json"),
    ),
];

/// Reads a scenario file's text into a request (used by the CLI; the service uses axum's JSON extractor).
pub fn parse_request(text: &str) -> Result<PlanRequest, String> {
    serde_json::from_str(text).map_err(|e| e.to_string())
}
