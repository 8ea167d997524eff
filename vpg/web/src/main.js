// The virtual proving ground page: form → Drive (WebSocket) → runs streamed in → scene, plots, verdict, table.
import { Form, fmt } from "./form.js";
import { Run, MAX_ROWS } from "./runs.js";
import { Library } from "./library.js";
import { Scene } from "./scene.js";
import { Plots } from "./plots.js";

const $ = (id) => document.getElementById(id);
const state = {
  model: null, form: null, runs: [], selected: null, current: null, socket: null, socketRuns: new Map(),
  socketRun: 0, nextId: 1, t: 0, playing: true, rate: 1, frames: 0, scrubbing: false, lastPlot: 0, lastTable: 0,
};
window.__vpg = { state, fps: null };

function setStatus(text) { $("status").textContent = text; }

function ordinal(k) {
  const tens = k % 100, last = k % 10;
  return `${k}${tens >= 11 && tens <= 13 ? "th" : last === 1 ? "st" : last === 2 ? "nd" : last === 3 ? "rd" : "th"}`;
}

function reactionName(value) {
  const out = state.model.outputs.find((o) => o.name === "comfort.reaction");
  const item = out && out.items ? out.items.find((i) => i.value === Math.round(value)) : null;
  return item ? item.name.replace(/([a-z])([A-Z])/g, "$1 $2").replace(/^(.)(.*)$/, (m, a, b) => a + b.toLowerCase()) : "–";
}

// ---- the socket: one per tab, its drives numbered as the server numbers them ------------------------------------
function connect() {
  return new Promise((resolve, reject) => {
    const ws = new WebSocket(`${location.protocol === "https:" ? "wss" : "ws"}://${location.host}/api/drive`);
    ws.binaryType = "arraybuffer";
    ws.onopen = () => resolve(ws);
    ws.onerror = () => reject(new Error("cannot open the drive socket"));
    ws.onclose = () => { if (state.current) { state.current.status = "disconnected"; state.current = null; } setBusy(false); setStatus("disconnected from the server: reload the page"); };
    ws.onmessage = (ev) => {
      if (typeof ev.data === "string") onMessage(JSON.parse(ev.data));
      else {
        const all = new Float64Array(ev.data);
        const run = state.socketRuns.get(all[0]);
        if (run && run.columns) run.append(all.subarray(1));
      }
    };
  });
}

function onMessage(msg) {
  const run = state.socketRuns.get(msg.run);
  if (!run) return;
  if (msg.type === "start") {
    run.init(msg.columns, msg.meta, msg.startValues);
    if (state.selected === run) scene.setRun(run);
  } else if (msg.type === "end") {
    run.summary = msg;
    run.status = msg.status;
    run.tEnd = performance.now();
    state.socketRuns.delete(msg.run);
    if (state.current === run) { state.current = null; setBusy(false); }
    const errors = msg.fieldErrors || {};
    for (const [name, text] of Object.entries(errors)) if (!state.form.showError(name, text)) $("generalError").textContent = text;
    const bad = (msg.messages || []).filter((m) => ["Error", "Fatal", "Discard"].includes(m.status));
    if (bad.length && !Object.keys(errors).length) $("generalError").textContent = bad.map((m) => m.message).join(" ");
    logMessages(run, msg.messages || []);
    if (run.n === 0) { // refused before the first step: nothing to keep
      state.runs = state.runs.filter((r) => r !== run);
      if (state.selected === run) select(state.runs[state.runs.length - 1] || null);
      setStatus(`run #${run.id} refused: ${bad.length ? bad[0].message : msg.status}`);
    } else {
      const kept = run.stride > 1 ? `; the page keeps every ${ordinal(run.stride)} of its ${run.received} rows for the plots (at most ${MAX_ROWS}), the CSV export has them all` : "";
      setStatus(`run #${run.id} ${msg.status}: ${fmt(run.tLast)} s simulated in ${msg.wall.toFixed(2)} s${kept}`);
    }
    renderTable();
    if (state.selected === run) { showVerdict(run); plots.update(plotRuns()); }
  }
}

function logMessages(run, messages) {
  const ol = $("log");
  for (const m of messages) {
    if (m.status === "OK") continue; // the FMU's state-change events: not news to the driver
    const li = document.createElement("li");
    li.textContent = `#${run.id} ${m.status} [${m.category}] ${m.message}`;
    ol.appendChild(li);
  }
  $("logcount").textContent = ol.children.length;
}

function setBusy(busy) {
  $("drive").disabled = busy;
  $("stop").disabled = !busy;
}

function drive() {
  state.form.clearErrors();
  const startValues = state.form.startValues();
  const stopTime = Number($("stopTime").value), outputInterval = Number($("outputInterval").value);
  const run = new Run(state.nextId++, "", stopTime, outputInterval);
  run.requested = startValues;
  state.runs.push(run);
  state.socketRun += 1;
  state.socketRuns.set(state.socketRun, run);
  if (state.current) state.current.status = "stopped";
  state.current = run;
  state.socket.send(JSON.stringify({ type: "drive", startValues, stopTime, outputInterval }));
  setBusy(true);
  setStatus(`run #${run.id}: driving…`);
  select(run);
  state.t = 0;
  state.playing = true;
  $("play").textContent = "Pause";
  renderTable();
}

function select(run) {
  state.selected = run;
  if (run) {
    run.overlay = false;
    if (run.columns) scene.setRun(run);
    state.t = Math.min(state.t, run.tLast);
    showVerdict(run);
  }
  plots.update(plotRuns());
  renderTable();
}

function plotRuns() {
  const sel = state.selected;
  return sel ? [sel, ...state.runs.filter((r) => r !== sel && r.overlay)] : [];
}

// ---- verdict and table ------------------------------------------------------------------------------------------
function showVerdict(run) {
  const v = $("verdict");
  const final = run && run.status === "completed";
  v.dataset.final = String(final);
  v.dataset.run = run ? String(run.id) : "";
  const set = (id, name, digits = 4) => {
    const x = run ? run.last(name) : NaN;
    $(id).textContent = Number.isFinite(x) ? x.toPrecision(digits) : "–";
    $(id).dataset.value = Number.isFinite(x) ? String(x) : "";
  };
  set("v-aw", "comfort.seat.aw"); set("v-vdv", "comfort.seat.vdv"); set("v-mtvv", "comfort.seat.mtvv");
  set("v-cf", "comfort.seat.crestFactor", 3); set("v-av", "comfort.overall");
  const reaction = run ? run.last("comfort.reaction") : NaN;
  $("v-reaction").textContent = Number.isFinite(reaction) ? reactionName(reaction) : "–";
  $("v-reaction").dataset.value = Number.isFinite(reaction) ? String(reaction) : "";
  if (final && run.tVerdict == null) run.tVerdict = performance.now();
}

function liftOffs(run) {
  if (run.has("tire.liftOffCount")) return String(run.last("tire.liftOffCount"));
  if (run.has("tire.liftOff")) return run.last("tire.liftOff") ? "yes" : "no";
  return "–";
}

function renderTable() {
  const tb = document.querySelector("#runTable tbody");
  tb.innerHTML = "";
  for (const r of state.runs) {
    const tr = document.createElement("tr");
    tr.dataset.run = String(r.id);
    if (r === state.selected) tr.className = "selected";
    const vals = r.columns ? ["comfort.seat.aw", "comfort.seat.vdv", "comfort.seat.mtvv", "comfort.seat.crestFactor"].map((n) => r.last(n).toPrecision(4)) : ["", "", "", ""];
    const diff = Object.entries(r.startValues && r.columns ? r.startValues : r.requested || {}).filter(([k, v]) => state.form.differsFromFmu(k, v)).map(([k, v]) => state.form.describe(k, v)).join("; ") || "none";
    tr.innerHTML = `<td><input type="checkbox" ${r.overlay ? "checked" : ""} ${r === state.selected ? "disabled" : ""} title="overlay on the selected run"></td>
      <td><span class="swatch" style="background:${r.color}"></span>#${r.id}${r.label ? ` <span class="label"></span>` : ""}</td>${vals.map((x) => `<td>${x}</td>`).join("")}
      <td>${r.columns ? reactionName(r.last("comfort.reaction")) : ""}</td><td>${r.columns ? liftOffs(r) : ""}</td>
      <td>${r.status}${r.status === "running" ? ` ${fmt(Math.round(r.tLast))} s` : ""}</td><td class="diff">${diff}</td>`;
    if (r.label) tr.querySelector(".label").textContent = r.label;
    tr.querySelector("input").addEventListener("click", (ev) => { ev.stopPropagation(); r.overlay = ev.target.checked; plots.update(plotRuns()); });
    tr.addEventListener("click", () => select(r));
    tb.appendChild(tr);
  }
}

// ---- exports ----------------------------------------------------------------------------------------------------
function download(blob, name) {
  const a = document.createElement("a");
  a.href = URL.createObjectURL(blob);
  a.download = name;
  document.body.appendChild(a);
  a.click();
  setTimeout(() => { URL.revokeObjectURL(a.href); a.remove(); }, 1000);
}

// Every row, from the server (it drives the run again: the same rows bit for bit); the page keeps fewer.
function exportCsv() {
  const r = state.selected;
  if (!r || !r.n) return;
  const q = new URLSearchParams({ startValues: JSON.stringify(r.startValues), stopTime: String(r.stopTime), outputInterval: String(r.outputInterval) });
  const a = document.createElement("a");
  a.href = `/api/export?${q}`;
  a.download = `vehicleride-run-${r.id}.csv`;
  document.body.appendChild(a);
  a.click();
  a.remove();
}

function exportPng() {
  const runs = plotRuns();
  if (!runs.length) return;
  const us = plots.canvases();
  const w = Math.max(1100, ...us.map((u) => u.ctx.canvas.width));
  const rowH = 18, pad = 10;
  const tableH = (runs.length + 2) * rowH + pad;
  const heights = us.map((u) => u.root.offsetHeight * (u.ctx.canvas.width / u.root.offsetWidth || 1));
  const c = document.createElement("canvas");
  c.width = w + 2 * pad;
  c.height = heights.reduce((a, b) => a + b, 0) + tableH + 2 * pad;
  const ctx = c.getContext("2d");
  ctx.fillStyle = "#fff"; ctx.fillRect(0, 0, c.width, c.height);
  ctx.fillStyle = "#1d2530"; ctx.font = "bold 14px sans-serif";
  ctx.fillText("VehicleRide: comparison of runs (ISO 2631-1 figures as the FMU computes them)", pad, pad + 12);
  ctx.font = "12px sans-serif";
  let y = pad + 12 + rowH;
  const COLS = [0, 50, 130, 210, 290, 340, 520];
  ["run", "a_w m/s²", "VDV m/s^1.75", "MTVV m/s²", "CF", "ISO 2631-1 reaction", "differs from the FMU's defaults"]
    .forEach((h, k) => ctx.fillText(h, pad + 16 + COLS[k], y));
  for (const r of runs) {
    y += rowH;
    ctx.fillStyle = r.color;
    ctx.fillRect(pad, y - 10, 10, 10);
    ctx.fillStyle = "#1d2530";
    const diff = Object.entries(r.startValues).filter(([k, v]) => state.form.differsFromFmu(k, v)).map(([k, v]) => state.form.describe(k, v)).join("; ") || "none";
    const cells = [`#${r.id}`, r.last("comfort.seat.aw").toPrecision(4), r.last("comfort.seat.vdv").toPrecision(4),
      r.last("comfort.seat.mtvv").toPrecision(4), r.last("comfort.seat.crestFactor").toPrecision(3),
      reactionName(r.last("comfort.reaction")), diff];
    cells.forEach((cell, k) => ctx.fillText(cell, pad + 16 + COLS[k], y));
  }
  y += pad;
  us.forEach((u, i) => {
    // each uPlot: its canvas plus its title and legend rendered from the DOM would need html2canvas; draw the
    // canvas and write the title above it
    ctx.fillStyle = "#1d2530"; ctx.font = "bold 12px sans-serif";
    ctx.fillText(u.root.querySelector(".u-title")?.textContent || "", pad, y + 12);
    ctx.drawImage(u.ctx.canvas, pad, y + 16, u.ctx.canvas.width, u.ctx.canvas.height);
    y += heights[i];
  });
  c.toBlob((b) => download(b, "vehicleride-comparison.png"), "image/png");
}

// ---- the frame loop: playback, scene, plots ---------------------------------------------------------------------
let scene, plots, library, lastNow = performance.now();
function frame(now) {
  const dt = Math.min(0.1, (now - lastNow) / 1000);
  lastNow = now;
  const r = state.selected;
  if (r && r.n) {
    if (scene.run !== r) scene.setRun(r);
    if (state.playing && !state.scrubbing) state.t += dt * state.rate;
    if (state.t > r.tLast) {
      state.t = r.tLast;
      if (r.status !== "running" && r.status !== "waiting" && state.playing) { state.playing = false; $("play").textContent = "Play"; }
    }
    scene.exaggeration = Number($("exaggeration").value) || 1;
    scene.cameraMode = $("camera").value;
    scene.update(state.t);
    if (r.tFirstFrame == null) r.tFirstFrame = performance.now();
    $("clock").textContent = `${state.t.toFixed(2)} s · ${fmt(Math.round(r.at("vehicle.distance", state.t)))} m`;
    if (!state.scrubbing) $("scrub").value = String(r.stopTime ? state.t / r.stopTime : 0);
    const air = [];
    if (scene.airborne?.front) air.push("front");
    if (scene.airborne?.rear) air.push("rear");
    $("contact").textContent = air.length ? `${air.join(" + ")} wheel off the road` : "";
    $("contact").dataset.airborne = air.join(",");
    // While rows stream in, redraw the plots once a second (the PSD at the end): the frame loop stays smooth.
    if (now - state.lastPlot > (r.status === "running" ? 1000 : 250)) {
      state.lastPlot = now;
      if (r.status === "running") { plots.update(plotRuns(), false); showVerdict(r); }
      plots.setCursor(state.t, Number($("window").value), r.tLast);
    }
    if (r.status === "running" && now - state.lastTable > 1000) { state.lastTable = now; renderTable(); }
  }
  scene.render();
  state.frames++;
  requestAnimationFrame(frame);
}

// Frames per second of the scene over `ms` (for the benchmark and the curious).
window.__vpg.measureFps = (ms = 3000) => new Promise((resolve) => {
  const f0 = state.frames, t0 = performance.now();
  setTimeout(() => resolve(((state.frames - f0) * 1000) / (performance.now() - t0)), ms);
});

async function main() {
  const res = await fetch("/api/model");
  state.model = await res.json();
  state.form = new Form($("groups"), state.model);
  $("stopTime").value = fmt(state.model.defaultExperiment.stopTime);
  scene = new Scene($("scene"));
  plots = new Plots($("plots"));
  window.__vpg.scene = scene;
  window.__vpg.plots = plots;
  state.socket = await connect();
  $("form").noValidate = true; // the FMU judges the values, and says why it refuses one
  $("form").addEventListener("submit", (ev) => { ev.preventDefault(); drive(); });
  $("stop").addEventListener("click", () => state.socket.send(JSON.stringify({ type: "stop" })));
  $("reset").addEventListener("click", () => state.form.reset());
  $("play").addEventListener("click", () => {
    state.playing = !state.playing;
    if (state.playing && state.selected && state.t >= state.selected.tLast && state.selected.status !== "running") state.t = 0;
    $("play").textContent = state.playing ? "Pause" : "Play";
  });
  $("rate").addEventListener("change", () => { state.rate = Number($("rate").value); });
  const scrub = $("scrub");
  scrub.addEventListener("pointerdown", () => { state.scrubbing = true; });
  scrub.addEventListener("pointerup", () => { state.scrubbing = false; });
  scrub.addEventListener("input", () => {
    const r = state.selected;
    if (r) state.t = Math.min(r.tLast, Number(scrub.value) * r.stopTime);
  });
  $("exportCsv").addEventListener("click", exportCsv);
  library = new Library({ state, select, renderTable, setStatus, refreshPlots: () => plots.update(plotRuns()) });
  window.__vpg.library = library;
  await library.refresh();
  $("exportPng").addEventListener("click", exportPng);
  window.addEventListener("resize", () => { plots.key = ""; plots.update(plotRuns()); });
  setStatus(`${state.model.modelName}: set the parameters and press Drive`);
  requestAnimationFrame(frame);
}

main().catch((e) => { setStatus(`error: ${e.message}`); throw e; });
