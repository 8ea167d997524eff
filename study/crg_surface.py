"""An OpenCRG surface read with numpy: the project's one Python reader (the pavé study's figures and checks, the
proving ground's 3-D mesh and road list). Independent of the FMU's reader (crates/crg), so that the two check each
other, and written to its rules (docs/opencrg.md):

- the four data representations: KRBI / KDBI (big-endian float32 / float64, records of 80 bytes filled across cross
  sections, the last padded with NaN) and LRFI / LDFI (text, 10 / 20 characters a number, 8 / 4 to a line, each
  cross section starting a new line; a field starting with `*` is NaN);
- long sections at explicit v (`D:long section at v = …`) or numbered (`long_section_v_right/left/increment`);
- NaN grid values as `grid_nan_mode` says (default 2: the nearest valid value of the cross section, at equal
  distance the one to the right, i.e. lower v; 1: zero; either plus `grid_nan_offset`), `scale_z_grid`;
- the reference line's z: a `reference line z` channel, or integrated from a `reference line slope` channel (each
  slope belongs to the segment before its cross section) or from the header's start/end slope (trapezoidal) or
  start/end z; its banking from a channel or the header's start/end values; `scale_slope`, `scale_banking`,
  `refline_offset_z`;
- without a `$ROAD_CRG_MODS` block the standard's default modifier: z at (first u, v = 0, or the nearest v in the
  data) becomes 0.

z(u, v) = grid(u, v) + z_ref(u) + banking(u) · v, bilinear in the grid and linear in u between cross sections, in
the same order of operations as the Rust reader; beyond the data in u the border mode (Keep, Repeat, Reflect,
Zero). The reader checks what it needs to read a file right; the FMU's reader is the one that refuses bad files
with a sentence, and every file the proving ground shows has been read by the FMU first."""

from __future__ import annotations

import re
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
BELGIAN_BLOCK = ROOT / "resources" / "opencrg" / "belgian_block.crg"
FORMATS = {"KRBI": (">f4", 4, 20), "KDBI": (">f8", 8, 10), "LRFI": (np.float32, 10, 8), "LDFI": (np.float64, 20, 4)}
BORDER_MODES = ("Keep", "Repeat", "Reflect", "Zero")
NUMBER = re.compile(r"[+-]?(?:\d+(?:\.\d*)?|\.\d+)(?:[eE][+-]?\d+)?")


class CrgError(ValueError):
    """A file this reader cannot read; the message names the file."""


@dataclass
class Surface:
    u: np.ndarray  # cross-section positions, m
    v: np.ndarray  # long-section positions, m, ascending (right −, left +)
    grid: np.ndarray  # grid heights, m, shape (len(u), len(v)): NaN filled, scale_z_grid applied
    ref_z: np.ndarray  # reference line height per cross section, m (the default reference-point offset included)
    banking: np.ndarray  # reference line banking per cross section, m/m
    header: dict = field(default_factory=dict)  # the $ROAD_CRG, $ROAD_CRG_OPTS and $ROAD_CRG_MODS numbers

    @property
    def length(self) -> float:
        return float(self.u[-1] - self.u[0])

    @property
    def z(self) -> np.ndarray:
        """z(u, v) at the grid points, m, shape (len(u), len(v))."""
        return self.grid + self.ref_z[:, None] + self.banking[:, None] * self.v[None, :]

    def _along_u(self, u, border):
        """u moved into the data by the border mode, and where Zero gives height 0."""
        u = np.asarray(u, float)
        u0, u1 = float(self.u[0]), float(self.u[-1])
        length = u1 - u0
        outside = (u < u0) | (u > u1)
        zero = np.zeros(u.shape, bool)
        if border is None:
            if np.any(outside):
                raise ValueError(f"u outside the data ({u0:g} … {u1:g} m)")
        elif border == "Keep" or length <= 0:
            u = np.where(outside, np.clip(u, u0, u1), u)
        elif border == "Zero":
            zero = outside
        elif border == "Repeat":
            u = np.where(outside, u0 + np.mod(u - u0, length), u)
        elif border == "Reflect":
            x = np.mod(u - u0, 2 * length)
            u = np.where(outside, u0 + np.where(x > length, 2 * length - x, x), u)
        else:
            raise ValueError(f"border mode {border!r} is not one of {', '.join(BORDER_MODES)}")
        return u, zero

    def height(self, u, v, border="Repeat"):
        """z(u, v), m: bilinear, `border` beyond the data in u (None: refuse u outside it); v (scalar) must lie in
        the data."""
        v = float(v)
        vs = self.v
        if not (vs[0] <= v <= vs[-1]):
            raise ValueError(f"v = {v} m lies outside the data ({vs[0]:g} … {vs[-1]:g} m)")
        if len(vs) == 1:
            cross = self.grid[:, 0]
        else:
            k = min(max(int(np.searchsorted(vs, v, side="right")) - 1, 0), len(vs) - 2)
            s = (v - vs[k]) / (vs[k + 1] - vs[k])
            cross = self.grid[:, k] + s * (self.grid[:, k + 1] - self.grid[:, k])
        track = cross + self.ref_z + self.banking * v
        u, zero = self._along_u(u, border)
        if len(track) == 1:
            return np.where(zero, 0.0, track[0] + 0 * u)
        t = np.maximum((u - self.u[0]) / (self.u[1] - self.u[0]), 0.0)
        i = np.minimum(np.floor(t).astype(np.int64), len(track) - 2)
        f = t - i
        a, b = track[i], track[i + 1]
        return np.where(zero, 0.0, a + f * (b - a))


def _number(text: str) -> float:
    """The first word's longest numeric prefix (as C's atof reads it)."""
    word = (text.split() or [""])[0]
    m = NUMBER.match(word)
    if not m:
        raise ValueError(f"expected a number, found {word[:24]!r}")
    return float(m.group(0))


def _header(text: str, name: str) -> tuple[dict, dict, bool, str, list]:
    """(road and option numbers, modifiers, whether a $ROAD_CRG_MODS block exists, format, channels); a channel is
    ("section", v or None), ("refz",), ("slope",), ("banking",) or ("unused",)."""
    road, mods, fmt, channels, block, has_mods = {}, {}, "KRBI", [], None, False
    for line in text.split("\n"):
        line = line.removesuffix("\r")
        if line.startswith("$"):
            block = (re.split(r"[\s!]", line[1:]) + [""])[0].upper()
            has_mods |= block == "ROAD_CRG_MODS"
            continue
        if block in (None, "", "CT") or line.startswith("*"):
            continue
        content = line.split("!")[0].strip()
        if not content:
            continue
        if block in ("ROAD_CRG", "ROAD_CRG_OPTS", "ROAD_CRG_MODS") and "=" in content:
            key, value = content.split("=", 1)
            (mods if block == "ROAD_CRG_MODS" else road)[key.strip().lower()] = _number(value)
        elif block == "KD_DEFINITION":
            if content.startswith("#:"):
                fmt = content[2:].strip().upper()
                continue
            kind, _, rest = content.partition(":")
            kind, label = kind.strip().upper(), rest.split(",")[0].strip().lower()
            if kind == "U":
                if len(rest.split(",")) < 4:  # with a start and an increment the u channel is virtual
                    channels.append(("unused",))
            elif kind == "D":
                if label.startswith("long section at v"):
                    channels.append(("section", _number(label.split("=", 1)[1])))
                elif label.startswith("long section"):
                    channels.append(("section", None))
                else:
                    channels.append({"reference line z": ("refz",), "reference line slope": ("slope",),
                                     "reference line banking": ("banking",)}.get(label, ("unused",)))
    if fmt not in FORMATS:
        raise CrgError(f"{name}: unknown data format {fmt!r}")
    return road, mods, has_mods, fmt, channels


def _section_v(road: dict, channels: list, name: str) -> np.ndarray:
    given = [c[1] for c in channels if c[0] == "section"]
    n = len(given)
    if n == 0:
        raise CrgError(f"{name}: no long sections")
    if all(v is not None for v in given):
        v = np.array(given, float)
    else:
        right, left, inc = (road.get(k) for k in ("long_section_v_right", "long_section_v_left",
                                                  "long_section_v_increment"))
        if right is not None and inc is not None:
            pass
        elif left is not None and inc is not None:
            right = left - inc * (n - 1)
        elif right is not None and left is not None and n > 1:
            inc = (left - right) / (n - 1)
        elif right is not None and n == 1:
            inc = 1.0
        elif inc is not None:
            right = -inc * (n - 1) / 2.0  # an increment alone: centred on the reference line
        else:
            raise CrgError(f"{name}: no long_section_v_right/left/increment for numbered long sections")
        v = right + inc * np.arange(n, dtype=float)
    if np.any(np.diff(v) <= 0):
        raise CrgError(f"{name}: long section positions v do not increase from right to left")
    return v


def _values(data: bytes, fmt: str, n_channels: int, rows: int | None) -> np.ndarray:
    """The data section as (cross sections, channels)."""
    dtype, width, per = FORMATS[fmt]
    if fmt in ("KRBI", "KDBI"):
        values = np.frombuffer(data[: len(data) // width * width], dtype=dtype).astype(np.float64)
        n = len(values) // n_channels if rows is None else rows
        table = values[: n * n_channels].reshape(n, n_channels)
        if rows is None:  # the last record's padding: trailing rows of NaN only
            while len(table) and np.isnan(table[-1]).all():
                table = table[:-1]
        return table
    lines = [ln.removesuffix("\r") for ln in data.decode("latin-1").split("\n")]
    while lines and not lines[-1].strip():
        lines.pop()
    out, row, it = [], [], iter(lines)
    for line in it:
        want = min(per, n_channels - len(row))
        for k in range(want):
            cell = line[k * width:(k + 1) * width].strip()
            row.append(np.nan if cell.startswith("*") else float(dtype(cell)))
        if len(row) == n_channels:
            out.append(row)
            row = []
            if rows is not None and len(out) == rows:
                break
    return np.array(out, dtype=np.float64).reshape(-1, n_channels)


def _fill_nan(grid: np.ndarray, mode: int, offset: float, name: str) -> np.ndarray:
    """grid_nan_mode per cross section: 2 the nearest valid value (ties: the right, lower index), 1 zero, both plus
    the offset; 0 leaves NaN."""
    out = grid.copy()
    idx = np.arange(grid.shape[1])
    for i in np.nonzero(np.isnan(grid).any(axis=1))[0]:
        ok = ~np.isnan(grid[i])
        if not ok.any():
            raise CrgError(f"{name}: cross section {i + 1} has no valid height (all NaN)")
        if mode == 0:
            continue
        good = idx[ok]
        for j in idx[~ok]:
            if mode == 1:
                out[i, j] = offset
            else:
                k = good[np.argmin(np.abs(good - j))]  # argmin takes the first (right) of equal distances
                out[i, j] = grid[i, k] + offset
    return out


def read_crg(path=BELGIAN_BLOCK) -> Surface:
    """The whole surface of the CRG file at `path`."""
    name = str(path)
    data = Path(path).read_bytes()
    end = re.search(rb"^\$\$\$\$[^\n]*\n", data, flags=re.M)
    if not end:
        raise CrgError(f"{name}: no $$$$ line ends the header")
    road, mods, has_mods, fmt, channels = _header(data[:end.start()].decode("latin-1"), name)
    if "reference_line_increment" not in road or road["reference_line_increment"] <= 0:
        raise CrgError(f"{name}: no positive reference_line_increment")
    u0, du = road.get("reference_line_start_u", 0.0), road["reference_line_increment"]
    rows = None
    if "reference_line_end_u" in road:
        rows = int(round((road["reference_line_end_u"] - u0) / du)) + 1
    v = _section_v(road, channels, name)
    table = _values(data[end.end():], fmt, len(channels), rows)
    if rows is not None and len(table) != rows:
        raise CrgError(f"{name}: {len(table)} cross sections, the header gives {rows}")
    if len(table) == 0:
        raise CrgError(f"{name}: no cross sections")
    rows = len(table)
    kinds = [c[0] for c in channels]
    column = {k: kinds.index(k) for k in ("refz", "slope", "banking") if k in kinds}
    nan_mode, nan_offset = int(mods.get("grid_nan_mode", 2)), mods.get("grid_nan_offset", 0.0)
    raw = table[:, [i for i, k in enumerate(kinds) if k == "section"]]
    filled = _fill_nan(raw, nan_mode, nan_offset, name)
    grid = filled * mods.get("scale_z_grid", 1.0)
    scale_slope, scale_banking = mods.get("scale_slope", 1.0), mods.get("scale_banking", 1.0)
    offset_z = mods.get("refline_offset_z", 0.0)

    def along(start_key, end_key):
        a = road.get(start_key, 0.0)
        b = road.get(end_key, road.get(start_key, 0.0))
        return np.full(rows, a) if rows == 1 else a + (b - a) * (np.arange(rows) / (rows - 1))

    z0 = road.get("reference_line_start_z", 0.0) + offset_z
    if "refz" in column:
        ref_z = table[:, column["refz"]] + offset_z
    else:
        if "slope" in column:
            slope = table[:, column["slope"]] * scale_slope
        elif "reference_line_start_s" in road or "reference_line_end_s" in road:
            slope = along("reference_line_start_s", "reference_line_end_s") * scale_slope
        elif "reference_line_end_z" in road and rows > 1:
            length = du * (rows - 1)
            slope = np.full(rows, (road["reference_line_end_z"] - road.get("reference_line_start_z", 0.0))
                            / length * scale_slope)
        else:
            slope = np.zeros(rows)
        if np.all(slope == 0):
            ref_z = np.full(rows, z0)
        else:
            rise = slope[1:] * du if "slope" in column else 0.5 * (slope[:-1] + slope[1:]) * du
            ref_z = np.add.accumulate(np.r_[z0, rise])  # summed in order, as the Rust reader does
    if "banking" in column:
        banking = table[:, column["banking"]] * scale_banking
    elif "reference_line_start_b" in road or "reference_line_end_b" in road:
        banking = along("reference_line_start_b", "reference_line_end_b") * scale_banking
    else:
        banking = np.zeros(rows)
    if not has_mods:
        # the standard's default modifier: z at (first u, v = 0 or the nearest v in the data) becomes 0
        vr = min(max(0.0, v[0]), v[-1])
        first = filled[0]
        if len(v) == 1:
            at = first[0]
        else:
            k = min(max(int(np.searchsorted(v, vr, side="right")) - 1, 0), len(v) - 2)
            at = first[k] + (vr - v[k]) / (v[k + 1] - v[k]) * (first[k + 1] - first[k])
        at_ref = at * mods.get("scale_z_grid", 1.0) + ref_z[0] + banking[0] * vr
        ref_z = ref_z - at_ref
    return Surface(u=u0 + du * np.arange(rows), v=v, grid=grid, ref_z=ref_z, banking=banking,
                   header={**road, **mods})
