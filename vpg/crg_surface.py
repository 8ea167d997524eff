"""A CRG file's height grid, decimated for the browser's 3-D scene: the server's own small reader (numpy) of the four
OpenCRG data representations (KRBI, KDBI: big-endian float32/float64 records; LRFI, LDFI: fixed-width text records).

It reads only files the road list already holds (which the FMU has read), so it checks what it needs and no more;
the surface is drawn along u, without the reference line's heading.
"""

from __future__ import annotations

import functools
import os
import re

import numpy as np

MAX_HEADER_BYTES = 1 << 20
FORMATS = {"KRBI": (">f4", 4, 20), "KDBI": (">f8", 8, 10), "LRFI": (None, 10, 8), "LDFI": (None, 20, 4)}
MAX_U_POINTS = 400  # cross sections sent to the page at most
MAX_V_POINTS = 64  # long sections sent at most


class SurfaceError(Exception):
    pass


def _number(text: str) -> float:
    return float(text.strip().lower().replace("d", "e"))


def read_grid(path: str) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """(u of each cross section, v of each long section ascending, z[u, v]) of a CRG file."""
    with open(path, "rb") as f:
        head = f.read(MAX_HEADER_BYTES)
        end = head.find(b"$$$$")
        if end < 0:
            raise SurfaceError("no data section ($$$$) within the first MiB")
        line_end = head.find(b"\n", end)
        f.seek(line_end + 1)
        data = f.read()
    text = head[:end].decode("latin-1")
    keys = {}
    block = None
    fmt = None
    sections: list[float | None] = []
    channel = 0
    section_columns = []
    for raw in text.splitlines():
        line = raw.split("!")[0].strip() if not raw.startswith("$") else raw.strip()
        if line.startswith("$"):
            block = line[1:].split()[0].upper() if len(line) > 1 else None
            continue
        if not line or line.startswith(("*", "%")):
            continue
        if block == "ROAD_CRG" and "=" in line:
            k, v = line.split("=", 1)
            keys[k.strip().lower()] = _number(v)
        elif block == "KD_DEFINITION":
            if line.startswith("#:"):
                fmt = line[2:].strip().upper()
            elif line.upper().startswith("D:"):
                name = line[2:].split(",")[0].strip().lower()
                if name.startswith("long section at v"):
                    sections.append(_number(name.split("=", 1)[1]))
                    section_columns.append(channel)
                elif name.startswith("long section"):
                    sections.append(None)
                    section_columns.append(channel)
                channel += 1
    if fmt not in FORMATS or not channel or not section_columns:
        raise SurfaceError(f"unsupported data definition ({fmt}, {channel} channels)")
    dtype, width, per = FORMATS[fmt]
    if dtype is not None:
        values = np.frombuffer(data[: len(data) // width * width], dtype=dtype).astype(np.float64)
    else:
        fields = []
        for rec in data.decode("latin-1").splitlines():
            for k in range(per):
                cell = rec[k * width:(k + 1) * width]
                if cell.strip():
                    fields.append(np.nan if cell.strip().startswith("*") else _number(cell))
        values = np.array(fields, dtype=np.float64)
    rows = len(values) // channel
    grid = values[: rows * channel].reshape(rows, channel)[:, section_columns]
    while len(grid) and np.isnan(grid[-1]).all():  # the last record's padding
        grid = grid[:-1]
    if None in sections:
        if "long_section_v_right" not in keys or "long_section_v_increment" not in keys:
            raise SurfaceError("numbered long sections without long_section_v_right and _increment")
        v0, dv = keys["long_section_v_right"], keys["long_section_v_increment"]
        v = v0 + dv * np.arange(len(sections))
    else:
        v = np.array(sections, dtype=np.float64)
    if "reference_line_increment" not in keys:
        raise SurfaceError("no reference_line_increment")
    u = keys.get("reference_line_start_u", 0.0) + keys["reference_line_increment"] * np.arange(len(grid))
    order = np.argsort(v)
    v, grid = v[order], grid[:, order]
    # the constant z offset the FMU applies: the height at (first u, v = 0) is 0
    first = np.isfinite(grid[0])
    if first.any():
        grid = grid - np.interp(0.0, v[first], grid[0, first])
    return u, v, grid


def u_range(path: str) -> tuple[float, float] | None:
    """First and last u of a CRG file's data, m (None: a layout this reader does not know); read once per version
    of the file."""
    st = os.stat(path)
    return _u_range(path, st.st_size, st.st_mtime_ns)


@functools.lru_cache(maxsize=64)
def _u_range(path: str, _size: int, _mtime_ns: int) -> tuple[float, float] | None:
    try:
        u = read_grid(path)[0]
    except (SurfaceError, ValueError, OSError):
        return None
    return (float(u[0]), float(u[-1])) if len(u) else None


def decimated(path: str) -> dict:
    """The grid at most MAX_U_POINTS × MAX_V_POINTS (every k-th cross and long section, the last kept), as JSON."""
    u, v, z = read_grid(path)
    iu = np.unique(np.r_[np.arange(0, len(u), max(1, -(-len(u) // MAX_U_POINTS))), len(u) - 1])
    iv = np.unique(np.r_[np.arange(0, len(v), max(1, -(-len(v) // MAX_V_POINTS))), len(v) - 1])
    zz = z[np.ix_(iu, iv)]
    return {"u": u[iu].tolist(), "v": v[iv].tolist(),
            "z": [[None if not np.isfinite(x) else round(float(x), 5) for x in row] for row in zz]}
