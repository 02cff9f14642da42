"""The helpers against the real server: submit_and_wait, stream_events (with resumes after a given
Last-Event-ID and after connections cut by a proxy), upload_terrain and download_export."""

import json
import re
import socket
import threading
import time

import pytest

from conftest import ROOT, load
from uavplan_client import ApiError, download_export, easy, stream_events, submit_and_wait, upload_terrain
from uavplan_client.api.plans import get
from uavplan_client.models import JobView, TerrainMetadata


def a_job_of_a_few_seconds() -> dict:
    """paper-s4-long: 300 x 3000, about 2 s on 2 cores, so that its stream has many progress events."""
    return load("examples/scenarios/paper-s4-long.json")


def submitted(client, request) -> str:
    r = client.get_httpx_client().post("/v1/plans", json=request)
    assert r.status_code == 202, r.text
    return r.json()["id"]


# --- submit_and_wait ---------------------------------------------------------------------------


def test_farm_grid_is_planned_feasible_and_matches_its_record(client):
    job = submit_and_wait(client, load("examples/scenarios/farm-grid.json"), timeout_s=120)
    assert isinstance(job, JobView)
    assert job.status.value == "succeeded", job.error
    assert job.done and job.result.verification.feasible
    again = get.sync(client=client, id=job.id)
    assert again.to_dict() == job.to_dict()


def test_a_job_longer_than_the_wait_is_polled_to_its_end(client, monkeypatch):
    monkeypatch.setattr(easy, "_WAIT_CAP_S", 0.2)
    job = submit_and_wait(client, a_job_of_a_few_seconds(), timeout_s=120, poll_s=0.2)
    assert job.status.value == "succeeded", job.error
    assert job.run_ms > 1000  # ran well past the 0.2 s wait: the polls saw it end


def test_a_job_not_done_in_time_is_a_timeout_error(client):
    with pytest.raises(TimeoutError, match="still"):
        submit_and_wait(client, a_job_of_a_few_seconds(), timeout_s=0.3)


def test_a_refused_request_raises_its_problem(client):
    request = load("examples/scenarios/farm-grid.json")
    request["mission"]["start"][2] = 0.0
    with pytest.raises(ApiError) as e:
        submit_and_wait(client, request)
    assert e.value.status_code == 422
    assert e.value.problem.code == "invalid_request"
    assert [x.pointer for x in e.value.problem.errors] == ["#/mission/start/2"]


def test_an_idempotency_key_gives_the_same_job(client):
    request = load("examples/scenarios/paper-s1.json")
    key = f"pyclient-{time.time_ns()}"
    a = submit_and_wait(client, request, idempotency_key=key)
    b = submit_and_wait(client, request, idempotency_key=key)
    assert a.id == b.id


# --- stream_events -----------------------------------------------------------------------------


def ids(events) -> list[int]:
    return [int(e.id) for e in events]


def test_a_finished_jobs_stream_resumes_after_any_of_its_ids(base, client):
    job = submit_and_wait(client, load("examples/scenarios/paper-s1.json"))
    full = list(stream_events(base, job.id))
    assert [e.event for e in full] == ["progress", "status", "result"]
    assert full[-1].json() == get.sync(client=client, id=job.id).to_dict()
    assert full[0].json()["stage"] == "chosen"
    for i, e in enumerate(full):  # as an int or as the string the stream gave
        assert list(stream_events(base, job.id, last_event_id=e.id)) == full[i + 1 :]
        assert list(stream_events(base, job.id, last_event_id=int(e.id))) == full[i + 1 :]
    assert list(stream_events(base, job.id, last_event_id=0)) == full


def test_a_live_stream_is_in_id_order_and_ends_with_one_result(base, client):
    plan_id = submitted(client, a_job_of_a_few_seconds())
    events = list(stream_events(base, plan_id))
    assert ids(events) == sorted(set(ids(events))), ids(events)
    kinds = [e.event for e in events]
    assert kinds.count("result") == 1 and kinds[-1] == "result"
    assert kinds.count("progress") >= 3, kinds
    assert [e.json()["status"] for e in events if e.event == "status"][-1] == "succeeded"
    last_progress = [e.json() for e in events if e.event == "progress"][-1]
    assert last_progress["stage"] == "chosen"
    assert last_progress["best_cost"] == events[-1].json()["result"]["cost"]["total"]


class CuttingProxy:
    """A TCP proxy to the server that cuts its first connection right after `events` SSE events
    (mid-stream: the chunk's trailing CRLF never comes) and passes later connections through.
    `requests` keeps every request head, to see what the reconnects sent."""

    def __init__(self, base: str, events: int):
        host, port = re.match(r"http://([^:/]+):(\d+)", base).groups()
        self.upstream = (host, int(port))
        self.events = events
        self.requests: list[str] = []
        self.cut = 0
        self.sock = socket.create_server(("127.0.0.1", 0))
        self.base = f"http://127.0.0.1:{self.sock.getsockname()[1]}"
        threading.Thread(target=self._accept, daemon=True).start()

    def _accept(self):
        n = 0
        while True:
            try:
                c, _ = self.sock.accept()
            except OSError:
                return
            threading.Thread(target=self._pipe, args=(c, n == 0), daemon=True).start()
            n += 1

    def _pipe(self, c: socket.socket, cut: bool):
        with c, socket.create_connection(self.upstream) as u:
            head = b""
            while b"\r\n\r\n" not in head:
                chunk = c.recv(65536)
                if not chunk:
                    return
                head += chunk
            self.requests.append(head.decode("latin-1"))
            u.sendall(head)
            held = b""
            while chunk := u.recv(65536):
                if not cut:
                    c.sendall(chunk)
                    continue
                held += chunk
                start = held.find(b"\r\n\r\n")
                ends = [m.end() for m in re.finditer(b"\n\n", held[start + 4 :])] if start >= 0 else []
                if len(ends) >= self.events:
                    c.sendall(held[: start + 4 + ends[self.events - 1]])
                    self.cut += 1
                    return
            c.sendall(held)

    def close(self):
        self.sock.close()


def last_event_ids(proxy: CuttingProxy) -> list[str | None]:
    found = [re.search(r"(?im)^last-event-id:\s*(\S+)", r) for r in proxy.requests]
    return [m.group(1) if m else None for m in found]


def test_a_stream_cut_after_its_first_event_resumes_with_nothing_lost_or_repeated(base, client):
    job = submit_and_wait(client, load("examples/scenarios/paper-s1.json"))
    direct = list(stream_events(base, job.id))
    proxy = CuttingProxy(base, events=1)
    try:
        resumed = list(stream_events(proxy.base, job.id, reconnect_s=0.05))
    finally:
        proxy.close()
    assert proxy.cut == 1
    assert last_event_ids(proxy) == [None, direct[0].id]
    assert resumed == direct


def test_a_live_stream_cut_mid_run_resumes_and_ends_as_an_uncut_one(base, client):
    plan_id = submitted(client, a_job_of_a_few_seconds())
    uncut: list = []
    reader = threading.Thread(target=lambda: uncut.extend(stream_events(base, plan_id)))
    reader.start()
    proxy = CuttingProxy(base, events=3)
    try:
        resumed = list(stream_events(proxy.base, plan_id, reconnect_s=0.05))
    finally:
        proxy.close()
        reader.join(120)
    assert proxy.cut == 1
    before = resumed[:3]
    assert last_event_ids(proxy)[:2] == [None, before[-1].id]
    assert ids(resumed) == sorted(set(ids(resumed))), ids(resumed)  # nothing repeated
    assert [e.event for e in resumed].count("result") == 1 and resumed[-1].event == "result"
    # nothing lost: the last progress, the last status and the result are the uncut stream's
    for kind in ("progress", "status", "result"):
        mine = [e for e in resumed if e.event == kind][-1]
        theirs = [e for e in uncut if e.event == kind][-1]
        assert (mine.id, mine.json()) == (theirs.id, theirs.json()), kind
    assert resumed[-1].json() == get.sync(client=client, id=plan_id).to_dict()


def test_the_stream_of_an_unknown_job_raises_a_404_problem(base):
    with pytest.raises(ApiError) as e:
        list(stream_events(base, "no-such-job"))
    assert e.value.status_code in (400, 404)
    assert e.value.problem is not None


# --- upload_terrain ----------------------------------------------------------------------------

HILL = ROOT / "examples/terrain/hill-utm32n.asc"


def test_the_tours_dem_uploads_from_a_path_and_from_bytes_to_the_id_hill_mission_names(client):
    by_path = upload_terrain(client, HILL, "text/plain", crs="EPSG:32632")
    by_bytes = upload_terrain(client, HILL.read_bytes(), crs="EPSG:32632")
    assert isinstance(by_path, TerrainMetadata)
    assert (by_path.rows, by_path.cols, by_path.crs) == (60, 60, "EPSG:32632")
    assert by_bytes.to_dict() == by_path.to_dict()
    assert by_path.id == load("examples/terrain/hill-mission.json")["terrain"]["id"]
    job = submit_and_wait(client, load("examples/terrain/hill-mission.json"))
    assert job.status.value == "succeeded", job.error
    assert job.result.verification.feasible


def test_a_small_grid_without_crs_is_a_local_grid_and_a_bad_file_is_a_422(client):
    grid = b"ncols 4\nnrows 3\nxllcorner 0\nyllcorner 0\ncellsize 10\n" + b"1 2 3 4\n" * 3
    t = upload_terrain(client, grid)
    assert (t.rows, t.cols, t.height_range_m) == (3, 4, [1.0, 4.0])
    with pytest.raises(ApiError) as e:
        upload_terrain(client, b"not a DEM")
    assert e.value.status_code == 422


# --- download_export ---------------------------------------------------------------------------


def test_geojson_and_mission_exports_download_with_their_options(client):
    job = submit_and_wait(client, load("examples/scenarios/farm-grid.json"))
    feature = json.loads(download_export(client, job.id, "path.geojson", {"tolerance_m": 0}))
    assert feature["type"] == "Feature" and feature["geometry"]["type"] == "LineString"
    assert len(feature["geometry"]["coordinates"]) == len(job.result.waypoints)
    assert feature["properties"]["plan_id"] == job.id
    lean = json.loads(download_export(client, job.id, "path.geojson", {"max_waypoints": 10}))
    assert 2 <= len(lean["geometry"]["coordinates"]) <= 10
    plan = json.loads(download_export(client, job.id, "mission.plan", {"firmware": "ardupilot", "end": "rtl"}))
    assert plan["fileType"] == "Plan"
    assert download_export(client, job.id, "path.kml").startswith(b"<?xml")
    assert download_export(client, job.id, "mission.waypoints").startswith(b"QGC WPL 110")


def test_export_refusals_raise_their_problems(client):
    job = submit_and_wait(client, load("examples/scenarios/paper-s1.json"))  # no geo-reference
    with pytest.raises(ApiError) as e:
        download_export(client, job.id, "mission.plan")
    assert (e.value.status_code, e.value.problem.code) == (409, "conflict")
    with pytest.raises(ApiError) as e:
        download_export(client, job.id, "plot.svg", {"view": "sideways"})
    assert (e.value.status_code, e.value.problem.code) == (400, "bad_parameter")
    with pytest.raises(ValueError, match="unknown export"):
        download_export(client, job.id, "../../v1/limits")
