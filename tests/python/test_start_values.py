"""Start values written back, as Simulink's FMU Import block and Dymola's parameter dialogs write them (every
declared start value of a parameter or input, the user's own values among them).

* `road.crg.uStart`: its start value means "the data set's first u", so a CRG file starting at u = 0 drives with
  every start value written back, exactly as when nothing but the file is set.
* `road.roughness` set while `road.class` is not Custom: the class's Gd(n0) is used and one warning message says so
  at fmi2ExitInitializationMode (the call returns fmi2OK); the start value written back says nothing.
* An Enumeration and its Integer twin: the user's choice through either survives the other's start value written
  back after it (or before it); a plain set of either still sets both.
"""

from __future__ import annotations

import numpy as np
import pytest

from slave import FMICallException

OPENCRG = 5  # road.generator / road.generatorCode
CUSTOM = 9  # road.class / road.classCode
U_STEP = 0.5  # m, the handmade file's cross-section spacing
U_END = 40.0  # m
WAVELENGTH = 4.0  # m
AMPLITUDE = 0.01  # m
SPEED = 10.0  # m/s


def wave(u):
    return AMPLITUDE * np.sin(2 * np.pi * u / WAVELENGTH)


def as_read(z):
    """Heights as the file holds them (7 decimals) and the reader stores them (float32)."""
    return np.round(z, 7).astype(np.float32).astype(np.float64)


def write_crg_from_zero(path):
    """A text (LRFI) CRG file whose data start at u = 0: three long sections, all z = wave(u), every 0.5 m."""
    u = np.arange(0.0, U_END + U_STEP / 2, U_STEP)
    lines = ["$CT", "A straight road starting at u = 0 m: z = 0.01 sin(2 pi u / 4 m) m.", "$",
             "$ROAD_CRG", f"REFERENCE_LINE_INCREMENT = {U_STEP}", "LONG_SECTION_V_INCREMENT = 0.5", "$",
             "$KD_Definition", "#:LRFI", "D:long section 1,m", "D:long section 2,m", "D:long section 3,m", "$", "$$$$"]
    lines += ["".join(f"{z:10.7f}" for z in (h, h, h)) for h in wave(u)]
    path.write_text("\n".join(lines) + "\n")
    return path


def declared_start(v):
    if v.type == "Real":
        return float(v.start)
    if v.type in ("Integer", "Enumeration"):
        return int(v.start)
    if v.type == "Boolean":
        return v.start in ("true", "1", True)
    return v.start


def every_start_value(model_description, **mine):
    """Every parameter's and input's declared start value, in the description's order, with the user's own values
    (`mine`, by name) in their place, as an importer that writes all of them sets them."""
    out = {}
    for v in model_description.modelVariables:
        if v.causality in ("parameter", "input") and v.variability != "constant" and v.start is not None:
            out[v.name] = mine.get(v.name, declared_start(v))
    assert set(mine) <= set(out), set(mine) - set(out)
    return out


def warnings_of(s):
    return [m for status, _, m in s.messages if status == 1]


def test_the_declared_start_of_ustart_means_the_first_u(variables):
    """The premise of the trap: the start is no place on any road, and reads back as it was declared."""
    assert float(variables["road.crg.uStart"].start) == -1e30
    assert "-1e30" in variables["road.crg.uStart"].description


def test_a_crg_file_from_u_0_drives_with_every_start_value_written_back(slave, model_description, tmp_path):
    crg = write_crg_from_zero(tmp_path / "from_zero.crg")
    mine = {"road.generator": OPENCRG, "road.generatorCode": OPENCRG, "road.crg.file": str(crg),
            "vehicle.speed": SPEED}
    written_back = slave(every_start_value(model_description, **mine), name="written-back")
    assert written_back.error_messages() == [] and warnings_of(written_back) == []
    assert written_back.get("road.crg.uStart") == 0.0  # the data set's first u
    steps = [0.01] * 200  # 20 m: five waves
    t, rows = written_back.run(steps, ["road.front.height", "vehicle.distance", "body.heave"])
    # the front wheel drives z(0 + distance), linear between cross sections (the heights as the file prints them,
    # to 7 decimals, kept as float32 as the reader keeps them; what is left is the interpolation's rounding)
    grid = np.arange(0.0, U_END + U_STEP / 2, U_STEP)
    want = np.interp(rows[:, 1], grid, as_read(wave(grid)))
    assert np.max(np.abs(rows[:, 0] - want)) < 1e-12, np.max(np.abs(rows[:, 0] - want))
    assert np.ptp(rows[:, 0]) > AMPLITUDE  # the premise: it drove over the waves
    # and exactly as an instance given only the user's values
    only_mine = slave(mine, name="only-mine")
    _, ref = only_mine.run(steps, ["road.front.height", "vehicle.distance", "body.heave"])
    assert np.array_equal(rows.view(np.uint64), ref.view(np.uint64))


def test_a_ustart_set_by_the_user_is_used_and_checked(slave, tmp_path):
    """Any other value is the user's: used (here 10 m along the data), and refused outside the data, as before."""
    crg = write_crg_from_zero(tmp_path / "from_zero.crg")
    s = slave({"road.generator": OPENCRG, "road.crg.file": str(crg), "road.crg.uStart": 10.0,
               "vehicle.speed": SPEED})
    assert s.get("road.crg.uStart") == 10.0
    assert s.get("road.front.height") == pytest.approx(as_read(wave(10.0)), abs=1e-12)
    s = slave(name="at-730", initialize=False)
    with pytest.raises(FMICallException):
        s.initialize({"road.generator": OPENCRG, "road.crg.file": str(crg), "road.crg.uStart": 730.0})
    assert any("road.crg.uStart = 730 m lies outside the data" in m for m in s.error_messages()), s.messages


def test_roughness_with_a_class_is_not_used_and_one_warning_says_so(slave, variables):
    s = slave({"road.class": 3, "road.roughness": 1e-3}, name="class-C")
    (warning,) = warnings_of(s)
    assert "road.roughness = 0.001 m3 is not used" in warning and "road.class = C" in warning, warning
    assert "road.class = Custom" in warning and warning.endswith("."), warning
    assert s.get("road.effectiveRoughness") == 256e-6  # ISO 8608 class C's geometric mean
    # once: the steps after it say nothing more
    s.run([0.01] * 10, ["body.heave"])
    assert len(warnings_of(s)) == 1
    # Custom: the value is used, and nothing is said
    custom = slave({"road.class": CUSTOM, "road.roughness": 1e-3}, name="custom")
    assert warnings_of(custom) == [] and custom.get("road.effectiveRoughness") == 1e-3


def test_roughness_written_back_at_its_start_says_nothing(slave, model_description):
    s = slave(every_start_value(model_description, **{"road.class": 4, "road.classCode": 4}), name="class-D")
    assert warnings_of(s) == [] and s.error_messages() == []
    assert s.get("road.effectiveRoughness") == 1024e-6


# Enumeration/Integer pairs: (Enumeration, Integer twin, a value other than the declared start)
TWINS = [("road.class", "road.classCode", 5), ("road.generator", "road.generatorCode", 3),
         ("road.crg.borderMode", "road.crg.borderModeCode", 3),
         ("tire.enveloping", "tire.envelopingCode", 1)]  # PointContact: a choice other than the TandemCam start


@pytest.mark.parametrize("enumeration, twin, value", TWINS)
@pytest.mark.parametrize("chosen_through", ["enumeration", "twin"])
@pytest.mark.parametrize("order", ["description", "reversed"])
def test_a_twin_written_back_at_its_start_leaves_the_users_choice(slave, model_description, variables,
                                                                  enumeration, twin, value, chosen_through, order):
    chosen = enumeration if chosen_through == "enumeration" else twin
    other = twin if chosen == enumeration else enumeration
    assert value != declared_start(variables[other])  # the premise: the start written back differs from the choice
    values = every_start_value(model_description, **{chosen: value})
    names = list(values) if order == "description" else list(reversed(values))
    assert (names.index(chosen) < names.index(other)) == ((chosen == enumeration) == (order == "description"))
    s = slave({k: values[k] for k in names}, name=f"{chosen}-{order}")
    assert s.error_messages() == []
    assert (s.get(enumeration), s.get(twin)) == (value, value)


@pytest.mark.parametrize("enumeration, twin, value", TWINS)
def test_a_plain_set_of_either_twin_sets_both_and_the_same_variable_can_undo_it(slave, variables,
                                                                                enumeration, twin, value):
    start = declared_start(variables[enumeration])
    for name in (enumeration, twin):
        assert slave({name: value}, name=f"plain-{name}").get(enumeration) == value
        s = slave({name: value, enumeration if name == twin else twin: value}, name=f"both-{name}")
        assert (s.get(enumeration), s.get(twin)) == (value, value)
    # the same variable set back to its start: the start holds
    s = slave(name="twice", initialize=False)
    s.set(enumeration, value)
    s.set(enumeration, start)
    s.initialize({})
    assert (s.get(enumeration), s.get(twin)) == (start, start)
