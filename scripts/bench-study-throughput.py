#!/usr/bin/env python3
"""Throughput of the studies: what one optimiser evaluation costs in the FMU and through the study runner, and what
Dask workers add. Prints figures and the targets beside them; asserts nothing about time.

    .venv/bin/python scripts/bench-study-throughput.py [--quick] [--fmu build/VehicleRide.fmu]

Runs are those of the default optimisation (`python -m study optimize`: 40 s drives, class C at 40/60/80 km/h, road
seeds 1 and 2, the FMU's default suspension), each one fmi2DoStep read through the run statistics.
  * the FMU's own compute: fmi2DoStep over the whole drive alone, and the instance's whole life (fmi2Instantiate to
    fmi2FreeInstance: start values, initialisation with the road's first segments, the step, the reads), called
    through fmpy's FMU2Slave with nothing else around it; with the library kept loaded between instances (its
    road-segment and discretisation stores warm) and with the library loaded and unloaded per instance;
  * wall per run: `study.runner.run_one`, everything included (start values, the step, the reads), on the
    process's kept instance (reset between runs), and on a fresh instance per run;
  * serial runs/s, and runs/s on a LocalCluster of 1 and 2 worker processes, tasks batched as the optimiser does
    (`study.optimize.designs_per_task`: two tasks per worker), cluster start excluded; the speed-ups against serial;
  * where a worker's time goes: each run's wall and CPU time (its thread's) as measured where it ran, the workers'
    wall outside the runs per task, and the CPU seconds beside the runs' own, per task: in the worker and nanny
    processes and in this one (client and scheduler). CPU seconds depend little on the machine's load.
--quick: 10 s drives and a few runs (the profile ./scripts/test runs, so the script cannot rot)."""

from __future__ import annotations

import argparse
import shutil
import statistics
import sys
import time
from pathlib import Path

import psutil

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from study.optimize import build_problem, designs_per_task  # noqa: E402
from study.runner import DEFAULT_FMU, Executor, run_one, uses_statistics  # noqa: E402

TARGET_OPTIMISE_S = 150.0  # the default optimisation, serial, on this 2-core machine
TARGET_WALL_RATIO = 1.5  # wall per run / the FMU's own compute
TARGET_SPEEDUP_2 = 1.7  # 2 workers against serial, on an idle machine


def fmu_compute(fmu: Path, spec, repeats: int, keep_loaded: bool) -> tuple:
    """Seconds of fmi2DoStep over the whole drive and of the instance's life, one instance per repeat. keep_loaded:
    a second handle keeps the library (and its process-wide stores) loaded between instances, after one unmeasured
    instance; otherwise each instance loads and unloads it, as fmpy's simulate_fmu does."""
    import ctypes

    import fmpy
    from fmpy.fmi2 import FMU2Slave

    md = fmpy.read_model_description(str(fmu), validate=False)
    unzip = fmpy.extract(str(fmu))
    refs = {v.name: v for v in md.modelVariables}
    values = {"solver.internalStep": 0.001, "comfort.startTime": spec.settle, **spec.values}
    steps, lives = [], []
    outputs = [v.valueReference for v in md.modelVariables if v.causality == "output" and v.type == "Real"]
    pin = None
    for _ in range(repeats + keep_loaded):
        s = FMU2Slave(guid=md.guid, unzipDirectory=unzip, modelIdentifier=md.coSimulation.modelIdentifier,
                      instanceName="bench")
        if keep_loaded and pin is None:
            pin = ctypes.CDLL(s.dll._name)
        t_life = time.perf_counter()
        s.instantiate()
        s.setupExperiment(startTime=0.0)
        s.enterInitializationMode()
        for name, v in values.items():
            var = refs[name]
            if var.type == "Real":
                s.setReal([var.valueReference], [float(v)])
            elif var.type == "Boolean":
                s.setBoolean([var.valueReference], [bool(v)])
            else:
                s.setInteger([var.valueReference], [int(v)])
        s.exitInitializationMode()
        t0 = time.perf_counter()
        s.doStep(currentCommunicationPoint=0.0, communicationStepSize=spec.duration)
        steps.append(time.perf_counter() - t0)
        s.getReal(outputs)
        s.terminate()
        s.freeInstance()
        lives.append(time.perf_counter() - t_life)
    shutil.rmtree(unzip, ignore_errors=True)
    return statistics.median(steps[keep_loaded:]), statistics.median(lives[keep_loaded:])


def cpu_seconds(processes) -> float:
    total = 0.0
    for p in processes:
        try:
            t = p.cpu_times()
            total += t.user + t.system
        except psutil.NoSuchProcess:
            pass
    return total


class Throughput:
    """One timed `Executor.map` of the specs: runs/s, and each run's wall and CPU seconds as the runner measured them
    where it ran; the CPU seconds of this process (client and scheduler) and of its children (the workers and their
    nannies) over the map."""

    def __init__(self, fmu: Path, specs, chunk: int, workers: int, **executor):
        with Executor(fmu, progress=False, workers=workers, **executor) as ex:
            ex.map(specs[:chunk * workers], chunk=chunk)  # warm: each worker has its FMU, fmpy and an instance
            here = psutil.Process()
            children = here.children(recursive=True)
            cpu0 = cpu_seconds([here]), cpu_seconds(children)
            t0 = time.perf_counter()
            results = ex.map(specs, chunk=chunk)
            self.wall = time.perf_counter() - t0
            self.cpu_here, self.cpu_children = (cpu_seconds([here]) - cpu0[0], cpu_seconds(children) - cpu0[1])
        failed = [r["key"] for r in results if not r["ok"]]
        if failed:
            raise SystemExit(f"runs failed: {failed}")
        self.rate = len(specs) / self.wall
        self.run_wall = statistics.median(r["wall"] for r in results)
        self.run_cpu = statistics.median(r["cpu"] for r in results)
        self.chunk, self.tasks = chunk, -(-len(specs) // chunk)
        # what the workers spent outside the runs, per task: Dask's own cost and the result's way back
        self.per_task = (self.wall * workers - sum(r["wall"] for r in results)) / self.tasks
        self.runs_cpu = sum(r["cpu"] for r in results)

    def cpu_outside_runs(self) -> str:
        """CPU per task beside the runs' own: where the runs execute (the workers, or this process when serial) and,
        for a cluster, in this process."""
        if not self.cpu_children:  # serial: the runs are this process's
            return f"{(self.cpu_here - self.runs_cpu) / self.tasks * 1e3:.1f} ms"
        return (f"{(self.cpu_children - self.runs_cpu) / self.tasks * 1e3:.1f} ms in the workers and nannies + "
                f"{self.cpu_here / self.tasks * 1e3:.1f} ms here (client, scheduler)")


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--fmu", type=Path, default=DEFAULT_FMU)
    ap.add_argument("--quick", action="store_true", help="10 s drives, few runs (the test profile)")
    a = ap.parse_args(argv)
    import fmpy

    md = fmpy.read_model_description(str(a.fmu), validate=False)
    duration = 10.0 if a.quick else 40.0
    designs = 2 if a.quick else 24
    problem = build_problem(md, duration=duration)
    per_design = len(problem.points) * len(problem.seeds)
    specs = [s for d in range(designs)
             for s in problem.specs(f"b{d}", {"suspension.front.damping": 3000.0 + 100 * d}, problem.seeds)]
    names = {v.name for v in md.modelVariables}
    if not uses_statistics(specs[0], names):
        print("this FMU has no run statistics: each run is sampled at the output interval", file=sys.stderr)
    repeats = 3 if a.quick else 10
    step_cold, life_cold = fmu_compute(a.fmu, specs[0], repeats, keep_loaded=False)
    step, own = fmu_compute(a.fmu, specs[0], repeats, keep_loaded=True)
    for s in specs[:repeats]:  # this process's kept instance made, and the roads of the measured runs in the stores
        run_one(s, a.fmu)
    kept = statistics.median(run_one(s, a.fmu)["wall"] for s in specs[:repeats])
    fresh = statistics.median(run_one(s, a.fmu, fresh_instance=True)["wall"] for s in specs[:repeats])
    rss0 = psutil.Process().memory_info().rss
    serial = Throughput(a.fmu, specs, per_design, 1, serial=True)
    rss_per_run = (psutil.Process().memory_info().rss - rss0) / (len(specs) + per_design)
    one = Throughput(a.fmu, specs, per_design * designs_per_task(designs, 1), 1)
    two = Throughput(a.fmu, specs, per_design * designs_per_task(designs, 2), 2)
    runs_default = 24 * 30 * 6  # pop × generations × (3 points × 2 seeds), before the final re-evaluation
    print(f"study throughput, {duration:g} s drives ({'quick' if a.quick else 'full'} profile), {len(specs)} runs, "
          f"medians of {repeats}; library kept loaded / loaded and unloaded per instance (as fmpy's simulate_fmu)")
    print(f"  the FMU's own compute, one fmi2DoStep per run:     {step * 1e3:7.2f} ms / {step_cold * 1e3:7.2f} ms")
    print(f"  the FMU instance, fmi2Instantiate to FreeInstance: {own * 1e3:7.2f} ms / {life_cold * 1e3:7.2f} ms")
    print(f"  wall per run through study.runner.run_one:         {kept * 1e3:7.2f} ms (its kept instance); "
          f"{kept / own:.2f} x the instance's life (target <= {TARGET_WALL_RATIO:g}: "
          f"{'met' if kept / own <= TARGET_WALL_RATIO else 'missed'})")
    print(f"  the same, a fresh instance per run:                {fresh * 1e3:7.2f} ms (the library stays loaded here)")
    print(f"  serial:    {serial.rate:7.1f} runs/s; this process's resident memory grew {rss_per_run / 2**20:.2f} MiB "
          f"a run over them")
    print(f"  1 worker:  {one.rate:7.1f} runs/s  ({one.rate / serial.rate:.2f} x serial; tasks of {one.chunk} runs)")
    speedup = two.rate / serial.rate
    print(f"  2 workers: {two.rate:7.1f} runs/s  ({speedup:.2f} x serial; tasks of {two.chunk} runs; target >= "
          f"{TARGET_SPEEDUP_2:g} on an idle machine: {'met' if speedup >= TARGET_SPEEDUP_2 else 'missed'})")
    print(f"  per run, wall / CPU where it ran: serial {serial.run_wall * 1e3:.2f} / {serial.run_cpu * 1e3:.2f} ms, "
          f"1 worker {one.run_wall * 1e3:.2f} / {one.run_cpu * 1e3:.2f} ms, "
          f"2 workers {two.run_wall * 1e3:.2f} / {two.run_cpu * 1e3:.2f} ms")
    print(f"  a worker's wall outside the runs, per task: 1 worker {one.per_task * 1e3:.1f} ms, "
          f"2 workers {two.per_task * 1e3:.1f} ms")
    print(f"  CPU beside the runs (whose own is {serial.runs_cpu / len(specs) * 1e3:.2f} ms each, serial), per task: "
          f"serial {serial.cpu_outside_runs()}; 1 worker {one.cpu_outside_runs()}; 2 workers {two.cpu_outside_runs()}")
    if not a.quick:
        est = runs_default / serial.rate
        print(f"  the default optimisation's {runs_default} runs serially at this rate: {est:6.1f} s "
              f"(target <= {TARGET_OPTIMISE_S:g} s for the whole optimisation: "
              f"{'met' if est <= TARGET_OPTIMISE_S else 'missed'}; time `python -m study optimize --serial` for it)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
