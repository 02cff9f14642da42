#!/usr/bin/env bash
# The service image on its own (host networking, the SQLite store in its /data volume):
#   - it runs as uid 10001, not root, and its HEALTHCHECK passes (`podman healthcheck run`);
#   - SIGTERM (`podman stop`) drains: a running job finishes within shutdown_grace_s, the process
#     exits 0, and after `podman start` the jobs are in /data (the image's volume) as they were;
#   - with --read-only (only /data and /tmp writable) it serves, and a job that the grace
#     (1 s here) cut off goes back to the queue and is run again after the restart (attempts 2);
#   - size: the image (debian-slim + binary) against a scratch-like one holding only the binary,
#     the libraries ldd names and a passwd line; both are measured and the scratch-like one is run.
#
#   bash tests/containers/image.sh [BINARY]    (CT_IMAGE etc. from tests/containers/run.sh, or made here)
set -euo pipefail
cd "$(dirname "$0")/../.."
source tests/containers/lib.sh
ct_setup "${1:-target/release/uavplan}"

echo "-- the builder stage's sources: a workspace cargo resolves offline, every include_str! inside it"
ws=$(mktemp -d)
ct_track dir "$ws"
# the COPY lines of docker/Dockerfile's builder stage, as written
mapfile -t copied < <(awk '/^FROM .* AS builder/ { b = 1; next } /^FROM / { b = 0 } b && /^COPY / { for (i = 2; i < NF; i++) print $i }' docker/Dockerfile)
cp -r "${copied[@]}" "$ws/"
(cd "$ws" && cargo tree --locked --offline -e normal --prefix none -p uavplan >/dev/null)
outside=0
while IFS=: read -r file inc; do
  rel=$(sed -E 's/include_(str|bytes)!\("([^"]+)"\)/\2/' <<<"$inc")
  [[ -e $(dirname "$file")/$rel ]] || { echo "  $file: $rel is not in the build context" >&2; outside=1; }
done < <(grep -roE 'include_(str|bytes)!\("[^"]+"\)' --include='*.rs' "$ws/src" "$ws/crates")
[[ $outside -eq 0 ]]
echo "copied: ${copied[*]}: cargo tree resolves, every include_str!/include_bytes! is inside"

echo "-- non-root, HEALTHCHECK"
read -r port <<<"$(ct_free_ports 1)"
base=http://127.0.0.1:$port
c1=$CT_PREFIX-image
ct_run "$c1" --stop-timeout 40 -e UAVPLAN_BIND=127.0.0.1:$port "$CT_IMAGE"
t0=$(ct_ms)
ct_wait_http "$base/readyz"
echo "ready in $(ct_since "$t0") after podman run"
user=$(podman image inspect -f '{{.Config.User}}' "$CT_IMAGE")
uid=$(ps -o uid= -p "$(podman inspect -f '{{.State.Pid}}' "$c1")" | tr -d ' ')
echo "image USER $user; the service's process runs as uid $uid on the host; in the container: $(podman exec "$c1" id)"
[[ $user == 10001:10001 && $uid == 10001 ]]
podman healthcheck run "$c1" 2>>"$CT_LOG/podman.log"
echo "HEALTHCHECK: $(podman image inspect -f '{{json .Config.Healthcheck.Test}}' "$CT_IMAGE") passes: $(podman inspect -f '{{.State.Health.Status}}' "$c1")"
[[ $(podman inspect -f '{{.State.Health.Status}}' "$c1") == healthy ]]
mounts=$(podman inspect -f '{{range .Mounts}}{{.Destination}}={{.Type}} {{end}}' "$c1")
echo "mounts: $mounts"
[[ $mounts == *"/data=volume"* ]]

echo "-- SIGTERM drains: a running job finishes within shutdown_grace_s (20 s), exit 0"
done_id=$(client submit "$base" "$QUICK")
client wait "$base" "$done_id" finished >/dev/null
long_id=$(client submit "$base" "$LONG" --iterations 6000) # 2 × the budget: still running when the stop comes
client wait "$base" "$long_id" running >/dev/null
t0=$(ct_ms)
podman stop "$c1" >/dev/null 2>>"$CT_LOG/podman.log"
stop_s=$(ct_since "$t0")
code=$(podman inspect -f '{{.State.ExitCode}}' "$c1")
echo "podman stop with a job running: exited $code after $stop_s"
podman logs "$c1" 2>&1 | grep -iE 'shutdown|drain|grace' | sed 's/^/  log: /' | tail -4 || true
[[ $code == 0 ]]
t0=$(ct_ms)
podman start "$c1" >/dev/null 2>>"$CT_LOG/podman.log"
ct_wait_http "$base/readyz"
echo "podman start: ready again in $(ct_since "$t0"); the jobs, read back from /data:"
client check "$base" "$done_id" "$long_id" | sed 's/^/  /'
[[ $(client wait "$base" "$long_id" finished) == "succeeded attempts=1" ]]
podman rm -f -v -t 0 "$c1" >/dev/null 2>&1

echo "-- --read-only (/data and /tmp writable), shutdown_grace_s = 1: the cut-off job runs again after a restart"
read -r port <<<"$(ct_free_ports 1)"
base=http://127.0.0.1:$port
c2=$CT_PREFIX-readonly
ct_run "$c2" --read-only --read-only-tmpfs=false --tmpfs /tmp --stop-timeout 40 \
  -e UAVPLAN_BIND=127.0.0.1:$port -e UAVPLAN_SHUTDOWN_GRACE_S=1 "$CT_IMAGE"
ct_wait_http "$base/readyz"
podman healthcheck run "$c2" 2>>"$CT_LOG/podman.log"
if podman exec "$c2" touch /etc/x 2>/dev/null; then echo "the root filesystem is writable" >&2; exit 1; fi
podman exec "$c2" touch /tmp/x
echo "root filesystem read-only (touch /etc/x: $(podman exec "$c2" touch /etc/x 2>&1 | sed 's/.*: //')); /tmp writable; /data: $(podman exec "$c2" ls /data | tr '\n' ' ')"
cut_id=$(client submit "$base" "$LONG" --iterations 9000) # 3 × the budget: well past the 1 s grace
client wait "$base" "$cut_id" running >/dev/null
t0=$(ct_ms)
podman stop "$c2" >/dev/null 2>>"$CT_LOG/podman.log"
echo "podman stop: exited $(podman inspect -f '{{.State.ExitCode}}' "$c2") after $(ct_since "$t0") (grace 1 s, then the job is handed back)"
[[ $(podman inspect -f '{{.State.ExitCode}}' "$c2") == 0 ]]
podman start "$c2" >/dev/null 2>>"$CT_LOG/podman.log"
ct_wait_http "$base/readyz"
got=$(client wait "$base" "$cut_id" finished)
echo "after podman start: $cut_id $got"
[[ $got == "succeeded attempts=2" ]]
podman rm -f -v -t 0 "$c2" >/dev/null 2>&1

echo "-- size: debian-slim + binary against a scratch-like image (the binary, its libraries, a passwd line)"
sctx=$(mktemp -d)
ct_track dir "$sctx"
mkdir -p "$sctx/root/etc" "$sctx/data" "$sctx/root/tmp" "$sctx/root/usr/local/bin" "$sctx/root/etc/uavplan"
mnt=$(podman image mount "$CT_IMAGE")
cp "$mnt/usr/local/bin/uavplan" "$sctx/root/usr/local/bin/"
cp config/default.toml "$sctx/root/etc/uavplan/"
# the libraries as the image's own loader resolves them (Debian bookworm's glibc and libgcc)
libs=$(podman run --rm --network host --entrypoint ldd "$CT_IMAGE" /usr/local/bin/uavplan 2>>"$CT_LOG/podman.log" | grep -oE '/[^ ]+')
for lib in $libs; do
  mkdir -p "$sctx/root$(dirname "$lib")"
  cp -L "$mnt$(chroot "$mnt" readlink -f "$lib")" "$sctx/root$lib"
done
podman image unmount "$CT_IMAGE" >/dev/null
echo "libraries: $(tr '\n' ' ' <<<"$libs")"
echo 'uavplan:x:10001:10001::/nonexistent:/nonexistent' >"$sctx/root/etc/passwd"
echo 'uavplan:x:10001:' >"$sctx/root/etc/group"
chmod 1777 "$sctx/root/tmp"
cat >"$sctx/Containerfile" <<'EOF'
FROM scratch
COPY root/ /
COPY --chown=10001:10001 data/ /data/
ENV UAVPLAN_BIND=0.0.0.0:8080 UAVPLAN_LOG_FORMAT=json UAVPLAN_DATA_DIR=/data
VOLUME ["/data"]
USER 10001:10001
HEALTHCHECK --interval=30s --timeout=5s CMD ["/usr/local/bin/uavplan", "healthcheck"]
ENTRYPOINT ["/usr/local/bin/uavplan"]
CMD ["serve"]
EOF
scratch=localhost/$CT_PREFIX-scratch:latest
ct_track built "$CT_RUN-scratch"
podman build -q --format docker --label "uavplan-ct=$CT_RUN-scratch" --pull=never --network host -t "$scratch" "$sctx" >/dev/null
read -r port <<<"$(ct_free_ports 1)"
c3=$CT_PREFIX-scratch
ct_run "$c3" -e UAVPLAN_BIND=127.0.0.1:$port "$scratch"
ct_wait_http "http://127.0.0.1:$port/readyz"
podman healthcheck run "$c3" 2>>"$CT_LOG/podman.log"
sid=$(client submit "http://127.0.0.1:$port" "$QUICK")
echo "scratch-like image: healthy, $QUICK $(client wait "http://127.0.0.1:$port" "$sid" finished)"
podman rm -f -v -t 0 "$c3" >/dev/null 2>&1
size() { # uncompressed (podman's figure) and gzip'd, as a registry stores the layers
  local raw gz
  raw=$(podman image inspect -f '{{.Size}}' "$1")
  gz=$(podman save -q "$1" 2>/dev/null | gzip -6 | wc -c)
  awk -v r="$raw" -v g="$gz" 'BEGIN { printf "%.1f MB (%.1f MB gzip'"'"'d)", r / 1e6, g / 1e6 }'
}
awk -v a="$(stat -c %s "${1:-target/release/uavplan}")" -v b="$(stat -c %s "$sctx/root/usr/local/bin/uavplan")" \
  'BEGIN { printf "binary: %.1f MB as built (with debug info), %.1f MB in the image (objcopy --strip-debug)\n", a / 1e6, b / 1e6 }'
echo "size debian-slim base: $(size "$CT_BASE")"
echo "size debian-slim + binary (the image): $(size "$CT_IMAGE")"
echo "size scratch-like: $(size "$scratch")"
echo "image: all checks passed"
