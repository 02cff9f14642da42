//! A seeded family of planning scenarios that nobody tuned on: random peak fields in the ranges of
//! the paper's Table 3 and fractal, DEM-like heightmaps (diamond-square), with random start/goal
//! pairs and clearances. `uavplan bench --suite robust` plans over them ([`crate::bench`]).
//!
//! Scenario `k` is a pure function of `k` (its own ChaCha8 stream). Its role is fixed by the seed,
//! not by anything measured: below 100 even `k` form the tuning half and odd `k` the held-out
//! half; 100–139 are the unseen set; from 140 on, the wide tuning set ([`Half`]).

use super::checks::Errors;
use super::{Limits, PlanSpec, PlannerDto, Rejection};
use rand::{Rng as _, SeedableRng};
use uavplan_core::mission::Mission;
use uavplan_core::terrain::{Extent, Grid, Peak, Peaks, Terrain, TerrainModel};

/// Which half of the family a scenario belongs to.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Half {
    /// Even seeds: the levers of the pipeline may be tuned on these.
    Tuning,
    /// Odd seeds below [`UNSEEN_FROM`]: only ever evaluated.
    HeldOut,
    /// Seeds [`UNSEEN_FROM`]..[`WIDE_FROM`]: generated after every lever of session 7 was chosen,
    /// and never looked at before they were evaluated (the held-out half's worst scenario had been).
    Unseen,
    /// Seeds from [`WIDE_FROM`] on: a second, larger tuning set (session 8), so that levers are
    /// chosen on more than 50 scenarios and the unseen set stays unseen.
    Wide,
}

/// The first seed of [`Half::Unseen`].
pub const UNSEEN_FROM: u64 = 100;
/// The first seed of [`Half::Wide`].
pub const WIDE_FROM: u64 = 140;

impl Half {
    /// The half of scenario `seed`.
    pub fn of(seed: u64) -> Self {
        if seed >= WIDE_FROM {
            Half::Wide
        } else if seed >= UNSEEN_FROM {
            Half::Unseen
        } else if seed % 2 == 0 {
            Half::Tuning
        } else {
            Half::HeldOut
        }
    }
    /// `tuning`, `held-out`, `unseen` or `tuning-wide`.
    pub fn name(self) -> &'static str {
        match self {
            Half::Tuning => "tuning",
            Half::HeldOut => "held-out",
            Half::Unseen => "unseen",
            Half::Wide => "tuning-wide",
        }
    }
}

/// One generated scenario.
#[derive(Clone, Debug)]
pub struct Generated {
    /// Its seed (the family index).
    pub seed: u64,
    /// `peaks` or `fractal`.
    pub kind: &'static str,
    /// One line describing it (sizes, counts, clearance).
    pub summary: String,
    /// The terrain.
    pub terrain: TerrainModel,
    /// The validated mission.
    pub mission: Mission,
}

impl Generated {
    /// Scenario name, `robust-NNN`.
    pub fn name(&self) -> String {
        format!("robust-{:03}", self.seed)
    }
    /// Its half of the family.
    pub fn half(&self) -> Half {
        Half::of(self.seed)
    }
    /// A fingerprint of the terrain (on a fixed probe lattice) and the mission, so that a stored
    /// reference can tell when the generator no longer makes the scenario it was computed for.
    pub fn fingerprint(&self) -> String {
        let e = self.terrain.extent();
        let mut h: u64 = 0xcbf2_9ce4_8422_2325;
        let mut mix = |v: f64| {
            for b in v.to_bits().to_le_bytes() {
                h = (h ^ b as u64).wrapping_mul(0x0100_0000_01b3);
            }
        };
        for v in [e.x, e.y, e.z, self.mission.min_clearance_m()] {
            mix(v);
        }
        for p in [self.mission.start(), self.mission.goal()] {
            p.iter().for_each(|v| mix(*v));
        }
        for i in 0..16 {
            for j in 0..16 {
                let (x, y) = (e.x * (i as f64 + 0.3) / 16.0, e.y * (j as f64 + 0.7) / 16.0);
                mix(self.terrain.height(x, y));
            }
        }
        format!("{h:016x}")
    }
    /// The planning problem with `planner` settings (validated like a request's).
    pub fn spec(&self, planner: &PlannerDto, limits: &Limits) -> Result<PlanSpec, Rejection> {
        let mut errs = Errors::default();
        match planner.parse(limits, &mut errs) {
            Some(planner) if errs.list.is_empty() => Ok(PlanSpec {
                name: Some(self.name()),
                terrain: self.terrain.clone(),
                mission: self.mission,
                origin: None,
                vehicle: Default::default(),
                weights: Default::default(),
                planner,
                airspace: Default::default(),
                via: Vec::new(),
                joints: Default::default(),
                coverage: None,
            }),
            _ => Err(Rejection {
                limit_exceeded: errs.limit_exceeded,
                errors: errs.list,
            }),
        }
    }
}

/// The generator's seeded random stream (the scenario family is defined by it).
pub type Rng = rand_chacha::ChaCha8Rng;

/// Log-uniform draw in `[lo, hi]`.
fn log_uniform(rng: &mut Rng, lo: f64, hi: f64) -> f64 {
    (lo.ln() + rng.random::<f64>() * (hi.ln() - lo.ln())).exp()
}

/// Scenario `seed` of the family: peaks for about half of the seeds, fractal terrain for the rest.
pub fn scenario(seed: u64) -> Generated {
    let mut rng = Rng::seed_from_u64(seed ^ 0x5eed_0f70_b057_u64);
    let clearance = (rng.random::<f64>() * 30.0 * 10.0).round() / 10.0;
    if rng.random::<bool>() {
        peak_field(seed, &mut rng, clearance)
    } else {
        fractal(seed, &mut rng, clearance)
    }
}

/// Table 3's ranges: side 100–500 m, ceiling 4–8 × side, 5–30 peaks (varied density), heights
/// 10–45 % of the ceiling, spreads 4–13 % of the side; start and goal up to 15 % of the ceiling above ground.
fn peak_field(seed: u64, rng: &mut Rng, clearance: f64) -> Generated {
    let side = rng.random_range(100.0..500.0f64).round();
    let top = (side * rng.random_range(4.0..8.0)).round();
    let e = Extent {
        x: side,
        y: side,
        z: top,
    };
    let count = rng.random_range(5..=30usize);
    let peaks: Vec<Peak> = (0..count)
        .map(|_| Peak {
            center: [rng.random_range(0.0..side), rng.random_range(0.0..side)],
            height: top * rng.random_range(0.10..0.45),
            spread: [
                side * rng.random_range(0.04..0.13),
                side * rng.random_range(0.04..0.13),
            ],
        })
        .collect();
    let terrain = TerrainModel::Peaks(Peaks::new(e, peaks));
    let (mission, agl) = mission(rng, &terrain, clearance, top * 0.15);
    Generated {
        seed,
        kind: "peaks",
        summary: format!(
            "peaks: {side}×{side}×{top} m, {count} peaks, clearance {clearance} m, start/goal {agl}"
        ),
        terrain,
        mission,
    }
}

/// Diamond-square heightmap of `n × n` nodes (n log-uniform in 60–2000) at 1–80 m cells, roughness
/// (Hurst exponent) 0.5–0.95, relief 5–40 % of the side (at most 2500 m).
fn fractal(seed: u64, rng: &mut Rng, clearance: f64) -> Generated {
    let n = log_uniform(rng, 60.0, 2000.0).round() as usize;
    let cell = (log_uniform(rng, 1.0, 80.0) * 10.0).round() / 10.0;
    let hurst = rng.random_range(0.5..0.95);
    let side = (n - 1) as f64 * cell;
    let relief = (side * rng.random_range(0.05..0.4)).min(2500.0);
    let base = rng.random_range(0.0..500.0f64).round();
    let raw = diamond_square(rng, n, hurst);
    let (lo, hi) = raw
        .iter()
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), &v| {
            (a.min(v), b.max(v))
        });
    let heights: Vec<f64> = raw
        .iter()
        .map(|v| base + relief * (v - lo) / (hi - lo).max(1e-12))
        .collect();
    let top = (base + relief * 2.0 + 100.0).round();
    let terrain = TerrainModel::Grid(Grid::new(n, n, cell, top, heights));
    let (mission, agl) = mission(rng, &terrain, clearance, relief * 0.3);
    Generated {
        seed,
        kind: "fractal",
        summary: format!(
            "fractal: {n}² nodes at {cell} m, H {hurst:.2}, relief {relief:.0} m, clearance {clearance} m, start/goal {agl}"
        ),
        terrain,
        mission,
    }
}

/// `n × n` diamond-square values (row-major), cropped from the next `2^k + 1` square; the
/// displacement shrinks by `2^-hurst` per level.
pub fn diamond_square(rng: &mut Rng, n: usize, hurst: f64) -> Vec<f64> {
    let size = (n - 1).next_power_of_two() + 1;
    let mut h = vec![0.0f64; size * size];
    let at = |r: usize, c: usize| r * size + c;
    for (r, c) in [(0, 0), (0, size - 1), (size - 1, 0), (size - 1, size - 1)] {
        h[at(r, c)] = rng.random_range(-1.0..1.0);
    }
    let (mut step, mut amp) = (size - 1, 1.0f64);
    while step > 1 {
        let half = step / 2;
        for r in (half..size).step_by(step) {
            for c in (half..size).step_by(step) {
                let m = (h[at(r - half, c - half)]
                    + h[at(r - half, c + half)]
                    + h[at(r + half, c - half)]
                    + h[at(r + half, c + half)])
                    / 4.0;
                h[at(r, c)] = m + amp * rng.random_range(-1.0..1.0);
            }
        }
        for r in (0..size).step_by(half) {
            let first = if (r / half) % 2 == 0 { half } else { 0 };
            for c in (first..size).step_by(step) {
                let mut sum = 0.0;
                let mut k = 0.0;
                for (dr, dc) in [(-1isize, 0isize), (1, 0), (0, -1), (0, 1)] {
                    let (rr, cc) = (
                        r as isize + dr * half as isize,
                        c as isize + dc * half as isize,
                    );
                    if rr >= 0 && cc >= 0 && (rr as usize) < size && (cc as usize) < size {
                        sum += h[at(rr as usize, cc as usize)];
                        k += 1.0;
                    }
                }
                h[at(r, c)] = sum / k + amp * rng.random_range(-1.0..1.0);
            }
        }
        step = half;
        amp *= 0.5f64.powf(hurst);
    }
    (0..n)
        .flat_map(|r| (0..n).map(move |c| (r, c)))
        .map(|(r, c)| h[at(r, c)])
        .collect()
}

/// Random start and goal at least 60 % of the side apart, each `clearance` + 2 m to `clearance` +
/// `agl_span` above the ground. Returns the mission and a description of the two heights above ground.
fn mission(
    rng: &mut Rng,
    terrain: &TerrainModel,
    clearance: f64,
    agl_span: f64,
) -> (Mission, String) {
    let e = terrain.extent();
    let side = e.x.min(e.y);
    let point = |rng: &mut Rng| {
        let (x, y) = (
            rng.random_range(0.02 * e.x..0.98 * e.x),
            rng.random_range(0.02 * e.y..0.98 * e.y),
        );
        let agl = clearance + 2.0 + rng.random::<f64>() * agl_span.max(1.0);
        let z = (terrain.height(x, y) + agl).min(e.z);
        [x, y, z]
    };
    loop {
        let (s, g) = (point(rng), point(rng));
        if ((s[0] - g[0]).powi(2) + (s[1] - g[1]).powi(2)).sqrt() < 0.6 * side {
            continue;
        }
        if let Ok(m) = Mission::new(terrain, s, g, clearance, None) {
            let agl = |p: [f64; 3]| p[2] - terrain.height(p[0], p[1]);
            return (m, format!("{:.0}/{:.0} m AGL", agl(s), agl(g)));
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_scenario_is_a_pure_function_of_its_seed() {
        for k in [0, 1, 7] {
            assert_eq!(scenario(k).fingerprint(), scenario(k).fingerprint());
        }
        assert_ne!(scenario(0).fingerprint(), scenario(1).fingerprint());
    }

    #[test]
    fn the_family_mixes_peak_fields_and_fractal_grids_within_the_stated_ranges() {
        let mut kinds = std::collections::BTreeMap::new();
        for k in 0..40 {
            let g = scenario(k);
            *kinds.entry(g.kind).or_insert(0) += 1;
            let c = g.mission.min_clearance_m();
            assert!((0.0..=30.0).contains(&c), "{c}");
            if let TerrainModel::Grid(grid) = &g.terrain {
                assert!((60..=2000).contains(&grid.rows()), "{}", g.summary);
            }
        }
        assert!(kinds["peaks"] >= 10 && kinds["fractal"] >= 10, "{kinds:?}");
    }

    #[test]
    fn a_seed_alone_fixes_whether_it_is_tuned_on_held_out_or_unseen() {
        assert_eq!(Half::of(4), Half::Tuning);
        assert_eq!(Half::of(5), Half::HeldOut);
        assert_eq!(Half::of(UNSEEN_FROM - 1), Half::HeldOut);
        assert_eq!(Half::of(UNSEEN_FROM), Half::Unseen);
        assert_eq!(Half::of(UNSEEN_FROM + 1), Half::Unseen);
        assert_eq!(Half::of(WIDE_FROM - 1), Half::Unseen);
        assert_eq!(Half::of(WIDE_FROM), Half::Wide);
        assert_eq!(Half::of(WIDE_FROM + 1), Half::Wide);
    }
}
