// Recorded runs: column-major Float64Arrays that grow as the server streams rows, up to MAX_ROWS rows a run: past
// that the page keeps every 2nd row it has (and then every 2nd, 4th… of those that come), so a run costs the page
// at most MAX_ROWS × columns × 8 bytes whatever its length; the last row, whose figures are the verdict, is always
// kept whole. The CSV export asks the server for every row.
export const MAX_ROWS = 50000;

const COLORS = ["#0a5bb5", "#d9480f", "#2b8a3e", "#862e9c", "#c2255c", "#087f8c", "#e67700", "#495057"];

export class Run {
  constructor(id, label, stopTime, outputInterval) {
    this.id = id;
    this.label = label;
    this.stopTime = stopTime;
    this.outputInterval = outputInterval;
    this.h = outputInterval; // the spacing of the rows kept
    this.stride = 1; // rows kept: every stride-th of those received
    this.received = 0;
    this.lastRow = null;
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
    const capacity = Math.min(MAX_ROWS, Math.round(this.stopTime / this.h) + 4);
    this.data = columns.map(() => new Float64Array(capacity));
    this.meta = meta;
    this.startValues = startValues;
    this.status = "running";
  }

  // rows: Float64Array, rows × columns, row-major
  append(rows) {
    const nc = this.columns.length;
    const nr = rows.length / nc;
    if (nr > 0) this.lastRow = rows.slice((nr - 1) * nc, nr * nc);
    if (this.n === 0 && nr > 0) this.tFirstRows = performance.now();
    for (let r = 0; r < nr; r++, this.received++) {
      if (this.received % this.stride) continue;
      if (this.n === MAX_ROWS) this._halve();
      if (this.received % this.stride) continue;
      if (this.n === this.data[0].length) this._grow();
      for (let c = 0, k = r * nc; c < nc; c++, k++) this.data[c][this.n] = rows[k];
      this.n++;
    }
  }

  _grow() {
    const cap = Math.min(MAX_ROWS, 2 * this.data[0].length);
    this.data = this.data.map((a) => { const b = new Float64Array(cap); b.set(a.subarray(0, this.n)); return b; });
  }

  // Full: keep every 2nd row, and from now on every 2nd of those kept so far.
  _halve() {
    for (const col of this.data) for (let i = 0, j = 0; j < this.n; i++, j += 2) col[i] = col[j];
    this.n = Math.ceil(this.n / 2);
    this.stride *= 2;
    this.h *= 2;
  }

  has(name) { return name in this.index; }
  col(name) { return this.data[this.index[name]].subarray(0, this.n); }
  last(name) { return this.lastRow && this.has(name) ? this.lastRow[this.index[name]] : NaN; }
  get tLast() { return this.lastRow ? this.lastRow[0] : 0; }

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
}
