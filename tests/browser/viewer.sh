#!/usr/bin/env bash
# End-to-end browser test of the viewer page in headless Chromium (Debian's `chromium` package):
# 1. before a run (`/?example=paper-s2`): the example is selected, no <img> exists yet (so no broken
#    image icons), the plots show placeholders and the convergence chart already has its axes;
# 2. `/?example=paper-s4&autorun=1` runs that example: the run finishes, the convergence chart has
#    x and y tick labels (distinct) and the returned-path mark, the top view and profile rendered;
#    saves a screenshot;
# 3. the same with API keys on (the key in the URL fragment, plots fetched with the header, the event
#    stream with ?access_token=).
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
    --user-data-dir="$(mktemp -d)" --virtual-time-budget=60000 --window-size=1400,1100 --hide-scrollbars "$@" 2>/dev/null
}
fail() { echo "viewer test FAILED: $1"; exit 1; }
# The text of every <text class="CLASS"> in file $1, one per line.
ticks() { grep -o "<text class=\"$2\"[^>]*>[^<]*</text>" "$1" | sed 's/.*>\([^<]*\)<\/text>/\1/'; }

chrome --dump-dom "http://127.0.0.1:$port/?example=paper-s2" > "$out/viewer-idle.html"
idle="$out/viewer-idle.html"
grep -q 'data-state="ready"' "$idle" || fail "the idle page is not ready"
grep -q 'data-example="paper-s2"' "$idle" || fail "?example=paper-s2 did not select paper-s2"
! sed '/<script>/,/<\/script>/d' "$idle" | grep -q '<img' || fail "an <img> exists before any run (a broken image icon)"
[ "$(grep -c 'class="placeholder"' "$idle")" = 2 ] || fail "the two plot placeholders are missing"
grep -q '<g id="axes"><line' "$idle" || fail "the convergence chart has no axis lines before a run"
grep -q '>iteration</text>' "$idle" || fail "the convergence chart has no x axis title before a run"
echo "viewer test passed: before a run, no images, placeholders, chart axes drawn"

url="http://127.0.0.1:$port/?example=paper-s4&autorun=1"
chrome --dump-dom "$url" > "$out/viewer.html"
page="$out/viewer.html"
grep -q 'data-state="done"' "$page" || fail "the run did not finish (state: $(grep -o 'data-state="[a-z]*"' "$page"))"
grep -q 'paper-s4 — succeeded: verified feasible' "$page" || fail "autorun did not plan paper-s4 to a verified feasible path"
points=$(grep -o '<polyline id="curve"[^>]*points="[^"]*"' "$page" | sed 's/.*points="//; s/"$//' | wc -w)
[ "$points" -gt 10 ] || fail "the convergence chart has $points points"
for axis in xtick ytick; do
  n=$(ticks "$page" $axis | wc -l); u=$(ticks "$page" $axis | sort -u | wc -l)
  [ "$n" -ge 2 ] || fail "the convergence chart has $n $axis labels"
  [ "$n" = "$u" ] || fail "the convergence chart repeats $axis labels: $(ticks "$page" $axis | tr '\n' ' ')"
done
grep -q '<g id="mark"><line[^>]*stroke-dasharray' "$page" || fail "no returned-path mark on the convergence chart"
grep -q 'returned path (polish, dashed)' "$page" || fail "the chart label does not name the returned path"
for view in top profile; do
  grep -q "<img id=\"$view\"[^>]*src=\"/v1/plans/[^\"]*plot.svg?view=$view\"" "$page" || fail "no $view image"
  grep -Eq "<img id=\"$view\"[^>]*data-loaded=\"[1-9][0-9]*\"" "$page" || fail "the $view plot did not render (no natural width)"
done
chrome --screenshot="$out/viewer.png" "$url"
[ -s "$out/viewer.png" ] || fail "no screenshot"
echo "viewer test passed: autorun paper-s4, chart with $points points, ticks and mark, plots rendered; screenshot $out/viewer.png"

kill $pid; wait $pid 2>/dev/null || true
key=viewer-test-key-0123456789
UAVPLAN_AUTH=api_key UAVPLAN_API_KEYS="viewer:$key" UAVPLAN_STORE=memory \
  "$bin" serve --bind 127.0.0.1:$port > "$out/server-auth.log" 2>&1 &
pid=$!
for _ in $(seq 1 50); do "$bin" healthcheck 127.0.0.1:$port 2>/dev/null && break; sleep 0.1; done
code=$(curl -s -o /dev/null -w '%{http_code}' "http://127.0.0.1:$port/v1/examples")
[ "$code" = 401 ] || fail "with API keys on, /v1/examples without a key answered $code, not 401"
chrome --dump-dom "http://127.0.0.1:$port/?example=paper-s1&autorun=1#key=$key" > "$out/viewer-auth.html"
grep -q 'data-state="done"' "$out/viewer-auth.html" || fail "with API keys: the run did not finish (state: $(grep -o 'data-state="[a-z]*"' "$out/viewer-auth.html"))"
grep -Eq '<img id="top"[^>]*data-loaded="[1-9][0-9]*"' "$out/viewer-auth.html" || fail "with API keys: the top view did not render"
echo "viewer test passed with API keys: run finished, plots fetched with the key"
