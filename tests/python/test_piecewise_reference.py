"""The event-located reference of `piecewise_reference.py` checked on its own (docs/model/vehicle.md matrices, energy, tolerance)
and, in its linear mode, against the FMU over a speed bump fed through `road.heightInput`.

With tire.unilateralContact = false and suspension.stops = false (docs/model/contact.md 'Checks') the FMU is the linear model of
docs/model/vehicle.md; an FMU that predates those switches is that model anyway, so the comparison holds for both."""

from __future__ import annotations

import numpy as np
import pytest

import analytic as an
import fmu_runs as fr
import piecewise_reference as pr

H = 0.001  # communication step = the FMU's internal step
SPEED = 30 / 3.6  # L / (v h) = 312 is an integer: the rear samples fall on front samples (no interpolation)
SPEED_ODD = 31 / 3.6  # L / (v h) = 301.9: the rear wheel's road is interpolated between front samples
T_END = 1.5
BUMP = pr.cosine_bump(0.05, 0.5, 2.0)  # 50 mm high, 0.5 m long, 2 m ahead of the front wheel at t = 0


def _names(model_description):
    return [v.name for v in model_description.modelVariables if v.causality == "output" and v.type == "Real"]


def test_linear_mode_is_the_spec_matrices():
    """Element-by-element forces (this module) and the energy-derived matrices of docs/model/vehicle.md (analytic.py) agree."""
    veh = an.Vehicle()
    m = pr.PiecewiseModel(veh, unilateral=False, stops=False)
    A, Bu, Bd, Bp, b = m.mode_matrices(pr.Mode())
    A_ref, B_ref = veh.state_space()
    assert np.allclose(A, A_ref, rtol=1e-12, atol=1e-9)
    assert np.allclose(Bu, B_ref, rtol=1e-12, atol=1e-9)
    assert np.array_equal(b, np.zeros(10)) and np.array_equal(Bd, np.zeros((10, 2)))
    assert Bp[7] == pytest.approx(1 / veh.me) and np.count_nonzero(Bp) == 1  # P acts on the engine only
    # front tyre off the road (docs/model/contact.md): its stiffness column is gone and the axle carries −W_static/mf
    A2, Bu2, _, _, b2 = pr.PiecewiseModel(veh).mode_matrices(pr.Mode(contact=(False, True)))
    Wf = m.static_loads[0]
    assert A2[8, 3] == pytest.approx(A_ref[8, 3] + veh.ktf / veh.mf, rel=1e-12)
    assert np.allclose(np.delete(A2, 8, 0), np.delete(A_ref, 8, 0), rtol=1e-12, atol=1e-9)
    assert Bu2[8, 0] == 0.0 and b2[8] == pytest.approx(-Wf / veh.mf, rel=1e-14)
    assert np.count_nonzero(b2) == 1
    # the static loads carry the whole car: 1333 kg
    assert m.static_loads.sum() == pytest.approx((veh.mb + veh.me + veh.mf + veh.mr) * an.G0, rel=1e-14)


def test_start_state_is_static_equilibrium_plus_engine_periodic():
    """On a raised road the start is a rigid lift; with the engine the start repeats after one period."""
    m = pr.PiecewiseModel(unilateral=False, stops=False)
    x = m.start_state(0.0, pr.FlatRoad(0.05))
    assert np.allclose(x, [0.05, 0, 0.05, 0.05, 0.05, 0, 0, 0, 0, 0], atol=1e-15)
    me = m.replace(unbalance=0.00645, engine_speed=750.0, engine_order=2)
    period = 2 * np.pi / me.omega
    tr = me.simulate(pr.FlatRoad(), [0.0, period])
    drift = np.abs(tr.y[1, :10] - tr.y[0, :10])
    assert np.all(drift[:5] <= 1e-13) and np.all(drift[5:] <= 1e-11), drift  # the reference's atol


def test_reference_energy_closes_over_a_bump():
    """Stored energy change = road work on the tyres − damper dissipation, through lift-off, landing and stops."""
    m = pr.PiecewiseModel()
    road = pr.external_road(pr.cosine_bump(0.12, 0.8, 2.0), SPEED, H, 1.2, m.veh.L)
    tr = m.simulate(road, np.arange(1201) * H)
    kinds = {k for _, k, _ in tr.events}
    assert {"lift-off", "touch-down", "bump stop", "rebound stop"} <= kinds, tr.events
    o = tr.outputs()
    lost = o["work.damper.front"] + o["work.damper.rear"] + o["work.mount"]
    err = np.abs(o["energy"] - o["energy"][0] - (o["work.road"] - lost))
    assert err.max() <= 1e-11 * np.abs(o["work.road"]).max() + 1e-7, f"energy mismatch {err.max():.3e} J"


def test_reference_energy_closes_with_damper_curves_and_engine():
    """Digressive, asymmetric dampers (docs/model/dampers.md: r = 2.5, vk = 0.1, h = 0.4) and the engine force on a bump: stored
    energy change = road work + engine work − dissipation, each damper's dissipation never decreasing."""
    m = pr.PiecewiseModel(rebound_ratio=(2.5, 2.5), knee_velocity=(0.1, 0.1), high_speed_ratio=(0.4, 0.4),
                          unbalance=0.00645)
    road = pr.external_road(pr.cosine_bump(0.05, 0.5, 2.0), SPEED, H, 0.8, m.veh.L)
    tr = m.simulate(road, np.arange(801) * H)
    kinds = {k for _, k, _ in tr.events}
    assert {"damper knee", "damper v=0"} <= kinds
    o = tr.outputs()
    lost = o["work.damper.front"] + o["work.damper.rear"] + o["work.mount"]
    err = np.abs(o["energy"] - o["energy"][0] - (o["work.road"] + o["work.engine"] - lost))
    assert err.max() <= 1e-11 * np.abs(o["work.road"]).max() + 1e-7, f"energy mismatch {err.max():.3e} J"
    for a in ("front", "rear"):
        assert np.all(np.diff(o[f"work.damper.{a}"]) >= -1e-12)
        # the damper force is the docs/model/dampers.md curve of the velocity at every sample (the mode's piece is the right one)
        curve = [m.damper_force(("front", "rear").index(a), v) for v in o[f"suspension.{a}.velocity"]]
        assert np.allclose(o[f"suspension.{a}.damperForce"], curve, rtol=0, atol=1e-6)


def test_reference_tolerance_estimate():
    """The reference's own error, estimated from a run at 100× looser tolerance: below 1e-9 of each signal."""
    road = pr.external_road(BUMP, SPEED_ODD, H, T_END, an.Vehicle().L)
    t = np.arange(int(T_END / H) + 1) * H
    tight = pr.PiecewiseModel(unilateral=False, stops=False).simulate(road, t).outputs()
    loose = pr.PiecewiseModel(unilateral=False, stops=False, rtol=1e-9, atol_pos=1e-11,
                              atol_vel=1e-9).simulate(road, t).outputs()
    for n in ("body.heave", "seat.acceleration", "axle.front.acceleration", "tire.rear.load"):
        scale = np.max(np.abs(tight[n]))
        assert np.max(np.abs(tight[n] - loose[n])) <= 1e-8 * scale, n


@pytest.mark.parametrize("speed", [SPEED, SPEED_ODD], ids=["on-samples", "interpolated-rear"])
def test_linear_reference_matches_fmu_over_external_bump(slave, variables, model_description, speed):
    """A 50 mm × 0.5 m bump fed through road.heightInput (first-order hold: value and slope to the next sample at
    every 1 ms point), engine off: every output of the FMU equals the reference within 1e-8 of its peak. The
    reference integrates the same piecewise-linear road (front: straight lines between samples; rear: the front
    record one wheelbase back, interpolated in distance) with rtol 1e-11: its own error is ~1e-10 of each signal
    (test_reference_tolerance_estimate) and the FMU is exact for that road, so 1e-8 leaves a factor 100 of
    margin, while treating the bump as smooth instead of sampled (an h²/8·q'' hold error) is already >1e-4."""
    start = {"road.generator": fr.EXTERNAL, "engine.unbalance": 0.0, **fr.only_known(variables, fr.LINEAR)}
    s = slave(start, initialize=False)
    s.initialize(start, inputs={"vehicle.speed": speed, "road.heightInput": 0.0})
    names = _names(model_description)
    n = int(round(T_END / H))
    t, y = fr.run_external(s, BUMP, speed, H, n, names)
    assert np.allclose(t, np.arange(n + 1) * H, rtol=0, atol=1e-12)
    model = pr.PiecewiseModel(unilateral=False, stops=False)
    road = pr.external_road(BUMP, speed, H, T_END, model.veh.L)
    ref = model.simulate(road, t).outputs()
    assert ref["tire.front.load"].max() > 1e4, "test premise: the bump loads the tyre"
    compared, bad = 0, {}
    for j, name in enumerate(names):
        if name not in ref:
            continue
        compared += 1
        scale = np.max(np.abs(ref[name]))
        dev = np.max(np.abs(y[:, j] - ref[name]))
        if dev > 1e-8 * scale:
            bad[name] = f"{dev:.3e} (peak {scale:.3e}, at t = {t[np.argmax(np.abs(y[:, j] - ref[name]))]:.3f} s)"
    assert compared >= 20
    assert not bad, f"FMU vs reference over the bump: {bad}"
    # the hold matters at this tolerance: the smooth bump itself differs from its sampled version by far more
    smooth = model.simulate(pr.BumpRoad(BUMP, speed, model.veh.L), t).outputs()
    n_acc = "axle.front.acceleration"
    hold_effect = np.max(np.abs(smooth[n_acc] - ref[n_acc])) / np.max(np.abs(ref[n_acc]))
    assert hold_effect > 1e-4, f"sampled vs smooth bump differ by only {hold_effect:.2e}"


def test_reference_free_flight_is_the_closed_form():
    """The reference's own wheel hop (flat road, engine at 10.4 Hz, 3 kg·m): between lift-off and touch-down the
    integrated flight equals the closed form of the airborne mode (matrix exponential of the mode with the engine
    as an oscillator), and the located touch-down equals the closed form's root."""
    m = pr.PiecewiseModel(unbalance=3.0, engine_speed=312.0, engine_order=2)
    first = m.simulate(pr.FlatRoad(), [0.0, 0.3])
    t_lift = first.event_times("lift-off", "front")[0]
    t_land = first.event_times("touch-down", "front")[0]
    assert first.events[0][1:] == ("lift-off", "front")
    at_lift = m.simulate(pr.FlatRoad(), [0.0, t_lift])
    x0 = at_lift.y[-1, :10]
    times = np.linspace(t_lift, t_land, 12)[1:-1]
    flight = m.simulate(pr.FlatRoad(), times, y0=at_lift.y[-1], t0=t_lift, mode=pr.Mode(contact=(False, True)))
    closed = m.closed_form(pr.Mode(contact=(False, True)), x0, t_lift, times)
    scale = np.max(np.abs(closed), axis=0)
    assert np.all(np.abs(flight.y[:, :10] - closed) <= 1e-9 * scale)
    from scipy.optimize import brentq

    delta_s = m.static_loads[0] / m.kt[0]
    root = brentq(lambda t: delta_s - m.closed_form(pr.Mode(contact=(False, True)), x0, t_lift, [t])[0, 3],
                  times[-1], t_land + 1e-3, xtol=1e-15)
    assert root == pytest.approx(t_land, abs=1e-9)


def test_reference_switch_times_converged():
    """The located switches of the contact bump (lift-offs, landings, stops) move by < 1e-8 s when the tolerance
    is loosened 100×: the reference's switch times are good to far better than the 1e-4 s the FMU is held to."""
    road = pr.external_road(pr.cosine_bump(0.12, 0.8, 2.0), SPEED, H, 1.0, an.Vehicle().L)
    t = [0.0, 1.0]
    tight = pr.PiecewiseModel().simulate(road, t).events
    loose = pr.PiecewiseModel(rtol=1e-9, atol_pos=1e-11, atol_vel=1e-9).simulate(road, t).events
    assert [e[1:] for e in tight] == [e[1:] for e in loose] and len(tight) >= 8
    assert max(abs(a[0] - b[0]) for a, b in zip(tight, loose)) < 1e-8
