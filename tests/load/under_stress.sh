#!/usr/bin/env bash
# The README's test command (`cargo test --release --locked`) while `stress-ng --cpu N` keeps every
# core busy (N = the number of cores, 2 on CI): the tests must hold on a loaded machine, not only on a
# quiet one (issue #29). Prints the elapsed time; exits with cargo's status.
#
#   bash tests/load/under_stress.sh            # from anywhere in the repository
#   bash tests/load/under_stress.sh --test api # extra arguments go to cargo test
#
# Installs stress-ng from Debian when it is missing. stress-ng is stopped on every exit (a trap),
# also when the tests fail or the script is interrupted.
set -euo pipefail
cd "$(dirname "$0")/../.."

if ! command -v stress-ng >/dev/null; then
  for i in 1 2 3; do
    (apt-get update -qq && DEBIAN_FRONTEND=noninteractive apt-get install -y -qq stress-ng >/dev/null) && break
    sleep 10
  done
fi
command -v stress-ng >/dev/null || { echo "stress-ng is not installed and could not be" >&2; exit 1; }

cpus="${UAVPLAN_STRESS_CPUS:-$(nproc)}"
stress_pid=""
stop_stress() {
  if [ -n "$stress_pid" ] && kill -0 "$stress_pid" 2>/dev/null; then
    kill -TERM "$stress_pid" 2>/dev/null || true
    wait "$stress_pid" 2>/dev/null || true
  fi
  stress_pid=""
}
trap stop_stress EXIT
trap 'stop_stress; exit 130' INT TERM

# The build is not what is measured: compile first, then load the cores and run.
cargo test --release --locked --no-run

stress-ng --cpu "$cpus" --timeout 0 --quiet &
stress_pid=$!
sleep 2
kill -0 "$stress_pid" || { echo "stress-ng did not start" >&2; exit 1; }
echo "== stress-ng --cpu $cpus (pid $stress_pid); load average: $(cut -d' ' -f1-3 /proc/loadavg)"

start=$(date +%s)
status=0
cargo test --release --locked "$@" || status=$?
elapsed=$(( $(date +%s) - start ))
echo "== load average at the end: $(cut -d' ' -f1-3 /proc/loadavg)"
stop_stress
echo "== cargo test --release --locked under stress-ng --cpu $cpus: exit $status, ${elapsed} s elapsed"
exit "$status"
