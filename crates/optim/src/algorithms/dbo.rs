//! DBO and HMSDBO, with the ablations AGDBO, ALDBO and GLDBO, as one implementation with three flags.
//!
//! # Provenance
//! - DBO: Xue J., Shen B., "Dung beetle optimizer: a new meta-heuristic algorithm for global optimization",
//!   J. Supercomputing 79:7305–7336 (2023), doi:10.1007/s11227-022-04959-6; semantics of the authors'
//!   `DBO.m` (Lancephil/Dung-Beetle-Optimizer). Seed-paper numbering: Eqs. 21–30.
//! - HMSDBO: Fei H. et al., "Three-Dimensional Path Planning for UAVs Based on Hybrid Multi-Strategy Dung
//!   Beetle Optimization", Agriculture 2025, 15(11), 1156, doi:10.3390/agriculture15111156, §4.2–4.4:
//!   L = Latin hypercube initialisation (Eq. 31), G = golden sine replaces the dance (Eqs. 33–36,
//!   Tanyildizi & Demir 2017, doi:10.4316/AECE.2017.02010), A = hybrid adaptive weights (Eqs. 37–39).
//! - Specification: `../shared/design/algorithms.md` §2, §4 (section numbers below refer to it).
//!
//! | variant | init (L) | ξ ≥ ST branch (G) | brood / thief (A) |
//! |---|---|---|---|
//! | `hmsdbo` | LHS | golden sine Eq. 34 | Eq. 37 / Eq. 39 |
//! | `agdbo` | uniform | golden sine | Eq. 37 / Eq. 39 |
//! | `aldbo` | LHS | tangent dance Eq. 23 | Eq. 37 / Eq. 39 |
//! | `gldbo` | LHS | golden sine | Eq. 26 / Eq. 30 |
//! | `dbo` | uniform | tangent dance | Eq. 26 / Eq. 30 |
//!
//! # Parameters (see [`PARAMS`])
//! | name | default | range | meaning |
//! |---|---|---|---|
//! | k | 0.3 | [0, 1] | deflection coefficient (Eq. 21); Table 4 "k = 0.3" (reference code 0.1) |
//! | b | 1.0 | [0, 2] | Δx weight (Eq. 21); Table 4 "b = 1" (reference code 0.3) |
//! | s | 0.5 | [0, 2] | thief step S (Eq. 30/39) |
//! | lambda | 0.1 | [0, 1] | P(α = −1) (Eq. 35, φ) |
//! | st | 0.9 | [0, 1] | roll vs dance/golden-sine threshold ST |
//! | omega_max, omega_min | 0.96, 0.2 | [0, 2] | Eq. 38 |
//! | rank_weight | inverted | literal, inverted | A-1, see READING below |
//!
//! # Phase order of one iteration (§2.4, §4.4)
//! 1. X_w = worst trial; ξ ~ U(0,1) once per iteration. 2. Rollers: Eq. 21/33 if ξ < ST, else Eq. 23
//!    (dance) or Eq. 34 (golden sine); clamp [lb, ub]; evaluate. 3. X* = best trial; R = 1 − t/T;
//!    Lb*, Ub*, Lbb, Ubb (Eqs. 24, 25, 27, 28); ranks over pFit; ω(t). 4. Brood (Eq. 26/37) clamped to
//!    [Lb*, Ub*]; small beetles (Eq. 29); thieves (Eq. 30/39); each evaluated. 5. XX = pX; greedy memory;
//!    global best.
//!
//! Partition for N beetles: round(0.2N) rollers, round(0.2N) brood, round(7N/30) small, the rest thieves
//! (6/6/7/11 at N = 30, as hard-coded in DBO.m). Roles belong to the index; the population is never sorted.
//!
//! # Readings of the paper's ambiguities (register ids of §11.1)
//! - READING D-1: k, b default to the seed's Table 4 (0.3, 1.0) to reproduce the paper; the reference
//!   code's 0.1/0.3 is available via `k`/`b`.
//! - READING D-2: Eq. 25 and Eq. 28 are misprints: Ub* = min(X*(1+R), ub), Ubb = min(Xb(1+R), ub).
//! - READING D-3: a dance at 90° or 180° does not move (the paper's intent); `dance_bug_compat` reproduces
//!   DBO.m, whose guard is overwritten (tan 90° ≈ 1.6e16 sends coordinates to ub).
//! - READING D-4 / G-4: ξ is drawn once per iteration (DBO.m); `xi_per_beetle` draws it per roller.
//! - READING G-1: `X_i(t+1)` on the right of Eq. 33 is a typo for `X_i(t−1)` (= XX), as in Eq. 21.
//! - READING G-2: ST is the fixed threshold 0.9 (DBO.m's `r2 < 0.9`), so golden sine runs in ≈10 % of
//!   iterations.
//! - READING G-3: R1 ~ U(0, 2π) and R2 ~ U(0, π) are independent scalars per beetle;
//!   `golden_r_correlated` takes both from one r as GoldSA.m does. θ1, θ2 are Gold-SA's initial x1, x2,
//!   kept fixed (no golden-section narrowing), as in the improved-DBO literature.
//! - READING A-1 (measured; DEVIATION from the printed formula): the rank weight is
//!   w_i = 1 − (rank_i − 1)/(N − 1) with rank 1 = best (`rank_weight = "inverted"`, default), so the best
//!   beetle keeps its anchor (w = 1) and GLDBO (w ≡ 1) is the limit case; `"literal"` gives the printed
//!   (rank_i − 1)/(N − 1). Measured with `pipeline: "paper"`, 30 × 200, n = 3, seeds 1–20, median verified
//!   length of the feasible runs, literal → inverted: HMSDBO s1 161.9 → 161.2, s2 425.5 → 410.6,
//!   s3 682.4 → 675.2, s4 1421.8 → 1273.2 (feasible 15 → 19 of 20); ALDBO and AGDBO move the same way on
//!   every scenario. Literal HMSDBO is clearly worse than plain DBO (s2 409.8), the case in which the
//!   specification (§4.3, A-1) says to switch. Under the inverted weight the Table 4 (k 0.3, b 1) and
//!   reference (k 0.1, b 0.3) presets differ by less than 1 %, so D-1 keeps Table 4. Table and command
//!   in docs/algorithms.md.
//! - Measured, no effect beyond run-to-run spread (≤ 1 % of the median on s1–s4, docs/algorithms.md):
//!   G-2 (`st` 0.5), G-3 (`golden_r_correlated`), G-4 (`xi_per_beetle`), A-3 (`omega = "textual"`),
//!   LHS maximin; the recommended readings below stay the defaults.
//! - READING A-2: ranks use pFit at the start of the iteration, ties broken by index.
//! - READING A-3: Eq. 38 literal, ω = cos(πt/(2T)) + (ω_max + ω_min)/4 (`omega = "literal"`);
//!   `"textual"` gives (ω_max − ω_min)·cos(πt/(2T)) + ω_min.
//! - READING A-4: Eq. 39 grouped as S·r∘(|X − ωX*| + |X − X_b|), DBO's Eq. 30 structure.
//! - DEVIATION: `R = 1 − t/T` and the Eq. 38 schedule read the driver's budget fraction, so an
//!   evaluation-bounded run anneals over its evaluation budget.

use crate::params::{choice, flag, integer, number, ParamInfo, ParamSet};
use crate::{ops, Ctx, Init, Optimizer, Population};
use std::f64::consts::PI;

/// Parameters shared by every DBO variant (the variant fixes the three strategy flags).
pub const PARAMS: &[ParamInfo] = &[
    number(
        "k",
        0.3,
        0.0,
        1.0,
        "deflection coefficient k (Eq. 21); seed Table 4: 0.3, DBO.m: 0.1",
    ),
    number(
        "b",
        1.0,
        0.0,
        2.0,
        "weight b of Δx = |x − X_w| (Eq. 21); seed Table 4: 1, DBO.m: 0.3",
    ),
    number("s", 0.5, 0.0, 2.0, "thief step S (Eq. 30/39)"),
    number(
        "lambda",
        0.1,
        0.0,
        1.0,
        "probability that α = −1 (Eq. 35, φ)",
    ),
    number(
        "st",
        0.9,
        0.0,
        1.0,
        "threshold ST: roll when ξ < ST, else dance/golden sine",
    ),
    number("omega_max", 0.96, 0.0, 2.0, "ω_max of Eq. 38"),
    number("omega_min", 0.2, 0.0, 2.0, "ω_min of Eq. 38"),
    choice(
        "rank_weight",
        "inverted",
        &["literal", "inverted"],
        "A-1: w = 1 − (rank−1)/(N−1), rank 1 = best (inverted, default: measured better) or the printed (rank−1)/(N−1) (literal)",
    ),
    choice(
        "omega",
        "literal",
        &["literal", "textual"],
        "A-3: Eq. 38 as printed, or (ω_max−ω_min)cos(πt/2T)+ω_min",
    ),
    flag(
        "xi_per_beetle",
        false,
        "G-4: draw ξ per roller instead of once per iteration",
    ),
    flag(
        "golden_r_correlated",
        false,
        "G-3: R1 = 2πr, R2 = πr from one r (GoldSA.m)",
    ),
    flag(
        "dance_bug_compat",
        false,
        "D-3: reproduce DBO.m's ineffective 90°/180° guard",
    ),
    integer(
        "lhs_maximin_iters",
        1,
        1,
        20,
        "LHS designs tried, best by maximin distance (1 = Eq. 31 as printed, 5 ≈ MATLAB lhsdesign)",
    ),
];

/// Which of HMSDBO's three strategies are on.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Strategies {
    /// L: Latin hypercube initialisation.
    pub lhs: bool,
    /// G: golden sine instead of the tangent dance.
    pub golden_sine: bool,
    /// A: hybrid adaptive weights in the brood and thief updates.
    pub adaptive_weights: bool,
}

/// Golden ratio conjugate τ = (√5 − 1)/2 (Eq. 36).
const TAU: f64 = 0.618_033_988_749_894_9;

/// The DBO family.
pub struct Dbo {
    name: &'static str,
    strat: Strategies,
    k: f64,
    b: f64,
    s: f64,
    lambda: f64,
    st: f64,
    omega_max: f64,
    omega_min: f64,
    inverted_rank: bool,
    omega_textual: bool,
    xi_per_beetle: bool,
    golden_r_correlated: bool,
    dance_bug_compat: bool,
    lhs_maximin_iters: usize,
    // state (§2.1)
    n: usize,
    d: usize,
    groups: [usize; 4],
    x: Vec<f64>,
    fit: Vec<f64>,
    px: Vec<f64>,
    pfit: Vec<f64>,
    xx: Vec<f64>,
    xb: Vec<f64>,
    fmin: f64,
    // scratch
    order: Vec<usize>,
    weight: Vec<f64>,
    xw: Vec<f64>,
    xstar: Vec<f64>,
    lbs: Vec<f64>,
    ubs: Vec<f64>,
    lbb: Vec<f64>,
    ubb: Vec<f64>,
}

impl Dbo {
    /// A variant with validated parameters.
    pub fn new(name: &'static str, strat: Strategies, p: &ParamSet) -> Self {
        Self {
            name,
            strat,
            k: p.num("k"),
            b: p.num("b"),
            s: p.num("s"),
            lambda: p.num("lambda"),
            st: p.num("st"),
            omega_max: p.num("omega_max"),
            omega_min: p.num("omega_min"),
            inverted_rank: p.choice("rank_weight") == "inverted",
            omega_textual: p.choice("omega") == "textual",
            xi_per_beetle: p.flag("xi_per_beetle"),
            golden_r_correlated: p.flag("golden_r_correlated"),
            dance_bug_compat: p.flag("dance_bug_compat"),
            lhs_maximin_iters: p.num("lhs_maximin_iters") as usize,
            n: 0,
            d: 0,
            groups: [0; 4],
            x: vec![],
            fit: vec![],
            px: vec![],
            pfit: vec![],
            xx: vec![],
            xb: vec![],
            fmin: f64::INFINITY,
            order: vec![],
            weight: vec![],
            xw: vec![],
            xstar: vec![],
            lbs: vec![],
            ubs: vec![],
            lbb: vec![],
            ubb: vec![],
        }
    }

    /// Group sizes (rollers, brood, small, thieves) for `n` beetles (§2.2).
    pub fn partition(n: usize) -> [usize; 4] {
        let r = |v: f64| v.round() as usize;
        let roll = r(0.2 * n as f64).min(n);
        let brood = r(0.2 * n as f64).min(n - roll);
        let small = r(7.0 * n as f64 / 30.0).min(n - roll - brood);
        [roll, brood, small, n - roll - brood - small]
    }

    fn row(v: &[f64], i: usize, d: usize) -> &[f64] {
        &v[i * d..(i + 1) * d]
    }

    fn argbest(v: &[f64], better: impl Fn(f64, f64) -> bool) -> usize {
        let mut k = 0;
        for i in 1..v.len() {
            if better(v[i], v[k]) {
                k = i;
            }
        }
        k
    }

    /// Rank weights over pFit: `weight[i] = (rank_i − 1)/(N − 1)`, rank 1 = best.
    fn rank_weights(&mut self) {
        let pfit = &self.pfit;
        self.order.clear();
        self.order.extend(0..self.n);
        self.order
            .sort_unstable_by(|&a, &b| pfit[a].total_cmp(&pfit[b]).then(a.cmp(&b)));
        let denom = (self.n.max(2) - 1) as f64;
        for (rank0, &i) in self.order.iter().enumerate() {
            let w = rank0 as f64 / denom;
            self.weight[i] = if self.inverted_rank { 1.0 - w } else { w };
        }
    }

    fn evaluate(&mut self, ctx: &mut Ctx<'_>, i: usize) {
        let d = self.d;
        self.fit[i] = ctx.eval(&self.x[i * d..(i + 1) * d]);
    }
}

impl Optimizer for Dbo {
    fn name(&self) -> &'static str {
        self.name
    }

    fn init_strategy(&self) -> Init {
        if self.strat.lhs {
            Init::Lhs {
                maximin_iters: self.lhs_maximin_iters,
            }
        } else {
            Init::Uniform
        }
    }

    fn init(&mut self, _ctx: &mut Ctx<'_>, pop: Population) {
        self.n = pop.len();
        self.d = pop.dim;
        self.groups = Self::partition(self.n);
        self.px = pop.x.clone();
        self.xx = pop.x.clone();
        self.pfit = pop.f.clone();
        self.x = pop.x;
        self.fit = pop.f;
        let best = Self::argbest(&self.pfit, |a, b| a < b);
        self.xb = Self::row(&self.px, best, self.d).to_vec();
        self.fmin = self.pfit[best];
        self.order = Vec::with_capacity(self.n);
        self.weight = vec![1.0; self.n];
        for v in [
            &mut self.xw,
            &mut self.xstar,
            &mut self.lbs,
            &mut self.ubs,
            &mut self.lbb,
            &mut self.ubb,
        ] {
            *v = vec![0.0; self.d];
        }
    }

    fn step(&mut self, ctx: &mut Ctx<'_>) {
        let d = self.d;
        let [n_roll, n_brood, n_small, _] = self.groups;
        let bounds = ctx.bounds;
        let (lo, hi) = (&bounds.lo, &bounds.hi);
        // 1. worst trial (uses the trial array, §2.4 step 1) and ξ.
        let w = Self::argbest(&self.fit, |a, b| a > b);
        self.xw.copy_from_slice(Self::row(&self.x, w, d));
        let xi_iter = ops::uniform(ctx.rng);
        if self.strat.adaptive_weights {
            self.rank_weights(); // pFit at the start of the iteration
        }
        // 2. rollers
        let (theta1, theta2) = (-PI + 2.0 * PI * (1.0 - TAU), -PI + 2.0 * PI * TAU); // Eq. 36
        for i in 0..n_roll {
            let xi = if self.xi_per_beetle {
                ops::uniform(ctx.rng)
            } else {
                xi_iter
            };
            let r = i * d..(i + 1) * d;
            if xi < self.st {
                // Eq. 21 / 33 (G-1: X_i(t−1) = XX), α by Eq. 35
                let alpha = if ops::uniform(ctx.rng) > self.lambda {
                    1.0
                } else {
                    -1.0
                };
                for j in r {
                    self.x[j] = self.px[j]
                        + alpha * self.k * self.xx[j]
                        + self.b * (self.px[j] - self.xw[j - i * d]).abs();
                }
            } else if self.strat.golden_sine {
                // Eq. 34
                let (r1, r2) = if self.golden_r_correlated {
                    let u = ops::uniform(ctx.rng);
                    (2.0 * PI * u, PI * u)
                } else {
                    (2.0 * PI * ops::uniform(ctx.rng), PI * ops::uniform(ctx.rng))
                };
                let (s1, a1) = (r1.sin(), r1.sin().abs());
                for j in r {
                    let xbj = self.xb[j - i * d];
                    self.x[j] =
                        self.px[j] * a1 - r2 * s1 * (theta1 * xbj - theta2 * self.px[j]).abs();
                }
            } else {
                // Eq. 23, tangent dance; D-3
                let deg = ops::int(ctx.rng, 1, 180);
                if (deg == 90 || deg == 180) && !self.dance_bug_compat {
                    self.x[r.clone()].copy_from_slice(&self.px[r]);
                } else {
                    let t = (deg as f64 * PI / 180.0).tan();
                    for j in r {
                        self.x[j] = self.px[j] + t * (self.px[j] - self.xx[j]).abs();
                    }
                }
            }
            ops::clamp(&mut self.x[i * d..(i + 1) * d], lo, hi);
            self.evaluate(ctx, i);
        }
        // 3. X*, R and the regions (Eqs. 24, 25, 27, 28 with D-2)
        let best_trial = Self::argbest(&self.fit, |a, b| a < b);
        self.xstar
            .copy_from_slice(Self::row(&self.x, best_trial, d));
        let rr = 1.0 - ctx.frac_end;
        for j in 0..d {
            self.lbs[j] = (self.xstar[j] * (1.0 - rr)).max(lo[j]).min(hi[j]);
            self.ubs[j] = (self.xstar[j] * (1.0 + rr)).max(lo[j]).min(hi[j]);
            self.lbb[j] = (self.xb[j] * (1.0 - rr)).max(lo[j]).min(hi[j]);
            self.ubb[j] = (self.xb[j] * (1.0 + rr)).max(lo[j]).min(hi[j]);
        }
        let phase = (PI * ctx.frac_end / 2.0).cos();
        let omega = if !self.strat.adaptive_weights {
            1.0
        } else if self.omega_textual {
            (self.omega_max - self.omega_min) * phase + self.omega_min
        } else {
            phase + (self.omega_max + self.omega_min) / 4.0 // Eq. 38 as printed
        };
        // 4a. brood balls, Eq. 26 / 37, clamped to the spawning region
        for i in n_roll..n_roll + n_brood {
            let wi = if self.strat.adaptive_weights {
                self.weight[i]
            } else {
                1.0
            };
            for j in 0..d {
                let (b1, b2) = (ops::uniform(ctx.rng), ops::uniform(ctx.rng));
                let p = self.px[i * d + j];
                self.x[i * d + j] =
                    wi * self.xstar[j] + b1 * (p - self.lbs[j]) + b2 * (p - self.ubs[j]);
            }
            ops::clamp(&mut self.x[i * d..(i + 1) * d], &self.lbs, &self.ubs);
            self.evaluate(ctx, i);
        }
        // 4b. small beetles, Eq. 29 (C1 scalar normal, C2 vector uniform)
        for i in n_roll + n_brood..n_roll + n_brood + n_small {
            let c1 = ops::normal(ctx.rng);
            for j in 0..d {
                let c2 = ops::uniform(ctx.rng);
                let p = self.px[i * d + j];
                self.x[i * d + j] = p + c1 * (p - self.lbb[j]) + c2 * (p - self.ubb[j]);
            }
            ops::clamp(&mut self.x[i * d..(i + 1) * d], lo, hi);
            self.evaluate(ctx, i);
        }
        // 4c. thieves, Eq. 30 / 39 (A-4 grouping)
        for i in n_roll + n_brood + n_small..self.n {
            let wi = if self.strat.adaptive_weights {
                self.weight[i]
            } else {
                1.0
            };
            for j in 0..d {
                let g = ops::normal(ctx.rng);
                let p = self.px[i * d + j];
                self.x[i * d + j] = wi * self.xb[j]
                    + self.s * g * ((p - omega * self.xstar[j]).abs() + (p - self.xb[j]).abs());
            }
            ops::clamp(&mut self.x[i * d..(i + 1) * d], lo, hi);
            self.evaluate(ctx, i);
        }
        // 5. XX = pX before the greedy step; memory; global best
        self.xx.copy_from_slice(&self.px);
        for i in 0..self.n {
            if self.fit[i] < self.pfit[i] {
                self.pfit[i] = self.fit[i];
                self.px[i * d..(i + 1) * d].copy_from_slice(&self.x[i * d..(i + 1) * d]);
            }
            if self.pfit[i] < self.fmin {
                self.fmin = self.pfit[i];
                self.xb.copy_from_slice(&self.px[i * d..(i + 1) * d]);
            }
        }
    }

    fn costs(&self) -> &[f64] {
        &self.pfit
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn partition_matches_the_reference_code_at_thirty_and_covers_small_populations() {
        assert_eq!(Dbo::partition(30), [6, 6, 7, 11]);
        for n in 1..60 {
            assert_eq!(Dbo::partition(n).iter().sum::<usize>(), n, "n = {n}");
        }
    }

    #[test]
    fn golden_sine_constants_are_gold_sa_initial_points() {
        let (t1, t2) = (-PI + 2.0 * PI * (1.0 - TAU), -PI + 2.0 * PI * TAU);
        assert!((t1 + 0.741_629).abs() < 1e-6 && (t2 - 0.741_629).abs() < 1e-6);
    }
}
