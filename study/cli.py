"""python -m study psd|parametric|speed-sweep|sweep|all|make-example --out DIR [options]

Every study is a set of independent FMU runs, run on a Dask LocalCluster (2 worker processes on 127.0.0.1) by
default, on an existing cluster with --scheduler ADDRESS, or in this process with --serial. Results do not depend on
where a run executed.
"""

from __future__ import annotations

import argparse
import shutil
import sys
import time
from pathlib import Path

from . import measured as meas
from .report import Report
from .runner import DEFAULT_FMU, Executor
from .studies import Settings, parametric_study, parse_param, psd_study, speed_sweep_study, sweep_study

DEFAULT_SWEEP = ["suspension.front.damping=2550,3400,4250", "vehicle.speed=13.889,16.667,19.444"]
DOCS_FIGURES = {"psd/psd_places.png": "psd_places.png", "parametric/parametric_aw.png": "parametric_aw.png",
                "parametric/parametric_speed.png": "parametric_speed.png",
                "parametric/parametric_damping.png": "parametric_damping.png",
                "speed-sweep/speed_sweep_aw.png": "speed_sweep_aw.png"}


def _parser():
    p = argparse.ArgumentParser(prog="python -m study", description=__doc__,
                                formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("study", choices=["psd", "parametric", "speed-sweep", "sweep", "all", "make-example"])
    p.add_argument("--out", required=True, type=Path, help="output folder (created)")
    p.add_argument("--fmu", type=Path, default=DEFAULT_FMU, help="FMU (default build/VehicleRide.fmu)")
    p.add_argument("--duration", type=float, help="simulated seconds per run (default per study: psd 120, "
                   "others 60)")
    p.add_argument("--interval", type=float, default=0.005, help="output interval, s (default 0.005)")
    p.add_argument("--settle", type=float, default=3.0, help="seconds left out at the start of every run (3)")
    p.add_argument("--nperseg", type=int, default=4096, help="Welch segment length, samples (4096)")
    p.add_argument("--overlap", type=float, default=0.5, help="Welch overlap fraction (0.5)")
    p.add_argument("--window", default="hann", help="Welch window (hann)")
    p.add_argument("--seeds", type=int, help="road seeds per case (psd 4, parametric 4, speed-sweep 1)")
    p.add_argument("--scheduler", help="address of an existing Dask scheduler (tcp://host:port)")
    p.add_argument("--workers", type=int, default=2, help="worker processes of the local cluster (2)")
    p.add_argument("--serial", action="store_true", help="run in this process, no Dask")
    p.add_argument("--send-fmu", action="store_true", help="send the FMU's bytes to the workers (remote clusters "
                   "that cannot read the FMU file)")
    p.add_argument("--no-progress", action="store_true", help="no progress bar")
    p.add_argument("--measured", action="append", default=[], metavar="KMH=CSV",
                   help="speed-sweep: a record (CSV time, acceleration) at KMH km/h; repeat per speed. "
                        "'example' uses the project's synthetic example records")
    p.add_argument("--param", action="append", default=[], metavar="NAME=V1,V2,…",
                   help="sweep: a grid axis (FMU variable name); repeat for more axes")
    p.add_argument("--set", action="append", default=[], metavar="NAME=V", help="sweep: a fixed start value")
    p.add_argument("--monte-carlo", type=int, default=1, metavar="N", help="sweep: road seeds per grid point")
    p.add_argument("--seed-base", type=int, default=1, help="sweep: first road seed (1)")
    p.add_argument("--docs-figures", type=Path, help="all: also copy the headline PNGs into this folder")
    return p


def _measured(args):
    out, note = {}, None
    for m in args.measured:
        if m == "example":
            out.update(meas.example_paths())
            note = ("the project's SYNTHETIC example records (study/data/example_seat_*kmh.csv: FMU on road seed "
                    "1001, ×0.95 gain, 0.10 m/s² RMS white noise, 250 Hz, 25 s) – not a measurement")
            continue
        if "=" not in m:
            raise SystemExit(f"--measured {m!r}: expected KMH=CSV or 'example'")
        k, path = m.split("=", 1)
        out[int(float(k))] = Path(path)
        note = note or "user-supplied record(s): " + ", ".join(str(p) for p in out.values())
    missing = [str(p) for p in out.values() if not Path(p).is_file()]
    if missing:
        raise SystemExit(f"--measured: not found: {missing}")
    return out, note


def main(argv=None):
    args = _parser().parse_args(argv)
    st = Settings(duration=args.duration, interval=args.interval, nperseg=args.nperseg, overlap=args.overlap,
                  window=args.window, settle=args.settle, seeds=args.seeds)
    if args.interval > 0.005 + 1e-12 and args.study in ("psd", "all"):
        print("note: the PSD study needs an output interval ≤ 5 ms for the 25 Hz engine line", file=sys.stderr)
    out = args.out
    out.mkdir(parents=True, exist_ok=True)
    if not args.fmu.is_file():
        raise SystemExit(f"{args.fmu} not found: run ./fmu-build first")
    done = []
    t0 = time.perf_counter()
    with Executor(args.fmu, serial=args.serial, scheduler=args.scheduler, workers=args.workers,
                  send_fmu=args.send_fmu, progress=not args.no_progress) as ex:
        print(f"running on {ex.where}", file=sys.stderr)
        if args.study == "make-example":
            paths = meas.make_example_records(ex, out, base_values={"road.class": 9, "road.roughness": 10000e-6,
                                                                    "road.generator": 2})
            for v, p in paths.items():
                print(f"{v} km/h: {p}")
            return 0
        if args.study in ("psd", "all"):
            done.append(psd_study(ex, out / "psd", st))
        if args.study in ("parametric", "all"):
            done.append(parametric_study(ex, out / "parametric", st))
        if args.study in ("speed-sweep", "all"):
            if args.study == "all" and not args.measured:
                args.measured = ["example"]
            m, note = _measured(args)
            done.append(speed_sweep_study(ex, out / "speed-sweep", st, measured=m, measured_note=note))
        if args.study in ("sweep", "all"):
            from fmpy import read_model_description

            md = read_model_description(str(args.fmu), validate=False)
            axes = args.param or (DEFAULT_SWEEP if args.study == "all" else [])
            if not axes:
                raise SystemExit("sweep: give at least one --param NAME=V1,V2,…")
            params = [parse_param(a, md) for a in axes]
            fixed = dict(parse_param(s, md) for s in args.set)
            fixed = {k: v[0] for k, v in fixed.items()}
            mc = args.monte_carlo if (args.study == "sweep" or args.monte_carlo > 1) else 4
            done.append(sweep_study(ex, out / "sweep", st, params, monte_carlo=mc, seed_base=args.seed_base,
                                    fixed=fixed))
        where = ex.where
        timing = "; ".join(f"{d}: {n} runs in {w:.2f} s" for d, n, w in ex.timings)
        startup = ex.startup
    wall = time.perf_counter() - t0
    if args.study == "all":
        rep = Report("VehicleRide studies", out)
        rep.p(f"Ran on {where} in {wall:.1f} s wall time (cluster start {startup:.1f} s; {timing}).")
        for d in done:
            rep.link(f"{d['name']}/report.html", f"{d['name']}: {d['report'].parent.name}/report.html")
        rep.write("index.html")
        if args.docs_figures:
            args.docs_figures.mkdir(parents=True, exist_ok=True)
            for src, dst in DOCS_FIGURES.items():
                if (out / src).is_file():
                    shutil.copyfile(out / src, args.docs_figures / dst)
    for d in done:
        nf = len(d.get("failed") or [])
        print(f"{d['name']}: {d['report']}" + (f"  ({nf} failed runs, see the report)" if nf else ""))
    print(f"wall time {wall:.1f} s on {where} (cluster start {startup:.1f} s; {timing})", file=sys.stderr)
    return 0
