"""Parametric study (second paper, Figs 9–17)."""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np

from .. import analysis as an
from ..model_statement import MODEL_FINAL, contact_ran, linear_tyre_ran, statement
from ..report import Report, plt, save_figure, write_csv
from ..runner import RunSpec
from .common import KMH, L_DEFAULT, Settings, _failed, _fs, _series_after


FACTORS = [  # factor, label, levels (label, start-value builder), baseline level index 1
    ("stiffness", "suspension stiffness", [("×0.75", 0.75), ("×1", 1.0), ("×1.25", 1.25)]),
    ("damping", "suspension damping", [("×0.75", 0.75), ("×1", 1.0), ("×1.25", 1.25)]),
    ("pressure", "tyre pressure", [("0.20 MPa", 0.20e6), ("0.25 MPa", 0.25e6), ("0.30 MPa", 0.30e6)]),
    # The same pressures with the enveloping tyre: the pressure sets the stiffness and the contact patch's length
    # (the FMU derives both from tire.pressure), so a softer tyre also bridges more of the road's short waves.
    ("pressure_tc", "tyre pressure, enveloping tyre", [("0.20 MPa", 0.20e6), ("0.25 MPa", 0.25e6),
                                                        ("0.30 MPa", 0.30e6)]),
    ("speed", "speed", [("50 km/h", 50.0), ("60 km/h", 60.0), ("70 km/h", 70.0)]),
    # Damper curves (docs/model/dampers.md; "damping" above scales the whole curve). The baseline damper is linear (r = 1,
    # h = 1), so the rebound ratio goes ±25 % about it, and the knee levels carry the typical digressive slope
    # h = 0.4 (a knee has no effect on a straight line: the linear baseline is the knee at infinity).
    ("rebound", "damper rebound ratio", [("r = 0.75", 0.75), ("r = 1", 1.0), ("r = 1.25", 1.25)]),
    ("knee", "damper knee (h = 0.4)", [("vk = 0.05 m/s", 0.05), ("linear", None), ("vk = 0.2 m/s", 0.2)]),
]

# Factors with a baseline level of their own (the shared baseline is the point-contact tyre's).
OWN_BASELINE = {"pressure_tc"}
POINT_CONTACT, TANDEM_CAM = 1, 2  # tire.enveloping
# Exact seat a_w (docs/model/verification.md#parametric-study), cut-off road, class B, 60 km/h; ×2 for class C
# (a_w ∝ √Gd). They are the point-contact model's answers: every factor but the enveloping tyre's runs on it.
SPEC_AW_B = {("stiffness", 0): 0.529, ("stiffness", 2): 0.551, ("damping", 0): 0.504, ("damping", 2): 0.575,
             ("pressure", 0): 0.479, ("pressure", 2): 0.587, ("speed", 0): 0.484, ("speed", 2): 0.449, "base": 0.539}


# The summary figure's group titles carry the levels' unit, so that a group's three ticks fit under it.
GROUP_TITLES = {"pressure": "tyre pressure, MPa", "pressure_tc": "tyre pressure, MPa,\nenveloping tyre",
                "speed": "speed, km/h", "rebound": "damper rebound ratio r", "knee": "damper knee vk, m/s\n(h = 0.4)"}


def _tick(level_shown):
    """A level's tick in the summary figure: its number without the unit its group title gives, † below it."""
    label, mark = level_shown.removesuffix(f" {LIFTOFF_MARK}"), level_shown.endswith(LIFTOFF_MARK)
    for prefix in ("r = ", "vk = "):
        label = label.removeprefix(prefix)
    for unit in (" MPa", " km/h", " m/s"):
        label = label.removesuffix(unit)
    return label + (f"\n{LIFTOFF_MARK}" if mark else "")


def _factor_values(factor, x):
    if factor == "stiffness":
        return {"suspension.front.stiffness": 45000.0 * x, "suspension.rear.stiffness": 36000.0 * x}
    if factor == "damping":
        return {"suspension.front.damping": 3400.0 * x, "suspension.rear.damping": 2500.0 * x}
    if factor == "pressure":
        return {"tire.pressure": x}
    if factor == "pressure_tc":
        return {"tire.pressure": x, "tire.enveloping": TANDEM_CAM}
    if factor == "rebound":
        return {f"suspension.{a}.reboundRatio": x for a in ("front", "rear")}
    if factor == "knee":
        return {f"suspension.{a}.{p}": v for a in ("front", "rear") for p, v in (("kneeVelocity", x),
                                                                                  ("highSpeedRatio", 0.4))}
    return {"vehicle.speed": x * KMH}


METRICS = [  # column, label
    ("aw", "seat a_w (FMU), m/s²"),
    ("aw_psd", "seat a_w (Welch+Wk), m/s²"),
    ("body_rms", "RMS body accel, m/s²"),
    ("travel_f", "susp. travel F RMS, mm"),
    ("travel_r", "susp. travel R RMS, mm"),
    ("load_f", "tyre load F RMS, N"),
    ("load_r", "tyre load R RMS, N"),
    ("peak_main", "body PSD main peak (0.5–3 Hz), (m/s²)²/Hz"),
    ("f_main", "main peak f, Hz"),
    ("peak_hop", "body PSD hop peak (8–16 Hz), (m/s²)²/Hz"),
    ("f_hop", "hop peak f, Hz"),
]


def _run_metrics(r, st):
    s = r["summary"]
    fs = _fs(r)
    f, g = st.welch(_series_after(r, "body.heaveAcceleration", st.settle), fs)
    fm, gm = an.main_peak(f, g, 0.5, 3.0)
    fh, gh = an.main_peak(f, g, 8.0, 16.0)
    fseat, gseat = st.welch(_series_after(r, "seat.acceleration", st.settle), fs)
    return {"aw": s["comfort.seat.aw"], "aw_psd": an.aw_psd(fseat, gseat),
            "body_rms": s["rms:body.heaveAcceleration"],
            "travel_f": 1e3 * s["rms:suspension.front.travel"], "travel_r": 1e3 * s["rms:suspension.rear.travel"],
            "load_f": s["rms:tire.front.load"], "load_r": s["rms:tire.rear.load"],
            "peak_main": gm, "f_main": fm, "peak_hop": gh, "f_hop": fh,
            "liftoff": s.get("tire.liftOff", False), "_psd": (f, g),
            # None when the FMU predates tyre contact (then a lift-off means the linear tyre pulled the road)
            "airborne_f": s.get("tire.front.airborneTime"), "airborne_r": s.get("tire.rear.airborneTime"),
            "liftoffs": s.get("tire.liftOffCount"), "stop_contacts": s.get("suspension.stopContactCount"),
            "contact_f": s.get("tire.front.contactLength"), "contact_r": s.get("tire.rear.contactLength")}


LIFTOFF_MARK = "†"
CONTACT_F, CONTACT_R = "contact length F, mm", "contact length R, mm"  # tire.front/rear.contactLength, one tyre


def parametric_study(ex, out: Path, st: Settings, road_class=3, engine=False) -> dict:
    out = Path(out)
    out.mkdir(parents=True, exist_ok=True)
    duration = st.duration or 60.0
    seeds = st.seeds or 4
    base = {"road.class": road_class, "vehicle.speed": 60.0 * KMH, "tire.pressure": 0.25e6,
            "tire.enveloping": POINT_CONTACT}
    if not engine:
        base["engine.unbalance"] = 0.0
    specs, cells = [], {}  # (factor, level index) -> key prefix
    for factor, _, levels in FACTORS:
        for li, (lab, x) in enumerate(levels):
            cell = ("base", 1) if li == 1 and factor not in OWN_BASELINE else (factor, li)
            cells[(factor, li)] = cell
    unique = dict.fromkeys(cells.values())
    for cell in unique:
        factor, li = cell
        x = FACTORS[0][2][1][1] if factor == "base" else next(lv for f, _, lv in FACTORS if f == factor)[li][1]
        vals = dict(base, **(_factor_values(factor, x) if factor != "base" else {}))
        for s in range(1, seeds + 1):
            specs.append(RunSpec.make(f"par-{factor}-{li}-seed{s}", dict(vals, **{"road.seed": s}),
                                      meta={"cell": cell, "seed": s}, duration=duration, interval=st.interval,
                                      settle=st.settle, final=MODEL_FINAL))
    res = ex.map(specs, desc="parametric runs")
    failed = _failed(res)
    per = {}  # cell -> list of metric dicts (seed order)
    series = {}
    for sp, r in zip(specs, res):
        if r["ok"]:
            per.setdefault(sp.tags["cell"], []).append(_run_metrics(r, st))
            if sp.tags["seed"] == 1:
                series[sp.tags["cell"]] = r

    table, trend_rows = [], []
    for factor, flabel, levels in FACTORS:
        for li, (lab, x) in enumerate(levels):
            ms = per.get(cells[(factor, li)], [])
            row = {"factor": flabel, "level": lab, "seeds ok": len(ms)}
            for k, _ in METRICS:
                vals = np.array([m[k] for m in ms], float)
                row[k] = float(vals.mean()) if len(vals) else float("nan")
                row[k + "_sd"] = float(vals.std(ddof=1)) if len(vals) > 1 else 0.0
            row["tyre lift-off"] = any(m["liftoff"] for m in ms)
            n_lift = sum(bool(m["liftoff"]) for m in ms)
            row["runs with lift-off"] = f"{n_lift} of {len(ms)}"
            for k, name, scale in (("airborne_f", "airborne F, s", 1), ("airborne_r", "airborne R, s", 1),
                                   ("liftoffs", "lift-offs per run", 1), ("stop_contacts", "stop contacts per run", 1),
                                   ("contact_f", CONTACT_F, 1e3), ("contact_r", CONTACT_R, 1e3)):
                vals = [m[k] for m in ms if m[k] is not None]
                row[name] = scale * float(np.mean(vals)) if vals and len(vals) == len(ms) else None
            row["level shown"] = lab + (f" {LIFTOFF_MARK}" if n_lift else "")
            ref = SPEC_AW_B["base"] if cells[(factor, li)] == ("base", 1) else SPEC_AW_B.get((factor, li))
            row["exact a_w (class C, cut-off road)"] = 2 * ref if road_class == 3 and ref is not None else None
            table.append(row)
    cols = ["factor", "level", "seeds ok"] + [k for k, _ in METRICS] + [k + "_sd" for k, _ in METRICS] + [
        "tyre lift-off", "runs with lift-off", "airborne F, s", "airborne R, s", "lift-offs per run",
        "stop contacts per run", CONTACT_F, CONTACT_R, "exact a_w (class C, cut-off road)"]
    has_contact = any(r["airborne F, s"] is not None for r in table)
    write_csv(out / "parametric_table.csv", table, cols)

    # trend checks: the paper's claims
    claims = [
        ("stiffness", "stiffer springs: more acceleration (Fig. 9)", "aw", +1),
        ("stiffness", "stiffer springs: more body acceleration (Fig. 9)", "body_rms", +1),
        ("pressure", "harder tyres: more acceleration (Fig. 14)", "aw", +1),
        ("pressure", "harder tyres: more body acceleration (Fig. 14)", "body_rms", +1),
        ("speed", "faster: more acceleration (Fig. 16)", "aw", +1),
        ("speed", "faster: more body acceleration (Fig. 16)", "body_rms", +1),
        ("damping", "more damping: lower main resonance peak (Fig. 13)", "peak_main", -1),
        ("damping", "more damping: more body acceleration (Fig. 12)", "body_rms", +1),
        ("damping", "more damping: better comfort (conclusion 2)", "aw", -1),
        ("stiffness", "stiffer springs: higher main resonance peak (Fig. 10)", "peak_main", +1),
        ("pressure", "harder tyres: lower main resonance peak (Fig. 15)", "peak_main", -1),
        ("speed", "faster: lower main resonance peak (Fig. 17)", "peak_main", -1),
    ]
    for factor, claim, metric, sign in claims:
        lv = [np.array([m[metric] for m in per.get(cells[(factor, li)], [])], float) for li in range(3)]
        n = min(len(x) for x in lv)
        if n == 0:
            trend_rows.append({"claim": claim, "verdict": "no data"})
            continue
        lv = [x[:n] for x in lv]
        means = [float(x.mean()) for x in lv]
        d = sign * (lv[2] - lv[0])
        se = float(d.std(ddof=1) / math.sqrt(n)) if n > 1 else 0.0
        mono = sign * (means[1] - means[0]) > 0 and sign * (means[2] - means[1]) > 0
        sig = float(d.mean()) > 2 * se
        if mono and sig:
            verdict = "reproduced"
        elif sig and not mono:
            verdict = "not reproduced (not monotonic)"
        elif mono:
            verdict = "trend seen, within scatter"
        else:
            verdict = "not reproduced"
        trend_rows.append({"claim": claim, "metric": dict(METRICS)[metric], "low": means[0], "base": means[1],
                           "high": means[2], "high − low": float((lv[2] - lv[0]).mean()),
                           "± 2 SE (paired seeds)": 2 * se, "verdict": verdict,
                           "reason": _trend_reason(factor, metric, sign, means, verdict, base)})
    write_csv(out / "parametric_trends.csv", trend_rows)

    # figures: one per factor (time histories + PSD), and a summary
    figs = []
    for factor, flabel, levels in FACTORS:
        fig, (a1, a2) = plt.subplots(1, 2, figsize=(13, 4.2))
        for li, (lab, x) in enumerate(levels):
            cell = cells[(factor, li)]
            r = series.get(cell)
            if r is None:
                continue
            t = r["series"]["time"]
            t0w = st.settle + min(10.0, max(0.0, t[-1] - st.settle - 5.0))
            w = (t >= t0w) & (t < t0w + 5)
            a1.plot(t[w], r["series"]["body.heaveAcceleration"][w], lw=0.8, label=lab)
            psds = [m["_psd"] for m in per[cell]]
            f = psds[0][0]
            g = np.mean([p[1] for p in psds], axis=0)
            m = (f > 0) & (f <= 25)
            a2.semilogy(f[m], g[m], lw=1.0, label=lab)
        a1.set_title(f"body vertical acceleration, {flabel} (seed 1, 5 s)", fontsize=10)
        a1.set_xlabel("time, s"), a1.set_ylabel("m/s²"), a1.grid(alpha=0.3), a1.legend(fontsize=8)
        a2.set_title(f"body vertical acceleration PSD, {flabel} (mean of {seeds} seeds)", fontsize=10)
        a2.set_xlabel("frequency, Hz"), a2.set_ylabel("(m/s²)²/Hz"), a2.grid(alpha=0.3, which="both")
        a2.legend(fontsize=8)
        fig.tight_layout()
        figs.append((save_figure(fig, out / f"parametric_{factor}.png"), flabel))

    fig, ax = plt.subplots(figsize=(4 + 1.5 * len(FACTORS), 4))
    xs, labels, k = [], [], 0
    for factor, flabel, levels in FACTORS:
        rows = [r for r in table if r["factor"] == flabel]
        pos = np.arange(3) + k
        ax.errorbar(pos, [r["aw"] for r in rows], yerr=[r["aw_sd"] for r in rows], fmt="o-", capsize=4,
                    color="tab:blue", label="simulated (mean ± SD over seeds)" if k == 0 else None)
        if road_class == 3:
            spec = [r["exact a_w (class C, cut-off road)"] for r in rows]
            ax.plot(pos, [np.nan if v is None else v for v in spec], "k_", ms=16, mew=2,
                    label="exact (cut-off road)" if k == 0 else None)
        ax.text(pos[1], 1.0, GROUP_TITLES.get(factor, flabel), transform=ax.get_xaxis_transform(), ha="center",
                va="bottom", fontsize=9)
        xs += list(pos)
        labels += [_tick(r["level shown"]) for r in rows]
        k += 4
    ax.set_xticks(xs, labels, fontsize=8)
    if any(LIFTOFF_MARK in r["level shown"] for r in table):
        fig.text(0.01, -0.01, f"{LIFTOFF_MARK}: levels with runs in which a tyre left the road (see the table)",
                 fontsize=7, va="top", color="0.3")
    ax.set_ylabel("seat a_w, m/s²")
    ax.set_title(f"Seat a_w (ISO 2631-1 Wk) per factor level, {seeds} seeds × {duration:g} s", fontsize=10, pad=30)
    ax.grid(axis="y", alpha=0.3)
    ax.legend(fontsize=8, loc="lower left")
    fig.tight_layout()
    p_sum = save_figure(fig, out / "parametric_aw.png")

    rep = Report("Parametric study (second paper, Figs 9–17)", out)
    rep.p(f"Default vehicle on an ISO 8608 class {'ABCDEFGH'[road_class - 1]} road (Spectral generator), 60 km/h and "
          f"0.25 MPa unless varied; engine {'running' if engine else 'off (engine.unbalance = 0: road excitation only, as in the paper)'}. "
          f"Springs and dampers are scaled front and rear together (damping scales the whole damper curve; the rebound ratio "
          f"and the knee, with the digressive slope h = 0.4, are the curve's own factors, docs/model/dampers.md). {seeds} road seeds × {duration:g} s per level; the "
          f"same seeds at every level (the same road, paired comparison). Tyre: the point contact "
          f"(tire.enveloping = PointContact), whose answers the exact column gives, except in the factor 'tyre "
          f"pressure, enveloping tyre' (TandemCam). {st.welch_text(1 / st.interval)}")
    show = ["factor", "level shown", "aw", "aw_psd", "body_rms", "travel_f", "travel_r", "load_f", "load_r", "peak_main",
            "f_main", "f_hop", "runs with lift-off"] + (
        ["airborne F, s", "airborne R, s", "lift-offs per run", "stop contacts per run"] if has_contact else []) + (
        [CONTACT_F] if any(r[CONTACT_F] is not None for r in table) else []) + ["exact a_w (class C, cut-off road)"]
    summaries = [r["summary"] for r in res if r["ok"]]
    rep.p(statement(summaries))
    rep.table(table, show, headers=dict(METRICS, **{"level shown": "level"}))
    n_marked = sum(LIFTOFF_MARK in r["level shown"] for r in table)
    if n_marked and contact_ran(summaries) and not linear_tyre_ran(summaries):
        rep.p(f"{LIFTOFF_MARK}: {n_marked} of {len(table)} levels have runs in which a tyre left the road (counted "
              "in 'runs with lift-off'); the FMU's unilateral contact lets the wheel fly and land, so those figures "
              "hold, but they include the landings. Airborne times are the mean per run of each tyre's total time "
              f"off the road ({duration:g} s drives, from the start).")
    elif n_marked:
        why = "tyre contact was off" if has_contact else "this FMU has no tyre contact model"
        rep.p(f"{LIFTOFF_MARK}: {n_marked} of {len(table)} levels have runs in which the dynamic tyre load reached "
              f"the static axle load (tire.liftOff) and {why}, so there the linear tyre pulled the road down: "
              "those figures are those of a linear model outside its validity, not of a car leaving the ground.")
    patch = _patch_sentence(table)
    if patch:
        rep.p(patch)
    rep.h("The paper's trends")
    rep.table(trend_rows, ["claim", "low", "base", "high", "high − low", "± 2 SE (paired seeds)", "verdict", "reason"])
    rep.figure(p_sum, "Seat a_w per factor level")
    for p, flabel in figs:
        rep.figure(p, f"{flabel}: overlaid body vertical acceleration time histories and PSDs")
    if failed:
        rep.h("Failed runs")
        rep.table(failed)
    rep.p("Tables: parametric_table.csv (means and SDs over seeds), parametric_trends.csv (trend verdicts).")
    html = rep.write()
    return {"name": "parametric", "report": html, "table": table, "trends": trend_rows, "failed": failed,
            "figures": [p_sum] + [p for p, _ in figs]}


def _patch_sentence(table) -> str | None:
    """What the pressure does to the contact patch, from the FMU's tire.front.contactLength per pressure level."""
    rows = [r for r in table if r["factor"] == "tyre pressure, enveloping tyre" and r[CONTACT_F] is not None]
    if len(rows) < 2:
        return None
    point = {r["level"]: r for r in table if r["factor"] == "tyre pressure"}
    parts = [f"{r['level']}: {r[CONTACT_F]:.0f} mm, a_w {r['aw']:.3f} m/s²"
             + (f" (point contact {point[r['level']]['aw']:.3f})" if r["level"] in point else "") for r in rows]
    return ("Tyre pressure moves the contact patch as well as the stiffness: a softer tyre is deflected more by "
            "the same load, so its patch is longer (the FMU's static contact length of one front tyre, "
            "tire.front.contactLength) and the enveloping tyre bridges more of the road's short waves. "
            + "; ".join(parts) + ".")


def _trend_reason(factor, metric, sign, means, verdict, base):
    L = L_DEFAULT
    if factor == "speed" and verdict != "reproduced" and metric in ("aw", "body_rms"):
        notch = ", ".join(f"{kmh} km/h: {3 * kmh * KMH / (2 * L):.1f} Hz" for kmh in (50, 60, 70))
        return ("Front and rear wheels see the same road L/v apart: the heave input is filtered by "
                "|1 + e^(−j2πfL/v)|, with notches at f = (2k+1)·v/(2L). The second notch (" + notch + ") lands on "
                "wheel hop (11.8–12.5 Hz) at 70 km/h, and hop dominates the Wk-weighted seat a_w, so a_w falls from "
                "60 to 70 km/h although the road input grows with v (exact, docs/model/verification.md#parametric-study: 0.968 / 1.078 / 0.898 m/s² for class C).")
    if factor == "speed" and metric == "peak_main":
        return ("Road input velocity PSD grows ∝ v, so the body-mode peak grows with speed except where the "
                "wheelbase filter's first notch f = v/(2L) (3.2–3.7 Hz) moves; the paper's falling peak is not what a "
                "linear model on a stationary road gives." if verdict != "reproduced" else
                "Reproduced; the wheelbase filter shifts the input's notches with speed.")
    if factor == "damping" and metric == "aw":
        return ("Not reproduced for a_w: more damping lowers the body-mode peak but passes more road input through "
                "the dampers above the body modes (4–12 Hz, where Wk is largest), so Wk-weighted a_w rises "
                "(exact, docs/model/verification.md#parametric-study: 1.008 / 1.078 / 1.150 m/s²). The paper's own Fig. 12 also shows acceleration rising."
                if verdict != "reproduced" else "Reproduced.")
    if factor == "pressure" and metric == "peak_main":
        return ("Tyre stiffness hardly touches the body modes (they are set by the springs in series with much "
                "stiffer tyres: 1.186 → 1.198 → 1.206 Hz undamped); a stiffer tyre raises hop and the transmitted "
                "high-frequency input, so the main peak rises slightly instead." if verdict != "reproduced"
                else "Reproduced.")
    if factor == "stiffness" and metric == "peak_main" and verdict != "reproduced":
        return ("Stiffer springs raise the body-mode frequency (1.05 → 1.20 → 1.32 Hz) and lower its damping ratio; "
                "the PSD peak of acceleration then follows ∝ f⁴·|H|², within the scatter shown.")
    if verdict == "reproduced":
        return "Reproduced: monotonic in the paper's direction, and the paired difference exceeds twice its SE."
    if verdict == "trend seen, within scatter":
        return "Direction as in the paper, but the change is within twice the paired standard error: more seeds."
    return "The model gives the opposite direction; see the PSD figure for where the power moves."
