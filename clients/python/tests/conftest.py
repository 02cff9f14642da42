"""Fixtures of the client package's tests, run by tests/clients/python_package.sh against the real
server at $UAVPLAN_BASE with the package installed from clients/python (not imported from the tree)."""

import json
import os
import pathlib

import pytest

from uavplan_client import Client

ROOT = pathlib.Path(__file__).resolve().parents[3]


@pytest.fixture(scope="session")
def base() -> str:
    url = os.environ.get("UAVPLAN_BASE")
    if not url:
        pytest.fail("UAVPLAN_BASE is not set: run bash tests/clients/python_package.sh")
    return url


@pytest.fixture
def client(base):
    with Client(base_url=base, timeout=30, raise_on_unexpected_status=True) as c:
        yield c


def load(path: str) -> dict:
    """A request file of the repository, as JSON."""
    return json.loads((ROOT / path).read_text())
