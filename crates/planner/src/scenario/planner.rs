//! Planner and cost settings of a request (`planner`, `cost`) and their validated forms.

use super::checks::Errors;
use super::Limits;
use serde::{Deserialize, Serialize};
use serde_json::{Map, Value};
use std::time::{Duration, Instant};
use uavplan_core::cost::{Collision, CostWeights, PenaltyMode};
use uavplan_core::path::MAX_CONTROL_POINTS;
use uavplan_optim::{Algorithm, AlgorithmSpec};
use utoipa::ToSchema;

/// Default population size.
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
    /// A polyline from start to goal to start the search from (local `[x, y, z]`, 2 to
    /// `max_waypoints` points; e.g. the rest of a previous path): with route seeding on (the default
    /// pipeline) it joins the initial population and is a polish start. A replan fills it in with the rest of the old
    /// path from `from`. It is only a seed: the result is verified like any other.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    #[schema(value_type = Option<Vec<Vec<f64>>>)]
    pub warm_start: Option<Vec<[f64; 3]>>,
}

/// Cost weighting.
#[derive(Clone, Debug, Default, Deserialize, Serialize, ToSchema)]
#[serde(deny_unknown_fields)]
pub struct CostDto {
    /// Weight of the energy estimate per joule (default 0: the cost of a feasible path is its length).
    pub energy_weight: Option<f64>,
    /// `graded` (default) or `indicator` (the paper's form).
    pub penalty: Option<PenaltyMode>,
    /// Where the terrain and no-fly-zone terms look: `samples` (at the curve samples, the paper's
    /// model; default of `pipeline: "paper"`) or `segments` (the deepest point of every segment between
    /// samples, so no candidate is cheap by slipping between them); default `samples` for both
    /// pipelines.
    pub collision: Option<Collision>,
}

/// The default `cost.collision` of a pipeline: `samples` for both (docs/results.md measures both
/// modes; the default pipeline's polish and verification already judge the path on the exact terrain,
/// and `segments` costs about six times the CPU per plan: README, "Collision model").
pub fn default_collision(pipeline: PipelineDto) -> Collision {
    match pipeline {
        PipelineDto::Paper | PipelineDto::Default => Collision::Samples,
    }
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
    /// When the whole job's optimizers must have stopped (the service sets it from `job_timeout_s`):
    /// every leg, transit and sortie shares it, each optimizer run getting what is left.
    pub deadline: Option<Instant>,
    /// Optimizer evaluation budget.
    pub max_evaluations: Option<u64>,
    /// Stages.
    pub stages: Stages,
    /// Waypoint spacing (m).
    pub waypoint_spacing_m: f64,
    /// A polyline to seed the search with (`planner.warm_start`).
    pub warm_start: Option<Vec<[f64; 3]>>,
}

impl PlannerConfig {
    /// The wall-clock budget of the next optimizer run: `max_duration`, cut to what is left
    /// before `deadline` (zero once it has passed).
    pub fn time_left(&self) -> Option<Duration> {
        let left = self
            .deadline
            .map(|d| d.saturating_duration_since(Instant::now()));
        match (self.max_duration, left) {
            (Some(a), Some(b)) => Some(a.min(b)),
            (a, b) => a.or(b),
        }
    }
}

impl PlannerDto {
    /// The validated planner settings, or `None` with the problems recorded in `errs`.
    pub(crate) fn parse(&self, limits: &Limits, errs: &mut Errors) -> Option<PlannerConfig> {
        let before = errs.len();
        let algorithm = self.algorithm_spec(errs);
        let pipeline = self.pipeline.unwrap_or(PipelineDto::Default);
        let population = errs.count(
            "#/planner/population",
            self.population,
            DEFAULT_POPULATION,
            (1, limits.max_population),
            "max_population",
        );
        let iterations = errs.count(
            "#/planner/iterations",
            self.iterations,
            DEFAULT_ITERATIONS,
            (1, limits.max_iterations),
            "max_iterations",
        );
        let default_n = match pipeline {
            PipelineDto::Paper => PAPER_CONTROL_POINTS,
            PipelineDto::Default => DEFAULT_CONTROL_POINTS,
        };
        let max_n = limits.max_control_points.min(MAX_CONTROL_POINTS as u64);
        let n = errs.count(
            "#/planner/control_points",
            self.control_points,
            default_n,
            (1, max_n),
            "max_control_points",
        );
        check_work(population, iterations, n, limits, errs);
        let samples = self
            .samples
            .map(|s| errs.count("#/planner/samples", Some(s), s, (2, 4096), ""));
        if self.max_evaluations == Some(0) {
            errs.push(
                "#/planner/max_evaluations",
                "max_evaluations must be at least 1",
            );
        }
        let max_duration = self.max_duration(limits, errs);
        let spacing = self.waypoint_spacing_m.unwrap_or(DEFAULT_SPACING_M);
        let ptr = "#/planner/waypoint_spacing_m";
        errs.finite_in(ptr, spacing, 0.01, 1e6, "waypoint_spacing_m");
        self.check_warm_start(limits, errs);
        let on = pipeline == PipelineDto::Default;
        (errs.len() == before).then_some(PlannerConfig {
            algorithm: algorithm?,
            population: population as usize,
            iterations,
            seed: self.seed.unwrap_or(DEFAULT_SEED),
            control_points: n as usize,
            samples: samples.map(|s| s as usize),
            max_duration,
            deadline: None,
            max_evaluations: self.max_evaluations,
            stages: Stages {
                route_seed: self.route_seed.unwrap_or(on),
                polish: self.polish.unwrap_or(on),
            },
            waypoint_spacing_m: spacing,
            warm_start: self.warm_start.clone(),
        })
    }

    fn check_warm_start(&self, limits: &Limits, errs: &mut Errors) {
        let Some(w) = &self.warm_start else { return };
        let ptr = "#/planner/warm_start";
        if w.len() < 2 {
            errs.push(ptr, "warm_start needs at least 2 points");
        } else if w.len() as u64 > limits.max_waypoints {
            errs.limit(
                ptr,
                format!(
                    "warm_start has {} points; max_waypoints = {}",
                    w.len(),
                    limits.max_waypoints
                ),
            );
        }
    }

    fn algorithm_spec(&self, errs: &mut Errors) -> Option<AlgorithmSpec> {
        let algorithm = match self.algorithm.as_deref() {
            None => Algorithm::Hmsdbo,
            Some(name) => match Algorithm::parse(name) {
                Some(a) => a,
                None => {
                    let known: Vec<&str> = Algorithm::ALL.iter().map(|a| a.name()).collect();
                    errs.push(
                        "#/planner/algorithm",
                        format!("unknown algorithm \"{name}\"; known: {}", known.join(", ")),
                    );
                    return None;
                }
            },
        };
        match AlgorithmSpec::new(algorithm, self.params.as_ref().unwrap_or(&Map::new())) {
            Ok(s) => Some(s),
            Err(es) => {
                for e in es {
                    errs.push(format!("#/planner/params/{}", e.name), e.detail);
                }
                None
            }
        }
    }

    fn max_duration(&self, limits: &Limits, errs: &mut Errors) -> Option<Duration> {
        let d = self.max_duration_s?;
        if d.is_finite() && d > 0.0 && d <= limits.max_duration_s {
            return Some(Duration::from_secs_f64(d));
        }
        let detail = format!(
            "max_duration_s = {d} must be in (0, {}] (limit max_duration_s)",
            limits.max_duration_s
        );
        if d > limits.max_duration_s {
            errs.limit("#/planner/max_duration_s", detail);
        } else {
            errs.push("#/planner/max_duration_s", detail);
        }
        None
    }
}

/// `population × iterations × dimension` within `max_work` (checked only when both counts are
/// within their own limits, so one problem is not reported twice).
fn check_work(population: u64, iterations: u64, n: u64, limits: &Limits, errs: &mut Errors) {
    let work = population.saturating_mul(iterations).saturating_mul(3 * n);
    if work > limits.max_work
        && population <= limits.max_population
        && iterations <= limits.max_iterations
    {
        errs.limit("#/planner", format!("population × iterations × dimension = {population} × {iterations} × {} = {work} exceeds the limit max_work = {}", 3 * n, limits.max_work));
    }
}

impl CostDto {
    /// The validated cost weights.
    pub(crate) fn parse(&self, pipeline: Option<PipelineDto>, errs: &mut Errors) -> CostWeights {
        let energy = self.energy_weight.unwrap_or(0.0);
        errs.finite_in("#/cost/energy_weight", energy, 0.0, 1e3, "energy_weight");
        CostWeights {
            energy_per_j: energy,
            penalty: self.penalty.unwrap_or(PenaltyMode::Graded),
            collision: self
                .collision
                .unwrap_or_else(|| default_collision(pipeline.unwrap_or(PipelineDto::Default))),
        }
    }
}
