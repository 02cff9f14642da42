#!/usr/bin/env python3
"""Soak benchmark for issue #6 (not a test): N mixed requests on loopback against `uavplan serve
--workers 2` with the SQLite store and API keys for three tenants, in R rounds. Each round: submits
(some retried with an Idempotency-Key), polls, event streams (header or ?access_token=), cancels,
cross-tenant reads and malformed bodies; then every job accepted in the round is polled to its end,
the SQLite file (+ WAL) is measured, the script waits for eviction (job_ttl_s = 20) and measures again.

Checks: zero 5xx, zero lost accepted jobs (every accepted job ends succeeded or, if we cancelled it,
cancelled), every cross-tenant read is 404, and the file stays bounded over the rounds.

    cargo build --release && python3 benches/soak.py --requests 10000

`queue_capacity` is set to 4096, above what this load can queue, so that the queue never sheds: the
503 backpressure path is covered by the tests (a full queue sheds and recovers), and here any 5xx
counts as a failure. Talks only to 127.0.0.1. Standard library only. Bounded in count and time."""
import argparse, json, os, random, shutil, subprocess, sys, tempfile, threading, time, urllib.error, urllib.request

ap = argparse.ArgumentParser()
ap.add_argument("--requests", type=int, default=10000)
ap.add_argument("--rounds", type=int, default=3)
ap.add_argument("--port", type=int, default=18282)
ap.add_argument("--clients", type=int, default=8)
a = ap.parse_args()
root = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
s1 = json.load(open(os.path.join(root, "examples/scenarios/paper-s1.json")))
data = tempfile.mkdtemp(prefix="uavplan-soak-")
base = f"http://127.0.0.1:{a.port}"
TTL = 20
tenants = {f"farm-{c}": f"soak-key-of-farm-{c}-0123456789" for c in "abc"}
env = dict(os.environ, UAVPLAN_QUEUE_CAPACITY="4096", UAVPLAN_LOG_FILTER="warn", UAVPLAN_JOB_TTL_S=str(TTL),
           UAVPLAN_AUTH="api_key", UAVPLAN_API_KEYS=",".join(f"{t}:{k}" for t, k in tenants.items()))
srv = subprocess.Popen([os.path.join(root, "target/release/uavplan"), "serve", "--bind", f"127.0.0.1:{a.port}",
                        "--workers", "2", "--data-dir", data], env=env)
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

def req(method, path, body=None, headers=None, key=None, timeout=60):
    h = dict(headers or {})
    if key:
        h["Authorization"] = f"Bearer {key}"
    r = urllib.request.Request(base + path, data=body, method=method, headers=h)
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
counts, statuses, cancelled, violations = {}, {}, set(), []
accepted = {}  # id -> tenant, all rounds
budget = [0]
names = list(tenants)

def body(seed, iters):
    b = dict(s1); b["planner"] = {"seed": seed, "iterations": iters, "population": 20}
    return json.dumps(b).encode()

def note(kind, status):
    with lock:
        counts[kind] = counts.get(kind, 0) + 1
        statuses[status] = statuses.get(status, 0) + 1

def client(k, round_ids):
    rnd = random.Random(k * 1000 + len(accepted))
    me = names[k % len(names)]
    key = tenants[me]
    while True:
        with lock:
            if budget[0] <= 0:
                return
            budget[0] -= 1
            mine = [i for i in round_ids if accepted[i] == me]
            theirs = [i for i in round_ids if accepted[i] != me]
        op = rnd.random()
        if op < 0.25 or not mine:
            ikey = f"k{rnd.randrange(400)}" if rnd.random() < 0.3 else None
            seed = int(ikey[1:]) if ikey else rnd.randrange(10**6)
            h = {"Content-Type": "application/json"}
            if ikey:
                h["Idempotency-Key"] = ikey
            s, b = req("POST", "/v1/plans", body(seed, rnd.choice([20, 50, 100])), h, key)
            note("submit", s)
            if s in (200, 202):
                jid = json.loads(b)["id"]
                with lock:
                    if jid not in accepted:
                        accepted[jid] = me
                        round_ids.append(jid)
        elif op < 0.60:
            s, _ = req("GET", f"/v1/plans/{rnd.choice(mine)}", key=key)
            note("poll", s)
        elif op < 0.65 and theirs:
            jid = rnd.choice(theirs)
            path = rnd.choice([f"/v1/plans/{jid}", f"/v1/plans/{jid}/path.geojson", f"/v1/plans/{jid}/events"])
            s, _ = req("GET", path, key=key)
            note("cross-tenant", s)
            if s != 404:
                with lock:
                    violations.append((path, me, s))
        elif op < 0.72:
            jid = rnd.choice(mine)
            if rnd.random() < 0.5:
                s, _ = req("GET", f"/v1/plans/{jid}/events", key=key)
            else:
                s, _ = req("GET", f"/v1/plans/{jid}/events?access_token={key}")
            note("stream", s)
        elif op < 0.77:
            jid = rnd.choice(mine)
            s, _ = req("POST", f"/v1/plans/{jid}/cancel", key=key)
            note("cancel", s)
            if s == 202:
                with lock:
                    cancelled.add(jid)
        else:
            bad = rnd.choice([b"{not json", b"[]", json.dumps({"terrain": {"kind": "peaks", "size": [-1, 1, 1], "peaks": []}, "mission": {"start": [0, 0, 0], "goal": [1, 1, 1]}}).encode(), b"\xff\xfe", json.dumps(dict(s1, extra=1)).encode()])
            no_key = rnd.random() < 0.1
            s, _ = req("POST", "/v1/plans", bad, {"Content-Type": rnd.choice(["application/json", "text/plain"])}, None if no_key else key)
            note("unauthenticated" if no_key else "malformed", s)

dbf = os.path.join(data, "uavplan.sqlite")
size = lambda: sum(os.path.getsize(p) for p in [dbf, dbf + "-wal"] if os.path.exists(p))
lost, ended, sizes, load_s = [], {}, [], 0.0
per_round = a.requests // a.rounds
for r in range(a.rounds):
    budget[0] = per_round if r < a.rounds - 1 else a.requests - per_round * (a.rounds - 1)
    round_ids = []
    t0 = time.time()
    ths = [threading.Thread(target=client, args=(k, round_ids)) for k in range(a.clients)]
    [t.start() for t in ths]; [t.join() for t in ths]
    load_s += time.time() - t0
    deadline = time.time() + 300
    for jid in list(round_ids):
        while True:
            s, b = req("GET", f"/v1/plans/{jid}", key=tenants[accepted[jid]])
            v = json.loads(b) if s == 200 else {}
            if s == 200 and v.get("done"):
                ended[v["status"]] = ended.get(v["status"], 0) + 1
                if v["status"] != "succeeded" and not (v["status"] == "cancelled" and jid in cancelled):
                    lost.append((jid, v["status"]))
                break
            if s == 404 or time.time() > deadline:
                lost.append((jid, s)); break
            time.sleep(0.05)
    loaded = size()
    time.sleep(2 * TTL + 2)  # finished jobs are evicted after job_ttl_s; the evictor runs every job_ttl_s
    gone, _ = req("GET", f"/v1/plans/{round_ids[0]}", key=tenants[accepted[round_ids[0]]])
    sizes.append((len(round_ids), loaded, size(), gone))
stop.set(); srv.terminate(); srv.wait(timeout=30)
five = sum(v for k, v in statuses.items() if k >= 500)
print(f"requests {sum(counts.values())} in {load_s:.1f} s of load by {a.clients} clients, 3 tenants, {a.rounds} rounds: {dict(sorted(counts.items()))}")
print(f"statuses {dict(sorted(statuses.items()))}; 5xx: {five}")
print(f"accepted jobs {len(accepted)}: ended {ended}; lost {len(lost)} {lost[:5]}")
print(f"cross-tenant reads answered other than 404: {len(violations)} {violations[:5]}")
for i, (n, loaded, evicted, gone) in enumerate(sizes):
    print(f"round {i + 1}: {n} jobs; SQLite file+WAL {loaded / 1024:.0f} KiB after the round, {evicted / 1024:.0f} KiB after eviction (first job of the round now {gone})")
print(f"peak RSS {peak[0] / 1024:.1f} MiB; exit {srv.returncode}")
shutil.rmtree(data, ignore_errors=True)
sys.exit(1 if five or lost or violations or srv.returncode != 0 else 0)
