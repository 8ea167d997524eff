"""Damper curves (docs/model/dampers.md): the figure of that page and the measured effect of a
typical digressive, rebound-stiff setting on seat a_w and on the RMS dynamic tyre load, with the FMU.

    .venv/bin/python -m study.damper_curves [--fmu build/VehicleRide.fmu] [--seeds 4] [--duration 60]
                                            [--figure docs/figures/damper_curves.png]

Default vehicle (tyre contact and stops on, engine at 750 rpm) on class C at 60 km/h, Spectral road, the same road
seeds for both dampers (a paired comparison); comfort.startTime = 1 s and the RMS from 1 s on (the curved damper's
start settles within about a second, docs/model/dampers.md). Prints a table and the paired differences with their 95 %
half-width over the seeds."""

from __future__ import annotations

import argparse
import math
from pathlib import Path

import numpy as np

from .runner import DEFAULT_FMU, RunSpec, run_one

KMH = 1 / 3.6
DAMPING = {"front": 3400.0, "rear": 2500.0}  # the FMU's defaults, N·s/m
CURVE = {"reboundRatio": 2.5, "kneeVelocity": 0.1, "highSpeedRatio": 0.4}  # the typical setting of docs/model/dampers.md
SETTLE = 1.0
OUTPUTS = ("tire.front.load", "tire.rear.load", "suspension.front.travel", "suspension.rear.travel")


def curve_force(v, c, r=1.0, vk=0.1, h=1.0):
    """docs/model/dampers.md's curve, compression +: c·v up to vk, slope c·h beyond; rebound r times that."""
    v = np.asarray(v, float)
    comp = np.where(v <= vk, c * v, c * vk + c * h * (v - vk))
    reb = np.where(v >= -vk, c * r * v, -c * r * vk + c * r * h * (v + vk))
    return np.where(v >= 0, comp, reb)


def figure(path: Path):
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    v = np.linspace(-1.0, 1.0, 801)
    fig, ax = plt.subplots(figsize=(7.5, 4.2))
    for axle, ls in (("front", "-"), ("rear", "--")):
        c = DAMPING[axle]
        ax.plot(v, curve_force(v, c) / 1e3, color="0.5", ls=ls, lw=1.2, label=f"{axle}, default (linear, r = h = 1)")
        ax.plot(v, curve_force(v, c, CURVE["reboundRatio"], CURVE["kneeVelocity"], CURVE["highSpeedRatio"]) / 1e3,
                color="tab:red", ls=ls, lw=1.6, label=f"{axle}, r = 2.5, vk = 0.1 m/s, h = 0.4")
    for x in (-0.1, 0.1):
        ax.axvline(x, color="0.8", lw=0.8, zorder=0)
    ax.axhline(0, color="0.6", lw=0.6), ax.axvline(0, color="0.6", lw=0.6)
    ax.set_xlabel("suspension compression velocity v, m/s (compression +)")
    ax.set_ylabel("damper force, kN (compression +)")
    ax.set_title("Damper curves per axle", fontsize=10)
    ax.grid(alpha=0.3), ax.legend(fontsize=8, loc="upper left")
    fig.tight_layout()
    path.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return path


def curve_values():
    return {f"suspension.{a}.{p}": v for a in ("front", "rear") for p, v in CURVE.items()}


def measure(fmu, seeds, duration):
    base = {"road.class": 3, "vehicle.speed": 60 * KMH, "comfort.startTime": SETTLE}
    rows = {}
    for name, extra in (("linear", {}), ("curved", curve_values())):
        rows[name] = []
        for s in seeds:
            spec = RunSpec.make(f"damper-{name}-{s}", dict(base, **extra, **{"road.seed": s}), duration=duration,
                                interval=0.001, settle=SETTLE, outputs=OUTPUTS,
                                keep_series=False, final=("suspension.damperSwitchCount", "tire.liftOffCount"))
            r = run_one(spec, fmu)
            if not r["ok"]:
                raise SystemExit(f"damper_curves: run {spec.key} failed: {r['error']}")
            m = r["summary"]
            rows[name].append({"aw": m["comfort.seat.aw"], "load_f": m["rms:tire.front.load"],
                               "load_r": m["rms:tire.rear.load"], "travel_f": 1e3 * m["rms:suspension.front.travel"],
                               "travel_r": 1e3 * m["rms:suspension.rear.travel"],
                               "switches": m["suspension.damperSwitchCount"], "liftoffs": m["tire.liftOffCount"]})
    return rows


def report(rows, seeds, duration):
    keys = [("aw", "seat a_w, m/s²"), ("load_f", "RMS dyn. tyre load F, N"), ("load_r", "RMS dyn. tyre load R, N"),
            ("travel_f", "RMS travel F, mm"), ("travel_r", "RMS travel R, mm"), ("liftoffs", "lift-offs per run"),
            ("switches", "damper switches per run")]
    print(f"class C, 60 km/h, default vehicle, {len(seeds)} seeds × {duration:g} s, figures from {SETTLE:g} s on")
    print(f"{'':28s} {'linear':>10s} {'curved':>10s} {'curved − linear (95 %)':>26s}")
    for k, label in keys:
        a = np.array([r[k] for r in rows["linear"]], float)
        b = np.array([r[k] for r in rows["curved"]], float)
        d = b - a
        hw = 2.0 * d.std(ddof=1) / math.sqrt(len(d)) if len(d) > 1 else float("nan")
        rel = f" ({100 * d.mean() / a.mean():+.1f} %)" if a.mean() else ""
        print(f"{label:28s} {a.mean():10.4g} {b.mean():10.4g} {d.mean():+12.4g} ± {hw:<8.2g}{rel}")


def main(argv=None):
    ap = argparse.ArgumentParser(prog="python -m study.damper_curves", description=__doc__.split("\n\n")[0])
    ap.add_argument("--fmu", type=Path, default=DEFAULT_FMU)
    ap.add_argument("--seeds", type=int, default=4)
    ap.add_argument("--duration", type=float, default=60.0)
    ap.add_argument("--figure", type=Path, default=Path(__file__).resolve().parents[1] / "docs/figures/damper_curves.png")
    ap.add_argument("--no-runs", action="store_true", help="only the figure")
    a = ap.parse_args(argv)
    print(f"figure: {figure(a.figure)}")
    if not a.no_runs:
        seeds = list(range(1, a.seeds + 1))
        report(measure(a.fmu, seeds, a.duration), seeds, a.duration)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
