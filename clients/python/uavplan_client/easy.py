"""Hand-written helpers over the generated client: submit and wait, follow the event stream, upload a
DEM, download an export, check a webhook's signature.

This is the one file of the package that clients/python/regenerate.sh does not write. Everything else
in uavplan_client is generated from openapi/openapi.json; these functions return its models
(`JobView`, `TerrainMetadata`) and raise `ApiError` (with the server's problem+json as a `Problem`)
for any answer that is not the expected one.
"""

from __future__ import annotations

import hashlib
import hmac
import json
import os
import time
from collections.abc import Iterable, Iterator, Mapping
from dataclasses import dataclass
from typing import Any
from urllib.parse import quote

import httpx

from .client import AuthenticatedClient, Client
from .models.job_view import JobView
from .models.plan_request import PlanRequest
from .models.problem import Problem
from .models.terrain_metadata import TerrainMetadata

__all__ = [
    "EXPORTS",
    "SIGNATURE_HEADER",
    "TERMINAL_EVENTS",
    "ApiError",
    "SseEvent",
    "WebhookError",
    "download_export",
    "stream_events",
    "submit_and_wait",
    "upload_terrain",
    "verify_webhook",
]

AnyClient = Client | AuthenticatedClient

#: The export files of a job, `GET /v1/plans/{id}/<name>` (docs/api.md, "Exports").
EXPORTS = frozenset({"mission.plan", "mission.waypoints", "mission.kmz", "sorties.zip", "path.geojson", "path.kml", "plot.svg"})
#: The events after which a job's stream has nothing more to send.
TERMINAL_EVENTS = frozenset({"result", "error"})
#: The header that carries a webhook's signature.
SIGNATURE_HEADER = "X-Uavplan-Signature"
#: The longest `?wait` a submit asks for; longer waits are made of polls (the server's own cap,
#: `max_wait_s`, is 60 s by default).
_WAIT_CAP_S = 20.0


class ApiError(Exception):
    """An answer with a status the helper did not expect; `problem` is its problem+json, if any."""

    def __init__(self, status_code: int, problem: Problem | None, content: bytes) -> None:
        self.status_code = status_code
        self.problem = problem
        self.content = content
        if problem is not None:
            message = f"{status_code} {problem.code}: {problem.detail}"
        else:
            message = f"{status_code}: {content[:200].decode(errors='replace')}"
        super().__init__(message)

    @classmethod
    def from_response(cls, response: httpx.Response) -> ApiError:
        problem = None
        if response.headers.get("content-type", "").startswith("application/problem+json"):
            try:
                problem = Problem.from_dict(response.json())
            except (ValueError, KeyError, TypeError):
                problem = None
        return cls(response.status_code, problem, response.content)


def _expect(response: httpx.Response, *statuses: int) -> httpx.Response:
    if response.status_code not in statuses:
        raise ApiError.from_response(response)
    return response


def submit_and_wait(
    client: AnyClient,
    request: Mapping[str, Any] | PlanRequest,
    timeout_s: float = 120.0,
    *,
    poll_s: float = 0.5,
    idempotency_key: str | None = None,
) -> JobView:
    """Submits a plan request (`POST /v1/plans`) and returns the job once it is terminal.

    `request` is a request as JSON (a scenario file loaded with `json.load`, sent as it is) or a
    generated `PlanRequest`. The submit asks the server to wait (`?wait=`, up to 20 s of `timeout_s`);
    a job still running then is polled (`GET /v1/plans/{id}`) every `poll_s` until it is done. The
    returned job can be `succeeded`, `failed` or `cancelled`: check `job.status`. Raises `ApiError`
    when the request is refused (a 422 `Problem` says where) and `TimeoutError` when the job is not
    done within `timeout_s`.
    """
    body = request.to_dict() if isinstance(request, PlanRequest) else dict(request)
    deadline = time.monotonic() + timeout_s
    wait = max(0.0, min(timeout_s, _WAIT_CAP_S))
    headers = {"Idempotency-Key": idempotency_key} if idempotency_key is not None else {}
    http = client.get_httpx_client()
    r = _expect(
        http.post("/v1/plans", json=body, params={"wait": wait}, headers=headers, timeout=wait + 30.0), 200, 202
    )
    job = JobView.from_dict(r.json())
    while not job.done:
        left = deadline - time.monotonic()
        if left <= 0:
            raise TimeoutError(f"job {job.id} is still {job.status.value} after {timeout_s} s")
        time.sleep(min(poll_s, left))
        job = JobView.from_dict(_expect(http.get(f"/v1/plans/{quote(job.id, safe='')}", timeout=30.0), 200).json())
    return job


@dataclass(frozen=True)
class SseEvent:
    """One Server-Sent Event: `event` is `status`, `progress`, `result` or `error`; `data` its JSON."""

    event: str
    data: str
    id: str | None = None
    retry: int | None = None

    def json(self) -> Any:
        """The event's data parsed as JSON (`result`/`error`: the job record, as `GET` gives it)."""
        return json.loads(self.data)


def _parse_sse(lines: Iterable[str]) -> Iterator[SseEvent]:
    """Events from the lines of a `text/event-stream` (the WHATWG parsing rules; comments skipped)."""
    event, event_id, retry = "", None, None
    data: list[str] = []
    for line in lines:
        if line == "":
            if data:
                yield SseEvent(event or "message", "\n".join(data), event_id, retry)
            event, data, event_id, retry = "", [], None, None
            continue
        if line.startswith(":"):
            continue
        name, _, value = line.partition(":")
        value = value.removeprefix(" ")
        if name == "event":
            event = value
        elif name == "data":
            data.append(value)
        elif name == "id" and "\0" not in value:
            event_id = value
        elif name == "retry" and value.isdigit():
            retry = int(value)


def stream_events(
    base_url: str,
    plan_id: str,
    last_event_id: str | int | None = None,
    api_key: str | None = None,
    *,
    reconnect_s: float = 0.5,
    max_reconnects: int = 10,
    read_timeout_s: float = 60.0,
) -> Iterator[SseEvent]:
    """Yields the events of a job's stream (`GET /v1/plans/{id}/events`) until its `result` or `error`.

    The stream sends `status`, `progress`, then `result` (succeeded or cancelled) or `error` (failed).
    When the connection drops (or the server drains, `status` `shutting_down` with `retry`), the
    generator reconnects with `Last-Event-ID` set to the last id it saw, and the server sends only the
    events after it: none is repeated, and the terminal event always comes. Give `last_event_id` to
    resume a stream read before; a job that ended at or before it yields nothing (the server's 204).
    Raises `ApiError` for a refused stream (404: no such job) and `ConnectionError` after
    `max_reconnects` reconnects in a row without an event.
    """
    headers = {"Accept": "text/event-stream"}
    if api_key is not None:
        headers["Authorization"] = f"Bearer {api_key}"
    last = None if last_event_id is None else str(last_event_id)
    timeout = httpx.Timeout(30.0, read=read_timeout_s)  # keep-alive comments come every 15 s
    url = f"/v1/plans/{quote(plan_id, safe='')}/events"
    failures = 0
    with httpx.Client(base_url=base_url, headers=headers, timeout=timeout) as http:
        while True:
            delay = reconnect_s
            try:
                with http.stream("GET", url, headers={} if last is None else {"Last-Event-ID": last}) as r:
                    if r.status_code == 204:
                        return
                    if r.status_code != 200:
                        r.read()
                        raise ApiError.from_response(r)
                    for ev in _parse_sse(r.iter_lines()):
                        failures = 0
                        if ev.id is not None:
                            last = ev.id
                        if ev.retry is not None:
                            delay = ev.retry / 1000
                        yield ev
                        if ev.event in TERMINAL_EVENTS:
                            return
            except httpx.TransportError as e:  # dropped, refused, timed out
                error: Exception | None = e
            else:
                error = None  # the stream ended before its terminal event
            failures += 1
            if failures > max_reconnects:
                raise ConnectionError(f"the event stream of {plan_id} failed {failures} times in a row") from error
            time.sleep(delay)


def upload_terrain(
    client: AnyClient,
    data: bytes | str | os.PathLike[str],
    content_type: str = "application/octet-stream",
    *,
    crs: str | None = None,
    timeout_s: float = 120.0,
) -> TerrainMetadata:
    """Uploads a DEM (`POST /v1/terrains`): a GeoTIFF or an Esri ASCII grid, as bytes or a file path.

    The server reads the format from the bytes, so `content_type` is informational (`image/tiff`,
    `text/plain`, …). An ASCII grid carries no CRS: give it as `crs="EPSG:32632"` (else it is a local
    metric grid). Returns the stored terrain's metadata; its `id` goes into a request's
    `terrain: {"id": …}`. The same file again gives the same record.
    """
    if isinstance(data, str | os.PathLike):
        with open(data, "rb") as f:
            data = f.read()
    params = {"crs": crs} if crs is not None else {}
    r = client.get_httpx_client().post(
        "/v1/terrains", content=data, params=params, headers={"Content-Type": content_type}, timeout=timeout_s
    )
    return TerrainMetadata.from_dict(_expect(r, 200, 201).json())


def download_export(
    client: AnyClient,
    plan_id: str,
    name: str,
    params: Mapping[str, str | int | float | bool] | None = None,
    *,
    timeout_s: float = 120.0,
) -> bytes:
    """Downloads an export of a finished job: `GET /v1/plans/{id}/<name>` with `params` as the query.

    `name` is one of `EXPORTS` (`mission.plan`, `mission.waypoints`, `sorties.zip`, `path.geojson`,
    `path.kml`, `plot.svg`); `params` are its options, e.g. `{"max_waypoints": 30}`,
    `{"sortie": 2, "end": "rtl"}`, `{"view": "profile"}`. Raises `ApiError` otherwise (409: no
    result, no geo-reference, an unverified plan or several sorties; 422: the simplified path
    failed verification).
    """
    if name not in EXPORTS:
        raise ValueError(f"unknown export {name!r}: one of {', '.join(sorted(EXPORTS))}")
    r = client.get_httpx_client().get(
        f"/v1/plans/{quote(plan_id, safe='')}/{name}", params=dict(params or {}), timeout=timeout_s
    )
    return _expect(r, 200).content


class WebhookError(ValueError):
    """A webhook that must not be trusted: no or a malformed signature, a stale one, or no match."""


def verify_webhook(
    secret: str | bytes,
    body: bytes,
    signature_header: str,
    tolerance_s: float = 300,
    now: float | None = None,
) -> int:
    """Checks a webhook's `X-Uavplan-Signature: t=<unix>,v1=<hex>` against its raw body.

    A `v1` is the hex HMAC-SHA256, keyed with `secret`, of `<t>.` followed by the body exactly as it
    was received (before any JSON parsing). The header may carry several `v1=` (the service signs with
    the old and the new secret while a secret is rotated): one match is enough. Compared in constant
    time. `t` must be within `tolerance_s` of `now` (default: the clock), which keeps an old delivery
    from being replayed. Returns `t`; raises `WebhookError` otherwise.
    """
    key = secret.encode() if isinstance(secret, str) else secret
    timestamps, signatures = [], []
    for item in signature_header.split(","):
        name, sep, value = item.strip().partition("=")
        if not sep:
            raise WebhookError(f"malformed {SIGNATURE_HEADER} item {item.strip()!r}")
        if name == "t":
            timestamps.append(value)
        elif name == "v1":
            signatures.append(value.lower())
    if len(timestamps) != 1 or not timestamps[0].isascii() or not timestamps[0].isdigit():
        raise WebhookError(f"{SIGNATURE_HEADER} needs exactly one t=<unix seconds>")
    if not signatures:
        raise WebhookError(f"{SIGNATURE_HEADER} has no v1 signature")
    t = int(timestamps[0])
    clock = time.time() if now is None else now
    if abs(clock - t) > tolerance_s:
        raise WebhookError(f"the signature's timestamp {t} is more than {tolerance_s} s from now ({clock:.0f})")
    expected = hmac.new(key, timestamps[0].encode() + b"." + body, hashlib.sha256).hexdigest()
    if not any(s.isascii() and hmac.compare_digest(expected, s) for s in signatures):
        raise WebhookError("no v1 signature matches the body and the secret")
    return t
