"""Independent Python versions of the units' rules, for the tests."""

from __future__ import annotations

import sys
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[2]
PROFILES = ROOT / "fmus" / "road-profile" / "resources"
CYCLES = ROOT / "fmus" / "drive-cycle" / "resources"


def table(path: Path) -> tuple[np.ndarray, np.ndarray]:
    data = np.loadtxt(path, delimiter=",", comments="#", skiprows=1)
    return data[:, 0].copy(), data[:, 1].copy()


def external_height(xs: np.ndarray, hs: np.ndarray, x) -> np.ndarray:
    """VehicleRide's External rule (src/ride/road/external.rs), operation for operation: linear in distance,
    h0 + (h1 - h0) * ((x - x0) / (x1 - x0)), the end heights held outside the table."""
    x = np.asarray(x, dtype=float)
    k = np.clip(np.searchsorted(xs, x, side="right"), 1, len(xs) - 1)
    x0, x1, h0, h1 = xs[k - 1], xs[k], hs[k - 1], hs[k]
    h = h0 + (h1 - h0) * ((x - x0) / (x1 - x0))
    return np.where(x <= xs[0], hs[0], np.where(x >= xs[-1], hs[-1], h))


def cycle_integral(ts: np.ndarray, vs: np.ndarray, t: float) -> float:
    """∫ v dt from ts[0] to t of the piecewise-linear table, by numpy's trapezoid on the rows up to t."""
    v_t = float(np.interp(t, ts, vs))
    keep = ts < t
    return float(np.trapezoid(np.append(vs[keep], v_t), np.append(ts[keep], t)))


def belgian_block():
    """The shipped Belgian block read by numpy (study/crg_surface.py, independent of crates/crg)."""
    if str(ROOT) not in sys.path:
        sys.path.insert(0, str(ROOT))
    from study.crg_surface import read_crg

    return read_crg()


def on_the_block(surface, got, u, v) -> int:
    """Asserts that the heights `got` are z(u, v) of the repeated block (to 1e-9 m, the independent reader's other
    rounding) and returns how many samples were checked; within 1e-9 m of a join, where the rounding of u decides
    the side, either end's height passes."""
    x = np.mod(u - surface.u[0], surface.length)
    join = np.minimum(x, surface.length - x) < 1e-9
    diff = np.abs(got[~join] - surface.height(u[~join], v))
    assert diff.size == 0 or np.max(diff) < 1e-9, (np.max(diff), u[~join][np.argmax(diff)])
    ends = np.array([surface.height(surface.u[0], v), surface.height(surface.u[-1], v)])
    assert np.all(np.min(np.abs(got[join, None] - ends), axis=1) < 1e-9)
    return int((~join).sum())
