#!/usr/bin/env bash
# Two builds return the same plans: every bundled scenario × both pipelines × seeds 1–3,
# `plan FILE --pipeline P --seed S --json`
# with the fields whose names contain "elapsed" or end in "_ms" removed, compared byte for byte.
# For a change that must not move any output (e.g. a faster validation): build the old commit,
# copy its binary aside, build the new one.
# A scenario the old build refuses (a request form it did not know yet) is skipped and named.
# Usage: tests/lib/same_plans.sh OLD_BINARY [NEW_BINARY]   (NEW defaults to target/release/uavplan)
set -euo pipefail
cd "$(dirname "$0")/../.."
old="$1"
new="${2:-target/release/uavplan}"
strip='
import json, sys
def strip(o):
    if isinstance(o, dict):
        return {k: strip(v) for k, v in o.items() if "elapsed" not in k and not k.endswith("_ms")}
    if isinstance(o, list):
        return [strip(v) for v in o]
    return o
print(json.dumps(strip(json.load(sys.stdin)), sort_keys=True))
'
compared=0
for s in examples/scenarios/*.json; do
  if ! "$old" plan "$s" --iterations 1 --population 4 --json >/dev/null 2>&1; then
    echo "skipped (the old build refuses it): $s"
    continue
  fi
  for pipeline in paper default; do
    for seed in 1 2 3; do
      a=$("$old" plan "$s" --pipeline "$pipeline" --seed "$seed" --json | python3 -c "$strip")
      b=$("$new" plan "$s" --pipeline "$pipeline" --seed "$seed" --json | python3 -c "$strip")
      if [ "$a" != "$b" ]; then
        echo "DIFFERENT: $s --pipeline $pipeline --seed $seed"; exit 1
      fi
      compared=$((compared + 1))
    done
  done
done
echo "same plans from both builds: $compared requests"
