//! `uavplan bench --suite spraying`: spraying jobs on the coverage suite's fields (issue #23).
//!
//! The 24 generated fields of [`super::coverage`] (1–37 ha over fractal terrain) and a plain
//! 800 × 625 m rectangle (50 ha, over a fractal terrain of its own), each sprayed twice with the
//! default 40 L multirotor ([`Multirotor::default`], calm air, lines [`SPACING_M`] apart): at a
//! constant 20 L/ha, and by a 3-zone prescription of three bands across the field's x extent at
//! 10, 20 and 40 L/ha (local polygons, default rate 0 outside them; the field lies inside the
//! bands). Per job: liquid, sorties against the ⌈liquid / tank⌉ bound, operation time, covered
//! and unsprayed fractions, feasibility, and the planning thread's CPU and wall time (the whole
//! `plan` call, sorties included). Deterministic apart from the times.

use super::coverage::{base_spec, placed, spec_of, FIELDS};
use super::thread_cpu_ms;
use rand::SeedableRng;
use std::fmt::Write;
use std::sync::atomic::AtomicBool;
use std::sync::Arc;
use std::time::Instant;
use uavplan_core::coverage::prescription::{Prescription, RateZone};
use uavplan_core::coverage::P2;
use uavplan_core::energy::{Multirotor, Vehicle, Wind};
use uavplan_optim::NoObserver;
use uavplan_planner::plan::{plan, PlanResult};
use uavplan_planner::scenario::generate::Rng;
use uavplan_planner::scenario::spraying::Spraying;
use uavplan_planner::scenario::PlanSpec;

/// Line spacing of every job (m): the swath of the bundled spraying examples.
pub const SPACING_M: f64 = 8.0;
/// The constant rate (L/ha).
pub const RATE_L_HA: f64 = 20.0;
/// The prescription's three bands' rates, west to east (L/ha).
pub const BANDS_L_HA: [f64; 3] = [10.0, 20.0, 40.0];
/// Fields of this size and more count for the planning-time target (ha).
const LARGE_HA: f64 = 40.0;

/// A job's mode.
#[derive(Clone, Copy, PartialEq)]
enum Mode {
    Constant,
    Prescription,
}

/// The 50 ha rectangle, as the last field.
fn rectangle(base: &PlanSpec) -> PlanSpec {
    let ring = vec![[0.0, 0.0], [800.0, 0.0], [800.0, 625.0], [0.0, 625.0]];
    let mut rng = Rng::seed_from_u64(0x50_4a);
    placed(ring, &mut rng, base, "rectangle-50ha".into())
}

/// Three bands across `ring`'s x extent (a metre beyond it on every side) at [`BANDS_L_HA`].
fn bands(ring: &[P2]) -> Prescription {
    let lo = ring
        .iter()
        .fold([f64::INFINITY; 2], |l, p| [l[0].min(p[0]), l[1].min(p[1])]);
    let hi = ring.iter().fold([f64::NEG_INFINITY; 2], |h, p| {
        [h[0].max(p[0]), h[1].max(p[1])]
    });
    let (x0, w) = (lo[0] - 1.0, (hi[0] - lo[0] + 2.0) / 3.0);
    let (y0, y1) = (lo[1] - 1.0, hi[1] + 1.0);
    let zones = (BANDS_L_HA.iter().enumerate())
        .map(|(k, &rate_l_ha)| {
            let (a, b) = (x0 + w * k as f64, x0 + w * (k + 1) as f64);
            RateZone {
                polygons: vec![vec![vec![[a, y0], [b, y0], [b, y1], [a, y1]]]],
                rate_l_ha,
            }
        })
        .collect();
    Prescription {
        zones,
        default_rate_l_ha: 0.0,
    }
}

/// `spec` as a spraying job in `mode` with the default multirotor.
fn job(spec: &PlanSpec, mode: Mode) -> PlanSpec {
    let mut s = spec.clone();
    let v = Multirotor::default();
    s.vehicle = Vehicle::Multirotor(v);
    let c = s.coverage.as_mut().expect("a coverage spec");
    c.params.swath_width_m = SPACING_M;
    c.spraying = Some(match mode {
        Mode::Constant => Spraying::new(RATE_L_HA, None, SPACING_M, Wind::CALM, v),
        Mode::Prescription => {
            let rx = bands(c.region.outer());
            let max = rx.max_rate_l_ha();
            Spraying::new(max, Some(Arc::new(rx)), SPACING_M, Wind::CALM, v)
        }
    });
    s
}

/// One row's numbers.
struct Row {
    ha: f64,
    sorties: usize,
    bound: usize,
    cpu_ms: f64,
    wall_ms: f64,
}

/// `seconds` as h:mm.
fn hours(seconds: f64) -> String {
    let m = (seconds / 60.0).round() as u64;
    format!("{}:{:02}", m / 60, m % 60)
}

/// Plans `spec` and writes its row to `md`.
fn measure(md: &mut String, spec: &PlanSpec, mode: Mode) -> Row {
    let (c0, t0) = (thread_cpu_ms(), Instant::now());
    let r: PlanResult = plan(spec, &mut NoObserver, &AtomicBool::new(false));
    let (cpu_ms, wall_ms) = (thread_cpu_ms() - c0, t0.elapsed().as_secs_f64() * 1e3);
    let c = r.coverage.as_ref().expect("a coverage result");
    let tank = Multirotor::default().tank_l;
    let liquid = c.liquid_l.unwrap_or(f64::NAN);
    let sorties = r.sorties.as_ref().map_or(0, |s| s.list.len());
    let bound = (liquid / tank - 1e-9).ceil() as usize;
    let ha = c.field_area_m2 / 1e4;
    let _ = writeln!(
        md,
        "| {} | {ha:.1} | {} | {liquid:.1} | {sorties} | {bound} | {} | {:.4} | {:.4} | {} | {cpu_ms:.0} | {wall_ms:.0} |",
        spec.name.as_deref().unwrap_or("?"),
        if mode == Mode::Constant { "20 L/ha" } else { "3 zones" },
        hours(c.operation_time_s.unwrap_or(f64::NAN)),
        c.covered_fraction,
        c.unsprayed_m2 / c.field_area_m2,
        r.feasible,
    );
    Row {
        ha,
        sorties,
        bound,
        cpu_ms,
        wall_ms,
    }
}

/// Runs the suite; returns Markdown.
pub fn run() -> String {
    let base = base_spec();
    let mut fields: Vec<PlanSpec> = (0..FIELDS).map(|k| spec_of(k, &base)).collect();
    fields.push(rectangle(&base));
    let mut md = String::new();
    let _ = writeln!(md, "Generated by `uavplan bench --suite spraying` ({} fields × {{{RATE_L_HA} L/ha, 3 zones at {BANDS_L_HA:?} L/ha}}; default 40 L multirotor, lines {SPACING_M} m apart, calm air; times single-threaded, the whole plan with its sorties).\n", fields.len());
    let _ = writeln!(md, "| field | ha | mode | liquid (L) | sorties | ⌈liquid/tank⌉ | operation (h:mm) | covered | unsprayed | feasible | CPU (ms) | wall (ms) |");
    let _ = writeln!(md, "|---|---|---|---|---|---|---|---|---|---|---|---|");
    let mut rows = Vec::new();
    for f in &fields {
        for mode in [Mode::Constant, Mode::Prescription] {
            rows.push(measure(&mut md, &job(f, mode), mode));
        }
    }
    summary(&mut md, &rows);
    md
}

/// The summary line: the sortie bound and the planning time of the large fields.
fn summary(md: &mut String, rows: &[Row]) {
    let within = rows.iter().filter(|r| r.sorties <= r.bound + 1).count();
    let over: Vec<usize> = (rows.iter())
        .map(|r| r.sorties - r.bound.min(r.sorties))
        .collect();
    let large = rows.iter().filter(|r| r.ha >= LARGE_HA);
    let (cpu, wall) = large.fold((0.0f64, 0.0f64), |(c, w), r| {
        (c.max(r.cpu_ms), w.max(r.wall_ms))
    });
    let _ = writeln!(
        md,
        "\nSorties ≤ ⌈liquid/tank⌉ + 1: {within}/{} jobs (most above the bound: {}). Planning time of the fields ≥ {LARGE_HA} ha: at most {cpu:.0} ms CPU, {wall:.0} ms wall (target ≤ 1000 ms for 50 ha).",
        rows.len(),
        over.iter().max().copied().unwrap_or(0),
    );
}
