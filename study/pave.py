"""The pavé study: VehicleRide on the measured Belgian block (the OpenCRG road shipped in the FMU), at the third
paper's cobblestone speeds (20, 30, 40 km/h) and the second paper's proving-ground speed (60 km/h), on a left and a
right wheel track. The 10 m block is repeated end to end (road.crg.borderMode = Repeat) for runs longer than it.

Reports ISO 2631-1 a_w, VDV, MTVV and crest factor at the seat (with the standard's criteria for when the basic
method may underestimate), seat-acceleration PSDs, tyre lift-offs and airborne time per axle, and a colour map of
the surface read here from the CRG file (study.crg_surface) with the two tracks on it."""

from __future__ import annotations

import html
import math
from pathlib import Path

import numpy as np

from . import analysis as an
from .crg_surface import read_crg
from .report import Report, plt, save_figure, write_csv
from .runner import RunSpec

KMH = 1 / 3.6
SPEEDS = (20, 30, 40, 60)  # km/h
TRACKS = (("left", 0.75), ("right", -0.75))  # road.crg.v, m: half of a car's 1.5 m track either side of the centre
OPENCRG, REPEAT = 5, 2  # road.generator and road.crg.borderMode codes
CREST_LIMIT = 9.0  # ISO 2631-1 6.2.1: above it the basic method may underestimate
VDV_RATIO_LIMIT, MTVV_RATIO_LIMIT = 1.75, 1.5  # ISO 2631-1 6.3.3
OUTPUTS = ("seat.acceleration", "comfort.seat.weightedAcceleration", "road.front.height", "road.rear.height",
           "vehicle.distance", "tire.front.inContact", "tire.rear.inContact", "tire.front.load", "tire.rear.load")
FINAL = ("tire.front.airborneTime", "tire.rear.airborneTime", "tire.liftOffCount")


def pave_specs(speeds=SPEEDS, tracks=TRACKS, duration=30.0, interval=0.005, settle=3.0) -> list[RunSpec]:
    return [RunSpec.make(f"pave-{kmh}kmh-{name}",
                         {"road.generator": OPENCRG, "road.crg.borderMode": REPEAT, "road.crg.v": v,
                          "vehicle.speed": kmh * KMH},
                         meta={"speed": kmh, "track": name, "v": v}, duration=duration, interval=interval,
                         settle=settle, outputs=OUTPUTS, final=FINAL)
            for kmh in speeds for name, v in tracks]


def _lift_offs(in_contact) -> int:
    """Contact → no contact transitions in the recorded series (lift-offs shorter than the interval are missed)."""
    c = np.asarray(in_contact) > 0.5
    return int(np.count_nonzero(c[:-1] & ~c[1:]))


def _row(spec, r) -> dict:
    tags, s = spec.tags, r["summary"]
    aw, vdv, mtvv, cf = (s["comfort.seat." + k] for k in ("aw", "vdv", "mtvv", "crestFactor"))
    T = spec.duration - spec.settle
    ser = r["series"]
    return {"speed km/h": tags["speed"], "track": tags["track"], "v m": tags["v"], "a_w m/s²": aw,
            "VDV m/s^1.75": vdv, "MTVV m/s²": mtvv, "crest factor": cf, "crest > 9": cf > CREST_LIMIT,
            "T s": T, "VDV/(a_w T^¼)": vdv / (aw * T ** 0.25), "MTVV/a_w": mtvv / aw,
            "lift-offs (FMU, both)": int(s["tire.liftOffCount"]),
            "lift-offs F": _lift_offs(ser["tire.front.inContact"]),
            "lift-offs R": _lift_offs(ser["tire.rear.inContact"]),
            "airborne F s": s["tire.front.airborneTime"], "airborne R s": s["tire.rear.airborneTime"],
            "airborne F %": 100 * s["tire.front.airborneTime"] / spec.duration,
            "airborne R %": 100 * s["tire.rear.airborneTime"] / spec.duration}


def _psd(spec, r, nperseg, overlap, window):
    t = r["series"]["time"]
    x = r["series"]["seat.acceleration"][t >= spec.settle - 1e-9]
    fs = 1.0 / float(t[1] - t[0])
    n = min(nperseg, 2 ** int(math.log2(len(x))))
    return an.welch_psd(x, fs, nperseg=n, overlap=overlap, window=window)


def _surface_figure(surf, tracks, path):
    fig, ax = plt.subplots(figsize=(10, 4))
    m = ax.pcolormesh(surf.u, surf.v, 1e3 * surf.z.T, shading="auto", cmap="viridis")
    for name, v in tracks:
        ax.axhline(v, color="red", lw=1.2)
        ax.text(surf.u[0] + 0.1, v + 0.05, f"{name} track, v = {v:+.2f} m", color="red", fontsize=9)
    fig.colorbar(m, ax=ax, label="z, mm")
    ax.set(xlabel="u, m (along the road)", ylabel="v, m (left +)",
           title="Belgian block (OpenCRG, 1 cm grid): z(u, v) after the reference-point offset")
    return save_figure(fig, path)


def _profile_figure(surf, tracks, path):
    fig, ax = plt.subplots(figsize=(10, 3.2))
    for name, v in tracks:
        ax.plot(surf.u, 1e3 * surf.height(surf.u, v, None), lw=0.7, label=f"{name}, v = {v:+.2f} m")
    ax.set(xlabel="u, m", ylabel="z, mm", title="The two wheel tracks (bilinear in v between long sections)")
    ax.legend(fontsize=8)
    ax.grid(alpha=0.3)
    return save_figure(fig, path)


def _psd_figure(psds, tracks, speeds, path):
    fig, axes = plt.subplots(1, len(tracks), figsize=(11, 4), sharey=True, squeeze=False)
    for ax, (name, v) in zip(axes[0], tracks):
        for kmh in speeds:
            if (kmh, name) in psds:
                f, g = psds[(kmh, name)]
                k = (f >= 0.3) & (f <= 80)
                ax.loglog(f[k], g[k], lw=0.8, label=f"{kmh} km/h")
        ax.set(xlabel="f, Hz", title=f"{name} track (v = {v:+.2f} m)")
        ax.grid(alpha=0.3, which="both")
        ax.legend(fontsize=8)
    axes[0][0].set_ylabel("seat acceleration PSD, (m/s²)²/Hz")
    return save_figure(fig, path)


def _comfort_figure(rows, tracks, path):
    fig, axes = plt.subplots(1, 3, figsize=(12, 3.6))
    for name, _ in tracks:
        rs = [r for r in rows if r["track"] == name]
        sp = [r["speed km/h"] for r in rs]
        axes[0].plot(sp, [r["a_w m/s²"] for r in rs], "o-", label=name)
        axes[1].plot(sp, [r["crest factor"] for r in rs], "o-", label=name)
        axes[2].plot(sp, [r["VDV/(a_w T^¼)"] for r in rs], "o-", label=name)
    axes[1].axhline(CREST_LIMIT, color="k", ls="--", lw=0.8)
    axes[2].axhline(VDV_RATIO_LIMIT, color="k", ls="--", lw=0.8)
    for ax, t in zip(axes, ("seat a_w, m/s²", "crest factor (limit 9)", "VDV / (a_w T^¼) (limit 1.75)")):
        ax.set(xlabel="speed, km/h", title=t)
        ax.grid(alpha=0.3)
        ax.legend(fontsize=8)
    return save_figure(fig, path)


def _verdicts(rows) -> list[str]:
    out = []
    high = [r for r in rows if r["crest > 9"]]
    if high:
        out.append("Crest factor above 9 (ISO 2631-1's limit for the basic method, which may then underestimate: the "
                   "standard asks for the running RMS / MTVV or the VDV as well) at "
                   + ", ".join(f"{r['speed km/h']} km/h {r['track']} ({r['crest factor']:.1f})" for r in high) + ".")
    else:
        worst = max(rows, key=lambda r: r["crest factor"])
        out.append(f"The crest factor stays at or below 9 everywhere (highest {worst['crest factor']:.2f}, "
                   f"{worst['speed km/h']} km/h {worst['track']}): by that criterion the basic method (a_w) holds.")
    vr = [r for r in rows if r["VDV/(a_w T^¼)"] > VDV_RATIO_LIMIT]
    mr = [r for r in rows if r["MTVV/a_w"] > MTVV_RATIO_LIMIT]
    lo, hi = (f(rows, key=lambda r: r["VDV/(a_w T^¼)"]) for f in (min, max))
    out.append(f"VDV / (a_w T^¼) from {lo['VDV/(a_w T^¼)']:.2f} to {hi['VDV/(a_w T^¼)']:.2f} (a Gaussian record "
               "gives 3^¼ = 1.32; more means heavier tails, i.e. shocks that a_w averages away). "
               + (f"Above 1.75 (ISO 2631-1 6.3.3: a_w underestimates, report the VDV) at {len(vr)} of {len(rows)} "
                  "runs." if vr else "Never above 1.75, the standard's threshold for the additional methods.")
               + (f" MTVV / a_w above 1.5 at {len(mr)} of {len(rows)} runs." if mr else
                  " MTVV / a_w never above 1.5."))
    air = [r for r in rows if r["airborne F s"] + r["airborne R s"] > 0]
    if air:
        worst = max(air, key=lambda r: r["airborne F s"] + r["airborne R s"])
        out.append(f"Tyres left the road in {len(air)} of {len(rows)} runs; most at {worst['speed km/h']} km/h "
                   f"{worst['track']}: front {worst['airborne F s']:.3f} s, rear {worst['airborne R s']:.3f} s "
                   f"airborne, {worst['lift-offs (FMU, both)']} lift-offs.")
    else:
        out.append("No tyre left the road in any run.")
    return out


def pave_study(ex, out: Path, st, speeds=SPEEDS, tracks=TRACKS, crg_file=None) -> dict:
    """st: the shared study Settings (duration default 30 s on the block, repeated)."""
    out = Path(out)
    out.mkdir(parents=True, exist_ok=True)
    surf = read_crg() if crg_file is None else read_crg(crg_file)
    duration = st.duration or 30.0
    specs = pave_specs(speeds, tracks, duration=duration, interval=st.interval, settle=st.settle)
    res = ex.map(specs, desc="pave runs")
    failed = [{"run": r["key"], "error": r["error"]} for r in res if not r["ok"]]
    ok = [(s, r) for s, r in zip(specs, res) if r["ok"]]
    if not ok:
        raise RuntimeError(f"every pave run failed: {failed[:3]}")
    rows = [_row(s, r) for s, r in ok]
    psds = {(s.tags["speed"], s.tags["track"]): _psd(s, r, st.nperseg, st.overlap, st.window) for s, r in ok}
    write_csv(out / "pave_runs.csv", rows)
    figs = [_surface_figure(surf, tracks, out / "pave_surface.png"),
            _comfort_figure(rows, tracks, out / "pave_comfort.png"),
            _psd_figure(psds, tracks, speeds, out / "pave_psd.png"),
            _profile_figure(surf, tracks, out / "pave_tracks.png")]
    verdicts = _verdicts(rows)

    rep = Report("VehicleRide on the Belgian block (pavé)", out)
    blocks = duration * max(speeds) * KMH / surf.length
    rep.p(f"Road: road.generator = OpenCRG with the shipped Belgian block (a measured pavé, u {surf.u[0]:g} … "
          f"{surf.u[-1]:g} m, v {surf.v[0]:+g} … {surf.v[-1]:+g} m at 1 cm), road.crg.borderMode = Repeat: the "
          f"{surf.length:g} m block is driven end to end again and again ({blocks:.0f} times at {max(speeds)} km/h "
          f"in {duration:g} s), so the excitation is periodic with the block's length and the PSDs show lines at "
          "multiples of speed / 10 m. Front wheel at u = road.crg.uStart (the block's first u) + distance, the rear "
          "one a wheelbase behind (also on the repeated block).")
    rep.p("Tracks: " + "; ".join(f"{n} v = {v:+.2f} m" for n, v in tracks) + " (half of a car's 1.5 m track either "
          "side of the block's centre line). The half-vehicle model has one wheel track: each track is its own run, "
          "front and rear wheels on it.")
    rep.p(f"Speeds {', '.join(str(s) for s in speeds)} km/h; {duration:g} s per run, the first {st.settle:g} s "
          f"(start from rest) left out of every figure (comfort.startTime); output every {st.interval * 1e3:g} ms, "
          "the FMU's internal step 1 ms.")
    rep.h("Findings")
    rep.ul(verdicts)
    rep.figure(figs[0], "The surface read from the CRG file in Python (study.crg_surface: NaN filled as the "
                        "standard's grid_nan_mode 2, the default reference-point offset z(first u, v = 0) = 0) with "
                        "the two tracks")
    rep.figure(figs[3], "Heights along the two tracks, one block length")
    rep.h("ISO 2631-1 at the seat")
    rep.p("a_w, MTVV, VDV and crest factor are the FMU's own (comfort.seat.*, over the internal 1 ms grid from "
          "comfort.startTime, T = run duration − settle). ISO 2631-1 6.2.1: the basic method (a_w) holds for crest "
          "factors up to 9; above, or when MTVV / a_w > 1.5 or VDV / (a_w T^¼) > 1.75 (6.3.3), it may "
          "underestimate and the additional methods (MTVV, VDV) are to be reported too.")
    rep.table(rows, ["speed km/h", "track", "a_w m/s²", "VDV m/s^1.75", "MTVV m/s²", "crest factor", "crest > 9",
                     "VDV/(a_w T^¼)", "MTVV/a_w"])
    rep.figure(figs[1], "Seat a_w, crest factor and VDV ratio against speed, both tracks; dashed: ISO 2631-1 limits")
    rep.h("Seat acceleration PSD")
    rep.figure(figs[2], "Welch PSD of seat.acceleration (unweighted), per track and speed")
    rep.h("Tyre contact")
    rep.p("Lift-offs: the FMU's count (tire.liftOffCount, both axles, every internal step) and per axle the contact "
          "→ no-contact transitions of tire.*.inContact in the recorded series (those shorter than the output "
          "interval are missed). Airborne time: tire.*.airborneTime over the whole run, and as % of it.")
    rep.table(rows, ["speed km/h", "track", "lift-offs (FMU, both)", "lift-offs F", "lift-offs R", "airborne F s",
                     "airborne R s", "airborne F %", "airborne R %"])
    if failed:
        rep.h("Failed runs")
        rep.table(failed)
    rep.link("pave_runs.csv", "every figure per run (CSV)")
    path = rep.write()
    return {"name": "pave", "report": path, "rows": rows, "failed": failed, "figures": figs, "verdicts": verdicts,
            "results": res, "specs": specs}


def index_items(d):
    """The study-all index's headline for this study."""
    items = [html.escape(v) for v in d["verdicts"]]
    for name in dict.fromkeys(r["track"] for r in d["rows"]):
        rs = [r for r in d["rows"] if r["track"] == name]
        items.append(f"{html.escape(name)} track: seat a_w " + ", ".join(
            f"<b>{r['a_w m/s²']:.2f}</b> m/s² at {r['speed km/h']} km/h" for r in rs))
    return items, "The Belgian block is 10 m long, repeated end to end (border mode Repeat)."
