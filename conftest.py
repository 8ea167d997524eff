"""Every pytest run in this repository: a skipped test is a failure that says why it skipped, so a renamed variable
or a missing tool cannot turn tests into silent skips. The one allowed skip is a test the FMU under test cannot run
because it is an external FMU given on purpose (VEHICLE_RIDE_FMU_EXTERNAL=1; tests/python/checks.py, `lacking`)."""

from __future__ import annotations

import os

import pytest

# Kept in step with tests/python/checks.py (not imported: this file also serves vpg/tests and systems/tests).
EXTERNAL_FMU_ENV = "VEHICLE_RIDE_FMU_EXTERNAL"
EXTERNAL_SKIP_PREFIX = "external FMU: "


def _skip_reason(report) -> str:
    longrepr = report.longrepr
    if isinstance(longrepr, tuple) and len(longrepr) == 3:
        return str(longrepr[2]).removeprefix("Skipped: ")
    return str(longrepr)


def _allowed(reason: str) -> bool:
    return os.environ.get(EXTERNAL_FMU_ENV) == "1" and reason.startswith(EXTERNAL_SKIP_PREFIX)


def _fail_unexpected_skip(report) -> None:
    if report.skipped and not hasattr(report, "wasxfail"):
        reason = _skip_reason(report)
        if not _allowed(reason):
            report.outcome = "failed"
            report.longrepr = f"unexpected skip: {reason}"


@pytest.hookimpl(wrapper=True)
def pytest_runtest_makereport(item, call):
    report = yield
    _fail_unexpected_skip(report)
    return report


@pytest.hookimpl(wrapper=True)
def pytest_make_collect_report(collector):
    report = yield
    _fail_unexpected_skip(report)
    return report
