//! Any bytes into the DEM readers (GeoTIFF and Esri ASCII detection, decoding, GeoKeys) and, when they
//! read, into the raster terrain: errors are fine, panics and hangs are bugs.
#![no_main]

use libfuzzer_sys::fuzz_target;
use uavplan_core::dem::{read_dem, Limits, ReadOptions};
use uavplan_core::terrain::{Raster, Terrain};

fuzz_target!(|data: &[u8]| {
    let opts = ReadOptions {
        limits: Limits {
            max_terrain_bytes: 1 << 20,
            max_terrain_nodes: 1 << 16,
        },
        crs: None,
    };
    let Ok(dem) = read_dem(data, &opts) else {
        return;
    };
    let Ok(r) = Raster::new(dem, 1000.0) else {
        return;
    };
    let e = r.extent();
    let _ = r.height(e.x / 2.0, e.y / 2.0);
    let _ = r.slope_bound(0.0, 0.0, e.x, e.y);
    let _ = r.nodata_along([0.0, 0.0], [e.x, e.y]);
});
