#!/usr/bin/env bash
# Runs the README's five-minute tour as written and checks what each step produced.
#
#   bash tests/readme/tour.sh BINARY OUTDIR
#
# Starts `BINARY serve` on a free loopback port with a throw-away config (memory store, data
# directory under OUTDIR; nothing from ./data or the caller's UAVPLAN_* environment), takes every
# ```sh block between `<!-- tour -->` and `<!-- /tour -->` in README.md, rewrites only
# `127.0.0.1:8080` (to the chosen port) and `cargo run --release --` (to BINARY), runs each block
# with `bash -e -o pipefail` from the repository root (each within 120 s), then asserts something
# about each block's output and files. The blocks write to out/ as the README says (git ignores it).
# Exits non-zero when a block fails, when a check fails, or when the tour's blocks changed in
# number or order without this script (then update the checks below).
set -euo pipefail
cd "$(dirname "$0")/../.."

if [[ $# -ne 2 ]]; then
  echo "usage: $0 BINARY OUTDIR" >&2
  exit 2
fi
[[ -x $1 ]] || { echo "$1: not an executable" >&2; exit 2; }
bin=$(realpath "$1")
mkdir -p "$2"
outdir=$(realpath "$2")
rm -rf "$outdir/data" "$outdir"/block-* "$outdir/server.log" "$outdir/config.toml"

# --- the blocks -----------------------------------------------------------------------------------
awk -v dir="$outdir" '
  /^<!-- tour -->$/ { in_tour = 1; next }
  /^<!-- \/tour -->$/ { in_tour = 0; closed = 1; next }
  in_tour && /^```sh$/ { n++; file = sprintf("%s/block-%d.sh", dir, n); in_block = 1; next }
  in_block && /^```$/ { in_block = 0; close(file); next }
  in_block { print > file }
  END { if (!closed || in_block) exit 1; print n > (dir "/block-count") }
' README.md || { echo "README.md: no closed <!-- tour --> … <!-- /tour --> section" >&2; exit 1; }
blocks=$(cat "$outdir/block-count")
expected=5
if [[ $blocks -ne $expected ]]; then
  echo "README's tour has $blocks sh blocks, this script checks $expected: update tests/readme/tour.sh" >&2
  exit 1
fi

# --- the server -----------------------------------------------------------------------------------
port=$(python3 -c 'import socket; s=socket.socket(); s.bind(("127.0.0.1",0)); print(s.getsockname()[1])')
base="http://127.0.0.1:$port"
cat >"$outdir/config.toml" <<TOML
bind = "127.0.0.1:$port"
store = "memory"
data_dir = "$outdir/data"
log_filter = "warn"
TOML
env -i PATH="$PATH" HOME="${HOME:-/tmp}" "$bin" serve --config "$outdir/config.toml" --bind "127.0.0.1:$port" \
  >"$outdir/server.log" 2>&1 &
server=$!
trap 'kill "$server" 2>/dev/null || true; wait "$server" 2>/dev/null || true' EXIT
up=0
for _ in $(seq 100); do
  if curl -fs "$base/livez" >/dev/null; then up=1; break; fi
  kill -0 "$server" 2>/dev/null || break
  sleep 0.1
done
if [[ $up -ne 1 ]]; then
  echo "the server did not answer $base/livez; its log:" >&2
  cat "$outdir/server.log" >&2
  exit 1
fi

# --- checks ---------------------------------------------------------------------------------------
fail() {
  echo "tour step $step: $*" >&2
  echo "--- its script:" >&2; cat "$outdir/block-$step.sh" >&2
  echo "--- its output:" >&2; cat "$outdir/block-$step.out" >&2
  echo "--- the server's log (last 20 lines):" >&2; tail -n 20 "$outdir/server.log" >&2
  exit 1
}
# json FILE PYTHON-EXPRESSION: the expression, over the file's JSON as `d`, must be true.
json() {
  python3 - "$1" "$2" <<'PY' || fail "$1: $2 does not hold"
import json, sys
d = json.load(open(sys.argv[1]))
sys.exit(0 if eval(sys.argv[2], {"d": d, "json": json}) else 1)
PY
}
starts() { # starts FILE TEXT
  [[ -s $1 ]] || fail "$1 is missing or empty"
  [[ $(head -c "${#2}" "$1") == "$2" ]] || fail "$1 does not start with '$2'"
}
has() { # has TEXT: the step's output holds TEXT
  grep -qF -- "$1" "$outdir/block-$step.out" || fail "its output does not hold '$1'"
}
line() { # line N TEXT: line N of the step's output is TEXT
  [[ $(sed -n "${1}p" "$outdir/block-$step.out") == "$2" ]] || fail "line $1 of its output is not '$2'"
}
finished='d["status"] == "succeeded" and d["result"]["feasible"] is True'

check_1() { # plan farm-grid, export .plan and .waypoints
  line 1 200
  json out/farm.json "$finished"
  has "x-uavplan-feasible: true"
  json out/farm.plan 'd["fileType"] == "Plan" and len(d["mission"]["items"]) > 2'
  starts out/farm.waypoints "QGC WPL 110"
}
check_2() { # upload the DEM, plan with lon/lat, export GeoJSON
  line 1 201
  line 2 200
  json out/hill.json 'd["crs"] == "EPSG:32632" and d["rows"] == 60'
  json out/hill-plan.json "$finished and abs(d['result']['waypoints_wgs84'][0][0] - 8.512) < 1e-7 and abs(d['result']['waypoints_wgs84'][0][1] - 47.031) < 1e-7"
  json out/hill.geojson 'd["geometry"]["type"] == "LineString" and len(d["geometry"]["coordinates"]) > 2'
  # the mission file the CLI step uses names the same id, so it can be posted after this upload too
  local id
  id=$(python3 -c 'import json; print(json.load(open("out/hill.json"))["id"])')
  json examples/terrain/hill-mission.json "d['terrain']['id'] == '$id'"
}
check_3() { # coverage mission
  line 1 200
  has '"covered_fraction":'
  json out/coverage.json "$finished and d['result']['coverage']['covered_fraction'] >= 0.99"
  starts out/coverage-top.svg "<svg"
  json out/spray.json "$finished and d['result']['feasible'] and d['result']['coverage']['liquid_l'] > 0 and all(q['liquid_l'] <= 40 for q in d['result']['sorties']['list'])"
  json out/jobs.json "len(d['items']) == 3 and d['items'][0]['id'] == json.load(open('out/spray.json'))['id'] and 'waypoints' not in d['items'][0]['result']"
}
check_4() { # the viewer page
  [[ $(sed -n 1p "$outdir/block-$step.out") == "200 text/html"* ]] || fail "/ did not answer 200 text/html"
}
check_5() { # the CLI
  has "summary: 3/3 feasible"
  json out/s1.json 'd["feasible"] is True and len(d["waypoints"]) > 2'
  has '"crs": "EPSG:32632"'
  [[ $(tail -n 1 "$outdir/block-$step.out") == *"feasible true"* ]] || fail "the plan over the DEM is not feasible"
}
# what each block must contain, so that a reordered tour fails here with a clear message
marker=("" "farm-grid" "/v1/terrains" "coverage-ridge" "http://127.0.0.1:8080/" "-- plan")

printf -v qbin '%q' "$bin"
for step in $(seq "$blocks"); do
  src="$outdir/block-$step.sh"
  grep -qF -- "${marker[$step]}" "$src" || { echo "tour step $step no longer mentions '${marker[$step]}': update tests/readme/tour.sh" >&2; exit 1; }
  text=$(cat "$src")
  text=${text//127.0.0.1:8080/"127.0.0.1:$port"}
  text=${text//cargo run --release --/"$qbin"}
  if grep -qE '8080|cargo ' <<<"$text"; then
    echo "tour step $step still names port 8080 or cargo after the rewrite:" >&2
    echo "$text" >&2
    exit 1
  fi
  # the files the block writes under out/: removed first, so that a stale one cannot pass a check
  for f in $(grep -oE '(^|[ @])out/[A-Za-z0-9._-]+' <<<"$text" | sed 's/^[ @]//' | sort -u); do
    rm -f "$f"
  done
  printf '%s\n' "$text" >"$outdir/block-$step.run.sh"
  echo "== tour step $step"
  if ! timeout 120 bash -e -o pipefail "$outdir/block-$step.run.sh" >"$outdir/block-$step.out" 2>"$outdir/block-$step.err"; then
    cat "$outdir/block-$step.err" >&2
    fail "a command failed (or the step took over 120 s)"
  fi
  cut -c1-160 "$outdir/block-$step.out"
  "check_$step"
done
echo "== the README's tour ran: $blocks steps, every check held"
