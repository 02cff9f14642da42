#!/usr/bin/env bash
# A real client accepts the service: openapi/openapi.json is validated with openapi-spec-validator,
# a Python client is generated from it with openapi-python-client (any generator warning fails the
# run, so no endpoint or response is dropped), and tests/clients/test_generated_client.py drives that
# client against the real server: submit examples/scenarios/farm-grid.json with `wait`, read the job,
# download its GeoJSON, and read a 422 problem through the generated models.
#
#   bash tests/clients/generated_client.sh
#
# The tools come from PyPI at the pinned versions, in a virtualenv under target/ so that they do not
# disturb the system's Python packages. The server is target/release/uavplan (built if missing).
set -euo pipefail
cd "$(dirname "$0")/../.."

VALIDATOR=0.9.0
GENERATOR=0.29.1
GEOJSON=3.3.0 # checks the exported GeoJSON
OUT=target/clients
VENV=$OUT/venv
mkdir -p "$OUT"
[[ -x "$VENV/bin/python" ]] || python3 -m venv "$VENV"
PINS=("openapi-spec-validator==$VALIDATOR" "openapi-python-client==$GENERATOR" "geojson==$GEOJSON")
if ! "$VENV/bin/python" - "${PINS[@]}" <<'PY' 2>/dev/null; then
import sys
from importlib.metadata import version
sys.exit(any(version(n) != v for n, v in (p.split("==") for p in sys.argv[1:])))
PY
  "$VENV/bin/python" -m pip install --quiet --disable-pip-version-check "${PINS[@]}"
fi
export PATH="$PWD/$VENV/bin:$PATH" # the generator runs ruff (one of its dependencies) from PATH

echo "-- openapi-spec-validator $VALIDATOR"
python -m openapi_spec_validator --validation-errors all openapi/openapi.json

echo "-- openapi-python-client $GENERATOR with no configuration at all (warnings fail)"
rm -rf "$OUT/bare_client"
openapi-python-client generate --path openapi/openapi.json --meta none --overwrite \
  --output-path "$OUT/bare_client" --fail-on-warning

echo "-- openapi-python-client $GENERATOR (warnings fail)"
rm -rf "$OUT/uavplan_client"
openapi-python-client generate --path openapi/openapi.json --meta none --overwrite \
  --config tests/clients/openapi-python-client.yaml --output-path "$OUT/uavplan_client" \
  --fail-on-warning

source tests/lib/serve.sh
start_server "$OUT"

echo "-- the generated client against $BASE"
UAVPLAN_BASE="$BASE" UAVPLAN_CLIENT_DIR="$OUT" \
  python -m unittest -v tests/clients/test_generated_client.py
kill -0 $SERVER
echo "generated client: spec valid, every operation generated, farm-grid planned and exported"
