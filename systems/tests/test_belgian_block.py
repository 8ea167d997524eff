"""The second SSP, ride-on-belgian-block: VehicleRide on the External road, fed RoadProfile.height, and
RoadProfile on the OpenCRG Belgian block (profile.sourceCode = 2, crg.fileIndex = 1, crg.v = 0.75 m, Repeat), at
the pavé study's 30 km/h, under libcosim and fmpy.ssp.

Both masters are Jacobi with one communication step of lag on the loop (test_system.py): the front wheel's road
during step i is RoadProfile.height after step i-1, the block at VehicleRide's distance after step i-2, so
front[2:] = z(730 m + distance[:-2], 0.75 m). The heights are checked against the numpy reader of the CRG file
(study/crg_surface.py), and bit for bit against VehicleRide's own OpenCRG road with the same settings."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

import fmpy_ssp
import ride_system
from profiles import PROFILES, belgian_block, external_height, on_the_block, table

H = 1e-3
SSP = "ride-on-belgian-block.ssp"
SPEED = 30 / 3.6  # the .ssd's vehicle.speed
V = 0.75  # the .ssd's crg.v
FIRST_U = 730.0  # the block's first u: crg.uStart unset
SIGNALS = [
    ("VehicleRide", "vehicle.distance"),
    ("VehicleRide", "road.heightInput"),
    ("VehicleRide", "road.front.height"),
    ("VehicleRide", "seat.acceleration"),
    ("VehicleRide", "comfort.overall"),
    ("RoadProfile", "distance"),
    ("RoadProfile", "height"),
]


@pytest.fixture(scope="module")
def surface():
    return belgian_block()


def libcosim_run(build: Path, tmp: Path, stop: float, edit=None) -> dict:
    d = ride_system.unpack(build / SSP, tmp / "belgian-block")
    if edit:
        ssd = d / "SystemStructure.ssd"
        ssd.write_text(edit(ssd.read_text()))
    return ride_system.simulate(d, stop, SIGNALS)


def rebind(text: str, parameter: str, kind: str, old: str, new: str) -> str:
    binding = f'<ssv:Parameter name="{parameter}"><ssv:{kind} value="{old}"/>'
    assert text.count(binding) == 1, parameter
    return text.replace(binding, binding.replace(f'"{old}"', f'"{new}"'))


def test_the_package_validates_against_the_ssp_1_0_schema(build, ssp_schema_errors):
    assert ssp_schema_errors(build / SSP) == []


@pytest.mark.parametrize("kmh", [30, 60])
def test_under_libcosim_the_front_wheel_rides_the_belgian_block(build, tmp_path, surface, kmh):
    """At the .ssd's 30 km/h and rebound to 60 km/h, the pavé study's cobblestone and proving-ground speeds."""
    stop = 4.0  # 33 m or 67 m: the 10 m block repeated three or six times
    speed = kmh / 3.6
    edit = None if kmh == 30 else (lambda t: rebind(t, "vehicle.speed", "Real", repr(SPEED), repr(speed)))
    run = libcosim_run(build, tmp_path, stop, edit)
    front, height, distance = run["VehicleRide.road.front.height"], run["RoadProfile.height"], run["VehicleRide.vehicle.distance"]
    # the loop: RoadProfile gets the distance one step behind, VehicleRide its height one step later
    assert np.array_equal(run["RoadProfile.distance"][1:], distance[:-1])
    assert np.array_equal(front[1:], height[:-1])
    assert np.array_equal(front, run["VehicleRide.road.heightInput"])
    assert distance[-1] == pytest.approx(speed * stop, rel=1e-12)
    checked = on_the_block(surface, front[2:], FIRST_U + distance[:-2], V)
    assert checked > 3900
    # libcosim reads the outputs after initialisation: the first two steps see the block at distance 0
    on_the_block(surface, front[:2], np.full(2, FIRST_U), V)
    # Neither the default table (what an ignored profile.sourceCode binding plays) nor the other track (an ignored
    # crg.v) passes: both differ by centimetres.
    xs, hs = table(PROFILES / "iso8608-class-c.csv")
    assert np.max(np.abs(front[2:] - external_height(xs, hs, distance[:-2]))) > 0.01
    assert np.max(np.abs(front[2:] - surface.height(FIRST_U + distance[:-2], -V))) > 0.01


def test_the_system_heights_are_vehicle_rides_own_opencrg_road_to_the_bit(build, tmp_path, slave):
    n = 3000
    run = libcosim_run(build, tmp_path, n * H)
    alone = slave(build / "VehicleRide.fmu")
    alone.start(**{"road.generator": 5, "road.crg.v": V, "road.crg.borderMode": 2, "vehicle.speed": SPEED})
    refs = [alone.vr("vehicle.distance"), alone.vr("road.front.height")]
    out = np.empty((n, 2))
    for i in range(n):
        alone.fmu.doStep(i * H, H)
        out[i] = alone.fmu.getReal(refs)
    # the same distances (the speed is constant, the road does not move the vehicle forward) ...
    assert np.array_equal(run["VehicleRide.vehicle.distance"], out[:, 0])
    # ... and RoadProfile's height after step i is VehicleRide's OpenCRG road at the distance after step i-1
    assert np.array_equal(run["RoadProfile.height"][1:], out[:-1, 1])


def test_the_source_binding_is_the_one_libcosim_applies(build, tmp_path):
    """Rebound to profile.sourceCode = 1 the same system plays the ISO table: the CRG check above tells them apart."""
    run = libcosim_run(build, tmp_path, 1.0, lambda t: rebind(t, "profile.sourceCode", "Integer", "2", "1"))
    front, distance = run["VehicleRide.road.front.height"], run["VehicleRide.vehicle.distance"]
    xs, hs = table(PROFILES / "iso8608-class-c.csv")
    assert np.array_equal(front[2:], external_height(xs, hs, distance[:-2]))


def test_fmpy_ssp_rides_the_same_block(build, tmp_path, surface):
    stop = 4.0
    run = fmpy_ssp.simulate(build / SSP, stop, H)
    front, distance = run["VehicleRide.road.front.height"], run["VehicleRide.vehicle.distance"]
    assert front[0] == 0.0  # fmpy.ssp starts the connectors at 0.0, not at RoadProfile's height after initialisation
    checked = on_the_block(surface, front[2:], FIRST_U + distance[:-2], V)
    assert checked > 3900
    libcosim = libcosim_run(build, tmp_path, stop)
    # fmpy's accumulated clock does not enter: the speed is a bound constant, so the distances are libcosim's
    d_distance = np.max(np.abs(distance - libcosim["VehicleRide.vehicle.distance"]))
    d_front = np.max(np.abs(front[2:] - libcosim["VehicleRide.road.front.height"][2:]))
    print(f"fmpy.ssp vs libcosim: max |d distance| {d_distance:.3g} m, max |d front height| {d_front:.3g} m")
    assert d_distance == 0.0 and d_front == 0.0
