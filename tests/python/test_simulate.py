"""Time stepping: communication-step independence, seeds, varying speed (low-level FMU2Slave loops)."""

from __future__ import annotations

import itertools

import numpy as np
import pytest

import analytic as an
from checks import assert_finite, lacking, rms

T_END = 8.0


def _steps_fixed(h, t_end=T_END):
    n = int(round(t_end / h))
    return [h] * n


def _steps_varying(t_end=T_END, pattern=(0.001, 0.0037, 0.0004, 0.010, 0.0022)):
    steps, t = [], 0.0
    for h in itertools.cycle(pattern):
        if t + h > t_end + 1e-12:
            break
        steps.append(h)
        t += h
    return steps


@pytest.fixture(scope="module")
def runs(unzipdir, model_description):
    """Default parameters (engine on, Spectral road, 60 km/h), different communication step sequences."""
    from slave import Slave

    names = [v.name for v in model_description.modelVariables if v.causality == "output" and v.type == "Real"]
    out = {}
    for label, steps in [("1ms", _steps_fixed(0.001)), ("10ms", _steps_fixed(0.010)),
                         ("7.3ms", _steps_fixed(0.0073)), ("varying", _steps_varying())]:
        s = Slave(unzipdir, model_description, name=label)
        try:
            if label == "varying" and not model_description.coSimulation.canHandleVariableCommunicationStepSize:
                out[label] = None
                continue
            s.initialize({})
            out[label] = s.run(steps, names)
        finally:
            s.free()
    return names, out


@pytest.mark.parametrize("other", ["10ms", "7.3ms", "varying"])
def test_communication_step_independence(runs, other):
    """At constant speed the result does not depend on how the run is cut into communication steps: outputs at
    shared time points agree within 1e-9 of each signal's RMS."""
    names, out = runs
    if out[other] is None:
        lacking("the FMU does not declare canHandleVariableCommunicationStepSize")
    t_ref, y_ref = out["1ms"]
    t, y = out[other]
    # shared points: times of the other grid that are (to rounding) multiples of 1 ms
    idx_ref = np.rint(t / 0.001).astype(int)
    shared = np.isclose(t, idx_ref * 0.001, rtol=0, atol=1e-9) & (idx_ref < len(t_ref))
    assert shared.sum() >= 10, f"only {shared.sum()} shared time points"
    assert np.allclose(t_ref[idx_ref[shared]], t[shared], rtol=0, atol=1e-9)
    a = y_ref[idx_ref[shared]]
    b = y[shared]
    scale = np.maximum(np.sqrt(np.mean(y_ref**2, axis=0)), 1e-300)
    dev = np.max(np.abs(a - b), axis=0) / scale
    worst = {names[i]: float(dev[i]) for i in np.argsort(dev)[::-1][:5]}
    assert np.all(dev <= 1e-9), f"1 ms vs {other} at {shared.sum()} shared points, worst |Δ|/RMS: {worst}"


def test_same_seed_identical_other_seed_differs(simulate, real_outputs):
    kw = dict(stop_time=5.0, output_interval=0.01)
    a = simulate({"road.seed": 1}, **kw)
    b = simulate({"road.seed": 1}, **kw)
    c = simulate({"road.seed": 2}, **kw)
    for n in real_outputs:
        assert np.array_equal(a[n], b[n]), f"{n}: same seed is not bit-identical"
    assert not np.array_equal(a["road.front.height"], c["road.front.height"])
    # and genuinely different, not a shifted copy: correlation of the two roads is low
    r = np.corrcoef(a["road.front.height"], c["road.front.height"])[0, 1]
    assert abs(r) < 0.9
    assert_finite(c, real_outputs)


def test_speed_change_mid_run(slave, real_outputs):
    """Speed set between steps: vehicle.distance is the exact integral of the speed; the rear wheel sees at time t
    the height the front wheel saw where the distance was one wheelbase less (interpolated in distance)."""
    h = 0.001
    profile = [(0.0, 16.6667), (1.0, 5.0), (2.0, 25.0), (3.0, 0.0), (3.3, 10.0), (4.0, 2.0), (4.6, 30.0)]
    t_end = 5.5

    def speed_at(t):
        v = profile[0][1]
        for t0, vv in profile:
            if t >= t0 - 1e-12:
                v = vv
        return v

    s = slave({"engine.unbalance": 0.0})
    names = ["vehicle.distance", "road.front.height", "road.rear.height"] + [
        n for n in real_outputs if n not in ("vehicle.distance", "road.front.height", "road.rear.height")]
    speeds = []

    def inputs(sl, k):
        v = speed_at(k * h)
        speeds.append(v)
        sl.set("vehicle.speed", v)

    t, y = s.run([h] * int(round(t_end / h)), names, inputs)
    assert np.all(np.isfinite(y)), "non-finite outputs"
    X, qf, qr = y[:, 0], y[:, 1], y[:, 2]
    X_exact = np.concatenate([[0.0], np.cumsum(np.array(speeds) * h)])
    err = np.max(np.abs(X - X_exact))
    assert err <= 1e-9, f"vehicle.distance differs from ∫v dt by {err:.3e} m"

    L = an.Vehicle().L
    # front height as a function of distance (drop standstill duplicates)
    keep = np.concatenate([[True], np.diff(X) > 1e-12])
    xs, qs = X[keep], qf[keep]
    target = X - L
    ok = target >= xs[0]
    expected = np.interp(target[ok], xs, qs)
    # linear-interpolation error of the sampled front record: ≤ Δx²/8 · max|q''| ≈ max|Δ²q|/8 per interval; allow the
    # FMU's own distance buffer a comparable error, so 1 × max|Δ²q| (+ rounding)
    d2 = np.abs(np.diff(qs, 2))
    tol = d2.max() + 1e-12
    dev = np.abs(qr[ok] - expected)
    i = int(dev.argmax())
    assert dev.max() <= tol, (f"road.rear.height(t) != road.front.height at X(t) − L: max |Δ| {dev.max():.3e} m "
                              f"(tolerance {tol:.3e}) at t = {t[ok][i]:.3f} s")
    assert ok.sum() > 0.8 * len(t)
