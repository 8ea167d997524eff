"""Speed sweep on a rough road with measured comparison (third paper)."""

from __future__ import annotations

import math
import textwrap
from pathlib import Path

import numpy as np

from .. import analysis as an
from ..measured import Record, load_record
from ..model_statement import FLIGHT_COLUMNS, MODEL_FINAL, flight_sentence, flights, statement
from ..report import Report, plt, save_figure, write_csv
from ..runner import RunSpec
from .common import KMH, Settings, _failed, _fs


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
