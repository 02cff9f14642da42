#!/usr/bin/env bash
# End-to-end browser test of the viewer page in headless Chromium (Debian's `chromium` package):
# 1. before a run (`/?example=paper-s2`): the example is selected, no <img> exists yet (so no broken
#    image icons), the plots show placeholders and the convergence chart already has its axes;
# 2. `/?example=paper-s4&autorun=1` runs that example: the run finishes, the convergence chart has
#    x and y tick labels (distinct) and the returned-path mark, the top view and profile rendered;
#    saves a screenshot;
# 3. a DEM: the page uploads an Esri ASCII grid (UTM 32N, a nodata column) given as
#    `?dem=data:…&crs=EPSG:32632`, through the same function as its file input (POST /v1/terrains),
#    shows its contours, writes a `kind: "stored"` request with lat/lon points and plans over it;
#    the path is drawn on the DEM's contours (checked in the top view the page shows) and the
#    profile is in the DEM's vertical datum;
# 4. `?example=coverage-ridge&autorun=1`: the coverage table (covered fraction, AGL band), the top view the
#    page shows draws the field and the spray lines in their own colours over the path (transit legs
#    in the path's colour), the profile shades the spray band; `?example=paper-s1-airspace&autorun=1`
#    the top view draws the zones (outline and hatch); `?example=spray-prescription&autorun=1`: the
#    sorties table has one row per sortie of the job (as fetched with curl), the rates table one per
#    prescription feature, the coverage table the liquid and operation time, and the top view shades
#    the zones by rate and draws each sortie in its own colour;
# 5. the same as 2 with API keys on (the key in the URL fragment, plots fetched with the header, the event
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

python3 - > "$out/dem.asc" <<'EOF'
n = 40
print(f"ncols {n}\nnrows {n}\nxllcorner 462000\nyllcorner 5205000\ncellsize 10\nNODATA_value -9999")
for r in range(n):
    y = (n - 1 - r) - 20
    print(" ".join("-9999" if c == n - 1 else f"{620 + 70 * 2.718281828 ** (-((c - 20) ** 2 + y * y) / 50) + 0.2 * c:.1f}" for c in range(n)))
EOF
dem_url=$(python3 -c 'import base64, sys, urllib.parse; print(urllib.parse.quote("data:text/plain;base64," + base64.b64encode(open(sys.argv[1], "rb").read()).decode(), safe=""))' "$out/dem.asc")
url="http://127.0.0.1:$port/?dem=$dem_url&dem_name=dem.asc&crs=EPSG:32632&autorun=1"
chrome --dump-dom "$url" > "$out/viewer-dem.html"
page="$out/viewer-dem.html"
grep -q 'data-state="done"' "$page" || fail "the DEM run did not finish (state: $(grep -o 'data-state="[a-z]*"' "$page"), status: $(grep -o '<div id="status">[^<]*' "$page"))"
grep -q 'succeeded: verified feasible' "$page" || fail "the plan over the uploaded DEM is not verified feasible"
terrain=$(grep -o 'data-terrain="[0-9a-f]*"' "$page" | sed 's/.*="//; s/"$//')
[ -n "$terrain" ] || fail "the page did not record an uploaded terrain"
# the page uploaded the file: uploading the same bytes again answers 200 with the page's id
again=$(curl -s -w ' %{http_code}' -H 'Content-Type: text/plain' --data-binary @"$out/dem.asc" "http://127.0.0.1:$port/v1/terrains?crs=EPSG:32632")
[ "${again##* }" = 200 ] || fail "the grid was not stored by the page (re-upload answered ${again##* })"
echo "$again" | grep -q "\"id\":\"$terrain\"" || fail "the page's terrain id is not the file's"
grep -q '40 × 40 nodes, EPSG:32632' "$page" || fail "the page does not show the DEM's metadata"
grep -Eq '<img id="terrain"[^>]*data-loaded="[1-9][0-9]*"' "$page" || fail "the DEM's contour view did not render"
grep -q "src=\"/v1/terrains/$terrain/plot.svg\"" "$page" || fail "the contour view is not the uploaded terrain's"
job=$(grep -o 'data-job="[0-9a-f-]*"' "$page" | sed 's/.*="//; s/"$//')
grep -q "data-plan-terrain=\"stored:$terrain\"" "$page" || fail "the page did not plan over the stored terrain"
grep -q 'data-plan-start="geo"' "$page" || fail "the page's request did not give a lat/lon start"
grep -q 'href="/v1/plans/[0-9a-f-]*/mission.kmz"' "$page" || fail "no DJI WPML (.kmz) link for a verified geo-referenced plan"
curl -s "http://127.0.0.1:$port/v1/plans/$job" > "$out/dem-job.json"
python3 - "$out/dem-job.json" <<'EOF' || fail "the job over the DEM has no geo-referenced feasible result"
import json, sys
res = json.load(open(sys.argv[1]))["result"]
assert res["feasible"] and len(res["waypoints_wgs84"]) == len(res["waypoints"]) > 2, res.keys()
assert res["frame"]["crs"] == {"kind": "utm", "zone": 32, "south": False}, res["frame"]
EOF
for view in top profile; do
  img=$(grep -o "<img id=\"$view\"[^>]*>" "$page")
  echo "$img" | grep -q "src=\"/v1/plans/$job/plot.svg?view=$view\"" || fail "the $view view is not the DEM plan's"
  echo "$img" | grep -Eq 'data-loaded="[1-9]' || fail "the $view view of the DEM plan did not render"
done
curl -s "http://127.0.0.1:$port/v1/plans/$job/plot.svg?view=top" > "$out/dem-top.svg"
grep -q 'terrain contours 6[0-9][0-9]' "$out/dem-top.svg" || fail "the top view's contours are not at the DEM's heights"
grep -q 'no data (not flyable)' "$out/dem-top.svg" || fail "the top view does not show the nodata column"
[ "$(grep -c '<polyline[^>]*stroke-width="2"' "$out/dem-top.svg")" -ge 1 ] || fail "no path drawn on the DEM's top view"
curl -s "http://127.0.0.1:$port/v1/plans/$job/plot.svg?view=profile" > "$out/dem-profile.svg"
grep -q 'DEM vertical datum' "$out/dem-profile.svg" || fail "the profile is not in the DEM's datum"
chrome --screenshot="$out/viewer-dem.png" "$url"
echo "viewer test passed: DEM uploaded by the page ($terrain), contours shown, planned over (job $job) with the path on the contours; screenshot $out/viewer-dem.png"

# The SVG of the <img id="$2"> in page $1, fetched from the server.
shown_svg() { curl -s "http://127.0.0.1:$port$(grep -o "<img id=\"$2\"[^>]*src=\"[^\"]*\"" "$1" | sed 's/.*src="//; s/"$//')"; }
page="$out/viewer-coverage.html"
chrome --dump-dom "http://127.0.0.1:$port/?example=coverage-ridge&autorun=1" > "$page"
grep -q 'coverage-ridge — succeeded: verified feasible' "$page" || fail "autorun did not plan coverage-ridge to a verified feasible path (status: $(grep -o '<div id="status">[^<]*' "$page"))"
grep -q '<div id="coverage-panel">' "$page" || fail "the coverage panel is hidden after a coverage run"
grep -q '<td>covered fraction</td><td>0\.99[0-9]*</td>' "$page" || grep -q '<td>covered fraction</td><td>1\.0000</td>' "$page" || fail "the coverage table does not show a covered fraction ≥ 0.99"
grep -q '(band 3 ± 0.5)' "$page" || fail "the coverage table does not show the AGL band"
for view in top profile; do
  grep -Eq "<img id=\"$view\"[^>]*data-loaded=\"[1-9][0-9]*\"" "$page" || fail "the coverage $view plot did not render"
done
shown_svg "$page" top > "$out/coverage-top.svg"
[ "$(grep -c 'stroke="#22B422"' "$out/coverage-top.svg")" -ge 20 ] || fail "the top view draws fewer than 20 spray lines in the spray colour"
grep -q 'stroke="#E09B3C"' "$out/coverage-top.svg" || fail "the top view does not draw the field outline"
grep -q 'spray line (the path' "$out/coverage-top.svg" || fail "the top view's legend does not name the spray lines"
shown_svg "$page" profile > "$out/coverage-profile.svg"
grep -q 'spray band 2.5–3.5 m above the ground' "$out/coverage-profile.svg" || fail "the profile's legend has no spray band"
[ "$(grep -c '<polygon[^>]*fill="#22B422"' "$out/coverage-profile.svg")" -ge 20 ] || fail "the profile does not shade the spray band along the spray lines"
chrome --screenshot="$out/viewer-coverage.png" "http://127.0.0.1:$port/?example=coverage-ridge&autorun=1"
echo "viewer test passed: coverage-ridge planned, coverage table, field, spray lines and AGL band drawn"
page="$out/viewer-airspace.html"
chrome --dump-dom "http://127.0.0.1:$port/?example=paper-s1-airspace&autorun=1" > "$page"
grep -q 'paper-s1-airspace — succeeded: verified feasible' "$page" || fail "autorun did not plan paper-s1-airspace"
grep -q '<div id="coverage-panel" hidden' "$page" || fail "the coverage panel shows for a plan without coverage"
shown_svg "$page" top > "$out/airspace-top.svg"
[ "$(grep -c 'stroke="#D61C1C"' "$out/airspace-top.svg")" -ge 10 ] || fail "the top view does not draw the zones' outlines and hatch"
grep -q 'no-fly zone (buffer included)' "$out/airspace-top.svg" || fail "the top view's legend has no zone entry"
echo "viewer test passed: paper-s1-airspace planned, zones drawn in the top view"
url="http://127.0.0.1:$port/?example=spray-prescription&autorun=1"
page="$out/viewer-spray.html"
chrome --dump-dom "$url" > "$page"
grep -q 'spray-prescription — succeeded: verified feasible' "$page" || fail "autorun did not plan spray-prescription (status: $(grep -o '<div id="status">[^<]*' "$page"))"
grep -q '<td>liquid (L)</td><td>[0-9.]*</td>' "$page" || fail "the coverage table has no liquid row"
grep -q '<td>operation time</td><td>[0-9]* min [0-9]* s</td>' "$page" || fail "the coverage table has no operation time row"
grep -q '<td>unsprayed (m²)</td>' "$page" || fail "the coverage table has no unsprayed row"
# three rates and no vehicle.pump: the ArduPilot files are 409, so each sortie's PX4 .plan is offered
grep -q 'href="/v1/plans/[0-9a-f-]*/mission.plan?sortie=1"' "$page" || fail "no per-sortie PX4 .plan link for a three-rate job"
! grep -q 'href="/v1/plans/[0-9a-f-]*/sorties.zip"' "$page" || fail "a three-rate job without vehicle.pump links the zip, which is 409"
job=$(grep -o 'data-job="[0-9a-f-]*"' "$page" | sed 's/.*="//; s/"$//')
curl -s "http://127.0.0.1:$port/v1/plans/$job" > "$out/spray-job.json"
shown_svg "$page" top > "$out/spray-top.svg"
python3 - "$page" "$out/spray-job.json" "$out/spray-top.svg" <<'EOF' || fail "the sorties or rates table, or the top view's shades and sortie colours, do not match the job"
import json, re, sys
page, svg = open(sys.argv[1]).read(), open(sys.argv[3]).read()
res = json.load(open(sys.argv[2]))["result"]
def rows(table):
    body = re.search(r'<table id="%s"[^>]*>(.*?)</table>' % table, page, re.S).group(1)
    return [re.findall(r"<td>(.*?)</td>", r) for r in re.findall(r"<tr>(.*?)</tr>", body, re.S) if "<td>" in r]
sorties = res["sorties"]["list"]
got = rows("sorties")
assert len(sorties) > 1 and len(got) == len(sorties), (len(got), len(sorties))
for k, (row, s) in enumerate(zip(got, sorties)):
    assert row[0] == str(k + 1) and row[1] == f"{s['from']}–{s['to']}", (row, s)
    assert row[2] == f"{s['liquid_l']:.1f}" and row[4] == f"{s['energy_wh']:.0f}", (row, s)
rates = res["coverage"]["rates"]
got = rows("rates")
assert len(got) == len(rates) == 3, got
assert [r[1] for r in got] == [f"{z['rate_l_ha']:g}" for z in rates], got
# the zones (feature 2 is a MultiPolygon of two) shaded, one shade per rate
shades = re.findall(r'<polygon opacity="0.5" fill="(#[0-9A-F]{6})"', svg)
assert len(shades) == 4 and len(set(shades)) == 3, shades
legend = [t.strip() for t in re.findall(r"<text[^>]*>([^<]*)</text>", svg)]
for z in rates:
    assert f"prescription {z['rate_l_ha']:g} L/ha" in legend, z
# each sortie's spray lines (3 px) in its own colour, Okabe–Ito in turn, and named in the legend
turns = ["#D55E00", "#0072B2", "#009E73", "#E69F00", "#56B4E9", "#CC79A7", "#000000"]
drawn = set(re.findall(r'<polyline fill="none" opacity="1" stroke="(#[0-9A-F]{6})" stroke-width="3"', svg))
assert drawn == set(turns[: len(sorties)]), drawn
assert all(f"sortie {k + 1}" in legend for k in range(len(sorties))), legend
EOF
chrome --screenshot="$out/viewer-spray.png" --window-size=1400,1960 "$url"
echo "viewer test passed: spray-prescription planned, sorties and rates tables match the job, zones shaded and sorties coloured; screenshot $out/viewer-spray.png"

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
