# shellcheck shell=bash
# Sourced by the scripts of tests/containers/ (from the repository root). Gives:
#   ct_runtime             podman, runc and mmdebstrap (Debian's packages, installed when missing),
#                          CONTAINERS_CONF=tests/containers/containers.conf; exits 0 saying why
#                          where podman cannot be had or cannot run a container
#   ct_base                the Debian bookworm base image, made with mmdebstrap and cached by its
#                          inputs (CT_BASE)
#   ct_images BINARY       the service image from docker/Dockerfile's runtime stage with BINARY
#                          (CT_IMAGE) and the gateway image from docker/gateway.Dockerfile (CT_GATEWAY)
#   ct_free_ports N        N free loopback ports
#   ct_track KIND NAME     remove a container, volume, image or database (KIND) when the script exits
#   ct_wait_http URL [S]   wait until URL answers 200 (S seconds, 30 by default)
#   ct_database NAME       a fresh PostgreSQL database (CT_DATABASE_URL); ct_run NAME ARGS… podman run -d
#   ct_ms / ct_since T     milliseconds since the epoch / since T (a ct_ms reading), as "1.23 s"
#   client ARGS…           tests/containers/client.py; LONG and QUICK, the jobs the tests submit
# Everything a script creates is named uavplan-ct-<run>-…, so that parallel runs do not meet.
CT_RUN=${CT_RUN:-$(date +%H%M%S)-$$}
CT_PREFIX=uavplan-ct-$CT_RUN
CT_CACHE=${UAVPLAN_CT_CACHE:-${XDG_CACHE_HOME:-$HOME/.cache}/uavplan/containers}
CT_LOG=${CT_LOG:-target/containers}
mkdir -p "$CT_LOG"
CT_TRACKED=()
client() { python3 tests/containers/client.py "$@"; }
LONG=examples/scenarios/paper-s4-long.json # ~4 s of planning on this machine
QUICK=examples/scenarios/farm-grid.json    # 0.2 s

ct_ms() { date +%s%3N; }
ct_since() { awk -v a="$1" -v b="$(ct_ms)" 'BEGIN { printf "%.2f s", (b - a) / 1000 }'; }

ct_track() { CT_TRACKED+=("$1:$2"); }

ct_cleanup() {
  local status=$? i kind name
  if [[ $status -ne 0 ]]; then # what the containers said, for the failure
    for i in "${CT_TRACKED[@]}"; do
      [[ ${i%%:*} == container ]] || continue
      podman container exists "${i#*:}" 2>/dev/null || continue
      echo "--- podman logs ${i#*:} (last 15 lines)"
      podman logs --tail 15 "${i#*:}" 2>&1 || true
    done
  fi
  # newest first: containers before the volumes and images they use
  for ((i = ${#CT_TRACKED[@]} - 1; i >= 0; i--)); do
    kind=${CT_TRACKED[i]%%:*} name=${CT_TRACKED[i]#*:}
    case $kind in
      container) podman rm -f -v -t 0 "$name" >/dev/null 2>&1 || true ;;
      pod) podman pod rm -f -t 0 "$name" >/dev/null 2>&1 || true ;;
      kube) podman kube down "$name" >/dev/null 2>&1 || true ;;
      volume) podman volume rm -f "$name" >/dev/null 2>&1 || true ;;
      image) podman rmi -f "$name" >/dev/null 2>&1 || true ;;
      # every image of a build labelled uavplan-ct=<run>, the intermediate ones of its stages too
      built) podman images -aq --filter "label=uavplan-ct=$name" | xargs -r podman rmi -f >/dev/null 2>&1 || true ;;
      secret) podman secret rm "$name" >/dev/null 2>&1 || true ;;
      database) psql -h 127.0.0.1 -U postgres -qc "DROP DATABASE IF EXISTS \"$name\" WITH (FORCE)" >/dev/null 2>&1 || true ;;
      dir) rm -rf "$name" ;;
    esac
  done
  return "$status"
}
trap ct_cleanup EXIT

ct_skip() {
  echo "containers: SKIPPED: $*"
  if declare -F ct_on_skip >/dev/null; then ct_on_skip; fi
  exit 0
}

ct_runtime() {
  export CONTAINERS_CONF=$PWD/tests/containers/containers.conf
  local missing=()
  command -v podman >/dev/null || missing+=(podman)
  command -v runc >/dev/null || missing+=(runc)
  command -v mmdebstrap >/dev/null || missing+=(mmdebstrap)
  if [[ ${#missing[@]} -gt 0 ]]; then
    if [[ $(id -u) -ne 0 ]] || ! command -v apt-get >/dev/null; then
      ct_skip "${missing[*]} missing, and this is not a root shell with apt-get to install them"
    fi
    local t0 i
    t0=$(ct_ms)
    for i in 1 2 3; do
      (apt-get update -qq && DEBIAN_FRONTEND=noninteractive apt-get install -y -qq podman runc mmdebstrap >"$CT_LOG/apt.log" 2>&1) && break
      [[ $i -eq 3 ]] && { tail -20 "$CT_LOG/apt.log"; echo "apt-get install podman runc mmdebstrap failed" >&2; return 1; }
      sleep 10
    done
    echo "installed ${missing[*]} (Debian's packages) in $(ct_since "$t0")"
  fi
  if ! podman info >"$CT_LOG/podman-info.txt" 2>&1; then
    ct_skip "podman cannot run here: $(tail -1 "$CT_LOG/podman-info.txt")"
  fi
  if [[ $(id -u) -ne 0 ]] && ! grep -qE "^($(id -un)|$(id -u)):" /etc/subuid 2>/dev/null; then
    ct_skip "rootless podman needs subordinate uids for $(id -un) in /etc/subuid (images hold files of several owners)"
  fi
  echo "podman $(podman version --format '{{.Client.Version}}'), runtime $(podman info --format '{{.Host.OCIRuntime.Name}}'), cgroups $(podman info --format '{{.Host.CgroupsVersion}}'), storage $(podman info --format '{{.Store.GraphDriverName}}')"
}

# The base image: Debian bookworm, minbase (apt, no docs, man pages or locales: what
# debian:bookworm-slim holds), from the machine's own Debian sources. Cached by its inputs (the
# suite, the options below, the sources and mmdebstrap's version): the tarball under CT_CACHE, the
# image as localhost/uavplan-ct-base:<key>, both kept for the next run (the cache; a changed key
# removes the older ones).
CT_BASE_OPTS=(
  --variant=minbase
  --hook-dir=/usr/share/mmdebstrap/hooks/merged-usr # merged /usr without the usrmerge package (and its perl)
  --dpkgopt='path-exclude=/usr/share/man/*'
  --dpkgopt='path-exclude=/usr/share/doc/*'
  --dpkgopt='path-include=/usr/share/doc/*/copyright'
  --dpkgopt='path-exclude=/usr/share/locale/*'
  --dpkgopt='path-exclude=/usr/share/info/*'
  --aptopt='Acquire::Languages "none"'
  --customize-hook='rm -rf "$1"/var/lib/apt/lists/* "$1"/var/cache/apt/* "$1"/var/log/apt/* "$1"/var/log/dpkg.log'
)
ct_base() {
  local sources
  sources=$(ls /etc/apt/sources.list.d/debian.sources /etc/apt/sources.list 2>/dev/null | head -1 || true)
  [[ -n $sources ]] || { echo "no Debian sources list on this machine for mmdebstrap" >&2; return 1; }
  local key
  key=$({ mmdebstrap --version; echo bookworm; printf '%s\n' "${CT_BASE_OPTS[@]}"; grep -v '^#' "$sources"; } | sha256sum | cut -c1-16)
  CT_BASE=localhost/uavplan-ct-base:$key
  local tar=$CT_CACHE/base-$key.tar t0
  t0=$(ct_ms)
  if podman image exists "$CT_BASE"; then
    echo "base image $CT_BASE: cached ($(ct_since "$t0"))"
  else
    mkdir -p "$CT_CACHE"
    if [[ ! -f $tar ]]; then
      mmdebstrap --quiet --format=tar "${CT_BASE_OPTS[@]}" bookworm "$tar.part" "$sources" </dev/null >"$CT_LOG/mmdebstrap.log" 2>&1 ||
        { tail -30 "$CT_LOG/mmdebstrap.log"; echo "mmdebstrap failed" >&2; return 1; }
      mv "$tar.part" "$tar"
      tar -xOf "$tar" ./var/lib/dpkg/status | awk '/^Package:/ { p = $2 } /^Version:/ { print p, $2 }' >"$CT_CACHE/base-$key.packages"
      echo "base: mmdebstrap bookworm minbase, $(wc -l <"$CT_CACHE/base-$key.packages") packages, $(du -m "$tar" | cut -f1) MB in $(ct_since "$t0")"
    else
      echo "base: $tar (cached)"
    fi
    t0=$(ct_ms)
    podman import -q "$tar" "$CT_BASE" >/dev/null 2>"$CT_LOG/import.log" ||
      ct_skip "podman cannot store an image here: $(tail -1 "$CT_LOG/import.log")"
    echo "base image $CT_BASE imported in $(ct_since "$t0")"
    # older keys: their images and tarballs are no cache any more
    podman images --format '{{.Repository}}:{{.Tag}}' localhost/uavplan-ct-base | grep -vx "$CT_BASE" | xargs -r podman rmi >/dev/null 2>&1 || true
    find "$CT_CACHE" -maxdepth 1 -name 'base-*' ! -name "base-$key.*" -delete
  fi
  # podman can run a container here, or the whole step is skipped
  if ! podman run --rm --network host "$CT_BASE" true >"$CT_LOG/probe.log" 2>&1; then
    ct_skip "podman cannot run a container here: $(tail -1 "$CT_LOG/probe.log")"
  fi
}

# The service image from docker/Dockerfile's runtime stage, with UAVPLAN_BINARY=prebuilt: the
# build context is a directory holding the binary (debug info stripped, symbols kept, as the
# builder stage does) and config/default.toml, so the Rust image is never needed. The gateway image:
# docker/gateway.Dockerfile on the same base (apt-get install nginx during the build).
ct_images() {
  local bin=$1 ctx t0
  ctx=$(mktemp -d)
  ct_track dir "$ctx"
  mkdir -p "$ctx/config"
  objcopy --strip-debug "$bin" "$ctx/uavplan"
  cp config/default.toml "$ctx/config/"
  CT_IMAGE=localhost/$CT_PREFIX-uavplan:latest
  CT_GATEWAY=localhost/$CT_PREFIX-gateway:latest
  t0=$(ct_ms)
  ct_track built "$CT_RUN"
  podman build -q --format docker --label "uavplan-ct=$CT_RUN" --pull=never --network host \
    -f docker/Dockerfile \
    --build-arg UAVPLAN_BINARY=prebuilt --build-arg UAVPLAN_BASE="$CT_BASE" \
    -t "$CT_IMAGE" "$ctx" >"$CT_LOG/build-uavplan.log" 2>&1 ||
    { cat "$CT_LOG/build-uavplan.log"; return 1; }
  echo "image $CT_IMAGE (docker/Dockerfile: its last stage, runtime, with UAVPLAN_BINARY=prebuilt) built in $(ct_since "$t0")"
  t0=$(ct_ms)
  podman build -q --format docker --label "uavplan-ct=$CT_RUN" --pull=never --network host \
    -f docker/gateway.Dockerfile --build-arg UAVPLAN_BASE="$CT_BASE" \
    -t "$CT_GATEWAY" docker >"$CT_LOG/build-gateway.log" 2>&1 ||
    { cat "$CT_LOG/build-gateway.log"; return 1; }
  echo "image $CT_GATEWAY (docker/gateway.Dockerfile, nginx $(podman run --rm --network host "$CT_GATEWAY" nginx -v 2>&1 | sed 's/.*nginx\///')) built in $(ct_since "$t0")"
}

# Sets up whatever the caller did not get from tests/containers/run.sh (CT_BASE, CT_IMAGE,
# CT_GATEWAY in the environment): so each script also runs on its own.
ct_setup() {
  local bin=${1:-target/release/uavplan}
  if [[ -n ${CT_IMAGE:-} ]]; then
    export CONTAINERS_CONF=$PWD/tests/containers/containers.conf
  else
    ct_runtime
    [[ -x $bin ]] || cargo build --release --locked --bin uavplan
    ct_base
    ct_images "$bin"
  fi
}

ct_free_ports() {
  python3 - "$1" <<'PY'
import socket, sys
socks = [socket.socket() for _ in range(int(sys.argv[1]))]
for s in socks:
    s.bind(("127.0.0.1", 0))
print(" ".join(str(s.getsockname()[1]) for s in socks))
PY
}

ct_wait_http() {
  local url=$1 limit=${2:-30} t0
  t0=$(ct_ms)
  while (($(ct_ms) - t0 < limit * 1000)); do
    [[ $(curl -s -o /dev/null -w '%{http_code}' "$url" 2>/dev/null) == 200 ]] && return 0
    sleep 0.1
  done
  echo "$url did not answer 200 within $limit s" >&2
  return 1
}

# A fresh database on the machine's PostgreSQL (127.0.0.1:5432, user postgres), dropped at exit:
# `ct_database NAME` sets CT_DATABASE_URL.
ct_database() {
  pg_isready -q -h 127.0.0.1 -p 5432 || { echo "PostgreSQL does not answer on 127.0.0.1:5432 (.ci/run starts it)" >&2; return 1; }
  local db=uavplan_ct_${CT_RUN//-/_}_$1
  ct_track database "$db"
  psql -h 127.0.0.1 -U postgres -qc "CREATE DATABASE $db"
  CT_DATABASE_URL="postgres://postgres@127.0.0.1:5432/$db"
}

# podman run, with its stderr kept in the log (podman says there that it has no systemd for the
# HEALTHCHECK's timer: the scripts run `podman healthcheck run` themselves, which is what it runs).
ct_run() {
  local name=$1
  shift
  ct_track container "$name"
  podman run -d --name "$name" --network host "$@" >/dev/null 2>>"$CT_LOG/podman.log" ||
    { tail -5 "$CT_LOG/podman.log"; return 1; }
}
