"""The FMI 3.0 face through the C host tests/c/lifecycle3.c (compiled here with cc, written against the standard's
headers in tests/c/fmi3/), on build/fmi3/VehicleRide.fmu's x86_64-linux library: the full lifecycle (states, FMU
states continuing bit for bit, every refused call fmi3Error and recovered from, a wrong token refused), natively and
under valgrind memcheck (--errors-for-leak-kinds=definite,indirect: zero invalid accesses, zero leaks)."""

from __future__ import annotations

import re
import shutil
import subprocess
import zipfile
from pathlib import Path

import pytest

from checks import ROOT

HOST3 = ROOT / "tests" / "c" / "lifecycle3.c"


@pytest.fixture(scope="module")
def host3(tmp_path_factory, fmu3_path):
    fmu3 = fmu3_path
    cc = shutil.which("cc")
    if cc is None:
        pytest.fail("no C compiler (cc) on this machine")
    d = tmp_path_factory.mktemp("host3")
    exe = d / "lifecycle3"
    subprocess.run([cc, "-std=c11", "-D_GNU_SOURCE", "-O1", "-g", "-Wall", "-Wextra", "-Werror",
                    f"-I{HOST3.parent}", "-o", str(exe), str(HOST3), "-ldl"], check=True, capture_output=True, text=True)
    with zipfile.ZipFile(fmu3) as z:
        z.extract("binaries/x86_64-linux/VehicleRide.so", d)
        xml = z.read("modelDescription.xml").decode()
    token = re.search(r'\sinstantiationToken="([^"]+)"', xml).group(1)
    return exe, d / "binaries" / "x86_64-linux" / "VehicleRide.so", token, xml


def test_the_hosts_value_references_are_the_descriptions(host3):
    *_, xml = host3
    src = HOST3.read_text()
    by_vr = {int(vr): (tag, name) for tag, name, vr in re.findall(r'<(\w+) name="([^"]+)" valueReference="(\d+)"', xml)}
    for name, vr, tag in [("time", 50000, "Float64"), ("vehicle.speed", 60, "Float64"),
                          ("suspension.front.damping", 12, "Float64"), ("road.seed", 10004, "Int32"),
                          ("body.mass", 1, "Float64")]:
        assert by_vr[vr] == (tag, name)
        assert re.search(rf"VR_\w+ = {vr}\b", src), f"lifecycle3.c does not use {vr} for {name}"
    assert all(by_vr[vr][0] == "Float64" for vr in range(100, 122))


def test_lifecycle3_natively(host3):
    exe, so, token, _ = host3
    r = subprocess.run([str(exe), str(so), token, "lifecycle"], capture_output=True, text=True, timeout=120)
    assert r.returncode == 0, r.stdout + r.stderr[-3000:]
    assert "lifecycle3: 0 failures" in r.stdout
    # the refused fmi3SetFloat64's sentence reached the logger, naming the reference
    assert re.search(r"^\[3\] \S+: .*99999", r.stderr, re.M), r.stderr[-3000:]


def test_lifecycle3_under_valgrind(host3):
    exe, so, token, _ = host3
    valgrind = shutil.which("valgrind")
    if valgrind is None:
        pytest.fail("valgrind is not installed (scripts/memcheck installs it)")
    r = subprocess.run([valgrind, "--tool=memcheck", "--leak-check=full", "--errors-for-leak-kinds=definite,indirect",
                        "--error-exitcode=99", str(exe), str(so), token, "lifecycle"],
                       capture_output=True, text=True, timeout=600)
    assert r.returncode == 0, r.stdout + r.stderr[-6000:]
    assert "lifecycle3: 0 failures" in r.stdout
    assert "ERROR SUMMARY: 0 errors" in r.stderr
