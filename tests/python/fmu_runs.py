"""Driving the FMU for the piecewise-model tests (contact, stops, damper curves): External road fed with its
first-order hold, runs recorded at fixed steps, event times bracketed by saving and restoring the FMU state."""

from __future__ import annotations

import numpy as np

from checks import require_variables

EXTERNAL = 4
LINEAR = {"tire.unilateralContact": False, "suspension.stops": False}


def require(variables, *names):
    """Fail naming the variables the FMU under test lacks (skip only for an external FMU, see checks.py)."""
    require_variables(variables, *names)


def only_known(variables, values):
    """Start values restricted to variables the FMU has (the linear switches are absent on a linear-only FMU,
    which is then exactly the linear model)."""
    return {k: v for k, v in values.items() if k in variables}


def record(s, names):
    return np.array(s.fmu.getReal([s.vars[n].valueReference for n in names]))


def run_external(s, profile, speed, h, n_steps, names, substeps=1, extra=None):
    """Feed road.heightInput = profile(v t_k) at every grid point t_k = k h with its derivative (the slope to the
    next sample), so the FMU's front road is the straight line between samples (first-order hold). Each cell is
    cut into `substeps` communication steps (the input ramps on between them). Returns (t, values[:, names]),
    sampled at every communication point; `extra(s)` is called at each of them (also at the start)."""
    vr = s.vars["road.heightInput"].valueReference
    t_start = s.time
    t = [s.time]
    rows = [record(s, names)]
    if extra is not None:
        extra(s)
    for k in range(n_steps):
        q0, q1 = profile(speed * k * h), profile(speed * (k + 1) * h)
        s.set("road.heightInput", q0)
        s.fmu.setRealInputDerivatives([vr], [1], [(q1 - q0) / h])
        for j in range(substeps):
            s.step(h / substeps)
            if j == substeps - 1:
                s.time = t_start + (k + 1) * h  # t0 + n h, not an accumulated sum
            t.append(s.time)
            rows.append(record(s, names))
            if extra is not None:
                extra(s)
    return np.array(t), np.array(rows)


def status_steps(s, h, n):
    """n doSteps through fmi2DoStep itself, returning each status (fmpy's doStep drops it)."""
    st = []
    for _ in range(n):
        st.append(int(s.fmu.fmi2DoStep(s.fmu.component, s.time, h, 1)))
        s.time += h
    return st


def bracket_event(s, state, t_before, h, changed, tol=1e-8):
    """The instant in (t_before, t_before + h] at which `changed(s)` (read after a step) first becomes true, by
    bisection on sub-steps from `state` (saved at t_before; the FMU takes communication points inside its grid
    cells). Leaves the FMU at t_before + h, as found."""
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
    return t_before + 0.5 * (lo + hi)


# --- switches seen through the FMU's outputs ------------------------------------------------------------------------

CONTACT_FLAGS = ("tire.front.inContact", "tire.rear.inContact")
STOP_FORCES = ("suspension.front.stopForce", "suspension.rear.stopForce")
AXLES = ("front", "rear")


def indicators(s):
    """(front in contact, rear in contact, sign of front stop force, sign of rear stop force)."""
    return tuple(s.get(n) for n in CONTACT_FLAGS) + tuple(int(np.sign(s.get(n))) for n in STOP_FORCES)


def switch_kind(index, before, after):
    if index < 2:
        return "lift-off" if before and not after else "touch-down"
    if before == 0:
        return "bump stop" if after > 0 else "rebound stop"
    return "bump release" if before > 0 else "rebound release"


def run_with_switches(s, h, n_steps, names, set_inputs=None, tol=1e-8):
    """Step n times by h recording `names` (Real) after each step; every change of a contact flag or of a stop
    force's sign inside a step is located by bisection from the FMU state saved before that step (the inputs set
    for the step are part of that state). Returns (t, values, switches [(t, kind, axle)], flags per point)."""
    t, rows, flags, switches = [s.time], [record(s, names)], [indicators(s)], []
    for k in range(n_steps):
        if set_inputs is not None:
            set_inputs(s, k)
        before = indicators(s)
        state = s.fmu.getFMUstate()
        t0 = s.time
        s.step(h)
        after = indicators(s)
        for i in range(4):
            if after[i] != before[i]:
                te = bracket_event(s, state, t0, h, lambda sl, i=i, b=before[i]: indicators(sl)[i] != b, tol)
                switches.append((te, switch_kind(i, before[i], after[i]), AXLES[i % 2]))
        s.fmu.freeFMUstate(state)
        t.append(s.time)
        rows.append(record(s, names))
        flags.append(after)
    switches.sort()
    return np.array(t), np.array(rows), switches, np.array(flags, float)


def external_inputs(profile, speed, h):
    """set_inputs(s, k) for `run_with_switches`: the first-order hold of profile(v t) on the grid t_k = k h."""

    def set_inputs(s, k):
        q0, q1 = profile(speed * k * h), profile(speed * (k + 1) * h)
        s.set("road.heightInput", q0)
        s.fmu.setRealInputDerivatives([s.vars["road.heightInput"].valueReference], [1], [(q1 - q0) / h])

    return set_inputs


def state_from_outputs(s):
    """The 10 mechanical states [q; q̇] read through outputs (positions, body velocities) and the exact first
    output derivatives (engine and axle velocities, which are not outputs)."""
    q = [s.get(n) for n in ("body.heave", "body.pitch", "engine.heave", "axle.front.heave", "axle.rear.heave")]
    vrs = [s.vars[n].valueReference for n in ("engine.heave", "axle.front.heave", "axle.rear.heave")]
    ve, vf, vr = s.fmu.getRealOutputDerivatives(vrs, [1, 1, 1])
    return np.array(q + [s.get("body.heaveVelocity"), s.get("body.pitchRate"), ve, vf, vr])


def compare(t, y, names, ref, rel_tol, skip=()):
    """{name: description} of outputs whose max |FMU − reference| exceeds rel_tol × the reference's peak, and
    {name: measured max relative deviation} for all compared."""
    bad, measured = {}, {}
    for j, n in enumerate(names):
        if n not in ref or n in skip:
            continue
        scale = max(np.max(np.abs(ref[n])), 1e-300)
        d = np.abs(y[:, j] - ref[n])
        measured[n] = float(d.max() / scale)
        if d.max() > rel_tol * scale:
            k = int(d.argmax())
            bad[n] = f"{d.max():.3e} at t = {t[k]:.4f} s (FMU {y[k, j]:.6g}, reference {ref[n][k]:.6g}, peak {scale:.3g})"
    return bad, measured


def match_switches(fmu_switches, ref_switches):
    """Pair switches of the same kind and axle in order; returns [(kind, axle, t_fmu, t_ref)], unmatched lists."""
    pairs, left_f, left_r = [], [], list(ref_switches)
    for tf, kind, axle in fmu_switches:
        cand = [r for r in left_r if r[1] == kind and r[2] == axle]
        if cand:
            r = min(cand, key=lambda r: abs(r[0] - tf))
            left_r.remove(r)
            pairs.append((kind, axle, tf, r[0]))
        else:
            left_f.append((tf, kind, axle))
    return pairs, left_f, left_r
