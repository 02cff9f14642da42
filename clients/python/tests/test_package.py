"""The package under test is the one pip installed, with its helpers and generated API."""

import importlib.metadata
import pathlib

import uavplan_client
from conftest import ROOT


def test_the_installed_package_is_imported_not_the_source_tree():
    where = pathlib.Path(uavplan_client.__file__).resolve()
    assert ROOT / "clients" not in where.parents, where
    assert "site-packages" in where.parts, where
    assert importlib.metadata.version("uavplan-client") == "0.1.0"
    assert (where.parent / "py.typed").is_file()


def test_the_helpers_and_the_generated_api_are_exported():
    for name in ("submit_and_wait", "stream_events", "upload_terrain", "download_export", "verify_webhook"):
        assert name in uavplan_client.__all__ and callable(getattr(uavplan_client, name))
    from uavplan_client.api.plans import cancel, events, get, submit  # noqa: F401
    from uavplan_client.models import JobView, PlanRequest, Problem  # noqa: F401
