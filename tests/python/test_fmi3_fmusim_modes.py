"""build/fmi3/VehicleRide.fmu driven by tests/c/fmusim3_sequence.c, a C host that calls it as fmusim (the reference
importer) does in its four Co-Simulation modes: plain, earlyReturnAllowed, eventModeUsed (with its event
iterations) and recording intermediate values through the intermediate-update callback. Every call returns fmi3OK
in every mode; the default experiment's outputs at the communication points are the same in the four modes (bit for
bit, but for early return: a step that stops at an event splits its grid cell there, which rounds differently, within
1e-9 of each output's range); the values read inside the steps are those of a run stepped at the internal grid (1 ms)
at the same times, bit for bit. Natively, and under valgrind memcheck on a shorter run (zero invalid accesses, zero
leaks)."""

from __future__ import annotations

import re
import shutil
import subprocess
import zipfile

import pytest

from checks import ROOT

HOST = ROOT / "tests" / "c" / "fmusim3_sequence.c"
MODES = ("plain", "early", "event", "intermediate")


@pytest.fixture(scope="module")
def host(tmp_path_factory, fmu_path):
    fmu3 = fmu_path.parent / "fmi3" / "VehicleRide.fmu"
    if not fmu3.is_file():
        pytest.fail(f"{fmu3} is missing: ./fmu-build writes it beside {fmu_path}")
    cc = shutil.which("cc")
    if cc is None:
        pytest.fail("no C compiler (cc) on this machine")
    d = tmp_path_factory.mktemp("fmusim3")
    exe = d / "fmusim3_sequence"
    subprocess.run([cc, "-std=c11", "-D_GNU_SOURCE", "-O1", "-g", "-Wall", "-Wextra", "-Werror",
                    f"-I{HOST.parent}", "-o", str(exe), str(HOST), "-ldl"], check=True, capture_output=True, text=True)
    with zipfile.ZipFile(fmu3) as z:
        z.extract("binaries/x86_64-linux/VehicleRide.so", d)
        xml = z.read("modelDescription.xml").decode()
    token = re.search(r'\sinstantiationToken="([^"]+)"', xml).group(1)
    outputs = {tag: [vr for t, vr, rest in re.findall(r'<(\w+) name="[^"]+" valueReference="(\d+)"([^>]*)>', xml)
                     if t == tag and 'causality="output"' in rest] for tag in ("Float64", "Int32", "Boolean")}
    step = float(re.search(r'<DefaultExperiment[^>]*stepSize="([^"]+)"', xml).group(1))
    stop = float(re.search(r'<DefaultExperiment[^>]*stopTime="([^"]+)"', xml).group(1))
    return exe, d / "binaries" / "x86_64-linux" / "VehicleRide.so", token, outputs, step, stop


def args(host, mode, stop, h):
    exe, so, token, outputs, *_ = host
    lists = [",".join(outputs[t]) or "-" for t in ("Float64", "Int32", "Boolean")]
    return [str(exe), str(so), token, mode, repr(stop), repr(h), *lists]


def run(host, mode, stop, h, prefix=()):
    r = subprocess.run([*prefix, *args(host, mode, stop, h)], capture_output=True, text=True, timeout=1200)
    assert r.returncode == 0, f"{mode}: " + r.stderr[-4000:]
    assert "fmusim3_sequence: 0 failures" in r.stdout, r.stderr[-4000:]
    samples = {"step": {}, "iu": {}}
    for line in r.stdout.splitlines():
        kind, _, rest = line.partition(" ")
        if kind in samples:
            t, _, values = rest.partition(" ")
            samples[kind][t] = values
    return samples, r.stderr


def test_the_host_records_every_output_of_the_description(host):
    _, _, _, outputs, *_ = host
    assert len(outputs["Float64"]) > 20 and outputs["Int32"] and outputs["Boolean"]


def test_the_four_modes_return_ok_and_agree_and_the_intermediate_values_are_the_1_ms_runs(host):
    *_, grid, stop = host
    h = 10 * grid  # ten internal steps per communication step: nine intermediate points inside each
    runs = {mode: run(host, mode, stop, h)[0] for mode in MODES}
    points = runs["plain"]["step"]
    assert len(points) == round(stop / h) + 1
    for mode in ("event", "intermediate"):
        for t, values in points.items():
            assert runs[mode]["step"].get(t) == values, f"{mode} at t = {t}"
    assert not runs["plain"]["iu"] and not runs["event"]["iu"], "no callback, no intermediate samples"
    # The early-return run also stops at the default road's events; at the communication points its counts and
    # flags are the plain run's, and its Float64 outputs within rounding of a split cell.
    early = runs["early"]["step"]
    assert len(early) > len(points), "the default road has tyre or stop events"
    n_real = len(host[3]["Float64"])
    rows = [[float(x) for x in values.split()] for values in points.values()]
    scale = [max(abs(r[i]) for r in rows) or 1.0 for i in range(n_real)]
    for (t, values), row in zip(points.items(), rows):
        other = [float(x) for x in early[t].split()]
        assert other[n_real:] == row[n_real:], f"early: counts and flags at t = {t}"
        for i in range(n_real):
            assert abs(other[i] - row[i]) <= 1e-9 * scale[i], f"early: Float64 output {i} at t = {t}"
    # Inside the steps: the values of a run stepped at the internal grid, at the same times, bit for bit.
    reference = run(host, "plain", stop, grid)[0]["step"]
    inside = runs["intermediate"]["iu"]
    assert len(inside) == round(stop / grid) - round(stop / h)
    for t, values in inside.items():
        assert reference.get(t) == values, f"intermediate sample at t = {t}"


@pytest.mark.parametrize("mode", MODES)
def test_each_mode_under_valgrind(host, mode):
    valgrind = shutil.which("valgrind")
    if valgrind is None:
        pytest.fail("valgrind is not installed (scripts/memcheck installs it)")
    *_, grid, _ = host
    prefix = (valgrind, "--tool=memcheck", "--leak-check=full", "--errors-for-leak-kinds=definite,indirect",
              "--error-exitcode=99")
    samples, stderr = run(host, mode, 2.0, 10 * grid, prefix)
    assert "ERROR SUMMARY: 0 errors" in stderr
    assert len(samples["step"]) >= 201
