"""Self-contained HTML reports, CSV tables and matplotlib (Agg) figures."""

from __future__ import annotations

import base64
import csv
import datetime as _dt
import html
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

CSS = """body{font-family:system-ui,sans-serif;max-width:1100px;margin:2em auto;padding:0 1em;color:#222}
table{border-collapse:collapse;margin:1em 0;font-size:90%}td,th{border:1px solid #bbb;padding:3px 8px;text-align:right}
th{background:#eee}td.l,th.l{text-align:left}figure{margin:1.5em 0}figcaption{font-size:90%;color:#444}
img{max-width:100%}.ok{color:#060}.no{color:#a00}code{background:#f4f4f4;padding:0 3px}
.wide{overflow-x:auto}.wide td{white-space:nowrap}"""


def write_csv(path, rows: list[dict], columns: list[str] | None = None):
    path = Path(path)
    columns = columns or list(dict.fromkeys(k for r in rows for k in r))
    with path.open("w", newline="") as fh:
        w = csv.DictWriter(fh, fieldnames=columns, extrasaction="ignore")
        w.writeheader()
        for r in rows:
            w.writerow({k: _fmt_csv(r.get(k)) for k in columns})
    return path


def _fmt_csv(v):
    if isinstance(v, float):
        return repr(v)
    return "" if v is None else v


def save_figure(fig, path):
    path = Path(path)
    fig.savefig(path, dpi=110, bbox_inches="tight")
    plt.close(fig)
    return path


def _cell(v, digits=4):
    if isinstance(v, bool) or v is None:
        return "" if v is None else ("yes" if v else "no")
    if isinstance(v, float):
        return f"{v:.{digits}g}" if abs(v) < 1e5 else f"{v:.4e}"
    return str(v)


class Report:
    """Collects sections and writes one HTML file with every figure embedded (base64) and linked (relative path)."""

    def __init__(self, title: str, folder):
        self.title, self.folder, self.parts = title, Path(folder), []

    def h(self, text, level=2):
        self.parts.append(f"<h{level}>{html.escape(text)}</h{level}>")

    def p(self, text, raw=False):
        self.parts.append(f"<p>{text if raw else html.escape(text)}</p>")

    def ul(self, items, raw=False):
        lis = "".join(f"<li>{i if raw else html.escape(i)}</li>" for i in items)
        self.parts.append(f"<ul>{lis}</ul>")

    def table(self, rows: list[dict], columns: list[str] | None = None, headers: dict | None = None, digits=4,
              wide=False):
        """wide: in a horizontally scrolling box, cells not wrapped (many columns)."""
        columns = columns or list(dict.fromkeys(k for r in rows for k in r))
        headers = headers or {}
        th = "".join(f"<th>{html.escape(headers.get(c, c))}</th>" for c in columns)
        body = []
        for r in rows:
            tds = []
            for c in columns:
                v = r.get(c)
                cls = ' class="l"' if isinstance(v, str) else ""
                tds.append(f"<td{cls}>{html.escape(_cell(v, digits))}</td>")
            body.append("<tr>" + "".join(tds) + "</tr>")
        table = f"<table><tr>{th}</tr>{''.join(body)}</table>"
        self.parts.append(f'<div class="wide">{table}</div>' if wide else table)

    def figure(self, png, caption: str):
        png = Path(png)
        data = base64.b64encode(png.read_bytes()).decode("ascii")
        rel = png.relative_to(self.folder).as_posix() if png.is_relative_to(self.folder) else png.as_posix()
        self.parts.append(
            f'<figure><a href="{html.escape(rel)}"><img alt="{html.escape(png.stem)}" '
            f'src="data:image/png;base64,{data}"></a><figcaption>{html.escape(caption)} '
            f'(<a href="{html.escape(rel)}">{html.escape(rel)}</a>)</figcaption></figure>')

    def link(self, href, text):
        self.parts.append(f'<p><a href="{html.escape(href)}">{html.escape(text)}</a></p>')

    def write(self, name="report.html"):
        stamp = _dt.datetime.now().strftime("%Y-%m-%d %H:%M")
        doc = (f"<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\"><title>{html.escape(self.title)}"
               f"</title><style>{CSS}</style></head><body><h1>{html.escape(self.title)}</h1>\n"
               + "\n".join(self.parts)
               + f"\n<hr><p><small>Generated {stamp} by <code>python -m study</code> from build/VehicleRide.fmu."
                 "</small></p></body></html>\n")
        path = self.folder / name
        path.write_text(doc, encoding="utf-8")
        return path
