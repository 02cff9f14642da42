//! `uavplan bench --suite airspace` (issue #12): a no-fly zone across the best route of each paper
//! scenario, three kinds — a cylinder without a ceiling, a floor/ceiling prism the path may overfly,
//! a small polygon widened by a buffer — measured against a stored long-budget reference per case.
//!
//! The zones are derived once, with the references (`--reference`), from the default pipeline's
//! zone-free path (seed 1): centred on its middle waypoint, sized by the straight start–goal distance
//! `d` (cylinder radius `0.04 d`; prism half-side `0.04 d`, floor 0, ceiling `0.02 d` above the
//! middle waypoint; triangle of `0.013 d` with `buffer_m = 0.02 d`). They are stored beside the
//! reference, so a later planner change measures the same zones instead of moving them. The
//! reference search is the robust suite's ([`super::robust::search`]): every algorithm at 20× the
//! default budget with route seed + polish, HMSDBO with 8 control points at 20×, and the default
//! pipeline over four seeds.

use super::robust::search;
use super::{median, thread_cpu_ms};
use serde::{Deserialize, Serialize};
use serde_json::{json, Value};
use std::fmt::Write as _;
use std::io::Write as _;
use std::path::Path;
use std::sync::atomic::AtomicBool;
use std::time::Instant;
use uavplan_optim::NoObserver;
use uavplan_planner::plan::{plan, PlanResult};
use uavplan_planner::scenario::{
    parse_request, AirspaceDto, Limits, PlanSpec, PlannerDto, PAPER_SCENARIOS,
};

/// The zone kinds, in table order.
pub const VARIANTS: [&str; 3] = ["cylinder", "prism", "buffer"];

/// One case's stored zone and reference.
#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct Reference {
    /// `paper-sN`.
    pub scenario: String,
    /// One of [`VARIANTS`].
    pub variant: String,
    /// The request's `airspace` for this case.
    pub airspace: Value,
    /// Length of the zone-free default plan (seed 1) the zone was placed on (m).
    pub zone_free_m: f64,
    /// Shortest verified-feasible length of the search (m); None when no run was feasible.
    pub reference_m: Option<f64>,
    /// The run that found the reference.
    pub best_run: String,
    /// Runs of the search.
    pub runs: u32,
    /// Feasible runs.
    pub feasible_runs: u32,
    /// Wall seconds the search took (one core).
    pub seconds: f64,
}

/// The spec of paper scenario `i` (0-based) with `airspace` (or none) and planner settings `dto`.
fn spec(i: usize, airspace: Option<&Value>, dto: &PlannerDto) -> Result<PlanSpec, String> {
    let mut r = parse_request(PAPER_SCENARIOS[i].1)?;
    r.planner = Some(dto.clone());
    r.airspace = airspace
        .map(|a| serde_json::from_value::<AirspaceDto>(a.clone()))
        .transpose()
        .map_err(|e| e.to_string())?;
    r.into_spec(&Limits::default())
        .map_err(|e| format!("{}: {:?}", PAPER_SCENARIOS[i].0, e.errors))
}

fn seeded(seed: u64) -> PlannerDto {
    PlannerDto {
        seed: Some(seed),
        ..Default::default()
    }
}

fn run_plan(spec: &PlanSpec) -> PlanResult {
    plan(spec, &mut NoObserver, &AtomicBool::new(false))
}

/// The `airspace` of `variant` across `free`, the zone-free path.
fn zone(variant: &str, free: &PlanResult) -> Value {
    let m = free.waypoints[free.waypoints.len() / 2];
    let d = free.straight_line_m;
    let sq = |h: f64| {
        json!([
            [m[0] - h, m[1] - h],
            [m[0] + h, m[1] - h],
            [m[0] + h, m[1] + h],
            [m[0] - h, m[1] + h]
        ])
    };
    match variant {
        "cylinder" => json!({"no_fly": [{"kind": "cylinder", "name": "mast",
            "center": [m[0], m[1]], "radius_m": 0.04 * d}]}),
        "prism" => json!({"no_fly": [{"kind": "polygon", "name": "crane", "vertices": sq(0.04 * d),
            "floor_m": 0.0, "ceiling_m": m[2] + 0.02 * d}]}),
        _ => {
            let s = 0.013 * d;
            json!({"buffer_m": 0.02 * d, "no_fly": [{"kind": "polygon", "name": "tree", "vertices":
                [[m[0] - s, m[1] - s], [m[0] + s, m[1] - s], [m[0], m[1] + 1.5 * s]]}]})
        }
    }
}

/// The stored cases, keyed by `(scenario, variant)`.
pub fn load(path: &Path) -> Result<Vec<Reference>, String> {
    let text = match std::fs::read_to_string(path) {
        Ok(t) => t,
        Err(e) if e.kind() == std::io::ErrorKind::NotFound => return Ok(Vec::new()),
        Err(e) => return Err(format!("{}: {e}", path.display())),
    };
    text.lines()
        .enumerate()
        .filter(|(_, l)| !l.trim().is_empty())
        .map(|(i, l)| {
            serde_json::from_str(l).map_err(|e| format!("{}:{}: {e}", path.display(), i + 1))
        })
        .collect()
}

/// Computes the missing cases (zone + reference) into `path`, one line per case as it finishes
/// (resumable); progress on stderr. Returns how many were computed.
pub fn extend_references(path: &Path) -> Result<usize, String> {
    let have = load(path)?;
    let mut done = 0;
    for (i, (name, _)) in PAPER_SCENARIOS.iter().enumerate() {
        let free = run_plan(&spec(i, None, &seeded(1))?);
        for variant in VARIANTS {
            if have
                .iter()
                .any(|r| r.scenario == *name && r.variant == variant)
            {
                continue;
            }
            let t = Instant::now();
            let airspace = zone(variant, &free);
            spec(i, Some(&airspace), &seeded(1))?; // the zone is valid
            let s = search(&|dto| spec(i, Some(&airspace), dto).expect("validated above"));
            let r = Reference {
                scenario: name.to_string(),
                variant: variant.into(),
                airspace,
                zone_free_m: free.length_m,
                reference_m: s.best,
                best_run: s.best_run,
                runs: s.runs,
                feasible_runs: s.feasible,
                seconds: t.elapsed().as_secs_f64(),
            };
            eprintln!(
                "{name} {variant} {:.1} s: reference {:?} by {} ({}/{} feasible)",
                r.seconds, r.reference_m, r.best_run, r.feasible_runs, r.runs
            );
            let line = serde_json::to_string(&r).map_err(|e| e.to_string())? + "\n";
            std::fs::OpenOptions::new()
                .create(true)
                .append(true)
                .open(path)
                .and_then(|mut f| f.write_all(line.as_bytes()))
                .map_err(|e| format!("{}: {e}", path.display()))?;
            done += 1;
        }
    }
    Ok(done)
}

/// `seeds` default plans of one spec family: (verified lengths of the feasible ones, feasible
/// count, median wall ms, mean CPU ms of this thread).
fn measure(seeds: u64, spec_of: &dyn Fn(u64) -> PlanSpec) -> (Vec<f64>, usize, f64, f64) {
    let (mut lens, mut wall) = (Vec::new(), Vec::new());
    let specs: Vec<PlanSpec> = (1..=seeds).map(spec_of).collect();
    let cpu0 = thread_cpu_ms();
    for s in &specs {
        let t = Instant::now();
        let r = run_plan(s);
        wall.push(t.elapsed().as_secs_f64() * 1e3);
        if r.feasible {
            lens.push(r.length_m);
        }
    }
    let cpu = (thread_cpu_ms() - cpu0) / seeds.max(1) as f64;
    let ok = lens.len();
    (lens, ok, median(&mut wall), cpu)
}

/// The default pipeline, seeds 1–`seeds`, on every stored case: Markdown.
pub fn run(path: &Path, seeds: u64) -> Result<String, String> {
    let refs = load(path)?;
    let mut md = String::new();
    let _ = writeln!(md, "Default pipeline (HMSDBO 30 × 200, route seed + polish), seeds 1–{seeds} per case, with and without the case's zone. Feasible = verified on the exact terrain and every zone. Gap = median verified length / reference − 1. Time = whole `plan` call on one core: median wall and mean CPU of this thread (/proc, 10 ms ticks summed over the runs); ratio = CPU with the zone / CPU without. Zone-free length at placement = the length of the zone-free path the zone was placed across, stored with the reference (not today's zone-free path).\n");
    let _ = writeln!(md, "| case | feasible | best | median | median gap | reference (run) | zone-free length at placement | CPU zone / free | ratio | wall median zone / free |\n|---|---|---|---|---|---|---|---|---|---|");
    for r in &refs {
        let i = PAPER_SCENARIOS
            .iter()
            .position(|(n, _)| *n == r.scenario)
            .ok_or_else(|| format!("{}: unknown scenario {}", path.display(), r.scenario))?;
        let zoned = spec(i, Some(&r.airspace), &seeded(1))?;
        let (mut lens, ok, wall_z, cpu_z) = measure(seeds, &|s| {
            let mut z = zoned.clone();
            z.planner.seed = s;
            z
        });
        let free = spec(i, None, &seeded(1))?;
        let (_, _, wall_f, cpu_f) = measure(seeds, &|s| {
            let mut f = free.clone();
            f.planner.seed = s;
            f
        });
        let med = median(&mut lens);
        let reference = r.reference_m.unwrap_or(f64::NAN);
        let _ = writeln!(
            md,
            "| {} {} | {ok}/{seeds} | {:.3} | {med:.3} | {:+.3} % | {reference:.3} ({}) | {:.3} | {cpu_z:.1} / {cpu_f:.1} ms | {:.2}× | {wall_z:.1} / {wall_f:.1} ms |",
            r.scenario,
            r.variant,
            lens.first().copied().unwrap_or(f64::NAN),
            (med / reference - 1.0) * 100.0,
            r.best_run,
            r.zone_free_m,
            cpu_z / cpu_f,
        );
    }
    replan_latency(&mut md, 10)?;
    if refs.is_empty() {
        let _ = writeln!(
            md,
            "\nNo cases stored in {}: run `uavplan bench --suite airspace --reference` first.",
            path.display()
        );
    }
    Ok(md)
}

/// The replanning problem of paper-s4 (the default plan, seed 1): from one third along the path,
/// with a cylinder of radius `0.04 d` across the point two thirds along, built as the service does
/// ([`uavplan_planner::scenario::replan`]), so it carries the rest of the old path as its warm start.
pub fn replan_spec() -> Result<PlanSpec, String> {
    use uavplan_planner::scenario::replan::{finish, replanned, ReplanRequest};
    use uavplan_planner::scenario::MissionPoint;
    let old = parse_request(PAPER_SCENARIOS[3].1)?;
    let first = run_plan(&spec(3, None, &PlannerDto::default())?);
    let w = &first.waypoints;
    let (from, ahead) = (w[w.len() / 3], w[2 * w.len() / 3]);
    let airspace = json!({"no_fly": [{"kind": "cylinder", "name": "crane",
        "center": [ahead[0], ahead[1]], "radius_m": 0.04 * first.straight_line_m}]});
    let body = ReplanRequest {
        from: MissionPoint::Local(from),
        airspace: Some(serde_json::from_value(airspace).map_err(|e| e.to_string())?),
    };
    let all = replanned(&old, &body);
    let parsed = all.into_spec(&Limits::default());
    finish(all, parsed, w, &[])
        .map(|(_, s)| s)
        .map_err(|e| format!("{:?}", e.errors))
}

/// Replan latency on paper-s4 with one new zone, with and without the warm start (`runs` plans
/// each; the plans are deterministic, so the runs repeat one problem): a Markdown table.
fn replan_latency(md: &mut String, runs: u64) -> Result<(), String> {
    let warm = replan_spec()?;
    let mut cold = warm.clone();
    cold.planner.warm_start = None;
    let _ = writeln!(md, "\nReplan on paper-s4 from one third along the default path (seed 1) with a new cylinder (radius 0.04 × straight distance) across the point two thirds along; the whole `plan` call of the replanned job, {runs} runs, one core. Feasible = verified on the exact terrain and the zone.\n");
    let _ = writeln!(md, "| replan | feasible | length | chosen | CPU mean | wall median |\n|---|---|---|---|---|---|");
    for (label, s) in [
        ("warm start (what the service does)", &warm),
        ("no warm start", &cold),
    ] {
        let r = run_plan(s);
        let (_, _, wall, cpu) = measure(runs, &|_| s.clone());
        let _ = writeln!(
            md,
            "| {label} | {} | {:.3} | {} | {cpu:.1} ms | {wall:.1} ms |",
            r.feasible, r.length_m, r.chosen
        );
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_replan_problem_starts_one_third_along_and_carries_the_rest_as_warm_start() {
        let s = replan_spec().unwrap();
        let w = s.planner.warm_start.as_ref().expect("a warm start");
        assert_eq!(w[0], s.mission.start());
        assert_eq!(*w.last().unwrap(), s.mission.goal());
        assert_eq!(s.airspace.zones.len(), 1);
        // the old path's rest runs through the new zone: the warm start alone is not a solution
        assert!(s.airspace.first_violation(w).is_some());
    }

    #[test]
    fn each_zone_kind_is_a_valid_airspace_that_the_zone_free_path_crosses() {
        let free = run_plan(&spec(0, None, &seeded(1)).unwrap());
        for variant in VARIANTS {
            let a = zone(variant, &free);
            let s = spec(0, Some(&a), &seeded(1)).unwrap();
            assert!(
                s.airspace.first_violation(&free.waypoints).is_some(),
                "{variant}: {a}"
            );
        }
    }
}
