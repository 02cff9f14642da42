#!/usr/bin/env bash
# Loads the service's mission exports with parsers nobody here wrote:
#   - `.waypoints` (QGC WPL 110) with pymavlink's MAVWPLoader (ArduPilot's / MAVProxy's reader), for
#     each `?end=none|land|rtl`: item 1 is NAV_TAKEOFF (22), the last item matches `end`, and every
#     waypoint's frame, latitude, longitude and altitude match the job's local waypoints converted by
#     pyproj (PROJ's topocentric conversion), not by our own code;
#   - `.plan` (QGroundControl) for `?firmware=px4|ardupilot`, checked by the rules of QGroundControl's
#     loader (PlanMasterController / MissionController::_loadJsonMissionFileV2 / MissionItem::load /
#     SimpleMissionItem::load), and the same takeoff/waypoints/end content;
#   - the `.plan` `geoFence` of paper-s1-airspace (with an origin) by QGroundControl's fence loaders and,
#     with shapely, against the widened zones; the sprayer commands of coverage-ridge in both files;
#   - coverage-ridge in sorties (600 Wh battery): `sorties.zip` opened with Python's zipfile, every
#     `sortie-k.waypoints` read by pymavlink and every `sortie-k.plan` checked by QGroundControl's rules
#     (one takeoff at the sortie's base, one land where it returns to, its own waypoints and sprays);
#   - the default (0.5 m) files hold planned waypoints only; `tolerance_m=0` files hold every one;
#   - `mission.kmz` (DJI WPML) of survey-ridge and coverage-ridge: zipfile, fastkml (template.kml) and
#     lxml (both files: namespaces, only the WPML element names the DJI specification publishes), the
#     placemarks' lon/lat and heights above take-off, the survey's distance-interval shooting on each
#     imaging run and no action for the spray job (tests/clients/kmz_files.py).
#
#   bash tests/clients/mission_files.sh [OUT_DIR]     # default OUT_DIR: target/clients
#
# The server runs from target/release/uavplan (built if missing) on a free loopback port with the
# memory store, and plans examples/scenarios/farm-grid.json. Installs pymavlink, pyproj, shapely, fastkml and lxml from PyPI
# at the pinned versions. The downloaded files are kept in OUT_DIR.
set -euo pipefail
cd "$(dirname "$0")/../.."

OUT=${1:-target/clients}
PINS=("pymavlink==2.4.50" "pyproj==3.7.2" "shapely==2.2.0" "fastkml==1.4.0" "lxml==6.1.3")
source tests/lib/pins.sh
install_pins "${PINS[@]}"
source tests/lib/serve.sh
start_server "$OUT"

python3 tests/clients/mission_files.py "$BASE" examples/scenarios/farm-grid.json "$OUT"
python3 tests/clients/sortie_files.py "$BASE" "$OUT"
python3 tests/clients/kmz_files.py "$BASE" "$OUT"
kill -0 $SERVER
