"""Run an SSP with fmpy's own SSP master (fmpy.ssp.simulation.simulate_ssp, fmpy 0.3.32), the second master of
the system tests beside libcosim.

What that master does and does not do, read from its source (fmpy/ssp/simulation.py):
- it reads the .ssd (validated against the SSP 1.0 schema), its components, connectors and connections, and the
  parameter bindings (inline and .ssv files) into fmpy.ssp.ssd objects;
- but it never applies those bindings: it sets only the one ParameterSet passed as `parameter_set`, whose names it
  expects prefixed by the component ("VehicleRide.body.mass"), and only Real, Integer, Enumeration and Boolean
  values (a String raises "Unsupported type");
- it ignores the DefaultExperiment and the vendor annotations (stop time 1 s, step stop/100 unless given);
- it starts every connector at 0.0 rather than at the outputs after initialisation, steps the components in the
  .ssd's order, each from the inputs of the previous communication point (Jacobi, as libcosim), and passes
  accumulated times (t += h) instead of i h;
- it records only the connectors declared in the .ssd, after each step, at the step's start time.
So `bound_parameters` below hands it the .ssd's own bindings, in its naming, as the binding step it lacks.
"""

from __future__ import annotations

import zipfile
from pathlib import Path

import numpy as np


def bound_parameters(ssp: Path):
    """Every parameter the .ssd binds to a component (inline or from an .ssv), as one fmpy ParameterSet with the
    component-prefixed names fmpy.ssp sets."""
    from fmpy.ssp.ssd import Parameter, ParameterSet, find_components, read_ssd

    out = ParameterSet(name="bindings")
    for component in find_components(read_ssd(str(ssp)).system):
        for binding in component.parameterBindings:
            for values in binding.parameterValues:
                for p in values.parameters:
                    name = f"{component.name}.{p.name}"
                    out.parameters.append(Parameter(name=name, type=p.type, value=p.value, unit=p.unit))
    return out


def pack(system_dir: Path, ssp: Path) -> Path:
    """An unpacked system zipped again (fmpy.ssp reads only .ssp archives)."""
    with zipfile.ZipFile(ssp, "w", zipfile.ZIP_DEFLATED) as z:
        for f in sorted(system_dir.rglob("*")):
            if f.is_file():
                z.write(f, f.relative_to(system_dir).as_posix())
    return ssp


def simulate(ssp: Path, stop: float, step: float, bind: bool = True) -> dict:
    """fmpy.ssp's run of `ssp`, with the .ssd's bindings (bind=True) or as fmpy leaves it (bind=False); returns
    {'time': the step's end times, 'Component.connector': values after each step}, the first round(stop/step)
    steps (accumulated times may add one more)."""
    from fmpy.ssp.simulation import simulate_ssp

    params = bound_parameters(ssp) if bind else None
    rows = simulate_ssp(str(ssp), stop_time=stop, step_size=step, parameter_set=params)
    n = round(stop / step)
    out = {"time": np.arange(1, n + 1) * step}
    for name in rows.dtype.names[1:]:
        out[name] = np.asarray(rows[name][:n], dtype=float)
    return out
