//! The experiments' problems and single runs: one seeded optimizer run on a benchmark function or
//! one `pipeline: "paper"` plan of a scenario, and the thread pool that runs them in task order.

use super::args::Config;
use serde::Serialize;
use std::collections::BTreeMap;
use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicBool, AtomicUsize, Ordering};
use std::sync::Mutex;
use std::time::Instant;
use uavplan_core::cost::Collision;
use uavplan_optim::functions::FunctionId;
use uavplan_optim::{self as optim, Algorithm, AlgorithmSpec, Budget, NoObserver, RunConfig};
use uavplan_planner::plan::plan;
use uavplan_planner::scenario::{parse_request, Limits, PlanSpec, Stages, PAPER_CONTROL_POINTS};

/// A problem of the experiments.
#[derive(Clone)]
pub(super) enum Problem {
    Function(FunctionId),
    Scenario {
        name: String,
        spec: Box<PlanSpec>,
        straight: f64,
    },
}

impl Problem {
    pub(super) fn name(&self) -> String {
        match self {
            Problem::Function(f) => f.name().to_string(),
            Problem::Scenario { name, .. } => name.clone(),
        }
    }
}

/// One run, as written to `runs.jsonl`.
#[derive(Clone, Debug, Serialize)]
pub struct Record {
    /// Algorithm.
    pub algorithm: &'static str,
    /// Problem (F1…F9 or scenario name).
    pub problem: String,
    /// Seed.
    pub seed: u64,
    /// Best cost the optimizer reached.
    pub final_cost: f64,
    /// Verified length of the returned polyline (scenarios).
    pub length_m: Option<f64>,
    /// Verified feasible (scenarios).
    pub feasible: Option<bool>,
    /// Evaluations spent.
    pub evaluations: u64,
    /// Iterations completed.
    pub iterations: u64,
    /// Wall time (ms); not reproducible, never in the CSVs.
    pub elapsed_ms: f64,
    /// Best cost after initialisation and after every iteration.
    pub convergence: Vec<f64>,
    #[serde(skip)]
    pub(super) waypoints: Option<Vec<[f64; 3]>>,
}

fn load_scenario(path: &Path) -> Result<Problem, String> {
    let text = std::fs::read_to_string(path).map_err(|e| format!("{}: {e}", path.display()))?;
    let stem = path
        .file_stem()
        .map(|s| s.to_string_lossy().into_owned())
        .unwrap_or_default();
    scenario_problem(&stem, &text).map_err(|e| format!("{}: {e}", path.display()))
}

fn scenario_problem(stem: &str, text: &str) -> Result<Problem, String> {
    let req = parse_request(text)?;
    let spec = req
        .into_spec(&Limits::default())
        .map_err(|r| format!("{:?}", r.errors))?;
    let name = spec.name.clone().unwrap_or_else(|| stem.to_string());
    let straight = spec.mission.straight_distance();
    Ok(Problem::Scenario {
        name,
        spec: Box::new(spec),
        straight,
    })
}

/// The iteration and evaluation limits of every run: equal iterations, or equal evaluations under
/// the service's iteration cap.
fn limits(c: &Config) -> (u64, Option<u64>) {
    match c.evaluations {
        Some(e) => (Limits::default().max_iterations, Some(e)),
        None => (c.iterations, None),
    }
}

fn run_one(p: &Problem, a: Algorithm, seed: u64, mode: Collision, c: &Config) -> Record {
    match p {
        Problem::Function(f) => run_function(*f, a, seed, c),
        Problem::Scenario { name, spec, .. } => run_scenario(name, spec, a, seed, mode, c),
    }
}

fn run_function(f: FunctionId, a: Algorithm, seed: u64, c: &Config) -> Record {
    let t = Instant::now();
    let (max_iters, max_evals) = limits(c);
    let obj = f.function();
    let cfg = RunConfig {
        population: 30,
        budget: Budget {
            max_iters,
            max_evals,
            max_time: None,
        },
        seed,
        initial: vec![],
    };
    let r = optim::run(
        AlgorithmSpec::default_for(a).build().as_mut(),
        &obj,
        &cfg,
        &mut NoObserver,
        &AtomicBool::new(false),
    );
    Record {
        algorithm: a.name(),
        problem: f.name().into(),
        seed,
        final_cost: r.best_cost,
        length_m: None,
        feasible: None,
        evaluations: r.evaluations,
        iterations: r.iterations,
        elapsed_ms: t.elapsed().as_secs_f64() * 1e3,
        convergence: r.convergence,
        waypoints: None,
    }
}

fn run_scenario(
    name: &str,
    spec: &PlanSpec,
    a: Algorithm,
    seed: u64,
    mode: Collision,
    c: &Config,
) -> Record {
    let t = Instant::now();
    let (iters, max_evals) = limits(c);
    let mut s = spec.clone();
    s.planner.algorithm = AlgorithmSpec::default_for(a);
    s.planner.seed = seed;
    s.planner.iterations = iters;
    s.planner.max_evaluations = max_evals;
    s.planner.population = 30;
    s.planner.control_points = PAPER_CONTROL_POINTS as usize;
    s.planner.stages = Stages {
        route_seed: false,
        polish: false,
    };
    s.weights.collision = mode;
    let r = plan(&s, &mut NoObserver, &AtomicBool::new(false));
    Record {
        algorithm: a.name(),
        problem: name.to_string(),
        seed,
        final_cost: r.convergence.last().copied().unwrap_or(f64::INFINITY),
        length_m: Some(r.length_m),
        feasible: Some(r.feasible),
        evaluations: r.evaluations,
        iterations: r.iterations,
        elapsed_ms: t.elapsed().as_secs_f64() * 1e3,
        convergence: r.convergence,
        waypoints: Some(r.waypoints),
    }
}

/// One run to do: (problem index, algorithm, seed, collision mode).
pub(super) type Task = (usize, Algorithm, u64, Collision);

/// Runs the tasks on `threads` threads; results come back in task order.
pub(super) fn execute(
    tasks: &[Task],
    problems: &[Problem],
    c: &Config,
    threads: usize,
) -> Vec<Record> {
    let next = AtomicUsize::new(0);
    let out: Mutex<Vec<Option<Record>>> = Mutex::new(vec![None; tasks.len()]);
    std::thread::scope(|sc| {
        for _ in 0..threads.max(1) {
            sc.spawn(|| loop {
                let i = next.fetch_add(1, Ordering::Relaxed);
                let Some(&(p, a, seed, mode)) = tasks.get(i) else {
                    break;
                };
                let r = run_one(&problems[p], a, seed, mode, c);
                out.lock().expect("results lock")[i] = Some(r);
            });
        }
    });
    out.into_inner()
        .expect("results lock")
        .into_iter()
        .map(|r| r.expect("every task ran"))
        .collect()
}

/// The nine benchmark functions, the paper's four scenarios and the `--scenario` files.
pub(super) fn all_problems(extra: &[PathBuf]) -> Result<Vec<Problem>, String> {
    let mut problems: Vec<Problem> = FunctionId::ALL
        .iter()
        .map(|f| Problem::Function(*f))
        .collect();
    for (name, text) in uavplan_planner::scenario::PAPER_SCENARIOS {
        problems.push(scenario_problem(name, text)?);
    }
    for p in extra {
        problems.push(load_scenario(p)?);
    }
    Ok(problems)
}

/// The straight-line distance of each scenario, by name.
pub(super) fn straight_distances(problems: &[Problem]) -> BTreeMap<String, f64> {
    problems
        .iter()
        .filter_map(|p| {
            if let Problem::Scenario { name, straight, .. } = p {
                Some((name.clone(), *straight))
            } else {
                None
            }
        })
        .collect()
}
