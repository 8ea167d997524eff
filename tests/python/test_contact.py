"""Unilateral tyre contact and suspension stops (docs/model/contact.md), each against an independent answer:
the closed-form free flight of a lifted wheel, the event-located solve_ivp reference of `piecewise_reference.py`,
the energy balance, the spec's bounds on loads and flags, and the FMI contract (statuses, states).

The FMU under test must have the contact and stop variables: a missing one fails every test, naming it."""

from __future__ import annotations

import numpy as np
import pytest
from scipy.optimize import brentq

import analytic as an
import fmu_runs as fr
import piecewise_reference as pr
from checks import CONTACT_VARIABLES

H = 0.001
# Event times: the contract. Measured against the contact branch at 98cde07: ≤ 3.8e-9 s for the 10
# switches of the bump and the 20 of the hop (the bisection's own half-width is 5e-9 s); the landing time from
# tire.*.airborneTime equals the closed form's root to 1.4e-14 s.
EVENT_TOL = 1e-4
# Trajectories, FMU vs reference, relative to each signal's peak. The reference's own error is ~1e-10 (rtol
# 1e-11, test_piecewise_reference.py) and a switch located to 1e-9 s moves the state by far less (forces are
# continuous across every docs/model/contact.md switch with ct = 0): 1e-7 leaves room for both and still sees a mislocated switch
# (a 10 µs late lift-off changes the axle acceleration by ~1e-3 of its peak). Measured at 98cde07: 1.4e-10 (bump),
# 2.3e-10 (hop), 5.2e-11 (class E, first 2 s).
TRAJ_TOL = 1e-7

# The speed bump: 120 mm × 0.8 m at 30 km/h, fed through road.heightInput. The reference sees, in 1.2 s, both
# tyres lift off and land, both bump stops engage and release, and the rear rebound stop (test_piecewise_reference).
BUMP = pr.cosine_bump(0.12, 0.8, 2.0)
BUMP_SPEED = 30 / 3.6
BUMP_T = 1.2
# The wheel hop: flat road, an engine unbalance of 3 kg·m at 312 rpm, order 2 (10.4 Hz, the engine-on-mounts
# resonance, where the front tyre load responds 3.0 kN per kg·m): ±12.6 kN against a 7.85 kN static front load,
# so the front wheel leaves the road once per period.
HOP = {"engine.unbalance": 3.0, "engine.speed": 312.0, "engine.order": 2}
HOP_T = 1.0


@pytest.fixture(scope="module", autouse=True)
def contact_interface(variables):
    fr.require(variables, *CONTACT_VARIABLES)


def external_start(extra=None):
    return {"road.generator": fr.EXTERNAL, "engine.unbalance": 0.0, **(extra or {})}


def real_names(model_description):
    return [v.name for v in model_description.modelVariables if v.causality == "output" and v.type == "Real"]


def bump_run(slave, model_description, start=None, h=H, t_end=BUMP_T):
    start = external_start(start)
    s = slave(start, initialize=False)
    s.initialize(start, inputs={"vehicle.speed": BUMP_SPEED, "road.heightInput": 0.0})
    names = real_names(model_description)
    t, y, sw, flags = fr.run_with_switches(s, h, int(round(t_end / h)), names,
                                           fr.external_inputs(BUMP, BUMP_SPEED, h))
    return s, names, t, y, sw, flags


def hop_run(slave, model_description, t_end=HOP_T):
    start = external_start(HOP)
    s = slave(start)
    names = real_names(model_description)
    t, y, sw, flags = fr.run_with_switches(s, H, int(round(t_end / H)), names)
    return s, names, t, y, sw, flags


def check_against_reference(t, y, names, switches, flags, model, road, what):
    ref = model.simulate(road, t)
    out = ref.outputs()
    bad, measured = fr.compare(t, y, names, out, TRAJ_TOL)
    pairs, only_fmu, only_ref = fr.match_switches(switches, ref.events)
    dt = [abs(tf - tr) for _, _, tf, tr in pairs]
    worst = max(measured, key=measured.get)
    summary = (f"{what}: {len(pairs)} switches matched, max |Δt| {max(dt, default=0):.2e} s; worst trajectory "
               f"deviation {measured[worst]:.2e} of peak ({worst})")
    problems = []
    if only_fmu or only_ref:
        problems.append(f"switches only in the FMU: {only_fmu}; only in the reference: {only_ref}")
    late = [(k, a, tf, tr) for k, a, tf, tr in pairs if abs(tf - tr) > EVENT_TOL]
    if late:
        problems.append(f"switch times differ by more than {EVENT_TOL} s: {late}")
    if bad:
        problems.append(f"outputs beyond {TRAJ_TOL} of their peak: {bad}")
    # contact flags: the reference's mode at each point, away from its switch instants
    ref_contact = np.array([[m.contact[0], m.contact[1]] for m in ref.modes], float)
    near = np.zeros(len(t), bool)
    for te, _, _ in ref.events:
        near |= np.abs(t - te) < 1e-6
    flag_bad = np.flatnonzero(np.any(ref_contact != flags[:, :2], axis=1) & ~near)
    if len(flag_bad):
        problems.append(f"contact flags differ at t = {t[flag_bad[:5]]}")
    assert not problems, summary + "\n" + "\n".join(problems)
    return summary, ref


# --------------------------------------------------------------------------------------------------------------------
# Free flight: the closed form of the airborne mode, and its root as the landing time
# --------------------------------------------------------------------------------------------------------------------


def _free_flight(s, set_inputs, axle, road_after, t_max):
    """Step until `axle` is airborne with both stops free, take the FMU's state there (t0), and follow the flight
    with the closed form of that mode until the FMU reports touch-down. Returns the FMU's and the closed form's
    states at the points in the air, the closed form's landing root, and the FMU's landing time twice: bisected on
    its contact flag, and from its airborne time (lift-off time + time in the air)."""
    i = fr.AXLES.index(axle)
    airborne = f"tire.{axle}.airborneTime"
    model = pr.PiecewiseModel(unbalance=s.get("engine.unbalance"), engine_speed=s.get("engine.speed"),
                              engine_order=s.get("engine.order"))
    k, airborne_before = 0, s.get(airborne)
    while True:
        if set_inputs:
            set_inputs(s, k)
        s.step(H)
        k += 1
        ind = fr.indicators(s)
        if ind[i]:
            airborne_before = s.get(airborne)
        elif ind[1 - i] and ind[2] == 0 and ind[3] == 0:
            break
        assert s.time < t_max, f"test premise: no free flight of the {axle} wheel before {t_max} s"
    t0 = s.time
    t_lift = t0 - (s.get(airborne) - airborne_before)
    count0 = s.get("suspension.stopContactCount")
    x0 = fr.state_from_outputs(s)
    mode = pr.Mode(contact=(i != 0, i != 1))
    times, fmu_states, t_bracket = [], [], None
    while not fr.indicators(s)[i]:
        if set_inputs:
            set_inputs(s, k)
        state = s.fmu.getFMUstate()
        t_before = s.time
        s.step(H)
        k += 1
        if fr.indicators(s)[i]:
            t_bracket = fr.bracket_event(s, state, t_before, H, lambda sl: fr.indicators(sl)[i], 1e-9)
        s.fmu.freeFMUstate(state)
        assert s.get("suspension.stopContactCount") == count0, "test premise: no stop contact during the flight"
        assert fr.indicators(s)[1 - i], "test premise: the other tyre stays on the road"
        if not fr.indicators(s)[i]:
            times.append(s.time)
            fmu_states.append(fr.state_from_outputs(s))
        assert s.time < t_max
    t_land_airborne = t_lift + (s.get(airborne) - airborne_before)
    closed = model.closed_form(mode, x0, t0, times, road_after)
    # landing: the first root of the closed form's tyre compression δ = δs + q − zu (road flat at road_after)
    delta_s = model.static_loads[i] / model.kt[i]

    def gap(tt):
        return delta_s + road_after[i] - model.closed_form(mode, x0, t0, [tt], road_after)[0, 3 + i]

    grid = t0 + np.arange(1, 2001) * 1e-4
    g = delta_s + road_after[i] - model.closed_form(mode, x0, t0, grid, road_after)[:, 3 + i]
    j = int(np.flatnonzero(g > 0)[0])
    t_root = brentq(gap, grid[j - 1] if j else t0, grid[j], xtol=1e-14)
    return dict(times=np.array(times), fmu=np.array(fmu_states), closed=closed, t_root=t_root,
                t_bracket=t_bracket, t_land_airborne=t_land_airborne, t0=t0)


def _assert_free_flight(r, what):
    scale = np.max(np.abs(r["closed"]), axis=0)
    dev = np.max(np.abs(r["fmu"] - r["closed"]), axis=0) / scale
    assert len(r["times"]) >= 5, f"{what}: flight too short to compare ({len(r['times'])} points)"
    assert np.all(dev <= 1e-8), f"{what}: FMU flight vs closed form, max |Δ|/peak per state {dev}"
    for how in ("t_bracket", "t_land_airborne"):
        assert abs(r[how] - r["t_root"]) <= 1e-6, \
            f"{what}: touch-down at {r[how]:.9f} s (FMU, {how}) vs the closed form's root {r['t_root']:.9f} s"


def test_free_flight_engine_hop(slave):
    """Flat road, engine at the mount resonance: from the FMU's state in the air, the wheel follows the closed form
    x(t) = expm(F (t − t0)) [x0; cos ωt0; sin ωt0; 1] of its mode (front off the road, rear on it, stops free) to
    1e-8 of each state's peak, and lands at the first root of the closed form's tyre compression (within 1 µs:
    the spec locates switches to ≪ 1 µs)."""
    s = slave(external_start(HOP))
    r = _free_flight(s, None, "front", (0.0, 0.0), 0.5)
    _assert_free_flight(r, "engine hop")


def test_free_flight_after_the_bump(slave):
    """The front wheel thrown off the speed bump: after its bump stop has released, the flight is the closed form
    of the front-airborne mode (the rear still on flat road) and lands at its root on the flat road beyond."""
    start = external_start()
    s = slave(start, initialize=False)
    s.initialize(start, inputs={"vehicle.speed": BUMP_SPEED, "road.heightInput": 0.0})
    r = _free_flight(s, fr.external_inputs(BUMP, BUMP_SPEED, H), "front", (0.0, 0.0), 0.5)
    bump_end = (BUMP.start + BUMP.length) / BUMP_SPEED
    assert r["t_root"] > bump_end, "test premise: the wheel lands beyond the bump"
    assert r["times"][-1] < (BUMP.start + an.Vehicle().L) / BUMP_SPEED, "premise: rear still on flat road"
    _assert_free_flight(r, "bump")


# --------------------------------------------------------------------------------------------------------------------
# Reference vs FMU: speed bump and wheel hop
# --------------------------------------------------------------------------------------------------------------------


def test_reference_matches_fmu_over_speed_bump(slave, model_description):
    """The bump through road.heightInput (first-order hold at 1 ms): every output within 1e-7 of its peak, every
    switch (lift-off, touch-down, stop contacts and releases, bisected on the FMU to 1e-8 s) within 1e-4 s."""
    s, names, t, y, sw, flags = bump_run(slave, model_description)
    kinds = {k for _, k, _ in sw}
    assert {"lift-off", "touch-down", "bump stop", "rebound stop"} <= kinds, f"test premise: {sw}"
    model = pr.PiecewiseModel()
    check_against_reference(t, y, names, sw, flags, model, pr.external_road(BUMP, BUMP_SPEED, H, BUMP_T, model.veh.L),
                            "speed bump")
    # the counters count what happened
    lifts = sum(1 for _, k, _ in sw if k == "lift-off")
    stops = sum(1 for _, k, _ in sw if k in ("bump stop", "rebound stop"))
    assert s.get("tire.liftOffCount") == lifts
    assert s.get("suspension.stopContactCount") == stops
    assert s.get("tire.liftOff") is True


def test_reference_matches_fmu_engine_wheel_hop(slave, model_description):
    """Flat road, wheel hop driven by the engine: outputs within 1e-7 of their peak, every lift-off and touch-down
    within 1e-4 s, airborne times = the reference's summed flights."""
    s, names, t, y, sw, flags = hop_run(slave, model_description)
    lifts = [te for te, k, a in sw if k == "lift-off"]
    assert len(lifts) >= 5, f"test premise: the wheel hops ({sw})"
    model = pr.PiecewiseModel(unbalance=HOP["engine.unbalance"], engine_speed=HOP["engine.speed"],
                              engine_order=HOP["engine.order"])
    _, ref = check_against_reference(t, y, names, sw, flags, model, pr.FlatRoad(), "engine wheel hop")
    for axle in fr.AXLES:
        up = ref.event_times("lift-off", axle)
        down = ref.event_times("touch-down", axle)
        tail = t[-1] if len(up) > len(down) else None
        flown = np.sum((np.append(down, tail) if tail else down) - up) if len(up) else 0.0
        assert s.get(f"tire.{axle}.airborneTime") == pytest.approx(flown, abs=1e-6), axle
    assert s.get("tire.liftOffCount") == len(ref.event_times("lift-off"))


# --------------------------------------------------------------------------------------------------------------------
# Rough road: class E at 80 km/h
# --------------------------------------------------------------------------------------------------------------------

ROUGH = {"road.class": 5}
POINT_CONTACT = 1  # tire.enveloping
ROUGH_SPEED = 80 / 3.6
ROUGH_T = 12.0
BOOLS = ("tire.liftOff", "tire.front.inContact", "tire.rear.inContact")
INTS = ("tire.liftOffCount", "suspension.stopContactCount")


def _record_all(s, steps, reals):
    vr = [s.vars[n].valueReference for n in reals]
    vb = [s.vars[n].valueReference for n in BOOLS]
    vi = [s.vars[n].valueReference for n in INTS]
    t, R, B, I = [s.time], [s.fmu.getReal(vr)], [s.fmu.getBoolean(vb)], [s.fmu.getInteger(vi)]
    for h in steps:
        s.step(h)
        t.append(s.time)
        R.append(s.fmu.getReal(vr))
        B.append(s.fmu.getBoolean(vb))
        I.append(s.fmu.getInteger(vi))
    return np.array(t), np.array(R), np.array(B, bool), np.array(I, int)


@pytest.fixture(scope="module")
def rough(unzipdir, model_description, contact_interface):
    from slave import Slave

    reals = real_names(model_description)
    out = {}
    for label, h in (("1ms", 0.001), ("10ms", 0.010), ("7.3ms", 0.0073)):
        s = Slave(unzipdir, model_description, name=label)
        try:
            s.initialize(ROUGH, inputs={"vehicle.speed": ROUGH_SPEED})
            out[label] = _record_all(s, [h] * int(ROUGH_T / h), reals)
        finally:
            s.free()
    return reals, out


def test_rough_road_loads_and_flags(rough):
    """Tyre loads never below minus the static load; off the road the load is exactly −static; a stop force only
    beyond its travel and equal to kstop × the excess."""
    reals, out = rough
    t, R, B, I = out["1ms"]
    col = {n: R[:, j] for j, n in enumerate(reals)}
    m = pr.PiecewiseModel()
    problems = []
    for i, axle in enumerate(fr.AXLES):
        W = m.static_loads[i]
        load = col[f"tire.{axle}.load"]
        contact = B[:, 1 + i]
        if load.min() < -W - 1e-6 * W:
            problems.append(f"{axle} load {load.min():.3f} N < −static {-W:.3f} N")
        off = ~contact
        if off.any() and np.max(np.abs(load[off] + W)) > 1e-6 * W:
            problems.append(f"{axle} airborne but load ≠ −static by {np.max(np.abs(load[off] + W)):.3e} N")
        travel, fstop = col[f"suspension.{axle}.travel"], col[f"suspension.{axle}.stopForce"]
        bump, reb = m.bump_travel[i], m.rebound_travel[i]
        expect = np.where(travel > bump, m.stop_stiffness * (travel - bump),
                          np.where(travel < -reb, m.stop_stiffness * (travel + reb), 0.0))
        if np.max(np.abs(fstop - expect)) > 1e-6 * m.stop_stiffness * 1e-3:
            problems.append(f"{axle} stop force ≠ kstop × excess travel by {np.max(np.abs(fstop - expect)):.3e} N")
    assert (~B[:, 1:]).any(), "test premise: class E at 80 km/h lifts a wheel"
    assert not problems, "\n".join(problems)


def test_rough_road_counts_and_airborne_times(rough):
    """Counters never decrease; each flag drop is counted; airborne time grows by exactly h over a step spent off
    the road and stays put over one spent on it; the total is at most the elapsed time; tire.liftOff = count > 0."""
    reals, out = rough
    t, R, B, I = out["1ms"]
    col = {n: R[:, j] for j, n in enumerate(reals)}
    lifts, stops = I[:, 0], I[:, 1]
    assert np.all(np.diff(lifts) >= 0) and np.all(np.diff(stops) >= 0)
    drops = sum(int(np.sum(B[:-1, 1 + i] & ~B[1:, 1 + i])) for i in range(2))
    assert lifts[-1] >= drops > 0
    assert np.array_equal(B[:, 0], lifts > 0)
    for i, axle in enumerate(fr.AXLES):
        a = col[f"tire.{axle}.airborneTime"]
        d = np.diff(a)
        same = np.diff(lifts) == 0
        off_both = ~B[:-1, 1 + i] & ~B[1:, 1 + i] & same
        on_both = B[:-1, 1 + i] & B[1:, 1 + i] & same
        assert np.all(d >= -1e-15) and np.all(d <= np.diff(t) + 1e-12), axle
        assert np.allclose(d[off_both], np.diff(t)[off_both], rtol=0, atol=1e-12), axle
        assert np.all(d[on_both] == 0.0), axle
        assert a[-1] <= t[-1]
    frac = (col["tire.front.airborneTime"][-1] + col["tire.rear.airborneTime"][-1]) / t[-1]
    assert 0 < frac < 0.5, f"airborne fraction {frac:.3f}: not a car on a road any more"


@pytest.mark.parametrize("other", ["10ms", "7.3ms"])
def test_rough_road_step_size_independence(rough, other):
    """Contact events in the record: outputs at shared times within 1e-9 of each signal's RMS (the bound of
    test_simulate.py), counters and flags equal."""
    reals, out = rough
    t_ref, R_ref, B_ref, I_ref = out["1ms"]
    t, R, B, I = out[other]
    idx = np.rint(t / 0.001).astype(int)
    shared = np.isclose(t, idx * 0.001, rtol=0, atol=1e-9) & (idx < len(t_ref))
    assert shared.sum() >= 10
    scale = np.maximum(np.sqrt(np.mean(R_ref**2, axis=0)), 1e-300)
    dev = np.max(np.abs(R_ref[idx[shared]] - R[shared]), axis=0) / scale
    worst = {reals[i]: float(dev[i]) for i in np.argsort(dev)[::-1][:5]}
    assert np.all(dev <= 1e-9), f"1 ms vs {other}: worst |Δ|/RMS {worst}"
    assert np.array_equal(B_ref[idx[shared]], B[shared]) and np.array_equal(I_ref[idx[shared]], I[shared])


def test_rough_road_reference(unzipdir, model_description, contact_interface):
    """The first 2 s of the class E road with the point-contact tyre (the reference's tyre) against the reference
    fed with the FMU's own road samples (its road is a straight line between 1 ms grid samples, read as
    road.front/rear.height): trajectories within 1e-7 of peak."""
    from slave import Slave

    reals = real_names(model_description)
    n = 2001
    s = Slave(unzipdir, model_description, name="point-contact")
    try:
        s.initialize({**ROUGH, "tire.enveloping": POINT_CONTACT}, inputs={"vehicle.speed": ROUGH_SPEED})
        t, R, _, _ = _record_all(s, [0.001] * (n - 1), reals)
    finally:
        s.free()
    col = {k: R[:n, j] for j, k in enumerate(reals)}
    road = pr.PiecewiseLinearRoad(t[:n], col["road.front.height"], col["road.rear.height"])
    ref = pr.PiecewiseModel(unbalance=0.00645).simulate(road, t[:n])
    bad, measured = fr.compare(t[:n], R[:n], reals, ref.outputs(), TRAJ_TOL)
    worst = max(measured, key=measured.get)
    assert not bad, f"class E vs reference (worst {worst} {measured[worst]:.2e}): {bad}"


# --------------------------------------------------------------------------------------------------------------------
# Energy
# --------------------------------------------------------------------------------------------------------------------

NO_DAMPING = {"suspension.front.damping": 0.0, "suspension.rear.damping": 0.0, "engine.mountDamping": 0.0,
              "tire.damping": 0.0, "suspension.stops": False}


def _road_work(t, F, slope, sub):
    """Σ over grid cells of slope_cell × ∫ F dt by Simpson's rule on the `sub` (even) sub-steps of each cell."""
    w = np.zeros(len(t))
    cells = (len(t) - 1) // sub
    acc = 0.0
    for c in range(cells):
        seg = F[c * sub:(c + 1) * sub + 1]
        hh = t[c * sub + 1] - t[c * sub]
        acc += slope[c] * hh / 3 * (seg[0] + seg[-1] + 4 * seg[1:-1:2].sum() + 2 * seg[2:-1:2].sum())
        w[(c + 1) * sub] = acc
    return w[::sub]


def test_energy_balance_over_bump(slave, model_description):
    """Dampers zero, stops off: the change of kinetic + potential energy (gravity and the tyres' unilateral elastic
    energy included, states from the FMU's outputs and exact output derivatives) equals the work of the road on
    the tyres, ∫ F q̇_road dt, through lift-off and landing. The quadrature of the work (Simpson on 10 sub-steps
    per 1 ms cell, the road velocity constant per cell) is measured on the reference by the same formula against
    its exact integral; the bound is 10 × that error plus 1e-9 of the work."""
    sub, t_end = 10, 0.9
    start = external_start(NO_DAMPING)
    s = slave(start, initialize=False)
    s.initialize(start, inputs={"vehicle.speed": BUMP_SPEED, "road.heightInput": 0.0})
    states = []
    names = ["tire.front.load", "tire.rear.load", "road.front.height", "road.rear.height"]
    t, y = fr.run_external(s, BUMP, BUMP_SPEED, H, int(round(t_end / H)), names, sub,
                           lambda sl: states.append(fr.state_from_outputs(sl)))
    loads, road_f, rear_h = y[:, :2], y[:, 2], y[:, 3]
    assert s.get("tire.liftOffCount") >= 1, "test premise: a tyre leaves the road"
    model = pr.PiecewiseModel(an.Vehicle(cf=0.0, cr=0.0, cm=0.0), stops=False)
    grid = np.arange(int(round(t_end / H)) + 1) * H
    front_slope = np.diff([BUMP(BUMP_SPEED * tk) for tk in grid]) / H
    rear_slope = np.diff(rear_h[::sub]) / H
    F = loads + model.static_loads
    W = _road_work(t, F[:, 0], front_slope, sub) + _road_work(t, F[:, 1], rear_slope, sub)
    E = np.array([model.energy(x, np.array([qf, qr])) for x, qf, qr in zip(states, road_f, rear_h)])[::sub]
    # the quadrature's own error, on the reference sampled alike
    ref = model.simulate(pr.external_road(BUMP, BUMP_SPEED, H, t_end, model.veh.L), t).outputs()
    Fr = np.column_stack([ref["tire.front.load"], ref["tire.rear.load"]]) + model.static_loads
    W_quad = _road_work(t, Fr[:, 0], front_slope, sub) + _road_work(t, Fr[:, 1], rear_slope, sub)
    quad_err = np.max(np.abs(W_quad - ref["work.road"][::sub]))
    mismatch = np.abs(E - E[0] - W)
    bound = 10 * quad_err + 1e-9 * np.max(np.abs(W))
    assert np.max(np.abs(W)) > 100.0, "test premise: the road does work"
    assert mismatch.max() <= bound, (f"energy change − road work up to {mismatch.max():.3e} J (bound {bound:.3e} J, "
                                     f"quadrature error {quad_err:.2e} J, peak work {np.max(np.abs(W)):.1f} J)")


# --------------------------------------------------------------------------------------------------------------------
# FMI: statuses and states
# --------------------------------------------------------------------------------------------------------------------


def test_default_experiment_every_step_ok(slave, model_description):
    """The default experiment (60 s at 1 ms, defaults: contact and stops on) through fmpy's FMU2Slave: every
    fmi2DoStep returns fmi2OK, although tyres leave the road (fmusim and OMSimulator stop otherwise)."""
    de = model_description.defaultExperiment
    stop, h = float(de.stopTime), float(de.stepSize)
    s = slave({})
    statuses = np.array(fr.status_steps(s, h, int(round(stop / h))))
    bad = np.flatnonzero(statuses != 0)
    assert not len(bad), f"{len(bad)} steps not fmi2OK, first at t = {(bad[0] + 1) * h:.3f} s: {statuses[bad[0]]}"
    assert s.get("tire.liftOffCount") > 0, "test premise: the default ride lifts a tyre"
    assert s.get("tire.liftOff") is True


def test_state_saved_in_the_air_continues_bit_identically(slave, model_description):
    """A state saved with the front wheel off the road (and mid-cell, at a communication point off the grid):
    set back, and deserialized into a fresh instance, the run continues bit for bit (flags and counters too)."""
    names = real_names(model_description)
    s = slave(external_start(HOP), name="a")
    while fr.indicators(s)[0]:
        s.step(H)
        assert s.time < 0.5
    s.step(0.00037)  # off the grid, still in the air
    assert not fr.indicators(s)[0]
    state = s.fmu.getFMUstate()
    blob = s.fmu.serializeFMUstate(state)
    t1 = s.time
    steps = [H] * 300

    def run(sl):
        sl.time = t1
        return _record_all(sl, steps, names)

    first = run(s)
    assert first[3][-1, 0] > first[3][0, 0], "test premise: more lift-offs follow"
    s.fmu.setFMUstate(state)
    again = run(s)
    fresh = slave(external_start(HOP), name="b")
    st2 = fresh.fmu.deSerializeFMUstate(blob)
    fresh.fmu.setFMUstate(st2)
    other = run(fresh)
    for what, res in (("setFMUstate", again), ("deserialized into a fresh instance", other)):
        for a, b in zip(first, res):
            assert np.array_equal(a, b), f"{what}: not bit-identical"
    s.fmu.freeFMUstate(state)
    fresh.fmu.freeFMUstate(st2)
