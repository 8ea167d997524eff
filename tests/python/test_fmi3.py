"""The FMI 3.0 FMUs through fmpy's FMI 3.0 path (fmpy 0.3.32): build/fmi3/VehicleRide.fmu and
build/fmi3/Oscillator.fmu as ./fmu-build writes them beside the FMI 2.0 ones (VEHICLE_RIDE_FMU3 and OSCILLATOR_FMU3
override; conftest.py).

fmpy's validation first; then `simulate_fmu` of the default experiment through both standards, every output equal
bit for bit (one library computes both); the Oscillator against its closed form; then a low-level `FMU3Slave`:
FMU states got, set and serialized into a second instance, fmi3Reset against a new instance, early return on a rough
road, and the String and Binary parameters of the OpenCRG road. The illegal calls are in test_fmi3_abuse.py.
"""

from __future__ import annotations

import importlib.util

import numpy as np
import pytest

from checks import ROOT
from damaged_crg import truncated

CLASS_E = 5  # ISO 8608 class E (RoadClass item 5): at 80 km/h tyres lift off and stops are hit
OPENCRG = 5  # RoadGenerator item 5
SPEED = 80.0 / 3.6


# --- validation ---------------------------------------------------------------------------------------------------


@pytest.mark.parametrize("which", ["fmu3_path", "oscillator3_path"])
def test_fmpy_validates_the_fmi3_fmu(which, request):
    import fmpy
    import fmpy.validation

    path = str(request.getfixturevalue(which))
    assert fmpy.validation.validate_fmu(path) == []
    md = fmpy.read_model_description(path)
    assert md.fmiVersion == "3.0" and md.coSimulation is not None and md.modelExchange is None


# --- simulate_fmu: the numbers of FMI 2.0 -------------------------------------------------------------------------


@pytest.mark.parametrize("interval", [0.001, 0.0137])
def test_simulate_fmu_equals_the_fmi2_run_bit_for_bit(interval, fmu_path, fmu3_path):
    """The default experiment (60 s) at fmpy's communication points k * interval, every output recorded."""
    import fmpy

    two = fmpy.simulate_fmu(str(fmu_path), fmi_type="CoSimulation", output_interval=interval)
    three = fmpy.simulate_fmu(str(fmu3_path), fmi_type="CoSimulation", output_interval=interval)
    # fmpy orders the columns by type, and the types' order differs between the standards.
    assert sorted(three.dtype.names) == sorted(two.dtype.names) and len(two.dtype.names) > 50
    assert len(three) == len(two) and two["time"][-1] == pytest.approx(60.0, abs=interval)
    for name in two.dtype.names:
        a, b = np.asarray(two[name]), np.asarray(three[name])
        if a.dtype != b.dtype:  # an Enumeration: fmi2 Integer (int32), fmi3 Int64
            assert a.dtype.kind == b.dtype.kind == "i", (name, a.dtype, b.dtype)
            a, b = a.astype(np.int64), b.astype(np.int64)
        assert a.tobytes() == b.tobytes(), f"{name} differs, first at row {int(np.argmax(a != b))}"
    assert np.ptp(two["body.heave"]) > 1e-3, "the default experiment does not move the body"


def _oscillator_closed_form():
    """fmus/oscillator/tests/test_fmpy.py's closed form (the 2.0 FMU's test), loaded from its file."""
    path = ROOT / "fmus" / "oscillator" / "tests" / "test_fmpy.py"
    spec = importlib.util.spec_from_file_location("oscillator_fmi2_tests", path)
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module.closed_form


def test_the_fmi3_oscillator_is_the_closed_form(oscillator_path, oscillator3_path):
    import fmpy

    p = {"mass": 0.5, "stiffness": 200.0, "damping": 1.5, "x0": -0.02, "v0": 0.3, "force": 4.0}
    kw = dict(start_values=p, stop_time=3.0, output_interval=0.01, output=["x", "v", "a"])
    three = fmpy.simulate_fmu(str(oscillator3_path), **kw)
    closed_form = _oscillator_closed_form()  # (t, m, k, c, x0, v0, f)
    exact = closed_form(three["time"], *(p[k] for k in ("mass", "stiffness", "damping", "x0", "v0", "force")))
    # The FMU steps exactly: only rounding separates the two (amplitude ~0.03 m, 300 steps of ~1e-17 m each).
    assert len(three) == 301 and np.max(np.abs(three["x"] - exact)) < 1e-13
    newton = (p["force"] - p["damping"] * three["v"] - p["stiffness"] * three["x"]) / p["mass"]
    assert np.array_equal(three["a"], newton)
    two = fmpy.simulate_fmu(str(oscillator_path), **kw)
    for name in ("time", "x", "v", "a"):
        assert three[name].tobytes() == two[name].tobytes(), name


# --- FMU states, Reset ----------------------------------------------------------------------------------------------


def _steps(s, n: int, h: float = 0.01):
    for _ in range(n):
        s.step(h)


def test_fmu_state_round_trip_and_serialization_repeat_the_run(slave3):
    s = slave3()
    s.initialize({"road.class": CLASS_E}, speed=SPEED)
    _steps(s, 50)
    state = s.fmu.getFMUState()
    data = s.fmu.serializeFMUState(state)
    mark = s.time
    _steps(s, 50)
    first = s.outputs()
    s.fmu.setFMUState(state)
    s.time = mark
    _steps(s, 50)
    assert s.outputs() == first
    # A second instance, left on the default road, takes the serialized bytes and continues identically.
    other = slave3(name="other")
    other.initialize()
    restored = other.fmu.deserializeFMUState(data)
    other.fmu.setFMUState(restored)
    other.time = mark
    _steps(other, 50)
    assert other.outputs() == first
    other.fmu.freeFMUState(restored)
    s.fmu.freeFMUState(state)


def test_a_serialized_state_moves_between_the_standards(slave3, slave, float_outputs3):
    """The library stores an FMI 3.0 state as the FMI 2.0 state it equals: bytes serialized through fmi3 restore
    through fmi2DeSerializeFMUstate (and back), and both continue bit for bit."""
    three = slave3()
    three.initialize({"road.class": CLASS_E}, speed=SPEED)
    _steps(three, 50)
    data3 = three.fmu.serializeFMUState(three.fmu.getFMUState())
    mark = three.time
    two = slave()
    state2 = two.fmu.deSerializeFMUstate(data3)
    two.fmu.setFMUstate(state2)
    two.time = mark
    data2 = two.fmu.serializeFMUstate(state2)
    _steps(three, 50)
    two.run([0.01] * 50, [])
    assert two.reals(float_outputs3).tobytes() == three.floats(float_outputs3).tobytes()
    back = slave3(name="back")
    back.fmu.setFMUState(back.fmu.deserializeFMUState(data2))
    back.time = mark
    _steps(back, 50)
    assert back.outputs() == three.outputs()


def test_reset_gives_the_run_of_a_new_instance(slave3):
    """fmi3Reset restores the start values too: a class E run, Reset, then the default road equals a new instance's
    default road; a second Reset and class E again repeats the first run."""
    s = slave3()
    s.initialize({"road.class": CLASS_E}, speed=SPEED)
    _steps(s, 30)
    rough = s.outputs()
    s.fmu.reset()
    s.initialize()
    _steps(s, 30)
    fresh = slave3(name="fresh")
    fresh.initialize()
    _steps(fresh, 30)
    default = fresh.outputs()
    assert s.outputs() == default
    assert rough != default
    s.fmu.reset()
    s.initialize({"road.class": CLASS_E}, speed=SPEED)
    _steps(s, 30)
    assert s.outputs() == rough


# --- early return -------------------------------------------------------------------------------------------------


def _logged_event_times(messages) -> list[float]:
    """The located events a run logs ("t = … s: the front tyre left the road."), printed as shortest round trip."""
    times = []
    for _, category, m in messages:
        head, sep, _ = m.partition(" s: ")
        if category == "logEvents" and sep and head.startswith("t = "):
            times.append(float(head[4:]))
    return times


def _run_to(s, stop: float, h: float, each_step=None) -> list[float]:
    """Steps of h (the last one shorter) to `stop`, each from the last lastSuccessfulTime; the early returns.
    `each_step(start, end)` runs after every step."""
    returns = []
    while stop - s.time > 1e-9:
        start = s.time
        event, terminate, early, last = s.step(min(h, stop - start))
        assert not event and not terminate
        if early:
            assert start < last < start + h, (start, last)
            returns.append(last)
        else:
            assert last == pytest.approx(start + min(h, stop - start), abs=1e-12)
        if each_step is not None:
            each_step(start, last)
        assert len(returns) < 10_000
    return returns


def test_early_return_at_the_logged_events_with_the_fmi2_values_there(slave3, slave, float_outputs3):
    """Class E at 80 km/h in 0.1 s steps: each early return lies inside its step at an event a run without early
    return logs, the outputs there are those of the FMI 2.0 FMU stepped to the same times (bit for bit), and the
    run goes on from each lastSuccessfulTime to the stop."""
    stop, h = 10.0, 0.1
    early = slave3(name="early", early_return=True)
    early.initialize({"road.class": CLASS_E}, speed=SPEED, stop_time=stop)
    two = slave({"road.class": CLASS_E}, initialize=False)
    two.initialize({"road.class": CLASS_E}, stop_time=stop, inputs={"vehicle.speed": SPEED})

    def same_as_fmi2(start, end):
        two.fmu.doStep(currentCommunicationPoint=start, communicationStepSize=end - start)
        assert early.floats(float_outputs3).tobytes() == two.reals(float_outputs3).tobytes(), f"at t = {end} s"

    returns = _run_to(early, stop, h, same_as_fmi2)
    plain = slave3(name="plain")
    plain.initialize({"road.class": CLASS_E}, speed=SPEED, stop_time=stop)
    assert _run_to(plain, stop, h) == []
    events = _logged_event_times(plain.messages)
    print(f"\n{len(returns)} early returns, {len(events)} logged events in 10 s")
    assert len(returns) > 5, f"class E at 80 km/h has events: {returns}"
    for t in returns:
        assert min(abs(t - e) for e in events) <= 1e-9 * t, f"the early return at {t} s is no logged event"
    print(f"{len(set(returns) & set(events))} of them at exactly the logged time")
    # Every logged event was returned at, unless it falls on a step's end, where no return is needed.
    missed = [e for e in events if min(abs(e - r) for r in returns) > 1e-9 * e and abs(e / h - round(e / h)) > 1e-6]
    assert missed == []
    assert early.time == pytest.approx(stop, abs=1e-9)


def test_simulate_fmu_with_early_return_adds_rows_at_the_logged_events(fmu3_path):
    """fmpy's own loop with early_return_allowed: a row at each early return besides the rows at k * 0.1 s, each
    extra time an event the run without early return logs; the rows at k * 0.1 s are that run's, to rounding (a
    step split at an event sums in another order: 1e-10 of each output's largest magnitude, where 1e-11 is seen)."""
    import fmpy

    messages = []

    def log(env, status, category, message):
        messages.append((int(status), category.decode(), message.decode()))

    kw = dict(fmi_type="CoSimulation", start_values={"road.class": CLASS_E, "vehicle.speed": SPEED}, stop_time=10.0,
              output_interval=0.1)
    plain = fmpy.simulate_fmu(str(fmu3_path), debug_logging=True, logger=log, **kw)
    early = fmpy.simulate_fmu(str(fmu3_path), early_return_allowed=True, **kw)
    events = _logged_event_times(messages)
    regular = np.isin(early["time"], plain["time"])
    assert len(plain) == 101 and regular.sum() == len(plain)
    extra = early["time"][~regular]
    print(f"\n{len(extra)} rows at early returns, {len(events)} logged events")
    assert len(extra) > 5
    for t in extra:
        assert min(abs(t - e) for e in events) <= 1e-9 * t, f"the row at {t} s is no logged event"
    for name in plain.dtype.names:
        a, b = early[name][regular].astype(float), plain[name].astype(float)
        assert np.max(np.abs(a - b)) <= 1e-10 * np.max(np.abs(b)), name


# --- String and Binary: the OpenCRG road by name and by bytes -----------------------------------------------------


def test_string_and_binary_parameters_read_back_what_was_set(slave3, unzipdir3):
    s = slave3()
    file_vr, data_vr = s.vr("road.crg.file"), s.vr("road.crg.data")
    path = str(unzipdir3 / "resources" / "opencrg" / "belgian_block.crg")
    data = (unzipdir3 / "resources" / "opencrg" / "belgian_block.crg").read_bytes()
    s.fmu.enterInitializationMode(startTime=0.0)
    assert s.fmu.getString([file_vr]) == [""] and s.fmu.getBinary([data_vr]) == [b""]
    s.fmu.setString([file_vr], [path])
    s.fmu.setBinary([data_vr], [data])
    assert s.fmu.getString([file_vr]) == [path]
    assert s.fmu.getBinary([data_vr]) == [data]
    assert s.errors_since(0) == []


def test_the_bytes_of_a_crg_file_drive_the_run_of_its_path(slave3, unzipdir3, float_outputs3, tmp_path):
    """road.crg.data beats road.crg.file: the Belgian block's bytes with road.crg.file naming a file that does not
    exist run as road.crg.file = the block's absolute path, every output bit for bit."""
    crg = unzipdir3 / "resources" / "opencrg" / "belgian_block.crg"
    by_path = slave3(name="path")
    by_path.initialize({"road.generator": OPENCRG, "road.crg.file": str(crg)})
    by_data = slave3(name="data")
    by_data.initialize({"road.generator": OPENCRG, "road.crg.file": str(tmp_path / "absent.crg"),
                        "road.crg.data": crg.read_bytes()})
    heights = []
    for _ in range(200):
        by_path.step(0.01)
        by_data.step(0.01)
        a, b = by_path.floats(float_outputs3), by_data.floats(float_outputs3)
        assert a.tobytes() == b.tobytes(), f"the runs differ at t = {by_path.time} s"
        heights.append(by_path.floats(["road.front.height"])[0])
    assert np.ptp(heights) > 1e-3, "the Belgian block's cobbles are centimetres high"


def test_damaged_crg_bytes_are_refused_naming_road_crg_data(slave3, unzipdir3):
    from slave3 import ERROR, FMICallException

    s = slave3()
    damaged = truncated((unzipdir3 / "resources" / "opencrg" / "belgian_block.crg").read_bytes())
    s.set("road.generator", OPENCRG)
    s.set("road.crg.data", damaged)
    s.fmu.enterInitializationMode(startTime=0.0)
    with pytest.raises(FMICallException) as info:
        s.fmu.exitInitializationMode()
    assert info.value.status == ERROR
    (error,) = s.errors_since(0)
    assert error.startswith("fmi3ExitInitializationMode") and "road.crg.data" in error, error
