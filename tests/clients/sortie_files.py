"""Checks uavplan's mission files of a mission in sorties, and the default (simplified) files, with
readers nobody here wrote (run by tests/clients/mission_files.sh, after mission_files.py).

usage: sortie_files.py BASE_URL OUT_DIR

- coverage-ridge with ORIGIN and a 600 Wh battery flies in sorties: `mission.plan` without `?sortie`
  is a 409 naming `?sortie=1..N`; `sorties.zip` is opened with Python's zipfile (CRCs checked, the
  names `sortie-k.plan`, `sortie-k.waypoints` in order), every `.waypoints` in it is read by pymavlink
  and every `.plan` checked by QGroundControl's loader rules: one takeoff at the sortie's base (home
  on the ground under it), one land where it returns to (`returns_to_wgs84`, itself checked against
  PROJ), only that sortie's waypoints, in order, and the sprayer on and off around each of its spray
  segments; each file is byte for byte `mission.waypoints?sortie=k`.
- farm-grid's default files (simplified to 0.5 m) hold planned waypoints only, in order, both ends
  included, fewer than half of them.

Expected positions are the job's local waypoints converted by pyproj (mission_files.expected_waypoints).
"""

import json
import os
import sys
import zipfile

from pymavlink import mavwp

from mission_files import (DEG_TOL, ALT_TOL, LAND, ORIGIN, SET_ACTUATOR, SPRAYER, TAKEOFF, WAYPOINT,
                           check_plan_loads_in_qgc, check_wire, expected_waypoints, fetch, http, near,
                           plan_job, with_origin)


def planned_subsequence(got, expected):
    """Every (lat, lon, alt) of `got` is one of `expected`, in order, and both ends are `expected`'s."""
    def same(g, e):
        return abs(g[0] - e[0]) <= DEG_TOL and abs(g[1] - e[1]) <= DEG_TOL and abs(g[2] - e[2]) <= ALT_TOL
    rest = iter(expected)
    ends = same(got[0], expected[0]) and same(got[-1], expected[-1])
    return ends and all(any(same(g, e) for e in rest) for g in got)


def waypoints_of(path):
    """The items pymavlink reads from a `.waypoints` file."""
    loader = mavwp.MAVWPLoader()
    return [loader.wp(i) for i in range(loader.load(path))]


def check_default_simplified(base, out_dir):
    """farm-grid's default files (tolerance_m = 0.5) keep planned waypoints only, fewer of them."""
    with open("examples/scenarios/farm-grid.json") as f:
        scenario = json.load(f)
    job = plan_job(base, scenario)
    expected = expected_waypoints(scenario["mission"]["origin"], job["result"]["waypoints"])
    prefix = f"/v1/plans/{job['id']}"
    path, _ = fetch(base, f"{prefix}/mission.waypoints", out_dir, "farm-grid.waypoints")
    items = waypoints_of(path)
    assert (items[1].command, items[-1].command) == (TAKEOFF, LAND)
    wps = [(w.x, w.y, w.z) for w in items[2:] if w.command == WAYPOINT]
    assert len(wps) < len(expected) / 2, (len(wps), len(expected))
    assert planned_subsequence(wps, expected), "the default .waypoints holds other points than planned ones"
    _, raw = fetch(base, f"{prefix}/mission.plan", out_dir, "farm-grid.plan")
    plan = json.loads(raw)
    check_plan_loads_in_qgc(plan)
    pos = [tuple(it["params"][4:7]) for it in plan["mission"]["items"] if it["command"] == WAYPOINT]
    assert planned_subsequence(pos, expected) and len(pos) == len(wps)
    print(f"pymavlink + QGC rules: the default files keep {len(wps)} of {len(expected)} planned waypoints "
          f"({len(raw)} bytes of .plan)")


def check_sortie_waypoints(path, mine, sprays, back):
    """One sortie's `.waypoints`: home under its base, one takeoff, its own waypoints, its sprays, one land
    at `back` (returns_to_wgs84)."""
    items = waypoints_of(path)
    cmds = [w.command for w in items[1:]]
    assert cmds[0] == TAKEOFF and cmds.count(TAKEOFF) == 1, f"{path}: one takeoff, first"
    assert cmds[-1] == LAND and cmds.count(LAND) == 1, f"{path}: one land, last"
    assert cmds.count(SPRAYER) == 2 * sprays, f"{path}: {cmds.count(SPRAYER)} sprayer commands"
    home = items[0]
    assert abs(home.x - mine[0][0]) <= DEG_TOL and abs(home.y - mine[0][1]) <= DEG_TOL and home.z < mine[0][2]
    wps = [(w.x, w.y, w.z) for w in items[2:] if w.command == WAYPOINT]
    assert planned_subsequence(wps, mine), f"{path}: not its sortie's waypoints"
    land = items[-1]
    near((land.x, land.y, land.z), mine[-1], f"{path}: land")
    near((land.x, land.y, land.z), (back["lat"], back["lon"], back["alt_m"]), f"{path}: returns_to_wgs84")
    for w in items:
        check_wire(w)
    return len(items)


def check_sortie_plan(plan, mine, sprays):
    check_plan_loads_in_qgc(plan)
    items = plan["mission"]["items"]
    cmds = [it["command"] for it in items]
    assert cmds[0] == TAKEOFF and cmds.count(TAKEOFF) == 1 and cmds[-1] == LAND and cmds.count(LAND) == 1
    assert cmds.count(SET_ACTUATOR) == 2 * sprays, "PX4 sprayer on and off per spray segment"
    pos = [tuple(it["params"][4:7]) for it in items if it["command"] == WAYPOINT]
    assert planned_subsequence(pos, mine), "a .plan with other points than its sortie's"
    home = plan["mission"]["plannedHomePosition"]
    assert abs(home[0] - mine[0][0]) <= DEG_TOL and abs(home[1] - mine[0][1]) <= DEG_TOL


def check_sorties(base, out_dir):
    """coverage-ridge on a 600 Wh battery: 409 without ?sortie, then every file of sorties.zip."""
    scenario = with_origin("coverage-ridge")
    scenario["vehicle"] = {"battery_wh": 600}
    job = plan_job(base, scenario)
    res, jid = job["result"], job["id"]
    sorties = res["sorties"]["list"]
    n = len(sorties)
    assert n >= 2, res["sorties"]
    status, ctype, raw = http(base, f"/v1/plans/{jid}/mission.plan")
    assert status == 409 and ctype.startswith("application/problem+json"), (status, raw[:300])
    assert f"?sortie=1..{n}" in json.loads(raw)["detail"], raw
    path, raw = fetch(base, f"/v1/plans/{jid}/sorties.zip", out_dir, "coverage-ridge-sorties.zip")
    with zipfile.ZipFile(path) as z:
        assert z.testzip() is None, "a CRC does not match"
        names = [f"sortie-{k}.{ext}" for k in range(1, n + 1) for ext in ("plan", "waypoints")]
        assert z.namelist() == names, z.namelist()
        z.extractall(os.path.join(out_dir, "sorties"))
        files = {name: z.read(name) for name in names}
    expected = expected_waypoints(ORIGIN, res["waypoints"])
    spray = [(s["from"], s["to"]) for s in res["segments"] if s["kind"] == "spray"]
    to_geo = expected_waypoints(ORIGIN, [q["returns_to"] for q in sorties])
    for k, q in enumerate(sorties, start=1):
        mine = expected[q["from"]:q["to"] + 1]
        sprays = sum(a >= q["from"] and b <= q["to"] for a, b in spray)
        back = q["returns_to_wgs84"]
        near((back["lat"], back["lon"], back["alt_m"]), to_geo[k - 1], f"sortie {k}: returns_to_wgs84 by PROJ")
        items = check_sortie_waypoints(os.path.join(out_dir, "sorties", f"sortie-{k}.waypoints"), mine, sprays, back)
        check_sortie_plan(json.loads(files[f"sortie-{k}.plan"]), mine, sprays)
        assert http(base, f"/v1/plans/{jid}/mission.waypoints?sortie={k}")[2] == files[f"sortie-{k}.waypoints"]
        print(f"zipfile + pymavlink + QGC rules: sortie {k} of {n}: {items} items, one takeoff, one land, "
              f"{sprays} spray segments")


def main(base, out_dir):
    check_default_simplified(base, out_dir)
    check_sorties(base, out_dir)


if __name__ == "__main__":
    main(*sys.argv[1:3])
