"""python -m study psd|parametric|speed-sweep|sweep|pave|all|optimize|make-example --out DIR [options]

pave: the measured Belgian block (OpenCRG, repeated end to end) at 20, 30, 40, 60 km/h on two wheel tracks.

optimize: NSGA-II over design variables (default: front/rear spring rate and damping, tyre pressure) against seat
a_w and RMS dynamic tyre load / static, under travel, stop-contact and airborne constraints, at class C 40/60/80 km/h;
resumable from DIR/history. Example: python -m study optimize --out opt --var suspension.front.damping=1500:6000

Every study is a set of independent FMU runs, run on a Dask LocalCluster (2 worker processes on 127.0.0.1) by
default, on an existing cluster with --scheduler ADDRESS, or in this process with --serial. Results do not depend on
where a run executed.
"""

from __future__ import annotations

import argparse
import sys
import time
from pathlib import Path

from . import measured as meas
from .index import write_index
from .pave import pave_study
from .runner import DEFAULT_FMU, Executor
from .studies import Settings, parametric_study, parse_param, psd_study, speed_sweep_study, sweep_study

DEFAULT_SWEEP = ["suspension.front.damping=2550,3400,4250", "vehicle.speed=13.889,16.667,19.444"]


def _parser():
    p = argparse.ArgumentParser(prog="python -m study", description=__doc__,
                                formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("study", choices=["psd", "parametric", "speed-sweep", "sweep", "pave", "all", "optimize",
                                     "make-example"])
    p.add_argument("--out", required=True, type=Path, help="output folder (created)")
    p.add_argument("--fmu", type=Path, default=DEFAULT_FMU, help="FMU (default build/VehicleRide.fmu)")
    p.add_argument("--duration", type=float, help="simulated seconds per run (default per study: psd 120, "
                   "optimize 40, pave 30, others 60)")
    p.add_argument("--interval", type=float, help="output interval, s (default 0.005; optimize 0.02)")
    p.add_argument("--settle", type=float, default=3.0, help="seconds left out at the start of every run (3)")
    p.add_argument("--nperseg", type=int, default=4096, help="Welch segment length, samples (4096)")
    p.add_argument("--overlap", type=float, default=0.5, help="Welch overlap fraction (0.5)")
    p.add_argument("--window", default="hann", help="Welch window (hann)")
    p.add_argument("--seeds", type=int, help="road seeds per case (psd 4, parametric 4, speed-sweep 1; optimize: "
                   "common road seeds 1 … N driven by every design, 2)")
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
    p.add_argument("--set", action="append", default=[], metavar="NAME=V", help="sweep, optimize: a fixed start value")
    p.add_argument("--monte-carlo", type=int, default=1, metavar="N", help="sweep: road seeds per grid point")
    p.add_argument("--seed-base", type=int, default=1, help="sweep: first road seed (1)")
    o = p.add_argument_group("optimize")
    o.add_argument("--var", action="append", default=[], metavar="NAME=LO:HI",
                   help="a design variable: any Real FMU parameter with bounds; repeat (default: both suspensions' "
                        "stiffness and damping, and tire.pressure)")
    o.add_argument("--classes", default="C", help="road classes of the operating points, comma-separated (C)")
    o.add_argument("--speeds", default="40,60,80", help="speeds of the operating points, km/h (40,60,80)")
    o.add_argument("--generators", default="Spectral", help="road generators: Spectral, Harmonic, Wiener (Spectral)")
    o.add_argument("--objectives", default="aw,tyre_load",
                   help="metrics to minimise, comma-separated: aw, vdv, overall, pitch_aw, tyre_load, travel, "
                        "airborne, stop_contacts, liftoffs (aw,tyre_load)")
    o.add_argument("--constraint", action="append", default=None, metavar="METRIC<=LIMIT",
                   help="repeat; default travel<=20 (mm), stop_contacts<=0 (per min), airborne<=0.1 (%%)")
    o.add_argument("--no-constraints", action="store_true", help="no constraints at all")
    o.add_argument("--linear", action="store_true", help="the linear model: tire.unilateralContact = false and "
                   "suspension.stops = false (when the FMU has them)")
    o.add_argument("--pop", type=int, default=24, help="NSGA-II population (24)")
    o.add_argument("--generations", type=int, default=30, help="NSGA-II generations (30)")
    o.add_argument("--opt-seed", type=int, default=1, help="seed of the optimiser's random numbers (1)")
    o.add_argument("--fresh-seeds", type=int, default=8, help="fresh road seeds (1001 …) for re-evaluating the "
                   "Pareto set (8)")
    o.add_argument("--max-pareto", type=int, default=20, help="at most this many Pareto designs re-evaluated (20)")
    o.add_argument("--restart", action="store_true", help="discard DIR/history and start again")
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


def _optimize(args):
    """Check every option before anything is written; then search, re-evaluate and report."""
    from fmpy import read_model_description

    from .optimize import OptionError, build_problem, fmu_sha256, optimise
    from .optimize_report import finalise

    if not args.fmu.is_file():
        raise SystemExit(f"{args.fmu} not found: run ./fmu-build first")
    md = read_model_description(str(args.fmu), validate=False)
    try:
        fixed = {}
        for s in args.set:
            name, vals = parse_param(s, md)
            fixed[name] = vals[0]
        cons = [] if args.no_constraints else args.constraint
        n_seeds = args.seeds or 2
        problem = build_problem(
            md, variables=args.var, classes=args.classes, speeds=args.speeds, generators=args.generators,
            objectives=[o.strip() for o in args.objectives.split(",") if o.strip()], constraints=cons, fixed=fixed,
            linear=args.linear, seeds=tuple(range(1, n_seeds + 1)) if n_seeds > 0 else (),
            fresh_seeds=tuple(range(1001, 1001 + args.fresh_seeds)) if args.fresh_seeds > 0 else (),
            duration=args.duration or 40.0, settle=args.settle, interval=args.interval or 0.02, pop_size=args.pop,
            generations=args.generations, algorithm_seed=args.opt_seed)
    except (OptionError, ValueError, KeyError) as e:
        raise SystemExit(f"optimize: {e}") from None
    if args.max_pareto < 1:
        raise SystemExit("optimize: --max-pareto must be at least 1")
    for n in problem.notes:
        print(f"note: {n}", file=sys.stderr)
    out = args.out
    out.mkdir(parents=True, exist_ok=True)
    t0 = time.perf_counter()
    with Executor(args.fmu, serial=args.serial, scheduler=args.scheduler, workers=args.workers,
                  send_fmu=args.send_fmu, progress=False) as ex:
        print(f"running on {ex.where}", file=sys.stderr)
        try:
            hist, gen_log = optimise(problem, ex, out, fmu_sha256(args.fmu), restart=args.restart,
                                     progress=not args.no_progress, log=lambda m: print(m, file=sys.stderr))
        except OptionError as e:
            raise SystemExit(f"optimize: {e}") from None
        t_search = time.perf_counter() - t0
        timing = (f"{ex.where}: search {t_search:.1f} s for {problem.generations} generations of "
                  f"{problem.pop_size} (cluster start {ex.startup:.1f} s" + (
                      f"; resumed from a history of {hist.resumed} designs" if hist.resumed else "") + ")")
        done = finalise(problem, ex, hist, gen_log, out, cap=args.max_pareto, timing=timing,
                        progress=not args.no_progress)
    wall = time.perf_counter() - t0
    (out / "wall_time.txt").write_text(f"{ex.where}\nsearch {t_search:.2f} s\ntotal {wall:.2f} s\n")
    print(f"optimize: {done['report']}")
    for g in done["gains"]:
        print("  " + g["operating point"] + ": " + ", ".join(
            f"{m} {g[f'{m} gain %']:+.1f} ± {g[f'{m} gain ± %']:.1f} %" for m in problem.objectives))
    print(f"wall time {wall:.1f} s on {ex.where} (search {t_search:.1f} s)", file=sys.stderr)
    return 0


def main(argv=None):
    args = _parser().parse_args(argv)
    if args.study == "optimize":
        return _optimize(args)
    args.interval = args.interval or 0.005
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
        if args.study in ("pave", "all"):
            done.append(pave_study(ex, out / "pave", st))
        where = ex.where
        timing = "; ".join(f"{d}: {n} runs in {w:.2f} s" for d, n, w in ex.timings)
        startup = ex.startup
    wall = time.perf_counter() - t0
    if args.study == "all":
        write_index(out, done, f"Ran on {where} in {wall:.1f} s wall time (cluster start {startup:.1f} s; "
                               f"{timing}). Each section: headline figures, verdicts and the study's main figure; "
                               "the heading opens the full report.")
    for d in done:
        nf = len(d.get("failed") or [])
        print(f"{d['name']}: {d['report']}" + (f"  ({nf} failed runs, see the report)" if nf else ""))
    print(f"wall time {wall:.1f} s on {where} (cluster start {startup:.1f} s; {timing})", file=sys.stderr)
    return 0
