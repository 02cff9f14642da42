//! `uavplan bench --suite coverage`: coverage missions on generated fields (issue #15).
//!
//! 24 fields, deterministic: even ones convex (vertices on a random ellipse), odd ones concave (a
//! star with every other vertex pulled in), 1–50 ha (log-uniform), each over its own fractal terrain
//! (diamond-square, [`uavplan_planner::scenario::generate`], 129² nodes, 5–40 m of relief) with the base 40 m
//! from a corner. Swath 12 m, spray 3 ± 0.5 m above ground, transit at 20 m clearance, the angle
//! chosen by the planner. Per field: measured coverage, spray length against the lower bound
//! area / swath, turns, total length, CPU and wall time of the whole plan (one thread), and the
//! chosen angle's layout cost against a brute force over every whole degree.

use super::thread_cpu_ms;
use rand::{Rng as _, SeedableRng};
use std::fmt::Write;
use std::sync::atomic::AtomicBool;
use std::time::Instant;
use uavplan_core::coverage::{layout, Params, Pattern, Region, DEFAULT_TURN_COST_M, P2};
use uavplan_core::mission::Mission;
use uavplan_core::terrain::{Grid, Terrain, TerrainModel};
use uavplan_optim::NoObserver;
use uavplan_planner::plan::plan;
use uavplan_planner::scenario::coverage::CoverageSpec;
use uavplan_planner::scenario::generate::{diamond_square, Rng};
use uavplan_planner::scenario::{parse_request, Limits, PlanSpec};

/// Number of generated fields.
pub const FIELDS: u64 = 24;
const SWATH_M: f64 = 12.0;
const NODES: usize = 129;
const MARGIN_M: f64 = 150.0;

/// A generated field: its ring and whether it was made concave.
fn field(rng: &mut Rng, concave: bool) -> Vec<P2> {
    let area = (1e4f64.ln() + rng.random::<f64>() * (5e5f64.ln() - 1e4f64.ln())).exp();
    let n = rng.random_range(6..=10usize) * if concave { 2 } else { 1 };
    let aspect = rng.random_range(0.5..1.0);
    let rot = rng.random_range(0.0..std::f64::consts::PI);
    let mut pts: Vec<P2> = (0..n)
        .map(|i| {
            let t = std::f64::consts::TAU * (i as f64 + rng.random_range(0.0..0.6)) / n as f64;
            let r = if concave && i % 2 == 1 {
                rng.random_range(0.45..0.7)
            } else {
                1.0
            };
            let (x, y) = (r * t.cos(), r * aspect * t.sin());
            [x * rot.cos() - y * rot.sin(), x * rot.sin() + y * rot.cos()]
        })
        .collect();
    let a0 = 0.5
        * (0..n)
            .map(|i| {
                let (p, q) = (pts[i], pts[(i + 1) % n]);
                p[0] * q[1] - q[0] * p[1]
            })
            .sum::<f64>()
            .abs();
    let s = (area / a0).sqrt();
    pts.iter_mut().for_each(|p| *p = [p[0] * s, p[1] * s]);
    pts
}

/// A square fractal terrain of `side` m drawn from `rng`: 5–40 m of relief above 100 m.
fn fractal(rng: &mut Rng, side: f64) -> TerrainModel {
    let relief = rng.random_range(5.0..40.0);
    let hurst = rng.random_range(0.6..0.9);
    let raw = diamond_square(rng, NODES, hurst);
    let (a, b) = raw
        .iter()
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), &v| {
            (a.min(v), b.max(v))
        });
    let heights = raw
        .iter()
        .map(|v| 100.0 + relief * (v - a) / (b - a))
        .collect();
    let cell = side / (NODES - 1) as f64;
    TerrainModel::Grid(Grid::new(
        NODES,
        NODES,
        cell,
        100.0 + 2.0 * relief + 150.0,
        heights,
    ))
}

/// The spec of field `k`: the field placed `MARGIN_M` inside its own fractal terrain.
pub(super) fn spec_of(k: u64, base: &PlanSpec) -> PlanSpec {
    let mut rng = Rng::seed_from_u64(0xc0_7e_2a_9e ^ k);
    let ring = field(&mut rng, k % 2 == 1);
    placed(ring, &mut rng, base, format!("coverage-{k:02}"))
}

/// A coverage spec named `name` for `ring`: the ring moved `MARGIN_M` inside a fractal terrain
/// drawn from `rng` (the base 40 m from the corner, swath [`SWATH_M`], `base`'s band and planner).
pub(super) fn placed(mut ring: Vec<P2>, rng: &mut Rng, base: &PlanSpec, name: String) -> PlanSpec {
    let (lo, hi) = ring
        .iter()
        .fold(([f64::INFINITY; 2], [f64::NEG_INFINITY; 2]), |(l, h), p| {
            (
                [l[0].min(p[0]), l[1].min(p[1])],
                [h[0].max(p[0]), h[1].max(p[1])],
            )
        });
    ring.iter_mut()
        .for_each(|p| *p = [p[0] - lo[0] + MARGIN_M, p[1] - lo[1] + MARGIN_M]);
    let side = (hi[0] - lo[0]).max(hi[1] - lo[1]) + 2.0 * MARGIN_M;
    let terrain = fractal(rng, side);
    let start = [40.0, 40.0, terrain.height(40.0, 40.0) + 30.0];
    let mission =
        Mission::round_trip(&terrain, start, start, 20.0, None).expect("base above ground");
    let cov = base
        .coverage
        .as_ref()
        .expect("the base spec is a coverage mission");
    let coverage = CoverageSpec {
        region: Region::new(ring, Vec::new()).expect("a generated star is simple"),
        params: Params {
            swath_width_m: SWATH_M,
            headland_m: 0.0,
            overlap: 0.0,
            pattern: Pattern::Boustrophedon,
            angle_deg: None,
            turn_cost_m: DEFAULT_TURN_COST_M,
            exclusion_buffer_m: 0.0,
            turnaround_m: 0.0,
            within: None,
        },
        band: cov.band,
        survey: None,
        corridor: None,
        spraying: None,
    };
    PlanSpec {
        name: Some(name),
        terrain,
        mission,
        coverage: Some(coverage),
        ..base.clone()
    }
}

/// `(best angle, its layout cost)` over every whole degree.
fn brute_force(c: &CoverageSpec, s: [f64; 3]) -> (f64, f64) {
    (0..180)
        .filter_map(|a| {
            let p = Params {
                angle_deg: Some(f64::from(a)),
                ..c.params
            };
            layout(&c.region, &p, [s[0], s[1]], [s[0], s[1]])
                .ok()
                .map(|l| (f64::from(a), l.cost_m))
        })
        .fold(
            (f64::NAN, f64::INFINITY),
            |b, x| if x.1 < b.1 { x } else { b },
        )
}

/// The bundled coverage-ridge scenario: the band, planner and cost settings of every field.
pub(super) fn base_spec() -> PlanSpec {
    parse_request(include_str!("../../examples/scenarios/coverage-ridge.json"))
        .expect("bundled scenario parses")
        .into_spec(&Limits::default())
        .expect("bundled scenario is valid")
}

/// Runs the suite; returns Markdown.
pub fn run() -> String {
    let base = base_spec();
    let mut md = String::new();
    let _ = writeln!(md, "Generated by `uavplan bench --suite coverage` ({FIELDS} fields; swath {SWATH_M} m, spray 3 ± 0.5 m AGL, transit at 20 m clearance, HMSDBO 60 iterations per transit leg; times single-threaded).\n");
    let _ = writeln!(md, "| field | kind | area (ha) | covered | spray / (A/w) | turns | total (km) | angle (°) | 1° brute force (°) | layout cost vs brute | CPU (ms) | wall (ms) | feasible |");
    let _ = writeln!(md, "|---|---|---|---|---|---|---|---|---|---|---|---|---|");
    let mut ten_ha: Vec<f64> = Vec::new();
    let (mut worst_cover, mut worst_ratio, mut feasible) = (f64::INFINITY, 0.0f64, 0);
    for k in 0..FIELDS {
        let spec = spec_of(k, &base);
        let cov = spec.coverage.as_ref().expect("coverage spec");
        let (c0, t0) = (thread_cpu_ms(), Instant::now());
        let r = plan(&spec, &mut NoObserver, &AtomicBool::new(false));
        let (cpu, wall) = (thread_cpu_ms() - c0, t0.elapsed().as_secs_f64() * 1e3);
        let rep = r.coverage.clone().expect("a coverage result");
        let area = cov.region.area();
        let s = spec.mission.start();
        let (ba, bc) = brute_force(cov, s);
        let chosen = layout(&cov.region, &cov.params, [s[0], s[1]], [s[0], s[1]]).map(|l| l.cost_m);
        let ratio = chosen.as_ref().map_or(f64::NAN, |c| c / bc);
        if (5e4..=1.5e5).contains(&area) {
            ten_ha.push(cpu);
        }
        worst_cover = worst_cover.min(rep.covered_fraction);
        worst_ratio = worst_ratio.max(ratio);
        feasible += usize::from(r.feasible);
        let _ = writeln!(
            md,
            "| {k:02} | {} | {:.1} | {:.4} | {:.3} | {} | {:.2} | {:.1} | {ba:.0} | {ratio:.4} | {cpu:.0} | {wall:.0} | {} |",
            if k % 2 == 1 { "concave" } else { "convex" },
            area / 1e4,
            rep.covered_fraction,
            rep.spray_length_m / (area / SWATH_M),
            rep.turns,
            r.length_m / 1e3,
            rep.angle_deg,
            r.feasible,
        );
    }
    let _ = writeln!(md, "\n{feasible}/{FIELDS} feasible; smallest covered fraction {worst_cover:.4}; the chosen angle's layout cost is at most {worst_ratio:.4} × the 1° brute force's (below 1: the edge-direction candidates beat every whole degree). CPU time of the fields of 5–15 ha: {:?} ms (target ≤ 1000 ms for 10 ha).", ten_ha.iter().map(|v| v.round()).collect::<Vec<_>>());
    md
}
