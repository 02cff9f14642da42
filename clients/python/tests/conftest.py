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


@pytest.fixture(scope="session")
def keys() -> tuple[str, str]:
    """The server that requires an API key, and the key."""
    url, key = os.environ.get("UAVPLAN_KEYS_BASE"), os.environ.get("UAVPLAN_TEST_KEY")
    if not url or not key:
        pytest.fail("UAVPLAN_KEYS_BASE / UAVPLAN_TEST_KEY are not set: run bash tests/clients/python_package.sh")
    return url, key


@pytest.fixture
def client(base):
    with Client(base_url=base, timeout=30, raise_on_unexpected_status=True) as c:
        yield c


def load(path: str) -> dict:
    """A request file of the repository, as JSON."""
    return json.loads((ROOT / path).read_text())
