"""General sweep with Monte Carlo over road seeds."""

from __future__ import annotations

import itertools
import math
from pathlib import Path

import numpy as np

from ..model_statement import MODEL_FINAL, flight_sentence, flights, statement
from ..report import Report, plt, save_figure, write_csv
from ..runner import RunSpec
from .common import Settings


def parse_param(text: str, md=None):
    """'name=v1,v2,…' → (name, [values]), typed by the model description (Real, Integer, Enumeration by number or
    item name, Boolean)."""
    if "=" not in text:
        raise ValueError(f"--param {text!r}: expected NAME=V1,V2,…")
    name, vals = text.split("=", 1)
    name = name.strip()
    var = None
    if md is not None:
        var = next((v for v in md.modelVariables if v.name == name), None)
    out = []
    for s in (x.strip() for x in vals.split(",") if x.strip()):
        if var is not None and var.type == "Enumeration":
            items = {}
            dt = getattr(var, "declaredType", None)
            for it in getattr(dt, "items", []) or []:
                items[it.name.lower()] = int(it.value)
            out.append(items[s.lower()] if s.lower() in items else int(s))
        elif var is not None and var.type == "Integer":
            out.append(int(s))
        elif var is not None and var.type == "Boolean":
            out.append(s.lower() in ("1", "true", "yes"))
        else:
            out.append(float(s))
    if not out:
        raise ValueError(f"--param {text!r}: no values")
    return name, out


def sweep_study(ex, out: Path, st: Settings, params: list, monte_carlo: int = 1, seed_base: int = 1,
                fixed: dict | None = None) -> dict:
    """params: [(name, [values])]: full grid. Each point × N road seeds; summary runs (no series kept)."""
    out = Path(out)
    out.mkdir(parents=True, exist_ok=True)
    duration = st.duration or 60.0
    names = [n for n, _ in params]
    grid = list(itertools.product(*[v for _, v in params])) if params else [()]
    specs = []
    for pi, point in enumerate(grid):
        for s in range(seed_base, seed_base + monte_carlo):
            vals = dict(fixed or {}, **dict(zip(names, point)))
            vals.setdefault("road.seed", s)
            specs.append(RunSpec.make(f"sweep-{pi}-seed{s}", vals, meta={"point": pi, "seed": s},
                                      duration=duration, interval=st.interval, settle=st.settle, keep_series=False,
                                      final=MODEL_FINAL, outputs=("seat.acceleration", "body.heaveAcceleration",
                                               "suspension.front.travel", "suspension.rear.travel",
                                               "tire.front.load", "tire.rear.load")))
    res = ex.map(specs, desc="sweep runs")
    runs = []
    for sp, r in zip(specs, res):
        row = {"point": sp.tags["point"], **{n: sp.values.get(n) for n in names}, "seed": sp.tags["seed"],
               "ok": r["ok"], "error": r["error"] or ""}
        s = r["summary"]
        if r["ok"]:
            row.update({"aw": s.get("comfort.seat.aw"), "vdv": s.get("comfort.seat.vdv"),
                        "body_rms": s.get("rms:body.heaveAcceleration"),
                        "travel_f_mm": 1e3 * s.get("rms:suspension.front.travel", float("nan")),
                        "load_f": s.get("rms:tire.front.load"), "liftoff": s.get("tire.liftOff"),
                        **flights([s])})
        row["fmu log"] = " / ".join(f"{a}:{m}" for a, _, m in r["log"])[:500]
        row["wall_s"] = r["wall"]
        runs.append(row)
    points = []
    for pi, point in enumerate(grid):
        rs = [r for r in runs if r["point"] == pi]
        aw = np.array([r["aw"] for r in rs if r["ok"]], float)
        p = {"point": pi, **dict(zip(names, point)), "runs": len(rs), "failed": len(rs) - len(aw),
             **flights([res[i]["summary"] for i, sp in enumerate(specs) if sp.tags["point"] == pi and res[i]["ok"]])}
        if len(aw):
            p.update({"aw mean": float(aw.mean()), "aw SD": float(aw.std(ddof=1)) if len(aw) > 1 else 0.0,
                      "aw min": float(aw.min()), "aw max": float(aw.max()),
                      "aw SE": float(aw.std(ddof=1) / math.sqrt(len(aw))) if len(aw) > 1 else 0.0})
        else:
            p["error"] = rs[0]["error"] if rs else ""
        points.append(p)
    write_csv(out / "sweep_runs.csv", runs)
    write_csv(out / "sweep_points.csv", points)

    figs = []
    okp = [p for p in points if "aw mean" in p]
    if names and okp:
        fig, ax = plt.subplots(figsize=(8, 4.5))
        x0 = names[0]
        others = names[1:]
        groups = {}
        for p in okp:
            groups.setdefault(tuple(p[n] for n in others), []).append(p)
        for g, ps in groups.items():
            ps = sorted(ps, key=lambda p: p[x0])
            lab = ", ".join(f"{n}={v:g}" for n, v in zip(others, g)) or "a_w"
            ax.errorbar([p[x0] for p in ps], [p["aw mean"] for p in ps], yerr=[p["aw SD"] for p in ps], marker="o",
                        capsize=3, label=lab)
        ax.set_xlabel(x0), ax.set_ylabel("seat a_w, m/s²"), ax.grid(alpha=0.3)
        ax.set_title(f"Sweep: mean ± SD over {monte_carlo} road seed(s), {duration:g} s each", fontsize=10)
        ax.legend(fontsize=7)
        fig.tight_layout()
        figs.append(save_figure(fig, out / "sweep_aw.png"))

    rep = Report("Parameter sweep", out)
    rep.p(f"Grid: {' × '.join(f'{n} = {v}' for n, v in params) or 'FMU defaults'}"
          + (f"; fixed: {fixed}" if fixed else "") + f". {monte_carlo} road seed(s) per point "
          f"(road.seed = {seed_base} … {seed_base + monte_carlo - 1}), {duration:g} s per run, output every "
          f"{st.interval * 1e3:g} ms, a_w = the FMU's comfort.seat.aw after {st.settle:g} s. {len(specs)} runs on "
          f"{ex.where}.")
    summaries = [r["summary"] for r in res if r["ok"]]
    rep.p(statement(summaries))
    if flight_sentence(summaries, "points"):
        rep.p(flight_sentence(summaries, "points"))
    rep.table(points)
    for p in figs:
        rep.figure(p, "seat a_w over the grid")
    bad = [r for r in runs if not r["ok"]]
    if bad:
        rep.h(f"Failed runs ({len(bad)} of {len(runs)}); the others ran")
        rep.table([{k: r[k] for k in ("point", *names, "seed", "error")} for r in bad])
    rep.p("Tables: sweep_points.csv (per point), sweep_runs.csv (every run, with the FMU's log).")
    html = rep.write()
    return {"name": "sweep", "report": html, "points": points, "runs": runs, "figures": figs,
            "failed": [{"run": r["point"], "error": r["error"]} for r in bad]}
