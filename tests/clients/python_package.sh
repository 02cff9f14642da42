#!/usr/bin/env bash
# The Python client package, clients/python/, as a user gets it: its generated code is what
# openapi/openapi.json generates (clients/python/regenerate.sh --check), `pip install ./clients/python`
# works in a virtualenv of its own, and clients/python/tests/ (pytest, pinned) pass against the real
# server: submit_and_wait, stream_events resumed with Last-Event-ID (after a given id and after cut
# connections), upload_terrain, download_export, the same with an API key on a second server that
# requires one, verify_webhook's vectors, and the package README's example run as written.
#
#   bash tests/clients/python_package.sh
#
# The virtualenv is target/clients-python/venv (created when missing; the package is reinstalled on
# every run). The server is target/release/uavplan (built if missing).
set -euo pipefail
cd "$(dirname "$0")/../.."

PYTEST=9.2.0
OUT=target/clients-python
VENV=$OUT/venv
export PYTHONDONTWRITEBYTECODE=1 # no __pycache__ in the tree

echo "-- the committed client is what openapi/openapi.json generates"
bash clients/python/regenerate.sh --check

echo "-- pip install ./clients/python (and pytest $PYTEST) in $VENV"
mkdir -p "$OUT"
[[ -x "$VENV/bin/python" ]] || python3 -m venv "$VENV"
export PATH="$PWD/$VENV/bin:$PATH"
source tests/lib/pins.sh
install_pins "pytest==$PYTEST"
python -m pip install --quiet --disable-pip-version-check ./clients/python # a directory: always reinstalled

source tests/lib/serve.sh
KEY=pyclient-test-key-0123456789
start_server "$OUT/keys" UAVPLAN_AUTH=api_key UAVPLAN_API_KEYS="pyclient:$KEY"
KEYS_BASE=$BASE KEYS_SERVER=$SERVER
start_server "$OUT/open"
trap 'kill $SERVER $KEYS_SERVER 2>/dev/null || true' EXIT # start_server's trap stops only the last one

echo "-- clients/python/tests against $BASE (and $KEYS_BASE with API keys)"
UAVPLAN_BASE="$BASE" UAVPLAN_KEYS_BASE="$KEYS_BASE" UAVPLAN_TEST_KEY="$KEY" \
  pytest -p no:cacheprovider -q clients/python/tests
kill -0 $SERVER $KEYS_SERVER
echo "python client package: generated code up to date, installed, helpers and README example passed"
