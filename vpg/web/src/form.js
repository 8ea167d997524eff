// The parameter form, built from the FMU's model description (/api/model): units, limits, start values,
// descriptions and enumerations as the FMU declares them. Values are shown in display units, sent in SI.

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
    const add = (road) => {
      const o = document.createElement("option");
      o.value = road.name;
      o.textContent = `${road.label} (${road.source})`;
      input.appendChild(o);
      return o;
    };
    fetch("/api/roads").then((r) => r.json()).then((list) => list.roads.forEach(add)).catch(() => {});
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

  // Start values of the fields changed from the FMU's start values, in SI units.
  startValues() {
    const out = {};
    for (const [name, { f, input, disp, initial }] of this.fields) {
      const raw = this._raw(input, f);
      if (raw === initial) continue;
      if (f.type === "Boolean") out[name] = input.checked;
      else if (f.type === "String") out[name] = raw;
      else if (f.type === "Enumeration" || f.type === "Integer") out[name] = raw === "" ? null : Number(raw);
      else out[name] = raw === "" ? null : toBase(disp, Number(raw));
    }
    return out;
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
