"""After the search: the Pareto set from the history, its re-evaluation on fresh road seeds with confidence intervals,
the recommended compromise against the default vehicle, and the outputs (pareto.csv, history.csv, convergence.csv,
three figures, report.html).

Confidence: every re-evaluated figure is the mean over the fresh seeds ± the half-width of its 95 % Student-t
interval (n − 1 degrees of freedom). An objective over all operating points is computed per seed first (the same seed
drives every point), so its interval carries the points' correlation. A gain over the default vehicle is a paired
difference on the same fresh seeds: gain % = 100 · mean(default − design) / mean(default), its interval from the
spread of the per-seed differences (the denominator's own scatter, a few % of the gain, is left out).
"""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
from scipy import stats

from .model_statement import statement_for_values
from .optimize import METRICS, Problem, evaluate_designs
from .report import Report, plt, save_figure, write_csv


def ci95(x) -> tuple[float, float]:
    """(mean, half-width of the 95 % t interval) of a sample; half-width nan for n < 2."""
    x = np.asarray(x, float)
    n = len(x)
    if n < 2:
        return float(np.mean(x)), float("nan")
    return float(x.mean()), float(stats.t.ppf(0.975, n - 1) * x.std(ddof=1) / math.sqrt(n))


def _feasible(problem: Problem, con: dict) -> bool:
    return all(con[m] <= lim for m, lim in problem.constraints)


def pareto_records(problem: Problem, records: list, cap: int) -> tuple[list, str]:
    """Non-dominated feasible designs (CRN values); at most `cap`, spread evenly along the first objective."""
    from pymoo.util.nds.non_dominated_sorting import NonDominatedSorting

    ok = [r for r in records if r["ok"]]
    feas = [r for r in ok if _feasible(problem, r["constraints"])]
    note = ""
    if not feas:
        note = "no evaluated design met every constraint: the set below is the front of all designs that ran"
        feas = ok
    if not feas:
        return [], "every design failed"
    F = np.array([[r["objectives"][m] for m in problem.objectives] for r in feas])
    front = NonDominatedSorting().do(F, only_non_dominated_front=True)
    front = sorted(front, key=lambda i: tuple(F[i]))
    if len(front) > cap:
        front = [front[int(round(k))] for k in np.linspace(0, len(front) - 1, cap)]
    return [feas[i] for i in front], note


def summarise(problem: Problem, rec: dict) -> dict:
    """Fresh-seed statistics of one evaluated design: per point and over all points, mean and CI of every metric."""
    table = {m: np.asarray(v, float) for m, v in rec["table"].items()}
    out = {"point": {}, "all": {}}
    for m in problem.metrics:
        out["point"][m] = [ci95(table[m][i]) for i in range(len(problem.points))]
        if m in problem.objectives:
            out["all"][m] = ci95(table[m].mean(axis=0))
        else:  # a constraint: the worst point's figure
            i = int(np.argmax(table[m].mean(axis=1)))
            out["all"][m] = out["point"][m][i]
    out["feasible"] = all(out["point"][m][i][0] <= lim for m, lim in problem.constraints
                          for i in range(len(problem.points)))
    return out


def gains(problem: Problem, design: dict, default: dict) -> list:
    """Per point and objective: gain of the design over the default vehicle in % (positive = better), with CI."""
    rows = []
    for i, p in enumerate(problem.points):
        row = {"operating point": p.label}
        for m in problem.objectives:
            d = np.asarray(default["table"][m][i], float)
            x = np.asarray(design["table"][m][i], float)
            mean, hw = ci95(d - x)
            row[f"{m} gain %"] = 100 * mean / d.mean()
            row[f"{m} gain ± %"] = 100 * hw / d.mean()
        rows.append(row)
    allrow = {"operating point": "all points (mean)"}
    for m in problem.objectives:
        d = np.asarray(default["table"][m], float).mean(axis=0)
        x = np.asarray(design["table"][m], float).mean(axis=0)
        mean, hw = ci95(d - x)
        allrow[f"{m} gain %"] = 100 * mean / d.mean()
        allrow[f"{m} gain ± %"] = 100 * hw / d.mean()
    return rows + [allrow]


def choose_compromise(problem: Problem, summaries: list) -> int:
    """Index of the recommended design: the ASF (equal weights) minimum of the fresh-seed objectives, normalised
    between the ideal and nadir of the re-evaluated designs that meet the constraints (all designs when none does)."""
    from pymoo.decomposition.asf import ASF

    cand = [i for i, s in enumerate(summaries) if s["feasible"]] or list(range(len(summaries)))
    F = np.array([[summaries[i]["all"][m][0] for m in problem.objectives] for i in cand])
    ideal, nadir = F.min(axis=0), F.max(axis=0)
    span = np.where(nadir > ideal, nadir - ideal, 1.0)
    Fn = (F - ideal) / span
    w = np.full(F.shape[1], 1.0 / F.shape[1])
    return cand[int(np.argmin(ASF().do(Fn, w)))]


def hypervolume_log(problem: Problem, records: list) -> list:
    """Per generation: hypervolume of the feasible front found so far, objectives normalised by the final feasible
    set's ideal and nadir, reference point 1.1 in every objective."""
    from pymoo.indicators.hv import HV
    from pymoo.util.nds.non_dominated_sorting import NonDominatedSorting

    feas = [r for r in records if r["ok"] and _feasible(problem, r["constraints"])]
    if not feas:
        return []
    F = np.array([[r["objectives"][m] for m in problem.objectives] for r in feas])
    gen = np.array([r["generation"] for r in feas])
    ideal, nadir = F.min(axis=0), F.max(axis=0)
    Fn = (F - ideal) / np.where(nadir > ideal, nadir - ideal, 1.0)
    hv = HV(ref_point=np.full(F.shape[1], 1.1))
    out = []
    for g in range(1, max(r["generation"] for r in records) + 1):
        sel = Fn[gen <= g]
        if len(sel) == 0:
            out.append(float("nan"))
            continue
        front = sel[NonDominatedSorting().do(sel, only_non_dominated_front=True)]
        out.append(float(hv(front)))
    return out


def num(v) -> str:
    """A design value or figure for a reader: whole numbers above 10⁴ (N/m, Pa), else 4 significant digits."""
    return f"{v:.0f}" if abs(v) >= 1e4 else f"{v:.4g}"


def finalise(problem: Problem, ex, hist, gen_log: list, out: Path, cap: int = 20, timing: str = "",
             progress=False) -> dict:
    """timing: how the search went (where, how long); the re-evaluation's own time is added here."""
    import time

    out = Path(out)
    t0 = time.perf_counter()
    names = [v.name for v in problem.variables]
    records = sorted((hist.records[k] for k in hist.order), key=lambda r: r["id"])  # not completion order
    front, front_note = pareto_records(problem, records, cap)
    default_x = {v.name: v.default for v in problem.variables}
    designs = [dict(zip(names, r["x"])) for r in front] + [default_x]
    fresh = evaluate_designs(problem, ex, designs, problem.fresh_seeds, "fresh", progress=progress)
    n_fresh = len(designs) * len(problem.points) * len(problem.fresh_seeds)
    timing = (timing + "; " if timing else "") + (f"re-evaluation of {len(designs)} designs ({n_fresh} runs) "
                                                  f"{time.perf_counter() - t0:.1f} s")
    fresh_default = fresh[-1]
    fresh_front = fresh[:-1]
    if not fresh_default["ok"]:
        raise RuntimeError(f"the default vehicle's runs failed: {fresh_default['error']}")
    ok_idx = [i for i, f in enumerate(fresh_front) if f["ok"]]
    summ = {i: summarise(problem, fresh_front[i]) for i in ok_idx}
    s_def = summarise(problem, fresh_default)
    rec_i = ok_idx[choose_compromise(problem, [summ[i] for i in ok_idx])] if ok_idx else None
    gain_rows = gains(problem, fresh_front[rec_i], fresh_default) if rec_i is not None else []

    # ---- pareto.csv: one row per Pareto design and operating point (+ one over all points)
    rows = []
    for j, (r, f) in enumerate(zip(front, fresh_front)):
        for pi in list(range(len(problem.points))) + [None]:
            row = {"design": r["id"], "recommended": j == rec_i, **dict(zip(names, r["x"])),
                   "operating point": problem.points[pi].label if pi is not None else "all points"}
            for m in problem.metrics:
                crn = r["per_point"][m][pi] if pi is not None else (
                    r["objectives"][m] if m in problem.objectives else r["constraints"][m])
                row[f"{m} (optimisation seeds)"] = crn
                if j in summ:
                    mean, hw = summ[j]["point"][m][pi] if pi is not None else summ[j]["all"][m]
                    row[m] = mean
                    row[f"{m} ±95%"] = hw
            row["meets constraints (fresh seeds)"] = summ[j]["feasible"] if j in summ else None
            row["fresh-seed error"] = f["error"] or ""
            rows.append(row)
    cols = (["design", "recommended"] + names + ["operating point"]
            + [c for m in problem.metrics for c in (m, f"{m} ±95%", f"{m} (optimisation seeds)")]
            + ["meets constraints (fresh seeds)", "fresh-seed error"])
    write_csv(out / "pareto.csv", rows, cols)

    # ---- history.csv: every evaluation
    hrows = []
    for r in records:
        row = {"design": r["id"], "generation": r["generation"], **dict(zip(names, r["x"])), "ok": r["ok"],
               "error": r["error"], "failed runs": " ".join(r.get("failed_runs", [])), "wall_s": r["wall"]}
        if r["ok"]:
            row.update({m: r["objectives"][m] for m in problem.objectives})
            row.update({m: r["constraints"][m] for m, _ in problem.constraints})
            row["feasible"] = _feasible(problem, r["constraints"])
            for m in problem.metrics:
                for pi, p in enumerate(problem.points):
                    row[f"{m} @ {p.label}"] = r["per_point"][m][pi]
        hrows.append(row)
    hcols = (["design", "generation"] + names + ["ok", "feasible"] + list(problem.objectives)
             + [m for m, _ in problem.constraints if m not in problem.objectives]
             + [f"{m} @ {p.label}" for m in problem.metrics for p in problem.points]
             + ["error", "failed runs", "wall_s"])
    write_csv(out / "history.csv", hrows, hcols)
    hv = hypervolume_log(problem, records)
    for g, h in zip(gen_log, hv):
        g["hypervolume"] = h
    write_csv(out / "convergence.csv", gen_log)

    figs = _figures(problem, out, records, front, summ, s_def, rec_i, gen_log, hv, default_x)
    import fmpy

    model = statement_for_values(fmpy.read_model_description(str(ex.fmu_path), validate=False), problem.fixed, names)
    html = _report(problem, out, records, front, front_note, fresh_front, summ, s_def, rec_i, gain_rows, figs,
                   timing, default_x, model)
    headline = None
    if rec_i is not None:
        headline = {"design": dict(zip(names, front[rec_i]["x"])), "gains": gain_rows, "summary": summ[rec_i],
                    "default": s_def}
    return {"name": "optimize", "report": html, "pareto": rows, "gains": gain_rows, "headline": headline,
            "failed": [{"run": r["id"], "error": r["error"]} for r in records if not r["ok"]],
            "figures": [p for p, _ in figs], "recommended": rec_i, "front": front, "fresh": fresh_front,
            "summaries": summ, "default_summary": s_def}


def _label(m):
    mt = METRICS[m]
    return f"{mt.label}, {mt.unit}" if mt.unit != "1" else mt.label


def _figures(problem, out, records, front, summ, s_def, rec_i, gen_log, hv, default_x):
    figs = []
    objs = problem.objectives
    ok = [r for r in records if r["ok"]]
    feas = [r for r in ok if _feasible(problem, r["constraints"])]
    infeas = [r for r in ok if not _feasible(problem, r["constraints"])]
    o0 = objs[0]
    o1 = objs[1] if len(objs) > 1 else None
    fig, ax = plt.subplots(figsize=(8, 5.5))
    if o1:
        ax.scatter([r["objectives"][o0] for r in feas], [r["objectives"][o1] for r in feas], s=8, c="0.7",
                   label=f"evaluated, meets constraints ({len(feas)})")
        if infeas:
            ax.scatter([r["objectives"][o0] for r in infeas], [r["objectives"][o1] for r in infeas], s=8,
                       marker="x", c="tab:red", alpha=0.4, label=f"evaluated, violates a constraint ({len(infeas)})")
        ax.plot([r["objectives"][o0] for r in front], [r["objectives"][o1] for r in front], "o-", c="tab:blue",
                ms=4, lw=1, label="Pareto front (optimisation seeds)")
        js = sorted(summ)
        ax.errorbar([summ[j]["all"][o0][0] for j in js], [summ[j]["all"][o1][0] for j in js],
                    xerr=[summ[j]["all"][o0][1] for j in js], yerr=[summ[j]["all"][o1][1] for j in js], fmt="s",
                    ms=4, c="tab:orange", capsize=2, lw=0.8, label="Pareto designs on fresh seeds (95 % CI)")
        ax.errorbar([s_def["all"][o0][0]], [s_def["all"][o1][0]], xerr=[s_def["all"][o0][1]],
                    yerr=[s_def["all"][o1][1]], fmt="D", c="k", ms=7, capsize=3, label="default vehicle (fresh seeds)")
        if rec_i is not None:
            ax.plot([summ[rec_i]["all"][o0][0]], [summ[rec_i]["all"][o1][0]], "*", c="tab:green", ms=18,
                    mec="k", label="recommended compromise")
        ax.set_xlabel(_label(o0) + " (mean over points)")
        ax.set_ylabel(_label(o1) + " (mean over points)")
    else:
        v0 = problem.variables[0].name
        ax.scatter([r["x"][0] for r in ok], [r["objectives"][o0] for r in ok], s=10, c="0.5", label="evaluated")
        if rec_i is not None:
            ax.plot([front[rec_i]["x"][0]], [summ[rec_i]["all"][o0][0]], "*", c="tab:green", ms=16, mec="k",
                    label="best (fresh seeds)")
        ax.set_xlabel(v0), ax.set_ylabel(_label(o0))
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8, loc="best")
    ax.set_title(f"Comfort against road holding: {len(ok)} designs × {len(problem.points)} operating points",
                 fontsize=10)
    fig.tight_layout()
    figs.append((save_figure(fig, out / "pareto_front.png"), "Pareto front"))

    nv = len(problem.variables)
    fig, axes = plt.subplots(nv, 1, figsize=(8, 1.9 * nv + 0.8), sharex=True, squeeze=False)
    xs = [r["objectives"][o0] for r in front]
    for ax, (k, v) in zip(axes[:, 0], enumerate(problem.variables)):
        ax.plot(xs, [r["x"][k] for r in front], "o-", c="tab:blue", ms=4)
        ax.axhline(v.lower, c="0.5", ls="--", lw=0.8)
        ax.axhline(v.upper, c="0.5", ls="--", lw=0.8)
        if v.default is not None:
            ax.axhline(v.default, c="k", ls=":", lw=1, label="default")
        if rec_i is not None:
            ax.plot([xs[rec_i]], [front[rec_i]["x"][k]], "*", c="tab:green", ms=14, mec="k")
        ax.set_ylabel(v.name, fontsize=8)
        ax.grid(alpha=0.3)
    axes[0, 0].set_title("Design variables along the front (dashed: bounds, dotted: default, star: recommended)",
                         fontsize=10)
    axes[-1, 0].set_xlabel(_label(o0) + " along the front (optimisation seeds)")
    fig.tight_layout()
    figs.append((save_figure(fig, out / "pareto_variables.png"), "Design variables along the Pareto front"))

    fig, axes = plt.subplots(1, len(objs) + 1, figsize=(4.2 * (len(objs) + 1), 3.8), squeeze=False)
    g = [r["generation"] for r in gen_log]
    for ax, m in zip(axes[0], objs):
        ax.plot(g, [r[f"best {m}"] for r in gen_log], "o-", ms=3)
        ax.set_title(f"best feasible {m} so far\n(each objective alone)", fontsize=9)
        ax.set_xlabel("generation"), ax.set_ylabel(_label(m), fontsize=8), ax.grid(alpha=0.3)
    ax = axes[0, -1]
    if hv:
        ax.plot(range(1, len(hv) + 1), hv, "o-", ms=3, c="tab:purple")
    ax.set_title("hypervolume of the feasible front\n(normalised objectives, ref. 1.1)", fontsize=9)
    ax.set_xlabel("generation"), ax.grid(alpha=0.3)
    fig.tight_layout()
    figs.append((save_figure(fig, out / "convergence.png"), "Convergence"))
    return figs


def _report(problem, out, records, front, front_note, fresh_front, summ, s_def, rec_i, gain_rows, figs, timing,
            default_x, model):
    names = [v.name for v in problem.variables]
    rep = Report("Suspension and tyre optimisation (NSGA-II)", out)
    rep.p(model)
    n_fail = sum(not r["ok"] for r in records)
    if rec_i is not None:
        rx = dict(zip(names, front[rec_i]["x"]))
        rep.h("Recommendation")
        rep.p("Recommended compromise (equal-weight achievement scalarisation of the normalised objectives on fresh "
              "seeds, among the Pareto designs that meet the constraints there): "
              + "; ".join(f"{n} = {num(rx[n])} (default {num(default_x[n])})" for n in names) + ".")
        rows = []
        for m in problem.metrics:
            for pi, p in enumerate(problem.points + [None]):
                a = summ[rec_i]["point"][m][pi] if p else summ[rec_i]["all"][m]
                d = s_def["point"][m][pi] if p else s_def["all"][m]
                lim = dict(problem.constraints).get(m)
                rows.append({"figure": _label(m), "operating point": p.label if p else (
                    "mean over points" if m in problem.objectives else "worst point"),
                    "recommended": f"{a[0]:.4g} ± {a[1]:.2g}", "default vehicle": f"{d[0]:.4g} ± {d[1]:.2g}",
                    "limit": f"≤ {lim:g}" if lim is not None else "objective"})
        rep.table(rows)
        rep.p(f"± is the 95 % confidence half-width over {len(problem.fresh_seeds)} fresh road seeds "
              f"({problem.fresh_seeds[0]} … {problem.fresh_seeds[-1]}), never seen by the optimiser.")
        rep.h("Gain of the compromise over the default vehicle (paired, fresh seeds; positive = better)")
        rep.table([{"operating point": g["operating point"], **{
            _label(m): f"{g[f'{m} gain %']:+.1f} % ± {g[f'{m} gain ± %']:.1f} %" for m in problem.objectives}}
            for g in gain_rows])
    else:
        rep.p("No Pareto design could be re-evaluated (see the failures below).")
    for p, cap in figs:
        rep.figure(p, cap)
    rep.h("Problem")
    rep.ul([f"Design variables: " + "; ".join(f"{v.name} ∈ [{v.lower:g}, {v.upper:g}]" for v in problem.variables),
            "Operating points: " + "; ".join(p.label for p in problem.points),
            "Objectives (minimised, mean over the operating points): " + "; ".join(
                _label(m) for m in problem.objectives),
            "Constraints (at every operating point): " + ("; ".join(f"{_label(m)} ≤ {lim:g}"
                                                                   for m, lim in problem.constraints) or "none"),
            "Fixed start values: " + (", ".join(f"{k} = {v}" for k, v in sorted(problem.fixed.items())) or "none"),
            f"Runs: {problem.duration:g} s each, output every {problem.interval * 1e3:g} ms, figures after "
            f"{problem.settle:g} s; common random numbers: road seeds {list(problem.seeds)} for every design.",
            f"NSGA-II (pymoo): population {problem.pop_size}, {problem.generations} generations, Latin hypercube "
            f"start, seed {problem.algorithm_seed}; {len(records)} designs evaluated, {n_fail} failed.",
            "Tyre load: RMS of the dynamic load over the static load of the same axle, the worse axle. Travel: RMS "
            "suspension travel, the worse axle. A design's objective is the mean over the operating points of the "
            "seed mean; a constraint must hold at every point."]
           + [f"Note: {n}" for n in problem.notes] + ([f"Note: {front_note}"] if front_note else [])
           + ([f"Wall time: {timing}"] if timing else []))
    rep.h(f"Pareto set ({len(front)} designs) on fresh seeds, over all operating points")
    prow = []
    for j, r in enumerate(front):
        row = {"design": r["id"], "recommended": j == rec_i}  # figures first, the long variable names after
        if j in summ:
            for m in problem.metrics:
                mean, hw = summ[j]["all"][m]
                row[m] = f"{mean:.4g} ± {hw:.2g}"
            row["meets constraints"] = summ[j]["feasible"]
        else:
            row["error"] = fresh_front[j]["error"]
        row.update({n: num(x) for n, x in zip(names, r["x"])})
        prow.append(row)
    rep.table(prow, wide=True)
    bad = [r for r in records if not r["ok"]]
    if bad:
        rep.h(f"Failed designs ({len(bad)} of {len(records)}; recorded as infeasible, the search went on)")
        rep.table([{"design": r["id"], "generation": r["generation"], **dict(zip(names, r["x"])),
                    "error": r["error"][:300]} for r in bad[:50]])
    rep.p("Tables: pareto.csv (per Pareto design and operating point, with CIs), history.csv (every evaluation), "
          "convergence.csv; the raw record for resuming: history/evaluations.jsonl.")
    return rep.write()
