//! WOA: Whale Optimization Algorithm.
//!
//! # Provenance
//! Mirjalili S., Lewis A., "The Whale Optimization Algorithm", Advances in Engineering Software 95:51–67
//! (2016), doi:10.1016/j.advengsoft.2016.01.008; semantics of the authors' `WOA.m` (File Exchange 55667),
//! as specified in `../shared/design/algorithms.md` §5. Seed-paper Table 4: b = 1.
//!
//! | name | default | range | meaning |
//! |---|---|---|---|
//! | b | 1.0 | [0, 5] | logarithmic-spiral constant (paper Eq. 2.5) |
//!
//! # Phase order
//! a = 2 − 2t/T (t from 0), a2 = −1 − t/T; per whale scalar r1, r2 → A = 2a·r1 − a, C = 2·r2;
//! l = (a2 − 1)·U + 1; p = U. Per coordinate: p < 0.5 and |A| ≥ 1 → search around a random whale
//! (Eq. 2.8, drawn per coordinate); p < 0.5 and |A| < 1 → encircle X* (Eq. 2.2); p ≥ 0.5 → spiral
//! (Eq. 2.5). Positions are overwritten in place (no memory, no greedy step), clamped, evaluated; the
//! leader is updated.
//! - READING W-1: l ∈ [a2, 1] as in WOA.m (the paper says [−1, 1]).
//! - DEVIATION: WOA.m evaluates at the top of its loop, so its last positions are never evaluated; here
//!   every update is evaluated (N evaluations per iteration either way).

use crate::params::{number, ParamInfo, ParamSet};
use crate::{ops, Ctx, Optimizer, Population};
use std::f64::consts::PI;

/// WOA's parameters.
pub const PARAMS: &[ParamInfo] = &[number(
    "b",
    1.0,
    0.0,
    5.0,
    "spiral constant b (seed Table 4: 1)",
)];

/// WOA state.
pub struct Woa {
    b: f64,
    d: usize,
    x: Vec<f64>,
    f: Vec<f64>,
    leader: Vec<f64>,
    leader_f: f64,
}

impl Woa {
    /// WOA with validated parameters.
    pub fn new(p: &ParamSet) -> Self {
        Self {
            b: p.num("b"),
            d: 0,
            x: vec![],
            f: vec![],
            leader: vec![],
            leader_f: f64::INFINITY,
        }
    }
}

impl Optimizer for Woa {
    fn name(&self) -> &'static str {
        "woa"
    }
    fn init(&mut self, _ctx: &mut Ctx<'_>, pop: Population) {
        self.d = pop.dim;
        let k = (0..pop.len())
            .min_by(|&a, &b| pop.f[a].total_cmp(&pop.f[b]))
            .unwrap_or(0);
        self.leader = pop.row(k).to_vec();
        self.leader_f = pop.f[k];
        self.x = pop.x;
        self.f = pop.f;
    }
    fn step(&mut self, ctx: &mut Ctx<'_>) {
        let (n, d) = (self.f.len(), self.d);
        let a = 2.0 - 2.0 * ctx.frac_start;
        let a2 = -1.0 - ctx.frac_start;
        for i in 0..n {
            let (r1, r2) = (ops::uniform(ctx.rng), ops::uniform(ctx.rng));
            let big_a = 2.0 * a * r1 - a;
            let c = 2.0 * r2;
            let l = (a2 - 1.0) * ops::uniform(ctx.rng) + 1.0;
            let p = ops::uniform(ctx.rng);
            for j in 0..d {
                let xij = self.x[i * d + j];
                self.x[i * d + j] = if p < 0.5 {
                    if big_a.abs() >= 1.0 {
                        let r = ops::int(ctx.rng, 0, n - 1);
                        let xr = self.x[r * d + j];
                        xr - big_a * (c * xr - xij).abs()
                    } else {
                        let xs = self.leader[j];
                        xs - big_a * (c * xs - xij).abs()
                    }
                } else {
                    let xs = self.leader[j];
                    (xs - xij).abs() * (self.b * l).exp() * (2.0 * PI * l).cos() + xs
                };
            }
        }
        let bounds = ctx.bounds;
        for i in 0..n {
            let row = &mut self.x[i * d..(i + 1) * d];
            ops::clamp(row, &bounds.lo, &bounds.hi);
            self.f[i] = ctx.eval(row);
            if self.f[i] < self.leader_f {
                self.leader_f = self.f[i];
                self.leader.copy_from_slice(&self.x[i * d..(i + 1) * d]);
            }
        }
    }
    fn costs(&self) -> &[f64] {
        &self.f
    }
}
