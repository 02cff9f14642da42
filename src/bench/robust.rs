//! `uavplan bench --suite robust`: the default pipeline on the generated family
//! ([`uavplan_planner::scenario::generate`]), measured against a stored reference per scenario.
//!
//! The reference (`--reference`) is the shortest verified-feasible path of a long search: every
//! algorithm with the default pipeline (route seed + polish) at 20× the default iterations, each
//! with its own seed, one HMSDBO run with 8 control points at 20×, and the default pipeline itself
//! over four seeds. It is
//! stored one JSON line per scenario (with the generator's fingerprint of the scenario), appended as
//! each scenario finishes, so an interrupted computation resumes where it stopped and a changed
//! generator is detected instead of compared against a stale reference.

use serde::{Deserialize, Serialize};
use std::collections::BTreeMap;
use std::fmt::Write as _;
use std::io::Write as _;
use std::path::Path;
use std::sync::atomic::AtomicBool;
use std::time::Instant;
use uavplan_optim::{Algorithm, NoObserver};
use uavplan_planner::plan::plan;
use uavplan_planner::scenario::generate::{scenario, Generated, Half};
use uavplan_planner::scenario::{Limits, PlannerDto};

/// Scenarios in the family: seeds `0..FAMILY`. Below 100 (`UNSEEN_FROM`) even seeds are tuned on and
/// odd ones held out; 100–139 are the unseen set ([`Half::Unseen`], added in session 7); 140–239
/// the wide tuning set ([`Half::Wide`], added in session 8).
pub const FAMILY: u64 = 240;
/// Iterations of the reference's long runs (20 × the default 200).
const REFERENCE_ITERATIONS: u64 = 4000;

/// One scenario's stored reference.
#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct Reference {
    /// `robust-NNN`.
    pub name: String,
    /// Family seed.
    pub seed: u64,
    /// `tuning`, `held-out`, `unseen` or `tuning-wide`.
    pub half: String,
    /// `peaks` or `fractal`.
    pub kind: String,
    /// The generator's fingerprint of the scenario this reference was computed for.
    pub fingerprint: String,
    /// What the scenario is.
    pub summary: String,
    /// Shortest verified-feasible length of the search (m); None when no run was feasible.
    pub reference_m: Option<f64>,
    /// Straight start–goal distance (m).
    pub straight_m: f64,
    /// The run that found the reference.
    pub best_run: String,
    /// Runs of the search, and how many verified feasible.
    pub runs: u32,
    /// Feasible runs.
    pub feasible_runs: u32,
    /// CPU (wall, single-threaded) seconds the search took.
    pub seconds: f64,
}

/// The runs of the reference search: label and planner settings.
pub(crate) fn reference_runs() -> Vec<(String, PlannerDto)> {
    let long = |a: Algorithm, seed: u64, n: Option<u64>| PlannerDto {
        algorithm: Some(a.name().into()),
        iterations: Some(REFERENCE_ITERATIONS),
        seed: Some(seed),
        control_points: n,
        ..Default::default()
    };
    let mut runs: Vec<(String, PlannerDto)> = (1..)
        .zip(Algorithm::ALL)
        .map(|(s, a)| (format!("{} ×20 seed {s}", a.name()), long(a, s, None)))
        .collect();
    runs.push((
        "hmsdbo ×20 n=8 seed 11".into(),
        long(Algorithm::Hmsdbo, 11, Some(8)),
    ));
    for s in 1..=4 {
        let dto = PlannerDto {
            seed: Some(s),
            ..Default::default()
        };
        runs.push((format!("default seed {s}"), dto));
    }
    runs
}

/// What a reference search found.
pub(crate) struct Search {
    /// Shortest verified-feasible length (m).
    pub best: Option<f64>,
    /// The run that found it.
    pub best_run: String,
    /// Runs, and how many verified feasible.
    pub runs: u32,
    /// Feasible runs.
    pub feasible: u32,
    /// Straight start–goal distance (m).
    pub straight: f64,
}

/// Runs every [`reference_runs`] entry on the spec `spec_of` makes from its settings.
pub(crate) fn search(
    spec_of: &dyn Fn(&PlannerDto) -> uavplan_planner::scenario::PlanSpec,
) -> Search {
    let mut s = Search {
        best: None,
        best_run: String::new(),
        runs: 0,
        feasible: 0,
        straight: 0.0,
    };
    for (label, dto) in reference_runs() {
        let r = plan(&spec_of(&dto), &mut NoObserver, &AtomicBool::new(false));
        s.straight = r.straight_line_m;
        s.runs += 1;
        if r.feasible {
            s.feasible += 1;
            if s.best.is_none_or(|b| r.length_m < b) {
                s.best = Some(r.length_m);
                s.best_run = label;
            }
        }
    }
    s
}

fn compute_reference(g: &Generated) -> Reference {
    let t = Instant::now();
    let s = search(&|dto| {
        g.spec(dto, &Limits::default())
            .expect("reference settings are valid")
    });
    Reference {
        name: g.name(),
        seed: g.seed,
        half: g.half().name().into(),
        kind: g.kind.into(),
        fingerprint: g.fingerprint(),
        summary: g.summary.clone(),
        reference_m: s.best,
        straight_m: s.straight,
        best_run: s.best_run,
        runs: s.runs,
        feasible_runs: s.feasible,
        seconds: t.elapsed().as_secs_f64(),
    }
}

/// The stored references whose fingerprint still matches the generator, by seed.
pub fn load(path: &Path) -> Result<BTreeMap<u64, Reference>, String> {
    let text = match std::fs::read_to_string(path) {
        Ok(t) => t,
        Err(e) if e.kind() == std::io::ErrorKind::NotFound => return Ok(BTreeMap::new()),
        Err(e) => return Err(format!("{}: {e}", path.display())),
    };
    let mut out = BTreeMap::new();
    for (i, line) in text
        .lines()
        .enumerate()
        .filter(|(_, l)| !l.trim().is_empty())
    {
        let r: Reference =
            serde_json::from_str(line).map_err(|e| format!("{}:{}: {e}", path.display(), i + 1))?;
        out.insert(r.seed, r);
    }
    Ok(out)
}

/// Computes the missing references of `halves` of seeds `0..count` and appends them to `path`, one
/// line (one `write`) per scenario as it finishes, on as many threads as the machine has cores
/// (each search is single-threaded, so its `seconds` is one core's); progress goes to stderr.
/// Returns how many were computed.
pub fn extend_references(path: &Path, count: u64, halves: Halves) -> Result<usize, String> {
    let todo = missing_references(path, count, halves)?;
    let file = std::fs::OpenOptions::new()
        .create(true)
        .append(true)
        .open(path)
        .map_err(|e| format!("{}: {e}", path.display()))?;
    let file = std::sync::Mutex::new(file);
    let next = std::sync::atomic::AtomicUsize::new(0);
    let threads = std::thread::available_parallelism().map_or(1, |n| n.get());
    let worker = || -> Result<(), String> {
        while let Some(&seed) = todo.get(next.fetch_add(1, std::sync::atomic::Ordering::Relaxed)) {
            let r = compute_reference(&scenario(seed));
            eprintln!(
                "{} {:.1} s: reference {:?} by {} ({}/{} feasible) — {}",
                r.name, r.seconds, r.reference_m, r.best_run, r.feasible_runs, r.runs, r.summary
            );
            let line = serde_json::to_string(&r).map_err(|e| e.to_string())? + "\n";
            let mut f = file.lock().map_err(|e| e.to_string())?;
            f.write_all(line.as_bytes())
                .map_err(|e| format!("{}: {e}", path.display()))?;
        }
        Ok(())
    };
    std::thread::scope(|s| {
        let handles: Vec<_> = (0..threads).map(|_| s.spawn(worker)).collect();
        handles.into_iter().try_for_each(|h| {
            h.join()
                .map_err(|_| "a reference search panicked".to_string())?
        })
    })?;
    Ok(todo.len())
}

/// The seeds of `halves` among `0..count` with no stored reference; an error when a stored one was
/// computed for another scenario.
fn missing_references(path: &Path, count: u64, halves: Halves) -> Result<Vec<u64>, String> {
    let have = load(path)?;
    let mut todo = Vec::new();
    for seed in (0..count).filter(|s| halves.includes(Half::of(*s))) {
        let g = scenario(seed);
        match have.get(&seed) {
            Some(r) if r.fingerprint == g.fingerprint() => {}
            Some(_) => {
                return Err(format!(
                    "{}: the reference of {} was computed for another scenario (generator changed); remove its line to recompute it",
                    path.display(),
                    g.name()
                ))
            }
            None => todo.push(seed),
        }
    }
    Ok(todo)
}

/// One default-pipeline plan on one scenario.
struct Outcome {
    kind: &'static str,
    half: Half,
    feasible: bool,
    gap: f64,
    ms: f64,
}

/// `q`-quantile (nearest rank) of sorted `v`.
fn quantile(v: &[f64], q: f64) -> f64 {
    if v.is_empty() {
        return f64::NAN;
    }
    v[((v.len() as f64 * q).ceil() as usize).clamp(1, v.len()) - 1]
}

fn summary_row(md: &mut String, label: &str, rows: &[&Outcome]) {
    let ok = rows.iter().filter(|o| o.feasible).count();
    let mut gaps: Vec<f64> = rows.iter().filter(|o| o.feasible).map(|o| o.gap).collect();
    let mut ms: Vec<f64> = rows.iter().map(|o| o.ms).collect();
    gaps.sort_by(f64::total_cmp);
    ms.sort_by(f64::total_cmp);
    let pct = |v: f64| format!("{:+.3} %", v * 100.0);
    let _ = writeln!(
        md,
        "| {label} | {} | {ok}/{} ({:.1} %) | {} | {} | {} | {:.0} ms | {:.0} ms |",
        rows.len(),
        rows.len(),
        100.0 * ok as f64 / rows.len().max(1) as f64,
        pct(quantile(&gaps, 0.5)),
        pct(quantile(&gaps, 0.95)),
        pct(gaps.last().copied().unwrap_or(f64::NAN)),
        quantile(&ms, 0.5),
        quantile(&ms, 0.95),
    );
}

/// Which halves `run` evaluates.
#[derive(Clone, Copy, Debug, PartialEq, Eq, clap::ValueEnum)]
pub enum Halves {
    /// The tuning and the held-out halves (seeds below 100).
    Both,
    /// Both tuning sets, the tuning half and the wide set (what a change is tuned on).
    Tuning,
    /// Only the wide tuning set (seeds 140–239).
    Wide,
    /// Only the held-out half.
    HeldOut,
    /// Only the unseen set (seeds 100–139).
    Unseen,
    /// All three (what docs/benchmarks.md reports).
    All,
}

impl Halves {
    fn includes(self, h: Half) -> bool {
        match self {
            Halves::All => true,
            Halves::Both => h == Half::Tuning || h == Half::HeldOut,
            Halves::Tuning => h == Half::Tuning || h == Half::Wide,
            Halves::Wide => h == Half::Wide,
            Halves::HeldOut => h == Half::HeldOut,
            Halves::Unseen => h == Half::Unseen,
        }
    }
}

/// The default pipeline (`seeds` seeds per scenario) against the references in `path`: Markdown.
pub fn run(path: &Path, seeds: u64, halves: Halves) -> Result<String, String> {
    let refs = load(path)?;
    let mut out = Vec::new();
    let mut worst: Vec<(f64, String)> = Vec::new();
    let mut missing = Vec::new();
    for seed in 0..FAMILY {
        let g = scenario(seed);
        if !halves.includes(g.half()) {
            continue;
        }
        let Some(reference) = refs
            .get(&seed)
            .filter(|r| r.fingerprint == g.fingerprint())
            .and_then(|r| r.reference_m)
        else {
            missing.push(g.name());
            continue;
        };
        for s in 1..=seeds {
            let dto = PlannerDto {
                seed: Some(s),
                ..Default::default()
            };
            let spec = g
                .spec(&dto, &Limits::default())
                .map_err(|e| format!("{e:?}"))?;
            let t = Instant::now();
            let r = plan(&spec, &mut NoObserver, &AtomicBool::new(false));
            let ms = t.elapsed().as_secs_f64() * 1e3;
            let gap = r.length_m / reference - 1.0;
            let bad = if r.feasible { gap } else { f64::INFINITY };
            worst.push((
                bad,
                format!(
                    "{} seed {s}: {} (chosen {})",
                    g.name(),
                    if r.feasible {
                        format!("{:+.3} %", gap * 100.0)
                    } else {
                        "infeasible".into()
                    },
                    r.chosen
                ),
            ));
            out.push(Outcome {
                kind: g.kind,
                half: g.half(),
                feasible: r.feasible,
                gap,
                ms,
            });
        }
    }
    let mut md = String::new();
    let _ = writeln!(md, "Default pipeline (HMSDBO 30 × 200, route seed + polish), seeds 1–{seeds} per scenario, against the stored reference of each scenario. Gap = verified length / reference − 1 over feasible plans (negative: the plan beat the reference); feasible = proven by the verifier on the exact terrain. Time = whole `plan` call, one core.\n");
    let _ = writeln!(md, "| subset | plans | feasible | median gap | p95 gap | worst gap | median time | p95 time |\n|---|---|---|---|---|---|---|---|");
    for half in [Half::Tuning, Half::Wide, Half::HeldOut, Half::Unseen] {
        for kind in [None, Some("peaks"), Some("fractal")] {
            let rows: Vec<&Outcome> = out
                .iter()
                .filter(|o| o.half == half && kind.is_none_or(|k| o.kind == k))
                .collect();
            if !rows.is_empty() {
                summary_row(
                    &mut md,
                    &format!("{} {}", half.name(), kind.unwrap_or("(all)")),
                    &rows,
                );
            }
        }
    }
    worst.sort_by(|a, b| b.0.total_cmp(&a.0));
    let _ = writeln!(md, "\nWorst plans:\n");
    for (_, w) in worst.iter().take(8) {
        let _ = writeln!(md, "- {w}");
    }
    if !missing.is_empty() {
        let _ = writeln!(
            md,
            "\nNo feasible reference stored (skipped): {}",
            missing.join(", ")
        );
    }
    Ok(md)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn stored(seed: u64, fingerprint: String) -> String {
        let r = Reference {
            name: format!("robust-{seed:03}"),
            seed,
            half: Half::of(seed).name().into(),
            kind: "peaks".into(),
            fingerprint,
            summary: String::new(),
            reference_m: Some(1.0),
            straight_m: 1.0,
            best_run: "test".into(),
            runs: 1,
            feasible_runs: 1,
            seconds: 0.0,
        };
        serde_json::to_string(&r).unwrap() + "\n"
    }

    #[test]
    fn a_stored_reference_of_the_same_scenario_is_not_computed_again() {
        let path = std::env::temp_dir().join(format!("uavplan-ref-{}.jsonl", uuid::Uuid::new_v4()));
        std::fs::write(&path, stored(0, scenario(0).fingerprint())).unwrap();
        assert_eq!(extend_references(&path, 1, Halves::Tuning), Ok(0));
        assert_eq!(load(&path).unwrap()[&0].reference_m, Some(1.0));
        let _ = std::fs::remove_file(&path);
    }

    #[test]
    fn a_reference_of_another_scenario_is_refused_not_compared_against() {
        let path = std::env::temp_dir().join(format!("uavplan-ref-{}.jsonl", uuid::Uuid::new_v4()));
        std::fs::write(&path, stored(0, "0000000000000000".into())).unwrap();
        let e = extend_references(&path, 1, Halves::Tuning).unwrap_err();
        let _ = std::fs::remove_file(&path);
        assert!(e.contains("generator changed"), "{e}");
    }

    #[test]
    fn the_nearest_rank_quantile_of_a_sorted_list() {
        let v: Vec<f64> = (1..=20).map(f64::from).collect();
        assert_eq!((quantile(&v, 0.5), quantile(&v, 0.95)), (10.0, 19.0));
        assert!(quantile(&[], 0.5).is_nan());
    }
}
