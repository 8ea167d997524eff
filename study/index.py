"""The index page of `python -m study all`: per study its headline figures, verdicts and a thumbnail, so a reader can
see what was found and decide what to open, without opening every report."""

from __future__ import annotations

import base64
import html
from pathlib import Path

from .pave import index_items as _pave
from .report import Report

VERDICT_CLASS = {"reproduced": "ok", "agrees": "ok"}


def _badge(text):
    cls = VERDICT_CLASS.get(text, "no" if text.startswith(("not", "differs")) else "")
    return f'<span class="{cls}"><b>{html.escape(text)}</b></span>'


def _thumb(png: Path, href: str) -> str:
    data = base64.b64encode(Path(png).read_bytes()).decode("ascii")
    return (f'<a href="{html.escape(href)}"><img alt="{html.escape(Path(png).stem)}" '
            f'style="width:340px;float:right;margin:0 0 1em 1.5em;border:1px solid #ccc" '
            f'src="data:image/png;base64,{data}"></a>')


def _psd(d):
    rows = [r for r in d["rows"] if r.get("agreement")]
    agree = [r for r in rows if r["agreement"] == "agrees"]
    items = [f"Main PSD peak agrees with the first paper's within 15 % at <b>{len(agree)} of {len(rows)}</b> "
             "places: " + (", ".join(html.escape(r["place"]) for r in agree) or "none") + "."]
    items += [f"{html.escape(r['place'])}: model {r['model main peak Hz']:.2f} Hz vs paper {r['paper peak Hz']:g} Hz "
              f"{_badge(r['agreement'])}" for r in rows]
    return items, "Differences are explained in the report (a rigid 5-DOF body has no panel or frame modes)."


def _parametric(d):
    tr = [t for t in d["trends"] if "verdict" in t]
    rep = [t for t in tr if t["verdict"] == "reproduced"]
    base = next((r for r in d["table"] if r["level"] == "×1"), None)
    items = []
    if base:
        spread = f"± {base['aw_sd']:.3f} SD over {base['seeds ok']} seeds" if base["seeds ok"] > 1 else "1 seed"
        items.append(f"Default vehicle, class C, 60 km/h: seat a_w <b>{base['aw']:.3f} m/s²</b> "
                     f"({spread}), suspension travel {base['travel_f']:.1f} / "
                     f"{base['travel_r']:.1f} mm RMS, tyre load {base['load_f']:.0f} / {base['load_r']:.0f} N RMS.")
    items.append(f"The second paper's trends: <b>{len(rep)} of {len(tr)}</b> reproduced.")
    items += [f"{html.escape(t['claim'])}: {_badge(t['verdict'])}" for t in tr]
    lifted = [r for r in d["table"] if "†" in r.get("level shown", "")]
    air = [r for r in d["table"] if r.get("airborne F, s") is not None]
    if air:
        worst = max(air, key=lambda r: r["airborne F, s"] + r["airborne R, s"])
        items.append(f"Tyres left the road at {len(lifted)} of {len(d['table'])} levels; longest airborne time per "
                     f"run {worst['airborne F, s'] + worst['airborne R, s']:.3f} s ({html.escape(worst['factor'])} "
                     f"{html.escape(worst['level'])}).")
    elif lifted:
        items.append(f'<span class="no">{len(lifted)} of {len(d["table"])} levels include runs where the linear '
                     "tyre pulled the road (lift-off without a contact model): those figures are outside the "
                     "model's validity.</span>")
    return items, None


def _speed(d):
    items = []
    for r in d["rows"]:
        if "a_w sim (FMU), m/s²" not in r:
            items.append(f"{r['speed km/h']} km/h: no run succeeded")
            continue
        t = f"{r['speed km/h']} km/h: a_w {r['a_w sim (FMU), m/s²']:.2f} m/s²"
        if r.get("difference %") is not None:
            t += f", {r['difference %']:+.1f} % against the record"
            if r.get("paper difference %") is not None:
                t += f" (the third paper: {r['paper difference %']:+.2f} %)"
        items.append(t)
    return items, "The record of `study all` is the project's synthetic example, not a measurement."


def _sweep(d):
    pts = [p for p in d["points"] if "aw mean" in p]
    if not pts:
        return ["every run failed"], None
    lo, hi = min(pts, key=lambda p: p["aw mean"]), max(pts, key=lambda p: p["aw mean"])
    keys = [k for k in lo if k not in ("point", "runs", "failed") and not k.startswith("aw")]
    fmt = lambda p: ", ".join(f"{k} = {p[k]:g}" for k in keys)
    return [f"Lowest seat a_w <b>{lo['aw mean']:.3f} m/s²</b> at {html.escape(fmt(lo))}; highest "
            f"{hi['aw mean']:.3f} m/s² at {html.escape(fmt(hi))} ({len(pts)} grid points)."], None


def _optimize(d):
    h = d.get("headline")
    if not h:
        return ["no recommendation (see the report)"], None
    items = ["Recommended: " + html.escape("; ".join(f"{k} = {v:.4g}" for k, v in h["design"].items()))]
    for g in h["gains"]:
        items.append(html.escape(g["operating point"]) + ": " + ", ".join(
            f"{k[:-7]} {g[k]:+.1f} ± {g[k.replace(' %', ' ± %')]:.1f} %" for k in g if k.endswith(" gain %")))
    return items, "Gains are over the default vehicle on fresh road seeds (positive = better)."


HEADLINES = {"psd": ("PSD at the measured places", _psd), "parametric": ("Parametric study", _parametric),
             "speed-sweep": ("Speed sweep with record comparison", _speed), "sweep": ("Parameter sweep", _sweep),
             "optimize": ("Optimisation", _optimize), "pave": ("Pavé: the Belgian block", _pave)}


def write_index(out: Path, done: list, intro: str) -> Path:
    out = Path(out)
    rep = Report("VehicleRide studies: summary", out)
    rep.p(intro)
    for d in done:
        title, fn = HEADLINES.get(d["name"], (d["name"], lambda d: ([], None)))
        href = Path(d["report"]).relative_to(out).as_posix()
        rep.parts.append(f'<h2 style="clear:both"><a href="{html.escape(href)}">{html.escape(title)}</a></h2>')
        if d.get("figures"):
            fig = Path(d["figures"][0])
            rep.parts.append(_thumb(fig, fig.relative_to(out).as_posix()))
        try:
            items, note = fn(d)
        except (KeyError, TypeError, ValueError) as e:  # a summary must never stop the index
            items, note = [f"(no summary: {html.escape(str(e))})"], None
        rep.ul(items, raw=True)
        if d.get("failed"):
            rep.p(f"{len(d['failed'])} failed runs: see the report.")
        if note:
            rep.p(note)
        rep.link(href, f"open the {title.lower()} report")
    rep.parts.append('<div style="clear:both"></div>')
    return rep.write("index.html")
