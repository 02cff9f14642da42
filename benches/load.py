#!/usr/bin/env python3
"""Load benchmark for issue #3 (not a test): N paper-s1 jobs at default settings submitted as fast as
possible to a local `uavplan serve --workers 2`, 503s retried after Retry-After; reports throughput,
submit->result latency percentiles, GET /v1/plans/{id} latency under load and the server's peak RSS.

    cargo build --release && python3 benches/load.py --jobs 200

Talks only to 127.0.0.1. Standard library only."""
import argparse, json, os, subprocess, sys, threading, time, urllib.request, urllib.error

ap = argparse.ArgumentParser()
ap.add_argument("--jobs", type=int, default=200)
ap.add_argument("--port", type=int, default=18181)
ap.add_argument("--clients", type=int, default=16)
a = ap.parse_args()
root = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
body = open(os.path.join(root, "examples/scenarios/paper-s1.json"), "rb").read()
base = f"http://127.0.0.1:{a.port}"
env = dict(os.environ, UAVPLAN_QUEUE_CAPACITY="64", UAVPLAN_LOG_FILTER="warn")
srv = subprocess.Popen([os.path.join(root, "target/release/uavplan"), "serve", "--bind", f"127.0.0.1:{a.port}", "--workers", "2"], env=env)
peak = [0]
stop = threading.Event()

def rss():
    while not stop.is_set():
        try:
            for line in open(f"/proc/{srv.pid}/status"):
                if line.startswith("VmRSS:"):
                    peak[0] = max(peak[0], int(line.split()[1]))
        except OSError:
            pass
        time.sleep(0.02)

def req(method, path, data=None, headers=None):
    r = urllib.request.Request(base + path, data=data, method=method, headers=headers or {})
    try:
        with urllib.request.urlopen(r, timeout=60) as resp:
            return resp.status, resp.headers, resp.read()
    except urllib.error.HTTPError as e:
        return e.code, e.headers, e.read()

for _ in range(100):
    try:
        if req("GET", "/livez")[0] == 200:
            break
    except Exception:
        time.sleep(0.05)
threading.Thread(target=rss, daemon=True).start()
lat, get_lat, retries, failed = [], [], [0], []
lock = threading.Lock()
todo = list(range(a.jobs))

def client():
    while True:
        with lock:
            if not todo:
                return
            todo.pop()
        t0 = time.perf_counter()
        while True:
            s, h, b = req("POST", "/v1/plans", body, {"Content-Type": "application/json"})
            if s == 503:
                with lock:
                    retries[0] += 1
                time.sleep(float(h.get("Retry-After", "1")))
                continue
            break
        if s != 202:
            failed.append(s); continue
        jid = json.loads(b)["id"]
        while True:
            g0 = time.perf_counter()
            s, _, b = req("GET", f"/v1/plans/{jid}")
            with lock:
                get_lat.append(time.perf_counter() - g0)
            v = json.loads(b)
            if v["done"]:
                break
            time.sleep(0.01)
        with lock:
            lat.append(time.perf_counter() - t0)
            if v["status"] != "succeeded" or not v["result"]["feasible"]:
                failed.append(v["status"])

t = time.perf_counter()
ths = [threading.Thread(target=client) for _ in range(a.clients)]
[x.start() for x in ths]; [x.join() for x in ths]
wall = time.perf_counter() - t
stop.set()
srv.terminate(); srv.wait(timeout=30)
q = lambda v, p: sorted(v)[min(len(v) - 1, int(p * len(v)))] * 1e3
print(f"jobs {a.jobs}, clients {a.clients}, workers 2: succeeded+feasible {len(lat) - len(failed)}/{a.jobs}, failed {failed}, 503 retries {retries[0]}")
print(f"throughput {len(lat) / wall:.1f} jobs/s over {wall:.2f} s")
print(f"submit->result p50 {q(lat, .5):.0f} ms, p99 {q(lat, .99):.0f} ms")
print(f"GET /v1/plans/{{id}} under load ({len(get_lat)} requests): p50 {q(get_lat, .5):.2f} ms, p99 {q(get_lat, .99):.2f} ms")
print(f"server peak RSS {peak[0] / 1024:.1f} MiB; exit code {srv.returncode}")
