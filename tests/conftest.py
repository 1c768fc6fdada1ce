"""Shared test configuration.

Quick mode must be quick: every notebook executed by nbmake in quick mode has to finish within
NOTEBOOK_LIMIT_S seconds, otherwise its test is reported as failed (issue: each notebook < 2 min).
"""

from __future__ import annotations

import os

import pytest
from hypothesis import HealthCheck, settings

os.environ.setdefault("MPLBACKEND", "Agg")

settings.register_profile("ci", deadline=None, max_examples=60,
                          suppress_health_check=[HealthCheck.too_slow])
settings.load_profile("ci")

NOTEBOOK_LIMIT_S = 120.0


@pytest.hookimpl(hookwrapper=True)
def pytest_runtest_makereport(item, call):
    outcome = yield
    report = outcome.get_result()
    if (call.when == "call" and item.nodeid.endswith(".ipynb") and report.passed
            and call.duration > NOTEBOOK_LIMIT_S and os.environ.get("THESIS_QUICK") == "1"):
        report.outcome = "failed"
        report.longrepr = (f"{item.nodeid} took {call.duration:.0f} s in quick mode; the limit is "
                           f"{NOTEBOOK_LIMIT_S:.0f} s (make quick mode smaller)")
