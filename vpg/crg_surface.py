"""A CRG file's height grid for the page: decimated for the browser's 3-D scene, and where its data lie along the
road (the road list). The file is read by the project's one Python OpenCRG reader, study.crg_surface (all four data
representations, NaN filling, the reference line's z, slope and banking, the default reference-point offset); the
surface is drawn along u, without the reference line's heading."""

from __future__ import annotations

import functools
import os

import numpy as np

from study.crg_surface import read_crg

MAX_U_POINTS = 400  # cross sections sent to the page at most
MAX_V_POINTS = 64  # long sections sent at most


def u_range(path: str) -> tuple[float, float] | None:
    """First and last u of a CRG file's data, m (None: a file the reader cannot read); read once per version of
    the file."""
    st = os.stat(path)
    return _u_range(path, st.st_size, st.st_mtime_ns)


@functools.lru_cache(maxsize=64)
def _u_range(path: str, _size: int, _mtime_ns: int) -> tuple[float, float] | None:
    try:
        u = read_crg(path).u
    except (ValueError, OSError):
        return None
    return float(u[0]), float(u[-1])


def decimated(path: str) -> dict:
    """z(u, v) at most MAX_U_POINTS × MAX_V_POINTS grid points (every k-th cross and long section, the last kept),
    as JSON."""
    s = read_crg(path)
    u, v, z = s.u, s.v, s.z
    iu = np.unique(np.r_[np.arange(0, len(u), max(1, -(-len(u) // MAX_U_POINTS))), len(u) - 1])
    iv = np.unique(np.r_[np.arange(0, len(v), max(1, -(-len(v) // MAX_V_POINTS))), len(v) - 1])
    zz = z[np.ix_(iu, iv)]
    return {"u": u[iu].tolist(), "v": v[iv].tolist(),
            "z": [[None if not np.isfinite(x) else round(float(x), 5) for x in row] for row in zz]}
