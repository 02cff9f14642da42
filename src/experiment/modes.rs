//! The scenario results of both `cost.collision` modes side by side (`--collision both`).

use super::stats;
use super::summary::Cell;
use std::collections::BTreeMap;
use std::fmt::Write as _;
use uavplan_core::cost::Collision;
use uavplan_optim::Algorithm;

/// One scenario suite's cells: (suite name, mode, cells, algorithms, scenario names).
pub(super) type ModeSuite = (
    String,
    Collision,
    BTreeMap<(String, &'static str), Cell>,
    Vec<Algorithm>,
    Vec<String>,
);

fn mode_name(m: Collision) -> &'static str {
    match m {
        Collision::Samples => "samples",
        Collision::Segments => "segments",
    }
}

/// `k/N (p %)`, the feasible median and the median of all runs (an infeasible run counts as +∞).
fn cell_text(c: Option<&Cell>) -> [String; 3] {
    let Some(c) = c else {
        return ["–".into(), "–".into(), "–".into()];
    };
    let pct = 100.0 * c.feasible as f64 / c.runs.max(1) as f64;
    let med = |v: &[f64]| {
        let m = stats::median(v);
        if m.is_finite() {
            format!("{m:.3}")
        } else {
            "∞".into()
        }
    };
    let feasible_median = if c.values.is_empty() {
        "–".into()
    } else {
        med(&c.values)
    };
    [
        format!("{}/{} ({pct:.0} %)", c.feasible, c.runs),
        feasible_median,
        med(&c.test_values),
    ]
}

/// The Markdown section: per scenario, every algorithm of any suite under each mode.
pub(super) fn side_by_side(suites: &[ModeSuite]) -> String {
    let mut modes: Vec<Collision> = Vec::new();
    for s in suites {
        if !modes.contains(&s.1) {
            modes.push(s.1);
        }
    }
    let mut algs: Vec<Algorithm> = Vec::new();
    for a in suites.iter().flat_map(|s| s.3.iter()) {
        if !algs.contains(a) {
            algs.push(*a);
        }
    }
    let Some(first) = suites.first() else {
        return String::new();
    };
    let mut b = String::from("## Collision modes side by side\n\nThe scenario runs above under `cost.collision = \"samples\"` (the paper's model: terrain and zones checked at the curve samples only) and `\"segments\"` (charged at the deepest point of every segment between samples, on the fast field raised by its measured error). Every run is counted: *feasible* is verified runs / all runs; *median* is over the feasible runs; *median, all* counts an infeasible run as +∞ (∞ when half or more failed).\n\n");
    for p in &first.4 {
        let _ = write!(b, "### {p}\n\n| algorithm |");
        for m in &modes {
            let n = mode_name(*m);
            let _ = write!(b, " {n}: feasible | {n}: median | {n}: median, all |");
        }
        let _ = writeln!(b, "\n|---|{}", "---|---|---|".repeat(modes.len()));
        for a in &algs {
            let _ = write!(b, "| {} |", a.name());
            for m in &modes {
                let c = suites
                    .iter()
                    .filter(|s| s.1 == *m)
                    .find_map(|s| s.2.get(&(p.clone(), a.name())));
                for t in cell_text(c) {
                    let _ = write!(b, " {t} |");
                }
            }
            b.push('\n');
        }
        b.push('\n');
    }
    b
}
