"""Run the SSP build/ride-on-measured-road.ssp with libcosim (libcosimpy) and judge the ride (ISO 2631-1).

`python systems/ride_system.py [--vehicle NAME] [--stop T] [--ssp PATH] [--out DIR]` (or scripts/system-run):
writes DIR/ride-on-measured-road-NAME.csv (every communication point) and DIR/ride-on-measured-road-NAME.json
(the comfort figures and the verdict). NAME is a parameter set in the SSP's parameters/ (family-car, sports-car);
it replaces the one SystemStructure.ssd binds to VehicleRide in an extracted copy of the package, because
libcosim applies a component's first parameter set and libcosimpy 0.0.6 cannot name another.

libcosim ignores FMI 2.0 Enumeration variables, so the system uses VehicleRide's Integer twins: the parameter sets
choose the External road by road.generatorCode = 4, and the verdict is comfort.reactionCode (1 … 6) as the FMU
computes it, named by the FMU's own ComfortReaction items.
"""

from __future__ import annotations

import argparse
import json
import re
import sys
import tempfile
import time
import zipfile
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
SSP = ROOT / "build" / "ride-on-measured-road.ssp"
DEFAULT_VEHICLE = "family-car"
NS = 1_000_000_000

# (component, variable) recorded after every step, in the CSV's column order.
SIGNALS = [
    ("DriveCycle", "speed"),
    ("DriveCycle", "distance"),
    ("VehicleRide", "vehicle.speed"),
    ("VehicleRide", "vehicle.distance"),
    ("RoadProfile", "distance"),
    ("RoadProfile", "height"),
    ("VehicleRide", "road.heightInput"),
    ("VehicleRide", "road.front.height"),
    ("VehicleRide", "road.rear.height"),
    ("VehicleRide", "body.heave"),
    ("VehicleRide", "body.pitch"),
    ("VehicleRide", "seat.acceleration"),
    ("VehicleRide", "comfort.seat.aw"),
    ("VehicleRide", "comfort.seat.vdv"),
    ("VehicleRide", "comfort.seat.mtvv"),
    ("VehicleRide", "comfort.pitch.aw"),
    ("VehicleRide", "comfort.overall"),
    ("VehicleRide", "comfort.reactionCode"),
]

def reaction_labels(ssp_or_dir: Path) -> dict[int, str]:
    """{1: 'not uncomfortable', …}: the ComfortReaction items of the packaged VehicleRide.fmu, in words."""
    import io
    import xml.etree.ElementTree as ET

    def fmu_bytes() -> bytes:
        if ssp_or_dir.is_dir():
            return (ssp_or_dir / "resources" / "VehicleRide.fmu").read_bytes()
        with zipfile.ZipFile(ssp_or_dir) as z:
            return z.read("resources/VehicleRide.fmu")

    with zipfile.ZipFile(io.BytesIO(fmu_bytes())) as fmu:
        md = ET.fromstring(fmu.read("modelDescription.xml"))
    items = md.findall(".//SimpleType[@name='ComfortReaction']/Enumeration/Item")
    return {int(i.get("value")): re.sub(r"(?<!^)(?=[A-Z])", " ", i.get("name")).lower() for i in items}


def vehicles(ssp: Path) -> list[str]:
    with zipfile.ZipFile(ssp) as z:
        return sorted(Path(n).stem for n in z.namelist() if n.startswith("parameters/") and n.endswith(".ssv"))


def unpack(ssp: Path, into: Path) -> Path:
    """The SSP unpacked into `into` (libcosimpy loads a system from a folder)."""
    with zipfile.ZipFile(ssp) as z:
        z.extractall(into)
    return into


def extract(ssp: Path, vehicle: str, into: Path) -> Path:
    """The SSP unpacked into `into`, its VehicleRide binding pointing at parameters/<vehicle>.ssv."""
    known = vehicles(ssp)
    if vehicle not in known:
        raise SystemExit(f"system-run: --vehicle {vehicle!r} is no parameter set of {ssp.name} (known: {', '.join(known)})")
    unpack(ssp, into)
    ssd = into / "SystemStructure.ssd"
    text = ssd.read_text(encoding="utf-8")
    new, n = re.subn(r'source="parameters/[^"]+\.ssv"', f'source="parameters/{vehicle}.ssv"', text)
    if n != 1:
        raise SystemExit(f"system-run: {ssd.name} binds {n} parameter sets from parameters/, expected exactly one")
    ssd.write_text(new, encoding="utf-8")
    return into


def stop_time(ssd: Path) -> float:
    m = re.search(r'<ssd:DefaultExperiment[^>]*stopTime="([^"]+)"', ssd.read_text(encoding="utf-8"))
    return float(m.group(1)) if m else 60.0


def step_size(ssd: Path) -> float:
    m = re.search(r'baseStepSize="([^"]+)"', ssd.read_text(encoding="utf-8"))
    return float(m.group(1)) if m else 1e-3


def simulate(system_dir: Path, stop: float | None = None, signals=SIGNALS) -> dict:
    """Runs the unpacked system with libcosim; returns {'time': array, 'Component.variable': array, ...}."""
    from libcosimpy.CosimExecution import CosimExecution
    from libcosimpy.CosimLogging import CosimLogLevel, log_output_level
    from libcosimpy.CosimObserver import CosimObserver

    log_output_level(CosimLogLevel.ERROR)
    ssd = system_dir / "SystemStructure.ssd"
    stop = stop_time(ssd) if stop is None else stop
    h_ns = round(step_size(ssd) * NS)
    n_steps = round(stop * NS) // h_ns
    try:
        execution = CosimExecution.from_ssp_file(str(system_dir))
    except AssertionError:  # libcosimpy 0.0.6 asserts on a NULL execution and drops libcosim's reason
        from libcosimpy._internal import get_last_error_message

        raise RuntimeError(f"libcosim cannot load the system {system_dir}: {get_last_error_message()}") from None
    index = {s.name.decode(): s.index for s in execution.slave_infos()}
    refs = {}
    for comp, var in signals:
        found = {v.name.decode(): v.reference for v in execution.slave_variables(index[comp])}
        refs[(comp, var)] = (index[comp], found[var])
    observer = CosimObserver.create_last_value()
    execution.add_observer(observer)
    found_types = {
        (comp, v.name.decode()): v.type for comp in {c for c, _ in signals} for v in execution.slave_variables(index[comp])
    }
    # Grouped by slave and type (libcosim: 0 Real, 1 Integer), one observer call per group and step.
    by_slave: dict[tuple[int, int], list[tuple[int, int]]] = {}
    for k, (comp, var) in enumerate(signals):
        slave, ref = refs[(comp, var)]
        by_slave.setdefault((slave, found_types[(comp, var)]), []).append((k, ref))
    readers = {0: observer.last_real_values, 1: observer.last_integer_values}
    out = np.empty((n_steps, len(signals)))
    for i in range(n_steps):
        if not execution.step():
            raise RuntimeError(f"libcosim stopped at step {i + 1} of {n_steps}: {execution.status()}")
        for (slave, kind), cols in by_slave.items():
            values = readers[kind](slave, [r for _, r in cols])
            for (k, _), v in zip(cols, values):
                out[i, k] = v
    result = {"time": (np.arange(1, n_steps + 1) * h_ns) / NS}
    for k, (comp, var) in enumerate(signals):
        result[f"{comp}.{var}"] = out[:, k]
    return result


def verdict(result: dict, vehicle: str, labels: dict[int, str]) -> dict:
    last = {k: float(v[-1]) for k, v in result.items() if k.startswith("VehicleRide.comfort.")}
    level = int(last.pop("VehicleRide.comfort.reactionCode"))
    label = labels[level]
    return {
        "vehicle": vehicle,
        "stop_time_s": float(result["time"][-1]),
        "distance_m": float(result["VehicleRide.vehicle.distance"][-1]),
        **{k.removeprefix("VehicleRide."): v for k, v in last.items()},
        "reaction": level,
        "verdict": f"ISO 2631-1 Annex C: {label} (a_v = {last['VehicleRide.comfort.overall']:.3f} m/s2)",
    }


def write_csv(result: dict, path: Path) -> None:
    names = list(result)
    data = np.column_stack([result[n] for n in names])
    np.savetxt(path, data, delimiter=",", header=",".join(names), comments="", fmt="%.17g")


def main(argv=None) -> int:
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("--vehicle", default=DEFAULT_VEHICLE, help="parameter set in the SSP's parameters/ (default family-car)")
    p.add_argument("--stop", type=float, default=None, help="stop time, s (default: the SSD's DefaultExperiment)")
    p.add_argument("--ssp", type=Path, default=SSP)
    p.add_argument("--out", type=Path, default=ROOT / "build")
    a = p.parse_args(argv)
    if not a.ssp.is_file():
        raise SystemExit(f"system-run: {a.ssp} is missing; ./fmu-build writes it")
    with tempfile.TemporaryDirectory(prefix="ride-system-") as tmp:
        system = extract(a.ssp, a.vehicle, Path(tmp))
        start = time.perf_counter()
        result = simulate(system, a.stop)
        wall = time.perf_counter() - start
        labels = reaction_labels(system)
    a.out.mkdir(parents=True, exist_ok=True)
    stem = a.out / f"ride-on-measured-road-{a.vehicle}"
    write_csv(result, stem.with_suffix(".csv"))
    v = verdict(result, a.vehicle, labels)
    v["wall_time_s"] = round(wall, 2)
    stem.with_suffix(".json").write_text(json.dumps(v, indent=2) + "\n")
    print(f"{stem.with_suffix('.csv')}\n{stem.with_suffix('.json')}\n{v['verdict']}, {v['distance_m']:.1f} m, "
          f"{len(result['time'])} steps in {wall:.1f} s")
    return 0


if __name__ == "__main__":
    sys.exit(main())
