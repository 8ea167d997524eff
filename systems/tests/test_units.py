"""RoadProfile.fmu and DriveCycle.fmu on their own, through fmpy 0.3.32: validation, the profile played with
VehicleRide's External rule, the drive cycle's exact distance, the resource location (NULL as fmusim passes it)
and broken tables refused with the sentence naming the parameter, its value and the rule."""

from __future__ import annotations

import numpy as np
import pytest

from profiles import CYCLES, PROFILES, cycle_integral, external_height, table

H_UNIT = 1e-3  # the communication step of the runs below, s


@pytest.mark.parametrize("name", ["RoadProfile.fmu", "DriveCycle.fmu", "VehicleRide.fmu"])
def test_fmpy_validates_the_fmu(build, name):
    import fmpy.validation

    assert fmpy.validation.validate_fmu(str(build / name)) == []


def test_road_profile_is_the_csv_under_the_vehicle_rule(build, slave):
    s = slave(build / "RoadProfile.fmu")
    s.start()
    xs, hs = table(PROFILES / "iso8608-class-c.csv")
    assert (s.get("profile.startDistance"), s.get("profile.endDistance")) == (xs[0], xs[-1])
    rng = np.random.default_rng(16)
    # Inside, on the rows, and beyond both ends (the end heights are held).
    x = np.concatenate([rng.uniform(-5.0, 810.0, 3000), xs[::997], [-1.0, 0.0, 800.0, 1e4]])
    got = np.empty_like(x)
    for i, xi in enumerate(x):
        s.set(distance=xi)
        got[i] = s.get("height")
    rule = external_height(xs, hs, x)
    assert np.array_equal(got, rule), np.max(np.abs(got - rule))
    # numpy's own interpolation (another rounding of the same line): within a few ulp of heights ~ 0.05 m.
    assert np.max(np.abs(got - np.interp(x, xs, hs))) < 1e-16
    s.close()


def test_road_profile_string_parameter_picks_another_file(build, slave):
    s = slave(build / "RoadProfile.fmu")
    s.set(**{"profile.file": "bump.csv"})
    s.start()
    assert s.get("profile.file") == "bump.csv"
    xs, hs = table(PROFILES / "bump.csv")
    for x, want in [(10.0, 0.0), (51.0, 0.04), (50.5, 0.02), (300.0, 0.0)]:
        s.set(distance=x)
        assert s.get("height") == pytest.approx(want, abs=1e-7)
    s.close()


def test_null_resource_location_is_one_clear_error_when_the_file_is_needed(build, slave):
    from fmpy.fmi1 import FMICallException

    s = slave(build / "RoadProfile.fmu", resource_location=False)
    s.fmu.setupExperiment(startTime=0.0)
    s.fmu.enterInitializationMode()
    with pytest.raises(FMICallException):
        s.fmu.exitInitializationMode()
    said = [m for m in s.messages if "profile.file" in m]
    assert len(said) == 1, s.messages
    assert 'profile.file = "iso8608-class-c.csv" cannot be read: the importer passed no resource location' in said[0]
    assert "fmuResourceLocation = NULL" in said[0]


def test_broken_and_missing_tables_are_refused_with_the_rule(build, slave, tmp_path):
    from fmpy.fmi1 import FMICallException

    backwards = tmp_path / "backwards.csv"
    backwards.write_text("time,speed\n0,10\n5,12\n4,0\n")
    reverse = tmp_path / "reverse.csv"
    reverse.write_text("0,1\n1,-1\n")
    cases = [
        (str(backwards), f'cycle.file = "{backwards}" is invalid: time must increase strictly', "line 4"),
        ("no-such-cycle.csv", 'cycle.file = "no-such-cycle.csv" cannot be read', "No such file"),
        (str(reverse), f'cycle.file = "{reverse}" is invalid: speeds must be 0 or greater', "-1 m/s at t = 1 s"),
    ]
    for value, sentence, detail in cases:
        s = slave(build / "DriveCycle.fmu")  # fmi2Error leaves an instance in state Error: one each
        with pytest.raises(FMICallException):
            s.set(**{"cycle.file": value})
        said = [m for m in s.messages if "cycle.file" in m]
        assert len(said) == 1 and sentence in said[0] and detail in said[0], s.messages


@pytest.mark.parametrize("cycle", ["braking.csv", "accelerate-cruise-brake.csv"])
def test_drive_cycle_distance_is_the_integral_of_its_table(build, slave, cycle):
    s = slave(build / "DriveCycle.fmu")
    s.start(**{"cycle.file": cycle})
    ts, vs = table(CYCLES / cycle)
    rng = np.random.default_rng(7)
    t = 0.0
    while t < ts[-1] + 2.0:
        h = float(rng.uniform(1e-3, 0.37))  # uneven steps: the distance is exact at any
        s.fmu.doStep(t, h)
        t += h
        assert s.get("speed") == pytest.approx(float(np.interp(t, ts, vs)), abs=1e-12)
        assert s.get("distance") == pytest.approx(cycle_integral(ts, vs, t), abs=1e-10)
    assert s.get("speed") == 0.0  # both cycles end at rest
    s.close()


def test_reset_gives_the_default_profile_and_keeps_the_resource_folder(build, slave):
    s = slave(build / "RoadProfile.fmu")
    s.start(**{"profile.file": "bump.csv"})
    assert s.get("profile.endDistance") == 200.0
    s.fmu.reset()  # back to Instantiated with the defaults; the resource folder is handed to the model again
    s.start()
    assert (s.get("profile.file"), s.get("profile.endDistance")) == ("iso8608-class-c.csv", 800.0)
    s.close()


@pytest.mark.parametrize(
    "fmu, selector, string, shipped",
    [
        ("RoadProfile.fmu", "profile.fileIndex", "profile.file", ["iso8608-class-c.csv", "bump.csv"]),
        ("DriveCycle.fmu", "cycle.fileIndex", "cycle.file", ["accelerate-cruise-brake.csv", "braking.csv", "constant-60kmh.csv"]),
    ],
)
def test_the_integer_selector_and_the_string_parameter_are_one_choice(build, slave, fmu, selector, string, shipped):
    """For masters that drop String bindings: k picks the k-th table in resources/ and the string parameter then
    names it; a name set through the string reads back as its number, any other file (an absolute path) as 0,
    and 0 keeps the string's file; a number past the list is refused, naming the selector, value and bound."""
    from fmpy.fmi1 import FMICallException

    s = slave(build / fmu)
    s.fmu.setupExperiment(startTime=0.0)
    s.fmu.enterInitializationMode()  # where fixed parameters can be both set and read
    assert s.get(selector) == 1 and s.get(string) == shipped[0]  # the defaults, one choice
    for k, name in enumerate(shipped, start=1):
        s.set(**{selector: k})
        assert s.get(string) == name
    s.set(**{string: shipped[0]})
    assert s.get(selector) == 1
    absolute = str((PROFILES if fmu.startswith("Road") else CYCLES) / shipped[-1])
    s.set(**{string: absolute})
    assert s.get(selector) == 0
    s.set(**{selector: 0})
    assert s.get(string) == absolute
    s.fmu.exitInitializationMode()
    s.close()
    bad = slave(build / fmu)
    with pytest.raises(FMICallException):
        bad.set(**{selector: len(shipped) + 1})
    said = [m for m in bad.messages if selector in m]
    # The layer's range check (max = the number of tables, from the description), before the model's own.
    assert len(said) == 1 and f"{selector} = {len(shipped) + 1} is invalid: it is above its max = {len(shipped)}." in said[0], said


def test_the_profile_selector_plays_the_bump(build, slave):
    s = slave(build / "RoadProfile.fmu")
    s.start(**{"profile.fileIndex": 2})
    xs, hs = table(PROFILES / "bump.csv")
    x = np.linspace(-1.0, 210.0, 2111)
    got = np.empty_like(x)
    for i, xi in enumerate(x):
        s.set(distance=xi)
        got[i] = s.get("height")
    assert np.array_equal(got, external_height(xs, hs, x))
    assert s.get("profile.endDistance") == 200.0
    s.close()


def test_road_profile_plays_the_belgian_block_as_vehicle_ride_sees_it(build, slave):
    """profile.source = OpenCRG: RoadProfile.height at VehicleRide's distance is VehicleRide's road.front.height
    with the same file, v (between long sections), uStart and border mode, to the bit, over three 10 m blocks."""
    crg = {"v": 0.755, "uStart": 731.25, "borderMode": 2}
    vehicle = slave(build / "VehicleRide.fmu")
    vehicle.start(**{"road.generator": 5, "vehicle.speed": 11.0, **{f"road.crg.{k}": x for k, x in crg.items()}})
    road = slave(build / "RoadProfile.fmu")
    road.start(**{"profile.source": 2, **{f"crg.{k}": x for k, x in crg.items()}})
    assert road.get("crg.file") == "opencrg/belgian_block.crg" and road.get("crg.fileIndex") == 1
    refs = [vehicle.vr("vehicle.distance"), vehicle.vr("road.front.height")]
    n = 3000
    ride = np.empty((n, 2))
    got = np.empty(n)
    for i in range(n):
        vehicle.fmu.doStep(i * H_UNIT, H_UNIT)
        ride[i] = vehicle.fmu.getReal(refs)
        road.set(distance=ride[i, 0])
        got[i] = road.get("height")
    assert ride[-1, 0] > 30.0  # past two joins of the repeated block
    assert np.array_equal(got, ride[:, 1]), np.max(np.abs(got - ride[:, 1]))
    assert np.ptp(got) > 0.01
    # the span of the data as distances from uStart
    assert (road.get("profile.startDistance"), road.get("profile.endDistance")) == (-1.25, 8.75)



def test_road_profile_ships_the_belgian_block_with_its_licence(build):
    import zipfile

    from profiles import ROOT

    with zipfile.ZipFile(build / "RoadProfile.fmu") as z:
        for name in ("belgian_block.crg", "LICENSE", "NOTICE-OpenCRG.txt"):
            assert z.read(f"resources/opencrg/{name}") == (ROOT / "resources" / "opencrg" / name).read_bytes(), name
        assert {"resources/iso8608-class-c.csv", "resources/bump.csv"} <= set(z.namelist())


def test_null_resource_location_refuses_the_shipped_crg_name_with_one_sentence(build, slave):
    from fmpy.fmi1 import FMICallException

    s = slave(build / "RoadProfile.fmu", resource_location=False)
    s.fmu.setupExperiment(startTime=0.0)
    s.set(**{"profile.sourceCode": 2})
    s.fmu.enterInitializationMode()
    with pytest.raises(FMICallException):
        s.fmu.exitInitializationMode()
    said = [m for m in s.messages if "crg.file" in m]
    assert len(said) == 1, s.messages
    assert ('crg.file = "opencrg/belgian_block.crg" names a file in the FMU\'s resources folder, but there is none: '
            "the importer passed no resource location (fmuResourceLocation = NULL); give an absolute path instead.") in said[0]
