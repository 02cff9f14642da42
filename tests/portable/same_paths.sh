#!/usr/bin/env bash
# The x86-64-v3 build (.cargo/config.toml) and a portable x86-64 build return the same plans, bit
# for bit: every bundled scenario, both pipelines, two seeds, `plan --json` with the timings removed.
# Usage: tests/portable/same_paths.sh [V3_BINARY]   (builds the portable binary in target/portable)
set -euo pipefail
cd "$(dirname "$0")/../.."
v3="${1:-target/release/uavplan}"
if [ "$(uname -m)" != "x86_64" ]; then
  echo "not x86_64: nothing to compare"; exit 0
fi
RUSTFLAGS="-C target-cpu=x86-64" CARGO_TARGET_DIR=target/portable \
  cargo build --release --locked --bin uavplan
portable=target/portable/release/uavplan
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
  for pipeline in paper default; do
    for seed in 1 2; do
      a=$("$v3" plan "$s" --pipeline "$pipeline" --seed "$seed" --json | python3 -c "$strip")
      b=$("$portable" plan "$s" --pipeline "$pipeline" --seed "$seed" --json | python3 -c "$strip")
      if [ "$a" != "$b" ]; then
        echo "DIFFERENT: $s --pipeline $pipeline --seed $seed"; exit 1
      fi
      compared=$((compared + 1))
    done
  done
done
echo "same plans from both builds: $compared requests"
