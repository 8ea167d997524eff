// The run library on the server (SQLite): save the selected completed run with a name and a note, list the saved
// runs (they outlive the tab and the server), load one beside new runs to compare, rename, delete.
import { Run } from "./runs.js";

const $ = (id) => document.getElementById(id);

export class Library {
  // app: { state, select, renderTable, refreshPlots, setStatus } from main.js
  constructor(app) {
    this.app = app;
    this.saved = [];
    this.available = false;
    $("saveRun").addEventListener("click", () => this.save());
  }

  setError(text) { $("libraryError").textContent = text || ""; }

  async refresh() {
    const body = await (await fetch("/api/runs")).json();
    this.saved = body.runs;
    this.available = body.available;
    this.setError(body.error);
    $("saveRun").disabled = !body.available;
    this.render();
  }

  async save() {
    const r = this.app.state.selected;
    this.setError("");
    if (!r || r.status !== "completed") { this.setError("Only a completed run can be saved: select one."); return; }
    const request = { name: $("saveName").value, note: $("saveNote").value, decimation: Number($("saveDecimation").value),
      startValues: r.startValues, stopTime: r.stopTime, outputInterval: r.outputInterval };
    $("saveRun").disabled = true;
    this.app.setStatus(`saving run #${r.id}: the server drives it again…`);
    try {
      const res = await fetch("/api/runs", { method: "POST", headers: { "Content-Type": "application/json" }, body: JSON.stringify(request) });
      const out = await res.json();
      if (!res.ok) { this.setError(out.error); this.app.setStatus(`run #${r.id} not saved`); return; }
      r.label = out.name;
      this.app.setStatus(`run #${r.id} saved as "${out.name}": ${out.storedRows} of its ${out.rows} rows, ${(out.bytes / 1024).toFixed(0)} kB`);
    } finally {
      await this.refresh();
      this.app.renderTable();
    }
  }

  render() {
    const tb = document.querySelector("#savedTable tbody");
    tb.innerHTML = "";
    for (const s of this.saved) {
      const tr = document.createElement("tr");
      tr.dataset.saved = String(s.id);
      tr.innerHTML = `<td><div class="name"></div><div class="note"></div>
        <div class="facts">${s.request.stopTime} s · <span title="rows kept of the run's rows">${s.storedRows} / ${s.rows} rows</span> ·
        a<sub>w</sub> ${s.last["comfort.seat.aw"].toPrecision(4)} m/s²</div></td>
        <td class="actions"><button type="button" class="compare">Compare</button><button type="button" class="rename">Rename</button><button type="button" class="delete">Delete</button></td>`;
      tr.querySelector(".name").textContent = s.name;
      tr.querySelector(".note").textContent = s.note;
      tr.querySelector(".compare").addEventListener("click", () => this.compare(s));
      tr.querySelector(".rename").addEventListener("click", () => this.rename(s));
      tr.querySelector(".delete").addEventListener("click", () => this.remove(s));
      tb.appendChild(tr);
    }
    $("savedCount").textContent = String(this.saved.length);
  }

  // The saved rows as a run of the table, overlaid on the selected one (or selected when none is).
  async compare(s) {
    const res = await fetch(`/api/runs/${s.id}/series`);
    if (!res.ok) { this.setError((await res.json()).error); return; }
    const rows = new Float64Array(await res.arrayBuffer());
    const { state } = this.app;
    const run = new Run(state.nextId++, s.name, s.request.stopTime, s.request.outputInterval);
    run.h = s.request.outputInterval * s.decimation;
    run.init(s.columns, s.request.meta || {}, s.request.startValues);
    run.append(rows);
    run.status = "saved";
    run.savedId = s.id;
    state.runs.push(run);
    if (state.selected) { run.overlay = true; this.app.refreshPlots(); this.app.renderTable(); } else this.app.select(run);
    this.app.setStatus(`saved run "${s.name}" loaded as #${run.id}`);
  }

  async rename(s) {
    const name = prompt("New name of the saved run", s.name);
    if (name == null) return;
    await this.patch(s, { name });
  }

  async patch(s, change) {
    const res = await fetch(`/api/runs/${s.id}`, { method: "PATCH", headers: { "Content-Type": "application/json" }, body: JSON.stringify(change) });
    const out = await res.json();
    if (!res.ok) { this.setError(out.error); return; }
    for (const r of this.app.state.runs) if (r.savedId === s.id) r.label = out.name;
    await this.refresh();
    this.app.renderTable();
  }

  async remove(s) {
    const res = await fetch(`/api/runs/${s.id}`, { method: "DELETE" });
    if (!res.ok) { this.setError((await res.json()).error); return; }
    this.app.setStatus(`saved run "${s.name}" deleted`);
    await this.refresh();
  }
}
