"""Checks the sorties of real spraying jobs (`mission.coverage.rate_l_ha`) against the tank, the
battery and the published energy model (run by tests/clients/geo_files.sh).

usage: spray_sorties.py BASE_URL OUT_DIR

Nothing here uses the service's geometry or energy code: everything is recomputed from the request
as sent and the job's result JSON (`waypoints`, `segments` with their `speed_mps`, `sorties`), with
shapely and plain math.

- Liquid: each spray segment's horizontal length × line spacing (swath_width_m × (1 − overlap)) ×
  rate_l_ha / 10 000, summed, within LIQUID_TOL of `coverage.liquid_l`; each sortie's within it of
  its `liquid_l`, and ≤ `vehicle.tank_l`. Where the tank binds (every sortie but the last full), the
  sortie count is ≤ ⌈liquid / tank_l⌉ + 1.
- Speeds: flow = rate × spacing × speed × 0.006 ≤ max_flow_l_min, speed ≤ max_spray_speed_mps, and
  the speed is the largest that keeps both.
- Energy: Zeng, Xu & Zhang (IEEE TWC 2019) Eq. 12 with docs/energy.md's parameters for the 40 L class
  (δ 0.012, s 0.05, U 120 m/s, k 1.05, d0 1.2, ρ 1.225, A = n π R²), at the all-up mass: empty + the
  liquid left, falling along each spray edge as it sprays (composite Simpson, 16 intervals per edge);
  each edge at its segment's horizontal speed, slowed where |Δz| / t would exceed
  vertical_speed_mps; air speed = |ground velocity − wind| (`mission.wind`, meteorological); climb
  work m g Δz⁺; vertical take-off and landing at vertical_speed_mps at the wind speed's power, the
  take-off's lift m g AGL on top (the ground height from the request's peaks, Eq. 1). Within
  ENERGY_TOL of each sortie's `energy_wh`, and ≤ 80 % of battery_wh.
- Resume: a sortie with `resume_at` starts its first spray segment there; that point is where the
  previous sortie's last spray segment ends, inside a straight line (the edges before and after it
  are collinear and go on in the same direction).
- Exports: each sortie's `.waypoints` and `.plan` carry MAV_CMD_DO_CHANGE_SPEED (178) with the
  sortie's own speeds (cruise and spray), first of all right after the first waypoint.

Scenarios: examples/scenarios/spray-rate.json (wind 3 m/s, the tank binds); the 85-vertex field of
coverage_check.py with three small holes at 20 L/ha and a 700 Wh battery (the battery binds); the
same at 60 L/ha (the pump's 12 L/min limits the speed to 4.17 m/s).

Prescription (`mission.coverage.prescription`): examples/scenarios/spray-prescription.json, sent with
ORIGIN and its features in lon/lat (pyproj, as farm software exports them), checked against the
local polygons with shapely:
- each spray segment's `rate_l_ha` is the rate of the feature containing its middle (the default
  outside all), never 0, and its speed the largest within the pump and the speed limit there (the
  80 L/ha zone: the pump binds);
- per feature, the spray segments clipped to its polygon (length × spacing × rate) within LIQUID_TOL
  of `coverage.rates[].liquid_l`, its area in the field within AREA_TOL of `area_m2`;
- each sortie's liquid (its segments at their map rates) ≤ tank_l and within LIQUID_TOL of
  `liquid_l`, its energy by Eq. 12 as above; sorties ≤ ⌈liquid / tank_l⌉ + 1;
- GeoJSON (shapely) and KML (fastkml, KML 2.2 schema): every spray segment carries `rate_l_ha`,
  `speed_mps` and its 1-based `sortie`, equal to the result's and to the sortie whose waypoints hold it.
- Its mission files, flown as downloaded: each sortie's PX4 `.plan` (QGC JSON) and, planned again
  with `vehicle.pump`, each sortie's `.waypoints` (read by pymavlink) are replayed item by item: the
  speed from MAV_CMD_DO_CHANGE_SPEED (178), the pump level from DO_SET_ACTUATOR (187: level =
  (param1 + 1) / 2) or DO_SET_SERVO (183: (pwm − pwm_min) / (pwm_max − pwm_min)), the legs from the
  file's own lat/lon (PROJ to local). The litres each leg sprays (level × max_flow_l_min × its
  time) clipped to each feature agree with `coverage.rates[].liquid_l` within LIQUID_TOL, their sum
  with `coverage.liquid_l`; with `tolerance_m=0` (one file waypoint per result waypoint) the pump is
  off on every leg outside a spray segment. Without `vehicle.pump` the ArduPilot files are 409.
"""

import json
import math
import sys

from fastkml import Folder, kml
from shapely.geometry import LineString, Point, Polygon, shape

from coverage_check import farm_rings
from mission_files import ORIGIN, expected_waypoints, http, plan_job, to_local, with_origin
from pymavlink import mavwp

LIQUID_TOL = 0.02
AREA_TOL = 0.01
ENERGY_TOL = 0.01
G = 9.8
AERO = {"delta": 0.012, "s": 0.05, "U": 120.0, "k": 1.05, "d0": 1.2, "rho": 1.225}
DEFAULTS = {"empty_mass_kg": 50.0, "rotor_count": 8, "rotor_radius_m": 0.686, "battery_wh": 1560.0,
            "liquid_density_kg_l": 1.0, "cruise_speed_mps": 10.0, "max_spray_speed_mps": 7.0,
            "max_flow_l_min": 12.0, "vertical_speed_mps": 3.0, "max_wind_mps": 6.0, "service_time_s": 120.0}


def vehicle(scenario):
    v = dict(DEFAULTS)
    v.update(scenario["vehicle"])
    return v


def power(v, speed, mass):
    """Eq. 12 (W) at horizontal air speed `speed` and all-up mass `mass`."""
    a = AERO
    area = v["rotor_count"] * math.pi * v["rotor_radius_m"] ** 2
    w = mass * G
    p0 = a["delta"] / 8 * a["rho"] * a["s"] * area * a["U"] ** 3
    pi = (1 + a["k"]) * w ** 1.5 / math.sqrt(2 * a["rho"] * area)
    v0 = math.sqrt(w / (2 * a["rho"] * area))
    induced = math.sqrt(math.sqrt(1 + speed ** 4 / (4 * v0 ** 4)) - speed ** 2 / (2 * v0 ** 2))
    return (p0 * (1 + 3 * speed ** 2 / a["U"] ** 2) + pi * induced
            + 0.5 * a["d0"] * a["rho"] * a["s"] * area * speed ** 3)


def ground(scenario, x, y):
    t = scenario["terrain"]
    x, y = min(max(x, 0), t["size"][0]), min(max(y, 0), t["size"][1])
    return sum(p["height"] * math.exp(-((x - p["center"][0]) / p["spread"][0]) ** 2
                                      - ((y - p["center"][1]) / p["spread"][1]) ** 2) for p in t["peaks"])


def wind_vector(scenario):
    w = scenario["mission"].get("wind", {"speed_mps": 0, "from_deg": 0})
    t = math.radians(w["from_deg"])
    return (-w["speed_mps"] * math.sin(t), -w["speed_mps"] * math.cos(t))


def spacing(scenario):
    c = scenario["mission"]["coverage"]
    return c["swath_width_m"] * (1 - c.get("overlap", 0))


def horizontal(a, b):
    return math.hypot(b[0] - a[0], b[1] - a[1])


def edge_energy(v, a, b, speed, litres, mass, wind):
    """(J, s) of the edge a → b at horizontal `speed` from `mass`, spraying `litres` evenly."""
    t = max(horizontal(a, b) / speed, abs(b[2] - a[2]) / v["vertical_speed_mps"])
    if t == 0:
        return 0.0, 0.0
    gx, gy = (b[0] - a[0]) / t, (b[1] - a[1]) / t
    air = math.hypot(gx - wind[0], gy - wind[1])
    drain = litres * v["liquid_density_kg_l"]
    n = 16
    simpson = sum((1 if k in (0, n) else 4 if k % 2 else 2) * power(v, air, mass - drain * k / n)
                  for k in range(n + 1)) / (3 * n)
    return simpson * t + G * max(0.0, b[2] - a[2]) * (mass - drain / 2), t


def sortie_energy_wh(scenario, res, q):
    """The sortie's energy (Wh) recomputed from its waypoints, speeds and liquid."""
    v, wind, w = vehicle(scenario), wind_vector(scenario), res["waypoints"]
    segs = [s for s in res["segments"] if s["from"] >= q["from"] and s["to"] <= q["to"]]
    assert segs[0]["from"] == q["from"] and segs[-1]["to"] == q["to"], q
    # each spray segment at its rate (checked against the request by check_speeds / check_rates)
    liquid = sum(horizontal(w[k], w[k + 1]) * s["rate_l_ha"] for s in segs if s["kind"] == "spray"
                 for k in range(s["from"], s["to"])) * spacing(scenario) / 1e4
    mass = v["empty_mass_kg"] + liquid * v["liquid_density_kg_l"]
    wind_speed = math.hypot(*wind)
    up = w[q["from"]][2] - ground(scenario, *w[q["from"]][:2])
    joules = power(v, wind_speed, mass) * up / v["vertical_speed_mps"] + mass * G * up
    for s in segs:
        for k in range(s["from"], s["to"]):
            litres = (horizontal(w[k], w[k + 1]) * spacing(scenario) * s["rate_l_ha"] / 1e4
                      if s["kind"] == "spray" else 0.0)
            j, _ = edge_energy(v, w[k], w[k + 1], s["speed_mps"], litres, mass, wind)
            joules += j
            mass -= litres * v["liquid_density_kg_l"]
    down = w[q["to"]][2] - ground(scenario, *w[q["to"]][:2])
    joules += power(v, wind_speed, mass) * down / v["vertical_speed_mps"]
    return joules / 3600, liquid, mass


def check_speeds(scenario, res):
    v, c = vehicle(scenario), scenario["mission"]["coverage"]
    rate, sw = c["rate_l_ha"], spacing(scenario)
    best = min(v["max_spray_speed_mps"], v["max_flow_l_min"] / (rate * sw * 0.006))
    for s in res["segments"]:
        if s["kind"] == "spray":
            assert abs(s["flow_l_min"] - rate * sw * s["speed_mps"] * 0.006) < 1e-9, s
            assert s["flow_l_min"] <= v["max_flow_l_min"] + 1e-9 and s["speed_mps"] <= v["max_spray_speed_mps"], s
            assert abs(s["speed_mps"] - best) < 1e-9, (s, best)
            assert s["rate_l_ha"] == rate, s
        elif s["kind"] == "transit":
            assert s["speed_mps"] == v["cruise_speed_mps"], s
    return best


def check_resume(res, prev, q):
    w = res["waypoints"]
    k = q["resume_at"]
    first = next(s for s in res["segments"] if s["kind"] == "spray" and s["from"] >= q["from"])
    last = [s for s in res["segments"] if s["kind"] == "spray" and s["to"] <= prev["to"]][-1]
    assert first["from"] == k and w[last["to"]] == w[k], (q, first, last)
    a, p, b = w[last["to"] - 1], w[k], w[first["from"] + 1]
    u, t = (p[0] - a[0], p[1] - a[1]), (b[0] - p[0], b[1] - p[1])
    cross = abs(u[0] * t[1] - u[1] * t[0]) / (math.hypot(*u) * math.hypot(*t))
    assert cross < 1e-6 and u[0] * t[0] + u[1] * t[1] > 0, f"resume point {p} is not inside a straight line"
    line = LineString([(x[0], x[1]) for x in (a, b)])
    assert line.distance(Point(p[0], p[1])) < 1e-6


def check_exports(base, job, best, cruise):
    for k in range(1, job["result"]["sorties"]["count"] + 1):
        raw = http(base, f"/v1/plans/{job['id']}/mission.waypoints?sortie={k}")[2].decode()
        rows = [r.split("\t") for r in raw.splitlines()[1:]]
        speeds = [float(r[5]) for r in rows if r[3] == "178"]
        assert (rows[2][3], rows[3][3]) == ("16", "178") and speeds[0] == cruise, rows[:4]
        assert best in speeds and set(speeds) == {best, cruise}, (k, speeds)
        plan = json.loads(http(base, f"/v1/plans/{job['id']}/mission.plan?sortie={k}")[2])
        items = plan["mission"]["items"]
        assert [i["params"][1] for i in items if i["command"] == 178] == speeds, k


def check(base, name, scenario, exports):
    job = plan_job(base, scenario)
    res = job["result"]
    cov, s, v = res["coverage"], res["sorties"], vehicle(scenario)
    best = check_speeds(scenario, res)
    rate = scenario["mission"]["coverage"]["rate_l_ha"]
    w = res["waypoints"]
    lines = [LineString([(p[0], p[1]) for p in w[g["from"]:g["to"] + 1]])
             for g in res["segments"] if g["kind"] == "spray"]
    liquid = sum(ln.length for ln in lines) * spacing(scenario) * rate / 1e4
    assert abs(liquid - cov["liquid_l"]) <= LIQUID_TOL * liquid, (name, liquid, cov["liquid_l"])
    usable = 0.8 * v["battery_wh"]
    worst, resumed = 0.0, 0
    for k, q in enumerate(s["list"]):
        wh, litres, end = sortie_energy_wh(scenario, res, q)
        assert q["liquid_l"] <= v["tank_l"], (name, k, q)
        assert abs(litres - q["liquid_l"]) <= LIQUID_TOL * litres, (name, k, litres, q)
        assert abs(end - q["end_mass_kg"]) < 1e-6 * end, (name, k, end, q)
        assert abs(wh - q["energy_wh"]) <= ENERGY_TOL * wh, f"{name} sortie {k}: {wh} Wh vs {q['energy_wh']}"
        assert q["energy_wh"] <= usable and wh <= usable * (1 + ENERGY_TOL), (name, k, wh, usable)
        worst = max(worst, abs(wh / q["energy_wh"] - 1))
        if q["resume_at"] is not None:
            check_resume(res, s["list"][k - 1], q)
            resumed += 1
    tank_binds = all(q["liquid_l"] > v["tank_l"] - 1e-3 for q in s["list"][:-1])
    bound = math.ceil(cov["liquid_l"] / v["tank_l"]) + 1
    if tank_binds:
        assert s["count"] <= bound, (name, s["count"], bound)
    if exports:
        check_exports(base, job, best, v["cruise_speed_mps"])
    m = {"name": name, "sorties": s["count"], "liquid_l": cov["liquid_l"], "liquid_recomputed_l": liquid,
         "ceil_liquid_over_tank": math.ceil(cov["liquid_l"] / v["tank_l"]), "tank_binds": tank_binds,
         "resumed_mid_line": resumed, "spray_speed_mps": best, "largest_energy_gap": worst,
         "operation_time_s": cov["operation_time_s"], "elapsed_ms": res["elapsed_ms"]}
    print(json.dumps(m))
    return m


def scenarios():
    rate = with_origin("spray-rate")
    outer, holes = farm_rings()
    farm = json.loads(json.dumps(rate))
    del farm["mission"]["wind"]
    farm["mission"]["coverage"]["field"] = [list(p) for p in outer]
    farm["mission"]["coverage"]["exclusions"] = [[list(p) for p in h] for h in holes]
    farm["vehicle"]["battery_wh"] = 700
    heavy = json.loads(json.dumps(farm))
    heavy["mission"]["coverage"]["rate_l_ha"] = 60
    del heavy["vehicle"]["battery_wh"]
    return [("spray-rate", rate, True), ("farm-85-battery-700", farm, False), ("farm-85-60-l-ha", heavy, False)]


def rx_scenario():
    """(the prescription example as written, in local metres; the same as sent: with ORIGIN and its
    features in lon/lat)."""
    with open("examples/scenarios/spray-prescription.json") as f:
        local = json.load(f)
    sent = json.loads(json.dumps(local))
    sent["mission"]["origin"] = ORIGIN

    def lonlat(c):
        if isinstance(c[0], (int, float)):
            lat, lon, _ = expected_waypoints(ORIGIN, [(c[0], c[1], 0.0)])[0]
            return [lon, lat]
        return [lonlat(x) for x in c]
    for ft in sent["mission"]["coverage"]["prescription"]["features"]:
        ft["geometry"]["coordinates"] = lonlat(ft["geometry"]["coordinates"])
    return local, sent


def map_rate(zones, default, p):
    """(feature index or None, rate) at the local point p."""
    for k, (poly, rate) in enumerate(zones):
        if poly.contains(Point(p)):
            return k, rate
    return None, default


def sortie_of(res, s):
    """The 1-based sortie whose waypoints hold segment s."""
    return 1 + sum(1 for q in res["sorties"]["list"] if s["to"] > q["to"])


def check_rx_exports(base, job, out_dir):
    res, jid = job["result"], job["id"]
    spray = [s for s in res["segments"] if s["kind"] == "spray"]
    status, _, raw = http(base, f"/v1/plans/{jid}/path.geojson")
    assert status == 200, (status, raw[:300])
    with open(f"{out_dir}/spray-prescription.geojson", "wb") as f:
        f.write(raw)
    g = json.loads(raw)
    feats = [f for f in g["features"] if f["properties"].get("kind") == "spray"]
    assert len(feats) == len(spray), (len(feats), len(spray))
    for f, s in zip(feats, spray):
        p = f["properties"]
        assert shape(f["geometry"]).geom_type == "LineString", f["geometry"]["type"]
        assert (p["from"], p["to"]) == (s["from"], s["to"]), (p, s)
        assert p["rate_l_ha"] == s["rate_l_ha"] and p["speed_mps"] == s["speed_mps"], (p, s)
        assert p["sortie"] == sortie_of(res, s), (p, s)
        want = expected_waypoints(ORIGIN, res["waypoints"][s["from"]:s["to"] + 1])
        for c, (la, lo, _) in zip(f["geometry"]["coordinates"], want):
            assert abs(c[0] - lo) < 1e-7 and abs(c[1] - la) < 1e-7, (c, la, lo)
    status, _, raw = http(base, f"/v1/plans/{jid}/path.kml")
    assert status == 200, (status, raw[:300])
    path = f"{out_dir}/spray-prescription.kml"
    with open(path, "wb") as f:
        f.write(raw)
    doc = kml.KML.parse(path, validate=True).features[0]
    fs = {f.name: f for f in doc.features if isinstance(f, Folder)}
    marks = fs["Spray lines"].features
    assert len(marks) == len(spray), (len(marks), len(spray))
    for pm, s in zip(marks, spray):
        data = {d.name: d.value for d in pm.extended_data.elements}
        assert float(data["rate_l_ha"]) == s["rate_l_ha"] and float(data["speed_mps"]) == s["speed_mps"], data
        assert int(data["sortie"]) == sortie_of(res, s), (data, s)
    # Its ArduPilot files cannot set the pump per zone without vehicle.pump: withheld, saying so.
    for f in ("mission.plan?sortie=1&firmware=ardupilot", "mission.waypoints?sortie=1", "sorties.zip"):
        status, _, raw = http(base, f"/v1/plans/{jid}/{f}")
        problem = json.loads(raw)
        assert status == 409 and "different rates" in problem["detail"], (f, status, raw[:300])
        assert "vehicle.pump" in problem["detail"], problem
    return len(spray)


PUMP = {"servo": 9, "pwm_min": 1100, "pwm_max": 1900}


def px4_legs(text, xy):
    """(a, b, speed, level) of every leg a QGC .plan flies, replayed item by item."""
    items = json.loads(text)["mission"]["items"]
    steps = []
    for it in items:
        c, p = it["command"], it["params"]
        if c == 16:
            steps.append(("wp", xy(p[4], p[5])))
        elif c == 178:
            steps.append(("speed", p[1]))
        elif c == 187:
            steps.append(("level", (p[0] + 1) / 2))
    return replay(steps)


def ardupilot_legs(path, xy):
    """(a, b, speed, level) of every leg a .waypoints file flies, as pymavlink reads it."""
    loader = mavwp.MAVWPLoader()
    n = loader.load(path)
    steps = []
    for w in (loader.wp(i) for i in range(1, n)):
        if w.command == 16:
            steps.append(("wp", xy(w.x, w.y)))
        elif w.command == 178:
            steps.append(("speed", w.param2))
        elif w.command == 183:
            assert w.param1 == PUMP["servo"], w
            steps.append(("level", (w.param2 - PUMP["pwm_min"]) / (PUMP["pwm_max"] - PUMP["pwm_min"])))
        assert w.command != 216, "no DO_SPRAYER when the pump is driven by DO_SET_SERVO"
    return replay(steps)


def replay(steps):
    """The legs between consecutive waypoints, each with the speed and pump level set after its first."""
    legs, prev, speed, level = [], None, None, 0.0
    for kind, v in steps:
        if kind == "wp":
            if prev is not None:
                legs.append((prev, v, speed, level))
            prev = v
        elif kind == "speed":
            speed = v
        else:
            level = v
    return legs


def litres_by_feature(legs, zones, max_flow):
    """Litres the legs spray inside each zone, and in all."""
    per, total = [0.0] * len(zones), 0.0
    for a, b, speed, level in legs:
        if level <= 1e-9:
            continue
        line = LineString([a, b])
        per_m = level * max_flow / 60 / speed
        total += line.length * per_m
        for k, (poly, _) in enumerate(zones):
            per[k] += line.intersection(poly).length * per_m
    return per, total


def flown_files(base, jid, res, kind, out_dir):
    """The legs of every sortie's files of `kind` (px4 .plan or ardupilot .waypoints), tolerance 0."""
    xy, legs = to_local(ORIGIN), []
    for k in range(1, res["sorties"]["count"] + 1):
        f = f"mission.plan?firmware=px4&sortie={k}" if kind == "px4" else f"mission.waypoints?sortie={k}"
        status, _, raw = http(base, f"/v1/plans/{jid}/{f}&tolerance_m=0")
        assert status == 200, (kind, k, status, raw[:300])
        if kind == "px4":
            got = px4_legs(raw, xy)
        else:
            path = f"{out_dir}/spray-prescription-{k}.waypoints"
            with open(path, "wb") as fh:
                fh.write(raw)
            got = ardupilot_legs(path, xy)
        q = res["sorties"]["list"][k - 1]
        check_pump_off_outside_spray(res, q, got)
        legs += got
    return legs


def check_pump_off_outside_spray(res, q, legs):
    """With one file waypoint per result waypoint, leg j is edge q.from + j: the pump runs only on
    edges inside a spray segment."""
    assert len(legs) == q["to"] - q["from"], (len(legs), q)
    spray = [(s["from"], s["to"]) for s in res["segments"] if s["kind"] == "spray"]
    for j, (_, _, _, level) in enumerate(legs):
        e = q["from"] + j
        inside = any(a <= e < b for a, b in spray)
        assert inside == (level > 1e-9), (e, level, inside)


def check_flown_rates(base, sent, res, jid, zones, out_dir, v):
    """The PX4 files as planned, and the ArduPilot files of the same job with vehicle.pump, flown."""
    pumped = json.loads(json.dumps(sent))
    pumped["vehicle"]["pump"] = PUMP
    pjob = plan_job(base, pumped)
    assert pjob["result"]["waypoints"] == res["waypoints"], "the pump does not change the plan"
    out = {}
    for kind, job_id in (("px4", jid), ("ardupilot", pjob["id"])):
        per, total = litres_by_feature(flown_files(base, job_id, res, kind, out_dir), zones, v["max_flow_l_min"])
        for k, q in enumerate(res["coverage"]["rates"]):
            assert abs(per[k] - q["liquid_l"]) <= LIQUID_TOL * q["liquid_l"], (kind, k, per[k], q)
        assert abs(total - res["coverage"]["liquid_l"]) <= LIQUID_TOL * total, (kind, total)
        out[kind] = {"litres_by_feature": per, "litres": total}
    return out


def check_prescription(base, out_dir):
    local, sent = rx_scenario()
    job = plan_job(base, sent)
    res = job["result"]
    c, cov, v, sw = local["mission"]["coverage"], res["coverage"], vehicle(local), spacing(local)
    zones = [(shape(f["geometry"]), f["properties"]["rate_l_ha"]) for f in c["prescription"]["features"]]
    default = c.get("default_rate_l_ha", 0)
    field = Polygon(c["field"], c.get("exclusions", []))
    w = res["waypoints"]
    spray = [s for s in res["segments"] if s["kind"] == "spray"]
    lines = [LineString([(p[0], p[1]) for p in w[s["from"]:s["to"] + 1]]) for s in spray]
    pump_binds = 0
    for s, ln in zip(spray, lines):
        _, rate = map_rate(zones, default, ln.interpolate(0.5, normalized=True))
        assert rate > 0 and s["rate_l_ha"] == rate, (s, rate)
        best = min(v["max_spray_speed_mps"], v["max_flow_l_min"] / (rate * sw * 0.006))
        assert abs(s["speed_mps"] - best) < 1e-9, (s, best)
        assert abs(s["flow_l_min"] - rate * sw * s["speed_mps"] * 0.006) < 1e-9, s
        pump_binds += best < v["max_spray_speed_mps"]
    assert pump_binds > 0, "the pump never limits the speed"
    rates, per = cov["rates"], []
    assert [q["feature"] for q in rates] == list(range(len(zones))), rates
    for k, ((poly, rate), q) in enumerate(zip(zones, rates)):
        liquid = sum(ln.intersection(poly).length for ln in lines) * sw * rate / 1e4
        area = poly.intersection(field).area
        assert q["rate_l_ha"] == rate and abs(liquid - q["liquid_l"]) <= LIQUID_TOL * liquid, (k, liquid, q)
        assert abs(area - q["area_m2"]) <= AREA_TOL * area, (k, area, q)
        per.append({"feature": k, "rate_l_ha": rate, "liquid_l": q["liquid_l"], "recomputed_l": liquid,
                    "area_m2": q["area_m2"], "shapely_area_m2": area, "sprayed_m2": q["sprayed_m2"]})
    total = sum(ln.length * s["rate_l_ha"] for s, ln in zip(spray, lines)) * sw / 1e4
    assert abs(total - cov["liquid_l"]) <= LIQUID_TOL * total, (total, cov["liquid_l"])
    usable = 0.8 * v["battery_wh"]
    for k, q in enumerate(res["sorties"]["list"]):
        wh, litres, _ = sortie_energy_wh(local, res, q)
        assert q["liquid_l"] <= v["tank_l"] and abs(litres - q["liquid_l"]) <= LIQUID_TOL * litres, (k, litres, q)
        assert abs(wh - q["energy_wh"]) <= ENERGY_TOL * wh and q["energy_wh"] <= usable, (k, wh, q)
    count, bound = res["sorties"]["count"], math.ceil(cov["liquid_l"] / v["tank_l"])
    assert count <= bound + 1, (count, bound)
    exported = check_rx_exports(base, job, out_dir)
    flown = check_flown_rates(base, sent, res, job["id"], zones, out_dir, v)
    m = {"flown_files": flown, "name": "spray-prescription", "sorties": count, "ceil_liquid_over_tank": bound,
         "liquid_l": cov["liquid_l"], "liquid_recomputed_l": total, "features": per,
         "pump_bound_segments": pump_binds, "spray_segments_exported": exported, "elapsed_ms": res["elapsed_ms"]}
    print(json.dumps(m))
    return m


def main(base, out_dir):
    results = [check(base, name, s, exports) for name, s, exports in scenarios()]
    results.append(check_prescription(base, out_dir))
    with open(f"{out_dir}/spray_sorties.json", "w") as f:
        json.dump(results, f, indent=1)
    assert results[0]["tank_binds"] and not results[1]["tank_binds"], results
    assert abs(results[2]["spray_speed_mps"] - 12 / (60 * 8 * 0.006)) < 1e-9
    assert sum(r.get("resumed_mid_line", 0) for r in results) >= 2, results
    print(f"spraying sorties: {len(results)} jobs (one a three-rate prescription: liquid per feature, rates, speeds, "
          f"GeoJSON and KML properties); liquid within {LIQUID_TOL:.0%}, each sortie within its tank, "
          f"energy by Eq. 12 within {ENERGY_TOL:.0%} and within the usable battery")


if __name__ == "__main__":
    main(sys.argv[1], sys.argv[2])
