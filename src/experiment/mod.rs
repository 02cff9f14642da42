//! `uavplan experiment`: the paper's experiments (§5.2 functions, §5.3 scenarios, §5.4 ablation) as
//! many independent seeded runs in parallel, with per-run JSON lines, summary CSVs, SVG figures and a
//! Markdown report set beside the paper's printed numbers.
//!
//! Every run is reproducible from (algorithm, problem, seed); runs are executed on all cores but
//! collected in task order, so the CSVs are identical on re-runs (wall times appear only in
//! `runs.jsonl`). Scenario runs use `pipeline: "paper"` (the algorithm alone, n = 3 control points) and
//! report the verified length of the returned polyline.

mod modes;
pub mod paper;
pub mod stats;

use crate::cost::Collision;
use crate::functions::FunctionId;
use crate::optim::{self, Algorithm, AlgorithmSpec, Budget, NoObserver, RunConfig};
use crate::plan::plan;
use crate::plot;
use crate::scenario::{parse_request, Limits, PlanSpec, Stages, PAPER_CONTROL_POINTS};
use serde::Serialize;
use std::collections::{BTreeMap, HashMap};
use std::fmt::Write as _;
use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicBool, AtomicUsize, Ordering};
use std::sync::Mutex;
use std::time::Instant;

/// Options of `uavplan experiment`.
#[derive(Clone, Debug, clap::Args)]
pub struct ExperimentArgs {
    /// `functions` (Tables 6–7), `scenarios` (§5.3), `ablation` (§5.4) or `all`.
    #[arg(long, default_value = "all", value_parser = ["functions", "scenarios", "ablation", "all"])]
    pub suite: String,
    /// Comma-separated algorithms (default: the suite's).
    #[arg(long, value_delimiter = ',')]
    pub algorithms: Vec<String>,
    /// Runs per algorithm and problem (default 30 for functions, 50 for scenarios).
    #[arg(long)]
    pub runs: Option<u64>,
    /// Seed of run 0 (run k uses seed + k).
    #[arg(long, default_value_t = 1)]
    pub seed: u64,
    /// Iterations per run (the paper's T).
    #[arg(long, default_value_t = 200)]
    pub iterations: u64,
    /// Compare at this many evaluations instead of at equal iterations.
    #[arg(long)]
    pub evaluations: Option<u64>,
    /// Extra scenario files for the scenario suites (besides examples/scenarios/paper-s1..s4).
    #[arg(long = "scenario")]
    pub scenarios: Vec<PathBuf>,
    /// Output directory (runs.jsonl, *.csv, figures/, results.md).
    #[arg(long, default_value = "out/experiment")]
    pub out: PathBuf,
    /// Where to write the report (default OUT/results.md); figure links are made relative to it.
    #[arg(long)]
    pub report: Option<PathBuf>,
    /// Smoke-test preset: 3 runs of 30 iterations everywhere.
    #[arg(long)]
    pub quick: bool,
    /// Worker threads (default: the number of cores).
    #[arg(long)]
    pub threads: Option<usize>,
    /// `cost.collision` of the scenario runs: `samples` (the paper's model), `segments`, or `both`
    /// (each scenario suite twice; the second's name ends in `_segments`).
    #[arg(long, default_value = "samples", value_parser = ["samples", "segments", "both"])]
    pub collision: String,
}

/// A problem of the experiments.
#[derive(Clone)]
enum Problem {
    Function(FunctionId),
    Scenario {
        name: String,
        spec: Box<PlanSpec>,
        straight: f64,
    },
}

impl Problem {
    fn name(&self) -> String {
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
    waypoints: Option<Vec<[f64; 3]>>,
}

struct Config {
    runs_functions: u64,
    runs_scenarios: u64,
    iterations: u64,
    evaluations: Option<u64>,
    seed: u64,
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

fn run_one(p: &Problem, a: Algorithm, seed: u64, mode: Collision, c: &Config) -> Record {
    let t = Instant::now();
    let (iters, max_evals) = match c.evaluations {
        Some(e) => (Limits::default().max_iterations, Some(e)),
        None => (c.iterations, None),
    };
    match p {
        Problem::Function(f) => {
            let obj = f.function();
            let cfg = RunConfig {
                population: 30,
                budget: Budget {
                    max_iters: iters,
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
        Problem::Scenario { name, spec, .. } => {
            let mut s = (**spec).clone();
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
                problem: name.clone(),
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
    }
}

/// One run to do: (problem index, algorithm, seed, collision mode).
type Task = (usize, Algorithm, u64, Collision);

/// The collision modes of `--collision` and the suffix of their scenario suites.
fn collision_modes(arg: &str) -> Vec<(Collision, &'static str)> {
    match arg {
        "segments" => vec![(Collision::Segments, "_segments")],
        "both" => vec![(Collision::Samples, ""), (Collision::Segments, "_segments")],
        _ => vec![(Collision::Samples, "")],
    }
}

/// Runs the tasks on `threads` threads; results come back in task order.
fn execute(tasks: &[Task], problems: &[Problem], c: &Config, threads: usize) -> Vec<Record> {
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

/// Statistics of one (problem, algorithm) cell.
#[derive(Clone, Debug)]
pub(crate) struct Cell {
    runs: usize,
    values: Vec<f64>,
    test_values: Vec<f64>,
    feasible: usize,
}

fn cells(records: &[&Record], scenario: bool) -> BTreeMap<(String, &'static str), Cell> {
    let mut m: BTreeMap<(String, &'static str), Cell> = BTreeMap::new();
    for r in records {
        let e = m.entry((r.problem.clone(), r.algorithm)).or_insert(Cell {
            runs: 0,
            values: vec![],
            test_values: vec![],
            feasible: 0,
        });
        e.runs += 1;
        if scenario {
            let ok = r.feasible == Some(true);
            let len = r.length_m.unwrap_or(f64::INFINITY);
            if ok {
                e.feasible += 1;
                e.values.push(len);
            }
            e.test_values.push(if ok { len } else { f64::INFINITY });
        } else {
            e.values.push(r.final_cost);
            e.test_values.push(r.final_cost);
        }
    }
    m
}

fn num(v: f64) -> String {
    if v.is_finite() {
        format!("{v}")
    } else {
        String::new()
    }
}

pub(crate) fn sci(v: f64) -> String {
    if v.is_nan() {
        "–".into()
    } else if v == 0.0 {
        "0".into()
    } else {
        format!("{v:.3e}")
    }
}

/// Writes `functions.csv`-style summaries and returns them as Markdown-ready rows.
fn function_csv(
    name: &str,
    m: &BTreeMap<(String, &'static str), Cell>,
    algs: &[Algorithm],
    problems: &[String],
    dir: &Path,
) -> Result<(), String> {
    let mut csv = String::from("function,algorithm,runs,min,mean,std,median,p_vs_hmsdbo\n");
    for p in problems {
        let Some(reference) = m.get(&(p.clone(), "hmsdbo")) else {
            continue;
        };
        for a in algs {
            let Some(c) = m.get(&(p.clone(), a.name())) else {
                continue;
            };
            let pv = if a.name() == "hmsdbo" {
                f64::NAN
            } else {
                stats::rank_sum_p(&reference.test_values, &c.test_values)
            };
            let min = c.values.iter().copied().fold(f64::INFINITY, f64::min);
            let _ = writeln!(
                csv,
                "{p},{},{},{},{},{},{},{}",
                a.name(),
                c.runs,
                num(min),
                num(stats::mean(&c.values)),
                num(stats::std(&c.values)),
                num(stats::median(&c.values)),
                num(pv)
            );
        }
    }
    std::fs::write(dir.join(name), csv).map_err(|e| e.to_string())
}

fn scenario_csv(
    name: &str,
    m: &BTreeMap<(String, &'static str), Cell>,
    algs: &[Algorithm],
    problems: &[String],
    dir: &Path,
) -> Result<(), String> {
    let mut csv = String::from("scenario,algorithm,runs,feasible,success_rate,best,mean,median,worst,std,p_vs_hmsdbo,hmsdbo_best_reduction_pct,hmsdbo_median_reduction_pct\n");
    for p in problems {
        let reference = m.get(&(p.clone(), "hmsdbo"));
        for a in algs {
            let Some(c) = m.get(&(p.clone(), a.name())) else {
                continue;
            };
            let best = c.values.iter().copied().fold(f64::INFINITY, f64::min);
            let worst = c.values.iter().copied().fold(f64::NEG_INFINITY, f64::max);
            let (pv, rb, rm) = match reference {
                Some(r) if a.name() != "hmsdbo" => {
                    let rbest = r.values.iter().copied().fold(f64::INFINITY, f64::min);
                    (
                        stats::rank_sum_p(&r.test_values, &c.test_values),
                        (best - rbest) / best * 100.0,
                        (stats::median(&c.values) - stats::median(&r.values))
                            / stats::median(&c.values)
                            * 100.0,
                    )
                }
                _ => (f64::NAN, f64::NAN, f64::NAN),
            };
            let _ = writeln!(
                csv,
                "{p},{},{},{},{},{},{},{},{},{},{},{},{}",
                a.name(),
                c.runs,
                c.feasible,
                c.feasible as f64 / c.runs as f64,
                num(best),
                num(stats::mean(&c.values)),
                num(stats::median(&c.values)),
                num(worst),
                num(stats::std(&c.values)),
                num(pv),
                num(rb),
                num(rm)
            );
        }
    }
    std::fs::write(dir.join(name), csv).map_err(|e| e.to_string())
}

/// Mean best cost per iteration over the runs of one cell.
fn mean_curve(
    records: &[&Record],
    problem: &str,
    alg: &str,
    transform: impl Fn(f64) -> f64,
) -> Vec<(f64, f64)> {
    let rs: Vec<&&Record> = records
        .iter()
        .filter(|r| r.problem == problem && r.algorithm == alg)
        .collect();
    let len = rs.iter().map(|r| r.convergence.len()).max().unwrap_or(0);
    (0..len)
        .filter_map(|t| {
            let v: Vec<f64> = rs
                .iter()
                .filter_map(|r| r.convergence.get(t).copied())
                .filter(|v| v.is_finite())
                .collect();
            (!v.is_empty()).then(|| (t as f64, transform(stats::mean(&v))))
        })
        .collect()
}

fn write_figure(dir: &Path, name: &str, svg: &str) -> Result<(), String> {
    std::fs::write(dir.join("figures").join(name), svg).map_err(|e| format!("{name}: {e}"))
}

/// Runs `uavplan experiment`.
pub fn run(args: &ExperimentArgs) -> Result<(), String> {
    let started = Instant::now();
    let c = Config {
        runs_functions: if args.quick {
            3
        } else {
            args.runs.unwrap_or(30)
        },
        runs_scenarios: if args.quick {
            3
        } else {
            args.runs.unwrap_or(50)
        },
        iterations: if args.quick { 30 } else { args.iterations },
        evaluations: args.evaluations,
        seed: args.seed,
    };
    let suites: Vec<&str> = if args.suite == "all" {
        vec!["functions", "scenarios", "ablation"]
    } else {
        vec![args.suite.as_str()]
    };
    let chosen: Option<Vec<Algorithm>> = if args.algorithms.is_empty() {
        None
    } else {
        Some(
            args.algorithms
                .iter()
                .map(|n| Algorithm::parse(n).ok_or_else(|| format!("unknown algorithm {n}")))
                .collect::<Result<_, _>>()?,
        )
    };
    let mut problems: Vec<Problem> = FunctionId::ALL
        .iter()
        .map(|f| Problem::Function(*f))
        .collect();
    for (name, text) in crate::scenario::PAPER_SCENARIOS {
        problems.push(scenario_problem(name, text)?);
    }
    for p in &args.scenarios {
        problems.push(load_scenario(p)?);
    }
    let is_fn = |p: &Problem| matches!(p, Problem::Function(_));
    // tasks, deduplicated across suites by (problem, algorithm, seed)
    let modes = collision_modes(&args.collision);
    let mut plan_of: Vec<(String, bool, Vec<Algorithm>, Collision)> = Vec::new();
    for s in &suites {
        let default = if *s == "ablation" {
            Algorithm::ABLATION.to_vec()
        } else {
            Algorithm::PAPER_COMPARISON.to_vec()
        };
        let algs = chosen.clone().unwrap_or(default);
        let (functions, scenarios) = match *s {
            "functions" => (Some("functions"), None),
            "scenarios" => (None, Some("scenarios")),
            _ => (Some("ablation_functions"), Some("ablation_scenarios")),
        };
        if let Some(f) = functions {
            plan_of.push((f.into(), true, algs.clone(), Collision::Samples));
        }
        for (mode, suffix) in scenarios
            .into_iter()
            .flat_map(|n| modes.iter().map(move |m| (n, m)))
            .map(|(n, (m, x))| (*m, format!("{n}{x}")))
        {
            plan_of.push((suffix, false, algs.clone(), mode));
        }
    }
    let mut index: HashMap<Task, usize> = HashMap::new();
    let mut tasks = Vec::new();
    for (_, functions, algs, mode) in &plan_of {
        for (pi, _) in problems
            .iter()
            .enumerate()
            .filter(|(_, p)| is_fn(p) == *functions)
        {
            let runs = if *functions {
                c.runs_functions
            } else {
                c.runs_scenarios
            };
            for a in algs {
                for k in 0..runs {
                    let key = (pi, *a, c.seed + k, *mode);
                    index.entry(key).or_insert_with(|| {
                        tasks.push(key);
                        tasks.len() - 1
                    });
                }
            }
        }
    }
    let threads = args.threads.unwrap_or_else(|| {
        std::thread::available_parallelism()
            .map(|n| n.get())
            .unwrap_or(2)
    });
    eprintln!("experiment: {} runs on {threads} threads", tasks.len());
    let records = execute(&tasks, &problems, &c, threads);
    let compute_s = started.elapsed().as_secs_f64();
    let dir = &args.out;
    std::fs::create_dir_all(dir.join("figures")).map_err(|e| e.to_string())?;
    let mut jsonl = String::new();
    for r in &records {
        jsonl.push_str(&serde_json::to_string(r).map_err(|e| e.to_string())?);
        jsonl.push('\n');
    }
    std::fs::write(dir.join("runs.jsonl"), jsonl).map_err(|e| e.to_string())?;
    let report_path = args
        .report
        .clone()
        .unwrap_or_else(|| dir.join("results.md"));
    let fig_rel = relative(
        &dir.join("figures"),
        report_path.parent().unwrap_or(Path::new(".")),
    );
    let mut report = paper::Report::new(&args_line(args), compute_s, threads, tasks.len());
    let mut by_mode = Vec::new();
    for (suite, functions, algs, mode) in &plan_of {
        let pnames: Vec<String> = problems
            .iter()
            .filter(|p| is_fn(p) == *functions)
            .map(|p| p.name())
            .collect();
        let recs: Vec<&Record> = pnames
            .iter()
            .flat_map(|pn| {
                let pi = problems
                    .iter()
                    .position(|p| &p.name() == pn)
                    .expect("problem");
                let runs = if *functions {
                    c.runs_functions
                } else {
                    c.runs_scenarios
                };
                algs.iter()
                    .flat_map(move |a| (0..runs).map(move |k| (pi, *a, c.seed + k, *mode)))
            })
            .map(|key| &records[index[&key]])
            .collect();
        let m = cells(&recs, !functions);
        if *functions {
            function_csv(&format!("{suite}.csv"), &m, algs, &pnames, dir)?;
            for pn in &pnames {
                let f = FunctionId::ALL
                    .iter()
                    .find(|f| f.name() == pn)
                    .expect("function");
                let opt = f.optimum();
                let series: Vec<(String, Vec<(f64, f64)>)> = algs
                    .iter()
                    .map(|a| {
                        (
                            a.name().to_string(),
                            mean_curve(&recs, pn, a.name(), |v| (v - opt).max(1e-16).log10()),
                        )
                    })
                    .collect();
                let svg = plot::lines(
                    &format!("{pn}: mean best error over runs ({suite})"),
                    "iteration",
                    "log10(best − optimum)",
                    &series,
                )?;
                write_figure(dir, &format!("{suite}_{pn}_convergence.svg"), &svg)?;
            }
        } else {
            scenario_csv(&format!("{suite}.csv"), &m, algs, &pnames, dir)?;
            for pn in &pnames {
                let series: Vec<(String, Vec<(f64, f64)>)> = algs
                    .iter()
                    .map(|a| (a.name().to_string(), mean_curve(&recs, pn, a.name(), |v| v)))
                    .collect();
                // Clip the y-range to where the curves are informative (early penalties are huge).
                let cap = series
                    .iter()
                    .filter_map(|(_, s)| s.get(s.len() / 10).map(|p| p.1))
                    .fold(0.0, f64::max);
                let clipped: Vec<(String, Vec<(f64, f64)>)> = series
                    .into_iter()
                    .map(|(n, s)| (n, s.into_iter().filter(|p| p.1 <= cap).collect()))
                    .collect();
                let svg = plot::lines(
                    &format!("{pn}: mean best cost over runs ({suite})"),
                    "iteration",
                    "cost",
                    &clipped,
                )?;
                write_figure(dir, &format!("{suite}_{pn}_convergence.svg"), &svg)?;
                let groups: Vec<(String, Vec<f64>)> = algs
                    .iter()
                    .map(|a| {
                        let v = m
                            .get(&(pn.clone(), a.name()))
                            .map(|c| c.values.clone())
                            .unwrap_or_default();
                        (format!("{} ({} feasible)", a.name(), v.len()), v)
                    })
                    .collect();
                let svg = plot::boxes(
                    &format!("{pn}: verified path length of feasible runs ({suite})"),
                    "length (m)",
                    &groups,
                )?;
                write_figure(dir, &format!("{suite}_{pn}_box.svg"), &svg)?;
                let Some(Problem::Scenario { spec, .. }) =
                    problems.iter().find(|p| &p.name() == pn)
                else {
                    continue;
                };
                let best_paths: Vec<(String, Vec<[f64; 3]>)> = algs
                    .iter()
                    .filter_map(|a| {
                        recs.iter()
                            .filter(|r| {
                                &r.problem == pn
                                    && r.algorithm == a.name()
                                    && r.feasible == Some(true)
                            })
                            .min_by(|x, y| {
                                x.length_m
                                    .unwrap_or(f64::INFINITY)
                                    .total_cmp(&y.length_m.unwrap_or(f64::INFINITY))
                            })
                            .and_then(|r| {
                                r.waypoints.clone().map(|w| {
                                    (
                                        format!(
                                            "{} ({:.1} m)",
                                            a.name(),
                                            r.length_m.unwrap_or(0.0)
                                        ),
                                        w,
                                    )
                                })
                            })
                    })
                    .collect();
                let svg = plot::top_view(
                    &format!("{pn}: shortest feasible path per algorithm, top view ({suite})"),
                    &spec.terrain,
                    &best_paths,
                )?;
                write_figure(dir, &format!("{suite}_{pn}_top.svg"), &svg)?;
                let svg = plot::profile(
                    &format!("{pn}: vertical profiles ({suite})"),
                    &spec.terrain,
                    &best_paths,
                    spec.mission.min_clearance_m(),
                    spec.profile_datum(),
                )?;
                write_figure(dir, &format!("{suite}_{pn}_profile.svg"), &svg)?;
            }
        }
        let straight: BTreeMap<String, f64> = problems
            .iter()
            .filter_map(|p| {
                if let Problem::Scenario { name, straight, .. } = p {
                    Some((name.clone(), *straight))
                } else {
                    None
                }
            })
            .collect();
        report.suite(suite, *functions, &m, algs, &pnames, &straight, &fig_rel);
        if !functions {
            by_mode.push((suite.clone(), *mode, m, algs.clone(), pnames));
        }
    }
    if modes.len() > 1 {
        report.append(&modes::side_by_side(&by_mode));
    }
    std::fs::write(&report_path, report.finish()).map_err(|e| e.to_string())?;
    eprintln!(
        "experiment: wrote {} and {} in {:.1} s",
        dir.display(),
        report_path.display(),
        started.elapsed().as_secs_f64()
    );
    Ok(())
}

fn args_line(a: &ExperimentArgs) -> String {
    let mut s = format!("uavplan experiment --suite {}", a.suite);
    if a.quick {
        s += " --quick";
    }
    if !a.algorithms.is_empty() {
        let _ = write!(s, " --algorithms {}", a.algorithms.join(","));
    }
    if let Some(r) = a.runs {
        let _ = write!(s, " --runs {r}");
    }
    if a.seed != 1 {
        let _ = write!(s, " --seed {}", a.seed);
    }
    if a.iterations != 200 {
        let _ = write!(s, " --iterations {}", a.iterations);
    }
    if let Some(e) = a.evaluations {
        let _ = write!(s, " --evaluations {e}");
    }
    for p in &a.scenarios {
        let _ = write!(s, " --scenario {}", p.display());
    }
    let _ = write!(s, " --out {}", a.out.display());
    if let Some(r) = &a.report {
        let _ = write!(s, " --report {}", r.display());
    }
    if a.collision != "samples" {
        let _ = write!(s, " --collision {}", a.collision);
    }
    s
}

/// `to` expressed relative to the directory `from` (both relative to the same working directory).
fn relative(to: &Path, from: &Path) -> String {
    let t: Vec<_> = to.components().collect();
    let f: Vec<_> = from
        .components()
        .filter(|c| !matches!(c, std::path::Component::CurDir))
        .collect();
    let common = t.iter().zip(&f).take_while(|(a, b)| a == b).count();
    let mut parts: Vec<String> = std::iter::repeat_n("..".to_string(), f.len() - common).collect();
    parts.extend(
        t[common..]
            .iter()
            .map(|c| c.as_os_str().to_string_lossy().into_owned()),
    );
    if parts.is_empty() {
        ".".into()
    } else {
        parts.join("/")
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn quick(out: &Path) -> ExperimentArgs {
        ExperimentArgs {
            suite: "all".into(),
            algorithms: vec![],
            runs: None,
            seed: 1,
            iterations: 200,
            evaluations: None,
            scenarios: vec![],
            out: out.to_path_buf(),
            report: None,
            quick: true,
            threads: Some(2),
            collision: "samples".into(),
        }
    }

    #[test]
    fn the_quick_preset_writes_parseable_outputs_and_reproduces_every_csv_exactly() {
        let base = std::env::temp_dir().join(format!("uavplan-experiment-{}", std::process::id()));
        let (a, b) = (base.join("a"), base.join("b"));
        run(&quick(&a)).unwrap();
        run(&quick(&b)).unwrap();
        for csv in [
            "functions.csv",
            "scenarios.csv",
            "ablation_functions.csv",
            "ablation_scenarios.csv",
        ] {
            let x = std::fs::read_to_string(a.join(csv)).unwrap();
            assert_eq!(
                x,
                std::fs::read_to_string(b.join(csv)).unwrap(),
                "{csv} differs between identical runs"
            );
            let rows: Vec<&str> = x.lines().collect();
            let cols = rows[0].split(',').count();
            assert!(
                rows.len() > 4 && rows.iter().all(|r| r.split(',').count() == cols),
                "{csv}"
            );
        }
        // 6 algorithms × 9 functions + 6 × 4 scenarios, plus the ablation-only variants, 3 runs each
        let lines: Vec<serde_json::Value> = std::fs::read_to_string(a.join("runs.jsonl"))
            .unwrap()
            .lines()
            .map(|l| serde_json::from_str(l).unwrap())
            .collect();
        assert_eq!(lines.len(), (6 * 13 + 3 * 13) * 3);
        assert!(lines
            .iter()
            .all(|l| l["convergence"].as_array().is_some_and(|c| c.len() == 31)));
        let figs: Vec<_> = std::fs::read_dir(a.join("figures"))
            .unwrap()
            .map(|e| e.unwrap().path())
            .collect();
        assert_eq!(figs.len(), 2 * 9 + 2 * 4 * 4);
        assert!(figs
            .iter()
            .all(|f| std::fs::read_to_string(f).unwrap().contains("<svg")));
        let report = std::fs::read_to_string(a.join("results.md")).unwrap();
        assert!(report.contains("### paper-s4") && report.contains("## Discussion"));
        std::fs::remove_dir_all(&base).ok();
    }

    #[test]
    fn relative_figure_links_point_from_the_report_to_the_figures() {
        assert_eq!(
            relative(Path::new("docs/results/figures"), Path::new("docs")),
            "results/figures"
        );
        assert_eq!(
            relative(Path::new("out/x/figures"), Path::new("out/x")),
            "figures"
        );
        assert_eq!(
            relative(Path::new("a/figures"), Path::new("b")),
            "../a/figures"
        );
    }
}
