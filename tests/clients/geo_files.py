"""Checks uavplan's GeoJSON and KML exports of plans with no-fly zones, a via point and a coverage
field, with readers nobody here wrote (run by tests/clients/geo_files.sh).

usage: geo_files.py BASE_URL OUT_DIR

- GeoJSON: every feature's geometry is built by shapely (`shapely.geometry.shape`); the zones, projected
  back to the local frame by PROJ, equal the zones of the request widened by `buffer_m` (shapely's
  `buffer`), with their `name`, `floor_m` and `ceiling_m`; cylinders have `circle_vertices` vertices; the
  via point and every segment's waypoints are where PROJ puts the job's local points; the field is the
  request's field with its exclusions as holes.
- KML: parsed and validated against the OGC KML 2.2 schema by fastkml; the same zone shapes, extruded
  with `altitudeMode absolute` up to the ceiling (or the terrain box's top) with the floor as a second
  polygon; the via point placemark; one styled LineString per spray segment; the field.
- A plan that is not verified (paper-s1 with its goal walled off): its KML is still valid KML 2.2
  (fastkml), with the document and the path named "NOT VERIFIED: …" and the reason as their
  description; its GeoJSON path says `feasible: false` with `infeasible_reason`.
"""

import json
import sys

from fastkml import Folder, Placemark, kml
from shapely.geometry import Polygon, shape

from mission_files import (ORIGIN, airspace_scenario, expected_waypoints, fetch, http, plan_job, to_local,
                           with_origin, zone_shape)

AREA_TOL = 2e-3  # symmetric difference / area: the arcs' chords against shapely's


def same_shape(got, want, what):
    assert got.is_valid, f"{what}: not a valid polygon"
    diff = got.symmetric_difference(want).area / want.area
    assert diff < AREA_TOL, f"{what}: differs from the expected shape by {diff:.3%} of its area"


def local_polygon(rings_lonlat):
    f = to_local(ORIGIN)
    rings = [[f(lat, lon) for lon, lat, *_ in r] for r in rings_lonlat]
    return Polygon(rings[0], rings[1:])


def near_points(coords, want, what):
    """`coords` ([lon, lat, alt] each) are the expected (lat, lon, alt) points."""
    assert len(coords) == len(want), (what, len(coords), len(want))
    for k, (c, (la, lo, al)) in enumerate(zip(coords, want)):
        assert abs(c[0] - lo) < 1e-7 and abs(c[1] - la) < 1e-7 and abs(c[2] - al) < 1e-3, (what, k, c)


def check_geojson(g, scenario, res):
    assert g["type"] == "FeatureCollection", g["type"]
    feats = g["features"]
    geoms = [shape(f["geometry"]) for f in feats]
    assert feats[0]["properties"]["feature"] == "path" and geoms[0].geom_type == "LineString"
    near_points(feats[0]["geometry"]["coordinates"], expected_waypoints(ORIGIN, res["waypoints"]), "path")
    by = lambda kind: [(f, s) for f, s in zip(feats, geoms) if f["properties"]["feature"] == kind]  # noqa: E731
    air = scenario.get("airspace", {"no_fly": []})
    zones = by("no_fly_zone")
    assert len(zones) == len(air["no_fly"]), (len(zones), len(air["no_fly"]))
    for i, ((f, s), z) in enumerate(zip(zones, air["no_fly"])):
        p = f["properties"]
        assert s.geom_type == "Polygon" and p["index"] == i
        assert (p["name"], p["floor_m"], p["ceiling_m"]) == (z.get("name"), z.get("floor_m"), z.get("ceiling_m")), p
        if z["kind"] == "cylinder":
            assert len(f["geometry"]["coordinates"][0]) - 1 == p["circle_vertices"] > 3, p
        same_shape(local_polygon(f["geometry"]["coordinates"]), zone_shape(z, air.get("buffer_m", 0)), f"zone {i}")
    via = by("via")
    assert len(via) == len(scenario["mission"].get("via", [])), len(via)
    near_points([f["geometry"]["coordinates"] for f, _ in via],
                expected_waypoints(ORIGIN, scenario["mission"].get("via", [])), "via")
    segs = by("segment")
    want = res.get("segments", [])
    assert [(f["properties"]["kind"], f["properties"]["from"], f["properties"]["to"]) for f, _ in segs] == \
        [(s["kind"], s["from"], s["to"]) for s in want]
    for (f, s), w in zip(segs, want):
        near_points(f["geometry"]["coordinates"],
                    expected_waypoints(ORIGIN, res["waypoints"][w["from"]:w["to"] + 1]), "segment")
    field = by("field")
    cov = scenario["mission"].get("coverage")
    assert len(field) == (cov is not None)
    if cov:
        same_shape(local_polygon(field[0][0]["geometry"]["coordinates"]),
                   Polygon(cov["field"], cov.get("exclusions", [])), "field")
    return len(zones), len(via), sum(s["kind"] == "spray" for s in want)


def folders(doc):
    return {f.name: f for f in doc.features if isinstance(f, Folder)}


def check_kml_zones(folder, air, top):
    marks = [p for p in folder.features if isinstance(p, Placemark)]
    assert len(marks) == len(air["no_fly"]), len(marks)
    for i, (pm, z) in enumerate(zip(marks, air["no_fly"])):
        kg = pm.kml_geometry
        polys = kg.kml_geometries if type(kg).__name__ == "MultiGeometry" else [kg]
        roof = polys[0]
        assert roof.extrude is True and roof.altitude_mode.value == "absolute", (i, roof.extrude)
        ring = list(roof.geometry.exterior.coords)
        want_top = ORIGIN["alt_m"] + z.get("ceiling_m", top)
        assert all(abs(c[2] - want_top) < 1e-3 for c in ring), (i, ring[0], want_top)
        if "floor_m" in z:
            assert len(polys) == 2, f"zone {i}: the floor polygon is missing"
            assert all(abs(c[2] - ORIGIN["alt_m"] - z["floor_m"]) < 1e-3 for c in polys[1].geometry.exterior.coords)
        else:
            assert len(polys) == 1
        data = {d.name: float(d.value) for d in pm.extended_data.elements}
        assert data.get("floor_m") == z.get("floor_m") and data.get("ceiling_m") == z.get("ceiling_m"), data
        same_shape(local_polygon([ring]), zone_shape(z, air.get("buffer_m", 0)), f"KML zone {i}")


def check_kml(path, scenario, res):
    doc = kml.KML.parse(path, validate=True).features[0]
    top = scenario["terrain"]["size"][2]
    marks = [p for p in doc.features if isinstance(p, Placemark)]
    assert len(marks) == 1 and marks[0].kml_geometry.altitude_mode.value == "absolute"
    near_points(list(marks[0].geometry.coords), expected_waypoints(ORIGIN, res["waypoints"]), "KML path")
    fs = folders(doc)
    if "airspace" in scenario:
        check_kml_zones(fs["No-fly zones"], scenario["airspace"], top)
    via = scenario["mission"].get("via", [])
    if via:
        pts = [list(p.geometry.coords)[0] for p in fs["Via points"].features]
        near_points(pts, expected_waypoints(ORIGIN, via), "KML via")
    spray = [s for s in res.get("segments", []) if s["kind"] == "spray"]
    if spray:
        lines = fs["Spray lines"].features
        assert len(lines) == len(spray), (len(lines), len(spray))
        styles = {s.id for s in doc.styles}
        for pm, s in zip(lines, spray):
            assert pm.style_url.url == "#spray" and "spray" in styles
            near_points(list(pm.geometry.coords),
                        expected_waypoints(ORIGIN, res["waypoints"][s["from"]:s["to"] + 1]), "KML spray")
        cov = scenario["mission"]["coverage"]
        g = fs["Field"].features[0].geometry
        rings = [list(g.exterior.coords)] + [list(r.coords) for r in g.interiors]
        same_shape(local_polygon(rings), Polygon(cov["field"], cov.get("exclusions", [])), "KML field")
    assert set(fs) <= {"No-fly zones", "Via points", "Spray lines", "Field"}, set(fs)


def check_unverified(base, out_dir):
    scenario = with_origin("paper-s1")
    bar = lambda x0, y0, x1, y1: {"kind": "polygon", "vertices": [[x0, y0], [x1, y0], [x1, y1], [x0, y1]]}  # noqa: E731
    scenario["airspace"] = {"no_fly": [bar(66, 76, 74, 110), bar(86, 76, 94, 110), bar(66, 76, 94, 84),
                                       bar(66, 96, 94, 110)]}
    status, _, raw = http(base, "/v1/plans?wait=60", scenario)
    job = json.loads(raw)
    assert status == 200 and job["status"] == "succeeded" and not job["result"]["feasible"], raw[:300]
    why = job["result"]["infeasible_reason"]
    path, _ = fetch(base, f"/v1/plans/{job['id']}/path.kml", out_dir, "unverified.kml")
    doc = kml.KML.parse(path, validate=True).features[0]
    mark = [p for p in doc.features if isinstance(p, Placemark)][0]
    for what in (doc, mark):
        assert what.name.startswith("NOT VERIFIED: "), what.name
        assert "NOT VERIFIED" in what.description and why in what.description, what.description
    _, raw = fetch(base, f"/v1/plans/{job['id']}/path.geojson", out_dir, "unverified.geojson")
    props = json.loads(raw)["features"][0]["properties"]
    assert props["feasible"] is False and props["infeasible_reason"] == why, props
    print(f"fastkml: the KML of an unverified plan is valid KML 2.2 named {doc.name!r}; GeoJSON feasible false")


def main(base, out_dir):
    airspace = airspace_scenario()
    airspace["mission"]["via"] = [[50, 80, 150]]
    for name, scenario in (("airspace", airspace), ("coverage", with_origin("coverage-ridge"))):
        job = plan_job(base, scenario)
        res = job["result"]
        _, raw = fetch(base, f"/v1/plans/{job['id']}/path.geojson", out_dir, f"{name}.geojson")
        z, v, s = check_geojson(json.loads(raw), scenario, res)
        path, _ = fetch(base, f"/v1/plans/{job['id']}/path.kml", out_dir, f"{name}.kml")
        check_kml(path, scenario, res)
        print(f"shapely + fastkml: {name} GeoJSON and KML carry {z} zones, {v} via points, "
              f"{s} spray segments, checked against the request and PROJ")
    check_unverified(base, out_dir)


if __name__ == "__main__":
    main(*sys.argv[1:3])
