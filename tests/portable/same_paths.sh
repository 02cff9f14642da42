#!/usr/bin/env bash
# The x86-64-v3 build (.cargo/config.toml) and a portable x86-64 build return the same plans, bit
# for bit: tests/lib/same_plans.sh (every bundled scenario, both pipelines, seeds 1–3, `plan --json`
# with the timings removed).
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
exec bash tests/lib/same_plans.sh "$portable" "$v3"
