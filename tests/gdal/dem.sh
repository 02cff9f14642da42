#!/usr/bin/env bash
# Cross-checks the DEM reader against GDAL and PROJ: GDAL (rasterio's wheels) writes DEMs in every
# supported encoding, and check_dem.py compares them with what examples/dem_probe reads. Pinned tools are
# installed when missing. Run from anywhere: bash tests/gdal/dem.sh
set -euo pipefail
cd "$(dirname "$0")/../.."
want='numpy==2.4.6 rasterio==1.4.4 pyproj==3.7.2'
if ! python3 -c 'import numpy, rasterio, pyproj, sys; sys.exit(not (numpy.__version__ == "2.4.6" and rasterio.__version__ == "1.4.4" and pyproj.__version__ == "3.7.2"))' 2>/dev/null; then
  # shellcheck disable=SC2086
  python3 -m pip install --quiet $want
fi
cargo build --release --locked --example dem_probe
python3 tests/gdal/check_dem.py target/release/examples/dem_probe
