//! The `uavplan plan` and `uavplan algorithms` subcommands (the service lives in [`crate::api`]),
//! and how every subcommand writes to stdout: through [`emit`] or `writeln!` on a locked stdout, so
//! that a reader that goes away (`uavplan openapi | head`) ends the command quietly instead of a panic.

use indicatif::{ProgressBar, ProgressDrawTarget, ProgressStyle};
use std::io::{IsTerminal, Write};
use std::sync::atomic::AtomicBool;
use uavplan_optim::{Algorithm, Snapshot};
use uavplan_planner::plan::{plan, PlanResult};
use uavplan_planner::scenario::{parse_request, Limits, PipelineDto, PlannerDto};

/// Why a subcommand stopped before its end.
#[derive(Debug)]
pub enum Failure {
    /// Standard output was closed by its reader (`| head`): stop quietly, exit 0.
    ClosedPipe,
    /// Anything else: printed as `error: …`.
    Error(String),
}

impl From<std::io::Error> for Failure {
    fn from(e: std::io::Error) -> Self {
        if e.kind() == std::io::ErrorKind::BrokenPipe {
            Failure::ClosedPipe
        } else {
            Failure::Error(e.to_string())
        }
    }
}

impl From<String> for Failure {
    fn from(e: String) -> Self {
        Failure::Error(e)
    }
}

/// Writes `text` to stdout and flushes it.
pub fn emit(text: &str) -> Result<(), Failure> {
    let mut out = std::io::stdout().lock();
    out.write_all(text.as_bytes())?;
    out.flush()?;
    Ok(())
}

/// Options of `uavplan plan`.
#[derive(Clone, Debug, clap::Args)]
pub struct PlanArgs {
    /// Scenario / request JSON file (e.g. examples/scenarios/paper-s1.json).
    pub scenario: std::path::PathBuf,
    /// Algorithm (see `uavplan algorithms`).
    #[arg(long)]
    pub algorithm: Option<String>,
    /// Population size.
    #[arg(long)]
    pub population: Option<u64>,
    /// Iterations.
    #[arg(long)]
    pub iterations: Option<u64>,
    /// Seed of the first run (run k uses seed + k).
    #[arg(long)]
    pub seed: Option<u64>,
    /// Independent runs.
    #[arg(long, default_value_t = 1)]
    pub runs: u64,
    /// Intermediate control points.
    #[arg(long)]
    pub control_points: Option<u64>,
    /// Pipeline: default or paper.
    #[arg(long, value_parser = ["default", "paper"])]
    pub pipeline: Option<String>,
    /// Evaluation budget.
    #[arg(long)]
    pub max_evaluations: Option<u64>,
    /// Print one JSON object per run (with waypoints) instead of text.
    #[arg(long)]
    pub json: bool,
    /// No progress bar (it is drawn on stderr only when stderr is a terminal).
    #[arg(long, short)]
    pub quiet: bool,
    /// A DEM file (GeoTIFF or Esri ASCII grid) to plan over instead of the scenario's terrain;
    /// mission points may then be `{"lon", "lat", "alt_m" | "agl_m"}`.
    #[arg(long)]
    pub terrain: Option<std::path::PathBuf>,
    /// CRS of an Esri ASCII grid given with `--terrain` (`EPSG:NNNN`).
    #[arg(long, requires = "terrain")]
    pub crs: Option<String>,
}

/// A DEM file given to the CLI, read once, as the terrain of any `stored` id.
struct FileTerrain {
    dem: uavplan_core::dem::Dem,
    top: f64,
    cache: std::cell::RefCell<Option<(Option<f64>, std::sync::Arc<uavplan_core::terrain::Raster>)>>,
}

impl FileTerrain {
    fn read(path: &std::path::Path, crs: Option<&str>) -> Result<Self, String> {
        let bytes = std::fs::read(path).map_err(|e| format!("{}: {e}", path.display()))?;
        let crs = crs
            .map(uavplan_core::dem::Crs::parse)
            .transpose()
            .map_err(|e| format!("--crs: {e}"))?;
        let opts = uavplan_core::dem::ReadOptions {
            crs,
            ..Default::default()
        };
        let dem = uavplan_core::dem::read_dem(&bytes, &opts)
            .map_err(|e| format!("{}: {e}", path.display()))?;
        let top = dem.height_range()[1];
        Ok(Self {
            dem,
            top,
            cache: Default::default(),
        })
    }
}

impl uavplan_planner::scenario::TerrainLookup for FileTerrain {
    fn raster(
        &self,
        _id: &str,
        max_altitude_m: Option<f64>,
    ) -> Result<std::sync::Arc<uavplan_core::terrain::Raster>, String> {
        if let Some((top, r)) = &*self.cache.borrow() {
            if *top == max_altitude_m {
                return Ok(r.clone());
            }
        }
        let ceiling = max_altitude_m.unwrap_or(self.top + crate::api::terrains::DEFAULT_HEADROOM_M);
        let r = std::sync::Arc::new(
            uavplan_core::terrain::Raster::new(self.dem.clone(), ceiling)
                .map_err(|e| e.to_string())?,
        );
        *self.cache.borrow_mut() = Some((max_altitude_m, r.clone()));
        Ok(r)
    }
}

/// `uavplan terrain info FILE`: the metadata the service would store for the file, as JSON.
pub fn terrain_info(path: &std::path::Path, crs: Option<&str>) -> Result<i32, Failure> {
    let t = FileTerrain::read(path, crs)?;
    let raster = uavplan_planner::scenario::TerrainLookup::raster(&t, "", None)?;
    let text = serde_json::to_string_pretty(raster.metadata()).map_err(|e| e.to_string())?;
    emit(&format!("{text}\n"))?;
    Ok(0)
}

/// The progress bar of one run: drawn on stderr when it is a terminal and `--quiet` is off, else
/// hidden (indicatif then draws nothing).
fn progress_bar(a: &PlanArgs, run: u64) -> ProgressBar {
    let visible = !a.quiet && std::io::stderr().is_terminal();
    let target = if visible {
        ProgressDrawTarget::stderr()
    } else {
        ProgressDrawTarget::hidden()
    };
    let bar = ProgressBar::with_draw_target(None, target);
    let style = ProgressStyle::with_template(
        "run {prefix} [{bar:30}] {pos}/{len} iterations, {msg} ({elapsed})",
    )
    .map(|s| s.progress_chars("=> "))
    .unwrap_or_else(|_| ProgressStyle::default_bar());
    bar.set_style(style);
    bar.set_prefix(format!("{}/{}", run + 1, a.runs.max(1)));
    bar
}

/// Runs `uavplan plan`; returns the process exit code.
pub fn plan_command(a: &PlanArgs) -> Result<i32, Failure> {
    let text = std::fs::read_to_string(&a.scenario)
        .map_err(|e| format!("{}: {e}", a.scenario.display()))?;
    let mut req = parse_request(&text).map_err(|e| format!("{}: {e}", a.scenario.display()))?;
    let file = a
        .terrain
        .as_deref()
        .map(|p| FileTerrain::read(p, a.crs.as_deref()))
        .transpose()?;
    if file.is_some()
        && !matches!(
            req.terrain,
            uavplan_planner::scenario::TerrainDto::Stored { .. }
        )
    {
        req.terrain = uavplan_planner::scenario::TerrainDto::Stored {
            id: "cli".into(),
            max_altitude_m: None,
        };
    }
    let lookup: &dyn uavplan_planner::scenario::TerrainLookup = match &file {
        Some(f) => f,
        None => &uavplan_planner::scenario::NoStoredTerrains,
    };
    let mut p = req.planner.clone().unwrap_or_default();
    let over = PlannerDto {
        algorithm: a.algorithm.clone().or(p.algorithm.take()),
        population: a.population.or(p.population),
        iterations: a.iterations.or(p.iterations),
        control_points: a.control_points.or(p.control_points),
        max_evaluations: a.max_evaluations.or(p.max_evaluations),
        pipeline: match a.pipeline.as_deref() {
            Some("paper") => Some(PipelineDto::Paper),
            Some(_) => Some(PipelineDto::Default),
            None => p.pipeline,
        },
        ..p
    };
    let base_seed = a
        .seed
        .or(over.seed)
        .unwrap_or(uavplan_planner::scenario::DEFAULT_SEED);
    let mut lengths = Vec::new();
    let mut feasible = 0;
    for k in 0..a.runs.max(1) {
        req.planner = Some(PlannerDto {
            seed: Some(base_seed + k),
            ..over.clone()
        });
        let spec = req
            .into_spec_with(&Limits::default(), lookup)
            .map_err(|r| {
                r.errors
                    .iter()
                    .map(|e| format!("{}: {}", e.pointer, e.detail))
                    .collect::<Vec<_>>()
                    .join("\n")
            })?;
        let bar = progress_bar(a, k);
        let mut observe = |s: &Snapshot<'_>| {
            bar.set_length(s.max_iters);
            bar.set_position(s.iter);
            bar.set_message(format!("best cost {:.1}", s.best_cost));
        };
        let r = plan(&spec, &mut observe, &AtomicBool::new(false));
        bar.finish_and_clear();
        if r.feasible {
            feasible += 1;
            lengths.push(r.length_m);
        }
        if a.json {
            let line = serde_json::to_string(&r).map_err(|e| e.to_string())?;
            emit(&format!("{line}\n"))?;
        } else {
            emit(&run_line(&r))?;
        }
    }
    if a.runs > 1 && !a.json {
        lengths.sort_by(f64::total_cmp);
        let q = |f: f64| {
            lengths
                .get(((lengths.len() as f64 - 1.0) * f).round() as usize)
                .copied()
                .unwrap_or(f64::NAN)
        };
        emit(&format!(
            "summary: {feasible}/{} feasible; length best {:.3} median {:.3} worst {:.3}\n",
            a.runs,
            q(0.0),
            q(0.5),
            q(1.0)
        ))?;
    }
    Ok(0)
}

fn run_line(r: &PlanResult) -> String {
    format!(
        "{} seed {}: feasible {} length {:.3} m (straight {:.3}) min clearance {:.3} m | cost total {:.3} = length {:.3} + terrain {:.3} + boundary {:.3} + energy {:.3} | energy {:.1} Wh ({:.0} J: cruise {:.0}, vertical {:.0}, climb {:.0}), flight {:.1} s | evals {} | {:.1} ms | chosen {}",
        r.algorithm, r.seed, r.feasible, r.length_m, r.straight_line_m, r.min_clearance_m, r.cost.total, r.cost.length, r.cost.terrain, r.cost.boundary, r.cost.energy,
        r.energy.total_wh, r.energy.total_j, r.energy.cruise_j, r.energy.vertical_j, r.energy.climb_j, r.energy.flight_time_s, r.evaluations, r.elapsed_ms, r.chosen
    ) + "\n"
}

/// Prints `uavplan algorithms`.
pub fn algorithms_command() -> Result<(), Failure> {
    let mut out = std::io::stdout().lock();
    for a in Algorithm::ALL {
        writeln!(out, "{:<7} {}", a.name(), a.summary())?;
        for p in a.params() {
            let range = match p.kind {
                uavplan_optim::params::Kind::Number { min, max } => {
                    format!("number in [{min}, {max}]")
                }
                uavplan_optim::params::Kind::Integer { min, max } => {
                    format!("integer in [{min}, {max}]")
                }
                uavplan_optim::params::Kind::Bool => "bool".into(),
                uavplan_optim::params::Kind::Choice { values } => format!("one of {values:?}"),
            };
            writeln!(
                out,
                "    {:<20} default {:<10} {:<26} {}",
                p.name,
                serde_json::to_string(&p.default).unwrap_or_default(),
                range,
                p.description
            )?;
        }
    }
    out.flush()?;
    Ok(())
}
