"""Writes the DEM files of docs/benchmarks.md's real-terrain section (GDAL via rasterio, pinned as in
tests/gdal/dem.sh): two 2000 × 2000 Float32 DEFLATE GeoTIFFs (UTM 32N, 0.5 m pixels, 256² tiles,
16 MB of samples) — `survey.tif`, rolling hills with 5 cm noise and the floating-point predictor
(what a drone survey DTM looks like; planned over), and `rough.tif`, 3 m noise without a
predictor (the largest file such a raster gives, ~12 MB; upload only).

Usage: python3 benches/dem_files.py OUT_DIR
"""

import os
import sys

import numpy as np
import rasterio
from rasterio.transform import from_origin

out = sys.argv[1]
os.makedirs(out, exist_ok=True)
rng = np.random.default_rng(1)
n = 2000
y, x = np.mgrid[0:n, 0:n]
hills = 800 + 40 * np.sin(x / 70.0) * np.cos(y / 50.0)
files = {
    "survey.tif": (hills + 15 * np.sin((x + 2 * y) / 300.0) + rng.normal(0, 0.05, (n, n)), 3),
    "rough.tif": (hills + rng.normal(0, 3, (n, n)), None),
}
for name, (z, predictor) in files.items():
    profile = dict(driver="GTiff", height=n, width=n, count=1, dtype="float32", crs="EPSG:32632",
                   transform=from_origin(500_000, 5_300_000, 0.5, 0.5), compress="deflate", tiled=True,
                   blockxsize=256, blockysize=256)
    if predictor:
        profile["predictor"] = predictor
    path = os.path.join(out, name)
    with rasterio.open(path, "w", **profile) as d:
        d.write(z.astype("float32"), 1)
    print(f"{path}: {os.path.getsize(path)} bytes")
