#!/usr/bin/env bash
# End-to-end browser test of the viewer page in headless Chromium (Debian's `chromium` package):
# load the viewer, run paper-s1, wait for the result, assert that the convergence chart and the top
# view rendered, and save a screenshot; then the same with API keys on (the key in the URL fragment,
# plots fetched with the header, the event stream with ?access_token=).
# Usage: tests/browser/viewer.sh [OUT_DIR] (default target/browser).
set -euo pipefail
cd "$(dirname "$0")/../.."
out=${1:-target/browser}
mkdir -p "$out"
bin=target/release/uavplan
[ -x "$bin" ] || cargo build --release --locked --bin uavplan
port=18765
"$bin" serve --bind 127.0.0.1:$port > "$out/server.log" 2>&1 &
pid=$!
trap 'kill $pid 2>/dev/null || true' EXIT
for _ in $(seq 1 50); do "$bin" healthcheck 127.0.0.1:$port 2>/dev/null && break; sleep 0.1; done
chrome() {
  timeout 120 chromium --headless --no-sandbox --disable-gpu --disable-quic --no-first-run \
    --disable-background-networking --disable-component-update --disable-sync \
    --user-data-dir="$(mktemp -d)" --virtual-time-budget=60000 --window-size=1400,1000 --hide-scrollbars "$@" 2>/dev/null
}
url="http://127.0.0.1:$port/?example=paper-s1&autorun=1"
chrome --dump-dom "$url" > "$out/viewer.html"
fail() { echo "viewer test FAILED: $1"; exit 1; }
grep -q 'data-state="done"' "$out/viewer.html" || fail "the run did not finish (state: $(grep -o 'data-state="[a-z]*"' "$out/viewer.html"))"
points=$(grep -o '<polyline id="curve"[^>]*points="[^"]*"' "$out/viewer.html" | sed 's/.*points="//; s/"$//' | wc -w)
[ "$points" -gt 10 ] || fail "the convergence chart has $points points"
grep -q '<img id="top"[^>]*src="/v1/plans/[^"]*plot.svg?view=top"' "$out/viewer.html" || fail "no top view image"
grep -Eq '<img id="top"[^>]*data-loaded="[1-9][0-9]*"' "$out/viewer.html" || fail "the top view did not render (no natural width)"
grep -q 'verified feasible' "$out/viewer.html" || fail "the result is not reported as verified feasible"
chrome --screenshot="$out/viewer.png" "$url"
[ -s "$out/viewer.png" ] || fail "no screenshot"
echo "viewer test passed: chart with $points points, top view rendered; screenshot $out/viewer.png"

kill $pid; wait $pid 2>/dev/null || true
key=viewer-test-key-0123456789
UAVPLAN_AUTH=api_key UAVPLAN_API_KEYS="viewer:$key" UAVPLAN_STORE=memory \
  "$bin" serve --bind 127.0.0.1:$port > "$out/server-auth.log" 2>&1 &
pid=$!
for _ in $(seq 1 50); do "$bin" healthcheck 127.0.0.1:$port 2>/dev/null && break; sleep 0.1; done
code=$(curl -s -o /dev/null -w '%{http_code}' "http://127.0.0.1:$port/v1/examples")
[ "$code" = 401 ] || fail "with API keys on, /v1/examples without a key answered $code, not 401"
chrome --dump-dom "$url#key=$key" > "$out/viewer-auth.html"
grep -q 'data-state="done"' "$out/viewer-auth.html" || fail "with API keys: the run did not finish (state: $(grep -o 'data-state="[a-z]*"' "$out/viewer-auth.html"))"
grep -Eq '<img id="top"[^>]*data-loaded="[1-9][0-9]*"' "$out/viewer-auth.html" || fail "with API keys: the top view did not render"
echo "viewer test passed with API keys: run finished, plots fetched with the key"
