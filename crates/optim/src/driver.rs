//! The only iteration loop of the crate: initial population, budget, cancellation, best-so-far,
//! convergence curve, observers.

use super::{ops, Bounds, Ctx, Objective, Optimizer, Population, Rng};
use rand::SeedableRng;
use std::sync::atomic::{AtomicBool, Ordering};
use std::time::{Duration, Instant};

/// When a run stops. Iterations always bind; evaluations and wall time optionally.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Budget {
    /// Maximum iterations `T` (schedules such as DBO's `R = 1 − t/T` read this).
    pub max_iters: u64,
    /// Stop before an iteration that would exceed this many evaluations (predicted from the last one).
    pub max_evals: Option<u64>,
    /// Stop after this much wall time. When it binds, the result depends on machine speed.
    pub max_time: Option<Duration>,
}

/// Why a run stopped.
#[derive(Clone, Copy, Debug, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum StopReason {
    /// `max_iters` reached.
    MaxIters,
    /// `max_evals` reached.
    MaxEvals,
    /// `max_time` reached.
    Timeout,
    /// The cancel flag was set.
    Cancelled,
}

/// Everything a run needs besides the algorithm and the objective.
#[derive(Clone, Debug)]
pub struct RunConfig {
    /// Population size `N`.
    pub population: usize,
    /// Budget.
    pub budget: Budget,
    /// RNG seed: the same seed, objective and algorithm give a bit-identical run.
    pub seed: u64,
    /// Candidates that replace the first rows of the initial population (clamped into the bounds).
    pub initial: Vec<Vec<f64>>,
}

/// What observers see after every iteration (borrowed, never cloned).
#[derive(Debug)]
pub struct Snapshot<'a> {
    /// Iterations completed.
    pub iter: u64,
    /// The iteration budget `T`.
    pub max_iters: u64,
    /// Evaluations so far.
    pub evals: u64,
    /// Best cost so far.
    pub best_cost: f64,
    /// Mean of the current population's finite costs.
    pub mean_cost: f64,
    /// Best candidate so far.
    pub best: &'a [f64],
    /// Time since the run started.
    pub elapsed: Duration,
}

/// A pipeline stage after the optimizer, as its result is known (the planner reports these; the
/// optimizer never does).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct StageSnapshot {
    /// `route_seed`, `polish`, or `chosen` (the returned candidate, last).
    pub stage: &'static str,
    /// The stage's cost as the result reports it.
    pub cost: f64,
    /// Length of its verified polyline (m).
    pub length_m: f64,
    /// Whether that polyline verified feasible.
    pub feasible: bool,
}

/// Receives a snapshot after every iteration, then one per later stage. Observers must not block.
pub trait Observer {
    /// Called after each iteration.
    fn on_iter(&mut self, _s: &Snapshot<'_>) {}
    /// Called after each stage that follows the optimizer, and for the chosen candidate last.
    fn on_stage(&mut self, _s: &StageSnapshot) {}
}

/// An observer that does nothing.
pub struct NoObserver;
impl Observer for NoObserver {}

impl<F: FnMut(&Snapshot<'_>)> Observer for F {
    fn on_iter(&mut self, s: &Snapshot<'_>) {
        self(s)
    }
}

/// The outcome of a run.
#[derive(Clone, Debug)]
pub struct RunResult {
    /// Best candidate ever evaluated.
    pub best: Vec<f64>,
    /// Its cost.
    pub best_cost: f64,
    /// Iterations completed.
    pub iterations: u64,
    /// Evaluations spent, including the initial population.
    pub evaluations: u64,
    /// Why the run stopped.
    pub stop: StopReason,
    /// Best cost after each iteration (index 0 = after initialisation).
    pub convergence: Vec<f64>,
    /// Wall time.
    pub elapsed: Duration,
}

fn mean_finite(c: &[f64]) -> f64 {
    let (s, n) = c
        .iter()
        .filter(|v| v.is_finite())
        .fold((0.0, 0usize), |(s, n), v| (s + v, n + 1));
    if n == 0 {
        f64::INFINITY
    } else {
        s / n as f64
    }
}

/// Runs `opt` on `f` until the budget is spent or `cancel` is set (checked before every iteration).
pub fn run(
    opt: &mut dyn Optimizer,
    f: &dyn Objective,
    cfg: &RunConfig,
    obs: &mut dyn Observer,
    cancel: &AtomicBool,
) -> RunResult {
    let started = Instant::now();
    let bounds: &Bounds = f.bounds();
    let dim = bounds.dim();
    let n = cfg.population.max(1);
    let mut rng = Rng::seed_from_u64(cfg.seed);
    let mut x = ops::sample(opt.init_strategy(), n, bounds, &mut rng);
    for (i, s) in cfg.initial.iter().take(n).enumerate() {
        let row = &mut x[i * dim..(i + 1) * dim];
        row.copy_from_slice(s);
        ops::clamp(row, &bounds.lo, &bounds.hi);
    }
    let max_iters = cfg.budget.max_iters;
    let mut ctx = Ctx {
        f,
        bounds,
        rng: &mut rng,
        iter: 0,
        frac_start: 0.0,
        frac_end: 0.0,
        evals: 0,
        best_x: x[..dim].to_vec(),
        best_f: f64::INFINITY,
    };
    let mut costs = vec![0.0; n];
    for i in 0..n {
        costs[i] = ctx.eval(&x[i * dim..(i + 1) * dim]);
    }
    opt.init(&mut ctx, Population { x, f: costs, dim });
    let mut convergence = Vec::with_capacity(max_iters as usize + 1);
    convergence.push(ctx.best_f);
    let mut last_step_evals = n as u64;
    let stop = loop {
        if cancel.load(Ordering::Relaxed) {
            break StopReason::Cancelled;
        }
        if ctx.iter >= max_iters {
            break StopReason::MaxIters;
        }
        if let Some(me) = cfg.budget.max_evals {
            if ctx.evals + last_step_evals > me {
                break StopReason::MaxEvals;
            }
        }
        if let Some(mt) = cfg.budget.max_time {
            if started.elapsed() >= mt {
                break StopReason::Timeout;
            }
        }
        let t = ctx.iter + 1;
        let frac = |k: u64| {
            let mut p = k as f64 / max_iters as f64;
            if let Some(me) = cfg.budget.max_evals {
                p = p.max((ctx.evals + (k + 1 - t) * last_step_evals) as f64 / me as f64);
            }
            p.min(1.0)
        };
        let (fs, fe) = (frac(t - 1), frac(t));
        ctx.iter = t;
        ctx.frac_start = fs;
        ctx.frac_end = fe;
        let before = ctx.evals;
        opt.step(&mut ctx);
        last_step_evals = (ctx.evals - before).max(1);
        convergence.push(ctx.best_f);
        obs.on_iter(&Snapshot {
            iter: ctx.iter,
            max_iters,
            evals: ctx.evals,
            best_cost: ctx.best_f,
            mean_cost: mean_finite(opt.costs()),
            best: &ctx.best_x,
            elapsed: started.elapsed(),
        });
    };
    RunResult {
        best: ctx.best_x,
        best_cost: ctx.best_f,
        iterations: ctx.iter,
        evaluations: ctx.evals,
        stop,
        convergence,
        elapsed: started.elapsed(),
    }
}
