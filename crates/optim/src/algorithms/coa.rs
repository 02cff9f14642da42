//! COA: Crayfish Optimization Algorithm.
//!
//! # Provenance
//! Jia H., Rao H., Wen C., Mirjalili S., "Crayfish optimization algorithm", Artificial Intelligence Review
//! 56 (Suppl. 2):1919–1979 (2023), doi:10.1007/s10462-023-10567-4; semantics of the official `COA.m`
//! (`../shared/design/algorithms.md` §7). Seed-paper Table 4: c1 = 0.2, c2 = 3.
//!
//! | name | default | range | meaning |
//! |---|---|---|---|
//! | c1 | 0.2 | [0, 2] | food-intake scale C1 (Eq. 4) |
//! | c3 | 3.0 | [0.1, 10] | food-size constant C3 (Eq. 11–12) |
//! | mu, sigma | 25, 3 | | intake curve of Eq. 4 |
//!
//! # Phase order
//! C2 = 2 − t/T; temp = 15U + 20 once per iteration (Eq. 3); X_shade = (X_G + X_L)/2 (Eq. 5);
//! X_food = X_G. Per crayfish: temp > 30 → summer resort (Eq. 6, U < 0.5) or competition (Eq. 8–9);
//! else foraging: Q = C3·U·F_i/f(X_food); Q > (C3 + 1)/2 shrinks X_food (Eq. 12; the shrink persists for
//! later crayfish of the same iteration) and forages by Eq. 13, else Eq. 14. Then clamp all, evaluate all,
//! X_L = best trial, greedy acceptance, global best.
//! - READING C-1: the seed's "c2 = 3" is C3; C2 = 2 − t/T is the schedule.
//! - DEVIATION: f(X_food) is cached and re-evaluated (and counted) only after X_food shrinks; COA.m
//!   re-evaluates it every time and also evaluates Xn(1) twice.
//! - DEVIATION: if f(X_food) = 0 the ratio F_i/f(X_food) is taken as 1 (COA.m divides by zero).

use crate::params::{number, ParamInfo, ParamSet};
use crate::{ops, Ctx, Optimizer, Population};
use std::f64::consts::PI;

/// COA's parameters.
pub const PARAMS: &[ParamInfo] = &[
    number(
        "c1",
        0.2,
        0.0,
        2.0,
        "food-intake scale C1 (Eq. 4; seed Table 4 c1 = 0.2)",
    ),
    number(
        "c3",
        3.0,
        0.1,
        10.0,
        "food-size constant C3 (seed Table 4 c2 = 3)",
    ),
    number("mu", 25.0, 0.0, 50.0, "optimal temperature μ (Eq. 4)"),
    number("sigma", 3.0, 0.1, 20.0, "temperature spread σ (Eq. 4)"),
];

/// COA state.
pub struct Coa {
    c1: f64,
    c3: f64,
    mu: f64,
    sigma: f64,
    d: usize,
    x: Vec<f64>,
    f: Vec<f64>,
    xn: Vec<f64>,
    fnew: Vec<f64>,
    xg: Vec<f64>,
    fg: f64,
    xl: Vec<f64>,
    shade: Vec<f64>,
    food: Vec<f64>,
}

impl Coa {
    /// COA with validated parameters.
    pub fn new(p: &ParamSet) -> Self {
        Self {
            c1: p.num("c1"),
            c3: p.num("c3"),
            mu: p.num("mu"),
            sigma: p.num("sigma"),
            d: 0,
            x: vec![],
            f: vec![],
            xn: vec![],
            fnew: vec![],
            xg: vec![],
            fg: f64::INFINITY,
            xl: vec![],
            shade: vec![],
            food: vec![],
        }
    }
}

impl Optimizer for Coa {
    fn name(&self) -> &'static str {
        "coa"
    }
    fn init(&mut self, _ctx: &mut Ctx<'_>, pop: Population) {
        self.d = pop.dim;
        let k = (0..pop.len())
            .min_by(|&a, &b| pop.f[a].total_cmp(&pop.f[b]))
            .unwrap_or(0);
        self.xg = pop.row(k).to_vec();
        self.fg = pop.f[k];
        self.xl = self.xg.clone();
        self.shade = vec![0.0; pop.dim];
        self.food = vec![0.0; pop.dim];
        self.xn = pop.x.clone();
        self.fnew = pop.f.clone();
        self.x = pop.x;
        self.f = pop.f;
    }
    fn step(&mut self, ctx: &mut Ctx<'_>) {
        let (n, d) = (self.f.len(), self.d);
        let c2 = 2.0 - ctx.frac_end;
        let temp = 15.0 * ops::uniform(ctx.rng) + 20.0; // Eq. 3
        for j in 0..d {
            self.shade[j] = (self.xg[j] + self.xl[j]) / 2.0; // Eq. 5
        }
        self.food.copy_from_slice(&self.xg);
        let mut f_food = self.fg;
        let p = self.c1
            * (1.0 / ((2.0 * PI).sqrt() * self.sigma))
            * (-(temp - self.mu).powi(2) / (2.0 * self.sigma * self.sigma)).exp(); // Eq. 4
        for i in 0..n {
            let r = i * d..(i + 1) * d;
            if temp > 30.0 {
                if ops::uniform(ctx.rng) < 0.5 {
                    for j in r {
                        self.xn[j] = self.x[j]
                            + c2 * ops::uniform(ctx.rng) * (self.shade[j - i * d] - self.x[j]);
                        // Eq. 6
                    }
                } else {
                    for j in r {
                        let z = (ops::uniform(ctx.rng) * (n - 1) as f64).round() as usize;
                        self.xn[j] = self.x[j] - self.x[z * d + j - i * d] + self.shade[j - i * d];
                        // Eq. 8–9
                    }
                }
            } else {
                let ratio = if f_food != 0.0 {
                    self.f[i] / f_food
                } else {
                    1.0
                };
                let q = self.c3 * ops::uniform(ctx.rng) * ratio; // Eq. 11
                if q > (self.c3 + 1.0) / 2.0 {
                    let shrink = (-1.0 / q).exp(); // Eq. 12
                    for v in &mut self.food {
                        *v *= shrink;
                    }
                    f_food = ctx.eval(&self.food);
                    for j in r {
                        let (u1, u2) = (ops::uniform(ctx.rng), ops::uniform(ctx.rng));
                        self.xn[j] = self.x[j]
                            + self.food[j - i * d]
                                * p
                                * ((2.0 * PI * u1).cos() - (2.0 * PI * u2).sin());
                        // Eq. 13
                    }
                } else {
                    for j in r {
                        let u = ops::uniform(ctx.rng);
                        self.xn[j] = (self.x[j] - self.food[j - i * d]) * p + p * u * self.x[j];
                        // Eq. 14
                    }
                }
            }
        }
        let bounds = ctx.bounds;
        let mut best_trial = 0;
        for i in 0..n {
            let row = &mut self.xn[i * d..(i + 1) * d];
            ops::clamp(row, &bounds.lo, &bounds.hi);
            self.fnew[i] = ctx.eval(row);
            if self.fnew[i] < self.fnew[best_trial] {
                best_trial = i;
            }
        }
        self.xl
            .copy_from_slice(&self.xn[best_trial * d..(best_trial + 1) * d]);
        for i in 0..n {
            if self.fnew[i] < self.f[i] {
                self.f[i] = self.fnew[i];
                self.x[i * d..(i + 1) * d].copy_from_slice(&self.xn[i * d..(i + 1) * d]);
                if self.f[i] < self.fg {
                    self.fg = self.f[i];
                    self.xg.copy_from_slice(&self.x[i * d..(i + 1) * d]);
                }
            }
        }
    }
    fn costs(&self) -> &[f64] {
        &self.f
    }
}
