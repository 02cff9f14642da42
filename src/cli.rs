//! The `uavplan plan` and `uavplan algorithms` subcommands (the service lives in [`crate::api`]).

use crate::optim::{Algorithm, NoObserver};
use crate::plan::{plan, PlanResult};
use crate::scenario::{parse_request, Limits, PipelineDto, PlannerDto};
use std::sync::atomic::AtomicBool;

/// Options of `uavplan plan`.
#[derive(Clone, Debug, clap::Args)]
pub struct PlanArgs {
    /// Scenario / request JSON file (e.g. examples/scenarios/paper-s1.json).
    pub scenario: std::path::PathBuf,
    /// Algorithm (see `uavplan algorithms`).
    #[arg(long)]
    pub algorithm: Option<String>,
    /// Population size.
    #[arg(long)]
    pub population: Option<u64>,
    /// Iterations.
    #[arg(long)]
    pub iterations: Option<u64>,
    /// Seed of the first run (run k uses seed + k).
    #[arg(long)]
    pub seed: Option<u64>,
    /// Independent runs.
    #[arg(long, default_value_t = 1)]
    pub runs: u64,
    /// Intermediate control points.
    #[arg(long)]
    pub control_points: Option<u64>,
    /// Pipeline: default or paper.
    #[arg(long, value_parser = ["default", "paper"])]
    pub pipeline: Option<String>,
    /// Evaluation budget.
    #[arg(long)]
    pub max_evaluations: Option<u64>,
    /// Print one JSON object per run (with waypoints) instead of text.
    #[arg(long)]
    pub json: bool,
}

/// Runs `uavplan plan`; returns the process exit code.
pub fn plan_command(a: &PlanArgs) -> Result<i32, String> {
    let text = std::fs::read_to_string(&a.scenario)
        .map_err(|e| format!("{}: {e}", a.scenario.display()))?;
    let mut req = parse_request(&text).map_err(|e| format!("{}: {e}", a.scenario.display()))?;
    let mut p = req.planner.clone().unwrap_or_default();
    let over = PlannerDto {
        algorithm: a.algorithm.clone().or(p.algorithm.take()),
        population: a.population.or(p.population),
        iterations: a.iterations.or(p.iterations),
        control_points: a.control_points.or(p.control_points),
        max_evaluations: a.max_evaluations.or(p.max_evaluations),
        pipeline: match a.pipeline.as_deref() {
            Some("paper") => Some(PipelineDto::Paper),
            Some(_) => Some(PipelineDto::Default),
            None => p.pipeline,
        },
        ..p
    };
    let base_seed = a
        .seed
        .or(over.seed)
        .unwrap_or(crate::scenario::DEFAULT_SEED);
    let mut lengths = Vec::new();
    let mut feasible = 0;
    for k in 0..a.runs.max(1) {
        req.planner = Some(PlannerDto {
            seed: Some(base_seed + k),
            ..over.clone()
        });
        let spec = req.into_spec(&Limits::default()).map_err(|r| {
            r.errors
                .iter()
                .map(|e| format!("{}: {}", e.pointer, e.detail))
                .collect::<Vec<_>>()
                .join("\n")
        })?;
        let r = plan(&spec, &mut NoObserver, &AtomicBool::new(false));
        if r.feasible {
            feasible += 1;
            lengths.push(r.length_m);
        }
        if a.json {
            println!("{}", serde_json::to_string(&r).map_err(|e| e.to_string())?);
        } else {
            print_run(&r);
        }
    }
    if a.runs > 1 && !a.json {
        lengths.sort_by(f64::total_cmp);
        let q = |f: f64| {
            lengths
                .get(((lengths.len() as f64 - 1.0) * f).round() as usize)
                .copied()
                .unwrap_or(f64::NAN)
        };
        println!(
            "summary: {feasible}/{} feasible; length best {:.3} median {:.3} worst {:.3}",
            a.runs,
            q(0.0),
            q(0.5),
            q(1.0)
        );
    }
    Ok(0)
}

fn print_run(r: &PlanResult) {
    println!(
        "{} seed {}: feasible {} length {:.3} m (straight {:.3}) min clearance {:.3} m | cost total {:.3} = length {:.3} + terrain {:.3} + boundary {:.3} + energy {:.3} | energy {:.1} Wh ({:.0} J: cruise {:.0}, vertical {:.0}, climb {:.0}), flight {:.1} s | evals {} | {:.1} ms | chosen {}",
        r.algorithm, r.seed, r.feasible, r.length_m, r.straight_line_m, r.min_clearance_m, r.cost.total, r.cost.length, r.cost.terrain, r.cost.boundary, r.cost.energy,
        r.energy.total_wh, r.energy.total_j, r.energy.cruise_j, r.energy.vertical_j, r.energy.climb_j, r.energy.flight_time_s, r.evaluations, r.elapsed_ms, r.chosen
    );
}

/// Prints `uavplan algorithms`.
pub fn algorithms_command() {
    for a in Algorithm::ALL {
        println!("{:<7} {}", a.name(), a.summary());
        for p in a.params() {
            let range = match p.kind {
                crate::optim::params::Kind::Number { min, max } => {
                    format!("number in [{min}, {max}]")
                }
                crate::optim::params::Kind::Integer { min, max } => {
                    format!("integer in [{min}, {max}]")
                }
                crate::optim::params::Kind::Bool => "bool".into(),
                crate::optim::params::Kind::Choice { values } => format!("one of {values:?}"),
            };
            println!(
                "    {:<20} default {:<10} {:<26} {}",
                p.name,
                serde_json::to_string(&p.default).unwrap_or_default(),
                range,
                p.description
            );
        }
    }
}
