"""Checks uavplan's mission exports with third-party readers (run by tests/clients/mission_files.sh).

usage: mission_files.py BASE_URL SCENARIO.json OUT_DIR

Besides SCENARIO (a plain mission), it plans examples/scenarios/paper-s1-airspace.json (no-fly zones)
and coverage-ridge.json (a field to spray), both with ORIGIN added, and checks the `.plan`'s
`geoFence` by QGroundControl's loader rules and, with shapely, against the zones' shapes; and the
sprayer commands around each spray segment in both files. The files are asked with `tolerance_m=0`
(every planned waypoint); tests/clients/sortie_files.py checks the default (simplified) ones and the
files of a mission in sorties.

`.waypoints` files are read by pymavlink's MAVWPLoader; `.plan` files are checked against the rules of
QGroundControl's loader. Expected coordinates come from pyproj: the service's local frame is East/North
in the tangent plane at `mission.origin` (PROJ `topocentric`, h_0 = 0, read back at up = 0) with altitude
`origin.alt_m + z`.
"""

import json
import math
import os
import sys
import time
import urllib.error
import urllib.request

import pyproj
import shapely
from pymavlink import mavutil, mavwp
from shapely.geometry import LineString, Point, Polygon

TAKEOFF, WAYPOINT, LAND, RTL = 22, 16, 21, 20
FRAME_GLOBAL, FRAME_MISSION = 0, 2
END_COMMAND = {"none": WAYPOINT, "land": LAND, "rtl": RTL}
FIRMWARE_TYPE = {"px4": 12, "ardupilot": 3}
DEG_TOL, ALT_TOL = 1e-7, 1e-3  # MISSION_ITEM_INT carries 1e-7 degrees; the file writes millimetres
SPRAYER, SET_ACTUATOR = 216, 187  # MAV_CMD_DO_SPRAYER (ArduPilot), MAV_CMD_DO_SET_ACTUATOR (PX4)
ORIGIN = {"lat": 47.0, "lon": 8.5, "alt_m": 400.0}


def http(base, path, body=None):
    """(status, content type, bytes) of a GET, or of a POST when `body` is given."""
    data = None if body is None else json.dumps(body).encode()
    req = urllib.request.Request(base + path, data, {"Content-Type": "application/json"})
    try:
        with urllib.request.urlopen(req, timeout=180) as r:
            return r.status, r.headers.get("Content-Type", ""), r.read()
    except urllib.error.HTTPError as e:
        return e.code, e.headers.get("Content-Type", ""), e.read()


def plan_job(base, scenario):
    """Submits the scenario and returns the finished job."""
    status, _, raw = http(base, "/v1/plans?wait=60", scenario)
    assert status in (200, 202), (status, raw[:500])
    job = json.loads(raw)
    deadline = time.time() + 600
    while job["status"] in ("queued", "running") and time.time() < deadline:
        time.sleep(1)
        job = json.loads(http(base, f"/v1/plans/{job['id']}")[2])
    assert job["status"] == "succeeded", job["status"]
    assert job["result"]["feasible"], job["result"]["verification"]
    return job


def expected_waypoints(origin, local):
    """(lat, lon, alt) of each local waypoint, by PROJ."""
    to_geo = pyproj.Transformer.from_pipeline(
        "+proj=pipeline +step +inv +proj=topocentric +ellps=WGS84 "
        f"+lat_0={origin['lat']} +lon_0={origin['lon']} +h_0=0 +step +inv +proj=cart +ellps=WGS84"
    )
    out = []
    for x, y, z in local:
        lon, lat, _ = to_geo.transform(x, y, 0.0)
        out.append((lat, lon, origin["alt_m"] + z))
    return out


def to_local(origin):
    """(lat, lon) -> local (x east, y north) in the tangent plane at `origin`, by PROJ."""
    t = pyproj.Transformer.from_pipeline(
        "+proj=pipeline +step +proj=cart +ellps=WGS84 +step +proj=topocentric +ellps=WGS84 "
        f"+lat_0={origin['lat']} +lon_0={origin['lon']} +h_0=0"
    )

    def f(lat, lon):
        x, y, _ = t.transform(lon, lat, 0.0)
        return (x, y)
    return f


def near(got, want, what):
    (la, lo, al), (el, eo, ea) = got, want
    assert abs(la - el) <= DEG_TOL and abs(lo - eo) <= DEG_TOL, f"{what}: {got} vs {want}"
    assert abs(al - ea) <= ALT_TOL, f"{what}: altitude {al} vs {ea}"


def check_wire(w):
    """The item survives the MAVLink wire as MISSION_ITEM_INT (what a ground station uploads)."""
    mav = mavutil.mavlink.MAVLink(None)
    args = [1, 1, w.seq, w.frame, w.command, w.current, w.autocontinue, w.param1, w.param2,
            w.param3, w.param4, round(w.x * 1e7), round(w.y * 1e7), w.z]
    if mavutil.mavlink20():
        args.append(mavutil.mavlink.MAV_MISSION_TYPE_MISSION)
    msg = mavutil.mavlink.MAVLink_mission_item_int_message(*args)
    back = mav.decode(bytearray(msg.pack(mav)))
    assert (back.command, back.frame, back.seq) == (w.command, w.frame, w.seq)
    assert abs(back.x / 1e7 - w.x) <= DEG_TOL and abs(back.y / 1e7 - w.y) <= DEG_TOL


def check_waypoints_file(path, end, expected):
    loader = mavwp.MAVWPLoader()
    n = loader.load(path)
    items = [loader.wp(i) for i in range(n)]
    assert n == 2 + len(expected) + (end != "none"), (n, len(expected), end)
    assert [w.seq for w in items] == list(range(n))
    assert all(w.autocontinue == 1 for w in items)
    home, takeoff = items[0], items[1]
    assert (home.command, home.current, home.frame) == (WAYPOINT, 1, FRAME_GLOBAL), home
    assert abs(home.x - expected[0][0]) <= DEG_TOL and abs(home.y - expected[0][1]) <= DEG_TOL
    assert home.z < expected[0][2], f"home {home.z} must be on the ground below the start {expected[0][2]}"
    assert takeoff.command == TAKEOFF, f"item 1 is command {takeoff.command}, not NAV_TAKEOFF"
    wps = items[2:2 + len(expected)]
    assert takeoff.frame == wps[0].frame == FRAME_GLOBAL, "takeoff in the waypoints' frame"
    near((takeoff.x, takeoff.y, takeoff.z), expected[0], "takeoff")
    for k, (w, e) in enumerate(zip(wps, expected)):
        assert (w.command, w.frame, w.current) == (WAYPOINT, FRAME_GLOBAL, 0), (k, w)
        near((w.x, w.y, w.z), e, f"waypoint {k}")
    last = items[-1]
    assert last.command == END_COMMAND[end], (end, last)
    if end == "land":
        assert last.frame == FRAME_GLOBAL
        near((last.x, last.y, last.z), expected[-1], "land")
    if end == "rtl":
        assert last.frame == FRAME_MISSION
    for w in items:
        check_wire(w)
    return n


def is_double(v, null_ok=True):
    """QJsonValue::Double, or Null where JsonHelper::validateKeyTypes reads Null as NaN."""
    return (type(v) in (int, float)) or (null_ok and v is None)


def validate_keys(obj, rules, where):
    """QGroundControl's JsonHelper::validateKeys: required keys present, present keys typed."""
    types = {"String": lambda v: isinstance(v, str), "Double": is_double,
             "Bool": lambda v: isinstance(v, bool), "Array": lambda v: isinstance(v, list),
             "Object": lambda v: isinstance(v, dict)}
    for key, kind, required in rules:
        assert key in obj or not required, f"{where}: required key {key} missing"
        if key in obj:
            assert types[kind](obj[key]), f"{where}: {key} must be {kind}, is {obj[key]!r}"


def check_plan_loads_in_qgc(plan):
    """The checks QGroundControl makes when it opens a .plan file."""
    validate_keys(plan, [("groundStation", "String", True), ("fileType", "String", True),
                         ("version", "Double", True)], "plan")
    assert plan["fileType"] == "Plan" and plan["version"] == 1, "QGC reads Plan version 1 only"
    validate_keys(plan, [("mission", "Object", True), ("geoFence", "Object", True),
                         ("rallyPoints", "Object", True)], "plan")
    m = plan["mission"]
    assert m.get("version") == 2, "mission version 2"
    validate_keys(m, [("plannedHomePosition", "Array", True), ("items", "Array", True),
                      ("firmwareType", "Double", True), ("vehicleType", "Double", False),
                      ("cruiseSpeed", "Double", False), ("hoverSpeed", "Double", False),
                      ("globalPlanAltitudeMode", "Double", False)], "mission")
    home = m["plannedHomePosition"]
    assert len(home) == 3 and all(is_double(v, False) for v in home), home
    assert -90 <= home[0] <= 90 and -180 <= home[1] <= 180
    jump_ids = []
    for i, it in enumerate(m["items"]):
        where = f"item {i}"
        assert isinstance(it, dict), where
        validate_keys(it, [("type", "String", True)], where)
        assert it["type"] == "SimpleItem", f"{where}: type {it['type']}"
        validate_keys(it, [("frame", "Double", True), ("command", "Double", True),
                           ("params", "Array", True), ("autoContinue", "Bool", True),
                           ("doJumpId", "Double", False)], where)
        assert len(it["params"]) == 7, f"{where}: params must contain 7 values"
        assert all(is_double(p) for p in it["params"]), f"{where}: params double or null"
        if any(k in it for k in ("AltitudeMode", "Altitude", "AMSLAltAboveTerrain")):
            validate_keys(it, [("AltitudeMode", "Double", True), ("Altitude", "Double", True),
                               ("AMSLAltAboveTerrain", "Double", True)], where)
            assert it["AltitudeMode"] in range(6), f"{where}: AltitudeMode {it['AltitudeMode']}"
        jump_ids.append(it.get("doJumpId"))
    assert all(j is not None for j in jump_ids) and jump_ids == sorted(set(jump_ids)), jump_ids
    assert jump_ids[0] >= 1, "doJumpId 0 is home's"
    fence, rally = plan["geoFence"], plan["rallyPoints"]
    assert isinstance(fence.get("circles"), list) and isinstance(fence.get("polygons"), list)
    assert isinstance(rally.get("points"), list) and "version" in fence and "version" in rally


def check_plan_content(plan, firmware, end, expected, speed):
    m = plan["mission"]
    assert (m["firmwareType"], m["vehicleType"]) == (FIRMWARE_TYPE[firmware], 2), firmware
    assert m["cruiseSpeed"] == m["hoverSpeed"] > 0, "QGC times multirotor missions with hoverSpeed"
    assert speed is None or m["cruiseSpeed"] == speed, (m["cruiseSpeed"], speed)
    home = m["plannedHomePosition"]
    assert abs(home[0] - expected[0][0]) <= DEG_TOL and abs(home[1] - expected[0][1]) <= DEG_TOL
    assert home[2] < expected[0][2], "home is on the ground below the start"
    items = m["items"]
    assert len(items) == 1 + len(expected) + (end != "none")
    pos = lambda it: tuple(it["params"][4:7])  # noqa: E731
    takeoff, wps, last = items[0], items[1:1 + len(expected)], items[-1]
    assert (takeoff["command"], takeoff["frame"]) == (TAKEOFF, FRAME_GLOBAL), takeoff
    near(pos(takeoff), expected[0], "takeoff")
    for k, (it, e) in enumerate(zip(wps, expected)):
        assert (it["command"], it["frame"], it["AltitudeMode"]) == (WAYPOINT, FRAME_GLOBAL, 2), it
        assert it["Altitude"] == it["params"][6]
        near(pos(it), e, f"plan waypoint {k}")
    assert takeoff["AltitudeMode"] == wps[0]["AltitudeMode"] and takeoff["Altitude"] == wps[0]["Altitude"]
    assert last["command"] == END_COMMAND[end], (end, last)


def check_fence_loads_in_qgc(fence):
    """GeoFenceController::load, QGCFencePolygon/QGCFenceCircle::loadFromJson (version 1),
    QGCMapPolygon/QGCMapCircle::loadFromJson and JsonHelper::loadGeoCoordinate (altitude not
    required: exactly [lat, lon])."""
    validate_keys(fence, [("version", "Double", True), ("circles", "Array", True),
                          ("polygons", "Array", True), ("breachReturn", "Array", False)], "geoFence")
    assert fence["version"] == 2, "GeoFence supports version 2"

    def coord(c, where):
        assert isinstance(c, list) and len(c) == 2 and all(is_double(v, False) for v in c), where
        assert -90 <= c[0] <= 90 and -180 <= c[1] <= 180, f"{where}: {c} is not [lat, lon]"
    def shape(obj, key, kind, where):
        """QGCFencePolygon / QGCFenceCircle: an object, version 1, `inclusion`, then its shape."""
        assert isinstance(obj, dict), f"{where}: not stored as object"
        validate_keys(obj, [("version", "Double", True), ("inclusion", "Bool", True),
                            (key, kind, True)], where)
        assert obj["version"] == 1, f"{where}: only version 1 is supported"
    for i, p in enumerate(fence["polygons"]):
        shape(p, "polygon", "Array", f"fence polygon {i}")
        assert len(p["polygon"]) >= 3, f"fence polygon {i}"
        for c in p["polygon"]:
            coord(c, f"fence polygon {i}")
    for i, c in enumerate(fence["circles"]):
        shape(c, "circle", "Object", f"fence circle {i}")
        validate_keys(c["circle"], [("center", "Array", True), ("radius", "Double", True)], f"fence circle {i}")
        coord(c["circle"]["center"], f"fence circle {i}")


def zone_shape(z, buffer_m):
    """The zone's horizontal shape widened by the buffer, by shapely."""
    if z["kind"] == "cylinder":
        return Point(z["center"]).buffer(z["radius_m"] + buffer_m, quad_segs=64)
    return Polygon(z["vertices"]).buffer(buffer_m, quad_segs=64)


def check_fence_shapes(fence, airspace, top, path, origin, omitted):
    """Exclusion polygons equal the widened zones (projected back by PROJ, compared by shapely), circles
    have the zone's centre and radius + buffer; a zone with a floor or ceiling that the path enters
    horizontally is left out (named in the X-Uavplan-Fence-Omitted header), every other zone is in."""
    local, b = to_local(origin), airspace.get("buffer_m", 0)
    line = LineString([(p[0], p[1]) for p in path])
    polygons, circles, left_out = iter(fence["polygons"]), iter(fence["circles"]), []
    for i, z in enumerate(airspace["no_fly"]):
        column = z.get("floor_m", 0) <= 0 and z.get("ceiling_m", top) >= top
        entered = zone_shape(z, b - 1e-6).intersects(line)
        if not column and entered:
            left_out.append(i)
            continue
        assert column or not entered
        if z["kind"] == "cylinder":
            c = next(circles)
            assert c["inclusion"] is False, f"zone {i} must be an exclusion circle"
            x, y = local(*c["circle"]["center"])
            assert abs(x - z["center"][0]) < 1e-3 and abs(y - z["center"][1]) < 1e-3, (i, x, y)
            assert abs(c["circle"]["radius"] - (z["radius_m"] + b)) < 1e-9, (i, c["circle"])
        else:
            p = next(polygons)
            assert p["inclusion"] is False, f"zone {i} must be an exclusion polygon"
            got = Polygon([local(*c) for c in p["polygon"]])
            want = zone_shape(z, b)
            assert got.is_valid, f"zone {i}: the fence polygon is not a valid polygon"
            diff = got.symmetric_difference(want).area / want.area
            assert diff < 2e-3, f"zone {i}: fence and widened zone differ by {diff:.2%} of the area"
            # inside the widened zone (the path may fly up to it), and holding it but for the depth of
            # the chords of its round corners (64 per full turn, vertices on the arc)
            assert zone_shape(z, b + 1e-3).contains(got), f"zone {i}: the fence polygon leaves the widened zone"
            if b > 0:
                inner = zone_shape(z, b * math.cos(math.pi / 64))
                assert got.buffer(1e-3).contains(inner), f"zone {i}: the fence polygon misses part of the widened zone"
    assert next(polygons, None) is None and next(circles, None) is None, "extra fence shapes"
    assert omitted == left_out, f"omitted {omitted}, expected {left_out}"
    return left_out


def sprayer_rows(items, firmware, spray, n_wp):
    """The (command, param1) sequence a coverage mission must have: each waypoint, then the sprayer
    on after a spray segment's first waypoint and off after its last."""
    cmd = SPRAYER if firmware == "ardupilot" else SET_ACTUATOR
    on, off = (1, 0) if firmware == "ardupilot" else (1, -1)
    want = []
    for i in range(n_wp):
        want.append((WAYPOINT, None))
        want += [(cmd, on)] * sum(a == i for a, _ in spray) + [(cmd, off)] * sum(b == i for _, b in spray)
    got = [(c, None if c == WAYPOINT else p) for c, p in items]
    assert got == want, "sprayer commands are not right after each spray segment's end waypoints"


def with_origin(name):
    with open(f"examples/scenarios/{name}.json") as f:
        s = json.load(f)
    s["mission"]["origin"] = ORIGIN
    return s


def airspace_scenario():
    """paper-s1-airspace with an origin and three more polygons off its route: a concave full-height
    one, a full-height fork whose 2 m notch the 5 m buffer fills, and one with a ceiling (the fence
    takes each as a column unless the path enters it)."""
    s = with_origin("paper-s1-airspace")
    s["airspace"]["no_fly"] += [
        {"kind": "polygon", "name": "hedge", "vertices": [[70, 5], [95, 5], [95, 30], [88, 30], [88, 14], [70, 14]]},
        {"kind": "polygon", "name": "fork",
         "vertices": [[1, 88], [14, 88], [14, 98], [8.5, 98], [8.5, 92], [6.5, 92], [6.5, 98], [1, 98]]},
        {"kind": "polygon", "name": "shed", "vertices": [[4, 62], [18, 62], [18, 76], [4, 76]],
         "floor_m": 0, "ceiling_m": 90},
    ]
    return s


def check_airspace(base, out_dir):
    scenario = airspace_scenario()
    job = plan_job(base, scenario)
    # every waypoint: the fence check below reads the job's polyline
    status, _, raw = http(base, f"/v1/plans/{job['id']}/mission.plan?tolerance_m=0")
    assert status == 200
    req = urllib.request.Request(base + f"/v1/plans/{job['id']}/mission.plan?tolerance_m=0")
    with urllib.request.urlopen(req) as r:
        header = r.headers.get("X-Uavplan-Fence-Omitted")
    omitted = [int(i) for i in header.split(",") if i] if header is not None else None
    with open(os.path.join(out_dir, "paper-s1-airspace.plan"), "wb") as f:
        f.write(raw)
    plan = json.loads(raw)
    check_plan_loads_in_qgc(plan)
    check_fence_loads_in_qgc(plan["geoFence"])
    top = scenario["terrain"]["size"][2]
    left_out = check_fence_shapes(plan["geoFence"], scenario["airspace"], top,
                                  job["result"]["waypoints"], ORIGIN, omitted)
    fence = plan["geoFence"]
    assert fence["polygons"] or fence["circles"], "no zone reached the fence"
    print(f"QGC rules + shapely: geoFence of paper-s1-airspace has {len(fence['polygons'])} polygons, "
          f"{len(fence['circles'])} circles; zones left out (overflown): {left_out}")


def check_coverage(base, out_dir):
    job = plan_job(base, with_origin("coverage-ridge"))
    res, jid = job["result"], job["id"]
    spray = [(s["from"], s["to"]) for s in res["segments"] if s["kind"] == "spray"]
    assert spray, "the coverage mission has no spray segment"
    expected = expected_waypoints(ORIGIN, res["waypoints"])
    path, _ = fetch(base, f"/v1/plans/{jid}/mission.waypoints?tolerance_m=0", out_dir,
                    "coverage-ridge.waypoints")
    loader = mavwp.MAVWPLoader()
    n = loader.load(path)
    items = [loader.wp(i) for i in range(n)]
    assert items[1].command == TAKEOFF and items[-1].command == LAND
    body = items[2:-1]
    sprayer_rows([(w.command, w.param1) for w in body], "ardupilot", spray, len(expected))
    wps = [w for w in body if w.command == WAYPOINT]
    for k, (w, e) in enumerate(zip(wps, expected)):
        near((w.x, w.y, w.z), e, f"coverage waypoint {k}")
    for w in body:
        if w.command == SPRAYER:
            assert w.frame == FRAME_MISSION, w
        check_wire(w)
    for firmware in ("ardupilot", "px4"):
        _, raw = fetch(base, f"/v1/plans/{jid}/mission.plan?firmware={firmware}&tolerance_m=0", out_dir,
                       f"coverage-ridge-{firmware}.plan")
        plan = json.loads(raw)
        check_plan_loads_in_qgc(plan)
        its = plan["mission"]["items"][1:-1]
        sprayer_rows([(it["command"], it["params"][0]) for it in its], firmware, spray, len(expected))
    print(f"pymavlink + QGC rules: coverage-ridge switches the sprayer on and off around "
          f"{len(spray)} spray segments ({n} items in the .waypoints)")


CAM_TRIGG_DIST = 206  # MAV_CMD_DO_SET_CAM_TRIGG_DIST


def qgc_camera(cam):
    """QGroundControl CameraCalc's numbers for `cam` (landscape): AGL, [side, front] footprint,
    line spacing and trigger distance."""
    gsd = cam["gsd_cm"]
    agl = cam["image_width_px"] * gsd * cam["focal_length_mm"] / (cam["sensor_width_mm"] * 100)
    side, front = cam["image_width_px"] * gsd / 100, cam["image_height_px"] * gsd / 100
    return agl, side, front, side * (1 - cam["side_overlap"]), front * (1 - cam["front_overlap"])


def trigger_runs(items, spray):
    """The (after waypoint k, distance, once) of every DO_SET_CAM_TRIGG_DIST in items (command,
    params...), and the imaging runs (chains of spray segments that meet) they must mark."""
    out, k = [], -1
    for cmd, p1, p3 in items:
        if cmd == WAYPOINT:
            k += 1
        elif cmd == CAM_TRIGG_DIST:
            out.append((k, p1, p3))
        assert cmd != SPRAYER, "a survey has no sprayer command"
    runs = []
    for a, b in spray:
        if runs and runs[-1][1] == a:
            runs[-1] = (runs[-1][0], b)
        else:
            runs.append((a, b))
    return out, runs


def check_triggers(base, out_dir, name, jid, spray, d):
    """The distance trigger `d` started where each imaging run (consecutive spray segments) starts
    and stopped where it ends, in the .waypoints (pymavlink) and both .plan files (QGC rules); the
    runs."""
    path, _ = fetch(base, f"/v1/plans/{jid}/mission.waypoints?tolerance_m=0", out_dir, f"{name}.waypoints")
    loader = mavwp.MAVWPLoader()
    n = loader.load(path)
    files = {"waypoints": [(x.command, x.param1, x.param3) for x in (loader.wp(i) for i in range(2, n))]}
    for firmware in ("px4", "ardupilot"):
        _, raw = fetch(base, f"/v1/plans/{jid}/mission.plan?firmware={firmware}&tolerance_m=0", out_dir,
                       f"{name}-{firmware}.plan")
        plan = json.loads(raw)
        check_plan_loads_in_qgc(plan)
        files[firmware] = [(it["command"], it["params"][0], it["params"][2]) for it in plan["mission"]["items"][1:]]
    for name, items in files.items():
        trig, runs = trigger_runs(items, spray)
        want = [x for a, b in runs for x in ((a, d, 1), (b, 0, 0))]
        assert len(trig) == len(want), (name, len(trig), len(want))
        for (k, p1, p3), (wk, wd, wo) in zip(trig, want):
            assert k == wk and abs(p1 - wd) < 1e-6 and p3 == wo, (name, k, p1, p3, wk, wd)
    return runs


def check_corridor(base, out_dir):
    """corridor-hedge: the survey camera along a line that bends twice, with a 10 m turnaround: the
    trigger starts where each imaging run starts (after its lead-in), in every file."""
    scenario = with_origin("corridor-hedge")
    job = plan_job(base, scenario)
    res, jid = job["result"], job["id"]
    assert res["feasible"], res.get("infeasible_reason")
    spray = [(s["from"], s["to"]) for s in res["segments"] if s["kind"] == "spray"]
    d = res["coverage"]["camera"]["trigger_distance_m"]
    runs = check_triggers(base, out_dir, "corridor-hedge", jid, spray, d)
    print(f"pymavlink + QGC rules: corridor-hedge: {len(runs)} imaging runs through its bends start and stop "
          f"the trigger every {d:.3f} m in the .waypoints and both .plan files")


def check_survey(base, out_dir):
    """survey-ridge: the camera report against QGC's formulas and the line spacing measured on the
    waypoints (the offsets of the lines across their direction), then the distance trigger
    in the .waypoints (pymavlink) and both .plan files (QGC rules), on every imaging run."""
    scenario = with_origin("survey-ridge")
    cam = scenario["mission"]["coverage"]["camera"]
    job = plan_job(base, scenario)
    res, jid = job["result"], job["id"]
    c, cov = res["coverage"]["camera"], res["coverage"]
    agl, side, front, spacing, d = qgc_camera(cam)
    for got, want in ((c["footprint_m"][0], side), (c["footprint_m"][1], front),
                      (c["line_spacing_m"], spacing), (c["trigger_distance_m"], d)):
        assert abs(got - want) <= 1e-3 * want, (got, want)
    assert abs(c["gsd_cm_min"] - cov["min_agl_m"] * cam["gsd_cm"] / agl) < 1e-9, c
    w, spray = res["waypoints"], [(s["from"], s["to"]) for s in res["segments"] if s["kind"] == "spray"]
    a = math.radians(cov["angle_deg"])
    normal = (-math.sin(a), math.cos(a))
    offsets = sorted({round(w[f][0] * normal[0] + w[f][1] * normal[1], 6) for f, _ in spray})
    gaps = [q - p for p, q in zip(offsets, offsets[1:])]
    assert gaps and all(abs(g - spacing) < 1e-3 or abs(g) < 1e-3 for g in gaps), (gaps, spacing)
    runs = check_triggers(base, out_dir, "survey-ridge", jid, spray, d)
    print(f"pymavlink + QGC rules: survey-ridge at {cam['gsd_cm']} cm/px (AGL {agl:.2f} m, spacing "
          f"{spacing:.3f} m, trigger {d:.3f} m as QGC computes): {len(runs)} imaging runs start and stop "
          f"the distance trigger in the .waypoints and both .plan files; {c['images']} images")


def fetch(base, path, out_dir, name):
    status, ctype, raw = http(base, path)
    assert status == 200, (path, status, raw[:300])
    with open(os.path.join(out_dir, name), "wb") as f:
        f.write(raw)
    return os.path.join(out_dir, name), raw


def check_bad_option(base, path, field):
    status, ctype, raw = http(base, path)
    assert status == 400 and ctype.startswith("application/problem+json"), (path, status, ctype)
    assert field in json.loads(raw)["detail"], raw


def main(base, scenario_path, out_dir):
    with open(scenario_path) as f:
        scenario = json.load(f)
    job = plan_job(base, scenario)
    jid, origin = job["id"], scenario["mission"]["origin"]
    expected = expected_waypoints(origin, job["result"]["waypoints"])
    speed = scenario.get("vehicle", {}).get("speed_mps")  # None: the service's default
    prefix = f"/v1/plans/{jid}"
    for end in ("none", "land", "rtl"):
        path, raw = fetch(base, f"{prefix}/mission.waypoints?end={end}&tolerance_m=0", out_dir,
                          f"farm-grid-{end}.waypoints")
        n = check_waypoints_file(path, end, expected)
        print(f"pymavlink {path}: {n} items, item 1 = NAV_TAKEOFF, last = {END_COMMAND[end]}")
        if end == "land":
            assert fetch(base, f"{prefix}/mission.waypoints?tolerance_m=0", out_dir,
                         "farm-grid-all.waypoints")[1] == raw, "the default end is land"
    for firmware in ("px4", "ardupilot"):
        for end in ("land", "rtl"):
            path, raw = fetch(base, f"{prefix}/mission.plan?firmware={firmware}&end={end}&tolerance_m=0",
                              out_dir, f"farm-grid-{firmware}-{end}.plan")
            plan = json.loads(raw)
            check_plan_loads_in_qgc(plan)
            check_plan_content(plan, firmware, end, expected, speed)
            print(f"QGC rules {path}: {len(plan['mission']['items'])} items, firmwareType "
                  f"{plan['mission']['firmwareType']}")
    every = json.loads(fetch(base, f"{prefix}/mission.plan?tolerance_m=0", out_dir, "farm-grid-all.plan")[1])
    assert every == json.loads(open(os.path.join(out_dir, "farm-grid-px4-land.plan")).read()), \
        "the defaults are firmware=px4, end=land"
    check_bad_option(base, f"{prefix}/mission.waypoints?end=hover", "end")
    check_bad_option(base, f"{prefix}/mission.plan?firmware=dji", "firmware")
    check_bad_option(base, f"{prefix}/mission.waypoints?firmware=px4", "firmware")
    print(f"mission files: {len(expected)} waypoints checked against pyproj in every file")
    check_airspace(base, out_dir)
    check_coverage(base, out_dir)
    check_survey(base, out_dir)
    check_corridor(base, out_dir)


if __name__ == "__main__":
    main(*sys.argv[1:4])
