#!/usr/bin/env bash
# Fuzzes the running service against its own OpenAPI document (openapi/openapi.json) with schemathesis:
# every operation, positive and negative examples, and the checks
#   not_a_server_error, status_code_conformance, content_type_conformance, response_schema_conformance
# (no 5xx; every status, content type and body as the spec documents them).
#
#   bash tests/fuzz/schemathesis.sh            # the full run: 200 examples per operation
#   bash tests/fuzz/schemathesis.sh --quick    # the short run .ci/run does: 25 per operation
#
# The server runs from target/release/uavplan (built if missing) with the memory store, a large queue
# and small limits, so that fuzzed valid plans finish in milliseconds and the queue never sheds
# (a 503 would count as a server error). Installs schemathesis from PyPI at the pinned version.
set -euo pipefail
cd "$(dirname "$0")/../.."

EXAMPLES=200
[[ "${1:-}" == "--quick" ]] && EXAMPLES=25
VERSION=4.32.5

if ! python3 -c "import schemathesis, sys; sys.exit(schemathesis.__version__ != '$VERSION')" 2>/dev/null; then
  python3 -m pip install --quiet --disable-pip-version-check "schemathesis==$VERSION"
fi
[[ -x target/release/uavplan ]] || cargo build --release --locked --bin uavplan

PORT=$(python3 -c 'import socket; s=socket.socket(); s.bind(("127.0.0.1",0)); print(s.getsockname()[1])')
BASE="http://127.0.0.1:$PORT"
OUT=target/schemathesis
mkdir -p "$OUT"
UAVPLAN_STORE=memory UAVPLAN_QUEUE_CAPACITY=100000 UAVPLAN_WORKERS=2 UAVPLAN_JOB_TIMEOUT_S=1 \
UAVPLAN_MAX_WAIT_S=2 UAVPLAN_LOG_FILTER=warn \
UAVPLAN_LIMITS__MAX_POPULATION=40 UAVPLAN_LIMITS__MAX_ITERATIONS=100 UAVPLAN_LIMITS__MAX_WORK=200000 \
UAVPLAN_LIMITS__MAX_GRID_CELLS=40000 UAVPLAN_LIMITS__MAX_PEAKS=50 UAVPLAN_LIMITS__MAX_DURATION_S=2 \
  target/release/uavplan serve --bind "127.0.0.1:$PORT" 2>"$OUT/server.log" &
SERVER=$!
trap 'kill $SERVER 2>/dev/null || true' EXIT
for _ in $(seq 100); do
  curl -fs "$BASE/livez" >/dev/null && break
  sleep 0.1
done

CHECKS=not_a_server_error,status_code_conformance,content_type_conformance,response_schema_conformance
run() {
  python3 -m schemathesis.cli "$@" --url "$BASE" --checks "$CHECKS" --phases examples,coverage,fuzzing \
    --max-examples "$EXAMPLES" --seed 20261213 --workers 1 --request-timeout 10 --no-color
}
# Pass 1: every operation, ids as generated (mostly 404s on the job and terrain routes).
run run openapi/openapi.json --report junit --report-dir "$OUT/pass1"
# Pass 2: the job routes on a real finished, geo-referenced job (its event stream replays the
# finished job's events and ends, so it is fuzzed like any other route).
UAVPLAN_FUZZ_ID=$(python3 - "$BASE" <<'PY'
import json, sys, urllib.request
body = json.load(open("examples/scenarios/paper-s1.json"))
body["planner"] = {"iterations": 20, "population": 20}
body["mission"]["origin"] = {"lat": 47.0, "lon": 8.5, "alt_m": 450.0}
req = urllib.request.Request(sys.argv[1] + "/v1/plans?wait=2", json.dumps(body).encode(),
                             {"Content-Type": "application/json"})
job = json.load(urllib.request.urlopen(req))
assert job["status"] == "succeeded", job
print(job["id"])
PY
)
export UAVPLAN_FUZZ_ID
run --config-file tests/fuzz/schemathesis.toml run openapi/openapi.json \
  --include-path-regex '^/v1/plans/\{id\}' --report junit,ndjson --report-dir "$OUT/pass2"
# Pass 3: the terrain routes on a real stored DEM (the README's UTM hill).
UAVPLAN_FUZZ_ID=$(curl -fs --data-binary @examples/terrain/hill-utm32n.asc \
  "$BASE/v1/terrains?crs=EPSG:32632" | python3 -c 'import json, sys; print(json.load(sys.stdin)["id"])')
export UAVPLAN_FUZZ_ID
run --config-file tests/fuzz/schemathesis.toml run openapi/openapi.json \
  --include-path-regex '^/v1/terrains/\{id\}' --report junit,ndjson --report-dir "$OUT/pass3"

# The server must still be up and ready after the run.
curl -fs "$BASE/readyz" >/dev/null
kill -0 $SERVER
echo "schemathesis: no failures (report in $OUT/)"
