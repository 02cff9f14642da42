//! `uavplan bench --dem FILE`: the real-terrain benchmarks of docs/benchmarks.md. Upload + parse
//! is [`Terrains::upload`] on a fresh in-memory store each run (content hash, GeoTIFF decoding,
//! raster and metadata, the store's copy; HTTP transfer excluded); the plan is the default pipeline
//! (seed 1) over the uploaded raster from 10 % / 10 % to 90 % / 85 % of its extent, 20 m and 25 m
//! above the ground, 15 m clearance, as the service runs it (fast field included, parse excluded).
//! Wall time min and median, and this thread's mean CPU time (the machine is shared: the wall
//! clock also measures the neighbours).

use super::{median, thread_cpu_ms};
use crate::api::terrains::{memory::Memory, TenantTerrains, Terrains, UploadLimits};
use std::fmt::Write;
use std::path::Path;
use std::sync::atomic::AtomicBool;
use std::sync::Arc;
use std::time::Instant;
use uavplan_core::terrain::Terrain;
use uavplan_optim::NoObserver;
use uavplan_planner::plan::{plan, PlanResult};
use uavplan_planner::scenario::{parse_request, Limits, PlanSpec};

/// Wall times (ms) and mean CPU time (ms) of `runs` calls of `f`.
fn timed(runs: usize, mut f: impl FnMut()) -> (Vec<f64>, f64) {
    let cpu0 = thread_cpu_ms();
    let wall = (0..runs.max(1))
        .map(|_| {
            let t = Instant::now();
            f();
            t.elapsed().as_secs_f64() * 1e3
        })
        .collect();
    (wall, (thread_cpu_ms() - cpu0) / runs.max(1) as f64)
}

fn service() -> Terrains {
    let limits = UploadLimits {
        dem: uavplan_core::dem::Limits::default(),
        quota_bytes: 0,
    };
    Terrains::new(Arc::new(Memory::default()), limits, 0)
}

/// The benchmark's plan request over stored terrain `id`.
fn spec(terrains: &Terrains, id: &str) -> Result<PlanSpec, String> {
    let lookup = TenantTerrains {
        terrains,
        owner: Some(""),
    };
    let r = uavplan_planner::scenario::TerrainLookup::raster(&lookup, id, None)?;
    let e = r.extent();
    let point = |fx: f64, fy: f64, agl: f64| {
        let (x, y) = (e.x * fx, e.y * fy);
        [x, y, r.height(x, y) + agl]
    };
    let body = serde_json::json!({
        "name": "bench-dem",
        "terrain": {"kind": "stored", "id": id},
        "mission": {"start": point(0.1, 0.1, 20.0), "goal": point(0.9, 0.85, 25.0),
                    "min_clearance_m": 15.0},
        "planner": {"seed": 1}
    });
    parse_request(&body.to_string())?
        .into_spec_with(&Limits::default(), &lookup)
        .map_err(|r| format!("{:?}", r.errors))
}

/// A fingerprint of the result's waypoints (the bits of every coordinate), to show that a change
/// kept the path of a seed bit for bit.
fn fingerprint(r: &PlanResult) -> String {
    use sha2::Digest;
    let mut h = sha2::Sha256::new();
    for c in r.waypoints.iter().flatten() {
        h.update(c.to_bits().to_le_bytes());
    }
    let d = h.finalize();
    d[..8].iter().map(|b| format!("{b:02x}")).collect()
}

/// Runs the DEM benchmarks on `path` with `runs` repetitions; returns Markdown.
pub fn run(path: &Path, runs: usize) -> Result<String, String> {
    let bytes = std::fs::read(path).map_err(|e| format!("{}: {e}", path.display()))?;
    let mut md = String::new();
    let name = path.file_name().map_or("?".into(), |n| n.to_string_lossy());
    let (mut up, up_cpu) = timed(runs, || {
        std::hint::black_box(service().upload("", &bytes, None).map(|u| u.created).ok());
    });
    let terrains = service();
    let meta = terrains
        .upload("", &bytes, None)
        .map_err(|e| e.to_string())?
        .meta;
    let id = meta["id"].as_str().unwrap_or_default().to_string();
    let sp = spec(&terrains, &id)?;
    let mut last = None;
    let (mut pl, pl_cpu) = timed(runs, || {
        last = Some(plan(&sp, &mut NoObserver, &AtomicBool::new(false)));
    });
    let r = last.ok_or("no run")?;
    let _ = writeln!(
        md,
        "`{name}`: {} × {} nodes, {} bytes, {}\n",
        meta["rows"], meta["cols"], meta["bytes"], meta["crs"]
    );
    let _ = writeln!(
        md,
        "| measurement ({runs} runs) | wall min | wall median | CPU mean |\n|---|---|---|---|"
    );
    // `median` sorts, so the first entry is then the minimum
    let m = median(&mut up);
    let _ = writeln!(
        md,
        "| upload + parse (`Terrains::upload`, memory store) | {:.1} ms | {m:.1} ms | {up_cpu:.0} ms |",
        up[0]
    );
    let m = median(&mut pl);
    let _ = writeln!(
        md,
        "| plan, default pipeline, seed 1 ({} samples, {} evaluations) | {:.1} ms | {m:.1} ms | {pl_cpu:.0} ms |",
        uavplan_core::cost::auto_samples(&sp.terrain, &sp.mission),
        r.evaluations,
        pl[0]
    );
    let _ = writeln!(
        md,
        "\nseed 1: feasible {}, length {:.6} m, waypoints fingerprint {}",
        r.feasible,
        r.length_m,
        fingerprint(&r)
    );
    Ok(md)
}
