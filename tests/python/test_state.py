"""FMU state (get/set, serialize/deserialize), reset, and two instances in one process: all bit-identical."""

from __future__ import annotations

import numpy as np
import pytest

from checks import require_capability

H = 0.002
N1 = 500  # t1 = 1 s
N2 = 750  # t2 - t1 = 1.5 s
START = {"road.seed": 7}


@pytest.fixture(scope="module")
def names(model_description):
    return [v.name for v in model_description.modelVariables if v.causality == "output" and v.type == "Real"]


def _need(model_description, flag):
    require_capability(model_description, flag)


def _assert_identical(a, b, names, what):
    ta, ya = a
    tb, yb = b
    assert np.array_equal(ta, tb)
    if not np.array_equal(ya, yb):
        diff = np.max(np.abs(ya - yb), axis=0)
        bad = {names[i]: float(diff[i]) for i in np.flatnonzero(diff)[:6]}
        pytest.fail(f"{what}: not bit-identical, max |Δ| per output: {bad}")


def test_get_set_fmu_state(slave, names, model_description):
    _need(model_description, "canGetAndSetFMUstate")
    s = slave(START)
    s.run([H] * N1, names)
    state = s.fmu.getFMUstate()
    t1 = s.time
    first = s.run([H] * N2, names)
    s.fmu.setFMUstate(state)
    s.time = t1
    again = s.run([H] * N2, names)
    _assert_identical(first, again, names, "rerun after setFMUstate")
    s.fmu.freeFMUstate(state)


def test_state_includes_tunable_parameters(slave, names, model_description):
    """A tunable parameter changed after the save is restored with the state (FMI 2: the state holds all values)."""
    _need(model_description, "canGetAndSetFMUstate")
    s = slave(START)
    s.run([H] * N1, names)
    state = s.fmu.getFMUstate()
    t1 = s.time
    first = s.run([H] * N2, names)
    s.fmu.setFMUstate(state)
    s.time = t1
    s.set("suspension.front.damping", 1000.0)
    s.step(H)
    s.fmu.setFMUstate(state)
    s.time = t1
    assert s.get("suspension.front.damping") == 3400.0
    again = s.run([H] * N2, names)
    _assert_identical(first, again, names, "rerun after changing parameters and setFMUstate")
    s.fmu.freeFMUstate(state)


def test_serialize_into_fresh_instance(slave, names, model_description):
    _need(model_description, "canSerializeFMUstate")
    s = slave(START, name="a")
    s.run([H] * N1, names)
    state = s.fmu.getFMUstate()
    blob = s.fmu.serializeFMUstate(state)
    assert isinstance(blob, bytes) and len(blob) > 0
    t1 = s.time
    first = s.run([H] * N2, names)

    # same instance, deserialized
    st2 = s.fmu.deSerializeFMUstate(blob)
    s.fmu.setFMUstate(st2)
    s.time = t1
    again = s.run([H] * N2, names)
    _assert_identical(first, again, names, "rerun after deSerializeFMUstate (same instance)")

    # fresh instance with default start values: the state carries the seed and everything else
    f = slave({}, name="b")
    st3 = f.fmu.deSerializeFMUstate(blob)
    f.fmu.setFMUstate(st3)
    f.time = t1
    fresh = f.run([H] * N2, names)
    _assert_identical(first, fresh, names, "fresh instance after deSerializeFMUstate")
    for st, owner in [(state, s), (st2, s), (st3, f)]:
        owner.fmu.freeFMUstate(st)


def test_corrupt_serialized_state_is_rejected(slave, model_description):
    _need(model_description, "canSerializeFMUstate")
    from slave import FMICallException

    s = slave(START)
    s.run([H] * 10, ["body.heave"])
    state = s.fmu.getFMUstate()
    blob = bytearray(s.fmu.serializeFMUstate(state))
    blob[len(blob) // 2] ^= 0xFF
    f = slave({}, name="victim")
    with pytest.raises(FMICallException) as e:
        f.fmu.deSerializeFMUstate(bytes(blob))
    assert e.value.status >= 3
    s.fmu.freeFMUstate(state)


def test_reset_reruns_identically(slave, names):
    s = slave(START)
    first = s.run([H] * N2, names)
    s.reset()
    s.initialize(START)
    again = s.run([H] * N2, names)
    _assert_identical(first, again, names, "run after reset()")


def test_two_instances_alternating(slave, names):
    """Two instances (different seeds) on the same shared library, stepped alternately, give the results of each
    run alone: no shared global state."""
    alone = {}
    for seed in (1, 2):
        s = slave({"road.seed": seed}, name=f"alone{seed}")
        alone[seed] = s.run([H] * N2, names)
        s.free()
    a = slave({"road.seed": 1}, name="A")
    b = slave({"road.seed": 2}, name="B")
    vrs = [a.vr(n) for n in names]
    ta, tb = [a.time], [b.time]
    ya, yb = [a.fmu.getReal(vrs)], [b.fmu.getReal(vrs)]
    for _ in range(N2):
        a.step(H)
        ya.append(a.fmu.getReal(vrs))
        ta.append(a.time)
        b.step(H)
        yb.append(b.fmu.getReal(vrs))
        tb.append(b.time)
    _assert_identical(alone[1], (np.array(ta), np.array(ya)), names, "instance A stepped alternately")
    _assert_identical(alone[2], (np.array(tb), np.array(yb)), names, "instance B stepped alternately")
    assert not np.array_equal(np.array(ya), np.array(yb))
