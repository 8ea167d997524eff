"""The FMI 3.0 package (build/fmi3/VehicleRide.fmu, written by ./fmu-build beside build/VehicleRide.fmu;
VEHICLE_RIDE_FMU3 overrides): its files, its description against the vendored FMI 3.0 schema and against the
FMI 2.0 FMU's description (fmpy's validation is in test_fmi3.py). Both FMUs carry the same libraries, resources and
pages."""

from __future__ import annotations

import zipfile
from pathlib import Path

from checks import ROOT

SCHEMA = ROOT / "crates" / "fmi-cs" / "schema" / "fmi-3.0" / "fmi3ModelDescription.xsd"
# FMI 2.0 platform folder -> FMI 3.0 platform tuple.
TUPLES = {"linux64": "x86_64-linux", "win64": "x86_64-windows", "aarch64-linux": "aarch64-linux"}
EXTENSIONS = {"linux64": "so", "win64": "dll", "aarch64-linux": "so"}


def entries(path: Path) -> dict[str, bytes]:
    with zipfile.ZipFile(path) as z:
        return {i.filename: z.read(i) for i in z.infolist()}


def test_the_same_libraries_resources_and_pages_under_fmi3_platform_tuples(fmu_path, fmu3_path):
    two, three = entries(fmu_path), entries(fmu3_path)
    libraries2 = sorted(n for n in two if n.startswith("binaries/"))
    assert libraries2, "the FMI 2.0 FMU has no library"
    expected = {}
    for name in libraries2:
        _, platform, _ = name.split("/")
        expected[f"binaries/{TUPLES[platform]}/VehicleRide.{EXTENSIONS[platform]}"] = two[name]
    libraries3 = {n: b for n, b in three.items() if n.startswith("binaries/")}
    assert sorted(libraries3) == sorted(expected)
    for name, data in expected.items():
        assert libraries3[name] == data, f"{name} differs from the FMI 2.0 FMU's library"
    others2 = {n: b for n, b in two.items() if not n.startswith("binaries/") and n != "modelDescription.xml"}
    others3 = {n: b for n, b in three.items() if not n.startswith("binaries/") and n != "modelDescription.xml"}
    assert "documentation/index.html" in others3
    assert any(n.startswith("resources/") for n in others3)
    assert others3 == others2


def test_the_description_validates_against_the_fmi3_schema(fmu3_path):
    from lxml import etree

    schema = etree.XMLSchema(etree.parse(str(SCHEMA)))
    document = etree.fromstring(entries(fmu3_path)["modelDescription.xml"])
    assert schema.validate(document), str(schema.error_log)
    # The committed file is the packaged one.
    committed = (ROOT / "modelDescription" / "fmi3" / "modelDescription.xml").read_bytes()
    assert entries(fmu3_path)["modelDescription.xml"] == committed


def test_the_same_variables_as_the_fmi2_fmu(fmu_path, fmu3_path):
    import fmpy

    md2 = fmpy.read_model_description(str(fmu_path), validate=False)
    md3 = fmpy.read_model_description(str(fmu3_path), validate=False)
    assert (md3.fmiVersion, md3.modelName, md3.instantiationToken) == ("3.0", md2.modelName, md2.guid)
    time, *rest = md3.modelVariables
    assert (time.name, time.valueReference, time.causality, time.variability) == ("time", 50_000, "independent",
                                                                                 "continuous")
    # Binary variables (the CRG bytes) exist in FMI 3.0 only
    binary = [v.name for v in rest if v.type == "Binary"]
    rest = [v for v in rest if v.type != "Binary"]
    assert binary == ["road.crg.data"]
    assert [v.name for v in rest] == [v.name for v in md2.modelVariables]
    types = {"Real": "Float64", "Integer": "Int32", "Enumeration": "Enumeration", "Boolean": "Boolean",
             "String": "String"}
    offsets = {"Float64": 0, "Int32": 10_000, "Enumeration": 10_000, "Boolean": 20_000, "String": 30_000}
    for v3, v2 in zip(rest, md2.modelVariables):
        assert v3.type == types[v2.type], v2.name
        assert v3.valueReference == offsets[v3.type] + v2.valueReference, v2.name
        assert (v3.causality, v3.variability, v3.initial) == (v2.causality, v2.variability, v2.initial), v2.name
        assert (v3.unit, v3.displayUnit, v3.min, v3.max) == (v2.unit, v2.displayUnit, v2.min, v2.max), v2.name
        assert v3.start == v2.start, v2.name
    de2, de3 = md2.defaultExperiment, md3.defaultExperiment
    assert (de3.startTime, de3.stopTime, de3.stepSize) == (de2.startTime, de2.stopTime, de2.stepSize)
    names3 = {v.valueReference: v.name for v in md3.modelVariables}
    outputs2 = [(u.variable.name, sorted(d.name for d in u.dependencies)) for u in md2.outputs]
    outputs3 = [(u.variable.name, sorted(d.name for d in u.dependencies)) for u in md3.outputs]
    assert outputs3 == outputs2
    assert len(names3) == len(md3.modelVariables), "a value reference is used twice"
