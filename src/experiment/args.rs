//! The command line of `uavplan experiment`, the run settings it implies, and the command echoed
//! back in the report.

use std::fmt::Write as _;
use std::path::PathBuf;

/// Options of `uavplan experiment`.
#[derive(Clone, Debug, clap::Args)]
pub struct ExperimentArgs {
    /// `functions` (Tables 6–7), `scenarios` (§5.3), `ablation` (§5.4) or `all`.
    #[arg(long, default_value = "all", value_parser = ["functions", "scenarios", "ablation", "all"])]
    pub suite: String,
    /// Comma-separated algorithms (default: the suite's).
    #[arg(long, value_delimiter = ',')]
    pub algorithms: Vec<String>,
    /// Runs per algorithm and problem (default 30 for functions, 50 for scenarios).
    #[arg(long)]
    pub runs: Option<u64>,
    /// Seed of run 0 (run k uses seed + k).
    #[arg(long, default_value_t = 1)]
    pub seed: u64,
    /// Iterations per run (the paper's T).
    #[arg(long, default_value_t = 200)]
    pub iterations: u64,
    /// Compare at this many evaluations instead of at equal iterations.
    #[arg(long)]
    pub evaluations: Option<u64>,
    /// Extra scenario files for the scenario suites (besides examples/scenarios/paper-s1..s4).
    #[arg(long = "scenario")]
    pub scenarios: Vec<PathBuf>,
    /// Output directory (runs.jsonl, *.csv, figures/, results.md).
    #[arg(long, default_value = "out/experiment")]
    pub out: PathBuf,
    /// Where to write the report (default OUT/results.md); figure links are made relative to it.
    #[arg(long)]
    pub report: Option<PathBuf>,
    /// Smoke-test preset: 3 runs of 30 iterations everywhere.
    #[arg(long)]
    pub quick: bool,
    /// Worker threads (default: the number of cores).
    #[arg(long)]
    pub threads: Option<usize>,
    /// `cost.collision` of the scenario runs: `samples` (the paper's model), `segments`, or `both`
    /// (each scenario suite twice; the second's name ends in `_segments`).
    #[arg(long, default_value = "samples", value_parser = ["samples", "segments", "both"])]
    pub collision: String,
}

/// The run settings every task shares.
pub(super) struct Config {
    pub(super) runs_functions: u64,
    pub(super) runs_scenarios: u64,
    pub(super) iterations: u64,
    pub(super) evaluations: Option<u64>,
    pub(super) seed: u64,
}

impl Config {
    /// The settings of `args`; `--quick` means 3 runs of 30 iterations everywhere.
    pub(super) fn from_args(args: &ExperimentArgs) -> Self {
        Config {
            runs_functions: if args.quick {
                3
            } else {
                args.runs.unwrap_or(30)
            },
            runs_scenarios: if args.quick {
                3
            } else {
                args.runs.unwrap_or(50)
            },
            iterations: if args.quick { 30 } else { args.iterations },
            evaluations: args.evaluations,
            seed: args.seed,
        }
    }

    /// Runs per algorithm on a function (`functions`) or on a scenario.
    pub(super) fn runs(&self, functions: bool) -> u64 {
        if functions {
            self.runs_functions
        } else {
            self.runs_scenarios
        }
    }
}

/// The command that reproduces `a`, options at their defaults left out.
pub(super) fn args_line(a: &ExperimentArgs) -> String {
    let mut s = format!("uavplan experiment --suite {}", a.suite);
    if a.quick {
        s += " --quick";
    }
    if !a.algorithms.is_empty() {
        let _ = write!(s, " --algorithms {}", a.algorithms.join(","));
    }
    if let Some(r) = a.runs {
        let _ = write!(s, " --runs {r}");
    }
    if a.seed != 1 {
        let _ = write!(s, " --seed {}", a.seed);
    }
    if a.iterations != 200 {
        let _ = write!(s, " --iterations {}", a.iterations);
    }
    if let Some(e) = a.evaluations {
        let _ = write!(s, " --evaluations {e}");
    }
    for p in &a.scenarios {
        let _ = write!(s, " --scenario {}", p.display());
    }
    let _ = write!(s, " --out {}", a.out.display());
    if let Some(r) = &a.report {
        let _ = write!(s, " --report {}", r.display());
    }
    if a.collision != "samples" {
        let _ = write!(s, " --collision {}", a.collision);
    }
    s
}
