#!/usr/bin/env bash
# Independent check of plans over GDAL-written DEMs against the real server: check_plan.py uploads a
# UTM Float32 and a lat/lon Int16 DEM (nodata edges), plans with lat/lon agl_m endpoints and checks
# waypoints_wgs84 with its own PROJ + bilinear ground. Pinned tools as in dem.sh.
# Run from anywhere: bash tests/gdal/plan.sh [OUT_DIR] (default target/gdal-plan)
set -euo pipefail
cd "$(dirname "$0")/../.."
out=${1:-target/gdal-plan}
want='numpy==2.4.6 rasterio==1.4.4 pyproj==3.7.2'
if ! python3 -c 'import numpy, rasterio, pyproj, sys; sys.exit(not (numpy.__version__ == "2.4.6" and rasterio.__version__ == "1.4.4" and pyproj.__version__ == "3.7.2"))' 2>/dev/null; then
  # shellcheck disable=SC2086
  python3 -m pip install --quiet $want
fi
cargo build --release --locked --bin uavplan --example dem_probe
# shellcheck source=../lib/serve.sh
source tests/lib/serve.sh
start_server "$out"
python3 tests/gdal/check_plan.py "$BASE" target/release/examples/dem_probe "$out"
