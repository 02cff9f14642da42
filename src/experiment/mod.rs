//! `uavplan experiment`: the paper's experiments (§5.2 functions, §5.3 scenarios, §5.4 ablation) as
//! many independent seeded runs in parallel, with per-run JSON lines, summary CSVs, SVG figures and a
//! Markdown report set beside the paper's printed numbers.
//!
//! Every run is reproducible from (algorithm, problem, seed); runs are executed on all cores but
//! collected in task order, so the CSVs are identical on re-runs (wall times appear only in
//! `runs.jsonl`). Scenario runs use `pipeline: "paper"` (the algorithm alone, n = 3 control points) and
//! report the verified length of the returned polyline.

mod args;
mod figures;
mod modes;
pub mod paper;
mod runs;
pub mod stats;
mod suites;
mod summary;

pub use args::ExperimentArgs;
pub use runs::Record;

use args::{args_line, Config};
use runs::{all_problems, execute, straight_distances};
use std::path::{Path, PathBuf};
use std::time::Instant;
use suites::{chosen_algorithms, collision_modes, problem_names, suite_records, suites, tasks};
use summary::{cells, function_csv, scenario_csv};

/// Runs `uavplan experiment`.
pub fn run(args: &ExperimentArgs) -> Result<(), String> {
    let started = Instant::now();
    let c = Config::from_args(args);
    let chosen = chosen_algorithms(&args.algorithms)?;
    let problems = all_problems(&args.scenarios)?;
    let modes = collision_modes(&args.collision);
    let suites = suites(&args.suite, chosen.as_deref(), &modes);
    let (tasks, index) = tasks(&suites, &problems, &c);
    let threads = args.threads.unwrap_or_else(|| {
        std::thread::available_parallelism()
            .map(|n| n.get())
            .unwrap_or(2)
    });
    eprintln!("experiment: {} runs on {threads} threads", tasks.len());
    let records = execute(&tasks, &problems, &c, threads);
    let compute_s = started.elapsed().as_secs_f64();
    let dir = &args.out;
    std::fs::create_dir_all(dir.join("figures")).map_err(|e| e.to_string())?;
    write_runs(dir, &records)?;
    let (report_path, fig_rel) = report_path(args);
    let mut report = paper::Report::new(&args_line(args), compute_s, threads, tasks.len());
    let straight = straight_distances(&problems);
    let mut by_mode = Vec::new();
    for s in &suites {
        let pnames = problem_names(s, &problems);
        let recs = suite_records(s, &problems, &pnames, &records, &index, &c);
        let m = cells(&recs, !s.functions);
        let csv = if s.functions {
            function_csv(&m, &s.algs, &pnames)
        } else {
            scenario_csv(&m, &s.algs, &pnames)
        };
        std::fs::write(dir.join(format!("{}.csv", s.name)), csv).map_err(|e| e.to_string())?;
        if s.functions {
            figures::functions(dir, s, &recs, &pnames)?;
        } else {
            figures::scenarios(dir, s, &recs, &m, &pnames, &problems)?;
        }
        report.suite(s, &m, &pnames, &straight, &fig_rel);
        if !s.functions {
            by_mode.push((s.name.clone(), s.mode, m, s.algs.clone(), pnames));
        }
    }
    if modes.len() > 1 {
        report.append(&modes::side_by_side(&by_mode));
    }
    if let Some(parent) = report_path.parent().filter(|p| !p.as_os_str().is_empty()) {
        std::fs::create_dir_all(parent).map_err(|e| format!("{}: {e}", parent.display()))?;
    }
    std::fs::write(&report_path, report.finish())
        .map_err(|e| format!("{}: {e}", report_path.display()))?;
    eprintln!(
        "experiment: wrote {} and {} in {:.1} s",
        dir.display(),
        report_path.display(),
        started.elapsed().as_secs_f64()
    );
    Ok(())
}

/// Where the report goes (default OUT/results.md), and the figures' directory relative to it.
fn report_path(args: &ExperimentArgs) -> (PathBuf, String) {
    let dir = &args.out;
    let report_path = args
        .report
        .clone()
        .unwrap_or_else(|| dir.join("results.md"));
    let fig_rel = figures::relative(
        &dir.join("figures"),
        report_path.parent().unwrap_or(Path::new(".")),
    );
    (report_path, fig_rel)
}

/// Writes every run as a JSON line to `dir/runs.jsonl`.
fn write_runs(dir: &Path, records: &[Record]) -> Result<(), String> {
    let mut jsonl = String::new();
    for r in records {
        jsonl.push_str(&serde_json::to_string(r).map_err(|e| e.to_string())?);
        jsonl.push('\n');
    }
    std::fs::write(dir.join("runs.jsonl"), jsonl).map_err(|e| e.to_string())
}

#[cfg(test)]
mod tests {
    use super::*;

    fn quick(out: &Path) -> ExperimentArgs {
        ExperimentArgs {
            suite: "all".into(),
            algorithms: vec![],
            runs: None,
            seed: 1,
            iterations: 200,
            evaluations: None,
            scenarios: vec![],
            out: out.to_path_buf(),
            report: None,
            quick: true,
            threads: Some(2),
            collision: "samples".into(),
        }
    }

    #[test]
    fn the_quick_preset_writes_parseable_outputs_and_reproduces_every_csv_exactly() {
        let base = std::env::temp_dir().join(format!("uavplan-experiment-{}", std::process::id()));
        let (a, b) = (base.join("a"), base.join("b"));
        run(&quick(&a)).unwrap();
        run(&quick(&b)).unwrap();
        for csv in [
            "functions.csv",
            "scenarios.csv",
            "ablation_functions.csv",
            "ablation_scenarios.csv",
        ] {
            let x = std::fs::read_to_string(a.join(csv)).unwrap();
            assert_eq!(
                x,
                std::fs::read_to_string(b.join(csv)).unwrap(),
                "{csv} differs between identical runs"
            );
            let rows: Vec<&str> = x.lines().collect();
            let cols = rows[0].split(',').count();
            assert!(
                rows.len() > 4 && rows.iter().all(|r| r.split(',').count() == cols),
                "{csv}"
            );
        }
        // 6 algorithms × 9 functions + 6 × 4 scenarios, plus the ablation-only variants, 3 runs each
        let lines: Vec<serde_json::Value> = std::fs::read_to_string(a.join("runs.jsonl"))
            .unwrap()
            .lines()
            .map(|l| serde_json::from_str(l).unwrap())
            .collect();
        assert_eq!(lines.len(), (6 * 13 + 3 * 13) * 3);
        assert!(lines
            .iter()
            .all(|l| l["convergence"].as_array().is_some_and(|c| c.len() == 31)));
        let figs: Vec<_> = std::fs::read_dir(a.join("figures"))
            .unwrap()
            .map(|e| e.unwrap().path())
            .collect();
        assert_eq!(figs.len(), 2 * 9 + 2 * 4 * 4);
        assert!(figs
            .iter()
            .all(|f| std::fs::read_to_string(f).unwrap().contains("<svg")));
        let report = std::fs::read_to_string(a.join("results.md")).unwrap();
        assert!(report.contains("### paper-s4") && report.contains("## Discussion"));
        std::fs::remove_dir_all(&base).ok();
    }
}
