"""An OpenCRG KRBI surface read with numpy: the header's text, then big-endian float32 records of 80 bytes (20 values
each, filled across cross sections, the last padded with NaN). Independent of the FMU's reader (crates/crg), so that
the two can check each other; enough for the shipped Belgian block: a regular u and v grid, no reference-line slope,
banking or z channel, no modifiers."""

from __future__ import annotations

import re
from dataclasses import dataclass
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
BELGIAN_BLOCK = ROOT / "resources" / "opencrg" / "belgian_block.crg"


@dataclass
class Surface:
    u: np.ndarray  # cross-section positions, m
    v: np.ndarray  # long-section positions, m (right −, left +)
    z: np.ndarray  # heights, m, shape (len(u), len(v)), NaN filled, the default reference-point offset applied
    offset: float  # m added to the raw grid: z(u[0], v = 0) becomes 0

    @property
    def length(self) -> float:
        return float(self.u[-1] - self.u[0])

    def height(self, u, v, repeat=True):
        """Bilinear z at (u, v); beyond the data in u the block repeats end to end (repeat) or the call refuses."""
        u = np.asarray(u, float)
        du, dv = self.u[1] - self.u[0], self.v[1] - self.v[0]
        outside = (u < self.u[0]) | (u > self.u[-1])
        if repeat:  # the data's own ends stay as they are; beyond them, the block again
            u = np.where(outside, self.u[0] + np.mod(u - self.u[0], self.length), u)
        elif np.any(outside):
            raise ValueError("u outside the data")
        x = (u - self.u[0]) / du
        i = np.clip(np.floor(x).astype(int), 0, len(self.u) - 2)
        fu = x - i
        y = (v - self.v[0]) / dv
        j = int(min(max(np.floor(y), 0), len(self.v) - 2))
        fv = y - j
        zl = self.z[i, j] * (1 - fu) + self.z[i + 1, j] * fu
        zr = self.z[i, j + 1] * (1 - fu) + self.z[i + 1, j + 1] * fu
        return zl * (1 - fv) + zr * fv


def _number(header: str, key: str) -> float:
    m = re.search(rf"^\s*{key}\s*=\s*(\S+)", header, flags=re.M)
    if not m:
        raise ValueError(f"CRG header has no {key}")
    return float(m.group(1))


def read_krbi(path=BELGIAN_BLOCK) -> Surface:
    data = Path(path).read_bytes()
    end = re.search(rb"^\$\$\$\$+\r?\n", data, flags=re.M)
    if not end:
        raise ValueError(f"{path}: no $$$$ line ends the header")
    header = data[:end.start()].decode("latin-1")
    if "#:KRBI" not in header:
        raise ValueError(f"{path}: not KRBI")
    if "$ROAD_CRG_MODS" in header:
        raise ValueError(f"{path}: modifiers are not implemented here")
    kd = header[header.index("$KD_DEFINITION"):]
    channels = len(re.findall(r"^D:", kd, flags=re.M))
    long_sections = len(re.findall(r"^D:long section", kd, flags=re.M))
    u0, u1, du = (_number(header, k) for k in ("reference_line_start_u", "reference_line_end_u",
                                                "reference_line_increment"))
    vr, vl, dv = (_number(header, k) for k in ("long_section_v_right", "long_section_v_left",
                                                "long_section_v_increment"))
    nu = int(round((u1 - u0) / du)) + 1
    nv = int(round((vl - vr) / dv)) + 1
    if nv != long_sections:
        raise ValueError(f"{path}: {long_sections} long sections, the v range gives {nv}")
    values = np.frombuffer(data, dtype=">f4", offset=end.end())
    if len(values) < nu * channels:
        raise ValueError(f"{path}: {len(values)} values, the header needs {nu * channels}")
    rows = values[:nu * channels].astype(np.float64).reshape(nu, channels)
    grid = rows[:, channels - long_sections:]  # the long sections follow the reference-line channels
    grid = _fill_nan(grid)
    v = vr + dv * np.arange(nv)
    j0 = int(round(-vr / dv))
    offset = -float(grid[0, j0])
    return Surface(u=u0 + du * np.arange(nu), v=v, z=grid + offset, offset=offset)


def _fill_nan(grid):
    """The standard's grid_nan_mode 2: a NaN takes the nearest valid value of its cross section (ties: the right)."""
    out = grid.copy()
    idx = np.arange(grid.shape[1])
    for i in np.nonzero(np.isnan(grid).any(axis=1))[0]:
        ok = ~np.isnan(grid[i])
        if not ok.any():
            raise ValueError(f"cross section {i} is all NaN")
        good = idx[ok]
        for j in idx[~ok]:
            k = good[np.argmin(np.abs(good - j))]  # argmin takes the first (rightmost) of equal distances
            out[i, j] = grid[i, k]
    return out
