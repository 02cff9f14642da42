//! uavplan-optim: population-based optimizers and the one driver loop that runs them.
//!
//! Split (argmin's `Executor`/`Solver`): [`driver::run`] owns iterations, evaluation counting,
//! best-so-far, observers, cancellation and budgets; an algorithm implements only [`Optimizer::step`]
//! (one iteration) over a [`Ctx`] whose `eval` counts every evaluation.
//!
//! Glossary: *iteration* = one call of `step`; *evaluation* = one objective call; *cost* = objective
//! value, lower is better (never "fitness"); *candidate* = one decision vector.
//!
//! May use: std, rand, serde. This crate knows nothing of terrain, paths or cost (it is below
//! `uavplan-core`, so the compiler keeps it so). [`functions`] holds the paper's benchmark
//! functions F1–F9, the objectives the experiments run the optimizers on outside path planning.
#![warn(missing_docs)]

pub mod algorithms;
pub mod driver;
pub mod functions;
pub mod ops;
pub mod params;
pub mod registry;

#[cfg(test)]
mod conformance;

pub use driver::{
    run, Budget, NoObserver, Observer, RunConfig, RunResult, Snapshot, StageSnapshot, StopReason,
};
pub use registry::{Algorithm, AlgorithmSpec};

/// The seeded random generator of a run (a named, versioned stream: not `StdRng`).
pub type Rng = rand_chacha::ChaCha8Rng;

/// A minimisation problem over a box.
pub trait Objective: Sync {
    /// Dimension of a candidate.
    fn dim(&self) -> usize;
    /// Box bounds of a candidate.
    fn bounds(&self) -> &Bounds;
    /// Cost of a candidate (lower is better). `NaN` is treated as `+∞` by the driver.
    fn cost(&self, x: &[f64]) -> f64;
}

/// Box bounds `lo ≤ x ≤ hi`.
#[derive(Clone, Debug, PartialEq)]
pub struct Bounds {
    /// Lower bounds.
    pub lo: Vec<f64>,
    /// Upper bounds.
    pub hi: Vec<f64>,
}

impl Bounds {
    /// Bounds from two equally long vectors with `lo ≤ hi` (finite).
    pub fn new(lo: Vec<f64>, hi: Vec<f64>) -> Self {
        assert_eq!(lo.len(), hi.len());
        assert!(
            lo.iter()
                .zip(&hi)
                .all(|(l, h)| l <= h && l.is_finite() && h.is_finite()),
            "bounds"
        );
        Self { lo, hi }
    }
    /// The same interval in every one of `dim` coordinates.
    pub fn uniform(dim: usize, lo: f64, hi: f64) -> Self {
        Self::new(vec![lo; dim], vec![hi; dim])
    }
    /// Dimension.
    pub fn dim(&self) -> usize {
        self.lo.len()
    }
    /// True when every coordinate of `x` is within the bounds.
    pub fn contains(&self, x: &[f64]) -> bool {
        x.iter()
            .zip(self.lo.iter().zip(&self.hi))
            .all(|(v, (l, h))| *v >= *l && *v <= *h)
    }
}

/// A flat population: `n` candidates of `dim` coordinates, row-major, with their costs.
#[derive(Clone, Debug)]
pub struct Population {
    /// Positions, `n * dim`.
    pub x: Vec<f64>,
    /// Costs, `n`.
    pub f: Vec<f64>,
    /// Candidate dimension.
    pub dim: usize,
}

impl Population {
    /// Number of candidates.
    pub fn len(&self) -> usize {
        self.f.len()
    }
    /// True when empty.
    pub fn is_empty(&self) -> bool {
        self.f.is_empty()
    }
    /// Candidate `i`.
    pub fn row(&self, i: usize) -> &[f64] {
        &self.x[i * self.dim..(i + 1) * self.dim]
    }
}

/// How the driver samples the initial population.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Init {
    /// `lo + U(0,1)·(hi − lo)` per coordinate.
    Uniform,
    /// Latin hypercube (paper Eq. 31); keeps the best of `maximin_iters` designs by minimum pairwise distance.
    Lhs {
        /// 1 = plain LHS as printed; 5 imitates MATLAB `lhsdesign`.
        maximin_iters: usize,
    },
    /// Logistic chaotic map `z ← 4z(1 − z)` over all entries (ACGWO).
    Logistic,
}

/// What an algorithm sees during one iteration.
pub struct Ctx<'a> {
    f: &'a dyn Objective,
    /// Box bounds.
    pub bounds: &'a Bounds,
    /// The run's random generator.
    pub rng: &'a mut Rng,
    /// Current iteration, 1-based.
    pub iter: u64,
    /// Fraction of the budget used at the start of this iteration, `(t − 1)/T` (t = `iter`).
    pub frac_start: f64,
    /// Fraction of the budget used at the end of this iteration, `t/T`.
    pub frac_end: f64,
    evals: u64,
    best_x: Vec<f64>,
    best_f: f64,
}

impl<'a> Ctx<'a> {
    /// Evaluates a candidate: counts it, maps `NaN` to `+∞` and keeps the best ever seen.
    #[inline]
    pub fn eval(&mut self, x: &[f64]) -> f64 {
        self.evals += 1;
        let c = self.f.cost(x);
        let c = if c.is_nan() { f64::INFINITY } else { c };
        if c < self.best_f {
            self.best_f = c;
            self.best_x.copy_from_slice(x);
        }
        c
    }
    /// Dimension of a candidate.
    pub fn dim(&self) -> usize {
        self.bounds.dim()
    }
    /// Evaluations so far.
    pub fn evals(&self) -> u64 {
        self.evals
    }
    /// Best cost ever evaluated.
    pub fn best_cost(&self) -> f64 {
        self.best_f
    }
}

/// One population-based algorithm: its state and its iteration.
pub trait Optimizer: Send {
    /// Registry name, e.g. `"hmsdbo"`.
    fn name(&self) -> &'static str;
    /// How the initial population is sampled.
    fn init_strategy(&self) -> Init {
        Init::Uniform
    }
    /// Takes the evaluated initial population. Size scratch buffers here.
    fn init(&mut self, ctx: &mut Ctx<'_>, pop: Population);
    /// One iteration: propose, evaluate through `ctx.eval`, select. No loop over iterations.
    fn step(&mut self, ctx: &mut Ctx<'_>);
    /// Costs of the current population (for the observer's mean).
    fn costs(&self) -> &[f64];
}
