"""The helpers against a server that requires an API key: with the generated AuthenticatedClient
(stream_events with api_key) they work, without a key each raises the 401 problem."""

import json

import pytest

from conftest import ROOT, load
from uavplan_client import (
    ApiError,
    AuthenticatedClient,
    Client,
    download_export,
    stream_events,
    submit_and_wait,
    upload_terrain,
)


def test_every_helper_works_with_a_key(keys):
    base, key = keys
    with AuthenticatedClient(base_url=base, token=key, timeout=30) as c:
        mission = load("examples/terrain/hill-mission.json")
        terrain = upload_terrain(c, ROOT / "examples/terrain/hill-utm32n.asc", crs="EPSG:32632")
        assert terrain.id == mission["terrain"]["id"]
        job = submit_and_wait(c, mission)  # the tenant's own stored terrain
        assert job.status.value == "succeeded", job.error
        events = list(stream_events(base, job.id, api_key=key))
        assert [e.event for e in events] == ["progress", "status", "result"]
        feature = json.loads(download_export(c, job.id, "path.geojson"))
        assert feature["properties"]["plan_id"] == job.id


def test_without_a_key_every_helper_raises_the_401_problem(keys):
    base, _ = keys
    with Client(base_url=base, timeout=30) as c:
        calls = [
            lambda: upload_terrain(c, b"ncols 2\nnrows 2\nxllcorner 0\nyllcorner 0\ncellsize 1\n1 2\n3 4\n"),
            lambda: submit_and_wait(c, load("examples/scenarios/paper-s1.json")),
            lambda: list(stream_events(base, "any")),
            lambda: list(stream_events(base, "any", api_key="not-the-key")),
            lambda: download_export(c, "any", "path.geojson"),
        ]
        for call in calls:
            with pytest.raises(ApiError) as e:
                call()
            assert (e.value.status_code, e.value.problem.code) == (401, "unauthorized")
