//! Per-cell statistics of the runs, (problem, algorithm) → values, and the summary CSVs built from
//! them.

use super::runs::Record;
use super::stats;
use std::collections::BTreeMap;
use std::fmt::Write as _;
use uavplan_optim::Algorithm;

/// Statistics of one (problem, algorithm) cell.
#[derive(Clone, Debug)]
pub(crate) struct Cell {
    pub(super) runs: usize,
    pub(super) values: Vec<f64>,
    pub(super) test_values: Vec<f64>,
    pub(super) feasible: usize,
}

/// The cells of one suite, keyed by (problem, algorithm).
pub(super) type Cells = BTreeMap<(String, &'static str), Cell>;

/// The cells of `records`; a scenario run's value is its verified length, kept only when feasible
/// (its rank-sum test value is +∞ otherwise), a function run's its final cost.
pub(super) fn cells(records: &[&Record], scenario: bool) -> Cells {
    let mut m: Cells = BTreeMap::new();
    for r in records {
        let e = m.entry((r.problem.clone(), r.algorithm)).or_insert(Cell {
            runs: 0,
            values: vec![],
            test_values: vec![],
            feasible: 0,
        });
        e.runs += 1;
        if scenario {
            let ok = r.feasible == Some(true);
            let len = r.length_m.unwrap_or(f64::INFINITY);
            if ok {
                e.feasible += 1;
                e.values.push(len);
            }
            e.test_values.push(if ok { len } else { f64::INFINITY });
        } else {
            e.values.push(r.final_cost);
            e.test_values.push(r.final_cost);
        }
    }
    m
}

fn num(v: f64) -> String {
    if v.is_finite() {
        format!("{v}")
    } else {
        String::new()
    }
}

pub(crate) fn sci(v: f64) -> String {
    if v.is_nan() {
        "–".into()
    } else if v == 0.0 {
        "0".into()
    } else {
        format!("{v:.3e}")
    }
}

/// The `functions.csv`-style summary of the function cells `m`.
pub(super) fn function_csv(m: &Cells, algs: &[Algorithm], problems: &[String]) -> String {
    let mut csv = String::from("function,algorithm,runs,min,mean,std,median,p_vs_hmsdbo\n");
    for p in problems {
        let Some(reference) = m.get(&(p.clone(), "hmsdbo")) else {
            continue;
        };
        for a in algs {
            let Some(c) = m.get(&(p.clone(), a.name())) else {
                continue;
            };
            let pv = if a.name() == "hmsdbo" {
                f64::NAN
            } else {
                stats::rank_sum_p(&reference.test_values, &c.test_values)
            };
            let min = c.values.iter().copied().fold(f64::INFINITY, f64::min);
            let _ = writeln!(
                csv,
                "{p},{},{},{},{},{},{},{}",
                a.name(),
                c.runs,
                num(min),
                num(stats::mean(&c.values)),
                num(stats::std(&c.values)),
                num(stats::median(&c.values)),
                num(pv)
            );
        }
    }
    csv
}

/// The `scenarios.csv`-style summary of the scenario cells `m`.
pub(super) fn scenario_csv(m: &Cells, algs: &[Algorithm], problems: &[String]) -> String {
    let mut csv = String::from("scenario,algorithm,runs,feasible,success_rate,best,mean,median,worst,std,p_vs_hmsdbo,hmsdbo_best_reduction_pct,hmsdbo_median_reduction_pct\n");
    for p in problems {
        let reference = m.get(&(p.clone(), "hmsdbo"));
        for a in algs {
            let Some(c) = m.get(&(p.clone(), a.name())) else {
                continue;
            };
            let best = c.values.iter().copied().fold(f64::INFINITY, f64::min);
            let worst = c.values.iter().copied().fold(f64::NEG_INFINITY, f64::max);
            let (pv, rb, rm) = match reference {
                Some(r) if a.name() != "hmsdbo" => {
                    let rbest = r.values.iter().copied().fold(f64::INFINITY, f64::min);
                    (
                        stats::rank_sum_p(&r.test_values, &c.test_values),
                        (best - rbest) / best * 100.0,
                        (stats::median(&c.values) - stats::median(&r.values))
                            / stats::median(&c.values)
                            * 100.0,
                    )
                }
                _ => (f64::NAN, f64::NAN, f64::NAN),
            };
            let _ = writeln!(
                csv,
                "{p},{},{},{},{},{},{},{},{},{},{},{},{}",
                a.name(),
                c.runs,
                c.feasible,
                c.feasible as f64 / c.runs as f64,
                num(best),
                num(stats::mean(&c.values)),
                num(stats::median(&c.values)),
                num(worst),
                num(stats::std(&c.values)),
                num(pv),
                num(rb),
                num(rm)
            );
        }
    }
    csv
}

/// Mean best cost per iteration over the runs of one cell.
pub(super) fn mean_curve(
    records: &[&Record],
    problem: &str,
    alg: &str,
    transform: impl Fn(f64) -> f64,
) -> Vec<(f64, f64)> {
    let rs: Vec<&&Record> = records
        .iter()
        .filter(|r| r.problem == problem && r.algorithm == alg)
        .collect();
    let len = rs.iter().map(|r| r.convergence.len()).max().unwrap_or(0);
    (0..len)
        .filter_map(|t| {
            let v: Vec<f64> = rs
                .iter()
                .filter_map(|r| r.convergence.get(t).copied())
                .filter(|v| v.is_finite())
                .collect();
            (!v.is_empty()).then(|| (t as f64, transform(stats::mean(&v))))
        })
        .collect()
}
