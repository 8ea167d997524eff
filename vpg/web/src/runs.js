// Recorded runs: column-major Float64Arrays that grow as the server streams rows.

const COLORS = ["#0a5bb5", "#d9480f", "#2b8a3e", "#862e9c", "#c2255c", "#087f8c", "#e67700", "#495057"];

export class Run {
  constructor(id, label, stopTime, outputInterval) {
    this.id = id;
    this.label = label;
    this.stopTime = stopTime;
    this.h = outputInterval;
    this.color = COLORS[(id - 1) % COLORS.length];
    this.status = "waiting";
    this.n = 0;
    this.columns = null;
    this.index = {};
    this.data = [];
    this.meta = {};
    this.startValues = {};
    this.summary = null;
    this.overlay = false;
    this.tDrive = performance.now();
    this.tFirstRows = null;
    this.tEnd = null;
  }

  init(columns, meta, startValues) {
    this.columns = columns;
    columns.forEach((c, i) => { this.index[c] = i; });
    const capacity = Math.round(this.stopTime / this.h) + 4;
    this.data = columns.map(() => new Float64Array(capacity));
    this.meta = meta;
    this.startValues = startValues;
    this.status = "running";
  }

  // rows: Float64Array, rows × columns, row-major
  append(rows) {
    const nc = this.columns.length;
    const nr = rows.length / nc;
    if (this.n + nr > this.data[0].length) {
      const cap = Math.max(this.n + nr, 2 * this.data[0].length);
      this.data = this.data.map((a) => { const b = new Float64Array(cap); b.set(a.subarray(0, this.n)); return b; });
    }
    for (let c = 0; c < nc; c++) {
      const col = this.data[c];
      for (let r = 0, k = c; r < nr; r++, k += nc) col[this.n + r] = rows[k];
    }
    if (this.n === 0 && nr > 0) this.tFirstRows = performance.now();
    this.n += nr;
  }

  has(name) { return name in this.index; }
  col(name) { return this.data[this.index[name]].subarray(0, this.n); }
  last(name) { return this.n && this.has(name) ? this.data[this.index[name]][this.n - 1] : NaN; }
  get tLast() { return this.n ? this.data[0][this.n - 1] : 0; }

  // Value of `name` at time t, linear between recorded rows.
  at(name, t) {
    if (!this.n || !this.has(name)) return NaN;
    const col = this.data[this.index[name]];
    const x = (t - this.data[0][0]) / this.h;
    const i = Math.max(0, Math.min(this.n - 1, Math.floor(x)));
    if (i >= this.n - 1) return col[this.n - 1];
    const f = Math.min(1, Math.max(0, x - i));
    return col[i] + f * (col[i + 1] - col[i]);
  }

  // Discrete value (flags, counters) at time t: the row at or before t.
  atRow(name, t) {
    if (!this.n || !this.has(name)) return NaN;
    const i = Math.max(0, Math.min(this.n - 1, Math.floor((t - this.data[0][0]) / this.h + 1e-9)));
    return this.data[this.index[name]][i];
  }

  csv() {
    const lines = [this.columns.join(",")];
    for (let r = 0; r < this.n; r++) {
      const row = new Array(this.columns.length);
      for (let c = 0; c < this.columns.length; c++) row[c] = String(this.data[c][r]);
      lines.push(row.join(","));
    }
    return lines.join("\n") + "\n";
  }
}
