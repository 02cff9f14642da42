//! The paper's printed numbers and the Markdown report that sets ours beside them.
//!
//! Table 6 lost the signs of its exponents in text extraction ("8.63 × 10 1" may be 8.63e1 or
//! 8.63e−1); those are shown as printed with `e?`. Table 7 lost its separators; its rows are quoted.

use super::stats;
use super::suites::Suite;
use super::summary::{sci, Cell};
use std::collections::BTreeMap;
use std::fmt::Write as _;

const ALGS6: [&str; 6] = ["hmsdbo", "acgwo", "dbo", "woa", "coa", "hhwoa"];

/// Table 6 as printed: per function, Min / Mean / Std for HMSDBO, ACGWO, DBO, WOA, COA, HHWOA.
const TABLE6: [[[&str; 6]; 3]; 9] = [
    [
        ["0", "8.63e?1", "3.46e?2", "7.22e?1", "7.95e?1", "2.00e?4"],
        ["0", "1.57e0", "2.72e?1", "1.31e0", "1.85e0", "2.41e?2"],
        ["0", "3.52e?1", "1.95e?1", "5.12e?1", "5.95e?1", "1.02e?2"],
    ],
    [
        ["0", "0", "0", "0", "0", "0"],
        ["0", "7.37e0", "0", "0", "0", "0"],
        ["0", "2.32e?1", "0", "0", "0", "0"],
    ],
    [
        ["0", "0", "0", "0", "0", "0"],
        ["0", "0", "0", "0", "0", "0"],
        ["0", "0", "0", "0", "0", "0"],
    ],
    [
        [
            "1.24e?1", "9.50e?2", "8.98e?1", "3.73e?2", "2.60e?2", "3.38e?1",
        ],
        [
            "3.15e?1", "1.22e?3", "2.20e?2", "7.32e?2", "5.20e?2", "6.98e?1",
        ],
        [
            "9.61e0", "1.75e?2", "8.93e?1", "2.42e?2", "1.49e?2", "1.14e?1",
        ],
    ],
    [
        ["9.98e?1"; 6],
        ["1.56e0", "3.91e0", "1.46e0", "4.69e0", "6.43e0", "2.52e0"],
        ["1.36e0", "3.78e0", "1.81e0", "3.78e0", "5.25e0", "2.76e0"],
    ],
    [
        ["3.00e?4"; 6],
        [
            "3.00e?4", "7.20e?3", "7.00e?4", "1.60e?3", "1.90e?3", "5.00e?4",
        ],
        ["0", "1.26e?2", "4.00e?4", "3.90e?3", "4.00e?3", "5.00e?4"],
    ],
    [
        ["0", "0", "0", "0", "0", "0"],
        ["0", "7.00e?3", "0", "2.38e?2", "0", "0"],
        ["0", "1.23e?2", "0", "9.43e?2", "0", "0"],
    ],
    [
        ["(−)3.86e0"; 6],
        [
            "(−)3.86e0",
            "(−)3.86e0",
            "(−)3.86e0",
            "(−)3.82e0",
            "(−)3.86e0",
            "(−)3.86e0",
        ],
        ["0", "3.70e?3", "2.40e?3", "6.10e?2", "0", "3.70e?3"],
    ],
    [
        [
            "(−)1.24e?4",
            "(−)4.08e?3",
            "(−)1.04e?4",
            "(−)1.26e?4",
            "(−)8.36e?3",
            "(−)1.26e?4",
        ],
        [
            "(−)9.15e?3",
            "(−)3.19e?3",
            "(−)7.61e?3",
            "(−)9.39e?3",
            "(−)6.85e?3",
            "(−)8.83e?3",
        ],
        [
            "1.08e?3", "1.39e?2", "9.40e?2", "1.43e?3", "1.31e?3", "1.28e?3",
        ],
    ],
];

/// Table 7 rows as extracted (HMSDBO vs ACGWO, DBO, WOA, COA, HHWOA).
const TABLE7: [&str; 9] = [
    "3.0199 × 10 11 · 2.4386 × 10 9 · 3.0199 × 10 11 · 3.0199 × 10 11 · 3.0199 × 10 11",
    "1.2108 × 10 12 10.005611",
    "1.2118 × 10 12 1 9.8399 × 10 13 11",
    "3.0199 × 10 11 · 3.0199 × 10 11 · 3.0199 × 10 11 · 3.0199 × 10 11 · 3.9881 × 10 4",
    "0.0303 · 1.6813 × 10 4 · 3.0199 × 10 11 · 4.9818 × 10 4 · 3.0199 × 10 11",
    "3.0199 × 10 11 · 1.2057 × 10 10 · 3.0199 × 10 11 · 3.0199 × 10 11 · 2.7184 × 10 11",
    "0.00560.33370.041911",
    "1.2118 × 10 12 · 1.2118 × 10 12 · 1.2118 × 10 12 · 1.4298 × 10 5 · 1.2118 × 10 12",
    "2.2608 × 10 11 · 0.04700.0154 · 5.1054 × 10 6 · 0.0777",
];

/// §5.3: the paper's best ("optimal") path values, where printed, and its "reduction in path length"
/// of HMSDBO against each baseline (%), in the order ACGWO, DBO, WOA, COA, HHWOA.
fn paper_scenario(name: &str) -> Option<([Option<f64>; 6], [f64; 5])> {
    match name {
        "paper-s1" => Some((
            [
                Some(160.914),
                Some(163.64),
                Some(161.103),
                Some(161.261),
                Some(161.058),
                Some(161.298),
            ],
            [1.67, 0.12, 0.21, 0.09, 0.24],
        )),
        "paper-s2" => Some((
            [
                Some(409.897),
                Some(1226.2),
                Some(456.981),
                Some(475.416),
                Some(416.386),
                Some(420.386),
            ],
            [67.6, 10.3, 13.8, 1.56, 2.48],
        )),
        "paper-s3" => Some((
            [Some(660.625), None, None, None, None, None],
            [26.91, 3.19, 30.53, 6.68, 6.36],
        )),
        "paper-s4" => Some((
            [Some(1227.75), None, None, None, None, None],
            [14.44, 17.9, 35.25, 24.01, 7.71],
        )),
        _ => None,
    }
}

/// The paper's overall "reduction in path length" (conclusions), ACGWO, DBO, WOA, COA, HHWOA.
const PAPER_OVERALL: [f64; 5] = [21.3, 7.88, 19.95, 8.09, 4.2];

/// The report under construction.
pub struct Report {
    head: String,
    body: String,
    facts: Vec<String>,
}

fn f3(v: f64) -> String {
    if v.is_finite() {
        format!("{v:.3}")
    } else {
        "–".into()
    }
}

impl Report {
    pub(super) fn new(cmd: &str, compute_s: f64, threads: usize, runs: usize) -> Self {
        let mut head = String::new();
        let _ = writeln!(
            head,
            "# Results: the paper's experiments under this implementation\n"
        );
        let _ = writeln!(head, "Generated by `{cmd}` ({runs} runs on {threads} threads, {compute_s:.1} s of computation). Every number below comes from that run; re-running the command reproduces every CSV value exactly (wall times are only in `runs.jsonl`).\n");
        let _ = writeln!(head, "Protocol: population 30; iterations as in the command (the paper: 200); independent runs with seeds 1, 2, …; scenario runs use `pipeline: \"paper\"` (the algorithm alone, 3 control points, clamped cubic B-spline) and are judged by the **verified** length of the returned polyline: a run is feasible only when the verifier proves the polyline clear of the exact terrain, and infeasible runs rank last in the rank-sum test. ACGWO and HHWOA are reconstructions (the paper's refs. 20 and 22 could not be identified). HMSDBO uses the inverted rank weight (docs/algorithms.md, A-1).\n");
        let _ = writeln!(head, "**Our scenario peaks are generated** (the paper does not publish them), so absolute lengths are not comparable: compare the ratios to the straight-line distance.\n");
        Self {
            head,
            body: String::new(),
            facts: Vec::new(),
        }
    }

    pub(super) fn suite(
        &mut self,
        s: &Suite,
        m: &BTreeMap<(String, &'static str), Cell>,
        problems: &[String],
        straight: &BTreeMap<String, f64>,
        figs: &str,
    ) {
        let (suite, functions, algs) = (s.name.as_str(), s.functions, &s.algs[..]);
        let b = &mut self.body;
        let _ = writeln!(b, "## Suite `{suite}`\n");
        let pcol = |a: &str| ALGS6.iter().position(|x| *x == a);
        for p in problems {
            let reference = m.get(&(p.clone(), "hmsdbo"));
            if functions {
                let fi = ["F1", "F2", "F3", "F4", "F5", "F6", "F7", "F8", "F9"]
                    .iter()
                    .position(|f| f == p);
                let _ = writeln!(b, "### {p}\n\n| algorithm | min | mean | std | p vs HMSDBO | paper min | paper mean | paper std |\n|---|---|---|---|---|---|---|---|");
                let mut best_mean: Option<(&str, f64)> = None;
                for a in algs {
                    let Some(c) = m.get(&(p.clone(), a.name())) else {
                        continue;
                    };
                    let min = c.values.iter().copied().fold(f64::INFINITY, f64::min);
                    let mean = stats::mean(&c.values);
                    if best_mean.is_none_or(|(_, v)| mean < v) {
                        best_mean = Some((a.name(), mean));
                    }
                    let pv = match reference {
                        Some(r) if a.name() != "hmsdbo" => {
                            sci(stats::rank_sum_p(&r.test_values, &c.test_values))
                        }
                        _ => "–".into(),
                    };
                    let paper = match (fi, pcol(a.name())) {
                        (Some(f), Some(k)) => {
                            [TABLE6[f][0][k], TABLE6[f][1][k], TABLE6[f][2][k]].map(String::from)
                        }
                        _ => ["–".into(), "–".into(), "–".into()],
                    };
                    let _ = writeln!(
                        b,
                        "| {} | {} | {} | {} | {pv} | {} | {} | {} |",
                        a.name(),
                        sci(min),
                        sci(mean),
                        sci(stats::std(&c.values)),
                        paper[0],
                        paper[1],
                        paper[2]
                    );
                }
                if let (Some(f), true) = (fi, suite == "functions") {
                    let _ = writeln!(b, "\nPaper Table 7 row (p of HMSDBO vs ACGWO, DBO, WOA, COA, HHWOA, as extracted): `{}`", TABLE7[f]);
                }
                let _ = writeln!(
                    b,
                    "\n![{p} convergence]({figs}/{suite}_{p}_convergence.svg)\n"
                );
                if let (Some((w, _)), Some(r)) = (best_mean, reference) {
                    let hm = stats::mean(&r.values);
                    let tie = algs
                        .iter()
                        .filter(|a| {
                            m.get(&(p.clone(), a.name()))
                                .is_some_and(|c| stats::mean(&c.values) == hm)
                        })
                        .count();
                    self.facts.push(
                        if w == "hmsdbo" || tie > 1 && stats::mean(&m[&(p.clone(), w)].values) == hm
                        {
                            format!(
                                "`{suite}` {p}: HMSDBO has the lowest mean{}",
                                if tie > 1 {
                                    format!(" (tied with {} others)", tie - 1)
                                } else {
                                    String::new()
                                }
                            )
                        } else {
                            format!(
                                "`{suite}` {p}: the lowest mean is {w}'s ({}), not HMSDBO's ({})",
                                sci(stats::mean(&m[&(p.clone(), w)].values)),
                                sci(hm)
                            )
                        },
                    );
                }
            } else {
                let sl = straight.get(p).copied().unwrap_or(f64::NAN);
                let paper = paper_scenario(p);
                let _ = writeln!(b, "### {p} (straight line {sl:.3} m)\n\n| algorithm | feasible | best | mean | median | worst | std | best / straight | p vs HMSDBO | HMSDBO reduction vs it (best, median) | paper best | paper best / straight | paper reduction |\n|---|---|---|---|---|---|---|---|---|---|---|---|---|");
                let mut medians: Vec<(&str, f64)> = Vec::new();
                for a in algs {
                    let Some(c) = m.get(&(p.clone(), a.name())) else {
                        continue;
                    };
                    let best = c.values.iter().copied().fold(f64::INFINITY, f64::min);
                    let worst = c.values.iter().copied().fold(f64::NEG_INFINITY, f64::max);
                    let med = stats::median(&c.values);
                    medians.push((
                        a.name(),
                        if c.values.is_empty() {
                            f64::INFINITY
                        } else {
                            med
                        },
                    ));
                    let (pv, red) = match reference {
                        Some(r) if a.name() != "hmsdbo" => {
                            let rb = r.values.iter().copied().fold(f64::INFINITY, f64::min);
                            let rm = stats::median(&r.values);
                            (
                                sci(stats::rank_sum_p(&r.test_values, &c.test_values)),
                                format!(
                                    "{:+.2} %, {:+.2} %",
                                    (best - rb) / best * 100.0,
                                    (med - rm) / med * 100.0
                                ),
                            )
                        }
                        _ => ("–".into(), "–".into()),
                    };
                    let (pb, pr) = match (paper, pcol(a.name())) {
                        (Some((v, r)), Some(k)) => (
                            v[k],
                            if k > 0 {
                                format!("{:.2} %", r[k - 1])
                            } else {
                                "–".into()
                            },
                        ),
                        _ => (None, "–".into()),
                    };
                    let _ = writeln!(
                        b,
                        "| {} | {}/{} | {} | {} | {} | {} | {} | {} | {pv} | {red} | {} | {} | {pr} |",
                        a.name(),
                        c.feasible,
                        c.runs,
                        f3(best),
                        f3(stats::mean(&c.values)),
                        f3(med),
                        f3(worst),
                        f3(stats::std(&c.values)),
                        if best.is_finite() { format!("{:.4}", best / sl) } else { "–".into() },
                        pb.map_or("–".into(), f3),
                        pb.map_or("–".into(), |v| format!("{:.4}", v / sl)),
                    );
                }
                let _ = writeln!(b, "\n![{p} box plot]({figs}/{suite}_{p}_box.svg)\n![{p} convergence]({figs}/{suite}_{p}_convergence.svg)\n![{p} top view]({figs}/{suite}_{p}_top.svg)\n![{p} profile]({figs}/{suite}_{p}_profile.svg)\n");
                medians.sort_by(|x, y| x.1.total_cmp(&y.1));
                if let Some(rank) = medians.iter().position(|x| x.0 == "hmsdbo") {
                    let order: Vec<String> = medians
                        .iter()
                        .map(|(n, v)| format!("{n} {}", f3(*v)))
                        .collect();
                    self.facts.push(format!("`{suite}` {p}: HMSDBO's median verified length ranks {} of {} (medians: {})", rank + 1, medians.len(), order.join(" < ")));
                }
            }
        }
        if !functions {
            // Our counterpart of the paper's overall figure: the mean over scenarios of HMSDBO's
            // per-scenario best-length reduction against each algorithm.
            let mut row = Vec::new();
            for a in algs.iter().filter(|a| a.name() != "hmsdbo") {
                let red: Vec<f64> = problems
                    .iter()
                    .filter_map(|p| {
                        let (r, c) = (
                            m.get(&(p.clone(), "hmsdbo"))?,
                            m.get(&(p.clone(), a.name()))?,
                        );
                        let (rb, cb) = (
                            r.values.iter().copied().fold(f64::INFINITY, f64::min),
                            c.values.iter().copied().fold(f64::INFINITY, f64::min),
                        );
                        (rb.is_finite() && cb.is_finite()).then(|| (cb - rb) / cb * 100.0)
                    })
                    .collect();
                let paper = ALGS6
                    .iter()
                    .position(|x| *x == a.name())
                    .filter(|k| *k > 0)
                    .map(|k| format!(" (paper: {} %)", PAPER_OVERALL[k - 1]))
                    .unwrap_or_default();
                row.push(format!("{} {:+.2} %{paper}", a.name(), stats::mean(&red)));
            }
            let _ = writeln!(b, "HMSDBO's reduction in best path length against each algorithm, mean over the scenarios above: {}.\n", row.join("; "));
        }
        if !functions && suite == "scenarios" {
            let _ = writeln!(b, "The paper's overall reductions (conclusions; its aggregation over scenarios is not stated): ACGWO {} %, DBO {} %, WOA {} %, COA {} %, HHWOA {} %. The mean of its printed per-scenario reductions is ACGWO {:.2} %, so the overall figures are not that mean.\n", PAPER_OVERALL[0], PAPER_OVERALL[1], PAPER_OVERALL[2], PAPER_OVERALL[3], PAPER_OVERALL[4], (1.67 + 67.6 + 26.91 + 14.44) / 4.0);
        }
    }

    /// Adds a section of its own after the suites.
    pub(super) fn append(&mut self, section: &str) {
        self.body.push_str(section);
    }

    pub(super) fn finish(self) -> String {
        let mut s = self.head;
        s.push_str(&self.body);
        let _ = writeln!(s, "## Discussion\n\nFacts computed from this run:\n");
        for f in &self.facts {
            let _ = writeln!(s, "- {f}");
        }
        let _ = writeln!(
            s,
            "\nWhy our numbers can differ from the paper's, whatever the facts above say:\n\n\
- **Terrain.** Our four scenarios use generated peaks with the paper's box sizes, peak counts, starts and goals; the paper's peaks are unpublished, so only ratios to the straight line are comparable, and even those depend on how many peaks block the line.\n\
- **Verified feasibility.** The paper reports the objective's value on a sampled curve. We report the verified length of the flown polyline and count a run as a failure when it dips into the exact terrain between samples, which strong optimizers learn to do (docs/algorithms.md). The paper's success rates are not printed.\n\
- **Reconstructions and readings.** ACGWO and HHWOA are reconstructions; DBO follows its authors' code with the paper's Table 4 parameters; HMSDBO uses readings chosen by measurement (docs/algorithms.md). Any of these can move the ranking.\n\
- **Functions.** Table 6 lost its exponent signs and Table 7 its separators in extraction; where the magnitudes are readable (F2, F3, F7 at 0; F5 ≈ 0.998; F6 ≈ 3.07e−4; F8 ≈ −3.86; F9 ≈ −1.2e4) compare them with ours directly.\n"
        );
        s
    }
}
