"""Checks that no spray band of a real plan overlaps an exclusion or a no-fly zone, and that the
reported `coverage.unsprayed_m2` is what shapely finds unsprayed (run by tests/clients/geo_files.sh).

usage: coverage_check.py BASE_URL OUT_DIR [--measure]

Nothing here uses the service's geometry: the bands, obstacles and areas are shapely's, built from
the request as sent and the job's result JSON (`waypoints`, `segments`).

- A spray band is a spray segment's waypoints (x, y) as a LineString buffered by swath/2 with flat
  caps. The obstacles: each exclusion buffered by `exclusion_buffer_m` (round joins), each no-fly
  cylinder a disc of radius + the airspace buffer_m + the coverage standoff (5 m, docs/coverage.md)
  + `exclusion_buffer_m`.
- Overlap is measured as a depth (Hausdorff-style): no point of a band may lie more than
  OVERLAP_TOL_M inside an obstacle, i.e. band ∩ (obstacle shrunk by OVERLAP_TOL_M) is empty. The
  largest intersection area of a band with an obstacle and the spray-line centre length over the
  exclusions are printed too.
- Unsprayed: the field (its holes the exclusions, minus each cylinder widened by buffer_m and the
  standoff: what the service counts as field) minus the union of the bands, against
  `coverage.unsprayed_m2` within UNSPRAYED_TOL; `unsprayed_m2` = `field_area_m2 · (1 − covered_fraction)`.

Scenarios: coverage-ridge as bundled (a 40 m pond); the same with `exclusion_buffer_m` 3; an
85-vertex field with two trees and a pond (64–112 m² holes), sent as a GeoJSON Polygon with holes in
WGS 84 (PROJ converts it); the same with a no-fly cylinder in the field and `exclusion_buffer_m` 1.5;
a corridor scan (`mission.coverage.corridor`, its strip shapely's buffer of the line) with a pond.

`--measure` prints the numbers without asserting and without `exclusion_buffer_m` (to measure
another build, e.g. one from before this rule, which does not know the field).
"""

import json
import math
import sys

from shapely.geometry import LineString, Point, Polygon
from shapely.ops import unary_union

from mission_files import ORIGIN, expected_waypoints, plan_job, to_local, with_origin

OVERLAP_TOL_M = 0.05
UNSPRAYED_TOL = 0.02
STANDOFF_M = 5.0


def ellipse(c, rx, ry, n, turn):
    """`n` points on the ellipse (rx, ry) around c, turned by `turn` radians."""
    out = []
    for i in range(n):
        t = 2 * math.pi * i / n
        x, y = rx * math.cos(t), ry * math.sin(t)
        out.append((c[0] + x * math.cos(turn) - y * math.sin(turn), c[1] + x * math.sin(turn) + y * math.cos(turn)))
    return out


def farm_rings():
    """An 85-vertex field around (365, 350) over the ridge and three small holes (local metres)."""
    outer = []
    for i in range(85):
        t = 2 * math.pi * i / 85
        r = 135 * (1 + 0.07 * math.sin(4 * t + 0.5) + 0.04 * math.cos(7 * t))
        outer.append((365 + r * math.cos(t), 350 + 0.95 * r * math.sin(t)))
    holes = [ellipse((300, 310), 5.2, 5.2, 9, 0.1),      # a tree, 78 m²
             ellipse((430, 330), 4.6, 4.6, 14, 0.0),     # a tree, 64 m²
             ellipse((380, 400), 9.0, 4.2, 11, -0.4)]    # a pond, 112 m²
    return outer, holes


def farm_scenario():
    """coverage-ridge with the 85-vertex field as a GeoJSON Polygon with holes, [lon, lat]."""
    s = with_origin("coverage-ridge")
    outer, holes = farm_rings()
    lonlat = [[[lon, lat] for lat, lon, _ in expected_waypoints(ORIGIN, [(x, y, 0) for x, y in r])]
              for r in [outer] + holes]
    s["mission"]["coverage"]["field"] = {"type": "Polygon", "coordinates": [r + r[:1] for r in lonlat]}
    s["mission"]["coverage"]["exclusions"] = []
    return s


def local_rings(coverage):
    """The field and exclusions as sent, in local metres (PROJ for a GeoJSON Polygon); a corridor's
    field is shapely's buffer of its line (flat ends, mitred joints)."""
    if "corridor" in coverage:
        c = coverage["corridor"]
        strip = LineString(c["line"]).buffer(c["width_m"] / 2, cap_style="flat", join_style="mitre", mitre_limit=10)
        return list(strip.exterior.coords)[:-1], coverage.get("exclusions", [])
    f = coverage["field"]
    if isinstance(f, dict):
        back = to_local(ORIGIN)
        rings = [[back(lat, lon) for lon, lat in r] for r in f["coordinates"]]
        return rings[0], rings[1:]
    return f, coverage.get("exclusions", [])


def obstacles(scenario):
    cov = scenario["mission"]["coverage"]
    e = cov.get("exclusion_buffer_m", 0)
    _, holes = local_rings(cov)
    obs = [("exclusion %d" % k, Polygon(h).buffer(e, quad_segs=64) if e > 0 else Polygon(h))
           for k, h in enumerate(holes)]
    air = scenario.get("airspace", {"no_fly": []})
    for k, z in enumerate(air["no_fly"]):
        assert z["kind"] == "cylinder", "the checker widens cylinders only"
        r = z["radius_m"] + air.get("buffer_m", 0) + STANDOFF_M + e
        obs.append(("zone %d" % k, Point(z["center"]).buffer(r, quad_segs=256)))
    return obs


def spray_segments(res):
    w = res["waypoints"]
    return [LineString([(p[0], p[1]) for p in w[s["from"]:s["to"] + 1]])
            for s in res["segments"] if s["kind"] == "spray"]


def field_minus_zones(scenario):
    cov, air = scenario["mission"]["coverage"], scenario.get("airspace", {"no_fly": []})
    outer, holes = local_rings(cov)
    field = Polygon(outer, holes)
    for z in air["no_fly"]:
        field = field.difference(Point(z["center"]).buffer(z["radius_m"] + air.get("buffer_m", 0) + STANDOFF_M,
                                                           quad_segs=256))
    return field


def measure(base, name, scenario):
    job = plan_job(base, scenario)
    res, cov = job["result"], job["result"]["coverage"]
    half = scenario["mission"]["coverage"]["swath_width_m"] / 2
    lines = spray_segments(res)
    bands = [ln.buffer(half, cap_style="flat") for ln in lines]
    deep, worst_area, over = [], 0.0, 0.0
    for what, o in obstacles(scenario):
        core = o.buffer(-OVERLAP_TOL_M, quad_segs=64)
        for k, b in enumerate(bands):
            worst_area = max(worst_area, b.intersection(o).area)
            if b.intersects(core):
                deep.append((what, k))
        if what.startswith("exclusion"):
            over += sum(ln.intersection(o).length for ln in lines)
    unsprayed = field_minus_zones(scenario).difference(unary_union(bands)).area
    m = {"name": name, "spray_segments": len(lines), "bands_deeper_than_tol": len(deep),
         "largest_overlap_m2": worst_area, "centre_over_exclusions_m": over,
         "unsprayed_shapely_m2": unsprayed, "unsprayed_m2": cov.get("unsprayed_m2"),
         "covered_fraction": cov["covered_fraction"], "field_area_m2": cov["field_area_m2"],
         "spray_length_m": cov["spray_length_m"]}
    print(json.dumps(m))
    return m, deep


def check(m, deep):
    name = m["name"]
    assert m["spray_segments"] > 10, (name, m)
    assert not deep, f"{name}: bands reach more than {OVERLAP_TOL_M} m into {deep[:5]}"
    assert m["centre_over_exclusions_m"] < 1e-6, (name, m)
    got, want = m["unsprayed_m2"], m["unsprayed_shapely_m2"]
    assert want > 10, (name, m)
    assert abs(got - want) <= UNSPRAYED_TOL * want, f"{name}: unsprayed_m2 {got} vs shapely's {want}"
    assert abs(got - m["field_area_m2"] * (1 - m["covered_fraction"])) < 1e-6 * m["field_area_m2"], (name, m)


def corridor_scenario():
    """coverage-ridge's swath as a corridor scan: a 40 m strip along a line that bends twice (by 39°
    and 51°), with a pond on the line."""
    s = with_origin("coverage-ridge")
    cov = s["mission"]["coverage"]
    del cov["field"], cov["angle_deg"]
    cov["corridor"] = {"line": [[150, 450], [330, 470], [500, 330], [520, 200]], "width_m": 40}
    cov["exclusions"] = [ellipse((420, 404), 7, 5, 12, 0.3)]
    return s


def scenarios(buffers):
    """The four scenarios; without `buffers`, those that set `exclusion_buffer_m` lose it (the
    cylinder stays) and the one that only adds a buffer is left out."""
    ridge = with_origin("coverage-ridge")
    farm = farm_scenario()
    b3 = json.loads(json.dumps(ridge))
    b3["mission"]["coverage"]["exclusion_buffer_m"] = 3
    z = json.loads(json.dumps(farm))
    z["airspace"] = {"buffer_m": 2, "no_fly": [{"kind": "cylinder", "center": [330, 390], "radius_m": 9}]}
    z["mission"]["coverage"]["exclusion_buffer_m"] = 1.5
    if buffers:
        return [("coverage-ridge", ridge), ("farm-85-three-holes", farm), ("coverage-ridge-buffer-3", b3),
                ("farm-85-cylinder-buffer-1.5", z), ("corridor-bends-pond", corridor_scenario())]
    del z["mission"]["coverage"]["exclusion_buffer_m"]
    return [("coverage-ridge", ridge), ("farm-85-three-holes", farm), ("farm-85-cylinder", z)]


def main(base, out_dir, only_measure):
    results = [measure(base, name, s) for name, s in scenarios(not only_measure)]
    with open(f"{out_dir}/coverage_check.json", "w") as f:
        json.dump([m for m, _ in results], f, indent=1)
    if only_measure:
        return
    for m, deep in results:
        check(m, deep)
    print(f"coverage bands: {len(results)} plans, no band more than {OVERLAP_TOL_M} m into an exclusion or zone; "
          f"unsprayed_m2 within {UNSPRAYED_TOL:.0%} of shapely's")


if __name__ == "__main__":
    main(sys.argv[1], sys.argv[2], "--measure" in sys.argv[3:])
