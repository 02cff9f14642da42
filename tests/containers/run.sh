#!/usr/bin/env bash
# The container tests (.ci/run runs this): podman, runc and mmdebstrap from Debian's packages; the
# Debian base image made with mmdebstrap (cached by its inputs); the service image built from
# docker/Dockerfile's runtime stage with BINARY (no Rust image) and the gateway image; then
#   image.sh    the image alone: non-root, HEALTHCHECK, /data across stop + start, SIGTERM drain,
#               --read-only, size against a scratch-like image
#   gateway.sh  nginx + 3 replicas on PostgreSQL: distribution, kill, rolling restart
#   k8s.sh      deploy/k8s/ validated, and its Deployment under `podman kube play`
# each timed. Where podman cannot be had or cannot run a container, it says why, still validates
# the Kubernetes manifests (which needs only Python), and exits 0.
#
#   bash tests/containers/run.sh [BINARY]      (default target/release/uavplan)
# Everything it creates is removed when it ends, but the base image and its tarball (the cache,
# under ${XDG_CACHE_HOME:-~/.cache}/uavplan/containers; UAVPLAN_CT_CACHE overrides). Logs:
# target/containers/.
set -euo pipefail
cd "$(dirname "$0")/../.."
BIN=${1:-target/release/uavplan}
[[ -x $BIN ]] || { echo "$BIN: not an executable (cargo build --release --locked --bin uavplan)" >&2; exit 2; }
source tests/containers/lib.sh
ct_on_skip() { bash tests/containers/k8s.sh --validate-only; }
t_all=$(ct_ms)
ct_runtime
ct_base
ct_images "$BIN"
echo "setup (runtime, base, images): $(ct_since "$t_all")"
export CT_RUN CT_BASE CT_IMAGE CT_GATEWAY
for part in image gateway k8s; do
  t0=$(ct_ms)
  echo "-- tests/containers/$part.sh"
  bash "tests/containers/$part.sh" "$BIN"
  echo "-- $part.sh: $(ct_since "$t0")"
done
echo "containers: all passed in $(ct_since "$t_all")"
