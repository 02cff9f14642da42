# Sourced by the test scripts: `start_server OUT [VAR=value …]` builds target/release/uavplan if
# missing, starts it on a free loopback port with the memory store (plus the given environment),
# logs to OUT/server.log, waits for /livez, sets BASE and SERVER, and stops it when the script exits.
start_server() {
  local out=$1
  shift
  [[ -x target/release/uavplan ]] || cargo build --release --locked --bin uavplan
  local port
  port=$(python3 -c 'import socket; s=socket.socket(); s.bind(("127.0.0.1",0)); print(s.getsockname()[1])')
  BASE="http://127.0.0.1:$port"
  mkdir -p "$out"
  env UAVPLAN_STORE=memory UAVPLAN_LOG_FILTER=warn "$@" \
    target/release/uavplan serve --bind "127.0.0.1:$port" 2>"$out/server.log" &
  SERVER=$!
  trap 'kill $SERVER 2>/dev/null || true' EXIT
  for _ in $(seq 100); do
    curl -fs "$BASE/livez" >/dev/null && return 0
    sleep 0.1
  done
  echo "the server did not answer /livez; its log:" >&2
  cat "$out/server.log" >&2
  return 1
}
