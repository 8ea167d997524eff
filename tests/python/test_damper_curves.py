"""Asymmetric, digressive damper curves (docs/model/dampers.md) against independent answers: the event-located
reference of `piecewise_reference.py` (the curve's regions as modes beside contact and stops), the curve itself
at every communication point, the linear model at the defaults, the dissipated work, and the refusal of bad values.

The FMU under test must have the damper-curve variables: a missing one fails every test, naming it."""

from __future__ import annotations

import json
import math
import subprocess
import sys

import numpy as np
import pytest

import fmu_runs as fr
import piecewise_reference as pr
from checks import DAMPER_CURVE_VARIABLES, HERE

H = 0.001
AXLES = fr.AXLES
R, VK, HS = 2.5, 0.1, 0.4  # the typical passenger-car setting of docs/model/dampers.md
POINT_CONTACT = 1  # tire.enveloping
CURVE = {f"suspension.{a}.{p}": v for a in AXLES for p, v in (("reboundRatio", R), ("kneeVelocity", VK),
                                                               ("highSpeedRatio", HS))}
BUMP = pr.cosine_bump(0.05, 0.5, 2.0)
BUMP_SPEED = 30 / 3.6
BUMP_T = 1.5
# Trajectories vs the reference, relative to each signal's peak: as in test_contact.py (the damper force is
# continuous across its switches, so a switch located to ≪ 1 µs moves nothing at this level).
TRAJ_TOL = 1e-7


@pytest.fixture(scope="module", autouse=True)
def curve_interface(variables):
    fr.require(variables, *DAMPER_CURVE_VARIABLES)


def curve_model(**kw):
    return pr.PiecewiseModel(rebound_ratio=(R, R), knee_velocity=(VK, VK), high_speed_ratio=(HS, HS), **kw)


def real_names(model_description):
    return [v.name for v in model_description.modelVariables if v.causality == "output" and v.type == "Real"]


def travel_rates(s):
    """Suspension compression velocities: the exact first derivatives of the travel outputs."""
    vr = [s.vars[f"suspension.{a}.travel"].valueReference for a in AXLES]
    return np.array(s.fmu.getRealOutputDerivatives(vr, [1, 1]))


def bump_run(slave, model_description, start, substeps=1, t_end=BUMP_T, extra=None):
    start = {"road.generator": fr.EXTERNAL, "engine.unbalance": 0.0, **start}
    s = slave(start, initialize=False)
    s.initialize(start, inputs={"vehicle.speed": BUMP_SPEED, "road.heightInput": 0.0})
    names = real_names(model_description)
    t, y = fr.run_external(s, BUMP, BUMP_SPEED, H, int(round(t_end / H)), names, substeps, extra)
    return s, names, t, y


def test_reference_matches_fmu_over_speed_bump(slave, model_description):
    """r = 2.5, vk = 0.1 m/s, h = 0.4 on both axles, the 50 mm bump through road.heightInput: every output,
    damper forces included, within 1e-7 of its peak; the dampers really pass their knees."""
    s, names, t, y = bump_run(slave, model_description, CURVE)
    road = pr.external_road(BUMP, BUMP_SPEED, H, BUMP_T, pr.PiecewiseModel().veh.L)
    ref = curve_model().simulate(road, t)
    out = ref.outputs()
    knees = [e for e in ref.events if e[1] == "damper knee"]
    assert len(knees) >= 4, f"test premise: the bump drives the dampers past the knee ({ref.events[:10]})"
    bad, measured = fr.compare(t, y, names, out, TRAJ_TOL)
    worst = max(measured, key=measured.get)
    assert not bad, f"worst {worst} {measured[worst]:.2e}; beyond {TRAJ_TOL}: {bad}"


def test_reference_matches_fmu_on_rough_road(slave, model_description):
    """The same curve on the default road (class C, 60 km/h, engine on: the suspension velocity crosses 0 every
    half engine period), 2 s, with the reference's point-contact tyre, the reference fed with the FMU's own road
    samples: within 1e-7 of peak."""
    s = slave({**CURVE, "tire.enveloping": POINT_CONTACT})
    names = real_names(model_description)
    t, y = s.run([H] * 2000, names)
    col = {n: y[:, j] for j, n in enumerate(names)}
    road = pr.PiecewiseLinearRoad(t, col["road.front.height"], col["road.rear.height"])
    ref = curve_model(unbalance=0.00645).simulate(road, t)
    assert sum(1 for e in ref.events if e[1].startswith("damper")) > 100, "test premise: many damper switches"
    bad, measured = fr.compare(t, y, names, ref.outputs(), TRAJ_TOL)
    worst = max(measured, key=measured.get)
    assert not bad, f"worst {worst} {measured[worst]:.2e}; beyond {TRAJ_TOL}: {bad}"


def test_damper_force_is_the_curve_at_every_point(slave):
    """At every 1 ms point of a class E ride at 80 km/h the damper force output equals the docs/model/dampers.md curve at the
    suspension velocity (the travel's exact output derivative), within 1e-9 of c·vk, on every piece."""
    s = slave({**CURVE, "road.class": 5}, initialize=False)
    s.initialize({**CURVE, "road.class": 5}, inputs={"vehicle.speed": 80 / 3.6})
    m = curve_model()
    pieces, worst = set(), 0.0
    for _ in range(3000):
        s.step(H)
        v = travel_rates(s)
        for i, a in enumerate(AXLES):
            expected = m.damper_force(i, v[i])
            got = s.get(f"suspension.{a}.damperForce")
            pieces.add((i, m.damper_region(i, v[i])))
            err = abs(got - expected) / (m.c[i] * VK)
            worst = max(worst, err)
            assert err <= 1e-9, (f"t = {s.time:.3f} s, {a}: damperForce {got} N, curve at v = {v[i]} m/s gives "
                                 f"{expected} N")
    assert len(pieces) == 8, f"test premise: all four pieces on both axles visited ({sorted(pieces)})"


def test_defaults_are_the_linear_damper(slave, variables, model_description):
    """Defaults (r = 1, h = 1): with contact and stops off the FMU is the linear reference over the bump (1e-8 of
    peak, as test_piecewise_reference.py) and its damper force is c·v."""
    start = fr.only_known(variables, fr.LINEAR)
    rates = []
    s, names, t, y = bump_run(slave, model_description, start, extra=lambda sl: rates.append(travel_rates(sl)))
    model = pr.PiecewiseModel(unilateral=False, stops=False)
    out = model.simulate(pr.external_road(BUMP, BUMP_SPEED, H, BUMP_T, model.veh.L), t).outputs()
    bad, _ = fr.compare(t, y, names, out, 1e-8)
    assert not bad, bad
    rates = np.array(rates)
    for i, a in enumerate(AXLES):
        got = y[:, names.index(f"suspension.{a}.damperForce")]
        assert np.allclose(got, model.c[i] * rates[:, i], rtol=1e-12, atol=1e-9)


def test_straight_curve_never_switches(slave, model_description):
    """r = 1 and h = 1 with any knee: the curve is one straight line, so no switch is made and the run is bit for
    bit the default run (class C, engine on: its suspension velocity crosses 0 and ±vk all the time)."""
    names = real_names(model_description)
    runs = []
    for vk in (None, 0.01, 0.1, 0.37):
        start = {} if vk is None else {f"suspension.{a}.{p}": v for a in AXLES
                                       for p, v in (("reboundRatio", 1.0), ("highSpeedRatio", 1.0),
                                                    ("kneeVelocity", vk))}
        s = slave(start, name=f"vk{vk}")
        runs.append((vk, s.run([H] * 1500, names)))
    base_t, base_y = runs[0][1]
    for vk, (t, y) in runs[1:]:
        assert np.array_equal(t, base_t)
        if not np.array_equal(y, base_y):
            d = np.max(np.abs(y - base_y), axis=0)
            pytest.fail(f"vk = {vk}: differs from the default run, {dict((names[i], d[i]) for i in np.flatnonzero(d)[:5])}")


def _simpson_cells(t, f, sub):
    """Cumulative Simpson integral of f sampled at `sub` (even) sub-steps per cell, at the cell ends."""
    out, acc = [0.0], 0.0
    for c in range((len(t) - 1) // sub):
        seg = f[c * sub:(c + 1) * sub + 1]
        hh = t[c * sub + 1] - t[c * sub]
        acc += hh / 3 * (seg[0] + seg[-1] + 4 * seg[1:-1:2].sum() + 2 * seg[2:-1:2].sum())
        out.append(acc)
    return np.array(out)


def test_dissipated_work(slave, model_description):
    """Over the bump with r = 2.5, vk = 0.1, h = 0.4: F·v ≥ 0 at every point, the dissipated work ∫ F v dt
    (Simpson on 10 sub-steps per ms, from damperForce and the travel's derivative) never decreases and equals the
    reference's exactly integrated dissipation within 10 × the quadrature error measured on the reference."""
    sub = 10
    rates = []
    s, names, t, y = bump_run(slave, model_description, CURVE, substeps=sub,
                              extra=lambda sl: rates.append(travel_rates(sl)))
    rates = np.array(rates)
    ref = curve_model().simulate(pr.external_road(BUMP, BUMP_SPEED, H, BUMP_T, pr.PiecewiseModel().veh.L), t)
    out = ref.outputs()
    for i, a in enumerate(AXLES):
        F = y[:, names.index(f"suspension.{a}.damperForce")]
        power = F * rates[:, i]
        assert power.min() >= -1e-9 * np.abs(power).max(), f"{a}: the damper delivers power ({power.min():.3e} W)"
        D = _simpson_cells(t, power, sub)
        assert np.all(np.diff(D) >= 0) and D[-1] > 1.0, f"{a}: dissipated work {D[-1]:.3f} J"
        D_quad = _simpson_cells(t, out[f"suspension.{a}.damperForce"] * out[f"suspension.{a}.velocity"], sub)
        exact = out[f"work.damper.{a}"][::sub]
        quad_err = np.max(np.abs(D_quad - exact))
        dev = np.max(np.abs(D - exact))
        assert dev <= 10 * quad_err + 1e-9 * exact[-1], \
            f"{a}: ∫F·v {D[-1]:.6f} J vs reference {exact[-1]:.6f} J (|Δ| {dev:.2e}, quadrature error {quad_err:.2e})"


# (variable, value, when): the front axle's values before initialization, the rear's between steps (tunable)
BAD = [(f"suspension.{a}.{p}", v, when) for a, when in (("front", "start"), ("rear", "step")) for p, vals in
       (("reboundRatio", (0.0, -1.0, math.nan)), ("highSpeedRatio", (-0.1, math.nan)),
        ("kneeVelocity", (0.0, -0.1, math.nan))) for v in vals]


@pytest.mark.parametrize("var,value,when", BAD, ids=[f"{n}={v}@{w}" for n, v, w in BAD])
def test_bad_values_refused(unzipdir, var, value, when):
    """r ≤ 0, h < 0, vk ≤ 0 or NaN, set before initialization or between steps: fmi2Error and exactly one error
    sentence naming the variable; the process survives and a fresh instance still runs."""
    start, step = ({var: value}, {}) if when == "start" else ({}, {var: value})
    payload = json.dumps({"unzipdir": str(unzipdir), "start": start, "step_inputs": step})
    r = subprocess.run([sys.executable, str(HERE / "abuse_case.py"), payload], capture_output=True, text=True,
                       timeout=120)
    assert r.returncode == 0, f"the process crashed or failed (rc {r.returncode}):\n{r.stdout}\n{r.stderr}"
    out = json.loads(r.stdout.strip().splitlines()[-1])
    assert out["error"] is not None and out["error"]["status"] == 3, f"expected fmi2Error, got {out['error']}"
    logged = [m for st, _, m in out["messages"] if st >= 3]
    assert len(logged) == 1 and var in logged[0], f"expected one error sentence naming {var}: {logged}"
    assert out["after"] == "ok", out["after"]
