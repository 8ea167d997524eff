// The parameter form, built from the FMU's model description (/api/model): units, limits, start values,
// descriptions and enumerations as the FMU declares them. Values are shown in display units, sent in SI.

const CRG_FILE = "road.crg.file";
const DEFAULT_CRG = "resources/opencrg/belgian_block.crg"; // the file road.crg.file = "" stands for
const BORDER_MEANING = {
  Keep: "the height at the data's end, flat from there",
  Repeat: "the data again, end to end",
  Reflect: "the data mirrored at its ends",
  Zero: "height 0",
};

export function displayOf(field) {
  const d = field.display;
  return d ? { unit: d.name, toDisplay: (x) => x * d.factor + d.offset, toBase: (y) => (y - d.offset) / d.factor }
    : { unit: field.unit && field.unit !== "1" ? field.unit : "", toDisplay: (x) => x, toBase: (y) => y };
}

// Numbers as people read them (12 significant digits at most, no float noise).
export function fmt(x) {
  if (x == null || !Number.isFinite(x)) return "";
  return String(Number(x.toPrecision(12)));
}

export function shortName(name) {
  return name.replace(/^suspension\./, "susp. ").replace(/^vehicle\./, "").replace(/\./g, " ");
}

// SI value of a displayed number: the shortest decimal that shows as exactly what was typed (2.2 bar → 220000
// Pa, not 220000.00000000003), else the plain quotient (80 km/h → 80/3.6 m/s).
function toBase(disp, y) {
  const x = disp.toBase(y);
  if (!Number.isFinite(x)) return x;
  for (let p = 1; p <= 16; p++) {
    const c = Number(x.toPrecision(p));
    if (disp.toDisplay(c) === y) return c;
  }
  return x;
}

export class Form {
  constructor(el, model) {
    this.el = el;
    this.fields = new Map();
    for (const group of model.groups) {
      const fs = document.createElement("fieldset");
      fs.innerHTML = `<legend>${group.title}</legend>`;
      for (const f of group.fields) fs.appendChild(this._field(f));
      el.appendChild(fs);
    }
    this._crgBorderDefault();
  }

  // A CRG road (a file from the list, or the FMU's own Belgian block with road.generator = OpenCRG) starts with
  // border mode Repeat, the data again end to end (the FMU's Keep would leave the 10 m block after 0.6 s at
  // 60 km/h and drive flat from there), until the user picks a border mode; the note says how long the data are.
  _crgBorderDefault() {
    const file = this.fields.get(CRG_FILE);
    const border = this.fields.get("road.crg.borderMode");
    if (!file) return;
    const generator = this.fields.get("road.generator");
    const opencrg = generator?.f.items?.find((i) => i.name === "OpenCRG");
    const repeat = border?.f.items?.find((i) => i.name === "Repeat");
    const note = document.createElement("div");
    note.className = "road-note";
    note.dataset.roadNote = CRG_FILE;
    file.err.before(note);
    let byHand = false;
    const isCrg = () => file.input.value !== "" || (opencrg && generator.input.value === String(opencrg.value));
    const update = () => {
      if (border && repeat && !byHand && isCrg() && border.input.value !== String(repeat.value)) {
        border.input.value = String(repeat.value);
        border.label.classList.toggle("changed", border.input.value !== border.initial);
      }
      note.textContent = isCrg() ? this._roadNote(file.input.value || DEFAULT_CRG, border) : "";
    };
    border?.input.addEventListener("change", () => { byHand = true; update(); });
    file.input.addEventListener("change", update);
    generator?.input.addEventListener("change", update);
    this.fields.get("vehicle.speed")?.input.addEventListener("change", update);
    this._roadsListed = update;
    this._resetCrg = () => { byHand = false; update(); };
  }

  // "belgian block: 10 m of data (u 730 … 740 m), 0.6 s at 60 km/h; beyond it, Repeat: the data again, end to end."
  _roadNote(name, border) {
    const road = this._roads?.get(name);
    if (!road || road.uStart == null || road.uEnd == null) return "";
    const length = road.uEnd - road.uStart;
    let text = `${road.label}: ${fmt(Number(length.toPrecision(6)))} m of data (u ${fmt(road.uStart)} … ${fmt(road.uEnd)} m)`;
    const speed = this.fields.get("vehicle.speed");
    const v = speed && Number(speed.input.value);
    if (v > 0) text += `, ${fmt(Number((length / speed.disp.toBase(v)).toPrecision(2)))} s at ${fmt(v)} ${speed.disp.unit}`;
    const item = border?.f.items?.find((i) => String(i.value) === border.input.value);
    if (item) text += `; beyond it, ${item.name}: ${BORDER_MEANING[item.name] || item.description || ""}`;
    return `${text.trim()}.`.replace(/:\.$/, ".");
  }

  _field(f) {
    const wrap = document.createElement("div");
    const label = document.createElement("label");
    label.className = "field";
    label.title = `${f.name}: ${f.description || ""}`;
    const disp = displayOf(f);
    let input;
    if (f.type === "Enumeration") {
      input = document.createElement("select");
      for (const it of f.items) {
        const o = document.createElement("option");
        o.value = String(it.value);
        o.textContent = it.name;
        o.title = it.description || "";
        input.appendChild(o);
      }
      input.value = String(f.start);
    } else if (f.type === "String") {
      input = this._roadPicker(f);
    } else if (f.type === "Boolean") {
      input = document.createElement("input");
      input.type = "checkbox";
      input.checked = !!f.start;
    } else {
      input = document.createElement("input");
      input.type = "number";
      input.step = "any";
      if (f.min != null) input.min = fmt(disp.toDisplay(f.min));
      if (f.max != null) input.max = fmt(disp.toDisplay(f.max));
      input.value = fmt(disp.toDisplay(f.start));
    }
    input.name = f.name;
    input.dataset.name = f.name;
    const limits = [f.min != null ? `min ${fmt(disp.toDisplay(f.min))}` : "", f.max != null ? `max ${fmt(disp.toDisplay(f.max))}` : ""].filter(Boolean).join(", ");
    label.innerHTML = `<span class="name">${shortName(f.name)}</span>`;
    label.appendChild(input);
    const unit = document.createElement("span");
    unit.className = "unit";
    unit.textContent = disp.unit;
    label.appendChild(unit);
    if (this._uploads && this._uploads.has(f.name)) label.appendChild(this._uploads.get(f.name));
    if (limits) label.title += ` (${limits} ${disp.unit})`;
    const err = document.createElement("div");
    err.className = "error";
    err.dataset.errorFor = f.name;
    wrap.append(label, err);
    const initial = this._raw(input, f);
    input.addEventListener("input", () => label.classList.toggle("changed", this._raw(input, f) !== initial));
    input.addEventListener("change", () => label.classList.toggle("changed", this._raw(input, f) !== initial));
    this.fields.set(f.name, { f, input, label, err, disp, initial });
    return wrap;
  }

  // The road file: a name from the server's list (GET /api/roads), or a file the user uploads there.
  _roadPicker(f) {
    const input = document.createElement("select");
    const none = document.createElement("option");
    none.value = "";
    none.textContent = "the FMU's default";
    input.appendChild(none);
    this._roads = new Map();
    const add = (road) => {
      this._roads.set(road.name, road);
      const o = document.createElement("option");
      o.value = road.name;
      o.textContent = `${road.label} (${road.source})`;
      input.appendChild(o);
      return o;
    };
    fetch("/api/roads").then((r) => r.json()).then((list) => { list.roads.forEach(add); this._roadsListed?.(); })
      .catch(() => {});
    const upload = document.createElement("input");
    upload.type = "file";
    upload.accept = ".crg";
    upload.dataset.uploadFor = f.name;
    upload.addEventListener("change", async () => {
      const file = upload.files[0];
      if (!file) return;
      const r = await fetch(`/api/roads?label=${encodeURIComponent(file.name)}`, { method: "POST", body: file });
      const body = await r.json();
      if (!r.ok) { this.showError(f.name, body.error); return; }
      this.clearErrors();
      input.value = add(body).value;
      input.dispatchEvent(new Event("change"));
    });
    this._uploads = this._uploads || new Map();
    this._uploads.set(f.name, upload);
    return input;
  }

  _raw(input, f) { return f.type === "Boolean" ? String(input.checked) : input.value; }

  // Start values of the fields changed from the FMU's start values, in SI units, and those the page always sends
  // (the tyre model: the page's choice, whatever the FMU's default).
  startValues() {
    const out = {};
    for (const [name, { f, input, disp, initial }] of this.fields) {
      const raw = this._raw(input, f);
      if (raw === initial && !f.alwaysSend) continue;
      if (f.type === "Boolean") out[name] = input.checked;
      else if (f.type === "String") out[name] = raw;
      else if (f.type === "Enumeration" || f.type === "Integer") out[name] = raw === "" ? null : Number(raw);
      else out[name] = raw === "" ? null : toBase(disp, Number(raw));
    }
    return out;
  }

  // Whether a sent start value differs from the FMU's own (a field the page always sends may equal it).
  differsFromFmu(name, value) {
    const e = this.fields.get(name);
    return !(e && e.f.alwaysSend && value === e.f.fmuStart);
  }

  describe(name, value) {
    const e = this.fields.get(name);
    if (!e) return `${name} ${value}`;
    if (e.f.type === "Enumeration") return `${shortName(name)} ${(e.f.items.find((i) => i.value === value) || {}).name ?? value}`;
    if (e.f.type === "String") return `road file ${value}`;
    if (e.f.type === "Boolean") return `${shortName(name)} ${value ? "on" : "off"}`;
    return `${shortName(name)} ${fmt(e.disp.toDisplay(value))} ${e.disp.unit}`.trim();
  }

  reset() {
    for (const { f, input, label, disp } of this.fields.values()) {
      if (f.type === "Boolean") input.checked = !!f.start;
      else if (f.type === "Enumeration" || f.type === "String") input.value = String(f.start);
      else input.value = fmt(disp.toDisplay(f.start));
      label.classList.remove("changed");
    }
    this._resetCrg?.();
    this.clearErrors();
  }

  clearErrors() {
    for (const el of document.querySelectorAll(".error")) el.textContent = "";
    for (const el of document.querySelectorAll(".field.bad")) el.classList.remove("bad");
  }

  showError(name, message) {
    const el = document.querySelector(`[data-error-for="${CSS.escape(name)}"]`);
    if (!el) return false;
    el.textContent = message;
    const e = this.fields.get(name);
    if (e) e.label.classList.add("bad");
    return true;
  }
}
