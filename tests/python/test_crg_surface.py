"""The project's Python OpenCRG reader (study.crg_surface) against the FMU's (crates/crg, through the FMU): on the
shipped Belgian block (KRBI), the same block as KDBI, and OpenCRG's handmade files (LRFI, LDFI; reference-line slope
and banking channels, numbered and explicit long sections), the wheels' road.front.height / road.rear.height at
every sample equal the Python z(uStart + distance, v) (rear: a wheelbase behind) with each border mode, to the
rounding of the wheel's u (1e-11 m of u times the track's steepest slope). Quick: 23 short runs."""

from __future__ import annotations

import re
import sys
from pathlib import Path

import fmpy
import numpy as np
import pytest

ROOT = Path(__file__).resolve().parents[2]
if str(ROOT) not in sys.path:
    sys.path.insert(0, str(ROOT))

from study.crg_surface import BELGIAN_BLOCK, read_crg  # noqa: E402

DATA = ROOT / "crates" / "crg" / "tests" / "data"
BORDER = {"Keep": 1, "Repeat": 2, "Reflect": 3, "Zero": 4}
SPEED = 10.0  # m/s


def kdbi_copy(tmp: Path) -> Path:
    """The Belgian block rewritten as KDBI: the same header but the format, each float32 widened (exactly) to float64,
    records of 10 values, the last padded with NaN."""
    data = BELGIAN_BLOCK.read_bytes()
    end = re.search(rb"^\$\$\$\$[^\n]*\n", data, flags=re.M)
    header = data[:end.end()].replace(b"#:KRBI", b"#:KDBI")
    values = np.frombuffer(data, dtype=">f4", offset=end.end()).astype(">f8")
    while len(values) and np.isnan(values[-1]):
        values = values[:-1]
    values = np.r_[values, np.full(-len(values) % 10, np.nan)].astype(">f8")
    out = tmp / "belgian_block_kdbi.crg"
    out.write_bytes(header + values.tobytes())
    return out


@pytest.fixture(scope="module")
def wheelbase(model_description):
    start = {v.name: float(v.start) for v in model_description.modelVariables
             if v.name in ("geometry.frontAxle", "geometry.rearAxle")}
    return start["geometry.frontAxle"] + start["geometry.rearAxle"]


def drive(fmu_path, path: Path, v: float, border: str, stop: float):
    return fmpy.simulate_fmu(str(fmu_path), start_values={
        "road.generator": 5, "road.crg.file": str(path), "road.crg.v": v, "road.crg.borderMode": BORDER[border],
        "vehicle.speed": SPEED}, stop_time=stop, output_interval=0.005,
        output=["road.front.height", "road.rear.height", "vehicle.distance"], validate=False)


def check(fmu_path, wheelbase, path: Path, v: float, border: str):
    surface = read_crg(path)
    stop = round((1.6 * surface.length + wheelbase) / SPEED, 3)  # past the end, and the rear behind the start
    r = drive(fmu_path, path, v, border, stop)
    u = surface.u[0] + r["vehicle.distance"]
    assert u[-1] > surface.u[-1] + 0.5 * surface.length, "the premise: the run drives beyond the data"
    # the wheel's u inside the FMU and uStart + vehicle.distance here differ by rounding (measured up to 5e-12 m
    # on the block), which moves the height by the slope times that: a bound of 1e-11 m in u, far below any
    # difference in the data (a float32 step of the block's raw heights is 2.4e-7 m)
    track = surface.height(surface.u, v, None)
    tolerance = 1e-11 * (1 + np.max(np.abs(np.diff(track))) / (surface.u[1] - surface.u[0])) + 1e-14
    for name, at in (("road.front.height", u), ("road.rear.height", u - wheelbase)):
        expected = surface.height(at, v, border)
        worst = np.max(np.abs(r[name] - expected))
        assert worst < tolerance, f"{path.name} v = {v} {border}: {name} off by {worst:e} m (bound {tolerance:e})"
    # the premise that the surface is not flat along the track (else any reader would pass)
    assert np.ptp(surface.height(surface.u, v, border)) > 1e-3


@pytest.mark.parametrize("border", list(BORDER))
def test_belgian_block_krbi_and_kdbi(fmu_path, wheelbase, tmp_path, border):
    kdbi = kdbi_copy(tmp_path)
    a, b = read_crg(BELGIAN_BLOCK), read_crg(kdbi)
    assert np.array_equal(a.z, b.z) and a.z.shape == (1001, 341)
    for path in (BELGIAN_BLOCK, kdbi):
        check(fmu_path, wheelbase, path, 0.37, border)


@pytest.mark.parametrize("name, v", [
    ("handmade_straight.crg", 0.8),  # LRFI, numbered long sections
    ("handmade_straight_double.crg", -1.1),  # LDFI
    ("handmade_sloped.crg", 0.3),  # a slope channel
    ("handmade_banked.crg", -0.6),  # a banking channel
    ("handmade_curved_banked_sloped.crg", 1.2),  # both, and a heading channel that does not change z
])
@pytest.mark.parametrize("border", ["Repeat", "Reflect", "Zero"])
def test_handmade_text_files(fmu_path, wheelbase, name, v, border):
    check(fmu_path, wheelbase, DATA / name, v, border)


def test_text_and_binary_of_one_grid_agree():
    """LRFI and LDFI of OpenCRG's straight example hold the same grid (LRFI float32, LDFI float64): z agrees to
    float32 rounding, and the bilinear height between grid points is the mean of a cell's corners."""
    s, d = read_crg(DATA / "handmade_straight.crg"), read_crg(DATA / "handmade_straight_double.crg")
    assert s.z.shape == d.z.shape and np.array_equal(s.u, d.u) and np.array_equal(s.v, d.v)
    assert np.max(np.abs(s.z - d.z)) <= 6e-8 * np.max(np.abs(d.z)) + 1e-12
    i, j = 3, 2
    corners = d.z[i:i + 2, j:j + 2].mean()
    mid = d.height(0.5 * (d.u[i] + d.u[i + 1]), 0.5 * (d.v[j] + d.v[j + 1]), None)
    assert mid == pytest.approx(corners, abs=1e-15)
