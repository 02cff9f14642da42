//! Diagnostic probe of the DEM reader, for tests/gdal/: prints JSON with the file's metadata, the
//! time to parse it, optionally every height as read, and the ground model at given points.
//!
//! `cargo run --release --example dem_probe -- FILE [--crs EPSG:N] [--points POINTS.json]
//! [--heights] [--repeat N]`. POINTS.json: `{"crs": [[x, y], …], "wgs84": [[lat, lon], …],
//! "local": [[x, y], …]}` (every key optional); each point's height is the bilinear ground model,
//! `null` over nodata or outside; `local_of_wgs84` gives the planning-frame coordinates of the WGS 84
//! points. With `--repeat N` it also times the pieces (TIFF decoding, hashing) and reports CPU time.

use std::time::Instant;

use serde_json::{json, Value};
use uavplan_core::dem::{read_dem, Crs, ReadOptions};
use uavplan_core::terrain::{Raster, Terrain};

fn arg(args: &[String], name: &str) -> Option<String> {
    args.iter()
        .position(|a| a == name)
        .and_then(|i| args.get(i + 1).cloned())
}

/// Wall time of the pieces of a GeoTIFF parse: TIFF decoding alone and hashing alone (ms).
fn pieces(bytes: &[u8]) -> Value {
    use sha2::Digest;
    let t = Instant::now();
    let _ = sha2::Sha256::digest(bytes);
    let hash_ms = t.elapsed().as_secs_f64() * 1e3;
    let t = Instant::now();
    let decoded = tiff::decoder::Decoder::new(std::io::Cursor::new(bytes))
        .and_then(|mut d| d.read_image())
        .is_ok();
    let decode_ms = t.elapsed().as_secs_f64() * 1e3;
    json!({ "hash_ms": hash_ms, "tiff_decode_ms": decoded.then_some(decode_ms) })
}

fn pairs(v: &Value, key: &str) -> Vec<[f64; 2]> {
    v.get(key)
        .and_then(Value::as_array)
        .map(|a| {
            a.iter()
                .map(|p| [p[0].as_f64().unwrap(), p[1].as_f64().unwrap()])
                .collect()
        })
        .unwrap_or_default()
}

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let args: Vec<String> = std::env::args().collect();
    let file = args
        .get(1)
        .ok_or("usage: dem_probe FILE [--crs EPSG:N] [--points P.json] [--heights] [--repeat N]")?;
    let bytes = std::fs::read(file)?;
    let opts = ReadOptions {
        crs: arg(&args, "--crs").map(|c| Crs::parse(&c)).transpose()?,
        ..Default::default()
    };
    let repeat: usize = arg(&args, "--repeat").map_or(Ok(1), |r| r.parse())?;
    let mut times = Vec::new();
    let mut dem = None;
    let cpu0 = uavplan::bench::thread_cpu_ms();
    for _ in 0..repeat.max(1) {
        let t = Instant::now();
        let d = read_dem(&bytes, &opts);
        times.push(t.elapsed().as_secs_f64() * 1e3);
        dem = Some(d);
    }
    let cpu_mean = (uavplan::bench::thread_cpu_ms() - cpu0) / times.len() as f64;
    times.sort_by(f64::total_cmp);
    let dem = match dem.unwrap() {
        Ok(d) => d,
        Err(e) => {
            println!("{}", json!({ "error": e.to_string() }));
            std::process::exit(2);
        }
    };
    let heights = args.iter().any(|a| a == "--heights").then(|| {
        dem.heights
            .iter()
            .map(|h| if h.is_nan() { Value::Null } else { json!(h) })
            .collect::<Vec<_>>()
    });
    let t = Instant::now();
    let raster = Raster::new(dem, 10_000.0)?;
    let build_ms = t.elapsed().as_secs_f64() * 1e3;
    let points: Value = match arg(&args, "--points") {
        Some(p) => serde_json::from_str(&std::fs::read_to_string(p)?)?,
        None => json!({}),
    };
    let at_crs: Vec<Option<f64>> = pairs(&points, "crs")
        .iter()
        .map(|p| raster.height_at_crs(p[0], p[1]))
        .collect();
    let at_local: Vec<Option<f64>> = pairs(&points, "local")
        .iter()
        .map(|p| (!raster.nodata_at(p[0], p[1])).then(|| raster.height(p[0], p[1])))
        .collect();
    let local_of_wgs84: Vec<Option<[f64; 2]>> = pairs(&points, "wgs84")
        .iter()
        .map(|p| raster.projector().wgs84_to_local(p[0], p[1]))
        .collect();
    let at_wgs84: Vec<Option<f64>> = pairs(&points, "wgs84")
        .iter()
        .map(|p| {
            let l = raster.projector().wgs84_to_local(p[0], p[1])?;
            let c = raster.projector().local_to_crs(l[0], l[1]);
            raster.height_at_crs(c[0], c[1])
        })
        .collect();
    let out = json!({
        "metadata": raster.metadata(),
        "parse_ms": { "min": times[0], "median": times[times.len() / 2], "cpu_mean": cpu_mean },
        "pieces": (repeat > 1).then(|| pieces(&bytes)),
        "build_ms": build_ms,
        "heights": heights,
        "at_crs": at_crs,
        "at_wgs84": at_wgs84,
        "local_of_wgs84": local_of_wgs84,
        "at_local": at_local,
    });
    println!("{out}");
    Ok(())
}
