//! The request/scenario JSON (the shape of `examples/scenarios/*.json`) and its parsing into validated
//! core types. Parse at the edge: [`PlanRequest::into_spec`] is the only way to a [`PlanSpec`], and
//! every rejection names its field with a JSON pointer and the limit it broke.

use crate::cost::{CostWeights, PenaltyMode};
use crate::energy::Vehicle;
use crate::geo::Origin;
use crate::invalid::FieldError;
use crate::mission::Mission;
use crate::optim::{Algorithm, AlgorithmSpec};
use crate::path::MAX_CONTROL_POINTS;
use crate::terrain::{Extent, Grid, Peak, Peaks, TerrainModel};
use serde::{Deserialize, Serialize};
use serde_json::{Map, Value};
use std::time::Duration;
use utoipa::ToSchema;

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
    /// Vehicle for the energy model (default: the paper's 120 kg aircraft).
    #[serde(default)]
    pub vehicle: Option<Vehicle>,
    /// Cost weighting.
    #[serde(default)]
    pub cost: Option<CostDto>,
}

/// Terrain, tagged by `kind`.
#[derive(Clone, Debug, Deserialize, Serialize, ToSchema)]
#[serde(tag = "kind", rename_all = "snake_case", deny_unknown_fields)]
pub enum TerrainDto {
    /// Sum of Gaussian peaks (paper Eq. 1) on the box `[0, size[0]] × [0, size[1]] × [0, size[2]]`.
    Peaks {
        /// Box size `[X, Y, Z]` in metres.
        size: [f64; 3],
        /// The peaks (at least one).
        peaks: Vec<PeakDto>,
    },
    /// A heightmap: `heights[r][c]` is the ground at `x = c·cell_size_m`, `y = r·cell_size_m` (row 0 =
    /// south edge), bilinear in between; the box is `[0, (cols−1)·cell] × [0, (rows−1)·cell] × [0, max_altitude_m]`.
    Grid {
        /// Node spacing (m).
        cell_size_m: f64,
        /// Box ceiling (m).
        max_altitude_m: f64,
        /// Rows of heights (m), all of equal length, at least 2 × 2.
        heights: Vec<Vec<f64>>,
    },
}

/// One peak of Eq. 1.
#[derive(Clone, Debug, Deserialize, Serialize, ToSchema)]
#[serde(deny_unknown_fields)]
pub struct PeakDto {
    /// Centre `[x_i, y_i]` (m).
    pub center: [f64; 2],
    /// Height `h_i` (m).
    pub height: f64,
    /// Spread `[xs_i, ys_i]` (m).
    pub spread: [f64; 2],
}

/// Start, goal and the safety envelope.
#[derive(Clone, Debug, Deserialize, Serialize, ToSchema)]
#[serde(deny_unknown_fields)]
pub struct MissionDto {
    /// Start `[x, y, z]` (m, local frame: x east, y north, z up).
    pub start: [f64; 3],
    /// Goal `[x, y, z]`.
    pub goal: [f64; 3],
    /// Required clearance above terrain along the whole flown polyline (m). Default **0**, as in the
    /// paper: a real operator should set a margin (e.g. 10–30 m).
    #[serde(default)]
    pub min_clearance_m: Option<f64>,
    /// Optional ceiling above ground level (m), e.g. 120.
    #[serde(default)]
    pub max_agl_m: Option<f64>,
    /// Optional WGS84 anchor of the local frame (x east, y north from it; z = 0 at `alt_m` AMSL),
    /// needed for the QGroundControl, Mission Planner and KML exports.
    #[serde(default)]
    pub origin: Option<Origin>,
}

/// Pipeline preset.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Deserialize, Serialize, ToSchema)]
#[serde(rename_all = "snake_case")]
pub enum PipelineDto {
    /// Route seeding + algorithm + verified polish (the product default).
    Default,
    /// The algorithm alone, exactly as in the paper.
    Paper,
}

/// Planner settings.
#[derive(Clone, Debug, Default, Deserialize, Serialize, ToSchema)]
#[serde(deny_unknown_fields)]
pub struct PlannerDto {
    /// Algorithm name (see `GET /v1/algorithms`); default `hmsdbo`.
    pub algorithm: Option<String>,
    /// Population size N (default 30).
    pub population: Option<u64>,
    /// Iterations T (default 200).
    pub iterations: Option<u64>,
    /// RNG seed (default 1): the same request and seed give the same path, bit for bit.
    pub seed: Option<u64>,
    /// Intermediate control points n (default 5 with the default pipeline, 3 with `paper`).
    pub control_points: Option<u64>,
    /// Algorithm parameters by name (see `GET /v1/algorithms`).
    #[schema(value_type = Option<Object>)]
    pub params: Option<Map<String, Value>>,
    /// Wall-clock budget of the optimizer (s); when it binds, results depend on machine speed.
    pub max_duration_s: Option<f64>,
    /// Evaluation budget of the optimizer.
    pub max_evaluations: Option<u64>,
    /// `default` or `paper`.
    pub pipeline: Option<PipelineDto>,
    /// Switch the route-seeding stage on or off (overrides the preset).
    pub route_seed: Option<bool>,
    /// Switch the polish stage on or off (overrides the preset).
    pub polish: Option<bool>,
    /// Curve samples per cost evaluation (default: about four per narrowest terrain feature, 64–512).
    pub samples: Option<u64>,
    /// Spacing of the returned waypoints along the curve (m, default 2).
    pub waypoint_spacing_m: Option<f64>,
}

/// Cost weighting.
#[derive(Clone, Debug, Default, Deserialize, Serialize, ToSchema)]
#[serde(deny_unknown_fields)]
pub struct CostDto {
    /// Weight of the energy estimate per joule (default 0: the cost of a feasible path is its length).
    pub energy_weight: Option<f64>,
    /// `graded` (default) or `indicator` (the paper's form).
    pub penalty: Option<PenaltyMode>,
}

/// Which stages of the pipeline run.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, ToSchema)]
pub struct Stages {
    /// Coarse graph search seeds part of the initial population.
    pub route_seed: bool,
    /// Verified local polish of the best solution.
    pub polish: bool,
}

/// Validated planner settings.
#[derive(Clone, Debug, PartialEq)]
pub struct PlannerConfig {
    /// Algorithm and parameters.
    pub algorithm: AlgorithmSpec,
    /// Population size.
    pub population: usize,
    /// Iterations.
    pub iterations: u64,
    /// Seed.
    pub seed: u64,
    /// Intermediate control points.
    pub control_points: usize,
    /// Curve samples per evaluation (`None` = automatic).
    pub samples: Option<usize>,
    /// Optimizer wall-clock budget.
    pub max_duration: Option<Duration>,
    /// Optimizer evaluation budget.
    pub max_evaluations: Option<u64>,
    /// Stages.
    pub stages: Stages,
    /// Waypoint spacing (m).
    pub waypoint_spacing_m: f64,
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
    /// Geo-reference of the local frame, if given.
    pub origin: Option<Origin>,
    /// Vehicle.
    pub vehicle: Vehicle,
    /// Cost weights.
    pub weights: CostWeights,
    /// Planner.
    pub planner: PlannerConfig,
}

/// Size limits checked before any work is queued. The service reads them from its configuration.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize, ToSchema)]
#[serde(default, deny_unknown_fields)]
pub struct Limits {
    /// Largest population.
    pub max_population: u64,
    /// Most iterations.
    pub max_iterations: u64,
    /// Most intermediate control points.
    pub max_control_points: u64,
    /// Largest `population × iterations × dimension`.
    pub max_work: u64,
    /// Most grid nodes (rows × cols).
    pub max_grid_cells: u64,
    /// Most peaks.
    pub max_peaks: u64,
    /// Longest optimizer wall-clock budget (s).
    pub max_duration_s: f64,
    /// Most waypoints in a result.
    pub max_waypoints: u64,
}

impl Default for Limits {
    fn default() -> Self {
        Self {
            max_population: 1000,
            max_iterations: 20_000,
            max_control_points: MAX_CONTROL_POINTS as u64,
            max_work: 200_000_000,
            max_grid_cells: 4_000_000,
            max_peaks: 1000,
            max_duration_s: 600.0,
            max_waypoints: 20_000,
        }
    }
}

/// Why a request was refused.
#[derive(Clone, Debug, PartialEq)]
pub struct Rejection {
    /// True when (only) configured limits were exceeded.
    pub limit_exceeded: bool,
    /// Every invalid field.
    pub errors: Vec<FieldError>,
}

/// Default population, iterations, seed and waypoint spacing.
pub const DEFAULT_POPULATION: u64 = 30;
/// Default iterations (the paper's T).
pub const DEFAULT_ITERATIONS: u64 = 200;
/// Default seed.
pub const DEFAULT_SEED: u64 = 1;
/// Default control points for the default pipeline (see docs/benchmarks.md).
pub const DEFAULT_CONTROL_POINTS: u64 = 5;
/// Default control points for `pipeline: "paper"` (algorithms.md P-1).
pub const PAPER_CONTROL_POINTS: u64 = 3;
/// Default waypoint spacing (m).
pub const DEFAULT_SPACING_M: f64 = 2.0;

fn finite_in(errs: &mut Vec<FieldError>, ptr: &str, v: f64, lo: f64, hi: f64, what: &str) -> bool {
    if v.is_finite() && v >= lo && v <= hi {
        true
    } else {
        errs.push(FieldError::new(
            ptr,
            format!("{what} = {v} must be between {lo} and {hi}"),
        ));
        false
    }
}

impl TerrainDto {
    fn parse(
        &self,
        limits: &Limits,
        errs: &mut Vec<FieldError>,
        lim: &mut bool,
    ) -> Option<TerrainModel> {
        let before = errs.len();
        match self {
            TerrainDto::Peaks { size, peaks } => {
                for (k, s) in size.iter().enumerate() {
                    finite_in(
                        errs,
                        &format!("#/terrain/size/{k}"),
                        *s,
                        1e-3,
                        1e7,
                        &format!("size[{k}]"),
                    );
                }
                if peaks.is_empty() {
                    errs.push(FieldError::new("#/terrain/peaks", "peaks must not be empty (give at least one peak; height 0 for flat ground)"));
                }
                if peaks.len() as u64 > limits.max_peaks {
                    *lim = true;
                    errs.push(FieldError::new(
                        "#/terrain/peaks",
                        format!(
                            "{} peaks exceed the limit max_peaks = {}",
                            peaks.len(),
                            limits.max_peaks
                        ),
                    ));
                }
                for (i, p) in peaks.iter().enumerate().take(limits.max_peaks as usize) {
                    let b = format!("#/terrain/peaks/{i}");
                    for k in 0..2 {
                        finite_in(
                            errs,
                            &format!("{b}/center/{k}"),
                            p.center[k],
                            -1e7,
                            1e7,
                            &format!("center[{k}]"),
                        );
                        finite_in(
                            errs,
                            &format!("{b}/spread/{k}"),
                            p.spread[k],
                            1e-3,
                            1e7,
                            &format!("spread[{k}]"),
                        );
                    }
                    finite_in(errs, &format!("{b}/height"), p.height, 0.0, 1e7, "height");
                }
                if errs.len() > before {
                    return None;
                }
                let extent = Extent {
                    x: size[0],
                    y: size[1],
                    z: size[2],
                };
                let peaks = peaks
                    .iter()
                    .map(|p| Peak {
                        center: p.center,
                        height: p.height,
                        spread: p.spread,
                    })
                    .collect();
                Some(TerrainModel::Peaks(Peaks::new(extent, peaks)))
            }
            TerrainDto::Grid {
                cell_size_m,
                max_altitude_m,
                heights,
            } => {
                finite_in(
                    errs,
                    "#/terrain/cell_size_m",
                    *cell_size_m,
                    1e-3,
                    1e5,
                    "cell_size_m",
                );
                finite_in(
                    errs,
                    "#/terrain/max_altitude_m",
                    *max_altitude_m,
                    1e-3,
                    1e7,
                    "max_altitude_m",
                );
                let rows = heights.len();
                let cols = heights.first().map_or(0, |r| r.len());
                if rows < 2 || cols < 2 {
                    errs.push(FieldError::new(
                        "#/terrain/heights",
                        format!("heights must be at least 2 × 2, got {rows} × {cols}"),
                    ));
                    return None;
                }
                if (rows as u64).saturating_mul(cols as u64) > limits.max_grid_cells {
                    *lim = true;
                    errs.push(FieldError::new(
                        "#/terrain/heights",
                        format!(
                            "{rows} × {cols} = {} grid nodes exceed the limit max_grid_cells = {}",
                            rows * cols,
                            limits.max_grid_cells
                        ),
                    ));
                    return None;
                }
                let mut flat = Vec::with_capacity(rows * cols);
                for (r, row) in heights.iter().enumerate() {
                    if row.len() != cols {
                        errs.push(FieldError::new(
                            format!("#/terrain/heights/{r}"),
                            format!(
                                "row {r} has {} values; every row must have {cols} (ragged grid)",
                                row.len()
                            ),
                        ));
                        continue;
                    }
                    for (c, h) in row.iter().enumerate() {
                        if !(h.is_finite() && *h >= -1e5 && *h <= *max_altitude_m)
                            && errs.len() < before + 20
                        {
                            errs.push(FieldError::new(format!("#/terrain/heights/{r}/{c}"), format!("height {h} must be finite and between -100000 and max_altitude_m = {max_altitude_m}")));
                        }
                        flat.push(*h);
                    }
                }
                if errs.len() > before {
                    return None;
                }
                Some(TerrainModel::Grid(Grid::new(
                    rows,
                    cols,
                    *cell_size_m,
                    *max_altitude_m,
                    flat,
                )))
            }
        }
    }
}

impl PlanRequest {
    /// Validates everything and builds the planning problem, or names every bad field.
    pub fn into_spec(&self, limits: &Limits) -> Result<PlanSpec, Rejection> {
        let mut errs = Vec::new();
        let mut lim = false;
        let terrain = self.terrain.parse(limits, &mut errs, &mut lim);
        let p = self.planner.clone().unwrap_or_default();
        let algorithm = match p.algorithm.as_deref() {
            None => Some(Algorithm::Hmsdbo),
            Some(name) => {
                let a = Algorithm::parse(name);
                if a.is_none() {
                    let known: Vec<&str> = Algorithm::ALL.iter().map(|a| a.name()).collect();
                    errs.push(FieldError::new(
                        "#/planner/algorithm",
                        format!("unknown algorithm \"{name}\"; known: {}", known.join(", ")),
                    ));
                }
                a
            }
        };
        let spec = algorithm.and_then(|a| {
            match AlgorithmSpec::new(a, p.params.as_ref().unwrap_or(&Map::new())) {
                Ok(s) => Some(s),
                Err(es) => {
                    errs.extend(es.into_iter().map(|e| {
                        FieldError::new(format!("#/planner/params/{}", e.name), e.detail)
                    }));
                    None
                }
            }
        });
        let pipeline = p.pipeline.unwrap_or(PipelineDto::Default);
        let mut count =
            |ptr: &str, v: Option<u64>, default: u64, lo: u64, hi: u64, limit_name: &str| -> u64 {
                let v = v.unwrap_or(default);
                if v < lo {
                    errs.push(FieldError::new(
                        ptr,
                        format!("{v} is below the minimum {lo}"),
                    ));
                } else if v > hi {
                    lim = lim || !limit_name.is_empty();
                    let name = if limit_name.is_empty() {
                        String::new()
                    } else {
                        format!(" {limit_name} =")
                    };
                    errs.push(FieldError::new(
                        ptr,
                        format!("{v} exceeds the limit{name} {hi}"),
                    ));
                }
                v
            };
        let population = count(
            "#/planner/population",
            p.population,
            DEFAULT_POPULATION,
            1,
            limits.max_population,
            "max_population",
        );
        let iterations = count(
            "#/planner/iterations",
            p.iterations,
            DEFAULT_ITERATIONS,
            1,
            limits.max_iterations,
            "max_iterations",
        );
        let default_n = if pipeline == PipelineDto::Paper {
            PAPER_CONTROL_POINTS
        } else {
            DEFAULT_CONTROL_POINTS
        };
        let n = count(
            "#/planner/control_points",
            p.control_points,
            default_n,
            1,
            limits.max_control_points.min(MAX_CONTROL_POINTS as u64),
            "max_control_points",
        );
        let samples = p
            .samples
            .map(|s| count("#/planner/samples", Some(s), s, 2, 4096, ""));
        if let Some(e) = p.max_evaluations {
            if e == 0 {
                errs.push(FieldError::new(
                    "#/planner/max_evaluations",
                    "max_evaluations must be at least 1",
                ));
            }
        }
        let work = population.saturating_mul(iterations).saturating_mul(3 * n);
        if work > limits.max_work
            && population <= limits.max_population
            && iterations <= limits.max_iterations
        {
            lim = true;
            errs.push(FieldError::new("#/planner", format!("population × iterations × dimension = {population} × {iterations} × {} = {work} exceeds the limit max_work = {}", 3 * n, limits.max_work)));
        }
        let max_duration = p.max_duration_s.and_then(|d| {
            if d.is_finite() && d > 0.0 && d <= limits.max_duration_s {
                Some(Duration::from_secs_f64(d))
            } else {
                lim = lim || d > limits.max_duration_s;
                errs.push(FieldError::new(
                    "#/planner/max_duration_s",
                    format!(
                        "max_duration_s = {d} must be in (0, {}] (limit max_duration_s)",
                        limits.max_duration_s
                    ),
                ));
                None
            }
        });
        let spacing = p.waypoint_spacing_m.unwrap_or(DEFAULT_SPACING_M);
        finite_in(
            &mut errs,
            "#/planner/waypoint_spacing_m",
            spacing,
            0.01,
            1e6,
            "waypoint_spacing_m",
        );
        let vehicle = self.vehicle.unwrap_or_default();
        for (name, v, lo) in [
            ("mass_kg", vehicle.mass_kg, 1e-3),
            ("drag_coefficient", vehicle.drag_coefficient, 0.0),
            ("frontal_area_m2", vehicle.frontal_area_m2, 0.0),
            ("air_density_kg_m3", vehicle.air_density_kg_m3, 1e-3),
            ("span_m", vehicle.span_m, 1e-3),
            ("speed_mps", vehicle.speed_mps, 1e-3),
            ("rotor_area_m2", vehicle.rotor_area_m2, 1e-6),
            ("vertical_speed_mps", vehicle.vertical_speed_mps, 1e-3),
        ] {
            finite_in(&mut errs, &format!("#/vehicle/{name}"), v, lo, 1e6, name);
        }
        let c = self.cost.clone().unwrap_or_default();
        let energy = c.energy_weight.unwrap_or(0.0);
        finite_in(
            &mut errs,
            "#/cost/energy_weight",
            energy,
            0.0,
            1e3,
            "energy_weight",
        );
        if let Some(o) = &self.mission.origin {
            finite_in(&mut errs, "#/mission/origin/lat", o.lat, -89.0, 89.0, "lat");
            finite_in(
                &mut errs,
                "#/mission/origin/lon",
                o.lon,
                -180.0,
                180.0,
                "lon",
            );
            finite_in(
                &mut errs,
                "#/mission/origin/alt_m",
                o.alt_m,
                -1000.0,
                10_000.0,
                "alt_m",
            );
        }
        let mission = terrain.as_ref().and_then(|t| {
            let m = &self.mission;
            match Mission::new(
                t,
                m.start,
                m.goal,
                m.min_clearance_m.unwrap_or(0.0),
                m.max_agl_m,
            ) {
                Ok(m) => Some(m),
                Err(es) => {
                    errs.extend(es);
                    None
                }
            }
        });
        if let (Some(t), Some(m), Some(a)) = (terrain, mission, spec) {
            if errs.is_empty() {
                let (def_seed, def_polish) = (
                    pipeline == PipelineDto::Default,
                    pipeline == PipelineDto::Default,
                );
                let planner = PlannerConfig {
                    algorithm: a,
                    population: population as usize,
                    iterations,
                    seed: p.seed.unwrap_or(DEFAULT_SEED),
                    control_points: n as usize,
                    samples: samples.map(|s| s as usize),
                    max_duration,
                    max_evaluations: p.max_evaluations,
                    stages: Stages {
                        route_seed: p.route_seed.unwrap_or(def_seed),
                        polish: p.polish.unwrap_or(def_polish),
                    },
                    waypoint_spacing_m: spacing,
                };
                let weights = CostWeights {
                    energy_per_j: energy,
                    penalty: c.penalty.unwrap_or(PenaltyMode::Graded),
                };
                return Ok(PlanSpec {
                    name: self.name.clone(),
                    terrain: t,
                    mission: m,
                    origin: self.mission.origin,
                    vehicle,
                    weights,
                    planner,
                });
            }
        }
        Err(Rejection {
            limit_exceeded: lim,
            errors: errs,
        })
    }
}

/// The paper's four scenarios (Table 3) as bundled in `examples/scenarios/`, compiled into the binary so
/// that `uavplan bench` and `uavplan experiment` work from any directory.
pub const PAPER_SCENARIOS: [(&str, &str); 4] = [
    (
        "paper-s1",
        include_str!("../examples/scenarios/paper-s1.json"),
    ),
    (
        "paper-s2",
        include_str!("../examples/scenarios/paper-s2.json"),
    ),
    (
        "paper-s3",
        include_str!("../examples/scenarios/paper-s3.json"),
    ),
    (
        "paper-s4",
        include_str!("../examples/scenarios/paper-s4.json"),
    ),
];

/// Further bundled examples (served by the viewer): a geo-referenced mission over a farmland grid.
pub const EXTRA_EXAMPLES: [(&str, &str); 1] = [(
    "farm-grid",
    include_str!("../examples/scenarios/farm-grid.json"),
)];

/// Reads a scenario file's text into a request (used by the CLI; the service uses axum's JSON extractor).
pub fn parse_request(text: &str) -> Result<PlanRequest, String> {
    serde_json::from_str(text).map_err(|e| e.to_string())
}

#[cfg(test)]
mod tests {
    use super::*;

    fn s1() -> PlanRequest {
        parse_request(include_str!("../examples/scenarios/paper-s1.json")).unwrap()
    }

    #[test]
    fn the_paper_scenario_files_parse_as_requests_with_defaults() {
        let spec = s1().into_spec(&Limits::default()).unwrap();
        assert_eq!(spec.planner.algorithm.algorithm, Algorithm::Hmsdbo);
        assert_eq!(
            (
                spec.planner.population,
                spec.planner.iterations,
                spec.planner.seed
            ),
            (30, 200, 1)
        );
        assert!(spec.planner.stages.route_seed && spec.planner.stages.polish);
        assert_eq!(spec.mission.min_clearance_m(), 0.0);
    }

    #[test]
    fn every_bad_field_is_named_in_one_rejection() {
        let mut r = s1();
        r.planner = Some(PlannerDto {
            algorithm: Some("pso".into()),
            population: Some(0),
            ..Default::default()
        });
        r.mission.start = [10.0, 10.0, -5.0];
        if let TerrainDto::Peaks { peaks, .. } = &mut r.terrain {
            peaks[1].spread[0] = -1.0;
        }
        let e = r.into_spec(&Limits::default()).unwrap_err();
        let ptrs: Vec<&str> = e.errors.iter().map(|e| e.pointer.as_str()).collect();
        assert!(ptrs.contains(&"#/terrain/peaks/1/spread/0"), "{ptrs:?}");
        assert!(ptrs.contains(&"#/planner/algorithm"), "{ptrs:?}");
        assert!(ptrs.contains(&"#/planner/population"), "{ptrs:?}");
        assert!(!e.limit_exceeded);
    }

    #[test]
    fn exceeding_a_configured_limit_names_the_limit_and_the_value() {
        let mut r = s1();
        r.planner = Some(PlannerDto {
            iterations: Some(1_000_000),
            ..Default::default()
        });
        let e = r.into_spec(&Limits::default()).unwrap_err();
        assert!(e.limit_exceeded);
        assert!(
            e.errors[0]
                .detail
                .contains("1000000 exceeds the limit max_iterations = 20000"),
            "{:?}",
            e.errors
        );
    }

    #[test]
    fn a_ragged_grid_names_the_short_row() {
        let text = r#"{"terrain":{"kind":"grid","cell_size_m":10,"max_altitude_m":100,"heights":[[0,0,0],[0,0],[0,0,0]]},
                      "mission":{"start":[0,0,10],"goal":[20,20,10]}}"#;
        let e = parse_request(text)
            .unwrap()
            .into_spec(&Limits::default())
            .unwrap_err();
        assert_eq!(e.errors[0].pointer, "#/terrain/heights/1");
    }

    #[test]
    fn unknown_fields_and_unknown_parameters_are_refused() {
        assert!(parse_request(r#"{"terrain":{"kind":"peaks","size":[1,1,1],"peaks":[]},"mission":{"start":[0,0,0],"goal":[1,1,1]},"extra":1}"#).is_err());
        let mut r = s1();
        r.planner = Some(PlannerDto {
            params: Some(serde_json::from_str(r#"{"kk": 1}"#).unwrap()),
            ..Default::default()
        });
        let e = r.into_spec(&Limits::default()).unwrap_err();
        assert_eq!(e.errors[0].pointer, "#/planner/params/kk");
    }
}

#[cfg(test)]
mod properties {
    use super::*;
    use crate::terrain::Terrain;
    use proptest::prelude::*;

    fn wild() -> impl Strategy<Value = f64> {
        prop_oneof![
            Just(f64::NAN),
            Just(f64::INFINITY),
            Just(f64::NEG_INFINITY),
            Just(0.0),
            Just(-1.0),
            Just(1e308),
            -1e4..1e4f64,
            0.0..500.0f64,
        ]
    }

    proptest! {
        #![proptest_config(ProptestConfig { cases: 512, ..ProptestConfig::default() })]

        /// Any numbers in any field: validation never panics, and every rejection names a field.
        #[test]
        fn validation_never_panics_and_every_rejection_names_a_field(
            start in prop::array::uniform3(wild()),
            goal in prop::array::uniform3(wild()),
            size in prop::array::uniform3(wild()),
            peak in (prop::array::uniform2(wild()), wild(), prop::array::uniform2(wild())),
            clearance in prop::option::of(wild()),
            agl in prop::option::of(wild()),
            population in prop::option::of(0u64..5000),
            iterations in prop::option::of(0u64..100_000),
            control_points in prop::option::of(0u64..64),
            duration in prop::option::of(wild()),
            spacing in prop::option::of(wild()),
            speed in wild(),
            energy in prop::option::of(wild()),
        ) {
            let req = PlanRequest {
                name: None,
                description: None,
                terrain: TerrainDto::Peaks { size, peaks: vec![PeakDto { center: peak.0, height: peak.1, spread: peak.2 }] },
                mission: MissionDto { start, goal, min_clearance_m: clearance, max_agl_m: agl, origin: None },
                planner: Some(PlannerDto { population, iterations, control_points, max_duration_s: duration, waypoint_spacing_m: spacing, ..Default::default() }),
                vehicle: Some(Vehicle { speed_mps: speed, ..Vehicle::default() }),
                cost: Some(CostDto { energy_weight: energy, penalty: None }),
            };
            match req.into_spec(&Limits::default()) {
                Ok(spec) => {
                    prop_assert!(spec.terrain.extent().x.is_finite());
                    prop_assert!(spec.mission.start().iter().all(|v| v.is_finite()));
                }
                Err(r) => {
                    prop_assert!(!r.errors.is_empty());
                    for e in &r.errors {
                        prop_assert!(e.pointer.starts_with("#/") && !e.detail.is_empty(), "{e:?}");
                    }
                }
            }
        }

        /// Ragged and hostile grids are refused with the offending row or cell named.
        #[test]
        fn hostile_grids_are_refused_naming_the_row_or_cell(rows in prop::collection::vec(prop::collection::vec(wild(), 0..6), 0..6), cell in wild(), top in wild()) {
            let req = PlanRequest {
                name: None,
                description: None,
                terrain: TerrainDto::Grid { cell_size_m: cell, max_altitude_m: top, heights: rows },
                mission: MissionDto { start: [0.0, 0.0, 1.0], goal: [1.0, 1.0, 1.0], min_clearance_m: None, max_agl_m: None, origin: None },
                planner: None,
                vehicle: None,
                cost: None,
            };
            if let Err(r) = req.into_spec(&Limits::default()) {
                prop_assert!(r.errors.iter().all(|e| e.pointer.starts_with("#/")));
            }
        }
    }
}
