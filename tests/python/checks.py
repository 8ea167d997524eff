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
