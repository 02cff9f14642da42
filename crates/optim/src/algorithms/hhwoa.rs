//! HHWOA (reconstructed): a selection hyper-heuristic over WOA and DE low-level heuristics.
//!
//! # Provenance
//! The seed paper's ref. [22] could not be identified and no public HHWOA exists. The seed gives only
//! Table 4: "b = 1, F = 0.5, CR = 0.9" (WOA's spiral constant, DE's scale factor and crossover rate).
//! **This is a reconstruction** (`../shared/design/algorithms.md` §9, READING HH-1), labelled
//! "HHWOA (reconstructed)". WOA: Mirjalili & Lewis 2016, doi:10.1016/j.advengsoft.2016.01.008; DE: Storn &
//! Price 1997, doi:10.1023/A:1008202821328.
//!
//! | name | default | range | meaning |
//! |---|---|---|---|
//! | b | 1.0 | [0, 5] | spiral constant (H3) |
//! | f | 0.5 | [0, 2] | DE scale factor F (H4, H5) |
//! | cr | 0.9 | [0, 1] | DE crossover rate CR (H4, H5) |
//!
//! # Phase order (per whale, in index order, accepted immediately)
//! a = 2 − 2t/T; scalar r1, r2 → A, C; pick heuristic h by roulette with p_h ∝ (s_h + 1)/(n_h + 2)
//! (Laplace-smoothed success rates over the run); build a trial:
//! H1 encircle X*; H2 search around a random other whale; H3 spiral around X* (l ~ U(−1, 1));
//! H4 DE/rand/1/bin; H5 DE/best/1/bin. Clamp, evaluate, greedy acceptance; credit h on success.

use crate::params::{number, ParamInfo, ParamSet};
use crate::{ops, Ctx, Optimizer, Population};
use std::f64::consts::PI;

/// HHWOA's parameters.
pub const PARAMS: &[ParamInfo] = &[
    number("b", 1.0, 0.0, 5.0, "spiral constant b (seed Table 4)"),
    number("f", 0.5, 0.0, 2.0, "DE scale factor F (seed Table 4)"),
    number("cr", 0.9, 0.0, 1.0, "DE crossover rate CR (seed Table 4)"),
];

const HEURISTICS: usize = 5;

/// HHWOA state.
pub struct Hhwoa {
    b: f64,
    f_scale: f64,
    cr: f64,
    d: usize,
    x: Vec<f64>,
    f: Vec<f64>,
    best: Vec<f64>,
    best_f: f64,
    trial: Vec<f64>,
    success: [f64; HEURISTICS],
    tries: [f64; HEURISTICS],
}

impl Hhwoa {
    /// HHWOA with validated parameters.
    pub fn new(p: &ParamSet) -> Self {
        Self {
            b: p.num("b"),
            f_scale: p.num("f"),
            cr: p.num("cr"),
            d: 0,
            x: vec![],
            f: vec![],
            best: vec![],
            best_f: f64::INFINITY,
            trial: vec![],
            success: [0.0; HEURISTICS],
            tries: [0.0; HEURISTICS],
        }
    }

    fn pick(&self, u: f64) -> usize {
        let w: [f64; HEURISTICS] =
            std::array::from_fn(|h| (self.success[h] + 1.0) / (self.tries[h] + 2.0));
        let total: f64 = w.iter().sum();
        let mut acc = 0.0;
        for (h, wh) in w.iter().enumerate() {
            acc += wh / total;
            if u < acc {
                return h;
            }
        }
        HEURISTICS - 1
    }

    /// A uniformly random index in `0..n` different from every index in `not`.
    fn other(ctx: &mut Ctx<'_>, n: usize, not: &[usize]) -> usize {
        loop {
            let r = ops::int(ctx.rng, 0, n - 1);
            if !not.contains(&r) {
                return r;
            }
        }
    }
}

impl Optimizer for Hhwoa {
    fn name(&self) -> &'static str {
        "hhwoa"
    }
    fn init(&mut self, _ctx: &mut Ctx<'_>, pop: Population) {
        self.d = pop.dim;
        let k = (0..pop.len())
            .min_by(|&a, &b| pop.f[a].total_cmp(&pop.f[b]))
            .unwrap_or(0);
        self.best = pop.row(k).to_vec();
        self.best_f = pop.f[k];
        self.trial = vec![0.0; pop.dim];
        self.x = pop.x;
        self.f = pop.f;
    }
    fn step(&mut self, ctx: &mut Ctx<'_>) {
        let (n, d) = (self.f.len(), self.d);
        let a = 2.0 - 2.0 * ctx.frac_start;
        for i in 0..n {
            let (r1, r2) = (ops::uniform(ctx.rng), ops::uniform(ctx.rng));
            let big_a = 2.0 * a * r1 - a;
            let c = 2.0 * r2;
            // DE and search heuristics need partners; with too few whales fall back to H1/H3.
            let mut h = self.pick(ops::uniform(ctx.rng));
            if (h == 1 && n < 2) || (h == 3 && n < 4) || (h == 4 && n < 3) {
                h = if h == 4 || h == 3 { 2 } else { 0 };
            }
            let xi = i * d;
            match h {
                0 => {
                    for j in 0..d {
                        self.trial[j] =
                            self.best[j] - big_a * (c * self.best[j] - self.x[xi + j]).abs();
                    }
                }
                1 => {
                    let r = Self::other(ctx, n, &[i]);
                    for j in 0..d {
                        let xr = self.x[r * d + j];
                        self.trial[j] = xr - big_a * (c * xr - self.x[xi + j]).abs();
                    }
                }
                2 => {
                    let l = 2.0 * ops::uniform(ctx.rng) - 1.0;
                    let s = (self.b * l).exp() * (2.0 * PI * l).cos();
                    for j in 0..d {
                        self.trial[j] = (self.best[j] - self.x[xi + j]).abs() * s + self.best[j];
                    }
                }
                _ => {
                    let r1 = Self::other(ctx, n, &[i]);
                    let r2 = Self::other(ctx, n, &[i, r1]);
                    let jr = ops::int(ctx.rng, 0, d - 1);
                    let r3 = if h == 3 {
                        Self::other(ctx, n, &[i, r1, r2])
                    } else {
                        usize::MAX
                    };
                    for j in 0..d {
                        let base = if h == 3 {
                            self.x[r1 * d + j]
                        } else {
                            self.best[j]
                        };
                        let (p, q) = if h == 3 { (r2, r3) } else { (r1, r2) };
                        let m = base + self.f_scale * (self.x[p * d + j] - self.x[q * d + j]);
                        self.trial[j] = if ops::uniform(ctx.rng) < self.cr || j == jr {
                            m
                        } else {
                            self.x[xi + j]
                        };
                    }
                }
            }
            let bounds = ctx.bounds;
            ops::clamp(&mut self.trial, &bounds.lo, &bounds.hi);
            let ft = ctx.eval(&self.trial);
            self.tries[h] += 1.0;
            if ft < self.f[i] {
                self.success[h] += 1.0;
                self.f[i] = ft;
                self.x[xi..xi + d].copy_from_slice(&self.trial);
                if ft < self.best_f {
                    self.best_f = ft;
                    self.best.copy_from_slice(&self.trial);
                }
            }
        }
    }
    fn costs(&self) -> &[f64] {
        &self.f
    }
}
