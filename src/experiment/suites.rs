//! Which suites a command asks for, and the runs they need: one task per (problem, algorithm,
//! seed, collision mode), shared between suites that need the same run.

use super::args::Config;
use super::runs::{Problem, Record, Task};
use std::collections::HashMap;
use uavplan_core::cost::Collision;
use uavplan_optim::Algorithm;

/// A suite to report: a CSV, its figures and a section of the report.
pub(super) struct Suite {
    /// `functions`, `scenarios`, `ablation_functions`, …; a `_segments` suffix for that mode.
    pub(super) name: String,
    /// Over the benchmark functions (else over the scenarios).
    pub(super) functions: bool,
    pub(super) algs: Vec<Algorithm>,
    pub(super) mode: Collision,
}

/// The collision modes of `--collision` and the suffix of their scenario suites.
pub(super) fn collision_modes(arg: &str) -> Vec<(Collision, &'static str)> {
    match arg {
        "segments" => vec![(Collision::Segments, "_segments")],
        "both" => vec![(Collision::Samples, ""), (Collision::Segments, "_segments")],
        _ => vec![(Collision::Samples, "")],
    }
}

/// The algorithms of `--algorithms`, or `None` for each suite's own.
pub(super) fn chosen_algorithms(names: &[String]) -> Result<Option<Vec<Algorithm>>, String> {
    if names.is_empty() {
        return Ok(None);
    }
    names
        .iter()
        .map(|n| Algorithm::parse(n).ok_or_else(|| format!("unknown algorithm {n}")))
        .collect::<Result<_, _>>()
        .map(Some)
}

/// The suites of `--suite` (`all` or one name): a function suite, then a scenario suite per mode.
pub(super) fn suites(
    arg: &str,
    chosen: Option<&[Algorithm]>,
    modes: &[(Collision, &'static str)],
) -> Vec<Suite> {
    let names: Vec<&str> = if arg == "all" {
        vec!["functions", "scenarios", "ablation"]
    } else {
        vec![arg]
    };
    let mut out = Vec::new();
    for s in names {
        let default = if s == "ablation" {
            Algorithm::ABLATION.to_vec()
        } else {
            Algorithm::PAPER_COMPARISON.to_vec()
        };
        let algs = chosen.map(<[Algorithm]>::to_vec).unwrap_or(default);
        let (functions, scenarios) = match s {
            "functions" => (Some("functions"), None),
            "scenarios" => (None, Some("scenarios")),
            _ => (Some("ablation_functions"), Some("ablation_scenarios")),
        };
        if let Some(f) = functions {
            out.push(Suite {
                name: f.into(),
                functions: true,
                algs: algs.clone(),
                mode: Collision::Samples,
            });
        }
        if let Some(n) = scenarios {
            for (mode, suffix) in modes {
                out.push(Suite {
                    name: format!("{n}{suffix}"),
                    functions: false,
                    algs: algs.clone(),
                    mode: *mode,
                });
            }
        }
    }
    out
}

fn is_fn(p: &Problem) -> bool {
    matches!(p, Problem::Function(_))
}

/// The tasks of all suites in suite order, each once, and where each one stands.
pub(super) fn tasks(
    suites: &[Suite],
    problems: &[Problem],
    c: &Config,
) -> (Vec<Task>, HashMap<Task, usize>) {
    let mut index: HashMap<Task, usize> = HashMap::new();
    let mut tasks = Vec::new();
    for s in suites {
        let runs = c.runs(s.functions);
        for (pi, _) in problems
            .iter()
            .enumerate()
            .filter(|(_, p)| is_fn(p) == s.functions)
        {
            for a in &s.algs {
                for k in 0..runs {
                    let key = (pi, *a, c.seed + k, s.mode);
                    index.entry(key).or_insert_with(|| {
                        tasks.push(key);
                        tasks.len() - 1
                    });
                }
            }
        }
    }
    (tasks, index)
}

/// The names of the suite's problems.
pub(super) fn problem_names(s: &Suite, problems: &[Problem]) -> Vec<String> {
    problems
        .iter()
        .filter(|p| is_fn(p) == s.functions)
        .map(|p| p.name())
        .collect()
}

/// The suite's records, per problem, algorithm and seed.
pub(super) fn suite_records<'a>(
    s: &Suite,
    problems: &[Problem],
    pnames: &[String],
    records: &'a [Record],
    index: &HashMap<Task, usize>,
    c: &Config,
) -> Vec<&'a Record> {
    let runs = c.runs(s.functions);
    pnames
        .iter()
        .flat_map(|pn| {
            let pi = problems
                .iter()
                .position(|p| &p.name() == pn)
                .expect("problem");
            s.algs
                .iter()
                .flat_map(move |a| (0..runs).map(move |k| (pi, *a, c.seed + k, s.mode)))
        })
        .map(|key| &records[index[&key]])
        .collect()
}
