"""Paths and small checks the FMU tests share. A module of its own, not conftest: several test folders each have a
conftest, and `from conftest import …` would take whichever was imported first when they run in one session."""

from __future__ import annotations

from pathlib import Path

import numpy as np

HERE = Path(__file__).resolve().parent
ROOT = HERE.parents[1]


def assert_finite(arr, names):
    for n in names:
        col = np.asarray(arr[n], dtype=float)
        assert np.all(np.isfinite(col)), f"{n} has non-finite values"


def rms(x):
    x = np.asarray(x, dtype=float)
    return float(np.sqrt(np.mean(x * x)))


# --- what the FMU under test must have ------------------------------------------------------------------------------

# Set to 1 (with VEHICLE_RIDE_FMU) to test an FMU not built from this tree, which may lack newer variables: only then
# may a test that needs one skip. For the in-tree FMU a missing variable is a failure that names it.
EXTERNAL_FMU_ENV = "VEHICLE_RIDE_FMU_EXTERNAL"
# Every allowed skip's reason starts with this; the repository's conftest.py fails every other skip.
EXTERNAL_SKIP_PREFIX = "external FMU: "

# Variables whole test files rely on (their guards below); test_fmu.py's interface contract lists them too.
CONTACT_VARIABLES = ("tire.unilateralContact", "suspension.stops", "tire.front.inContact", "tire.rear.inContact",
                     "tire.front.airborneTime", "tire.rear.airborneTime", "tire.liftOffCount",
                     "suspension.front.stopForce", "suspension.rear.stopForce", "suspension.stopContactCount")
DAMPER_CURVE_VARIABLES = tuple(f"suspension.{a}.{p}" for a in ("front", "rear")
                               for p in ("reboundRatio", "kneeVelocity", "highSpeedRatio", "damperForce"))


def external_fmu() -> bool:
    import os

    return os.environ.get(EXTERNAL_FMU_ENV) == "1"


def lacking(what: str):
    """Fail with `what` for the in-tree FMU; skip with it only for an external FMU given on purpose."""
    import pytest

    if external_fmu():
        pytest.skip(EXTERNAL_SKIP_PREFIX + what)
    pytest.fail(f"{what}: the FMU built from this tree must have it ({EXTERNAL_FMU_ENV}=1 marks an external FMU,"
                " which may lack it and then skips)", pytrace=False)


def require_variables(variables, *names):
    """Every name is a variable of the FMU under test, or `lacking` names the missing ones."""
    missing = [n for n in names if n not in variables]
    if missing:
        lacking(f"the FMU has no {', '.join(missing)}")


def require_capability(model_description, flag):
    """The FMU declares the Co-Simulation capability `flag`, or `lacking` names it."""
    if not getattr(model_description.coSimulation, flag):
        lacking(f"the FMU does not declare {flag}")
