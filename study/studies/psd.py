"""PSD at the measured places (first paper, Figs 7–12)."""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np

from .. import analysis as an
from .. import modes
from ..model_statement import FLIGHT_COLUMNS, MODEL_FINAL, flight_sentence, flights, statement
from ..report import Report, plt, save_figure, write_csv
from ..runner import RunSpec
from .common import KMH, L_DEFAULT, Settings, _failed, _fs, _series_after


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
