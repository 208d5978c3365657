"""Shared pytest set-up: tests marked ``long`` (the opt-in campaigns, e.g.
the 10^5-call fuzz run) are skipped unless ``PRESCRIBED_LONG=1``; run them
with ``PRESCRIBED_LONG=1 pytest -m long`` (``make long-tests``)."""

import os

import pytest


def pytest_collection_modifyitems(config, items):
    if os.environ.get("PRESCRIBED_LONG") == "1":
        return
    skip = pytest.mark.skip(reason="long run: set PRESCRIBED_LONG=1 to run it")
    for item in items:
        if "long" in item.keywords:
            item.add_marker(skip)
