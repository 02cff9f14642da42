"""The Python client generated from openapi/openapi.json, used against the real server.

Run by tests/clients/generated_client.sh, which generates the client into $UAVPLAN_CLIENT_DIR and
starts the server at $UAVPLAN_BASE.
"""

import json
import os
import pathlib
import re
import sys
import time
import unittest

import geojson

ROOT = pathlib.Path(__file__).resolve().parents[2]
CLIENT_DIR = pathlib.Path(os.environ["UAVPLAN_CLIENT_DIR"])
sys.path.insert(0, str(CLIENT_DIR))

from uavplan_client import AuthenticatedClient, Client  # noqa: E402
from uavplan_client.api.exports import geojson as geojson_export  # noqa: E402
from uavplan_client.api.exports import kml as kml_export  # noqa: E402
from uavplan_client.api.terrains import get_terrain, upload_terrain  # noqa: E402
from uavplan_client.api.plans import get, list_plans, submit  # noqa: E402
from uavplan_client.models import JobPage, JobView, PlanRequest, Problem, TerrainMetadata  # noqa: E402
from uavplan_client.types import File  # noqa: E402


def client():
    """A client that raises on any status the spec does not document."""
    return Client(base_url=os.environ["UAVPLAN_BASE"], raise_on_unexpected_status=True, timeout=120)


def farm_grid():
    return json.loads((ROOT / "examples/scenarios/farm-grid.json").read_text())


def snake(name):
    return re.sub(r"(?<!^)(?=[A-Z])", "_", name).lower()


class GeneratedClient(unittest.TestCase):
    def test_every_operation_in_the_spec_has_a_generated_function(self):
        spec = json.loads((ROOT / "openapi/openapi.json").read_text())
        missing = []
        count = 0
        for path, item in spec["paths"].items():
            for method, op in item.items():
                count += 1
                module = CLIENT_DIR / "uavplan_client/api" / op["tags"][0] / f"{snake(op['operationId'])}.py"
                if not module.is_file() or "def sync_detailed(" not in module.read_text():
                    missing.append(f"{method.upper()} {path} ({op['operationId']})")
        self.assertGreaterEqual(count, 17)
        self.assertEqual(missing, [], "operations the generator dropped")

    def test_farm_grid_is_submitted_with_wait_read_back_and_exported_as_geojson(self):
        with client() as c:
            self.plan_and_export(c)

    def plan_and_export(self, c):
        r = submit.sync_detailed(client=c, body=PlanRequest.from_dict(farm_grid()), wait=60.0)
        self.assertIn(r.status_code, (200, 202), r.content)
        self.assertIsInstance(r.parsed, JobView)
        self.assertEqual(r.headers["location"], f"/v1/plans/{r.parsed.id}")
        job = get.sync(client=c, id=r.parsed.id)
        deadline = time.monotonic() + 300
        while not job.done and time.monotonic() < deadline:
            time.sleep(1)
            job = get.sync(client=c, id=r.parsed.id)
        self.assertIsInstance(job, JobView)
        self.assertEqual(job.status.value, "succeeded", job.to_dict())
        self.assertTrue(job.result.verification.feasible)

        g = geojson_export.sync_detailed(client=c, id=job.id)
        self.assertEqual(g.status_code, 200)
        self.assertEqual(g.headers["content-type"], "application/geo+json")
        feature = geojson.loads(g.content.decode())
        self.assertTrue(feature.is_valid, feature.errors())
        self.assertEqual(feature["type"], "Feature")
        line = feature["geometry"]
        self.assertEqual(line["type"], "LineString")
        self.assertEqual(len(line["coordinates"]), len(job.result.waypoints))

        page = list_plans.sync(client=c, limit=100)
        self.assertIsInstance(page, JobPage)
        listed = [i for i in page.items if i.id == job.id]
        self.assertEqual(len(listed), 1, page.to_dict())
        summary = listed[0].result  # a JSON object: the result without its arrays
        self.assertEqual(summary["length_m"], job.result.length_m)
        self.assertNotIn("waypoints", summary)

        k = kml_export.sync_detailed(client=c, id=job.id)
        self.assertEqual(k.status_code, 200)
        self.assertTrue(k.content.startswith(b"<?xml"), k.content[:40])
        for lon, lat, alt in line["coordinates"]:
            self.assertAlmostEqual(lon, 8.5, delta=0.01)
            self.assertAlmostEqual(lat, 47.0, delta=0.01)
            self.assertGreater(alt, 450.0)
        self.assertEqual(feature["properties"]["plan_id"], job.id)

    def test_operations_take_a_plain_client_uploads_take_bytes_and_terrains_come_back_typed(self):
        import inspect

        for fn in (get.sync, list_plans.sync, upload_terrain.sync, kml_export.sync_detailed):
            annotation = str(inspect.signature(fn).parameters["client"].annotation)
            self.assertIn("Client", annotation.replace("AuthenticatedClient", ""), annotation)
        grid = b"ncols 4\nnrows 3\nxllcorner 500000\nyllcorner 5400000\ncellsize 10\n" + b"1 2 3 4\n" * 3
        with client() as c:
            r = upload_terrain.sync_detailed(
                client=c, body=File(payload=grid, file_name="dem.asc"), crs="EPSG:32632"
            )
            self.assertIn(r.status_code, (200, 201), r.content)
            self.assertIsInstance(r.parsed, TerrainMetadata)
            self.assertEqual((r.parsed.rows, r.parsed.cols), (3, 4))
            again = get_terrain.sync(client=c, id=r.parsed.id)
            self.assertIsInstance(again, TerrainMetadata)
            self.assertEqual(again.height_range_m, [1.0, 4.0])

    def test_a_start_under_the_terrain_comes_back_as_a_problem_model_with_its_pointer(self):
        body = farm_grid()
        body["mission"]["start"][2] = 0.0
        with client() as c:
            r = submit.sync_detailed(client=c, body=PlanRequest.from_dict(body))
        self.assertEqual(r.status_code, 422)
        self.assertIsInstance(r.parsed, Problem)
        self.assertEqual(r.parsed.code, "invalid_request")
        self.assertEqual([e.pointer for e in r.parsed.errors], ["#/mission/start/2"])

    def test_an_out_of_range_wait_comes_back_as_a_400_problem(self):
        with client() as c:
            r = submit.sync_detailed(client=c, body=PlanRequest.from_dict(farm_grid()), wait=-1.0)
        self.assertEqual(r.status_code, 400)
        self.assertIsInstance(r.parsed, Problem)
        self.assertEqual(r.parsed.code, "bad_parameter")
        self.assertIn("wait", r.parsed.detail)


if __name__ == "__main__":
    unittest.main()
