//! ACGWO (reconstructed): Grey Wolf Optimizer with chaotic initialisation and a linear `a`.
//!
//! # Provenance
//! - Base: Mirjalili S., Mirjalili S. M., Lewis A., "Grey Wolf Optimizer", Advances in Engineering Software
//!   69:46–61 (2014), doi:10.1016/j.advengsoft.2013.12.007; semantics of the authors' `GWO.m`
//!   (`../shared/design/algorithms.md` §6).
//! - ACGWO is the seed paper's ref. [20], which could not be identified. The seed gives only Table 4: "the
//!   update coefficient b decreases linearly from 2 to 0". **This is a reconstruction** (§8 "minimal
//!   ACGWO"): GWO + logistic-map chaotic initialisation + linear `a`. Results are labelled
//!   "ACGWO (reconstructed)".
//!
//! | name | default | range | meaning |
//! |---|---|---|---|
//! | chaotic_init | true | bool | logistic map z ← 4z(1−z) initial population (false = uniform = plain GWO) |
//! | a_schedule | linear | linear, exp | `a = 2 − 2t/T` (Table 4), or Valdecy's `2 − 2(e^{t/T} − 1)/(e − 1)` |
//!
//! # Phase order
//! Leaders α, β, δ updated by GWO.m's three independent, non-cascading ifs (the old α is not demoted).
//! Per wolf and coordinate, for each leader fresh r1, r2: A = 2a·r1 − a, C = 2·r2, D = |C·L − x|,
//! X_L = L − A·D; x = (X_α + X_β + X_δ)/3. No greedy step. Clamp, evaluate, update leaders.
//! - READING AC-1: minimal ACGWO as above (the recommended default of §8).

use crate::params::{choice, flag, ParamInfo, ParamSet};
use crate::{ops, Ctx, Init, Optimizer, Population};

/// ACGWO's parameters.
pub const PARAMS: &[ParamInfo] = &[
    flag(
        "chaotic_init",
        true,
        "logistic-map initial population (false: uniform, i.e. plain GWO)",
    ),
    choice(
        "a_schedule",
        "linear",
        &["linear", "exp"],
        "decay of a from 2 to 0: linear (seed Table 4) or exponential (Valdecy ACGWO)",
    ),
];

/// ACGWO state.
pub struct Acgwo {
    chaotic: bool,
    exp_schedule: bool,
    d: usize,
    x: Vec<f64>,
    f: Vec<f64>,
    leaders: [Vec<f64>; 3],
    scores: [f64; 3],
}

impl Acgwo {
    /// ACGWO with validated parameters.
    pub fn new(p: &ParamSet) -> Self {
        Self {
            chaotic: p.flag("chaotic_init"),
            exp_schedule: p.choice("a_schedule") == "exp",
            d: 0,
            x: vec![],
            f: vec![],
            leaders: [vec![], vec![], vec![]],
            scores: [f64::INFINITY; 3],
        }
    }

    /// GWO.m's three independent ifs.
    fn update_leaders(&mut self, i: usize) {
        let d = self.d;
        let (f, row) = (self.f[i], &self.x[i * d..(i + 1) * d]);
        if f < self.scores[0] {
            self.scores[0] = f;
            self.leaders[0].copy_from_slice(row);
        }
        if f > self.scores[0] && f < self.scores[1] {
            self.scores[1] = f;
            self.leaders[1].copy_from_slice(row);
        }
        if f > self.scores[0] && f > self.scores[1] && f < self.scores[2] {
            self.scores[2] = f;
            self.leaders[2].copy_from_slice(row);
        }
    }
}

impl Optimizer for Acgwo {
    fn name(&self) -> &'static str {
        "acgwo"
    }
    fn init_strategy(&self) -> Init {
        if self.chaotic {
            Init::Logistic
        } else {
            Init::Uniform
        }
    }
    fn init(&mut self, _ctx: &mut Ctx<'_>, pop: Population) {
        self.d = pop.dim;
        self.leaders = [vec![0.0; pop.dim], vec![0.0; pop.dim], vec![0.0; pop.dim]];
        self.scores = [f64::INFINITY; 3];
        self.x = pop.x;
        self.f = pop.f;
        for i in 0..self.f.len() {
            self.update_leaders(i);
        }
    }
    fn step(&mut self, ctx: &mut Ctx<'_>) {
        let (n, d) = (self.f.len(), self.d);
        let t = ctx.frac_start;
        let a = if self.exp_schedule {
            2.0 - 2.0 * (t.exp() - 1.0) / (std::f64::consts::E - 1.0)
        } else {
            2.0 - 2.0 * t
        };
        for i in 0..n {
            for j in 0..d {
                let xij = self.x[i * d + j];
                let mut sum = 0.0;
                for l in &self.leaders {
                    let (r1, r2) = (ops::uniform(ctx.rng), ops::uniform(ctx.rng));
                    let big_a = 2.0 * a * r1 - a;
                    let c = 2.0 * r2;
                    sum += l[j] - big_a * (c * l[j] - xij).abs();
                }
                self.x[i * d + j] = sum / 3.0;
            }
        }
        let bounds = ctx.bounds;
        for i in 0..n {
            let row = &mut self.x[i * d..(i + 1) * d];
            ops::clamp(row, &bounds.lo, &bounds.hi);
            self.f[i] = ctx.eval(row);
            self.update_leaders(i);
        }
    }
    fn costs(&self) -> &[f64] {
        &self.f
    }
}
