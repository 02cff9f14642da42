#!/usr/bin/env bash
# The gateway deployment of docker/compose.yaml, run with plain podman on host networking: the
# gateway image (docker/gateway.Dockerfile: Debian's nginx) with docker/nginx.conf, only its
# `# deployment:` lines changed (the replicas' addresses, the port), in front of three replica
# containers on `--store postgres` against a fresh database on the machine's PostgreSQL.
#   1. through nginx, a submit, the job's event stream and its mission.plan export land on three
#      different replicas (nginx's log names the upstream), and the stream is not buffered;
#   2. `podman kill` of a replica while each replica runs a job: the gateway routes around it, and
#      every job succeeds (the killed replica's job is run again elsewhere after lease_s);
#   3. a rolling restart (podman stop + start, one replica after the other, each stopped while it
#      plans a job and back in nginx's rotation before the next stops) while a client submits
#      short jobs through the gateway every 0.25 s: no submit is refused and every job succeeds.
# Why not podman-compose: docker/compose.yaml names its services by DNS on a bridge network and
# runs its own PostgreSQL; on host networking nearly every line would need overriding (addresses,
# ports, the database, the images), and the kill and the rolling restart need podman itself anyway.
#
#   bash tests/containers/gateway.sh [BINARY]
set -euo pipefail
cd "$(dirname "$0")/../.."
source tests/containers/lib.sh
ct_setup "${1:-target/release/uavplan}"
LEASE_S=3                                 # compose: 10; shorter here so that the kill test is quick

echo "-- docker/compose.yaml: what this script stands in for"
python3 - <<'PY'
import re, yaml
c = yaml.safe_load(open("docker/compose.yaml"))
s = c["services"]
gw = s["gateway"]
assert gw["build"]["dockerfile"] == "gateway.Dockerfile", gw
assert "./nginx.conf:/etc/nginx/nginx.conf:ro" in gw["volumes"], gw["volumes"]
names = re.findall(r"server (\S+):8080 .*# deployment: replica", open("docker/nginx.conf").read())
for n in names:
    env = s[n]["environment"]
    assert env["UAVPLAN_STORE"] == "postgres" and env["UAVPLAN_BIND"] == "0.0.0.0:8080", (n, env)
    assert int(s[n]["stop_grace_period"].rstrip("s")) > 20, s[n]  # > shutdown_grace_s
print(f"gateway: gateway.Dockerfile + ./nginx.conf; upstreams {', '.join(names)}: services on postgres, "
      f"stop_grace_period {s[names[0]]['stop_grace_period']} > shutdown_grace_s 20 s")
PY

ct_database gateway
read -r p1 p2 p3 pg <<<"$(ct_free_ports 4)"
ports=("$p1" "$p2" "$p3")
gw=http://127.0.0.1:$pg
conf=$(mktemp)
ct_track dir "$conf"
awk -v port="$pg" -v ups="127.0.0.1:$p1 127.0.0.1:$p2 127.0.0.1:$p3" '
  BEGIN { n = split(ups, u, " ") }
  /# deployment: replica$/ { i++; sub(/server [^ ]+/, "server " u[i]) }
  /# deployment: port$/ { p++; sub(/listen [^;]+;/, "listen 127.0.0.1:" port ";") }
  { print }
  END { if (i != n || p != 1) exit 1 }' docker/nginx.conf >"$conf"
chmod 644 "$conf"
echo "-- nginx.conf for host networking: docker/nginx.conf with these lines changed, nothing else"
diff docker/nginx.conf "$conf" | grep '^[<>]' | sed 's/^/  /' || true
[[ $(diff docker/nginx.conf "$conf" | grep -c '^>') -eq 4 ]]

replica() { # N: start replica N (1-3) on its port
  ct_run "$CT_PREFIX-r$1" --read-only --read-only-tmpfs=false --tmpfs /tmp --stop-timeout 30 \
    -e UAVPLAN_BIND="127.0.0.1:${ports[$1 - 1]}" -e UAVPLAN_STORE=postgres \
    -e UAVPLAN_DATABASE_URL="$CT_DATABASE_URL" -e UAVPLAN_LEASE_S=$LEASE_S -e UAVPLAN_WORKERS=1 \
    -e UAVPLAN_QUEUE_CAPACITY=256 "$CT_IMAGE"
}
running() { # N: jobs replica N plans now
  curl -s "http://127.0.0.1:${ports[$1 - 1]}/metrics" | awk '$1 == "uavplan_jobs_running" { print $2 }'
}
t0=$(ct_ms)
for n in 1 2 3; do replica $n; done
for n in 1 2 3; do ct_wait_http "http://127.0.0.1:${ports[n - 1]}/readyz"; done
for n in 1 2 3; do podman healthcheck run "$CT_PREFIX-r$n" 2>>"$CT_LOG/podman.log"; done
ct_run "$CT_PREFIX-gateway" -v "$conf:/etc/nginx/nginx.conf:ro" "$CT_GATEWAY"
ct_wait_http "$gw/readyz"
echo "3 replicas (ports ${ports[*]}, 1 worker each, lease_s $LEASE_S) healthy and nginx (port $pg) ready in $(ct_since "$t0")"
# nginx takes a replica that failed a request (refused, or a 503 while it drained) out of the
# rotation for fail_timeout: a rolling restart waits that long after a replica is ready again
# before it stops the next one, or nginx may find every replica out of the rotation at once (502).
fail_timeout=$(grep -oE 'fail_timeout=[0-9]+s' docker/nginx.conf | head -1 | grep -oE '[0-9]+')
back_in_rotation() { sleep "$fail_timeout.5"; }
upstream_of() { # PATTERN: the upstream that served the last request matching PATTERN
  podman logs "$CT_PREFIX-gateway" 2>/dev/null | grep -E "$1" | tail -1 | grep -oE 'upstream=[^ ]+' | cut -d= -f2
}

echo "-- 1. a submit, a stream and an export through nginx"
id=$(client submit "$gw" "$LONG" --origin --iterations 6000) # long enough to watch
echo "stream: $(client stream "$gw" "$id")"
client export "$gw" "$id" mission.plan
a=$(upstream_of '"POST /v1/plans HTTP')
b=$(upstream_of "GET /v1/plans/$id/events")
c=$(upstream_of "GET /v1/plans/$id/mission.plan")
echo "submit on $a, stream on $b, export on $c"
[[ -n $a && -n $b && -n $c && $a != "$b" && $b != "$c" && $a != "$c" ]]

echo "-- 2. podman kill of a replica with jobs running"
ids=()
for seed in 1 2 3 4 5 6; do ids+=("$(client submit "$gw" "$LONG" --seed $seed)"); done
t0=$(ct_ms)
until [[ $(running 1) == 1 && $(running 2) == 1 && $(running 3) == 1 ]]; do
  (($(ct_ms) - t0 < 30000)) || { echo "the replicas did not all start a job" >&2; exit 1; }
  sleep 0.1
done
rss=$(for n in 1 2 3; do ps -o rss= -p "$(podman inspect -f '{{.State.Pid}}' "$CT_PREFIX-r$n")" | awk -v n=$n '{ printf "r%d %.0f MB  ", n, $1 / 1024 }'; done)
echo "6 jobs submitted, each replica runs one (3 queued); resident memory: $rss"
t0=$(ct_ms)
podman kill "$CT_PREFIX-r2" >/dev/null 2>>"$CT_LOG/podman.log"
codes=$(for _ in 1 2 3 4 5 6; do curl -s -o /dev/null -w '%{http_code} ' "$gw/v1/plans/${ids[0]}"; done)
echo "replica 2 killed (SIGKILL); 6 GETs through nginx right after: $codes"
[[ $codes == "200 200 200 200 200 200 " ]]
for i in "${ids[@]}"; do client wait "$gw" "$i" finished --timeout 120 >/dev/null; done
echo "all 6 finished $(ct_since "$t0") after the kill:"
client check "$gw" "${ids[@]}" | sed 's/^/  /'
reruns=$(client check "$gw" "${ids[@]}" | grep -c 'attempts=2' || true)
echo "jobs run again after the kill: $reruns"
[[ $reruns -ge 1 ]]
podman start "$CT_PREFIX-r2" >/dev/null 2>>"$CT_LOG/podman.log"
ct_wait_http "http://127.0.0.1:$p2/readyz"
back_in_rotation

echo "-- 3. rolling restart of the three while a client submits every 0.25 s (each back in nginx's rotation, $fail_timeout s, before the next stops)"
ids=()
for seed in 11 12 13 14 15 16; do ids+=("$(client submit "$gw" "$LONG" --seed $seed)"); done
sub=$(mktemp)
ct_track dir "$sub"
python3 tests/containers/client.py submitter "$gw" "$QUICK" 600 0.25 >"$sub" &
submitter=$!
t0=$(ct_ms)
for n in 1 2 3; do
  # each replica is stopped while it plans a job: more long jobs until it has one
  t1=$(ct_ms)
  until [[ $(running $n) == 1 ]]; do
    ids+=("$(client submit "$gw" "$LONG" --seed $((20 + ${#ids[@]})))")
    (($(ct_ms) - t1 < 30000)) || { echo "replica $n started no job" >&2; exit 1; }
    sleep 0.5
  done
  t1=$(ct_ms)
  podman stop "$CT_PREFIX-r$n" >/dev/null 2>>"$CT_LOG/podman.log"
  stopped=$(ct_since "$t1")
  [[ $(podman inspect -f '{{.State.ExitCode}}' "$CT_PREFIX-r$n") == 0 ]]
  podman start "$CT_PREFIX-r$n" >/dev/null 2>>"$CT_LOG/podman.log"
  ct_wait_http "http://127.0.0.1:${ports[n - 1]}/readyz"
  echo "replica $n, planning a job: stopped (exit 0) in $stopped, ready again $(ct_since "$t1") after the stop began"
  back_in_rotation
done
kill -TERM "$submitter"
wait "$submitter"
echo "rolling restart: $(ct_since "$t0")"
mapfile -t more < <(grep -vE '^answers' "$sub")
echo "submits through nginx during the restart: $(grep -E '^answers' "$sub") (HTTP status:count)"
[[ $(grep -E '^answers' "$sub") =~ ^answers\ 202:[0-9]+$ ]]
retried=$(podman logs "$CT_PREFIX-gateway" 2>/dev/null | grep -E '"POST /v1/plans HTTP' | grep -cE 'upstream=[^ ]+, ' || true)
echo "submits nginx passed on to the next replica (a stopping one refused or closed): $retried"
for i in "${ids[@]}" "${more[@]}"; do client wait "$gw" "$i" finished --timeout 300 >/dev/null; done
out=$(client check "$gw" "${ids[@]}" "${more[@]}")
echo "all $((${#ids[@]} + ${#more[@]})) jobs succeeded; run again after a drain handed them back: $(grep -c 'attempts=2' <<<"$out" || true)"
echo "gateway: all checks passed"
