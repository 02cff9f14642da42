#!/usr/bin/env bash
# Reads the service's GeoJSON and KML exports of plans with no-fly zones, a via point and a coverage
# field with fastkml (KML 2.2 schema validation) and shapely, and compares them with the requests
# (tests/clients/geo_files.py says what is checked). Then proves the coverage keep-off rule with
# shapely on real plans: no spray band (a spray segment buffered by swath/2, flat caps) lies more
# than 0.05 m inside an exclusion or no-fly zone, and coverage.unsprayed_m2 is within 2 % of
# shapely's field − union(bands) (tests/clients/coverage_check.py; its numbers in
# OUT_DIR/coverage_check.json). Last, checks the sorties of spraying jobs (`rate_l_ha`): each within its
# tank, the liquid from the spray segments within 2 %, each sortie's energy by Zeng et al.'s Eq. 12
# from the waypoints, speeds and mass drain within 1 % and within the usable battery, mid-line resumes,
# and the speeds in each sortie's mission files (tests/clients/spray_sorties.py; OUT_DIR/spray_sorties.json).
#
#   bash tests/clients/geo_files.sh [OUT_DIR]     # default OUT_DIR: target/clients
#
# The server runs from target/release/uavplan (built if missing) on a free loopback port with the
# memory store. Installs fastkml, shapely and pyproj from PyPI at the pinned versions. The downloaded
# files are kept in OUT_DIR.
set -euo pipefail
cd "$(dirname "$0")/../.."

OUT=${1:-target/clients}
PINS=("fastkml==1.4.0" "shapely==2.2.0" "pyproj==3.7.2" "pymavlink==2.4.50")
source tests/lib/pins.sh
install_pins "${PINS[@]}"
source tests/lib/serve.sh
start_server "$OUT"

python3 tests/clients/geo_files.py "$BASE" "$OUT"
python3 tests/clients/coverage_check.py "$BASE" "$OUT"
python3 tests/clients/spray_sorties.py "$BASE" "$OUT"
kill -0 $SERVER
