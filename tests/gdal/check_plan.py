"""Independent check of plans over stored DEMs, against the real server.

GDAL (rasterio) writes two DEMs with nodata edges: a UTM Float32 one (DEFLATE, floating-point
predictor, tiled) and a WGS 84 lat/lon Int16 one (SRTM-like, 1 arc-second). Each is uploaded to the
running service (POST /v1/terrains), then planned over with lat/lon start and goal given as `agl_m`.
The result's `waypoints_wgs84` are carried with PROJ (pyproj) into the planning frame the result's
`frame` names, every segment is densified there (the flown polyline is straight in the planning
frame), the dense points are carried into the raster's CRS and the ground under them is sampled with
this script's own bilinear between pixel centres of the raster as rasterio reads it. Checks:
- `waypoints_wgs84` and `waypoints` describe the same points (1 mm);
- the service's ground model (examples/dem_probe, the library the server runs, at the same local
  points) agrees with this ground to 0.05 m at every dense point;
- the start and goal are `agl_m` above this ground (0.05 m);
- where `feasible` is true, every dense point keeps `min_clearance_m` (less 0.05 m) over this ground,
  and the plan is required to be feasible (else the check proves nothing);
- no dense point lies over a cell one of whose four corner pixels is nodata;
- the reported `min_clearance_m` is no lower than this check's dense minimum less 0.05 m.

Usage: python3 tests/gdal/check_plan.py BASE_URL PATH/TO/dem_probe OUT_DIR
"""

import json
import os
import subprocess
import sys
import time
import urllib.error
import urllib.request

import numpy as np
import pyproj
import rasterio
from rasterio.transform import from_origin

import tally
from tally import finish

BASE, PROBE, OUT = sys.argv[1], sys.argv[2], sys.argv[3]
RNG = np.random.default_rng(20261217)
TOL_M = 0.05


def check(name, ok, detail=""):
    tally.check(name, ok, detail, verbose=True)


def http(method, path, body=None, ctype="application/json"):
    data = body if isinstance(body, (bytes, type(None))) else json.dumps(body).encode()
    req = urllib.request.Request(BASE + path, data=data, method=method,
                                 headers={"Content-Type": ctype} if data is not None else {})
    try:
        with urllib.request.urlopen(req, timeout=120) as r:
            return r.status, json.loads(r.read() or b"null")
    except urllib.error.HTTPError as e:
        return e.code, json.loads(e.read() or b"null")


# ---- DEMs written by GDAL ----------------------------------------------------------------------

def hills(rows, cols, base, amp):
    y, x = np.mgrid[0:rows, 0:cols]
    return base + amp * (np.sin(x / 23.0) * np.cos(y / 17.0) + 0.5 * np.sin((x + 2 * y) / 41.0))


def nodata_edges(z, nd, rng):
    """Nodata along the edges (a ragged band, as a survey's footprint leaves) and a few holes."""
    rows, cols = z.shape
    z[:4, :] = nd
    z[:, :3] = nd
    for r in range(rows):
        z[r, cols - 1 - rng.integers(2, 6):] = nd
    z[rows - 3:, :] = nd
    for _ in range(8):
        r, c = rng.integers(6, rows - 6), rng.integers(6, cols - 8)
        z[r:r + 2, c:c + 2] = nd
    # a hole across the straight line between the mission points (see `plan`): the path must go round
    r, c = rows // 2, cols // 2
    z[r - 6:r + 6, c - 6:c + 6] = nd
    return z


def write_utm(path):
    rows, cols = 300, 360
    z = hills(rows, cols, 420.0, 30.0).astype("float32")
    z = nodata_edges(z, -9999.0, RNG)
    with rasterio.open(path, "w", driver="GTiff", height=rows, width=cols, count=1, dtype="float32",
                       crs="EPSG:32632", transform=from_origin(500_000.0, 5_210_000.0, 2.0, 2.0),
                       nodata=-9999.0, compress="deflate", predictor=3, tiled=True,
                       blockxsize=128, blockysize=128) as dst:
        dst.write(z, 1)


def write_wgs84(path):
    rows, cols = 150, 180
    z = np.round(hills(rows, cols, 1200.0, 90.0)).astype("int16")
    z = nodata_edges(z, -32768, RNG)
    px = 1 / 3600
    with rasterio.open(path, "w", driver="GTiff", height=rows, width=cols, count=1, dtype="int16",
                       crs="EPSG:4326", transform=from_origin(8.3, 47.05, px, px), nodata=-32768,
                       compress="deflate") as dst:
        dst.write(z, 1)


# ---- this script's own ground model --------------------------------------------------------------

class Ground:
    """Bilinear between pixel centres in the raster's CRS (pixel-is-area); NaN over a cell that
    touches nodata or outside the pixel-centre hull."""

    def __init__(self, path):
        with rasterio.open(path) as src:
            self.a = src.read(1, masked=True).astype(np.float64).filled(np.nan)
            self.inv = ~src.transform
            self.crs = pyproj.CRS.from_user_input(src.crs.to_wkt())

    def at(self, xs, ys):
        rows, cols = self.a.shape
        out = np.full(len(xs), np.nan)
        for k, (x, y) in enumerate(zip(xs, ys)):
            col, row = self.inv * (x, y)
            u, v = col - 0.5, row - 0.5
            if not (0 <= u <= cols - 1 and 0 <= v <= rows - 1):
                continue
            i, j = min(int(np.floor(u)), cols - 2), min(int(np.floor(v)), rows - 2)
            fx, fy = u - i, v - j
            q = self.a[j:j + 2, i:i + 2]
            top = q[0, 0] * (1 - fx) + q[0, 1] * fx
            bot = q[1, 0] * (1 - fx) + q[1, 1] * fx
            out[k] = top * (1 - fy) + bot * fy
        return out

    def point(self, frac, margin):
        """(x, y) in the raster CRS of the pixel at fractions `frac` (of cols, rows) of the raster,
        asserted at least `margin` pixels from any nodata pixel."""
        rows, cols = self.a.shape
        c, r = frac[0] * cols, (1 - frac[1]) * rows
        r0, c0 = int(r), int(c)
        assert not np.isnan(self.a[r0 - margin:r0 + margin + 1, c0 - margin:c0 + margin + 1]).any()
        return (~self.inv) * (c, r)


def planar_crs(frame, raster_crs):
    pl = frame["planar"]
    if pl["kind"] == "native":
        return raster_crs
    return pyproj.CRS.from_proj4(f"+proj=tmerc +lat_0=0 +lon_0={pl['lon0_deg']!r} +k=1 +x_0=0 +y_0=0 "
                                 "+ellps=WGS84 +units=m +no_defs")


def probe_local(path, pts):
    pfile = os.path.join(OUT, os.path.basename(path) + ".local.json")
    with open(pfile, "w") as f:
        json.dump({"local": [[float(x), float(y)] for x, y in pts]}, f)
    out = subprocess.run([PROBE, path, "--points", pfile], capture_output=True, text=True, check=True)
    return np.array([np.nan if v is None else v for v in json.loads(out.stdout)["at_local"]])


# ---- one DEM: upload, plan, check ------------------------------------------------------------------

def upload(name, path):
    with open(path, "rb") as f:
        data = f.read()
    s, meta = http("POST", "/v1/terrains", data, "image/tiff")
    check(f"{name}: upload answers 201", s == 201, f"{s} {meta}")
    s2, again = http("POST", "/v1/terrains", data, "application/octet-stream")
    check(f"{name}: the same bytes again answer 200 with the same id", s2 == 200 and again["id"] == meta["id"],
          f"{s2} {again}")
    return meta


def plan(name, meta, ground, to_wgs, agl, clearance):
    pts = [to_wgs.transform(*ground.point(f, 8)) for f in ((0.15, 0.2), (0.85, 0.8))]
    body = {"name": f"gdal-{name}", "terrain": {"kind": "stored", "id": meta["id"]},
            "mission": {"start": {"lon": pts[0][0], "lat": pts[0][1], "agl_m": agl[0]},
                        "goal": {"lon": pts[1][0], "lat": pts[1][1], "agl_m": agl[1]},
                        "min_clearance_m": clearance},
            "planner": {"seed": 7}}
    s, job = http("POST", "/v1/plans", body)
    if s != 202:
        raise RuntimeError(f"{name}: submit answered {s}: {job}")
    for _ in range(1200):
        s, job = http("GET", f"/v1/plans/{job['id']}")
        if job.get("status") in ("succeeded", "failed", "cancelled"):
            break
        time.sleep(0.1)
    check(f"{name}: the job succeeded", job.get("status") == "succeeded", job.get("status"))
    return pts, job.get("result") or {}


def densify(planar_pts, step_m):
    out = [planar_pts[0]]
    for a, b in zip(planar_pts[:-1], planar_pts[1:]):
        n = max(1, int(np.ceil(np.hypot(b[0] - a[0], b[1] - a[1]) / step_m)))
        t = np.arange(1, n + 1)[:, None] / n
        out.extend(a + t * (b - a))
    return np.array(out)


def check_dem(name, path, agl=(20.0, 35.0), clearance=15.0):
    meta = upload(name, path)
    ground = Ground(path)
    to_wgs = pyproj.Transformer.from_crs(ground.crs, "EPSG:4326", always_xy=True)
    asked, res = plan(name, meta, ground, to_wgs, agl, clearance)
    wgs, local, frame = np.array(res["waypoints_wgs84"]), np.array(res["waypoints"]), res["frame"]
    planar = planar_crs(frame, ground.crs)
    wgs_to_planar = pyproj.Transformer.from_crs("EPSG:4326", planar, always_xy=True)
    planar_to_crs = pyproj.Transformer.from_crs(planar, ground.crs, always_xy=True)
    ox, oy = frame["origin"][0], frame["origin"][1]
    px, py = wgs_to_planar.transform(wgs[:, 0], wgs[:, 1])
    pl = np.column_stack([px, py, wgs[:, 2]])
    d = np.max(np.hypot(pl[:, 0] - ox - local[:, 0], pl[:, 1] - oy - local[:, 1]))
    check(f"{name}: waypoints_wgs84 are the waypoints (PROJ, 1 mm)", d <= 1e-3, f"{d} m")
    check(f"{name}: heights of waypoints_wgs84 are the local z", np.allclose(wgs[:, 2], local[:, 2], atol=1e-9))
    check(f"{name}: start and goal where asked (1 mm)",
          max(np.hypot(*(np.array(wgs_to_planar.transform(*asked[k])) - pl[i, :2])) for k, i in ((0, 0), (1, -1)))
          <= 1e-3)
    cell = 1 / max(abs(ground.inv.a), abs(ground.inv.e))  # the smaller pixel side, CRS units
    metres = cell if not ground.crs.is_geographic else cell * 111_000 * np.cos(np.radians(wgs[0, 1]))
    dense = densify(pl, metres / 4)
    cx, cy = planar_to_crs.transform(dense[:, 0], dense[:, 1])
    h = ground.at(cx, cy)
    ends = ground.at(*planar_to_crs.transform(pl[[0, -1], 0], pl[[0, -1], 1]))
    check(f"{name}: start and goal are agl_m above the ground ({TOL_M} m)",
          np.all(np.abs(pl[[0, -1], 2] - ends - np.array(agl)) <= TOL_M), f"{pl[[0, -1], 2] - ends} vs {agl}")
    straight = densify(pl[[0, -1]], metres / 4)
    crossing = np.isnan(ground.at(*planar_to_crs.transform(straight[:, 0], straight[:, 1]))).sum()
    check(f"{name}: the straight line crosses nodata (so avoiding it is tested)", crossing > 0)
    over_nodata = int(np.isnan(h).sum())
    check(f"{name}: no dense point over a cell touching nodata ({len(h)} points)", over_nodata == 0,
          f"{over_nodata} points")
    ours = probe_local(path, dense[:, :2] - [ox, oy])
    both = ~np.isnan(h) & ~np.isnan(ours)
    dz = np.max(np.abs(ours[both] - h[both]), initial=0.0)
    check(f"{name}: the service's ground model agrees with this one to {TOL_M} m (max {dz:.2e} m)",
          dz <= TOL_M and np.array_equal(np.isnan(h), np.isnan(ours)))
    agl_dense = dense[:, 2] - h
    low = np.nanmin(agl_dense)
    check(f"{name}: the plan is feasible", res.get("feasible") is True, res.get("feasible"))
    if res.get("feasible"):
        check(f"{name}: clearance {clearance} m holds at every dense point (min {low:.3f} m)",
              low >= clearance - TOL_M)
        check(f"{name}: reported min_clearance_m {res['min_clearance_m']:.3f} ≥ dense minimum − {TOL_M}",
              res["min_clearance_m"] >= low - TOL_M)
    print(f"{name}: {len(local)} waypoints, {len(dense)} dense points, length {res.get('length_m', 0):.1f} m, "
          f"min clearance {low:.3f} m (reported {res.get('min_clearance_m')}), "
          f"nodata cells {meta['nodata_cells']}")


def main():
    os.makedirs(OUT, exist_ok=True)
    print(f"rasterio {rasterio.__version__}, GDAL {rasterio.__gdal_version__}, PROJ {pyproj.proj_version_str}")
    utm, wgs = os.path.join(OUT, "utm-float32.tif"), os.path.join(OUT, "wgs84-int16.tif")
    write_utm(utm)
    write_wgs84(wgs)
    check_dem("utm-float32", utm)
    check_dem("wgs84-int16", wgs, agl=(25.0, 20.0), clearance=20.0)
    finish()


if __name__ == "__main__":
    main()
