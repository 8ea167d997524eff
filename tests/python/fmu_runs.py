"""Driving the FMU for the piecewise-model tests (contact, stops, damper curves): External road fed with its
first-order hold, runs recorded at fixed steps, event times bracketed by saving and restoring the FMU state."""

from __future__ import annotations

import numpy as np
import pytest

EXTERNAL = 4
LINEAR = {"tire.unilateralContact": False, "suspension.stops": False}


def require(variables, *names):
    """Skip (with the reason) when the FMU under test does not have these variables yet."""
    missing = [n for n in names if n not in variables]
    if missing:
        pytest.skip(f"FMU has no {', '.join(missing)}")


def only_known(variables, values):
    """Start values restricted to variables the FMU has (the linear switches are absent on a linear-only FMU,
    which is then exactly the linear model)."""
    return {k: v for k, v in values.items() if k in variables}


def record(s, names):
    return np.array(s.fmu.getReal([s.vars[n].valueReference for n in names]))


def run_external(s, profile, speed, h, n_steps, names, extra=None):
    """Feed road.heightInput = profile(v t_k) at every communication point t_k = k h with its derivative (the slope
    to the next sample), so the FMU's front road is the straight line between samples (first-order hold). Returns
    (t, values[n + 1, len(names)]), sampled at t_k. `extra(s, k)` may read more after each step."""
    vr = s.vars["road.heightInput"].valueReference
    t = [s.time]
    rows = [record(s, names)]
    for k in range(n_steps):
        q0, q1 = profile(speed * k * h), profile(speed * (k + 1) * h)
        s.set("road.heightInput", q0)
        s.fmu.setRealInputDerivatives([vr], [1], [(q1 - q0) / h])
        s.step(h)
        t.append(s.time)
        rows.append(record(s, names))
        if extra is not None:
            extra(s, k)
    return np.array(t), np.array(rows)


def status_steps(s, h, n):
    """n doSteps through fmi2DoStep itself, returning each status (fmpy's doStep drops it)."""
    st = []
    for _ in range(n):
        st.append(int(s.fmu.fmi2DoStep(s.fmu.component, s.time, h, 1)))
        s.time += h
    return st


def bracket_event(s, t_before, h, changed, tol=1e-7):
    """The instant in (t_before, t_before + h] at which `changed(s)` (read after a step) first becomes true, by
    bisection on sub-steps from a saved FMU state (the FMU takes communication points inside its grid cells).
    Leaves the FMU at t_before + h, as found."""
    state = s.fmu.getFMUstate()
    lo, hi = 0.0, h
    while hi - lo > tol:
        mid = 0.5 * (lo + hi)
        s.fmu.setFMUstate(state)
        s.time = t_before
        s.step(mid)
        if changed(s):
            hi = mid
        else:
            lo = mid
    s.fmu.setFMUstate(state)
    s.time = t_before
    s.step(h)
    s.fmu.freeFMUstate(state)
    return t_before + 0.5 * (lo + hi)
