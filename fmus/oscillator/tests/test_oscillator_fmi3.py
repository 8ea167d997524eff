"""build/fmi3/Oscillator.fmu, the example's FMI 3.0 package (./fmu-build writes it beside build/Oscillator.fmu;
OSCILLATOR_FMU3 overrides): the same library as the FMI 2.0 FMU under the FMI 3.0 platform tuple, a description that
validates against the vendored FMI 3.0 schema and through fmpy, with the FMI 2.0 description's variables."""

from __future__ import annotations

import os
import zipfile
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[3]
SCHEMA = ROOT / "crates" / "fmi-cs" / "schema" / "fmi-3.0" / "fmi3ModelDescription.xsd"


@pytest.fixture(scope="module")
def fmus() -> tuple[Path, Path]:
    fmu2 = Path(os.environ.get("OSCILLATOR_FMU") or ROOT / "build" / "Oscillator.fmu")
    fmu3 = Path(os.environ.get("OSCILLATOR_FMU3") or ROOT / "build" / "fmi3" / "Oscillator.fmu")
    for p in (fmu2, fmu3):
        if not p.is_file():
            pytest.fail(f"{p} is missing: ./fmu-build writes it")
    return fmu2, fmu3


def test_the_same_library_under_the_fmi3_platform_tuple(fmus):
    fmu2, fmu3 = fmus
    with zipfile.ZipFile(fmu2) as a, zipfile.ZipFile(fmu3) as b:
        assert b.read("binaries/x86_64-linux/Oscillator.so") == a.read("binaries/linux64/Oscillator.so")
        assert b.read("documentation/index.html") == a.read("documentation/index.html")
        xml = b.read("modelDescription.xml")
    from lxml import etree

    schema = etree.XMLSchema(etree.parse(str(SCHEMA)))
    assert schema.validate(etree.fromstring(xml)), str(schema.error_log)
    assert xml == (ROOT / "fmus" / "oscillator" / "modelDescription" / "fmi3" / "modelDescription.xml").read_bytes()


def test_fmpy_validates_it_with_the_fmi2_variables(fmus):
    import fmpy
    import fmpy.validation

    fmu2, fmu3 = fmus
    assert fmpy.validation.validate_fmu(str(fmu3)) == []
    md2 = fmpy.read_model_description(str(fmu2))
    md3 = fmpy.read_model_description(str(fmu3))
    assert (md3.fmiVersion, md3.instantiationToken) == ("3.0", md2.guid)
    assert [(v.name, v.valueReference, v.causality, v.start) for v in md3.modelVariables[1:]] == [
        (v.name, v.valueReference, v.causality, v.start) for v in md2.modelVariables
    ]
