// Time plots and the seat PSD (uPlot), for the selected run and the runs overlaid on it.
import uPlot from "uplot";
import { welch, wk, awFromPsd } from "./psd.js";

const TIME_PLOTS = [
  { title: "Seat and body acceleration", unit: "m/s²", signals: [["seat.acceleration", "seat"], ["body.heaveAcceleration", "body"]], scale: 1 },
  { title: "Axle acceleration", unit: "m/s²", signals: [["axle.front.acceleration", "front"], ["axle.rear.acceleration", "rear"]], scale: 1 },
  { title: "Tyre load (dynamic)", unit: "kN", signals: [["tire.front.load", "front"], ["tire.rear.load", "rear"]], scale: 1e-3 },
  { title: "Suspension travel (compression +)", unit: "mm", signals: [["suspension.front.travel", "front"], ["suspension.rear.travel", "rear"]], scale: 1e3 },
];

export class Plots {
  constructor(el) {
    this.el = el;
    this.plots = [];
    this.key = "";
    this.cursorTime = 0;
    this.psdInfo = null;
  }

  width() { return Math.max(320, this.el.clientWidth - 6); }

  _cursorHook() {
    return {
      draw: [(u) => {
        const x = u.valToPos(this.cursorTime, "x", true);
        if (!Number.isFinite(x)) return;
        const ctx = u.ctx;
        ctx.save();
        ctx.strokeStyle = "#c92a2a"; ctx.lineWidth = 1;
        ctx.beginPath(); ctx.moveTo(x, u.bbox.top); ctx.lineTo(x, u.bbox.top + u.bbox.height); ctx.stroke();
        ctx.restore();
      }],
    };
  }

  // runs[0] is the selected run (its time base); the rest are overlays, drawn under it.
  _rebuild(runs) {
    runs = drawOrder(runs);
    for (const p of this.plots) p.u.destroy();
    this.el.innerHTML = "";
    this.plots = [];
    const w = this.width();
    for (const spec of TIME_PLOTS) {
      const series = [{ label: "t, s" }];
      for (const r of runs) spec.signals.forEach(([name, lab], i) => series.push({
        label: `#${r.id} ${lab}`, stroke: r.color, width: 1, dash: i ? [4, 3] : undefined, scale: "y",
        value: (u, v) => (v == null ? "–" : v.toPrecision(4)),
      }));
      const div = document.createElement("div");
      this.el.appendChild(div);
      const u = new uPlot({
        title: `${spec.title}, ${spec.unit}`, width: w, height: 128, series, legend: { show: true, live: false },
        scales: { x: { time: false } }, axes: [{ size: 30 }, { size: 50, space: 18 }], hooks: this._cursorHook(),
        cursor: { drag: { x: true, y: false } },
      }, [[]].concat(series.slice(1).map(() => [])), div);
      this.plots.push({ u, spec, kind: "time" });
    }
    const series = [{ label: "f, Hz" }];
    for (const r of runs) {
      series.push({ label: `#${r.id} seat`, stroke: r.color, width: 1, dash: [4, 3] });
      series.push({ label: `#${r.id} Wk-weighted`, stroke: r.color, width: 1.5 });
    }
    const div = document.createElement("div");
    this.el.appendChild(div);
    const u = new uPlot({
      title: "Seat acceleration PSD, (m/s²)²/Hz (dashed raw, solid Wk-weighted)", width: w, height: 190, series,
      legend: { show: true, live: false },
      scales: { x: { time: false, distr: 3 }, y: { distr: 3 } },
      axes: [{ size: 30 }, { size: 55, values: (u, vals) => vals.map((v) => (v == null ? "" : v.toExponential(0))) }],
    }, [[]].concat(series.slice(1).map(() => [])), div);
    this.plots.push({ u, kind: "psd" });
    this.psdNote = document.createElement("div");
    this.psdNote.id = "psdNote";
    this.psdNote.style.cssText = "font-size:12px;padding:0 6px 4px";
    div.appendChild(this.psdNote);
  }

  update(runs, withPsd = true) {
    runs = runs.filter((r) => r && r.n > 1);
    const key = runs.map((r) => r.id).join(",");
    if (key !== this.key) { this.key = key; this._rebuild(runs); }
    if (!runs.length) return;
    const t = runs[0].col("time");
    for (const p of this.plots) {
      if (p.kind !== "time") continue;
      const data = [t];
      for (const r of drawOrder(runs)) for (const [name] of p.spec.signals) data.push(resample(r, name, t, p.spec.scale));
      p.u.setData(data);
    }
    if (withPsd) this.updatePsd(runs);
  }

  updatePsd(runs) {
    const p = this.plots.find((q) => q.kind === "psd");
    if (!p || !runs.length) return;
    let fBase = null;
    const ys = [], notes = [];
    this.psdInfo = {};
    for (const r of drawOrder(runs)) {
      const t0 = r.startValues["comfort.startTime"] ?? 0;
      const i0 = Math.max(0, Math.ceil((t0 - r.data[0][0]) / r.h - 1e-9));
      const psd = welch(r.col("seat.acceleration").subarray(i0), r.h, 2 ** Math.round(Math.log2(10 / r.h)));
      if (!fBase) fBase = psd.f;
      const g = fBase.map((f) => nearest(psd, f));
      ys.push(g, g.map((x, i) => x * wk(fBase[i]) ** 2));
      const aw = awFromPsd(psd);
      this.psdInfo[r.id] = aw;
      notes.push(`#${r.id}: √∫Wk²G df = ${aw.toPrecision(4)} m/s² (FMU a_w ${r.last("comfort.seat.aw").toPrecision(4)}, to ${(0.5 / r.h).toFixed(0)} Hz)`);
    }
    if (!fBase || !fBase.length) return;
    p.u.setData([fBase, ...ys]);
    this.psdNote.textContent = notes.join(" · ");
  }

  // The playback cursor; with a window (s), the time plots show that span around it, else the whole run.
  setCursor(t, window = 0, tEnd = 0) {
    this.cursorTime = t;
    for (const p of this.plots) {
      if (p.kind !== "time") continue;
      if (window > 0) {
        const min = Math.max(0, Math.min(t - window / 2, tEnd - window));
        p.u.setScale("x", { min, max: min + window });
      } else if (this.windowed) {
        p.u.setScale("x", { min: 0, max: tEnd });
      } else p.u.redraw(false, false);
    }
    this.windowed = window > 0;
  }

  canvases() { return this.plots.map((p) => p.u); }
}

function drawOrder(runs) { return runs.length ? [...runs.slice(1), runs[0]] : []; }

function resample(r, name, t, scale) {
  if (!r.has(name)) return new Array(t.length).fill(null);
  const col = r.col(name), out = new Array(t.length), t0 = r.data[0][0];
  for (let i = 0; i < t.length; i++) {
    const k = Math.round((t[i] - t0) / r.h);
    out[i] = k >= 0 && k < r.n ? col[k] * scale : null;
  }
  return out;
}

function nearest(psd, f) {
  if (!psd.f.length) return null;
  const df = psd.f[0];
  const k = Math.round(f / df) - 1;
  return k >= 0 && k < psd.g.length ? psd.g[k] : null;
}
