"""Checks uavplan's DJI WPML export, mission.kmz, with readers nobody here wrote (run by
tests/clients/mission_files.sh).

usage: kmz_files.py BASE_URL OUT_DIR

Plans examples/scenarios/survey-ridge.json (a mapping survey) and coverage-ridge.json (a spray job),
both with mission_files.ORIGIN, and downloads their `mission.kmz?tolerance_m=0` (every planned
waypoint). The zip is opened with Python's zipfile; `wpmz/template.kml` is read by fastkml (a KML 2.2
reader: one point placemark per waypoint) and both files by lxml, which checks the namespaces (KML 2.2
and `http://www.dji.com/wpmz/1.0.2`) and every element's name against the set below, taken from the
DJI Cloud API's WPML specification (template.kml, waylines.wpml, common elements): an unknown `wpml:`
element fails. Each placemark's lon/lat is checked against the job's `waypoints_wgs84` when it has
them, else against pyproj's conversion of its local waypoints (mission_files.expected_waypoints), to
1e-7 degrees; its height (`relativeToStartPoint`) against `waypoints[i][2] - waypoints[0][2]` plus the
first waypoint's height above the ground under it (the .plan's home), to 0.01 m; the survey's shooting
against `coverage.camera.trigger_distance_m` on each imaging run; the spray job has no action.
"""

import io
import json
import sys
import zipfile

from fastkml import kml
from fastkml.geometry import Point
from lxml import etree

from mission_files import ORIGIN, expected_waypoints, fetch, plan_job, with_origin

KML_NS, WPML_NS = "http://www.opengis.net/kml/2.2", "http://www.dji.com/wpmz/1.0.2"
KML_ELEMENTS = {"kml", "Document", "Folder", "Placemark", "Point", "coordinates"}
# The WPML elements the export writes, each as the specification names it.
COMMON = {
    "missionConfig", "flyToWaylineMode", "finishAction", "exitOnRCLost", "executeRCLostAction",
    "takeOffSecurityHeight", "globalTransitionalSpeed", "droneInfo", "droneEnumValue",
    "droneSubEnumValue", "payloadInfo", "payloadEnumValue", "payloadSubEnumValue",
    "payloadPositionIndex", "templateId", "autoFlightSpeed", "index", "waypointSpeed",
    "actionGroup", "actionGroupId", "actionGroupStartIndex", "actionGroupEndIndex", "actionGroupMode",
    "actionTrigger", "actionTriggerType", "actionTriggerParam", "action", "actionId",
    "actionActuatorFunc", "actionActuatorFuncParam", "fileSuffix", "useGlobalPayloadLensIndex",
}
WPML_ELEMENTS = {
    "template.kml": COMMON | {
        "author", "templateType", "waylineCoordinateSysParam", "coordinateMode", "heightMode",
        "globalHeight", "gimbalPitchMode", "globalWaypointHeadingParam", "waypointHeadingMode",
        "globalWaypointTurnMode", "ellipsoidHeight", "height", "useGlobalHeight", "useGlobalSpeed",
        "useGlobalHeadingParam", "useGlobalTurnParam",
    },
    "waylines.wpml": COMMON | {
        "executeHeightMode", "waylineId", "executeHeight", "waypointHeadingParam",
        "waypointHeadingMode", "waypointTurnParam", "waypointTurnMode", "waypointTurnDampingDist",
    },
}
TRIGGER_TYPES = {"reachPoint", "betweenAdjacentPoints", "multipleTiming", "multipleDistance"}
DEG_TOL, HEIGHT_TOL, MAX_SPEED = 1e-7, 0.01, 15.0


def w(tag):
    return f"{{{WPML_NS}}}{tag}"


def k(tag):
    return f"{{{KML_NS}}}{tag}"


def check_names(root, name):
    """KML 2.2 and WPML 1.0.2 namespaces, and only the element names the specification publishes."""
    assert root.tag == k("kml"), root.tag
    assert root.nsmap.get(None) == KML_NS and root.nsmap.get("wpml") == WPML_NS, root.nsmap
    for el in root.iter():
        q = etree.QName(el)
        if q.namespace == KML_NS:
            assert q.localname in KML_ELEMENTS, f"{name}: KML element {q.localname}"
        else:
            assert q.namespace == WPML_NS, f"{name}: element {el.tag} in no known namespace"
            assert q.localname in WPML_ELEMENTS[name], f"{name}: unknown element wpml:{q.localname}"


def read_kmz(raw):
    z = zipfile.ZipFile(io.BytesIO(raw))
    assert sorted(z.namelist()) == ["wpmz/template.kml", "wpmz/waylines.wpml"], z.namelist()
    return z.read("wpmz/template.kml"), z.read("wpmz/waylines.wpml")


def fastkml_points(template):
    """(lon, lat) of each point placemark of template.kml, by fastkml."""
    doc = kml.KML.from_string(template)
    (document,) = doc.features
    (folder,) = document.features
    out = []
    for p in folder.features:
        assert isinstance(p.kml_geometry, Point), p.kml_geometry
        out.append((p.geometry.x, p.geometry.y))
    return out


def placemarks(root):
    (folder,) = root.find(k("Document")).findall(k("Folder"))
    return folder, folder.findall(k("Placemark"))


def text(el, tag):
    found = el.find(w(tag))
    assert found is not None, f"wpml:{tag} missing under {el.tag}"
    return found.text


def check_positions(pms, job, height_tag, ground):
    """lon/lat against the job's WGS 84 waypoints, heights against its local z above the ground."""
    res = job["result"]
    local = res["waypoints"]
    want = res.get("waypoints_wgs84") or [[lon, lat] for lat, lon, _ in expected_waypoints(ORIGIN, local)]
    assert len(pms) == len(local), (len(pms), len(local))
    for i, (pm, (lon, lat, *_)) in enumerate(zip(pms, want)):
        assert int(text(pm, "index")) == i
        x, y = (float(v) for v in pm.find(k("Point")).find(k("coordinates")).text.strip().split(","))
        assert abs(x - lon) <= DEG_TOL and abs(y - lat) <= DEG_TOL, (i, (x, y), (lon, lat))
        h = float(text(pm, height_tag))
        h0 = local[0][2] - ground
        assert abs(h - (local[i][2] - local[0][2]) - h0) <= HEIGHT_TOL, (i, h, local[i][2])
        assert 0 < float(text(pm, "waypointSpeed")) <= MAX_SPEED, "WPML's and the Mavic 3M's 15 m/s"


def imaging_runs(res):
    runs = []
    for s in res["segments"]:
        if s["kind"] != "spray":
            continue
        if runs and runs[-1][1] == s["from"]:
            runs[-1] = (runs[-1][0], s["to"])
        else:
            runs.append((s["from"], s["to"]))
    return runs


def shooting(root):
    """(start, end, trigger type, distance, functions) of every action group."""
    out = []
    for g in root.iter(w("actionGroup")):
        t = g.find(w("actionTrigger"))
        kind = text(t, "actionTriggerType")
        assert kind in TRIGGER_TYPES, kind
        funcs = [text(a, "actionActuatorFunc") for a in g.findall(w("action"))]
        out.append((int(text(g, "actionGroupStartIndex")), int(text(g, "actionGroupEndIndex")), kind,
                    float(text(t, "actionTriggerParam")), funcs))
    return out


def check_file(base, out_dir, scenario):
    job = plan_job(base, with_origin(scenario))
    jid = job["id"]
    _, raw = fetch(base, f"/v1/plans/{jid}/mission.kmz?tolerance_m=0", out_dir, f"{scenario}.kmz")
    _, plan = fetch(base, f"/v1/plans/{jid}/mission.plan?tolerance_m=0", out_dir, f"{scenario}-kmz.plan")
    ground = json.loads(plan)["mission"]["plannedHomePosition"][2] - ORIGIN["alt_m"]
    template, waylines = read_kmz(raw)
    pts = fastkml_points(template)
    roots = {}
    for name, body in (("template.kml", template), ("waylines.wpml", waylines)):
        roots[name] = etree.fromstring(body)
        check_names(roots[name], name)
    t_folder, t_pms = placemarks(roots["template.kml"])
    folder, pms = placemarks(roots["waylines.wpml"])
    assert len(pts) == len(t_pms) == len(pms), (len(pts), len(t_pms), len(pms))
    assert text(folder, "executeHeightMode") == "relativeToStartPoint"
    coord = t_folder.find(w("waylineCoordinateSysParam"))
    assert (text(coord, "coordinateMode"), text(coord, "heightMode")) == ("WGS84", "relativeToStartPoint")
    check_positions(pms, job, "executeHeight", ground)
    check_positions(t_pms, job, "height", ground)
    for i, ((x, y), pm) in enumerate(zip(pts, pms)):
        c = pm.find(k("Point")).find(k("coordinates")).text.strip().split(",")
        assert (x, y) == (float(c[0]), float(c[1])), (i, (x, y), c)
    return job, roots


def main(base, out_dir):
    job, roots = check_file(base, out_dir, "survey-ridge")
    res = job["result"]
    d = res["coverage"]["camera"]["trigger_distance_m"]
    runs = imaging_runs(res)
    assert runs, "the survey has no imaging run"
    for name, root in roots.items():
        got = shooting(root)
        want = [(a, b, "multipleDistance", d, ["takePhoto"]) for a, b in runs]
        assert len(got) == len(want), (name, len(got), len(want))
        for g, e in zip(got, want):
            assert g[:3] == e[:3] and abs(g[3] - d) <= 1e-9 * d and g[4] == e[4], (name, g, e)
    print(f"fastkml + lxml: survey-ridge.kmz has {len(res['waypoints'])} placemarks at their WGS 84 "
          f"positions and heights above take-off, and {len(runs)} imaging runs each shooting every {d:.3f} m")
    _, roots = check_file(base, out_dir, "coverage-ridge")
    assert all(not shooting(r) for r in roots.values()), "a spray job has no camera action"
    print("fastkml + lxml: coverage-ridge.kmz (a spray job) has its placemarks and no action")


if __name__ == "__main__":
    main(*sys.argv[1:3])
