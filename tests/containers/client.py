"""The jobs API as the container tests use it (standard library only).

    client.py submit BASE SCENARIO [--origin] [--seed N] [--iterations N]
                                                           prints the new job's id
    client.py wait BASE ID running|finished [--timeout S]  waits for the job; prints "STATUS attempts=N"
    client.py check BASE ID...                             every job succeeded: prints "STATUS attempts=N digest"
                                                           per job, exits 1 naming any other
    client.py stream BASE ID                               reads /events to the end; prints what arrived when
    client.py export BASE ID NAME                          GET /v1/plans/ID/NAME (mission.plan, …), checks it

    client.py submitter BASE SCENARIO SECONDS INTERVAL     submits every INTERVAL s for SECONDS s (or until
                                                           SIGTERM), no retries: prints the accepted ids, then
                                                           "answers CODE:COUNT …"

BASE is e.g. http://127.0.0.1:8080; UAVPLAN_KEY, when set, is sent as a bearer key. A request that
cannot reach the service is tried again for up to 10 s (a container starting); any HTTP error
answer is an error, reported as it is (the submitter counts them instead).
"""

import hashlib
import json
import os
import signal
import sys
import time
import urllib.error
import urllib.request

FINISHED = {"succeeded", "failed", "cancelled"}
# a geo-reference for scenarios that have none, so that mission files can be exported
ORIGIN = {"lat": 47.0, "lon": 8.5, "alt_m": 450.0}


def request(method, url, body=None, timeout=30, headers=None):
    headers = dict(headers or {})
    if body is not None:
        headers["Content-Type"] = "application/json"
    if os.environ.get("UAVPLAN_KEY"):
        headers["Authorization"] = "Bearer " + os.environ["UAVPLAN_KEY"]
    deadline = time.monotonic() + 10
    while True:
        req = urllib.request.Request(url, data=body, method=method, headers=headers)
        try:
            return urllib.request.urlopen(req, timeout=timeout)
        except urllib.error.HTTPError as e:
            raise SystemExit(f"{method} {url}: {e.code} {e.read()[:300]!r}")
        except (urllib.error.URLError, ConnectionError) as e:
            if time.monotonic() >= deadline:  # nothing listening (yet): a restart
                raise SystemExit(f"{method} {url}: {e}")
            time.sleep(0.2)


def job(base, job_id):
    with request("GET", f"{base}/v1/plans/{job_id}") as r:
        return json.load(r)


def submit(base, scenario, origin, seed, iterations):
    with open(scenario) as f:
        body = json.load(f)
    if origin:
        body["mission"].setdefault("origin", ORIGIN)
    if seed is not None:
        body.setdefault("planner", {})["seed"] = seed
    if iterations is not None:
        body.setdefault("planner", {})["iterations"] = iterations
    with request("POST", f"{base}/v1/plans", json.dumps(body).encode()) as r:
        rec = json.load(r)
    print(rec["id"])


def wait(base, job_id, what, timeout):
    deadline = time.monotonic() + timeout
    while True:
        rec = job(base, job_id)
        done = rec["status"] in FINISHED
        if done or (what == "running" and rec["status"] == "running"):
            print(f"{rec['status']} attempts={rec.get('attempts')}")
            return
        if time.monotonic() > deadline:
            raise SystemExit(f"job {job_id} still {rec['status']} after {timeout} s")
        time.sleep(0.1)


def digest(rec):
    """The path's SHA-256 (12 hex digits): the same request and seed give the same path."""
    wps = rec.get("result", {}).get("waypoints")
    return hashlib.sha256(json.dumps(wps).encode()).hexdigest()[:12] if wps else "-"


def check(base, ids):
    bad = []
    for job_id in ids:
        rec = job(base, job_id)
        print(f"{job_id} {rec['status']} attempts={rec.get('attempts')} path={digest(rec)}")
        if rec["status"] != "succeeded":
            bad.append(f"{job_id} {rec['status']} {json.dumps(rec.get('error'))}")
    if bad:
        raise SystemExit("not succeeded: " + "; ".join(bad))


def stream(base, job_id):
    """Reads the event stream to its end. Prints the events by kind, when the first progress and
    the result arrived, and in how many distinct 100 ms slots progress came: an unbuffered stream
    spreads progress over the job's run; a buffered one delivers it with the result, at the end."""
    t0 = time.monotonic()
    kinds, arrivals, event, last, ended = {}, [], None, None, None
    with request("GET", f"{base}/v1/plans/{job_id}/events", timeout=120) as r:
        ctype = r.headers.get("Content-Type", "")
        for raw in r:
            line = raw.decode().rstrip("\n")
            if line.startswith("event:"):
                event = line[6:].strip()
            elif line == "" and event:
                kinds[event] = kinds.get(event, 0) + 1
                if event == "progress":
                    arrivals.append(time.monotonic() - t0)
                last, event = event, None
                if last in ("result", "error"):
                    ended = time.monotonic() - t0
                    break
    slots = len({int(a * 10) for a in arrivals})
    summary = " ".join(f"{k}={v}" for k, v in sorted(kinds.items()))
    first = f"{arrivals[0]:.2f}" if arrivals else "-"
    print(f"{summary}; progress from {first} s, in {slots} distinct 100 ms slots, the {last} at "
          f"{ended or 0:.2f} s; {ctype}")
    if last != "result" or "text/event-stream" not in ctype:
        raise SystemExit("the stream did not end with a result")
    if not arrivals or ended - arrivals[0] < 0.5:
        raise SystemExit("progress came only with the result: the stream was buffered")


def export(base, job_id, name):
    with request("GET", f"{base}/v1/plans/{job_id}/{name}") as r:
        data = r.read()
        feasible = r.headers.get("X-Uavplan-Feasible")
    if name.endswith(".plan"):
        items = json.loads(data)["mission"]["items"]
        print(f"{name}: {len(data)} bytes, {len(items)} mission items, X-Uavplan-Feasible: {feasible}")
        if not items:
            raise SystemExit(f"{name} has no mission items")
    else:
        print(f"{name}: {len(data)} bytes, X-Uavplan-Feasible: {feasible}")


def submitter(base, scenario, seconds, interval):
    with open(scenario) as f:
        body = json.load(f)
    answers, end, seed = {}, time.monotonic() + seconds, 100
    stop = []
    signal.signal(signal.SIGTERM, lambda *_: stop.append(1))  # SIGTERM: tally and exit
    while time.monotonic() < end and not stop:
        seed += 1
        body.setdefault("planner", {})["seed"] = seed
        req = urllib.request.Request(f"{base}/v1/plans", data=json.dumps(body).encode(), method="POST",
                                     headers={"Content-Type": "application/json"})
        try:
            with urllib.request.urlopen(req, timeout=30) as r:
                code = r.status
                print(json.load(r)["id"], flush=True)
        except urllib.error.HTTPError as e:
            code = e.code
        except (urllib.error.URLError, ConnectionError) as e:
            code = f"unreachable ({e})"
        answers[code] = answers.get(code, 0) + 1
        time.sleep(interval)
    print("answers " + " ".join(f"{k}:{v}" for k, v in sorted(answers.items(), key=str)))


def main(argv):
    cmd, base = argv[0], argv[1].rstrip("/")
    if cmd == "submit":
        seed = int(argv[argv.index("--seed") + 1]) if "--seed" in argv else None
        iterations = int(argv[argv.index("--iterations") + 1]) if "--iterations" in argv else None
        submit(base, argv[2], "--origin" in argv, seed, iterations)
    elif cmd == "wait":
        timeout = float(argv[argv.index("--timeout") + 1]) if "--timeout" in argv else 120
        wait(base, argv[2], argv[3], timeout)
    elif cmd == "check":
        check(base, argv[2:])
    elif cmd == "stream":
        stream(base, argv[2])
    elif cmd == "submitter":
        submitter(base, argv[2], float(argv[3]), float(argv[4]))
    elif cmd == "export":
        export(base, argv[2], argv[3])
    else:
        raise SystemExit(__doc__)


if __name__ == "__main__":
    main(sys.argv[1:])
