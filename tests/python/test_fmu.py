"""The FMU's public face and basic behaviour: validation, interface contract, default experiment, static
equilibrium, External road, bad parameters."""

from __future__ import annotations

import json
import math
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

import analytic as an
from checks import CONTACT_VARIABLES, DAMPER_CURVE_VARIABLES, assert_finite

HERE = Path(__file__).resolve().parent

# The public interface (docs/variables.md): name → (causality, documented default or None)
PARAMETERS = {
    "body.mass": 1013, "body.pitchInertia": 1670, "engine.mass": 160, "axle.front.mass": 85, "axle.rear.mass": 75,
    "geometry.frontAxle": 1.19, "geometry.rearAxle": 1.41, "geometry.engineMount": 1.29, "geometry.seat": -0.15,
    "suspension.front.stiffness": 45000, "suspension.rear.stiffness": 36000,
    "suspension.front.damping": 3400, "suspension.rear.damping": 2500,
    "engine.mountStiffness": 510000, "engine.mountDamping": 1500, "engine.speed": 750, "engine.order": 2,
    "engine.unbalance": 0.00645, "tire.pressure": 250000, "tire.width": 0.195, "tire.rimDiameter": 0.381,
    "tire.damping": 0, "road.class": 3, "road.roughness": 256e-6, "road.waviness": 2,
    "road.minFrequency": 0.011, "road.maxFrequency": 2.83, "road.generator": 1, "road.cutoffFrequency": 0.011,
    "road.seed": 1, "solver.internalStep": 0.001, "comfort.startTime": 0, "tire.enveloping": 2,  # TandemCam
}
INPUTS = {"vehicle.speed": 16.6667, "road.heightInput": 0.0}
OUTPUTS = [
    "body.heave", "body.heaveVelocity", "body.heaveAcceleration", "body.pitch", "body.pitchRate",
    "body.pitchAcceleration", "seat.acceleration", "engine.heave", "engine.acceleration", "engine.force",
    "engine.mountTravel", "axle.front.heave", "axle.front.acceleration", "axle.rear.heave", "axle.rear.acceleration",
    "suspension.front.travel", "suspension.rear.travel", "tire.front.load", "tire.rear.load", "tire.liftOff",
    "road.front.height", "road.rear.height", "vehicle.distance",
    "comfort.seat.weightedAcceleration", "comfort.seat.runningRms", "comfort.seat.aw", "comfort.seat.mtvv",
    "comfort.seat.vdv", "comfort.seat.crestFactor", "comfort.pitch.aw", "comfort.overall", "comfort.reaction",
]
CALCULATED = ["tire.stiffness", "vehicle.frontAxleLoadShare", "road.effectiveRoughness"]

EXTERNAL = 4
ACCELERATIONS = ["body.heaveAcceleration", "body.pitchAcceleration", "seat.acceleration", "engine.acceleration",
                 "axle.front.acceleration", "axle.rear.acceleration"]
HEAVES = ["body.heave", "engine.heave", "axle.front.heave", "axle.rear.heave"]
DEFLECTIONS = ["suspension.front.travel", "suspension.rear.travel", "engine.mountTravel",
               "tire.front.load", "tire.rear.load", "body.pitch"]


def test_validate_fmu(fmu_path):
    """fmpy's validation (XML schema, names, ModelStructure, start values, causality/variability, units): clean."""
    import fmpy.validation

    problems = fmpy.validation.validate_fmu(str(fmu_path))
    assert problems == [], "\n".join(problems)


def test_interface_contract(model_description, variables):
    md = model_description
    assert md.fmiVersion == "2.0"
    assert md.modelName == "VehicleRide"
    assert md.coSimulation is not None and md.coSimulation.modelIdentifier == "VehicleRide"
    assert md.variableNamingConvention == "structured"
    de = md.defaultExperiment
    assert (float(de.startTime), float(de.stopTime), float(de.stepSize)) == (0.0, 60.0, 0.001)
    # Also every variable and capability whose absence the other suites would take for an external FMU.
    relied_on = [*PARAMETERS, *INPUTS, *OUTPUTS, *CALCULATED, *CONTACT_VARIABLES, *DAMPER_CURVE_VARIABLES]
    missing = [n for n in relied_on if n not in variables]
    assert not missing, f"missing variables: {missing}"
    capabilities = ("canGetAndSetFMUstate", "canSerializeFMUstate", "canHandleVariableCommunicationStepSize")
    undeclared = [c for c in capabilities if not getattr(md.coSimulation, c)]
    assert not undeclared, f"capabilities not declared: {undeclared}"
    wrong = {n: variables[n].causality for n in PARAMETERS if variables[n].causality != "parameter"}
    wrong |= {n: variables[n].causality for n in INPUTS if variables[n].causality != "input"}
    wrong |= {n: variables[n].causality for n in OUTPUTS if variables[n].causality != "output"}
    wrong |= {n: variables[n].causality for n in CALCULATED if variables[n].causality != "calculatedParameter"}
    assert not wrong, f"wrong causality: {wrong}"
    assert variables["tire.liftOff"].type == "Boolean"
    assert variables["road.generator"].type == "Enumeration"
    assert variables["road.class"].type == "Enumeration"


def test_defaults_match_spec(variables):
    """Start values are the spec's defaults (the analytic expectations elsewhere use the spec's vehicle)."""
    bad = {}
    for n, want in {**PARAMETERS, **INPUTS}.items():
        if n not in variables:
            continue  # reported by test_interface_contract
        got = float(variables[n].start)
        if not math.isclose(got, want, rel_tol=1e-4 if n == "vehicle.speed" else 1e-12, abs_tol=1e-15):
            bad[n] = (got, want)
    assert not bad, f"start values differ from the spec (got, spec): {bad}"


def test_calculated_parameters(slave):
    s = slave()
    veh = an.Vehicle()
    assert s.get("tire.stiffness") == pytest.approx(an.tire_stiffness(), rel=1e-9)
    front, rear = veh.static_axle_loads()
    assert s.get("vehicle.frontAxleLoadShare") == pytest.approx(front / (front + rear), rel=1e-9)
    assert s.get("road.effectiveRoughness") == pytest.approx(256e-6, rel=1e-12)


def test_default_experiment_runs(simulate, real_outputs):
    res = simulate()  # the model description's DefaultExperiment: 0 … 60 s
    assert res["time"][-1] == pytest.approx(60.0)
    assert len(res) > 100
    assert_finite(res, real_outputs)
    # the default road and engine do excite the vehicle
    assert np.std(res["seat.acceleration"]) > 0.1
    assert res["vehicle.distance"][-1] == pytest.approx(60.0 * 16.6667, rel=1e-4)


def _assert_static(s, height, when, tol_disp=1e-9, tol_acc=1e-7, tol_load=1e-4):
    got = {n: s.get(n) for n in HEAVES + ACCELERATIONS + DEFLECTIONS}
    bad = {}
    for n in HEAVES:
        if abs(got[n] - height) > tol_disp:
            bad[n] = got[n]
    for n in ACCELERATIONS:
        if abs(got[n]) > tol_acc:
            bad[n] = got[n]
    for n in DEFLECTIONS:
        tol = tol_load if n.startswith("tire") else tol_disp
        if abs(got[n]) > tol:
            bad[n] = got[n]
    assert not bad, f"not at static equilibrium with road height {height} m {when}: {bad}"


def test_start_at_static_equilibrium_external(slave):
    """External road at 0.05 m from the start: the FMU starts at static equilibrium (no start-up jolt), and stays."""
    s = slave({"road.generator": EXTERNAL, "engine.unbalance": 0.0}, initialize=False)
    s.initialize({"road.generator": EXTERNAL, "engine.unbalance": 0.0}, inputs={"road.heightInput": 0.05})
    assert s.get("road.front.height") == pytest.approx(0.05, abs=1e-15)
    assert s.get("road.rear.height") == pytest.approx(0.05, abs=1e-15), "rear wheel must start on the same height"
    _assert_static(s, 0.05, "at t = 0")
    for _ in range(200):
        s.set("road.heightInput", 0.05)
        s.step(0.01)
    _assert_static(s, 0.05, f"at t = {s.time:.2f} s", tol_disp=1e-9, tol_acc=1e-6, tol_load=1e-3)


def test_start_at_static_equilibrium_generated_road(slave):
    """Spectral road: at t = 0 the vehicle sits statically on the heights its tyres see at 0 and −L (the enveloping
    tyre's q_eff; the road itself with the point contact): zero dynamic loads, zero accelerations, zero deflections
    (a static offset of both wheels is a rigid-body motion)."""
    s = slave({"engine.unbalance": 0.0})
    qf, qr = s.get("road.front.effectiveHeight"), s.get("road.rear.effectiveHeight")
    assert qf != qr
    for n in ACCELERATIONS + [d for d in DEFLECTIONS if d != "body.pitch"]:
        tol = 1e-4 if n.startswith("tire") else 1e-9
        assert abs(s.get(n)) <= tol, f"{n} = {s.get(n)} at t = 0"
    veh = an.Vehicle()
    assert s.get("axle.front.heave") == pytest.approx(qf, abs=1e-12)
    assert s.get("axle.rear.heave") == pytest.approx(qr, abs=1e-12)
    assert s.get("body.pitch") == pytest.approx((qf - qr) / veh.L, abs=1e-12)


def test_external_road_follows_input_and_rear_replays(slave):
    """External road: the front height follows the input; the rear replays it one wheelbase later in distance.
    v·h = 13 mm divides L = 2.6 m exactly (200 samples), so the replay needs no interpolation between samples."""
    v, h, n = 13.0, 0.001, 3000
    L = an.Vehicle().L
    lag = round(L / (v * h))
    assert abs(lag * v * h - L) < 1e-12

    def road(x):  # smooth: a sine plus a cosine bump, in distance
        return 0.02 * np.sin(2 * np.pi * x / 5.0) + 0.03 * np.exp(-(((x - 10.0) / 1.5) ** 2))

    s = slave({"road.generator": EXTERNAL, "engine.unbalance": 0.0}, initialize=False)
    s.initialize({"road.generator": EXTERNAL, "engine.unbalance": 0.0},
                 inputs={"vehicle.speed": v, "road.heightInput": road(0.0)})
    xs, front_in, front_out, rear_out = [], [], [], []
    for k in range(n):
        x = s.get("vehicle.distance")
        s.set("road.heightInput", road(x))
        xs.append(x)
        front_in.append(road(x))
        front_out.append(s.get("road.front.height"))
        rear_out.append(s.get("road.rear.height"))
        s.step(h)
        assert np.isfinite(s.get("body.heave"))
    xs, front_in, front_out, rear_out = map(np.array, (xs, front_in, front_out, rear_out))
    assert np.allclose(xs, v * h * np.arange(n), atol=1e-9)
    problems = []
    err_front = np.abs(front_out - front_in)
    if err_front.max() >= 1e-12:
        lag1 = np.max(np.abs(front_out[1:] - front_in[:-1]))
        problems.append(f"road.front.height read right after setting road.heightInput differs from it by up to "
                        f"{err_front.max():.3e} m (it equals the previous step's input to {lag1:.1e} m)")
    err_rear = np.abs(rear_out[lag:] - front_in[:-lag])
    if err_rear.max() >= 1e-9:
        i = int(err_rear.argmax())
        shifted = np.max(np.abs(rear_out[lag + 1:] - front_in[:-lag - 1]))
        problems.append(f"road.rear.height(x) != road.heightInput(x − L): max error {err_rear.max():.3e} m at "
                        f"x = {xs[lag + i]:.3f} m (against the input one sample earlier: {shifted:.1e} m)")
    assert not problems, "\n".join(problems)


def test_external_step_settles_to_static_equilibrium(slave):
    """External road stepping from 0 to 0.05 m: after the transient the vehicle sits at 0.05 m, loads back to 0."""
    s = slave({"road.generator": EXTERNAL, "engine.unbalance": 0.0})
    times, peak_load = [], 0.0
    for k in range(2000):  # 20 s at 10 ms; step at 1 s
        s.set("road.heightInput", 0.0 if s.time < 1.0 - 1e-9 else 0.05)
        s.step(0.01)
        peak_load = max(peak_load, abs(s.get("tire.front.load")))
        times.append(s.time)
    assert peak_load > 1000.0, "the step input did not excite the front tyre"
    assert s.get("road.rear.height") == pytest.approx(0.05, abs=1e-12)
    _assert_static(s, 0.05, "19 s after the step", tol_disp=1e-7, tol_acc=1e-5, tol_load=0.05)


# --------------------------------------------------------------------------------------------------------------------
# Bad parameters: each case runs in a subprocess, so a crash of the FMU is a test failure, not a dead session.
# --------------------------------------------------------------------------------------------------------------------

BAD_CASES = [
    # (id, variable named in the log, start values set before initialization, inputs set in step mode)
    ("negative body mass", "body.mass", {"body.mass": -1.0}, {}),
    ("zero axle mass", "axle.front.mass", {"axle.front.mass": 0.0}, {}),
    ("NaN speed at start", "vehicle.speed", {"vehicle.speed": float("nan")}, {}),
    ("NaN speed in step mode", "vehicle.speed", {}, {"vehicle.speed": float("nan")}),
    ("negative speed in step mode", "vehicle.speed", {}, {"vehicle.speed": -1.0}),
    ("band inverted", "road.minFrequency", {"road.minFrequency": 3.0, "road.maxFrequency": 2.83}, {}),
    ("negative internal step", "solver.internalStep", {"solver.internalStep": -0.001}, {}),
    ("negative tyre pressure", "tire.pressure", {"tire.pressure": -1.0}, {}),
]


@pytest.mark.parametrize("case", BAD_CASES, ids=[c[0] for c in BAD_CASES])
def test_bad_parameter_gives_error(case, unzipdir):
    _, var, start, step_inputs = case
    payload = json.dumps({"unzipdir": str(unzipdir), "start": start, "step_inputs": step_inputs})
    r = subprocess.run([sys.executable, str(HERE / "abuse_case.py"), payload], capture_output=True, text=True,
                       timeout=120)
    assert r.returncode == 0, f"the process crashed or failed (rc {r.returncode}):\n{r.stdout}\n{r.stderr}"
    out = json.loads(r.stdout.strip().splitlines()[-1])
    assert out["error"] is not None, f"no FMI error for {start or step_inputs}; log: {out['messages']}"
    assert out["error"]["status"] == 3, f"expected fmi2Error (3), got {out['error']}"
    logged = [m for st, cat, m in out["messages"] if st >= 3]
    assert any(var in m for m in logged), f"no error message names {var!r}; error-level messages: {logged}"
    assert out["after"] == "ok", out["after"]


def test_default_experiment_returns_ok_from_every_step(unzipdir, model_description):
    """The status policy of physical events: the default experiment (60 s at 1 ms, the default road that throws the rear wheel)
    returns fmi2OK from every fmi2DoStep, so importers that stop at the first other status (fmusim, OMSimulator)
    run it to the end; the lift-offs are logged under logEvents, advisories as warning messages."""
    from slave import Slave

    s = Slave(unzipdir, model_description, name="default", logging=True)
    try:
        s.initialize({})
        de = model_description.defaultExperiment
        h = float(de.stepSize)
        n = int(round(float(de.stopTime) / h))
        statuses = {}
        for k in range(n):
            st = s.fmu.fmi2DoStep(s.fmu.component, k * h, h, 1)
            statuses[int(st)] = statuses.get(int(st), 0) + 1
        assert statuses == {0: n}, f"fmi2DoStep statuses (0 = fmi2OK): {statuses}"
        assert s.get("tire.liftOff") is True and s.get("tire.liftOffCount") > 0
        events = [m for st, c, m in s.messages if c == "logEvents" and "left the road" in m]
        assert len(events) == s.get("tire.liftOffCount"), (len(events), s.get("tire.liftOffCount"))
        assert all(st == 0 for st, c, _ in s.messages if c == "logEvents")
        print(f"\ndefault experiment: {n} steps, all fmi2OK; {len(events)} lift-offs, rear airborne "
              f"{s.get('tire.rear.airborneTime'):.4f} s")
    finally:
        s.free()


def test_tyre_lift_off_flagged(slave):
    """A tyre that leaves the road: tire.liftOff, the count, the event in logEvents (fmi2OK), the load never below
    minus the static axle load and the contact flags agreeing with it. Class A (RMS rear tyre load ≈ 0.4 kN against
    a 5.2 kN static load): no lift-off and nothing logged; class H at 30 m/s: lift-offs. With the linear tyre
    (tire.unilateralContact = false) the same road makes the tyre pull, which is reported once as a warning
    message while the step still returns fmi2OK."""
    front, rear = an.Vehicle().static_axle_loads()
    statics = {"front": front * an.G0, "rear": rear * an.G0}
    calm = slave({"road.class": 1, "engine.unbalance": 0.0}, name="calm")
    for _ in range(3000):
        calm.step(0.01)
    assert calm.get("tire.liftOff") is False and calm.get("tire.liftOffCount") == 0
    assert not [m for st, _, m in calm.messages if st >= 1 or "left the road" in m]
    for contact in (True, False):
        start = {"road.class": 8, "engine.unbalance": 0.0, "tire.unilateralContact": contact,
                 "suspension.stops": contact}
        rough = slave(start, name=f"rough{contact}", initialize=False)
        rough.initialize(start, inputs={"vehicle.speed": 30.0})
        peak = 0.0
        for _ in range(1000):
            st = rough.fmu.fmi2DoStep(rough.fmu.component, rough.time, 0.01, 1)
            rough.time += 0.01
            assert st == 0, f"fmi2DoStep returned {st}"
            for axle in ("front", "rear"):
                load = rough.get(f"tire.{axle}.load")
                peak = min(peak, load)
                if contact:
                    assert load >= -statics[axle] * (1 + 1e-12), f"{axle} load {load} below −{statics[axle]}"
                    if not rough.get(f"tire.{axle}.inContact"):
                        assert load == pytest.approx(-statics[axle], rel=1e-12)
        assert rough.get("tire.liftOff") is True
        warnings = [m for st, _, m in rough.messages if st == 1]
        if contact:
            assert rough.get("tire.liftOffCount") > 0
            assert rough.get("tire.front.airborneTime") + rough.get("tire.rear.airborneTime") > 0
            assert not [m for m in warnings if "lift" in m.lower()], warnings[:3]
        else:
            assert peak < -rear * an.G0, f"test premise: the linear tyre pulls on this road (min load {peak:.0f} N)"
            assert rough.get("tire.liftOffCount") == 0 and rough.get("tire.front.inContact") is True
            lift = [m for m in warnings if "lift-off" in m.lower()]
            assert len(lift) == 1, f"one lift-off advisory expected; warnings: {warnings[:5]}"
