"""The studies of issue #5: PSD at the measured places, parametric study, speed sweep with measured comparison, and a
general parameter sweep with Monte Carlo over road seeds. Each builds RunSpecs, runs them through an Executor, and
writes PNG figures, CSV tables and one self-contained report.html into its folder."""

from __future__ import annotations

import itertools
import math
import textwrap
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from . import analysis as an
from . import modes
from .measured import Record, load_record
from .model_statement import (FLIGHT_COLUMNS, MODEL_FINAL, contact_ran, flight_sentence, flights, linear_tyre_ran,
                              statement)
from .report import Report, plt, save_figure, write_csv
from .runner import RunSpec

KMH = 1 / 3.6
L_DEFAULT = 1.19 + 1.41


@dataclass
class Settings:
    """What every study shares (CLI options)."""

    duration: float | None = None  # None: the study's default
    interval: float = 0.005  # s; ≤ 5 ms so that the 25 Hz engine line and the Wk band are resolved
    nperseg: int = 4096  # Welch segment at 200 Hz: Δf = 0.0488 Hz, 20.5 s
    overlap: float = 0.5
    window: str = "hann"
    settle: float = 3.0
    seeds: int | None = None  # None: the study's default

    def welch(self, x, fs):
        return an.welch_psd(x, fs, nperseg=self.nperseg, overlap=self.overlap, window=self.window)

    def welch_text(self, fs) -> str:
        n = self.nperseg
        return (f"Welch PSD: {self.window} window, {n}-sample segments ({n / fs:.2f} s, Δf = {fs / n:.4f} Hz), "
                f"{self.overlap:.0%} overlap, mean removed per segment, one-sided density; the first {self.settle:g} s "
                "of each run (start from rest) are left out.")


def _series_after(r, name, settle):
    t = r["series"]["time"]
    return r["series"][name][t >= settle - 1e-9]


def _fs(r):
    t = r["series"]["time"]
    return 1.0 / float(t[1] - t[0])


def _failed(results):
    return [{"run": r["key"], "error": r["error"]} for r in results if not r["ok"]]


# =====================================================================================================================
# 1. PSD at the measured places (first paper, Figs 7–12)
# =====================================================================================================================

PLACES = [  # (id, label, how, paper figure, paper peak Hz)
    ("seat", "driver-seat base", "seat.acceleration", "Fig. 7", 10.0),
    ("front_mount", "body above front axle (front axle gudgeon)", "body+a", "Fig. 8", 25.0),
    ("rear_mount", "body above rear axle (rear axle gudgeon)", "body-b", "Fig. 9", 3.0),
    ("engine", "engine (cylinder block)", "engine.acceleration", "Fig. 10", 9.0),
    ("rear_axle", "rear axle", "axle.rear.acceleration", "Fig. 11", 7.0),
    ("front_axle", "front axle", "axle.front.acceleration", "Fig. 12", 10.0),
    ("body", "body CG", "body.heaveAcceleration", "–", None),
]


def _place_signal(r, how, values, settle):
    a = values.get("geometry.frontAxle", 1.19)
    b = values.get("geometry.rearAxle", 1.41)
    if how in ("body+a", "body-b"):
        zb = _series_after(r, "body.heaveAcceleration", settle)
        th = _series_after(r, "body.pitchAcceleration", settle)
        return zb + a * th if how == "body+a" else zb - b * th
    return _series_after(r, how, settle)


def _nearest_mode(f, values, tol=0.15):
    dm = modes.damped_modes(values)
    cands = [(dm[0][0], f"body bounce / pitch ({dm[0][0]:.2f} / {dm[1][0]:.2f} Hz)"),
             (dm[1][0], f"body bounce / pitch ({dm[0][0]:.2f} / {dm[1][0]:.2f} Hz)"),
             (dm[2][0], f"engine on mounts ({dm[2][0]:.2f} Hz)"),
             (dm[3][0], f"wheel hop ({dm[3][0]:.2f} / {dm[4][0]:.2f} Hz)"),
             (dm[4][0], f"wheel hop ({dm[3][0]:.2f} / {dm[4][0]:.2f} Hz)")]
    if values.get("engine.unbalance", 1.0) != 0:
        fe = modes.engine_frequency(values)
        cands.append((fe, f"engine excitation ({fe:g} Hz)"))
    fd, name = min(cands, key=lambda c: abs(math.log(f / c[0])))
    return (name if abs(f - fd) <= tol * fd else None), fd


def psd_study(ex, out: Path, st: Settings, speed_kmh=40.0, road_class=3, generator=3) -> dict:
    out = Path(out)
    out.mkdir(parents=True, exist_ok=True)
    duration = st.duration or 120.0
    seeds = st.seeds or 4
    base = {"vehicle.speed": speed_kmh * KMH, "road.class": road_class, "road.generator": generator}
    specs = []
    for eng in ("on", "off"):
        for s in range(1, seeds + 1):
            v = dict(base, **{"road.seed": s})
            if eng == "off":
                v["engine.unbalance"] = 0.0
            specs.append(RunSpec.make(f"psd-engine{eng}-seed{s}", v, meta={"engine": eng, "seed": s},
                                      duration=duration, interval=st.interval, settle=st.settle, final=MODEL_FINAL))
    res = ex.map(specs, desc="PSD runs")
    failed = _failed(res)
    ok = [(sp, r) for sp, r in zip(specs, res) if r["ok"]]
    if not ok:
        raise RuntimeError(f"every PSD run failed: {failed[:3]}")
    fs = _fs(ok[0][1])
    values_on = dict(base)

    spectra = {}  # (place, engine) -> (f, mean PSD over seeds)
    for pid, _, how, _, _ in PLACES:
        for eng in ("on", "off"):
            gs = []
            for sp, r in ok:
                if sp.tags["engine"] == eng:
                    f, g = st.welch(_place_signal(r, how, sp.values, st.settle), fs)
                    gs.append(g)
            spectra[(pid, eng)] = (f, np.mean(gs, axis=0))

    fmodes = modes.damped_modes(values_on)
    rows = []
    for pid, label, how, fig, paper in PLACES:
        f, g = spectra[(pid, "on")]
        fpk, gpk = an.main_peak(f, g, fmin=0.5, fmax=50.0)
        fo, go = spectra[(pid, "off")]
        fpk_off, _ = an.main_peak(fo, go, fmin=0.5, fmax=50.0)
        peaks = an.local_peaks(f, g, n=4, fmin=0.5, fmax=50.0, min_sep=1.5)
        mode, _ = _nearest_mode(fpk, values_on)
        row = {"place": label, "signal": how.replace("body+a", "body.heaveAcceleration + a·body.pitchAcceleration")
               .replace("body-b", "body.heaveAcceleration − b·body.pitchAcceleration"),
               "paper figure": fig, "paper peak Hz": paper, "model main peak Hz": fpk, "PSD at peak": gpk,
               "model mode at peak": mode or "none within 15 %",
               "main peak without engine Hz": fpk_off,
               "other peaks Hz": ", ".join(f"{p:.2f}" for p, _ in peaks if abs(p - fpk) > 0.2)}
        if paper:
            near = [p for p, _ in peaks if abs(p - paper) <= 0.15 * paper]
            mode_p, fmode_p = _nearest_mode(paper, values_on)
            row["agreement"] = ("agrees" if abs(fpk - paper) <= 0.15 * paper else "differs")
            row["model peak near paper value"] = (f"{near[0]:.2f}" if near else "none")
            row["explanation"] = _psd_explanation(pid, paper, fpk, fpk_off, mode, mode_p, near, fmodes, f, g,
                                                  speed_kmh)
        rows.append(row)

    cols = ["place", "paper figure", "paper peak Hz", "model main peak Hz", "model mode at peak",
            "main peak without engine Hz", "other peaks Hz", "model peak near paper value", "agreement", "explanation",
            "signal", "PSD at peak"]
    write_csv(out / "psd_peaks.csv", rows, cols)
    spec_rows = []
    f0 = spectra[(PLACES[0][0], "on")][0]
    for i, fi in enumerate(f0):
        row = {"f_Hz": float(fi)}
        for pid, *_ in PLACES:
            row[f"{pid}_engine_on"] = float(spectra[(pid, "on")][1][i])
            row[f"{pid}_engine_off"] = float(spectra[(pid, "off")][1][i])
        spec_rows.append(row)
    write_csv(out / "psd_spectra.csv", spec_rows)

    # figures
    fig, axes = plt.subplots(4, 2, figsize=(12, 13))
    for ax, (pid, label, how, figname, paper) in zip(axes.flat, PLACES):
        f, g = spectra[(pid, "on")]
        fo, go = spectra[(pid, "off")]
        m = (f > 0) & (f <= 40)
        ax.semilogy(f[m], g[m], lw=1.0, label="engine on (750 rpm, order 2)")
        ax.semilogy(fo[m], go[m], lw=0.8, ls="--", color="0.45", label="engine off")
        for fd, _ in fmodes:
            ax.axvline(fd, color="tab:green", lw=0.6, alpha=0.6)
        ax.axvline(modes.engine_frequency(values_on), color="tab:orange", lw=0.6, alpha=0.7)
        if paper:
            ax.axvline(paper, color="tab:red", lw=1.2, ls=":", label=f"paper's peak {paper:g} Hz ({figname})")
        fpk = next(r["model main peak Hz"] for r in rows if r["place"] == label)
        ax.plot([fpk], [np.interp(fpk, f, g)], "v", color="k", ms=6, label=f"model main peak {fpk:.2f} Hz")
        ax.set_title(label, fontsize=10)
        ax.set_xlabel("frequency, Hz")
        ax.set_ylabel("PSD, (m/s²)²/Hz")
        ax.set_xlim(0, 40)
        ax.legend(fontsize=7, loc="lower left")
        ax.grid(alpha=0.3, which="both")
    axes.flat[-1].axis("off")
    axes.flat[-1].text(0.02, 0.5, "green: damped natural frequencies\n" + "\n".join(
        f"  {n}: {fd:.2f} Hz (ζ {z:.2f})" for (fd, z), n in zip(fmodes, modes.MODE_NAMES))
        + f"\norange: engine excitation {modes.engine_frequency(values_on):g} Hz\nred dotted: first paper's peak",
        fontsize=9, va="center")
    fig.suptitle(f"Vertical acceleration PSD at {speed_kmh:g} km/h, Wiener road class {'ABCDEFGH'[road_class - 1]}, "
                 f"mean of {seeds} seeds × {duration:g} s", fontsize=11)
    fig.tight_layout()
    p_psd = save_figure(fig, out / "psd_places.png")

    sp0, r0 = next((sp, r) for sp, r in ok if sp.tags["engine"] == "on")
    t = r0["series"]["time"]
    t0w = st.settle + min(10.0, max(0.0, t[-1] - st.settle - 3.0))
    w = (t >= t0w) & (t < t0w + 3)
    fig, axes = plt.subplots(len(PLACES) - 1, 1, figsize=(11, 11), sharex=True)
    for ax, (pid, label, how, *_r) in zip(axes, PLACES[:-1]):
        x = _place_signal(r0, how, sp0.values, 0.0)
        ax.plot(t[w], x[w], lw=0.7)
        ax.set_ylabel("m/s²")
        ax.set_title(label, fontsize=9)
        ax.grid(alpha=0.3)
    axes[-1].set_xlabel("time, s")
    fig.suptitle(f"Vertical acceleration, 3 s of seed 1, {speed_kmh:g} km/h, engine on", fontsize=11)
    fig.tight_layout()
    p_time = save_figure(fig, out / "psd_time_histories.png")

    rep = Report("PSD at the measured places (first paper, Figs 7–12)", out)
    rep.p(f"Default vehicle at {speed_kmh:g} km/h on a Wiener-process road (road.generator = Wiener, class "
          f"{'ABCDEFGH'[road_class - 1]}, cut-off 0.011 cycle/m) as in the first paper, engine running at 750 rpm "
          f"(order 2: 25 Hz). {seeds} road seeds × {duration:g} s, output every {st.interval * 1e3:g} ms "
          f"(fs = {fs:g} Hz), internal step 1 ms. {st.welch_text(fs)} PSDs are averaged over the seeds; the same "
          "runs with engine.unbalance = 0 are drawn dashed to show which peaks the engine makes.")
    rep.p("The places: the first paper's driver-chair base, front and rear axle 'gudgeon' (read here as the body "
          "points above the axles, zb + a·θ and zb − b·θ), engine cylinder block, rear axle and front axle, plus "
          "the body CG. The model is a rigid 5-DOF body: its only modes are the two body modes, the engine on its "
          "mounts and the two wheel hops; it has no panel, frame, seat or driveline modes.")
    summaries = [r["summary"] for _, r in ok]
    rep.p(statement(summaries))
    if flight_sentence(summaries, "moments"):
        rep.p(flight_sentence(summaries, "moments"))
        rep.table([{"runs": len(summaries), **flights(summaries)}], ["runs", *FLIGHT_COLUMNS])
    rep.table(rows, ["place", "paper figure", "paper peak Hz", "model main peak Hz", "model mode at peak",
                     "main peak without engine Hz", "other peaks Hz", "agreement"])
    rep.h("Each peak, explained")
    rep.ul([f"<b>{r['place']}</b> ({r['paper figure']}): {r['explanation']}" for r in rows if r.get("explanation")],
           raw=True)
    rep.figure(p_psd, "PSD at the six places and the body CG; model modes in green, engine line orange, "
                      "paper's peak red")
    rep.figure(p_time, "Time histories (3 s) at the six places")
    if failed:
        rep.h("Failed runs")
        rep.table(failed)
    rep.p("Tables: psd_peaks.csv (peaks), psd_spectra.csv (all spectra).")
    html = rep.write()
    return {"name": "psd", "report": html, "rows": rows, "failed": failed, "figures": [p_psd, p_time]}


def _psd_explanation(pid, paper, fpk, fpk_off, mode, mode_p, near, fmodes, f, g, speed_kmh):
    fb, fp_, fe, ffh, frh = (x for x, _ in fmodes)
    v = speed_kmh * KMH
    notches = [(2 * k + 1) * v / (2 * L_DEFAULT) for k in range(12)]
    notch = min(notches, key=lambda n: abs(n - paper))
    g_at = lambda x: float(g[int(np.argmin(np.abs(f - x)))])
    line = g_at(25.0) / g_at(fpk)
    at = f"The model's main peak is {fpk:.2f} Hz" + (f", the {mode}" if mode else "")
    nearp = (f"; it has a peak at {near[0]:.2f} Hz near the paper's {paper:g} Hz" if near else
             f"; it has no peak near the paper's {paper:g} Hz")
    agree = (f"Agrees with the paper's {paper:g} Hz." if abs(fpk - paper) <= 0.15 * paper
             else f"Differs from the paper's {paper:g} Hz.")
    why = {
        "seat": (f"The seat is 0.15 m behind the CG and moves mainly in heave. On a Wiener road the road velocity "
                 f"is white, so its acceleration PSD has two humps of similar height: the body modes "
                 f"({fb:.2f} / {fp_:.2f} Hz) and wheel hop ({ffh:.2f} / {frh:.2f} Hz) passed through the suspension; "
                 f"which one is the maximum depends on the record (here {fpk:.2f} Hz). Close to the paper's 10 Hz the "
                 f"model has a dip: front and rear wheels see the same road L/v = {L_DEFAULT / v:.3f} s apart and "
                 f"the heave input |1 + e^(-j2πfL/v)| has notches at (2k+1)·v/(2L), one at {notch:.2f} Hz. A 10 Hz "
                 f"main peak at a real seat base comes from a floor-panel or seat-frame resonance (or the hop of a "
                 f"car with softer tyres), which a rigid body has not. The 25 Hz engine line is {line:.1e} of the "
                 f"main peak here."),
        "front_mount": (f"The paper's 25 Hz is the engine's second order at 750 rpm idle, and the model has the 25 Hz "
                        f"line at this point (the mounts act 0.10 m ahead of it), but at {line:.1e} of its main peak: "
                        f"the point sits next to the mounts, so the lightly damped engine-on-mounts mode "
                        f"({fe:.2f} Hz, ζ {fmodes[2][1]:.2f}) dominates, excited by the road (same peak with the "
                        f"engine off: {fpk_off:.2f} Hz). A real front structure is flexible around the mount brackets "
                        f"and amplifies 25 Hz; a rigid body only transmits the mount force to its CG and pitch."),
        "rear_mount": (f"The rear body point moves in the rear-end / pitch mode ({fp_:.2f} Hz damped); no mode of the "
                       f"model is near 3 Hz, and {('the peak at ' + format(near[0], '.2f') + ' Hz is a lobe between wheelbase-filter notches, not a mode') if near else 'nothing else peaks there'}. "
                       f"The paper's 3 Hz is above both body modes and below the hops: a body bending or a trailing-"
                       f"arm / seat mode of a real car; a rigid 5-DOF body has none."),
        "engine": (f"The paper's 9 Hz matches the engine on its mounts (9.0 Hz with the body held, {fe:.2f} Hz "
                   f"coupled), and the model's road-excited engine PSD does peak there (main peak {fpk_off:.2f} Hz "
                   f"with the engine off). With the engine running, the shaking force acts on the engine mass itself "
                   f"(≈159 N on 160 kg, ≈1 m/s² amplitude at 25 Hz), so the 25 Hz line is the main peak."),
        "rear_axle": (f"The rear axle's main peak is the wheel-hop hump ({ffh:.2f}–{frh:.2f} Hz damped; the rear "
                      f"hop is coupled to the front one through the body, and the hump is broad, ζ ≈ 0.2–0.3). A 7 Hz hop would need about (12.7/7)² ≈ 3.3× the "
                      f"unsprung mass or a much softer tyre; the paper's 7 Hz is more likely a beam-axle wind-up or "
                      f"driveline mode, which a 5-DOF model has not."),
        "front_axle": (f"The front axle carries the broad front-hop hump ({ffh:.2f} Hz damped, ζ {fmodes[3][1]:.2f}) "
                       f"with the lightly damped engine-on-mounts mode ({fe:.2f} Hz) next to it: the engine hangs on "
                       f"the body right above the front axle, so the two are coupled (same peaks with the engine off: "
                       f"main {fpk_off:.2f} Hz). The paper's 10 Hz is " + ("reproduced within 15 %." if abs(fpk - paper)
                       <= 0.15 * paper else f"{100 * (1 - paper / fpk):.0f} % below the model's peak: a real tyre's "
                       "lower dynamic stiffness and a heavier real front corner (brakes, knuckle, half shafts) put the "
                       "hop lower.")),
    }[pid]
    return f"{agree} {at}{nearp}. {why}"


# =====================================================================================================================
# 2. Parametric study (second paper, Figs 9–17)
# =====================================================================================================================

FACTORS = [  # factor, label, levels (label, start-value builder), baseline level index 1
    ("stiffness", "suspension stiffness", [("×0.75", 0.75), ("×1", 1.0), ("×1.25", 1.25)]),
    ("damping", "suspension damping", [("×0.75", 0.75), ("×1", 1.0), ("×1.25", 1.25)]),
    ("pressure", "tyre pressure", [("0.20 MPa", 0.20e6), ("0.25 MPa", 0.25e6), ("0.30 MPa", 0.30e6)]),
    ("speed", "speed", [("50 km/h", 50.0), ("60 km/h", 60.0), ("70 km/h", 70.0)]),
    # Damper curves (docs/model/dampers.md; "damping" above scales the whole curve). The baseline damper is linear (r = 1,
    # h = 1), so the rebound ratio goes ±25 % about it, and the knee levels carry the typical digressive slope
    # h = 0.4 (a knee has no effect on a straight line: the linear baseline is the knee at infinity).
    ("rebound", "damper rebound ratio", [("r = 0.75", 0.75), ("r = 1", 1.0), ("r = 1.25", 1.25)]),
    ("knee", "damper knee (h = 0.4)", [("vk = 0.05 m/s", 0.05), ("linear", None), ("vk = 0.2 m/s", 0.2)]),
]

# Exact seat a_w (docs/model/verification.md#parametric-study), cut-off road, class B, 60 km/h; ×2 for class C (a_w ∝ √Gd). Reference only.
SPEC_AW_B = {("stiffness", 0): 0.529, ("stiffness", 2): 0.551, ("damping", 0): 0.504, ("damping", 2): 0.575,
             ("pressure", 0): 0.479, ("pressure", 2): 0.587, ("speed", 0): 0.484, ("speed", 2): 0.449, "base": 0.539}


def _factor_values(factor, x):
    if factor == "stiffness":
        return {"suspension.front.stiffness": 45000.0 * x, "suspension.rear.stiffness": 36000.0 * x}
    if factor == "damping":
        return {"suspension.front.damping": 3400.0 * x, "suspension.rear.damping": 2500.0 * x}
    if factor == "pressure":
        return {"tire.pressure": x}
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
            "liftoffs": s.get("tire.liftOffCount"), "stop_contacts": s.get("suspension.stopContactCount")}


LIFTOFF_MARK = "†"


def parametric_study(ex, out: Path, st: Settings, road_class=3, engine=False) -> dict:
    out = Path(out)
    out.mkdir(parents=True, exist_ok=True)
    duration = st.duration or 60.0
    seeds = st.seeds or 4
    base = {"road.class": road_class, "vehicle.speed": 60.0 * KMH, "tire.pressure": 0.25e6}
    if not engine:
        base["engine.unbalance"] = 0.0
    specs, cells = [], {}  # (factor, level index) -> key prefix
    for factor, _, levels in FACTORS:
        for li, (lab, x) in enumerate(levels):
            cell = ("base" if li == 1 else factor, li if li != 1 else 1)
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
            for k, name in (("airborne_f", "airborne F, s"), ("airborne_r", "airborne R, s"),
                            ("liftoffs", "lift-offs per run"), ("stop_contacts", "stop contacts per run")):
                vals = [m[k] for m in ms if m[k] is not None]
                row[name] = float(np.mean(vals)) if vals and len(vals) == len(ms) else None
            row["level shown"] = lab + (f" {LIFTOFF_MARK}" if n_lift else "")
            ref = SPEC_AW_B["base"] if li == 1 else SPEC_AW_B.get((factor, li))
            row["exact a_w (class C, cut-off road)"] = 2 * ref if road_class == 3 and ref is not None else None
            table.append(row)
    cols = ["factor", "level", "seeds ok"] + [k for k, _ in METRICS] + [k + "_sd" for k, _ in METRICS] + [
        "tyre lift-off", "runs with lift-off", "airborne F, s", "airborne R, s", "lift-offs per run",
        "stop contacts per run", "exact a_w (class C, cut-off road)"]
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
        ax.text(pos[1], 1.0, flabel, transform=ax.get_xaxis_transform(), ha="center", va="bottom", fontsize=9)
        xs += list(pos)
        labels += [r["level shown"].replace(f" {LIFTOFF_MARK}", f"\n{LIFTOFF_MARK}") for r in rows]
        k += 4
    ax.set_xticks(xs, labels, fontsize=8)
    if any(LIFTOFF_MARK in r["level shown"] for r in table):
        fig.text(0.01, -0.01, f"{LIFTOFF_MARK}: levels with runs in which a tyre left the road (see the table)",
                 fontsize=7, va="top", color="0.3")
    ax.set_ylabel("seat a_w, m/s²")
    ax.set_title(f"Seat a_w (ISO 2631-1 Wk) per factor level, {seeds} seeds × {duration:g} s", fontsize=10, pad=18)
    ax.grid(axis="y", alpha=0.3)
    ax.legend(fontsize=8, loc="lower left")
    fig.tight_layout()
    p_sum = save_figure(fig, out / "parametric_aw.png")

    rep = Report("Parametric study (second paper, Figs 9–17)", out)
    rep.p(f"Default vehicle on an ISO 8608 class {'ABCDEFGH'[road_class - 1]} road (Spectral generator), 60 km/h and "
          f"0.25 MPa unless varied; engine {'running' if engine else 'off (engine.unbalance = 0: road excitation only, as in the paper)'}. "
          f"Springs and dampers are scaled front and rear together (damping scales the whole damper curve; the rebound ratio "
          f"and the knee, with the digressive slope h = 0.4, are the curve's own factors, docs/model/dampers.md). {seeds} road seeds × {duration:g} s per level; the "
          f"same seeds at every level (the same road, paired comparison). {st.welch_text(1 / st.interval)}")
    show = ["factor", "level shown", "aw", "aw_psd", "body_rms", "travel_f", "travel_r", "load_f", "load_r", "peak_main",
            "f_main", "f_hop", "runs with lift-off"] + (
        ["airborne F, s", "airborne R, s", "lift-offs per run", "stop contacts per run"] if has_contact else []) + [
        "exact a_w (class C, cut-off road)"]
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


# =====================================================================================================================
# 3. Speed sweep on a rough road with measured comparison (third paper)
# =====================================================================================================================

PAPER_DIFF = {20: 1.33, 30: 6.8, 40: 9.88}


def speed_sweep_study(ex, out: Path, st: Settings, measured: dict | None = None, speeds=(20, 30, 40),
                      roughness=10000e-6, generator=2, measured_note: str | None = None) -> dict:
    """measured: {speed km/h: CSV path}. roughness: Gd(n0) of a Custom road (the paper's 10000e-6 m³, class F)."""
    out = Path(out)
    out.mkdir(parents=True, exist_ok=True)
    duration = st.duration or 60.0
    seeds = st.seeds or 1
    base = {"road.class": 9, "road.roughness": roughness, "road.generator": generator}
    specs = [RunSpec.make(f"speed-{v}-seed{s}", dict(base, **{"vehicle.speed": v * KMH, "road.seed": s}),
                          meta={"speed": v, "seed": s}, duration=duration, interval=st.interval, settle=st.settle,
                          final=MODEL_FINAL)
             for v in speeds for s in range(1, seeds + 1)]
    res = ex.map(specs, desc="speed-sweep runs")
    failed = _failed(res)
    recs = {int(k): (v if isinstance(v, Record) else load_record(v)) for k, v in (measured or {}).items()}

    rows, sim_seat = [], {}
    for v in speeds:
        rs = [(sp, r) for sp, r in zip(specs, res) if sp.tags["speed"] == v and r["ok"]]
        if not rs:
            rows.append({"speed km/h": v, "runs ok": 0})
            continue
        aw_fmu = [r["summary"]["comfort.seat.aw"] for _, r in rs]
        aw_py = [an.aw_time(r["series"]["seat.acceleration"], _fs(r), settle=st.settle) for _, r in rs]
        sim_seat[v] = rs[0][1]
        row = {"speed km/h": v, "runs ok": len(rs), "a_w sim (FMU), m/s²": float(np.mean(aw_fmu)),
               "a_w sim (Python Wk), m/s²": float(np.mean(aw_py)),
               "a_w sim SD over seeds": float(np.std(aw_py, ddof=1)) if len(aw_py) > 1 else 0.0,
               "tyre load F RMS, N": float(np.mean([r["summary"]["rms:tire.front.load"] for _, r in rs])),
               "tyre lift-off": any(r["summary"].get("tire.liftOff", False) for _, r in rs),
               "runs with lift-off": f"{sum(bool(r['summary'].get('tire.liftOff')) for _, r in rs)} of {len(rs)}",
               **flights([r["summary"] for _, r in rs]),
               "paper difference %": PAPER_DIFF.get(v)}
        if v in recs:
            rec = recs[v]
            aw_m = an.aw_time(rec.a, rec.fs, settle=st.settle if rec.duration > 2 * st.settle else 0.0)
            row["a_w measured, m/s²"] = aw_m
            row["measured fs, Hz"] = rec.fs
            row["difference %"] = an.percent_difference(row["a_w sim (Python Wk), m/s²"], aw_m)
        rows.append(row)
    cols = ["speed km/h", "runs ok", "a_w sim (FMU), m/s²", "a_w sim (Python Wk), m/s²", "a_w sim SD over seeds",
            "a_w measured, m/s²", "measured fs, Hz", "difference %", "paper difference %", "tyre load F RMS, N",
            "tyre lift-off", "runs with lift-off", *FLIGHT_COLUMNS]
    write_csv(out / "speed_sweep.csv", rows, cols)
    summaries = [r["summary"] for r in res if r["ok"]]

    figs = []
    fig, ax = plt.subplots(figsize=(7, 4))
    sv = [r["speed km/h"] for r in rows if "a_w sim (FMU), m/s²" in r]
    ax.plot(sv, [r["a_w sim (FMU), m/s²"] for r in rows if r["speed km/h"] in sv], "o-", label="sim, FMU comfort.seat.aw")
    ax.plot(sv, [r["a_w sim (Python Wk), m/s²"] for r in rows if r["speed km/h"] in sv], "s--",
            label="sim, Python Wk (resampled 2 kHz)")
    mv = [r for r in rows if "a_w measured, m/s²" in r]
    if mv:
        # a short legend entry; the record's full description goes under the axes, wrapped to the figure's width
        synthetic = "SYNTHETIC" in (measured_note or "")
        ax.plot([r["speed km/h"] for r in mv], [r["a_w measured, m/s²"] for r in mv], "k^", ms=8,
                label="record (synthetic example, not a measurement)" if synthetic else "record")
        for r in mv:
            ax.annotate(f"{r['difference %']:+.2f} %", (r["speed km/h"], r["a_w measured, m/s²"]),
                        textcoords="offset points", xytext=(6, -12), fontsize=8)
        if measured_note:
            fig.text(0.01, -0.02, textwrap.fill("Record: " + measured_note, 110), fontsize=7, va="top",
                     color="0.3")
    ax.margins(x=0.15, y=0.12)
    ax.set_xlabel("speed, km/h"), ax.set_ylabel("seat a_w, m/s²"), ax.grid(alpha=0.3)
    ax.legend(fontsize=8, loc="upper left")
    ax.set_title(f"Seat a_w on a rough road (Gd(n0) = {roughness * 1e6:g}e-6 m³, class F)", fontsize=10)
    fig.tight_layout()
    figs.append((save_figure(fig, out / "speed_sweep_aw.png"), "Seat a_w against speed, simulated and record"))

    fig, axes = plt.subplots(len(speeds), 2, figsize=(13, 3.2 * len(speeds)), squeeze=False)
    for (a1, a2), v in zip(axes, speeds):
        r = sim_seat.get(v)
        if r is None:
            continue
        t = r["series"]["time"]
        w = (t >= st.settle) & (t < st.settle + 5)
        a1.plot(t[w] - st.settle, r["series"]["seat.acceleration"][w], lw=0.7, label="sim")
        fs = _fs(r)
        x, fsw = an.weighted_signal(r["series"]["seat.acceleration"], fs)
        f, g = an.welch_psd(x[int(st.settle * fsw):], fsw, nperseg=int(2 ** round(math.log2(20 * fsw))))
        m = (f > 0) & (f <= 40)
        a2.semilogy(f[m], g[m], lw=0.9, label="sim")
        if v in recs:
            rec = recs[v]
            wm = rec.t - rec.t[0] < 5
            a1.plot(rec.t[wm] - rec.t[0], rec.a[wm], lw=0.7, alpha=0.7, label="record")
            xm, fsm = an.weighted_signal(rec.a, rec.fs)
            i0 = int(st.settle * fsm) if rec.duration > 2 * st.settle else 0
            f2, g2 = an.welch_psd(xm[i0:], fsm, nperseg=min(len(xm) - i0, int(2 ** round(math.log2(10 * fsm)))))
            m2 = (f2 > 0) & (f2 <= 40)
            a2.semilogy(f2[m2], g2[m2], lw=0.9, alpha=0.8, label="record")
        a1.set_title(f"seat acceleration, {v} km/h (5 s)", fontsize=9), a1.set_ylabel("m/s²"), a1.grid(alpha=0.3)
        a2.set_title(f"Wk-weighted seat acceleration PSD, {v} km/h", fontsize=9), a2.set_ylabel("(m/s²)²/Hz")
        a2.grid(alpha=0.3, which="both")
        a1.legend(fontsize=8), a2.legend(fontsize=8)
    axes[-1][0].set_xlabel("time, s"), axes[-1][1].set_xlabel("frequency, Hz")
    fig.tight_layout()
    figs.append((save_figure(fig, out / "speed_sweep_records.png"),
                 "Seat acceleration time histories and Wk-weighted PSDs, simulated against the record"))

    rep = Report("Speed sweep on a rough road, with record comparison (third paper)", out)
    rep.p(f"Default vehicle, engine running, on a Custom road with Gd(n0) = {roughness * 1e6:g}e-6 m³ (the third "
          f"paper's class-F value) made by the Harmonic generator (one sine per 1/3-octave band, as in the paper), at "
          f"{', '.join(str(v) for v in speeds)} km/h; {seeds} seed(s) × {duration:g} s, output every "
          f"{st.interval * 1e3:g} ms. a_w of the simulation and of the record are computed the same way: resampled to "
          f"{an.WEIGHTING_RATE:g} Hz (polyphase), Wk as second-order sections (per-section pre-warped bilinear; "
          f"gain error vs analog ≤ {an.wk_digital_error_db():.3f} dB up to 80 Hz), RMS after the first "
          f"{st.settle:g} s. The FMU's own comfort.seat.aw is shown beside it. Difference = (a_w sim − a_w record) / "
          "a_w record, as in the paper's table.")
    rep.p(statement(summaries))
    if flight_sentence(summaries, "speeds"):
        rep.p(flight_sentence(summaries, "speeds"))
    if measured_note:
        rep.p(f"Record: {measured_note}.")
    rep.table(rows, cols)
    for p, cap in figs:
        rep.figure(p, cap)
    if failed:
        rep.h("Failed runs")
        rep.table(failed)
    rep.p("Table: speed_sweep.csv.")
    html = rep.write()
    return {"name": "speed-sweep", "report": html, "rows": rows, "failed": failed, "figures": [p for p, _ in figs]}


# =====================================================================================================================
# 4. General sweep with Monte Carlo over road seeds
# =====================================================================================================================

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
