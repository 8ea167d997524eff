"""docs/importers.md's fmpy and libcosim snippets and docs/fmi3.md's fmpy snippet, run exactly as the pages print
them (read from the page, so a stale page fails): each from a fresh folder holding `build/VehicleRide.fmu` and
`build/fmi3/VehicleRide.fmu`, the Python ones with this venv's interpreter and the shell ones with its `fmpy` on
PATH.

What they must show: the fmpy and libcosim runs print the same seat a_w, bit for bit (two importers that round time
differently, one setting the Enumeration road.class and the other its Integer twin road.classCode), the class D
roughness of ISO 8608's table (1024e-6 m3, the class's geometric mean), and the command line's CSV ends on the
same a_w (its last row, to the CSV's printed precision); the FMI 3.0 FMU's snippet prints the FMI 2.0 figures, bit
for bit.
"""

from __future__ import annotations

import csv
import os
import re
import subprocess
import sys
from pathlib import Path

import pytest

from checks import ROOT

GUIDE = ROOT / "docs" / "importers.md"
FMI3_PAGE = ROOT / "docs" / "fmi3.md"
CLASS_D_ROUGHNESS = 1024e-6  # ISO 8608, class D: G_d(n0) geometric mean, m3
FIGURE = re.compile(r"^(seat a_w|roughness) (\S+) (m/s2|m3)$")


def _sections(text: str) -> dict[str, list[tuple[str, str]]]:
    """Per `## ` section of the page, its fenced blocks as (language, code)."""
    sections: dict[str, list[tuple[str, str]]] = {}
    name = ""
    lines = iter(text.splitlines())
    for line in lines:
        if line.startswith("## "):
            name = line[3:].strip()
            sections[name] = []
        elif line.startswith("```") and name:
            language = line[3:].strip()
            code = []
            for inner in lines:
                if inner.startswith("```"):
                    break
                code.append(inner)
            sections[name].append((language, "\n".join(code) + "\n"))
    return sections


def _blocks(section: str, language: str, page: Path = GUIDE) -> list[str]:
    blocks = [code for lang, code in _sections(page.read_text())[section] if lang == language]
    assert blocks, f"docs/{page.name}: no {language} block under ## {section}"
    return blocks


@pytest.fixture
def workdir(fmu_path, fmu3_path, tmp_path):
    (tmp_path / "build" / "fmi3").mkdir(parents=True)
    (tmp_path / "build" / "VehicleRide.fmu").symlink_to(fmu_path)
    (tmp_path / "build" / "fmi3" / "VehicleRide.fmu").symlink_to(fmu3_path)
    return tmp_path


def _run(args: list[str], cwd: Path, label: str) -> str:
    env = dict(os.environ, PATH=f"{Path(sys.executable).parent}{os.pathsep}{os.environ.get('PATH', '')}")
    r = subprocess.run(args, cwd=cwd, env=env, capture_output=True, text=True, timeout=600)
    assert r.returncode == 0, f"{label} failed ({r.returncode}):\n{r.stdout[-3000:]}\n{r.stderr[-3000:]}"
    return r.stdout


def _figures(stdout: str, label: str) -> dict[str, float]:
    found = {m[1]: float(m[2]) for line in stdout.splitlines() if (m := FIGURE.match(line.strip()))}
    assert set(found) == {"seat a_w", "roughness"}, f"{label} printed {stdout!r}"
    return found


def _python_snippet(section: str, workdir: Path, page: Path = GUIDE) -> dict[str, float]:
    (code,) = _blocks(section, "python", page)
    script = workdir / "snippet.py"
    script.write_text(code)
    return _figures(_run([sys.executable, str(script)], workdir, f"the {section} snippet"), section)


def test_the_fmpy_and_libcosim_snippets_print_the_same_ride(workdir):
    pytest.importorskip("libcosimpy")
    fmpy = _python_snippet("fmpy", workdir)
    libcosim = _python_snippet("libcosim", workdir)
    print(f"\nfmpy: {fmpy}\nlibcosim: {libcosim}")
    assert fmpy["roughness"] == CLASS_D_ROUGHNESS, "road.class = 4 through fmpy is not ISO 8608 class D"
    assert libcosim["roughness"] == CLASS_D_ROUGHNESS, "road.classCode = 4 through libcosim is not class D"
    assert 0.1 < fmpy["seat a_w"] < 10, f"seat a_w {fmpy['seat a_w']} m/s2 is no ride on a class D road"
    assert fmpy["seat a_w"] == libcosim["seat a_w"], "the two importers' rides differ"


def test_the_fmpy_command_line_writes_the_same_ride(workdir):
    fmpy = _python_snippet("fmpy", workdir)
    (command,) = _blocks("fmpy", "sh")
    _run(["bash", "-euo", "pipefail", "-c", command], workdir, "the fmpy command line")
    out = re.search(r"--output-file (\S+)", command)
    assert out, "the documented command writes no file"
    with open(workdir / out[1]) as f:
        rows = list(csv.DictReader(f))
    assert len(rows) == 2001, f"{len(rows)} rows: 0 … 20 s every 10 ms is 2001"
    assert float(rows[-1]["time"]) == pytest.approx(20.0, abs=1e-12)
    last = float(rows[-1]["comfort.seat.aw"])
    assert last == pytest.approx(fmpy["seat a_w"], rel=1e-12), "the command line's ride differs from the snippet's"


def test_the_fmi3_page_snippet_prints_the_fmi2_ride(workdir):
    fmi2 = _python_snippet("fmpy", workdir)
    fmi3 = _python_snippet("Loading it", workdir, FMI3_PAGE)
    print(f"\nFMI 2.0: {fmi2}\nFMI 3.0: {fmi3}")
    assert fmi3["roughness"] == CLASS_D_ROUGHNESS, "road.class = 4 through FMI 3.0 is not ISO 8608 class D"
    assert fmi3 == fmi2, "the FMI 3.0 FMU's ride differs from the FMI 2.0 FMU's"


def test_the_page_parser_finds_blocks_per_section():
    page = "# T\n\n## a\n\n```python\nx = 1\n```\n\n## b\n\n```sh\necho\n```\n```python\ny\n```\n"
    assert _sections(page) == {"a": [("python", "x = 1\n")], "b": [("sh", "echo\n"), ("python", "y\n")]}
