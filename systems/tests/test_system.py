"""The SSP system ride-on-measured-road under libcosim (libcosimpy 0.0.6), against single-FMU fmpy runs.

How libcosim's fixed-step algorithm moves values (Jacobi): every unit steps from t_i with the inputs it was given,
then the outputs are read and passed on for the next step. So VehicleRide's step i uses DriveCycle's speed at t_i
and road.heightInput = RoadProfile.height after step i-1, which RoadProfile computed from the distance it was given
for that step, VehicleRide's distance at t_(i-1): the height fed at t_i is the profile one communication step
behind the distance at t_i (h v = 1.7 cm at 60 km/h and h = 1 ms; at t_0 and t_1 both at the initial distance),
the price of the loop VehicleRide -> RoadProfile -> VehicleRide. The reference loops below feed the same values at
the same points, so they must agree bit for bit.

libcosim ignores FMI 2.0 Enumerations, so the parameter sets choose the External road by the Integer twin
road.generatorCode = 4, which libcosim applies; the single-FMU references set the same parameter set.
"""

from __future__ import annotations

import subprocess
import sys
import xml.etree.ElementTree as ET
import zipfile
from pathlib import Path

import numpy as np
import pytest

import ride_system
from profiles import CYCLES, PROFILES, cycle_integral, external_height, table

H = 1e-3
VEHICLE = [
    "vehicle.speed",
    "vehicle.distance",
    "road.heightInput",
    "road.front.height",
    "road.rear.height",
    "body.heave",
    "body.pitch",
    "seat.acceleration",
    "comfort.seat.aw",
    "comfort.overall",
]
SIGNALS = (
    [("DriveCycle", "speed"), ("DriveCycle", "distance"), ("RoadProfile", "distance"), ("RoadProfile", "height")]
    + [("VehicleRide", v) for v in VEHICLE]
    + [("VehicleRide", "comfort.reactionCode")]
)


def system(build: Path, tmp: Path, vehicle="family-car", cycle=None, stop=20.0, edit=None) -> dict:
    """A libcosim run of the packaged SSP, optionally with another drive cycle or an edited SSD."""
    d = ride_system.extract(build / "ride-on-measured-road.ssp", vehicle, tmp / f"ssp-{vehicle}-{cycle}")
    ssd = d / "SystemStructure.ssd"
    text = ssd.read_text()
    if cycle:
        text = with_cycle(text, cycle)
    if edit:
        text = edit(text)
    ssd.write_text(text)
    return ride_system.simulate(d, stop, SIGNALS)


# DriveCycle's cycle.fileIndex numbers (its description; fmus/drive-cycle/tests/shipped.rs checks the list).
CYCLE_INDEX = {"accelerate-cruise-brake.csv": 1, "braking.csv": 2, "constant-60kmh.csv": 3}


def with_cycle(ssd_text: str, cycle: str) -> str:
    """The .ssd binding DriveCycle's cycle.fileIndex to `cycle` instead of the default cycle (1)."""
    old = '<ssv:Parameter name="cycle.fileIndex"><ssv:Integer value="1"/>'
    assert ssd_text.count(old) == 1
    return ssd_text.replace(old, old.replace('"1"', f'"{CYCLE_INDEX[cycle]}"'))


def vehicle_parameters(build: Path, vehicle: str) -> dict:
    """The parameter set's Real and Integer values, by name."""
    with zipfile.ZipFile(build / "ride-on-measured-road.ssp") as z:
        root = ET.fromstring(z.read(f"parameters/{vehicle}.ssv"))
    ns = {"ssv": "http://ssp-standard.org/SSP1/SystemStructureParameterValues"}
    out = {}
    for p in root.iterfind(".//ssv:Parameter", ns):
        for kind, conv in (("Real", float), ("Integer", int)):
            e = p.find(f"ssv:{kind}", ns)
            if e is not None:
                out[p.get("name")] = conv(e.get("value"))
    return out


def single_fmu_loop(slave, build, params, speeds, n_steps, profile=None, lag=True) -> dict:
    """VehicleRide alone in fmpy; a Python loop feeds speeds[i] and the profile's height into road.heightInput at
    every communication point t_i = i h, with libcosim's lag (the distance at t_(i-1)) or without (at t_i)."""
    s = slave(build / "VehicleRide.fmu")
    s.start(**params, **{"vehicle.speed": speeds[0]})
    vr = {n: s.vr(n) for n in VEHICLE}
    xs, hs = profile if profile else table(PROFILES / "iso8608-class-c.csv")
    distance = [s.get("vehicle.distance")]
    out = np.empty((n_steps, len(VEHICLE)))
    fed = np.empty(n_steps)
    for i in range(n_steps):
        x = distance[max(i - 1, 0)] if lag else distance[i]
        fed[i] = float(external_height(xs, hs, x))
        s.fmu.setReal([vr["vehicle.speed"], vr["road.heightInput"]], [speeds[i], fed[i]])
        s.fmu.doStep(i * H, H)
        out[i] = s.fmu.getReal([vr[n] for n in VEHICLE])
        distance.append(out[i, 1])
    reaction = s.get("comfort.reaction")
    s.close()
    res = {f"VehicleRide.{n}": out[:, k] for k, n in enumerate(VEHICLE)}
    res["fed"] = fed
    res["reaction"] = reaction
    return res


def first_speed(cycle: str) -> float:
    return float(table(CYCLES / cycle)[1][0])


def test_the_ssd_and_parameter_sets_validate_against_the_ssp_1_0_schema(build, ssp_schema_errors, tmp_path):
    ssp = build / "ride-on-measured-road.ssp"
    with zipfile.ZipFile(ssp) as z:
        assert len([n for n in z.namelist() if n.endswith(".ssv")]) == 2
        ssd = z.read("SystemStructure.ssd").decode()
    assert ssp_schema_errors(ssp) == []
    # The schema does reject a broken description: a connector of no kind the standard knows, a connection
    # without its start connector.
    for old, new in [('kind="output"', 'kind="sideways"'), ('startConnector="speed"', "")]:
        broken = tmp_path / "broken.ssp"
        with zipfile.ZipFile(broken, "w") as z:
            z.writestr("SystemStructure.ssd", ssd.replace(old, new, 1))
        assert ssp_schema_errors(broken) != [], old


def test_an_unknown_variable_in_a_connection_is_libcosims_error_not_a_crash(build, tmp_path):
    d = ride_system.extract(build / "ride-on-measured-road.ssp", "family-car", tmp_path / "bad")
    ssd = d / "SystemStructure.ssd"
    ssd.write_text(ssd.read_text().replace('"vehicle.speed"', '"vehicle.sped"'))
    # In a subprocess, in case libcosim crashed the interpreter.
    code = f"import sys; sys.path.insert(0, {str(ride_system.ROOT / 'systems')!r}); import ride_system; ride_system.simulate(ride_system.Path({str(d)!r}), 0.01)"

    r = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=120)
    print(r.stderr[-600:])
    assert r.returncode == 1, (r.returncode, r.stderr[-2000:])  # a Python exception, not a signal
    assert "RuntimeError: libcosim cannot load the system" in r.stderr
    assert "vehicle.sped" in r.stderr, r.stderr[-2000:]


@pytest.mark.parametrize("vehicle", ["family-car", "sports-car"])
def test_the_system_run_equals_a_single_fmu_run_fed_the_same_profile(build, slave, tmp_path, vehicle):
    n = 20_000
    sysrun = system(build, tmp_path, vehicle)
    # The speeds libcosim passed: DriveCycle's output at t_i (at t_0 after initialisation: the table's first row).
    speeds = np.concatenate([[first_speed("accelerate-cruise-brake.csv")], sysrun["DriveCycle.speed"][:-1]])
    params = vehicle_parameters(build, vehicle)
    assert params["road.generatorCode"] == 4  # External, in the single-FMU run as in the system
    ref = single_fmu_loop(slave, build, params, speeds, n)
    assert np.array_equal(sysrun["VehicleRide.vehicle.speed"], speeds)
    # RoadProfile in the system computed, and libcosim fed, exactly what the Python loop computed and fed.
    assert np.array_equal(sysrun["VehicleRide.road.heightInput"], ref["fed"])
    # RoadProfile.height after step i is the profile at VehicleRide's distance at t_i, fed for step i + 1.
    assert np.array_equal(sysrun["RoadProfile.height"][:-1], ref["fed"][1:])
    diffs = {k: float(np.max(np.abs(sysrun[k] - ref[k]))) for k in ref if k.startswith("VehicleRide.")}
    print(vehicle, diffs)
    for k, d in diffs.items():
        assert d == 0.0, (k, d)
    # The verdict libcosim read (the Integer twin) is the single-FMU run's Enumeration.
    assert sysrun["VehicleRide.comfort.reactionCode"][-1] == ref["reaction"]


def test_under_libcosim_the_vehicle_rides_roadprofiles_profile(build, tmp_path):
    """The exact check: VehicleRide's front road height during step i is RoadProfile.height after step i-1, the
    profile (the External rule in numpy) at VehicleRide's distance of t_(i-1); nothing of the Spectral road."""
    sysrun = system(build, tmp_path, stop=10.0)
    front, height = sysrun["VehicleRide.road.front.height"], sysrun["RoadProfile.height"]
    assert np.array_equal(front[1:], height[:-1])
    assert np.array_equal(front, sysrun["VehicleRide.road.heightInput"])
    xs, hs = table(PROFILES / "iso8608-class-c.csv")
    distance = sysrun["VehicleRide.vehicle.distance"]
    assert np.array_equal(sysrun["RoadProfile.distance"][1:], distance[:-1])
    assert np.array_equal(front[2:], external_height(xs, hs, distance[:-2]))
    # Not a flat or constant road either: the profile moves the wheel by centimetres over these 10 s (≈ 70 m).
    assert np.ptp(front) > 0.01, np.ptp(front)


def test_a_constant_speed_cycle_reproduces_the_constant_speed_run(build, slave, tmp_path):
    cycle = "constant-60kmh.csv"
    assert first_speed(cycle) == 60.0 / 3.6  # the FMU's default speed, to the bit
    sysrun = system(build, tmp_path, cycle=cycle)
    n = len(sysrun["time"])
    # The single-FMU run at the constant 60 km/h (not the speeds the system recorded), on the same profile.
    ref = single_fmu_loop(slave, build, vehicle_parameters(build, "family-car"), np.full(n, 60.0 / 3.6), n)
    assert np.all(sysrun["VehicleRide.vehicle.speed"] == 60.0 / 3.6)
    for name in (k for k in ref if k.startswith("VehicleRide.")):
        assert np.array_equal(sysrun[name], ref[name]), (name, np.max(np.abs(sysrun[name] - ref[name])))


def test_a_braking_cycle_ends_at_rest_with_the_tables_distance(build, tmp_path):
    cycle = "braking.csv"
    sysrun = system(build, tmp_path, cycle=cycle, stop=20.0)
    ts, vs = table(CYCLES / cycle)
    exact = cycle_integral(ts, vs, 20.0)
    assert exact == pytest.approx(60 / 3.6 * (5 + 8 / 2), rel=1e-15)  # 150 m: 5 s at 60 km/h, 8 s braking
    assert sysrun["DriveCycle.speed"][-1] == 0.0
    assert sysrun["VehicleRide.vehicle.speed"][-1] == 0.0
    assert sysrun["DriveCycle.distance"][-1] == pytest.approx(exact, abs=1e-9)
    # VehicleRide holds each step's speed v(t_i) (zero-order hold): its distance is the left Riemann sum, which
    # for a piecewise-linear speed with corners on the grid is the integral minus h/2 (v(T) - v(0)).
    riemann = exact - H / 2 * (vs[-1] - vs[0])
    got = sysrun["VehicleRide.vehicle.distance"][-1]
    print(f"braking: table {exact:.12f} m, DriveCycle {sysrun['DriveCycle.distance'][-1]:.12f} m, "
          f"VehicleRide {got:.12f} m (left Riemann sum {riemann:.12f} m)")
    assert got == pytest.approx(riemann, abs=1e-9)


def test_the_verdicts_integer_twin_is_the_fmus_comfort_reaction(build):
    """comfort.reactionCode, which system-run reports, equals the Enumeration comfort.reaction over several bands,
    and system-run names the levels by the packaged FMU's ComfortReaction items."""
    import fmpy

    seen = set()
    for road_class in range(1, 8):
        r = fmpy.simulate_fmu(
            str(build / "VehicleRide.fmu"),
            start_values={"road.class": road_class},
            stop_time=4.0,
            output_interval=4.0,
            output=["comfort.overall", "comfort.reaction", "comfort.reactionCode"],
        )
        code, enum = int(r["comfort.reactionCode"][-1]), int(r["comfort.reaction"][-1])
        assert code == enum, (road_class, r["comfort.overall"][-1], code, enum)
        seen.add(code)
    assert len(seen) >= 4, seen  # the check covers several bands, not one
    labels = ride_system.reaction_labels(build / "ride-on-measured-road.ssp")
    assert labels[1] == "not uncomfortable" and labels[3] == "fairly uncomfortable" and sorted(labels) == [1, 2, 3, 4, 5, 6]


def fmpy_master(slave, build, params, cycle, n_steps) -> dict:
    """The three FMUs under a Python master with libcosim's schedule (all step from t_i, then outputs are passed
    on), in fmpy, with the same parameter set (road.generatorCode = 4, External)."""
    dc, rp, vr = slave(build / "DriveCycle.fmu"), slave(build / "RoadProfile.fmu"), slave(build / "VehicleRide.fmu")
    dc.start(**{"cycle.file": cycle})
    rp.start()
    vr.start(**params)
    names = [f"VehicleRide.{v}" for v in VEHICLE]
    out = np.empty((n_steps, len(VEHICLE)))
    speeds = np.empty(n_steps)
    # Initialisation: the connections resolved in dependency order.
    vr.set(**{"vehicle.speed": dc.get("speed")})
    rp.set(distance=vr.get("vehicle.distance"))
    vr.set(**{"road.heightInput": rp.get("height")})
    vr_refs = [vr.vr(v) for v in VEHICLE]
    for i in range(n_steps):
        speeds[i] = vr.get("vehicle.speed")
        for s in (dc, rp, vr):
            s.fmu.doStep(i * H, H)
        speed, height = dc.get("speed"), rp.get("height")
        out[i] = vr.fmu.getReal(vr_refs)
        vr.set(**{"vehicle.speed": speed, "road.heightInput": height})
        rp.set(distance=out[i, 1])
    for s in (dc, rp, vr):
        s.close()
    return {"speeds": speeds, **{n: out[:, k] for k, n in enumerate(names)}}


def test_external_road_path_equals_the_single_fmu_run_and_the_lag_is_measured(build, slave):
    n = 20_000
    params = vehicle_parameters(build, "family-car")
    assert params["road.generatorCode"] == 4
    master = fmpy_master(slave, build, params, "accelerate-cruise-brake.csv", n)
    ref = single_fmu_loop(slave, build, params, master["speeds"], n)
    for k in ref:
        if k.startswith("VehicleRide."):
            assert np.array_equal(master[k], ref[k]), (k, np.max(np.abs(master[k] - ref[k])))
    # External: the front wheel's road is the height fed at the step's start.
    assert np.array_equal(ref["VehicleRide.road.front.height"], ref["fed"])
    # The same run fed without libcosim's lag (the profile at the distance at t_i): what the loop through
    # RoadProfile costs. Figures printed; the bound is the one measured here, with a margin.
    ideal = single_fmu_loop(slave, build, params, master["speeds"], n, lag=False)
    seat = master["VehicleRide.seat.acceleration"]
    d_seat = float(np.max(np.abs(seat - ideal["VehicleRide.seat.acceleration"])))
    rms_seat = float(np.sqrt(np.mean(seat**2)))
    aw, aw_ideal = master["VehicleRide.comfort.overall"][-1], ideal["VehicleRide.comfort.overall"][-1]
    print(f"profile at the distance of t_(i-1) vs t_i: max |d seat.acceleration| = {d_seat:.4g} m/s2 (RMS {rms_seat:.4g}), "
          f"comfort.overall {aw:.6f} vs {aw_ideal:.6f} m/s2 ({(aw - aw_ideal) / aw_ideal:+.3%})")
    assert abs(aw - aw_ideal) / aw_ideal < 1e-3  # measured: 2e-5 (family car, first 20 s of the default cycle)
