#!/usr/bin/env python3
"""Soak benchmark for issue #6 (not a test): N mixed requests on loopback against `uavplan serve
--workers 2` with the SQLite store — submits (some with Idempotency-Key retries), polls, event streams,
cancels and malformed bodies — then checks: zero 5xx, zero lost accepted jobs (every accepted job ends
succeeded or, if we cancelled it, cancelled), peak RSS, and the SQLite file size before and after
eviction (job_ttl_s = 30).

    cargo build --release && python3 benches/soak.py --requests 10000

Talks only to 127.0.0.1. Standard library only. Bounded in count and time."""
import argparse, json, os, random, shutil, subprocess, tempfile, threading, time, urllib.error, urllib.request

ap = argparse.ArgumentParser()
ap.add_argument("--requests", type=int, default=10000)
ap.add_argument("--port", type=int, default=18282)
ap.add_argument("--clients", type=int, default=8)
a = ap.parse_args()
root = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
s1 = json.load(open(os.path.join(root, "examples/scenarios/paper-s1.json")))
data = tempfile.mkdtemp(prefix="uavplan-soak-")
base = f"http://127.0.0.1:{a.port}"
env = dict(os.environ, UAVPLAN_QUEUE_CAPACITY="32", UAVPLAN_LOG_FILTER="warn", UAVPLAN_JOB_TTL_S="30")
srv = subprocess.Popen([os.path.join(root, "target/release/uavplan"), "serve", "--bind", f"127.0.0.1:{a.port}", "--workers", "2", "--data-dir", data], env=env)
peak, stop = [0], threading.Event()

def rss():
    while not stop.is_set():
        try:
            for line in open(f"/proc/{srv.pid}/status"):
                if line.startswith("VmRSS:"):
                    peak[0] = max(peak[0], int(line.split()[1]))
        except OSError:
            pass
        time.sleep(0.05)

def req(method, path, body=None, headers=None, timeout=60):
    r = urllib.request.Request(base + path, data=body, method=method, headers=headers or {})
    try:
        with urllib.request.urlopen(r, timeout=timeout) as resp:
            return resp.status, resp.read()
    except urllib.error.HTTPError as e:
        return e.code, e.read()

for _ in range(200):
    try:
        if req("GET", "/livez")[0] == 200:
            break
    except Exception:
        time.sleep(0.05)
threading.Thread(target=rss, daemon=True).start()
lock = threading.Lock()
counts, statuses, accepted, cancelled = {}, {}, set(), set()
budget = [a.requests]

def body(seed, iters):
    b = dict(s1); b["planner"] = {"seed": seed, "iterations": iters, "population": 20}
    return json.dumps(b).encode()

def note(kind, status):
    with lock:
        counts[kind] = counts.get(kind, 0) + 1
        statuses[status] = statuses.get(status, 0) + 1

def client(k):
    rnd = random.Random(k)
    while True:
        with lock:
            if budget[0] <= 0:
                return
            budget[0] -= 1
        op = rnd.random()
        ids = list(accepted)
        if op < 0.25 or not ids:
            key = f"k{rnd.randrange(400)}" if rnd.random() < 0.3 else None
            seed = int(key[1:]) if key else rnd.randrange(10**6)
            h = {"Content-Type": "application/json"}
            if key:
                h["Idempotency-Key"] = key
            s, b = req("POST", "/v1/plans", body(seed, rnd.choice([20, 50, 100])), h)
            note("submit", s)
            if s in (200, 202):
                with lock:
                    accepted.add(json.loads(b)["id"])
            elif s == 503:
                time.sleep(0.05)
        elif op < 0.65:
            s, _ = req("GET", f"/v1/plans/{rnd.choice(ids)}")
            note("poll", s)
        elif op < 0.72:
            s, _ = req("GET", f"/v1/plans/{rnd.choice(ids)}/events", timeout=60)
            note("stream", s)
        elif op < 0.77:
            jid = rnd.choice(ids)
            s, _ = req("POST", f"/v1/plans/{jid}/cancel")
            note("cancel", s)
            if s == 202:
                with lock:
                    cancelled.add(jid)
        else:
            bad = rnd.choice([b"{not json", b"[]", json.dumps({"terrain": {"kind": "peaks", "size": [-1, 1, 1], "peaks": []}, "mission": {"start": [0, 0, 0], "goal": [1, 1, 1]}}).encode(), b"\xff\xfe", json.dumps(dict(s1, extra=1)).encode()])
            s, _ = req("POST", "/v1/plans", bad, {"Content-Type": rnd.choice(["application/json", "text/plain"])})
            note("malformed", s)

t0 = time.time()
ths = [threading.Thread(target=client, args=(k,)) for k in range(a.clients)]
[t.start() for t in ths]; [t.join() for t in ths]
load_s = time.time() - t0
# every accepted job must end succeeded (or cancelled if we cancelled it)
lost, ended = [], {}
deadline = time.time() + 300
for jid in list(accepted):
    while True:
        s, b = req("GET", f"/v1/plans/{jid}")
        v = json.loads(b) if s == 200 else {}
        if s == 200 and v.get("done"):
            ended[v["status"]] = ended.get(v["status"], 0) + 1
            if v["status"] != "succeeded" and not (v["status"] == "cancelled" and jid in cancelled):
                lost.append((jid, v["status"]))
            break
        if s == 404 or time.time() > deadline:
            lost.append((jid, s)); break
        time.sleep(0.05)
dbf = os.path.join(data, "uavplan.sqlite")
size = lambda: sum(os.path.getsize(p) for p in [dbf, dbf + "-wal"] if os.path.exists(p))
before = size()
time.sleep(65)  # job_ttl_s = 30; the evictor runs every min(ttl, 60) = 30 s
s, _ = req("GET", f"/v1/plans/{next(iter(accepted))}")
after = size()
stop.set(); srv.terminate(); srv.wait(timeout=30)
five = sum(v for k, v in statuses.items() if k >= 500 and k != 503)
print(f"requests {sum(counts.values())} in {load_s:.1f} s by {a.clients} clients: {dict(sorted(counts.items()))}")
print(f"statuses {dict(sorted(statuses.items()))}; 5xx other than 503 backpressure: {five}")
print(f"accepted jobs {len(accepted)}: ended {ended}; lost {len(lost)} {lost[:5]}")
print(f"peak RSS {peak[0] / 1024:.1f} MiB; SQLite file+WAL {before / 1024:.0f} KiB after the load, {after / 1024:.0f} KiB after eviction (first job now {s}); exit {srv.returncode}")
shutil.rmtree(data, ignore_errors=True)
